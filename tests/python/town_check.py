#!/usr/bin/env python3
"""Plausibility checks of the committed tat-sumo towns, independent of tat-sumo's own parser.

Usage: town_check.py [--json] [--sumo PATH] NET.net.xml [NET.net.xml ...]

Needs sumolib (the project's .venv has it; or PYTHONPATH=$SUMO_HOME/tools). For every net it
prints one line of statistics (or a JSON list with --json) and checks, with sumolib for the
lane graph and ElementTree for what sumolib does not expose:
  - cars can drive from every normal drivable edge to every other (one strongly connected
    component for vClass passenger) and no connection makes a U-turn;
  - lane widths and speeds are realistic; there are sidewalks, crossings and walking areas,
    and all pedestrian lanes form one connected network; with --sumo, a pedestrian really
    walks across the town in SUMO;
  - the character of the town (by its file name): see CHARACTER below.
Exit status 1 if any check fails (each failure is printed as "FAIL <town>: ...").
"""

import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import sumolib


def scc_count(nodes, succ):
    """Number of strongly connected components (iterative Tarjan) and the largest size."""
    index, low, on, stack, comps = {}, {}, set(), [], []
    counter = [0]
    for root in nodes:
        if root in index:
            continue
        work = [(root, iter(succ.get(root, ())))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(succ.get(w, ()))))
                    advanced = True
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                comps.append(comp)
    return len(comps), max((len(c) for c in comps), default=0)


def analyse(path):
    net = sumolib.net.readNet(path)
    root = ET.parse(path).getroot()
    edges = [e for e in net.getEdges() if e.getFunction() == ""]

    def is_sidewalk(lane):
        return lane.getPermissions() == {"pedestrian"}

    drivable = [e for e in edges if e.allows("passenger")]
    succ = {}
    uturns = 0
    for e in drivable:
        outs = set()
        for to, conns in e.getOutgoing().items():
            if to.getFunction() != "" or not to.allows("passenger"):
                continue
            if any(c.getFromLane().allows("passenger") and c.getToLane().allows("passenger") for c in conns):
                outs.add(to.getID())
                if to.getFromNode() == e.getToNode() and to.getToNode() == e.getFromNode():
                    uturns += 1
        succ[e.getID()] = outs
    n_scc, largest = scc_count([e.getID() for e in drivable], succ)

    car_lanes = [l for e in drivable for l in e.getLanes() if not is_sidewalk(l)]
    sidewalks = [e for e in edges if any(is_sidewalk(l) for l in e.getLanes())]

    # pedestrian network: walking areas, crossings and sidewalks joined by connections
    funcs = {e.get("id"): e.get("function", "") for e in root.iter("edge")}
    crossings = [i for i, f in funcs.items() if f == "crossing"]
    walkingareas = [i for i, f in funcs.items() if f == "walkingarea"]
    sidewalk_ids = {e.getID() for e in sidewalks}
    parent = {}

    def find(x):
        parent.setdefault(x, x)
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for c in root.iter("connection"):
        f, t = c.get("from"), c.get("to")
        if funcs.get(f) in ("walkingarea", "crossing") or funcs.get(t) in ("walkingarea", "crossing"):
            parent[find(f)] = find(t)
    for s in sidewalk_ids:
        find(s)
    ped_components = len({find(x) for x in sidewalk_ids | set(crossings) | set(walkingareas)})

    # junctions and their arms (neighbouring junctions), normal junctions only
    arms = {}
    for e in edges:
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        arms.setdefault(a, set()).add(b)
        arms.setdefault(b, set()).add(a)
    jtypes = {}
    for j in root.iter("junction"):
        if j.get("type") != "internal":
            jtypes[j.get("id")] = j.get("type")
    x0, y0, x1, y1 = (float(v) for v in root.find("location").get("convBoundary").split(","))
    stats = {
        "town": os.path.basename(path).split(".")[0],
        "width_m": round(x1 - x0), "height_m": round(y1 - y0),
        "normal_edges": len(edges), "lanes": sum(e.getLaneNumber() for e in edges),
        "junctions": len(jtypes), "tls": len(net.getTrafficLights()),
        "crossings": len(crossings), "walkingareas": len(walkingareas), "sidewalks": len(sidewalks),
        "drivable_km": round(sum(e.getLength() for e in drivable) / 1000, 2),
        "lane_km": round(sum(l.getLength() for l in car_lanes) / 1000, 2),
        "scc": n_scc, "roundabouts": len(list(root.iter("roundabout"))),
        "max_arms": max((len(v) for v in arms.values()), default=0),
        "uturns": uturns, "ped_components": ped_components,
        "file_bytes": os.path.getsize(path),
        "junction_types": {t: list(jtypes.values()).count(t) for t in sorted(set(jtypes.values()))},
    }
    fails = []

    def check(cond, msg):
        if not cond:
            fails.append(msg)

    check(n_scc == 1, "%d strongly connected components for cars (largest %d of %d edges)" % (n_scc, largest, len(drivable)))
    check(uturns == 0, "%d U-turn connections" % uturns)
    widths = [l.getWidth() for l in car_lanes]
    speeds = [e.getSpeed() for e in drivable]
    check(2.9 <= min(widths) and max(widths) <= 3.6, "car lane widths %.2f..%.2f outside 2.9..3.6" % (min(widths), max(widths)))
    check(13.8 <= min(speeds) and max(speeds) <= 33.4, "speeds %.2f..%.2f m/s outside urban..motorway" % (min(speeds), max(speeds)))
    check(len(sidewalks) > 0 and len(crossings) > 0 and len(walkingareas) > 0, "no sidewalks, crossings or walking areas")
    check(ped_components == 1, "pedestrian network in %d pieces" % ped_components)
    # motorway edges (>= 25 m/s) never have sidewalks
    check(not any(e.getSpeed() >= 25 for e in sidewalks), "a motorway edge has a sidewalk")
    return net, stats, fails, {"drivable": drivable, "sidewalks": sidewalks, "arms": arms, "jtypes": jtypes}


def character(net, s, extra):
    """Checks of each town's character; returns failure messages."""
    fails = []
    town = s["town"]
    drivable = extra["drivable"]
    car_lane_counts = [len([l for l in e.getLanes() if l.allows("passenger")]) for e in drivable]
    arm_counts = [len(v) for v in extra["arms"].values()]
    jt = s["junction_types"]

    def check(cond, msg):
        if not cond:
            fails.append(msg)

    fast = [e for e in drivable if e.getSpeed() >= 25]
    town_edges = [e for e in drivable if e.getSpeed() < 25]
    if town in ("town01", "town02"):
        check(max(car_lane_counts) == 1, "roads with more than one lane each way")
        check(max(arm_counts) == 3, "a junction with %d arms (only T-junctions expected)" % max(arm_counts))
        check(arm_counts.count(3) >= (12 if town == "town01" else 5), "too few T-junctions")
        check(s["tls"] >= 2, "no traffic lights")
    if town == "town02":
        check(s["drivable_km"] < 3, "town02 is not small")
    if town == "town01":
        check(s["drivable_km"] > 3, "town01 is too small")
    if town == "town03":
        check(s["roundabouts"] >= 1, "no roundabout")
        check(max(arm_counts) >= 5, "no five-way junction")
        check(max(car_lane_counts) >= 2, "no multi-lane roads")
        check(s["tls"] >= 6, "too few traffic lights")
    if town in ("town04", "town06"):
        check(sum(e.getLength() for e in fast) > 4000, "less than 4 km of motorway")
        ramps_on = ramps_off = 0
        for e in drivable:
            for to in e.getOutgoing():
                if e.getSpeed() < 25 <= to.getSpeed():
                    ramps_on += 1
                if to.getSpeed() < 25 <= e.getSpeed():
                    ramps_off += 1
        check(ramps_on >= 4 and ramps_off >= 4, "too few ramps (%d on, %d off)" % (ramps_on, ramps_off))
        check(sum(1 for e in town_edges if e.getLength() > 0) > 10, "no town part")
    if town == "town05":
        check(s["tls"] >= 16, "fewer than 16 traffic lights")
        check(car_lane_counts.count(2) >= 100, "too few two-lane grid streets")
        check(car_lane_counts.count(3) >= 16, "no multi-lane ring")
        check(s["width_m"] >= 800 and s["height_m"] >= 800, "too small for 1-2 km routes")
        check(arm_counts.count(4) >= 16, "too few cross junctions")
    if town == "town07":
        check(s["tls"] == 0, "traffic lights in the countryside")
        check(jt.get("allway_stop", 0) >= 4 and jt.get("priority_stop", 0) >= 4, "too few stop-controlled junctions")
        check(max(l.getWidth() for e in drivable for l in e.getLanes() if l.allows("passenger")) <= 3.01, "lanes wider than 3 m")
        check(max(e.getSpeed() for e in drivable) >= 16.6, "no rural speeds")
    if town == "town10":
        check(s["tls"] >= 20, "too few traffic lights")
        lengths = sorted(e.getLength() for e in drivable)
        check(lengths[len(lengths) // 2] < 70, "blocks are not short (median edge %.0f m)" % lengths[len(lengths) // 2])
        check(max(car_lane_counts) >= 3, "no multi-lane avenues")
    return fails


def walk_test(sumo, path, sidewalks):
    """Let a pedestrian walk between the two sidewalks farthest apart; return an error or None."""
    def centre(e):
        (x0, y0), (x1, y1) = e.getShape()[0], e.getShape()[-1]
        return ((x0 + x1) / 2, (y0 + y1) / 2)

    best = None
    sw = sorted(sidewalks, key=lambda e: e.getID())
    for a in sw[:: max(1, len(sw) // 40)]:
        for b in sw:
            (ax, ay), (bx, by) = centre(a), centre(b)
            d = (ax - bx) ** 2 + (ay - by) ** 2
            if best is None or d > best[0]:
                best = (d, a.getID(), b.getID())
    with tempfile.TemporaryDirectory() as tmp:
        routes = os.path.join(tmp, "walk.rou.xml")
        with open(routes, "w") as f:
            f.write('<routes><person id="p" depart="0"><walk from="%s" to="%s"/></person></routes>\n' % best[1:])
        out = subprocess.run([sumo, "-n", path, "-r", routes, "--end", "3600", "--no-step-log",
                              "--tripinfo-output", os.path.join(tmp, "ti.xml")],
                             capture_output=True, text=True)
        if out.returncode != 0 or "Error" in out.stderr or "No connection" in out.stderr:
            return "pedestrian walk %s -> %s failed: %s" % (best[1], best[2], out.stderr.strip()[-400:])
        info = ET.parse(os.path.join(tmp, "ti.xml")).getroot()
        if not list(info.iter("walk")) or float(list(info.iter("walk"))[0].get("routeLength", "0")) <= 0:
            return "pedestrian did not arrive (%s -> %s)" % best[1:]
        if os.environ.get("TOWN_CHECK_DEBUG"):
            print("walked %s -> %s: %s m" % (best[1], best[2], list(info.iter("walk"))[0].get("routeLength")))
    return None


def main(argv):
    as_json = "--json" in argv
    argv = [a for a in argv if a != "--json"]
    sumo = None
    if "--sumo" in argv:
        i = argv.index("--sumo")
        sumo = argv[i + 1]
        del argv[i:i + 2]
    all_stats, ok = [], True
    for path in argv:
        net, stats, fails, extra = analyse(path)
        fails += character(net, stats, extra)
        if sumo:
            err = walk_test(sumo, path, extra["sidewalks"])
            if err:
                fails.append(err)
        all_stats.append(stats)
        for f in fails:
            ok = False
            print("FAIL %s: %s" % (stats["town"], f))
        if not as_json:
            print(" ".join("%s=%s" % kv for kv in stats.items()))
    if as_json:
        print(json.dumps(all_stats, indent=1))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
