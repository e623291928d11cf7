"""tat-sumo from Python: a Gymnasium environment on SUMO, leaderboard-style evaluation
of your own agent, and the training data and models as numpy.

Everything runs in tat-sumo's Rust library (the extension module ``tat_sumo._native``):
the same loop, sensors, criteria and results files as the ``tat-sumo`` command line.

- :class:`DrivingEnv` (registered as ``tat_sumo/Route-v0``): one route, stepped tick
  by tick (20 Hz), observations as numpy arrays, actions as controls or waypoints.
- :func:`evaluate`: a leaderboard-shaped agent (``setup``, ``sensors``, ``run_step``)
  or a built-in one (:mod:`tat_sumo.agents`) over a route file, writing results.json,
  summary.md and the route PNGs as ``tat-sumo eval`` does.
- :class:`Frames`: a collected dataset's frames rendered on demand with the training
  augmentation; :class:`Model`: a model folder (weights trained anywhere, under the
  candle model's parameter names) and its forward pass.

Conventions: the environment uses tat-sumo's ego frame (x forward, y left, metres)
and steer positive to the left; the leaderboard-style interface uses CARLA's (steer
positive to the right, y to the right), as a leaderboard agent expects.
"""

from . import _native
from ._native import SimulationError
from . import agents
from .data import Frames, Model
from .env import DrivingEnv
from .leaderboard import VehicleControl, evaluate


def project_root():
    """The tat-sumo checkout this package was built from (routes/, sumo-nets/, models/)."""
    return _native.project_root()


__version__ = _native.version()

__all__ = [
    "DrivingEnv",
    "Frames",
    "Model",
    "SimulationError",
    "VehicleControl",
    "agents",
    "evaluate",
    "project_root",
]


def _register():
    import gymnasium

    if "tat_sumo/Route-v0" not in gymnasium.registry:
        gymnasium.register(id="tat_sumo/Route-v0", entry_point="tat_sumo.env:DrivingEnv")


_register()
