"""Print, for each .net.xml given, the numbers `tat-sumo net info` reports, as sumolib
computes them: one JSON object {path: {edges, lanes, ...}} on stdout.

Definitions (kept equal to src/net/info.rs):
  edges       normal edges (no `function`)       net.getEdges(withInternal=False)
  lanes       their lanes
  junctions   non-internal junctions             net.getNodes()
  tls         <tlLogic> programs                 TLS.getPrograms() (withPrograms=True)
  crossings   edges with function="crossing"     (withInternal=True)
  sidewalks   lanes of normal edges whose permissions are exactly {"pedestrian"}
  drivable_km sum of lane lengths of normal edges whose lane allows("passenger"), km
  bbox        convBoundary                       net.getBoundary()
"""
import json
import sys

import sumolib


def info(path):
    net = sumolib.net.readNet(path, withInternal=True, withPrograms=True)
    normal = net.getEdges(withInternal=False)
    lanes = [lane for e in normal for lane in e.getLanes()]
    return {
        "edges": len(normal),
        "lanes": len(lanes),
        "junctions": len(net.getNodes()),
        "tls": sum(len(t.getPrograms()) for t in net.getTrafficLights()),
        "crossings": sum(1 for e in net.getEdges(withInternal=True) if e.getFunction() == "crossing"),
        "sidewalks": sum(1 for lane in lanes if set(lane.getPermissions()) == {"pedestrian"}),
        "drivable_km": sum(lane.getLength() for lane in lanes if lane.allows("passenger")) / 1000.0,
        "bbox": net.getBoundary(),
    }


if __name__ == "__main__":
    print(json.dumps({p: info(p) for p in sys.argv[1:]}))
