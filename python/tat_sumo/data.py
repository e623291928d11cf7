"""Training data and models as numpy, for training elsewhere (PyTorch on a GPU).

:class:`Frames` is a map-style dataset (``len`` and ``[i]``; a
``torch.utils.data.Dataset`` in all but name, so ``DataLoader(Frames(...))`` works)
over the frames of datasets written by ``tat-sumo collect``: each item is rendered
when asked for, from the logged world, with the augmentation ``tat-sumo train`` uses
(the ego moved by a seeded turn and sideways shift before rendering, the targets
re-expressed in the moved frame). Item ``i`` of epoch ``e`` is augmented with the
seed ``seed ^ (e << 32) ^ i``, as the trainer seeds it, so the same samples come out
as in ``tat-sumo train --seed seed``.

:class:`Model` loads a model folder (``config.json``, ``model.safetensors``,
``rig.json``) — the shipped ones, or weights trained in PyTorch and saved with the
candle model's parameter names (``safetensors.numpy.save_file``; PyTorch's
``num_batches_tracked`` counters are ignored) — and runs the forward pass a neural
agent runs (batch norms folded). The same folder drives with
``tat-sumo eval --agent tat-ct --model DIR`` or ``evaluate(agents.TAT(model=DIR))``.
"""

import os

import numpy as np

from . import _native
from ._paths import resolve


class Frames:
    """The frames of collected datasets (``dirs``), rendered on demand.

    Items are dicts of numpy arrays: ``image`` float32 (3, H, W) RGB in [0, 1],
    ``lidar`` float32 (2, H, W) BEV, ``target_point`` float32 (2,) and ``waypoints``
    float32 (4, 2) in the ego frame (x forward, y left, metres; the expert's positions
    0.5-2 s later), ``command`` int64, ``speed`` float32, ``control`` float32 (3,)
    (the expert's steer in CARLA's sign, throttle, brake).
    """

    def __init__(self, dirs, split="train", *, augment=None, seed=0, image_px=256, bev_px=256,
                 augment_prob=0.5, augment_max_rotation_deg=10.0, augment_max_shift_m=1.0,
                 validation_share=0.1):
        if isinstance(dirs, (str, os.PathLike)):
            dirs = [dirs]
        self._set = _native.SampleSet([resolve(d) for d in dirs], split, image_px, bev_px,
                                      float(augment_prob), float(augment_max_rotation_deg),
                                      float(augment_max_shift_m), float(validation_share))
        self.augment = (split == "train") if augment is None else bool(augment)
        self.seed = int(seed)
        self.epoch = 0

    def set_epoch(self, epoch):
        """The epoch whose augmentation items get (as the trainer's epochs differ)."""
        self.epoch = int(epoch)

    @property
    def rig(self):
        """The rig items are rendered with (rig.json's schema)."""
        import json

        return json.loads(self._set.rig_json())

    def __len__(self):
        return len(self._set)

    def __getitem__(self, i):
        if isinstance(i, (int, np.integer)) and not isinstance(i, bool):
            i = int(i)
            if i < 0:
                i += len(self)
            if not 0 <= i < len(self):
                raise IndexError(f"item {i} of {len(self)}")
        else:
            raise TypeError(f"index {i!r}: expected an int")
        seed = (self.seed ^ (self.epoch << 32) ^ i) & (2**64 - 1) if self.augment else None
        s = self._set.sample(i, seed)
        return {
            "image": np.frombuffer(s["image"], np.float32).reshape(s["image_shape"]).copy(),
            "lidar": np.frombuffer(s["lidar"], np.float32).reshape(s["lidar_shape"]).copy(),
            "target_point": np.array(s["target_point"], np.float32),
            "waypoints": np.array(s["waypoints"], np.float32),
            "command": np.int64(s["command"]),
            "speed": np.float32(s["speed"]),
            "control": np.array(s["control"], np.float32),
            "route_id": s["route_id"],
            "tick": s["tick"],
        }


class Model:
    """A model folder, ready to infer (see the module docs)."""

    def __init__(self, dir):
        self.dir = resolve(dir)
        self._m = _native.Model(self.dir)
        import json

        self.config = json.loads(self._m.config_json())

    def forward(self, image, lidar=None, target_point=(0.0, 0.0), command=4, speed=0.0):
        """One sample: ``image`` float32 (3, H, W) in [0, 1], ``lidar`` float32 (2, H, W)
        (the config's sizes), ``target_point`` ego frame, ``command`` 1-6, ``speed`` m/s.
        Returns the waypoints, float32 (Z, 2) ego frame (CILRS: ``[[steer, throttle],
        [brake, speed]]``)."""
        img = np.ascontiguousarray(image, np.float32)
        h, w = self.config["image"]["height"], self.config["image"]["width"]
        if img.shape != (3, h, w):
            raise ValueError(f"image: shape {img.shape}; this model takes (3, {h}, {w})")
        lid = None
        if lidar is not None:
            lid = np.ascontiguousarray(lidar, np.float32)
            lc = self.config["lidar"]
            want = (lc["channels"], lc["height"], lc["width"])
            if lid.shape != want:
                raise ValueError(f"lidar: shape {lid.shape}; this model takes {want}")
            lid = lid.tobytes()
        tp = np.asarray(target_point, np.float64)
        if tp.shape != (2,) or not np.all(np.isfinite(tp)):
            raise ValueError(f"target_point: {target_point!r}; expected two finite numbers")
        out = self._m.forward(img.tobytes(), lid, (float(tp[0]), float(tp[1])), int(command),
                              float(speed))
        return np.array(out, np.float32)
