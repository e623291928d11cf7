#!/usr/bin/env python3
"""The closed-loop TraCI workload of `tat-sumo bench traci`, for Python `traci` and `libsumo`.

Run by `tat-sumo bench traci` beside its own client, on the same net, demand, seed and
ego path, so the rows of its table are measured on one workload:

per tick: one ego moveToXY (keepRoute=2) along a given path, one simulation step,
the ego's two context subscriptions (vehicles and persons within --range m: position,
angle, speed, length, width, type) and every traffic light's state (variable
subscriptions), read back after the step.

Prints one JSON object: method, steps, seconds (the stepping loop only, not start-up),
steps_per_s, mean_vehicles, mean_persons.
"""

import argparse
import json
import sys
import time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--method", choices=["python-traci", "libsumo"], required=True)
    ap.add_argument("--sumo", required=True, help="path of the sumo binary (python-traci only)")
    ap.add_argument("--net", required=True)
    ap.add_argument("--routes", required=True)
    ap.add_argument("--ego-path", required=True, help="JSON: {edge, points: [[x, y, nav_angle], ...]}")
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--seed", type=int, default=42)
    ap.add_argument("--range", type=float, default=50.0)
    ap.add_argument("--match-threshold", type=float, default=100.0, help="moveToXY matchThreshold, m")
    ap.add_argument("--extra", default="", help="extra sumo options, space separated")
    a = ap.parse_args()

    if a.method == "libsumo":
        import libsumo as traci
    else:
        import traci
    import traci.constants as tc

    with open(a.ego_path) as f:
        ego = json.load(f)
    args = [
        "-n", a.net, "-r", a.routes, "--step-length", "0.05", "--no-step-log", "true",
        "--seed", str(a.seed), "--no-warnings", "true",
    ] + [x for x in a.extra.split() if x]
    if a.method == "libsumo":
        traci.start(["sumo"] + args)
    else:
        traci.start([a.sumo] + args)

    traci.route.add("ego_route", [ego["edge"]])
    traci.vehicle.add("ego", "ego_route", departPos="0", departSpeed="0")
    traci.vehicle.setSpeedMode("ego", 0)
    traci.vehicle.setLaneChangeMode("ego", 0)
    x0, y0, h0 = ego["points"][0]
    traci.vehicle.moveToXY("ego", "", -1, x0, y0, h0, 2, matchThreshold=a.match_threshold)
    traci.simulationStep()
    vars_ = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LENGTH, tc.VAR_WIDTH, tc.VAR_TYPE]
    traci.vehicle.subscribeContext("ego", tc.CMD_GET_VEHICLE_VARIABLE, a.range, vars_)
    traci.vehicle.subscribeContext("ego", tc.CMD_GET_PERSON_VARIABLE, a.range, vars_)
    tls_ids = traci.trafficlight.getIDList()
    for t in tls_ids:
        traci.trafficlight.subscribe(t, [tc.TL_RED_YELLOW_GREEN_STATE])

    pts = ego["points"]
    n_veh = 0
    n_ped = 0
    states = 0
    t0 = time.perf_counter()
    for k in range(a.steps):
        x, y, h = pts[(k + 1) % len(pts)]
        traci.vehicle.moveToXY("ego", "", -1, x, y, h, 2, matchThreshold=a.match_threshold)
        traci.simulationStep()
        ctx = traci.vehicle.getContextSubscriptionResults("ego")
        for oid, vals in ctx.items():
            # python merges both context domains into one dict; persons have no 'ego' key
            if oid.startswith("ped"):
                n_ped += 1
            else:
                n_veh += 1
        states += len(traci.trafficlight.getAllSubscriptionResults())
    secs = time.perf_counter() - t0
    running = traci.vehicle.getIDCount()
    traci.close()
    assert states == a.steps * len(tls_ids), "traffic-light subscriptions missing"
    print(json.dumps({
        "method": a.method,
        "steps": a.steps,
        "seconds": secs,
        "steps_per_s": a.steps / secs,
        "mean_context_vehicles": n_veh / a.steps,
        "mean_context_persons": n_ped / a.steps,
        "running_vehicles_at_end": running,
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
