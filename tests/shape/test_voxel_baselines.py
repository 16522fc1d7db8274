"""The 3-D CNN completion baselines (``shape/voxel_baselines.py``): grids, voxelisation, training,
MC dropout, weights files."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch
import trimesh

from dexfg_framework.errors import DexfgError
from dexfg_framework.objects.scan import SensorNoise, scan_view
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.evaluate import completion_metrics
from dexfg_framework.shape.voxel_baselines import (BASELINES, VoxelNetConfig, VoxelViews, complete_voxels, grid_frame,
                                                   load_voxel_net, save_voxel_net, train_voxel_net, view_example,
                                                   voxel_mesh, voxelise_mesh, voxelise_points)

#: a small completer for the tests
TINY = VoxelNetConfig("tiny", 16, channels=(4, 8, 8), hidden=(64,), dropout=0.3, mc_samples=4)


def test_grid_frame_puts_the_cloud_in_front_and_room_behind():
    pts = np.random.default_rng(0).uniform([-0.05, -0.02, 0.50], [0.05, 0.02, 0.53], (500, 3))
    f = grid_frame(pts, 32)
    side = f.cell * 32
    assert side == pytest.approx(1.5 * np.ptp(np.percentile(pts, [2, 98], axis=0), axis=0).max())
    lo, hi = f.origin, f.origin + side
    assert (pts.min(0) > lo - 1e-3).all() and pts[:, :2].max() < hi[0] + 1e-3
    # the nearest point is 15 % of the side behind the grid's front; most of the cube is behind the cloud
    assert np.percentile(pts[:, 2], 2) - lo[2] == pytest.approx(0.15 * side)
    occ = voxelise_points(pts, f)
    assert occ.sum() > 0 and occ[:, :, 20:].sum() == 0  # nothing beyond the visible depth


def test_voxelised_box_has_its_volume_and_meshes_back():
    box = trimesh.creation.box((0.06, 0.04, 0.08))
    box.apply_translation((0.0, 0.0, 0.55))
    f = grid_frame(box.vertices, 32, grid_scale=1.25, front=0.1)
    occ = voxelise_mesh(box, f)
    inside = box.contains(f.centres()).reshape(occ.shape)
    assert (occ | ~inside).all()  # every voxel centred inside is occupied (filled, not only the shell)
    # binvox-style: the surface's voxels too, so at most one layer more than the box
    assert inside.sum() < occ.sum() < (0.06 / f.cell + 2) * (0.04 / f.cell + 2) * (0.08 / f.cell + 2)
    mesh = voxel_mesh(occ.astype(np.float32), f)
    assert mesh is not None and mesh.is_watertight
    assert completion_metrics(mesh, box)["iou"] > 0.7
    assert voxel_mesh(np.zeros((32,) * 3, np.float32), f) is None


def test_view_example_sees_one_side_and_the_truth_whole():
    obj = get_registry(load_entrypoints=False).category("spray_bottle").instance(0)
    scan = scan_view(obj.mesh, 0, 0, noise=SensorNoise.clean())
    frame, x, y = view_example(obj.mesh, scan, BASELINES["varley2017"])
    assert x.shape == y.shape == (32, 32, 32)
    assert y[x].mean() > 0.9  # what the camera saw lies in the true grid
    assert y.sum() > 3 * x.sum()  # the truth holds what the camera did not see


def _toy_views(n: int = 24, seed: int = 0) -> VoxelViews:
    """Boxes of random size, seen from the front: input their front faces, target them whole."""
    rng = np.random.default_rng(seed)
    xs, ys = [], []
    for _ in range(n):
        y = np.zeros((16,) * 3, bool)
        a, b, d = rng.integers(4, 10, 3)
        y[2:2 + a, 3:3 + b, 2:2 + d] = True
        x = np.zeros_like(y)
        x[2:2 + a, 3:3 + b, 2] = True
        xs.append(x)
        ys.append(y)
    return VoxelViews(16, np.stack(xs), np.stack(ys))


def test_training_lowers_the_loss_and_is_seeded():
    data = _toy_views()
    a = train_voxel_net(TINY, data, steps=150, batch=8, lr=3e-3, seed=0)
    first, last = a.info["history"][0]["loss"], a.info["history"][-1]["loss"]
    assert last < 0.6 * first
    b = train_voxel_net(TINY, data, steps=150, batch=8, lr=3e-3, seed=0)
    assert all(torch.equal(p, q) for p, q in zip(a.net.state_dict().values(), b.net.state_dict().values()))
    with pytest.raises(DexfgError, match="16\\^3"):
        train_voxel_net(replace(TINY, resolution=24), data, steps=1)


def test_mc_dropout_samples_differ_and_repeat_under_a_seed(tmp_path):
    trained = train_voxel_net(TINY, _toy_views(), steps=60, batch=8, seed=0)
    pts = np.random.default_rng(1).uniform([-0.03, -0.03, 0.5], [0.03, 0.03, 0.51], (400, 3))
    one = complete_voxels(trained.net, pts, seed=3)
    again = complete_voxels(trained.net, pts, seed=3)
    assert np.array_equal(one.probability, again.probability)
    assert one.std.max() > 0  # the passes differ: dropout is on at inference
    single = complete_voxels(trained.net, pts, seed=3, mc_samples=1)
    assert single.std.max() == 0
    assert not trained.net.training  # completing leaves the network as it found it
    # weights round-trip, and a truncated file is refused by name
    path = save_voxel_net(tmp_path / "tiny.safetensors", trained, {"command": "test"})
    back = load_voxel_net(path)
    assert back.net.cfg == TINY and back.info["command"] == "test"
    assert np.array_equal(complete_voxels(back.net, pts, seed=3).probability, one.probability)
    data = path.read_bytes()
    bad = tmp_path / "cut.safetensors"
    bad.write_bytes(data[: len(data) // 2])
    with pytest.raises(DexfgError, match="cut.safetensors"):
        load_voxel_net(bad)
