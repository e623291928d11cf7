"""Training data and weights for PyTorch users: a collected dataset's frames as numpy
arrays rendered on demand with the training augmentation, and model weights round-
tripped through safetensors/numpy (no torch) into the model and the agent."""

import json
import os
import shutil

import numpy as np
import pytest
from safetensors.numpy import load_file, save_file

import tat_sumo
from conftest import ROOT, first_routes, run_cli

SHIPPED = os.path.join(ROOT, "models", "tat-ct")


@pytest.fixture(scope="module")
def dataset(cli, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ds")
    routes = first_routes("routes/town02_short.xml", 1, tmp / "one.xml")
    out = tmp / "ds"
    run_cli(cli, "collect", "--routes", routes, "--vehicles", "20", "--pedestrians", "10", "--out", str(out))
    return str(out)


def test_frames_are_rendered_on_demand_with_the_training_augmentation(dataset):
    plain = tat_sumo.Frames(dataset, split="train", augment=False, image_px=128, bev_px=128,
                            validation_share=0.0)
    aug = tat_sumo.Frames(dataset, split="train", augment=True, seed=7, image_px=128, bev_px=128,
                          validation_share=0.0, augment_prob=1.0)
    assert len(plain) == len(aug) > 20
    x = plain[3]
    assert x["image"].shape == (3, 128, 128) and x["image"].dtype == np.float32
    assert 0.0 <= x["image"].min() and x["image"].max() <= 1.0 and x["image"].std() > 0
    assert x["lidar"].shape == (2, 128, 128) and x["waypoints"].shape == (4, 2)
    assert 1 <= x["command"] <= 6 and x["target_point"].shape == (2,)
    # The same item twice: the same bytes; the expert drove forwards.
    assert plain[3]["image"].tobytes() == x["image"].tobytes()
    assert (np.diff(x["waypoints"][:, 0]) >= -1e-3).all()
    # Moved before rendering: other pixels, the targets re-expressed in the moved frame
    # (their distance from the moved ego changes, their spacing does not).
    y = aug[3]
    assert y["image"].tobytes() != x["image"].tobytes()
    assert not np.allclose(y["waypoints"], x["waypoints"])
    assert np.allclose(np.linalg.norm(np.diff(y["waypoints"], axis=0), axis=1),
                       np.linalg.norm(np.diff(x["waypoints"], axis=0), axis=1), atol=1e-4)
    assert aug[3]["image"].tobytes() == y["image"].tobytes(), "seeded: the same move again"
    aug.set_epoch(1)
    assert aug[3]["image"].tobytes() != y["image"].tobytes(), "another epoch, another move"
    with pytest.raises(IndexError):
        plain[len(plain)]
    with pytest.raises(FileNotFoundError):
        tat_sumo.Frames("/no/such/dataset")
    with pytest.raises(ValueError, match="split"):
        tat_sumo.Frames(dataset, split="test")


def inputs(model, seed=0):
    rng = np.random.default_rng(seed)
    c = model.config
    img = rng.random((3, c["image"]["height"], c["image"]["width"]), np.float32)
    lid = (rng.random((2, c["lidar"]["height"], c["lidar"]["width"])) < 0.05).astype(np.float32)
    return dict(image=img, lidar=lid, target_point=(12.0, -1.5), command=4, speed=3.0)


def copy_model(dst, tensors):
    os.makedirs(dst, exist_ok=True)
    for f in ("config.json", "rig.json"):
        shutil.copy(os.path.join(SHIPPED, f), dst)
    save_file(tensors, os.path.join(dst, "model.safetensors"))
    return str(dst)


def test_weights_round_trip_through_numpy_safetensors(tmp_path):
    shipped = load_file(os.path.join(SHIPPED, "model.safetensors"))
    assert len(shipped) > 100 and any(k.endswith(".running_var") for k in shipped)
    # As a PyTorch export would write them: float32, plus batch norms' counters.
    as_f32 = {k: v.astype(np.float32) for k, v in shipped.items()}
    exported = dict(as_f32)
    for k in [k for k in as_f32 if k.endswith(".running_var")]:
        exported[k[: -len("running_var")] + "num_batches_tracked"] = np.array(10, np.int64)
    same = copy_model(tmp_path / "same", exported)
    ref, copy = tat_sumo.Model(SHIPPED), tat_sumo.Model(same)
    x = inputs(ref)
    a = ref.forward(**x)
    assert a.shape == (4, 2) and np.isfinite(a).all()
    assert np.array_equal(copy.forward(**x), a), "f16 -> f32 is exact: the same outputs"
    # A changed tensor changes the outputs: the file's values are what drives.
    head = "head.layers.2.bias"  # the waypoint head's last layer, (2,)
    assert as_f32[head].shape == (2,)
    changed = dict(as_f32)
    changed[head] = changed[head] + 0.5
    b = tat_sumo.Model(copy_model(tmp_path / "changed", changed)).forward(**x)
    assert not np.allclose(a, b)
    # The folder drives as --agent tat-ct --model DIR (loaded, rig checked).
    agent = tat_sumo.agents.TAT(model=same)
    assert agent.argv() == ["--agent", "tat-ct", "--model", same]
    # Names and shapes are checked, and said.
    missing = dict(as_f32)
    gone = sorted(missing)[0]
    del missing[gone]
    with pytest.raises(ValueError, match=gone.replace(".", r"\.")):
        tat_sumo.Model(copy_model(tmp_path / "missing", missing))
    wrong = dict(as_f32)
    wrong[head] = np.zeros(wrong[head].shape[0] + 1, np.float32)
    with pytest.raises(ValueError, match=head.replace(".", r"\.")):
        tat_sumo.agents.TAT(model=copy_model(tmp_path / "wrong", wrong))
    with pytest.raises(ValueError, match="image: shape"):
        ref.forward(**{**x, "image": x["image"][:, :10]})


def test_weights_rewritten_by_numpy_drive_the_route_as_the_shipped_ones(tmp_path):
    """`--agent tat-ct --model DIR` with the shipped weights and with the same weights
    read and rewritten (float32) by safetensors.numpy: the same drive, record for
    record."""
    as_f32 = {k: v.astype(np.float32) for k, v in load_file(os.path.join(SHIPPED, "model.safetensors")).items()}
    rewritten = copy_model(tmp_path / "rewritten", as_f32)
    kw = dict(route_ids=["0"], vehicles=20, pedestrians=10)
    a = tat_sumo.evaluate(tat_sumo.agents.TAT(model=SHIPPED), out=tmp_path / "shipped", **kw)
    b = tat_sumo.evaluate(tat_sumo.agents.TAT(model=rewritten), out=tmp_path / "numpy", **kw)
    from test_evaluate import blank_wall_clock

    assert a["_checkpoint"]["records"][0]["meta"]["duration_game"] > 5
    assert blank_wall_clock(a) == blank_wall_clock(b)
    with open(tmp_path / "numpy" / "provenance.json") as f:
        p = json.load(f)
    assert p["agent"] == "tat-ct" and p["model_sha256"]
