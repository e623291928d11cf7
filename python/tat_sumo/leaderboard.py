"""Leaderboard-style evaluation of your own agent: :func:`evaluate`.

The agent has the CARLA leaderboard's shape::

    class MyAgent:
        def setup(self, path_to_conf_file): ...          # once per route, before it
        def sensors(self): return [{"type": "sensor.camera.rgb", "id": "rgb",
                                    "x": 1.3, "y": 0.0, "z": 2.3,
                                    "width": 256, "height": 256, "fov": 100}, ...]
        def run_step(self, input_data, timestamp): return tat_sumo.VehicleControl(...)

``evaluate`` drives it over a route file with ``tat-sumo eval``'s own batch runner and
writes the same results.json (the leaderboard's checkpoint layout), summary.md,
provenance.json and route PNGs. Pass the class (a new agent per route, as the
leaderboard makes one; needed for ``jobs > 1``) or one instance (``setup`` is called
again at the start of every route).

Sensors tat-sumo simulates (``sensors()`` entries; others are refused by name):

- ``sensor.camera.rgb`` (one): ``width``, ``height``, ``fov`` (degrees), mount ``x``,
  ``y``, ``z`` (metres, CARLA's vehicle frame: y to the right). ``input_data[id]`` is
  ``(frame, uint8 array (height, width, 4))`` in BGRA, as CARLA delivers it.
- ``sensor.lidar.ray_cast``: the leaderboard's LiDAR (64 channels, 85 m) at ``x``,
  ``y``, ``z``, delivered as tat-sumo's BEV histogram, ``(frame, float32 (2, H, W))``
  (ground hits, the rest; 32 m ahead, 16 m each side) — not as a point list.
- ``sensor.speedometer``: ``(frame, {"speed": m/s})``.

Always in ``input_data``: ``"tat_sumo": (frame, {"target_point": float32 (2,),
"command": int})``, the route planner's next target point in the ego frame (x forward,
**y right**, metres, as in CARLA) and CARLA's command (1 left, 2 right, 3 straight, 4
follow the lane, 5/6 change lane left/right, -1 none): what a leaderboard agent
computes from ``set_global_plan`` and its GPS, given directly (``set_global_plan``,
GPS and IMU are not simulated).

``run_step`` returns a control in CARLA's convention: an object with ``steer``
(positive to the **right**), ``throttle``, ``brake`` attributes (a
:class:`VehicleControl`, a ``carla.VehicleControl``), a dict with those keys, or a
sequence of three numbers. tat-sumo's vehicle model brakes fully or not at all
(Transfuser's mapping: a brake under 0.05 is none, a throttle above the brake
cancels it). A non-finite or non-numeric value raises ``ValueError``.

An exception in the agent ends the evaluation: the routes in progress are not
recorded (the finished ones are; ``resume=True`` continues after a fix), SUMO is
stopped, and the agent's exception is raised from ``evaluate``. Ctrl-C does the same.
"""

import dataclasses
import json
import math
import os

import numpy as np

from . import _native
from ._paths import resolve
from .agents import BuiltinAgent

SUPPORTED_SENSORS = ("sensor.camera.rgb", "sensor.lidar.ray_cast", "sensor.speedometer")


@dataclasses.dataclass
class VehicleControl:
    """A control in CARLA's convention: steer in [-1, 1] positive to the right,
    throttle and brake in [0, 1]."""

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0


def _number(where, value):
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{where} is {value!r}; expected a number") from None
    if not math.isfinite(x):
        raise ValueError(f"{where} is {x}; expected a finite number")
    return x


def _control_values(control):
    """(steer, throttle, brake) of whatever run_step returned."""
    if isinstance(control, dict):
        missing = [k for k in ("steer", "throttle", "brake") if k not in control]
        if missing:
            raise ValueError(f"run_step returned a dict without {missing}")
        parts = (control["steer"], control["throttle"], control["brake"])
    elif all(hasattr(control, k) for k in ("steer", "throttle", "brake")):
        parts = (control.steer, control.throttle, control.brake)
    else:
        try:
            parts = tuple(control)
        except TypeError:
            raise ValueError(f"run_step returned {control!r}; expected a control with steer, "
                             "throttle, brake (VehicleControl, a dict or three numbers)") from None
        if len(parts) != 3:
            raise ValueError(f"run_step returned {len(parts)} values; expected 3: steer, throttle, brake")
    return tuple(_number(f"run_step's {k}", v) for k, v in zip(("steer", "throttle", "brake"), parts))


def _rig_for(sensor_list):
    """The tat-sumo rig (rig.json's schema) and the ids of a leaderboard sensors() list."""
    rig = json.loads(_native.default_rig_json())
    ids = {"camera": None, "lidar": None, "speed": None}
    if not isinstance(sensor_list, (list, tuple)):
        raise ValueError(f"sensors() returned {type(sensor_list).__name__}; expected a list of dicts")
    for k, s in enumerate(sensor_list):
        where = f"sensors()[{k}]"
        if not isinstance(s, dict):
            raise ValueError(f"{where} is {s!r}; expected a dict with 'type' and 'id'")
        kind, sid = s.get("type"), s.get("id")
        if not isinstance(sid, str) or not sid:
            raise ValueError(f"{where}: 'id' is {sid!r}; expected a name")
        default = rig["lidar" if kind == "sensor.lidar.ray_cast" else "camera"]["mount"]
        mount = [_number(f"{where}['{a}']", s.get(a, d)) for a, d in zip("xyz", default)]
        # CARLA's vehicle frame has y to the right; tat-sumo's ego frame to the left.
        mount[1] = -mount[1]
        if kind == "sensor.camera.rgb":
            if ids["camera"] is not None:
                raise ValueError(f"{where}: a second camera; tat-sumo simulates one front camera")
            w, h = s.get("width", 256), s.get("height", 256)
            for name, v in (("width", w), ("height", h)):
                if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= 4096:
                    raise ValueError(f"{where}['{name}'] is {v!r}; expected a whole number of pixels in 1-4096")
            fov = _number(f"{where}['fov']", s.get("fov", 100.0))
            if not 0.0 < fov < 180.0:
                raise ValueError(f"{where}['fov'] is {fov}; expected degrees in (0, 180)")
            rig["camera"].update(width=w, height=h, mount=mount,
                                 focal_px=w / (2.0 * math.tan(math.radians(fov) / 2.0)))
            ids["camera"] = sid
        elif kind == "sensor.lidar.ray_cast":
            if ids["lidar"] is not None:
                raise ValueError(f"{where}: a second LiDAR; tat-sumo simulates one")
            rig["lidar"]["mount"] = mount
            ids["lidar"] = sid
        elif kind == "sensor.speedometer":
            ids["speed"] = sid
        else:
            raise ValueError(f"{where}: type {kind!r} is not simulated by tat-sumo "
                             f"(it simulates {', '.join(SUPPORTED_SENSORS)})")
    return rig, ids


class _Adapter:
    """One route's Python side of a Python agent (the Rust side calls reset and step)."""

    def __init__(self, agent, is_class, config, ids):
        self._source, self._is_class, self._config, self._ids = agent, is_class, config, ids
        self.agent = None

    def reset(self, route_id):
        self.agent = self._source() if self._is_class else self._source
        setup = getattr(self.agent, "setup", None)
        if callable(setup):
            setup(self._config)

    def step(self, frame, timestamp, rgb, rgb_shape, bev, bev_shape, speed, target, command):
        data = {}
        ids = self._ids
        if ids["camera"] is not None:
            h, w = rgb_shape
            img = np.frombuffer(rgb, np.uint8).reshape(h, w, 3)
            bgra = np.empty((h, w, 4), np.uint8)
            bgra[..., 0], bgra[..., 1], bgra[..., 2], bgra[..., 3] = img[..., 2], img[..., 1], img[..., 0], 255
            data[ids["camera"]] = (frame, bgra)
        if ids["lidar"] is not None:
            r, c = bev_shape
            data[ids["lidar"]] = (frame, np.frombuffer(bev, np.float32).reshape(2, r, c).copy())
        if ids["speed"] is not None:
            data[ids["speed"]] = (frame, {"speed": speed})
        data["tat_sumo"] = (frame, {"target_point": np.array([target[0], -target[1]], np.float32),
                                    "command": int(command)})
        return _control_values(self.agent.run_step(data, timestamp))


def _agent_name(agent, is_class):
    cls = agent if is_class else type(agent)
    return f"python:{cls.__module__}.{cls.__qualname__}"


def evaluate(agent, routes="routes/town05_short.xml", out="out/python-eval", *, jobs=1,
             resume=False, force=False, net=None, seed=0, route_ids=None, shard=None,
             vehicles=None, pedestrians=None, traffic=True, events_per_km=4.0,
             agent_config="", carla_coords=False):
    """Evaluate ``agent`` over ``routes`` as ``tat-sumo eval`` does; returns results.json
    as a dict. The keywords are eval's flags (``route_ids`` is ``--route``, ``shard``
    is ``"I/N"``); ``agent_config`` is what ``setup`` receives. A built-in agent
    (:mod:`tat_sumo.agents`) runs wholly in Rust; a Python agent is called every tick."""
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs: {jobs!r}; expected a whole number of at least 1")
    argv = ["tat-sumo", "eval", "--routes", resolve(routes), "--out", os.fspath(out),
            "--jobs", str(jobs), "--seed", str(seed), "--events-per-km", repr(float(events_per_km))]
    if resume:
        argv.append("--resume")
    if force:
        argv.append("--force")
    if net is not None:
        argv += ["--net", str(net)]
    for r in route_ids or ():
        argv += ["--route", str(r)]
    if shard is not None:
        argv += ["--shard", str(shard)]
    if not traffic:
        argv.append("--no-traffic")
    if vehicles is not None:
        argv += ["--vehicles", str(vehicles)]
    if pedestrians is not None:
        argv += ["--pedestrians", str(pedestrians)]
    if carla_coords:
        argv.append("--carla-coords")
    if isinstance(agent, BuiltinAgent):
        path = _native.evaluate(argv + agent.argv())
    else:
        is_class = isinstance(agent, type)
        if not is_class and jobs > 1:
            raise ValueError("jobs > 1 drives routes at once: pass the agent's class (a new "
                             "agent per route), not one instance")
        probe = agent() if is_class else agent
        run_step = getattr(probe, "run_step", None)
        if not callable(run_step):
            raise ValueError(f"{type(probe).__name__} has no run_step(input_data, timestamp)")
        sensors = getattr(probe, "sensors", None)
        rig, ids = _rig_for(sensors() if callable(sensors) else [])
        path = _native.evaluate(
            argv,
            lambda: _Adapter(agent, is_class, agent_config, ids),
            _agent_name(agent, is_class),
            json.dumps(rig),
            camera=ids["camera"] is not None,
            lidar=ids["lidar"] is not None,
        )
    with open(path) as f:
        return json.load(f)
