"""Shape completion from a partial cloud (``shape/complete.py``), its metrics and ``dexfg complete``."""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
import torch
import trimesh

from support import run_dexfg
from dexfg_framework.objects.cloud import write_cloud
from dexfg_framework.objects.scan import SensorNoise, scan_view
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.complete import CompletionConfig, complete_shape, estimate_normals, icp_hypotheses
from dexfg_framework.shape.evaluate import completion_metrics
from dexfg_framework.shape.model import ShapeModel

#: a short fit for the tests (the default is the paper's 300 iterations)
QUICK = CompletionConfig(iterations=80, hypotheses=2, hypothesis_iterations=20, icp_starts=32, rays=32)
CATEGORY = "flashlight"


@pytest.fixture(scope="module")
def category():
    cat = get_registry(load_entrypoints=False).category(CATEGORY)
    return cat, ShapeModel.load(cat.weights_path("shape_model"))


def _rotation_angle(A, B) -> float:
    return float(np.degrees(np.arccos(np.clip((np.trace(A.T @ B) - 1) / 2, -1, 1))))


def test_metrics_of_known_overlaps():
    box = trimesh.creation.box((0.04, 0.02, 0.1))
    same = completion_metrics(box, box.copy())
    assert same["iou"] > 0.99 and same["ncd"] < 0.005
    shifted = box.copy()
    shifted.apply_translation((0.02, 0, 0))  # half the width: overlap 1/2 of each, IoU 1/3
    m = completion_metrics(shifted, box)
    assert abs(m["iou"] - 1 / 3) < 0.03
    assert m["ncd"] > 10 * same["ncd"]


def test_normals_face_the_camera_and_the_surface(category):
    cat, _ = category
    obj = cat.instance(0)
    scan = scan_view(obj.mesh, 0, 0, noise=SensorNoise.clean())
    n = estimate_normals(scan.points)
    assert (np.einsum("ij,ij->i", n, -scan.points) > 0).all()
    world = scan.in_object_frame()
    _, _, face = trimesh.proximity.closest_point(obj.mesh, world)
    true_cam = obj.mesh.face_normals[face] @ scan.camera_pose[:3, :3]
    assert np.median(np.einsum("ij,ij->i", n, true_cam)) > 0.98


def test_icp_finds_the_pose_of_the_template_from_its_own_view(category):
    cat, _ = category
    obj = cat.instance(0)
    scan = scan_view(obj.mesh, 3, 0)
    truth = np.linalg.inv(scan.camera_pose)  # object -> camera
    best = icp_hypotheses(scan.points, obj.mesh, QUICK)[0][1]
    assert np.linalg.norm(best[:3, 3] - truth[:3, 3]) < 0.005
    # a flashlight is (nearly) round: any turn about its axis (x) is as good, a flip end for end is not
    R = truth[:3, :3].T @ best[:3, :3]  # the error, in the object frame
    assert np.degrees(np.arccos(np.clip(R[0, 0], -1, 1))) < 10


def test_completing_the_template_from_its_own_partial_view():
    cat = get_registry(load_entrypoints=False).category("mug")
    model = ShapeModel.load(cat.weights_path("shape_model"))
    obj = cat.instance(0)
    scan = scan_view(obj.mesh, 1, 0)
    result = complete_shape(scan.points, model, obj.mesh, QUICK)
    assert result.mesh.is_watertight and result.history[-1] < result.history[0]
    truth = obj.mesh.copy()
    truth.apply_transform(np.linalg.inv(scan.camera_pose))
    m = completion_metrics(result.mesh, truth)
    assert m["iou"] > 0.8, m
    assert m["ncd"] < 0.03, m


def test_the_completion_is_deterministic_under_a_seed(category):
    cat, model = category
    obj = cat.instance(2)
    scan = scan_view(obj.mesh, 0, 1)
    cfg = replace(QUICK, iterations=10, hypothesis_iterations=5, grid=32, mesh_cells=64)
    a = complete_shape(scan.points, model, cat.instance(0).mesh, cfg)
    b = complete_shape(scan.points, model, cat.instance(0).mesh, cfg)
    assert np.array_equal(a.pose, b.pose) and np.array_equal(a.mesh.vertices, b.mesh.vertices)


def test_complete_command_writes_the_mesh_and_scores_it(tmp_path):
    cloud = tmp_path / "scan.ply"
    assert run_dexfg(["scan", "--category", CATEGORY, "--instance", "17", "--view", "2", "--frame", "world",
                      "--out", str(cloud)]).returncode == 0
    out = tmp_path / "done.ply"
    r = run_dexfg(["complete", "--points", str(cloud), "--category", CATEGORY, "--out", str(out),
                   "--iterations", "40", "--json", "--render", str(tmp_path / "c.png")])
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["ground_truth"] == f"{CATEGORY}_017" and s["frame"] == "world" and s["watertight"]
    assert 0 < s["iou"] <= 1 and s["ncd"] > 0 and s["completion_seconds"] > 0
    mesh = trimesh.load(out)
    truth = get_registry(load_entrypoints=False).category(CATEGORY).instance(17).mesh
    # in the world frame, where the truth is: the completion overlaps it
    assert np.linalg.norm(mesh.bounds.mean(0) - truth.bounds.mean(0)) < 0.02
    assert (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("points, message", [
    (np.zeros((3, 3)) + [0, 0, 0.5], "3 points; at least 50"),
    (np.where(np.arange(300)[:, None] == 4, np.nan, np.full((300, 3), 0.5)), "have NaN or infinite coordinates"),
    (np.random.default_rng(0).random((300, 3)) * 100 + [0, 0, 500], "looks like millimetres"),
])
def test_complete_command_refuses_bad_clouds(tmp_path, points, message):
    cloud = write_cloud(tmp_path / "bad.ply", points)
    out = tmp_path / "out.ply"
    r = run_dexfg(["complete", "--points", str(cloud), "--category", CATEGORY, "--out", str(out)])
    assert r.returncode == 2 and message in r.stderr and str(cloud) in r.stderr, r.stderr
    assert not out.exists()


def test_complete_command_refuses_a_bad_out_and_a_missing_file(tmp_path):
    r = run_dexfg(["complete", "--points", str(tmp_path / "none.ply"), "--category", CATEGORY,
                   "--out", str(tmp_path / "m.ply")])
    assert r.returncode == 2 and "not found" in r.stderr
    r = run_dexfg(["complete", "--points", str(tmp_path / "none.ply"), "--category", CATEGORY,
                   "--out", str(tmp_path / "m.txt")])
    assert r.returncode == 2 and "ending in .ply" in r.stderr


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device")
@pytest.mark.cuda
def test_completion_on_cuda_matches_the_cpu(category):
    cat, model = category
    obj = cat.instance(0)
    scan = scan_view(obj.mesh, 1, 0)
    cfg = replace(QUICK, iterations=30, hypothesis_iterations=10)
    cpu = complete_shape(scan.points, model, obj.mesh, cfg)
    gpu = complete_shape(scan.points, ShapeModel.load(cat.weights_path("shape_model")).to("cuda"), obj.mesh, cfg)
    truth = obj.mesh.copy()
    truth.apply_transform(np.linalg.inv(scan.camera_pose))
    assert gpu.code.device.type == "cuda"
    assert abs(completion_metrics(gpu.mesh, truth)["iou"] - completion_metrics(cpu.mesh, truth)["iou"]) < 0.1
