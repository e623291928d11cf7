"""``DrivingEnv``: one route of a route file as a Gymnasium environment.

Every step is one tick (0.05 s) of tat-sumo's own closed loop, in Rust: SUMO over
TraCI with the leaderboard's traffic and scripted events, the sensors synthesised from
the net and the actors, the leaderboard 1.0 criteria, the kinematic bicycle model.
``reset(seed=s)`` drives the episode ``tat-sumo eval --seed s`` drives for the same
route (traffic, events, SUMO seed).

Observations (a ``Dict``; only the sensors asked for are in it):

- ``camera``: uint8 ``(H, W, 3)`` RGB from the front camera of the rig;
- ``lidar``: float32 ``(2, H, W)`` LiDAR BEV histogram (channel 0 the ground hits,
  1 the rest; counts clipped at 5 and divided by 5, so in [0, 1]);
- ``target_point``: float32 ``(2,)``, the route planner's next target point in the ego
  frame (x forward, y left, metres);
- ``command``: CARLA's navigation command, 1 left, 2 right, 3 straight, 4 follow the
  lane, 5/6 change lane left/right;
- ``speed``: float32 ``(1,)``, m/s.

Actions (``action=`` when made):

- ``"control"``: float32 ``(steer, throttle, brake)``, steer in [-1, 1] positive to the
  **left**, throttle and brake in [0, 1] (values outside are clipped; Transfuser's
  mapping: a brake under 0.05 is none, a throttle above the brake cancels it, the
  vehicle model's brake is full or none);
- ``"waypoints"``: float32 ``(4, 2)`` ego-frame waypoints 0.5 s apart, driven by the
  project's PID controller (TAT.md's), as a neural agent's are.

Reward, per step: the route completion gained (a fraction: the whole route is 1.0)
minus, for each infraction registered in the step, one minus its leaderboard penalty
factor (pedestrian collision 0.5, vehicle 0.4, layout 0.35, red light 0.3, stop sign
0.2; leaving the route's lanes costs the share driven outside, counted when the route
ends; deviation, blocked and timeout end the route and cost nothing more).

The episode ends as the leaderboard ends the route: ``terminated`` when it is completed,
the ego deviated from the route or got blocked; ``truncated`` when the route's time ran
out. The last observation of an ended episode is the one before its end, repeated.
``info`` holds ``route_completion`` (percent), ``infractions`` (every one so far: kind,
message, time, location, penalty factor), ``driving_score`` (RC times the penalties so
far), ``tick``, ``time``, ``ego_pose`` and, at the end, ``status`` and ``record`` (the
route's results.json record).
"""

import json

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import _native
from ._paths import resolve

# CARLA's commands; VOID (-1, no plan left) is shown as LANEFOLLOW, as the agents do.
_LANEFOLLOW = 4

# Bounds of the observation's numbers (never reached while a route runs: a target
# point is tens of metres ahead, and a route ends once the ego is 30 m off it).
_TARGET_MAX_M = 1000.0
_SPEED_MAX = 100.0

# Every other status ("Completed", deviated, blocked) terminates the episode.
_TRUNCATED = {"Failed - Agent timed out", "Failed"}


def _rig_json(rig):
    """``rig``: None (the default rig), a dict (rig.json's schema), a path to a rig.json
    or to a model folder holding one, or a shipped model's name (``"tat-ct"``)."""
    if rig is None:
        return None
    if isinstance(rig, dict):
        return json.dumps(rig)
    import os

    path = os.fspath(rig)
    for cand in (path, os.path.join(path, "rig.json"),
                 os.path.join(_native.project_root(), "models", path, "rig.json")):
        if os.path.isfile(cand):
            with open(cand) as f:
                return f.read()
    raise FileNotFoundError(f"rig: no rig.json at {path!r} (a dict, a rig.json, a model folder or a shipped model's name)")


class DrivingEnv(gym.Env):
    """One route of a route file, stepped tick by tick (see the module docs).

    Args:
        net: a town name (``"town05"``) or a ``.net.xml`` path; default the ``town`` of
            the route file's first route.
        routes: a leaderboard route file (default ``routes/town05_short.xml``).
        route: the route's position in the file (int) or its id (str); default 0.
        action: ``"control"`` or ``"waypoints"``.
        rig: the sensor rig (see ``_rig_json``); default tat-sumo's default rig.
        sensors: which of ``"camera"``, ``"lidar"`` are rendered and observed.
        vehicles, pedestrians, traffic: background traffic (default the leaderboard's
            density for the net, as ``eval``); ``traffic=False`` for an empty town.
        events_per_km: scripted events on routes whose file pins none (as ``eval``).
        waypoints: how many waypoints a ``"waypoints"`` action holds.
        render_mode: ``"rgb_array"`` returns the camera image.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, net=None, routes="routes/town05_short.xml", route=0, action="control",
                 rig=None, sensors=("camera", "lidar"), vehicles=None, pedestrians=None,
                 traffic=True, events_per_km=4.0, waypoints=4, render_mode=None,
                 carla_coords=False):
        if action not in ("control", "waypoints"):
            raise ValueError(f"action: {action!r}; expected 'control' or 'waypoints'")
        sensors = tuple(sensors)
        unknown = [s for s in sensors if s not in ("camera", "lidar")]
        if unknown:
            raise ValueError(f"sensors: {unknown!r} unknown; expected 'camera' and/or 'lidar'")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: {render_mode!r}; expected None or 'rgb_array'")
        if render_mode == "rgb_array" and "camera" not in sensors:
            raise ValueError("render_mode 'rgb_array' shows the camera: add 'camera' to sensors")
        if isinstance(waypoints, bool) or not isinstance(waypoints, int) or waypoints < 1:
            raise ValueError(f"waypoints: {waypoints!r}; expected a whole number of at least 1")
        kwargs = dict(net=None if net is None else str(net), rig_json=_rig_json(rig),
                      camera="camera" in sensors, lidar="lidar" in sensors,
                      vehicles=vehicles, pedestrians=pedestrians, no_traffic=not traffic,
                      events_per_km=float(events_per_km), carla_coords=bool(carla_coords))
        if isinstance(route, str):
            kwargs["route_id"] = route
        elif isinstance(route, (int, np.integer)) and not isinstance(route, bool) and route >= 0:
            kwargs["route_index"] = int(route)
        else:
            raise ValueError(f"route: {route!r}; expected a position (int >= 0) or a route id (str)")
        self._env = _native.Env(resolve(routes), **kwargs)
        self.render_mode = render_mode
        self.action_kind = action
        self.n_waypoints = waypoints
        (ch, cw), (br, bc) = self._env.shapes
        obs = {}
        if "camera" in sensors:
            obs["camera"] = spaces.Box(0, 255, (ch, cw, 3), np.uint8)
        if "lidar" in sensors:
            obs["lidar"] = spaces.Box(0.0, 1.0, (2, br, bc), np.float32)
        obs["target_point"] = spaces.Box(-_TARGET_MAX_M, _TARGET_MAX_M, (2,), np.float32)
        obs["command"] = spaces.Discrete(6, start=1)
        obs["speed"] = spaces.Box(0.0, _SPEED_MAX, (1,), np.float32)
        self.observation_space = spaces.Dict(obs)
        if action == "control":
            self.action_space = spaces.Box(np.array([-1, 0, 0], np.float32),
                                           np.array([1, 1, 1], np.float32), dtype=np.float32)
        else:
            self.action_space = spaces.Box(-50.0, 50.0, (waypoints, 2), np.float32)
        self._shapes = ((ch, cw), (br, bc))
        self._last_obs = None
        self._rc = 0.0
        self._n_infractions = 0
        self._ended = True
        self.route_id, self.route_index, self.route_length_m, self.timeout_s = self._env.route

    # -- observations -------------------------------------------------------------

    def _obs(self, v):
        (ch, cw), (br, bc) = self._shapes
        obs = {}
        if "camera" in self.observation_space.spaces:
            # Fresh bytearrays from Rust: wrapped, not copied (writable, never shared).
            obs["camera"] = np.frombuffer(v["camera"], np.uint8).reshape(ch, cw, 3)
        if "lidar" in self.observation_space.spaces:
            obs["lidar"] = np.frombuffer(v["lidar"], np.float32).reshape(2, br, bc)
        obs["target_point"] = np.clip(np.array(v["target"], np.float32), -_TARGET_MAX_M, _TARGET_MAX_M)
        cmd = v["command"]
        obs["command"] = np.int64(cmd if 1 <= cmd <= 6 else _LANEFOLLOW)
        obs["speed"] = np.array([min(max(v["speed"], 0.0), _SPEED_MAX)], np.float32)
        return obs

    @staticmethod
    def _driving_score(rc, infractions):
        ds = rc
        for i in infractions:
            ds *= i["penalty"]
        return ds

    def _info(self, v):
        return {
            "route_completion": v["route_completion"],
            "infractions": v["infractions"],
            "driving_score": self._driving_score(v["route_completion"], v["infractions"]),
            "tick": v["tick"],
            "time": v["time"],
            "ego_pose": v["ego"],
            "status": None,
        }

    def _reward(self, rc, infractions):
        new = infractions[self._n_infractions:]
        r = (rc - self._rc) / 100.0 - sum(1.0 - i["penalty"] for i in new)
        self._rc, self._n_infractions = rc, len(infractions)
        return float(r)

    # -- the Gymnasium API --------------------------------------------------------

    def reset(self, *, seed=None, options=None):
        try:
            return self._reset(seed, options)
        except KeyboardInterrupt:
            self.close()
            raise

    def step(self, action):
        try:
            return self._step(action)
        except KeyboardInterrupt:
            # Ctrl-C ends the episode and its SUMO before it reaches the caller.
            self.close()
            raise

    def _reset(self, seed, options):
        super().reset(seed=seed)
        if seed is None:
            seed = int(self.np_random.integers(0, 2**31 - 1))
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"seed: {seed!r}; expected a whole number >= 0")
        v = self._env.reset(int(seed))
        self._rc, self._n_infractions, self._ended = 0.0, 0, False
        self._rc = v["route_completion"]
        self._n_infractions = len(v["infractions"])
        self._last_obs = self._obs(v)
        return self._last_obs, self._info(v)

    def _step(self, action):
        if self._ended:
            raise RuntimeError("step() without a running episode: call reset() first")
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise ValueError(f"action: {action!r} is not an array of numbers ({e})") from None
        if self.action_kind == "control":
            if a.shape != (3,):
                raise ValueError(f"action: shape {a.shape}; expected (3,): steer, throttle, brake")
            if not np.all(np.isfinite(a)):
                raise ValueError(f"action: {a.tolist()} holds a non-finite value; "
                                 "expected finite steer, throttle, brake")
            ended, d = self._env.step_control(float(a[0]), float(a[1]), float(a[2]))
        else:
            if a.shape != (self.n_waypoints, 2):
                raise ValueError(f"action: shape {a.shape}; expected ({self.n_waypoints}, 2) "
                                 "ego-frame waypoints")
            if not np.all(np.isfinite(a)):
                raise ValueError("action: a waypoint holds a non-finite value")
            ended, d = self._env.step_waypoints([(float(x), float(y)) for x, y in a])
        if not ended:
            reward = self._reward(d["route_completion"], d["infractions"])
            self._last_obs = self._obs(d)
            return self._last_obs, reward, False, False, self._info(d)
        self._ended = True
        status = d["status"]
        if status == "Failed - Simulation crashed":
            raise _native.SimulationError(f"route {self.route_id}: SUMO failed mid-route")
        reward = self._reward(d["route_completion"], d["infractions"])
        info = {
            "route_completion": d["route_completion"],
            "infractions": d["infractions"],
            "driving_score": d["driving_score"],
            "status": status,
            "record": json.loads(d["record_json"]),
            "stages_ms": d["stages_ms"],
            "ticks": d["ticks"],
        }
        terminated = status not in _TRUNCATED
        return self._last_obs, reward, terminated, not terminated, info

    def render(self):
        if self.render_mode == "rgb_array" and self._last_obs is not None:
            return self._last_obs["camera"]
        return None

    def replay(self, seed, controls):
        """Drive the episode seeded ``seed`` in the Rust loop alone with ``controls``
        (a ``(steer, throttle, brake)`` per tick, as ``step`` takes them; then it
        brakes): the speed comparison's Rust side. Returns (outcome dict, wall s)."""
        return self._env.replay(int(seed), [tuple(map(float, c)) for c in controls])

    def close(self):
        """End the episode now: SUMO is killed and reaped before this returns."""
        self._env.close()
        self._ended = True
