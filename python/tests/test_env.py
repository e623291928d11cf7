"""The Gymnasium environment: the API checker, the defaults, determinism, both action
kinds, the end of a route, the reward, bad input, and SUMO's lifetime."""

import gc
import os
import signal
import subprocess
import sys
import textwrap
import time

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import tat_sumo
from conftest import ROOT, pid_alive, sumo_children


def toward_target(obs, speed=4.0, n=4):
    """Waypoints 0.5 s apart towards the target point (ego frame)."""
    t = obs["target_point"].astype(np.float64)
    d = t / max(np.linalg.norm(t), 1e-6)
    return np.array([d * speed * 0.5 * k for k in range(1, n + 1)], np.float32)


def test_passes_gymnasiums_env_checker():
    # Made by gymnasium.make, so the checker also makes it with render_mode="rgb_array"
    # and checks close() twice.
    env = gymnasium.make("tat_sumo/Route-v0").unwrapped
    try:
        check_env(env)
    finally:
        env.close()
    gc.collect()
    assert sumo_children() == []


def test_make_with_no_arguments_drives_town05s_first_short_route():
    env = gymnasium.make("tat_sumo/Route-v0")
    try:
        u = env.unwrapped
        assert (u.route_id, u.route_index) == ("0", 0)
        obs, info = env.reset(seed=0)
        assert set(obs) == {"camera", "lidar", "target_point", "command", "speed"}
        assert obs["camera"].shape == (256, 256, 3) and obs["camera"].dtype == np.uint8
        assert obs["lidar"].shape == (2, 256, 256) and obs["lidar"].dtype == np.float32
        assert obs["camera"].std() > 0, "the camera sees something"
        assert env.observation_space.contains(obs)
        assert info["route_completion"] == 0.0 and info["infractions"] == []
        t0 = info["time"]
        obs, r, term, trunc, info = env.step(np.array([0.0, 0.5, 0.0], np.float32))
        assert env.observation_space.contains(obs) and not (term or trunc)
        assert info["tick"] == 1 and info["time"] == pytest.approx(t0 + 0.05)
    finally:
        env.close()


def test_the_rig_is_the_callers():
    env = tat_sumo.DrivingEnv(rig="tat-ct")
    try:
        obs, _ = env.reset(seed=1)
        assert obs["camera"].shape == (128, 128, 3)
        assert obs["lidar"].shape == (2, 128, 128)
    finally:
        env.close()
    with pytest.raises(ValueError, match="unknown field"):
        tat_sumo.DrivingEnv(rig={"camera": {"width": 64, "colour": 3}})


def test_reset_with_a_seed_repeats_the_episode_bit_for_bit():
    env = tat_sumo.DrivingEnv(sensors=("lidar",))
    actions = [np.array([0.1 * np.sin(k / 5), 0.6, 0.0], np.float32) for k in range(40)]

    def run(seed):
        obs, info = env.reset(seed=seed)
        seen = [obs["lidar"].tobytes(), obs["target_point"].tobytes()]
        for a in actions:
            obs, r, term, trunc, info = env.step(a)
            seen += [obs["lidar"].tobytes(), obs["speed"].tobytes(), repr(r), repr(info["ego_pose"])]
        return seen

    try:
        first = run(5)
        assert run(5) == first
        assert run(6) != first, "another seed, other traffic"
    finally:
        env.close()


def test_waypoints_are_driven_by_the_pid_controller():
    env = tat_sumo.DrivingEnv(action="waypoints", sensors=(), traffic=False, events_per_km=0)
    try:
        assert env.action_space.shape == (4, 2)
        obs, _ = env.reset(seed=0)
        for _ in range(120):
            obs, r, term, trunc, info = env.step(toward_target(obs))
            assert not (term or trunc)
        assert 2.0 < obs["speed"][0] < 6.0, obs["speed"]
        assert info["route_completion"] > 0
    finally:
        env.close()


def test_a_route_ends_as_the_leaderboard_ends_it_and_the_rewards_add_up():
    env = tat_sumo.DrivingEnv(sensors=(), traffic=False, events_per_km=0)
    try:
        env.reset(seed=0)
        total, steps = 0.0, 0
        while True:
            obs, r, term, trunc, info = env.step([0.0, 0.0, 1.0])
            total += r
            steps += 1
            if term or trunc:
                break
        # Standing still on a short route: its time runs out (truncated), nothing driven.
        assert (term, trunc) == (False, True)
        assert info["status"] == "Failed - Agent timed out"
        assert info["record"]["status"] == info["status"]
        assert steps * 0.05 == pytest.approx(env.timeout_s, abs=0.2)
        expected = info["route_completion"] / 100 - sum(1 - i["penalty"] for i in info["infractions"])
        assert total == pytest.approx(expected)
        with pytest.raises(RuntimeError, match="reset"):
            env.step([0.0, 0.0, 1.0])
    finally:
        env.close()


def test_completing_the_route_terminates_with_reward_one():
    env = tat_sumo.DrivingEnv(action="waypoints", sensors=(), traffic=False, events_per_km=0)
    try:
        obs, _ = env.reset(seed=0)
        total = 0.0
        for _ in range(5000):
            obs, r, term, trunc, info = env.step(toward_target(obs, speed=6.0))
            total += r
            if term or trunc:
                break
        assert info["status"] == "Completed", info["status"]
        assert (term, trunc) == (True, False)
        assert info["route_completion"] == 100.0
        expected = 1.0 - sum(1 - i["penalty"] for i in info["infractions"])
        assert total == pytest.approx(expected)
    finally:
        env.close()


def test_bad_input_raises_clear_python_exceptions():
    with pytest.raises(FileNotFoundError, match="no_such_routes.xml"):
        tat_sumo.DrivingEnv(routes="no_such_routes.xml")
    with pytest.raises(ValueError, match="no route with id"):
        tat_sumo.DrivingEnv(route="no-such-id", sensors=())
    with pytest.raises(ValueError, match="past its end"):
        tat_sumo.DrivingEnv(route=999, sensors=())
    with pytest.raises(ValueError, match="action"):
        tat_sumo.DrivingEnv(action="teleport")
    env = tat_sumo.DrivingEnv(sensors=(), traffic=False)
    try:
        with pytest.raises(RuntimeError, match="reset"):
            env.step([0.0, 0.5, 0.0])
        env.reset(seed=0)
        with pytest.raises(ValueError, match=r"shape \(2,\)"):
            env.step([0.0, 0.5])
        with pytest.raises(ValueError, match="non-finite"):
            env.step([float("nan"), 0.5, 0.0])
        with pytest.raises(ValueError, match="not an array of numbers"):
            env.step(["left", "fast", "no"])
        # Still usable after refused actions.
        obs, r, term, trunc, info = env.step([0.0, 0.5, 0.0])
        assert info["tick"] == 1
    finally:
        env.close()


def test_close_and_garbage_collection_end_sumo():
    env = tat_sumo.DrivingEnv(sensors=(), traffic=False)
    env.reset(seed=0)
    running = sumo_children()
    assert len(running) == 1
    env.close()
    assert not pid_alive(running[0]) and sumo_children() == []
    env.reset(seed=1)
    running = sumo_children()
    assert len(running) == 1
    del env
    gc.collect()
    assert not pid_alive(running[0]) and sumo_children() == []


CTRL_C_SCRIPT = textwrap.dedent("""
    import sys
    sys.path.insert(0, sys.argv[1])
    import tat_sumo
    from conftest import sumo_children
    env = tat_sumo.DrivingEnv(sensors=("lidar",), traffic=False)
    env.reset(seed=0)
    print("ready", sumo_children()[0], flush=True)
    try:
        while True:
            obs, r, term, trunc, info = env.step([0.0, 0.2, 0.0])
            if term or trunc:
                env.reset()
    except KeyboardInterrupt:
        print("interrupted", len(sumo_children()), flush=True)
        raise
""")


@pytest.mark.parametrize("to", ["group", "process"])
def test_ctrl_c_ends_sumo_with_the_episode(to):
    """A terminal's Ctrl-C (SIGINT to the foreground group) and a SIGINT to the Python
    process alone (SUMO gets none, so only the env can end it) both end SUMO before the
    KeyboardInterrupt reaches the script."""
    tests = os.path.dirname(os.path.abspath(__file__))
    p = subprocess.Popen([sys.executable, "-c", CTRL_C_SCRIPT, tests], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        first = p.stdout.readline().split()
        assert first[0] == "ready", p.stderr.read()
        sumo = int(first[1])
        assert pid_alive(sumo)
        time.sleep(1.0)  # into its loop of steps
        if to == "group":
            os.killpg(p.pid, signal.SIGINT)
        else:
            os.kill(p.pid, signal.SIGINT)
        out, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    # SUMO had ended when the interrupt reached the script, not only with the process.
    assert out.split() == ["interrupted", "0"], (out, err)
    assert "KeyboardInterrupt" in err and p.returncode != 0
    assert not pid_alive(sumo)
