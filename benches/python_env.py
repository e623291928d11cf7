"""Python's cost over the Rust loop, on the same route and the same episode.

    .venv/bin/python benches/python_env.py [--route 0] [--rounds 2] [--json]

For each sensor set (none; camera + LiDAR at the default rig): drive route 0 of
routes/town05_short.xml (leaderboard traffic, scripted events, seed 0) to its end
through ``DrivingEnv.step`` with a pursuit controller computed in Python, then drive
the *same episode* (the same seed and the recorded controls, so the same ticks) in the
Rust loop alone (``DrivingEnv.replay``: a Rust agent replays the controls, no Python
per tick). Reports ms per tick side by side — Python's ``env.step`` wall time against
the Rust loop's own tick — and, measured inside the Python run, how long the loop's
thread waited for Python each tick (its agent stage: the view handed over, the numpy
arrays made, the policy, the action back), and the time from ``reset`` to the first
observation
(SUMO started, the ego inserted, the first tick's sensors rendered). Rounds are
interleaved (Python, Rust, Python, Rust, ...) and medians reported: this machine's
speed drifts.
"""

import argparse
import json
import math
import statistics
import time

import numpy as np

import tat_sumo


def pursuit(obs, cruise=6.0):
    """Steer (positive left) at the target point, hold `cruise` m/s."""
    x, y = (float(v) for v in obs["target_point"])
    speed = float(obs["speed"][0])
    steer = max(-1.0, min(1.0, 1.5 * math.atan2(y, x)))
    throttle = max(0.0, min(0.75, 0.3 * (cruise - speed)))
    return np.array([steer, throttle, 1.0 if speed > cruise + 1 else 0.0], np.float32)


def python_run(env, seed):
    t = time.perf_counter()
    obs, _ = env.reset(seed=seed)
    reset_ms = (time.perf_counter() - t) * 1e3
    controls, step_s = [], 0.0
    while True:
        a = pursuit(obs)
        controls.append(tuple(float(v) for v in a))
        t = time.perf_counter()
        obs, r, term, trunc, info = env.step(a)
        step_s += time.perf_counter() - t
        if term or trunc:
            break
    return dict(reset_ms=reset_ms, step_ms=step_s * 1e3 / len(controls), ticks=info["ticks"],
                stages=info["stages_ms"], status=info["status"], controls=controls)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--route", type=int, default=0)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    rows = []
    for sensors in [(), ("camera", "lidar")]:
        t = time.perf_counter()
        env = tat_sumo.DrivingEnv(route=args.route, sensors=sensors)
        make_ms = (time.perf_counter() - t) * 1e3
        py, rust = [], []
        for _ in range(args.rounds):
            p = python_run(env, args.seed)
            py.append(p)
            outcome, wall = env.replay(args.seed, p["controls"])
            assert outcome["ticks"] == p["ticks"] and outcome["status"] == p["status"], \
                "the replay drove another episode"
            rust.append(outcome["stages_ms"])
        env.close()
        med = statistics.median
        row = dict(
            sensors="+".join(sensors) or "none",
            ticks=py[0]["ticks"],
            status=py[0]["status"],
            env_construct_ms=make_ms,
            reset_to_first_obs_ms=med(p["reset_ms"] for p in py),
            python_step_ms=med(p["step_ms"] for p in py),
            rust_tick_ms=med(r["tick"] for r in rust),
            rust_stages_ms={k: med(r[k] for r in rust) for k in rust[0]},
            stepped_loop_stages_ms={k: med(p["stages"][k] for p in py) for k in py[0]["stages"]},
        )
        row["overhead_ms"] = row["python_step_ms"] - row["rust_tick_ms"]
        # Measured inside the Python run itself: the loop's agent stage is the time its
        # thread waited for Python's action (the view handed over, numpy arrays made,
        # the policy, the action back).
        row["loop_waited_for_python_ms"] = row["stepped_loop_stages_ms"]["agent"]
        rows.append(row)
    if args.json:
        print(json.dumps(rows, indent=1))
        return
    print(f"route {args.route} of routes/town05_short.xml, seed {args.seed}, "
          f"medians of {args.rounds} interleaved rounds")
    print("| sensors | ticks | Rust loop alone, ms/tick | Python env.step, ms/tick | difference | "
          "loop waiting for Python, ms/tick | reset -> first obs, ms | env made, ms |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in rows:
        print(f"| {r['sensors']} | {r['ticks']} | {r['rust_tick_ms']:.3f} | {r['python_step_ms']:.3f} | "
              f"{r['overhead_ms']:+.3f} | {r['loop_waited_for_python_ms']:.3f} | "
              f"{r['reset_to_first_obs_ms']:.0f} | {r['env_construct_ms']:.0f} |")
    for r in rows:
        for name, key in (("Rust loop alone", "rust_stages_ms"), ("stepped from Python", "stepped_loop_stages_ms")):
            st = {k: round(v, 3) for k, v in r[key].items() if v > 0.0005}
            print(f"{name} ({r['sensors']}), ms/tick by stage: {st}")


if __name__ == "__main__":
    main()
