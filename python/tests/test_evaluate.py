"""Leaderboard-style evaluation: a built-in agent from Python writes what the command
line writes; a Python agent drives and sees its sensors; its mistakes are exceptions."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import tat_sumo
from conftest import ROOT, pid_alive, run_cli, sumo_children

sys.path.insert(0, os.path.join(ROOT, "examples"))


def blank_wall_clock(v):
    """results.json with its wall-clock fields (duration_system) blanked."""
    if isinstance(v, dict):
        return {k: (None if k == "duration_system" else blank_wall_clock(x)) for k, x in v.items()}
    if isinstance(v, list):
        return [blank_wall_clock(x) for x in v]
    return v


def test_the_expert_from_python_writes_the_command_lines_results(cli, tmp_path):
    routes = os.path.join(ROOT, "routes/town05_short.xml")
    py_out, cli_out = tmp_path / "py", tmp_path / "cli"
    res = tat_sumo.evaluate(tat_sumo.agents.Expert(), routes=routes, route_ids=["0", "1"],
                            out=py_out, jobs=2)
    run_cli(cli, "eval", "--routes", routes, "--route", "0", "--route", "1", "--agent", "expert",
            "--jobs", "2", "--out", str(cli_out))
    with open(cli_out / "results.json") as f:
        from_cli = json.load(f)
    assert len(res["_checkpoint"]["records"]) == 2
    assert blank_wall_clock(res) == blank_wall_clock(from_cli)
    for d in (py_out, cli_out):
        assert sorted(p for p in os.listdir(d) if p.endswith(".png")) == ["route_0.png", "route_1.png"]
        assert (d / "summary.md").is_file()
    with open(py_out / "provenance.json") as f:
        assert json.load(f)["agent"] == "expert"
    assert sumo_children() == []


class Recorder:
    """Drives like the example agent and keeps what it was given."""

    def __init__(self):
        from leaderboard_agent import PursuitAgent

        self.inner = PursuitAgent()
        self.seen = []
        self.setups = 0

    def setup(self, conf):
        self.setups += 1
        self.conf = conf
        self.inner.setup(conf)

    def sensors(self):
        return self.inner.sensors() + [{"type": "sensor.camera.rgb", "id": "front", "x": 1.3, "y": 0.0,
                                        "z": 2.3, "width": 96, "height": 64, "fov": 90}]

    def run_step(self, input_data, timestamp):
        if len(self.seen) < 3:
            self.seen.append((timestamp, {k: v[1] for k, v in input_data.items()}))
        return self.inner.run_step(input_data, timestamp)


def test_a_python_agent_is_evaluated_with_the_sensors_it_asked_for(tmp_path):
    agent = Recorder()
    res = tat_sumo.evaluate(agent, route_ids=["0"], out=tmp_path, agent_config="my.yaml")
    rec = res["_checkpoint"]["records"]
    assert len(rec) == 1 and rec[0]["route_id"] == "RouteScenario_0"
    assert rec[0]["scores"]["score_route"] > 0
    assert agent.setups == 1 and agent.conf == "my.yaml"
    t0, data = agent.seen[0]
    assert set(data) == {"lidar", "speed", "front", "tat_sumo"}
    assert data["front"].shape == (64, 96, 4) and data["front"].dtype == np.uint8
    assert (data["front"][..., 3] == 255).all() and data["front"][..., :3].std() > 0
    assert data["lidar"].shape == (2, 256, 256) and data["lidar"].dtype == np.float32
    assert data["speed"] == {"speed": 0.0}
    assert data["tat_sumo"]["target_point"].shape == (2,)
    assert agent.seen[1][0] == pytest.approx(t0 + 0.05)
    with open(tmp_path / "provenance.json") as f:
        assert json.load(f)["agent"] == "python:test_evaluate.Recorder"
    assert (tmp_path / "route_0.png").is_file()


class Crashes:
    def sensors(self):
        return []

    def run_step(self, input_data, timestamp):
        if timestamp > 1.0:
            raise ZeroDivisionError("the agent's own bug")
        return tat_sumo.VehicleControl(throttle=0.5)


class NaNSteer:
    def run_step(self, input_data, timestamp):
        return {"steer": float("nan"), "throttle": 0.5, "brake": 0.0}


class WantsGps:
    def sensors(self):
        return [{"type": "sensor.other.gnss", "id": "gps"}]

    def run_step(self, input_data, timestamp):
        return (0.0, 0.0, 1.0)


def test_an_agents_exception_stops_the_evaluation_and_is_raised(tmp_path):
    with pytest.raises(ZeroDivisionError, match="the agent's own bug"):
        tat_sumo.evaluate(Crashes, route_ids=["0", "1"], out=tmp_path, jobs=2)
    # Nothing recorded for the routes it was driving; no SUMO left.
    assert not (tmp_path / "results.json").exists() or \
        json.load(open(tmp_path / "results.json"))["_checkpoint"]["records"] == []
    assert sumo_children() == []


def test_bad_agents_and_arguments_are_refused_clearly(tmp_path):
    with pytest.raises(ValueError, match="run_step's steer is nan"):
        tat_sumo.evaluate(NaNSteer(), route_ids=["0"], out=tmp_path / "nan")
    with pytest.raises(ValueError, match="sensor.other.gnss.*not simulated"):
        tat_sumo.evaluate(WantsGps(), route_ids=["0"], out=tmp_path / "gps")
    with pytest.raises(ValueError, match="pass the agent's class"):
        tat_sumo.evaluate(NaNSteer(), route_ids=["0"], out=tmp_path / "jobs", jobs=2)
    with pytest.raises(FileNotFoundError, match="no_such_routes.xml"):
        tat_sumo.evaluate(tat_sumo.agents.Expert(), routes="no_such_routes.xml", out=tmp_path / "x")
    with pytest.raises(ValueError, match="--shard"):
        tat_sumo.evaluate(tat_sumo.agents.Expert(), shard="3/2", out=tmp_path / "y")
    with pytest.raises(FileNotFoundError, match="no usable model"):
        tat_sumo.agents.TAT(model=tmp_path / "no-model")
    assert sumo_children() == []


EVAL_SCRIPT = textwrap.dedent("""
    import sys
    import tat_sumo
    print("start", flush=True)
    tat_sumo.evaluate(tat_sumo.agents.Expert(), route_ids=["0", "1", "2"], out=sys.argv[1])
""")


def test_ctrl_c_stops_an_evaluation_without_recording_the_routes_in_progress(tmp_path):
    p = subprocess.Popen([sys.executable, "-c", EVAL_SCRIPT, str(tmp_path)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        assert p.stdout.readline().strip() == "start"
        time.sleep(2.0)  # SUMO started, a route being driven
        running = sumo_children(p.pid)
        assert running, "a route is being driven"
        os.killpg(p.pid, signal.SIGINT)  # as a terminal's Ctrl-C
        out, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    assert "KeyboardInterrupt" in err and p.returncode != 0, err[-2000:]
    # SUMO got no Ctrl-C of its own: no route was recorded as a crash, and the routes
    # finished before are kept for resume=True.
    if (tmp_path / "results.json").exists():
        with open(tmp_path / "results.json") as f:
            records = json.load(f)["_checkpoint"]["records"]
        assert len(records) < 3
        assert all(r["status"] != "Failed - Simulation crashed" for r in records), records
    assert not any(pid_alive(pid) for pid in running)


def test_resume_continues_a_stopped_evaluation(tmp_path):
    first = tat_sumo.evaluate(tat_sumo.agents.Expert(), route_ids=["0"], out=tmp_path)
    (done,) = first["_checkpoint"]["records"]
    with pytest.raises(ValueError, match="--resume"):
        tat_sumo.evaluate(tat_sumo.agents.Expert(), route_ids=["0", "1"], out=tmp_path)
    both = tat_sumo.evaluate(tat_sumo.agents.Expert(), route_ids=["0", "1"], out=tmp_path, resume=True)
    records = both["_checkpoint"]["records"]
    assert [r["route_id"] for r in records] == ["RouteScenario_0", "RouteScenario_1"]
    assert records[0] == done, "route 0 was kept, not driven again"
    with pytest.raises(ValueError, match="another run"):
        tat_sumo.evaluate(tat_sumo.agents.Expert(), route_ids=["0", "1"], out=tmp_path, resume=True, seed=3)
