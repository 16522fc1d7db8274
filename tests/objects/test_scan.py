"""The virtual depth camera (``objects/scan.py``), point-cloud files (``objects/cloud.py``), ``dexfg scan``."""
from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from support import run_dexfg
from dexfg_framework.cli.main import main
from dexfg_framework.errors import DexfgError, SpecError
from dexfg_framework.objects.cloud import read_cloud, write_cloud
from dexfg_framework.objects.scan import (CameraIntrinsics, SensorNoise, ViewSphere, depth_scan, look_at,
                                          scan_view)
from dexfg_framework.registry import get_registry


@pytest.fixture(scope="module")
def mug():
    return get_registry(load_entrypoints=False).category("mug").instance(0)


def test_a_clean_scan_holds_only_surface_the_camera_sees(mug):
    scan = scan_view(mug.mesh, view=1, seed=0, noise=SensorNoise.clean(), frame="world")
    pts = scan.points
    assert len(pts) > 1000
    assert np.abs(mug.signed_distance_exact(pts)).max() < 1e-6  # on the surface
    eye = scan.camera_pose[:3, 3]
    # nothing behind: the first hit of the ray from the camera towards each point is the point itself
    dirs = (pts - eye) / np.linalg.norm(pts - eye, axis=1, keepdims=True)
    first, index, _ = mug.mesh.ray.intersects_location(np.broadcast_to(eye, dirs.shape), dirs, multiple_hits=False)
    first = first[np.argsort(index)]
    assert np.linalg.norm(first - pts, axis=1).max() < 1e-6
    # and the surface there faces the camera
    _, _, face = trimesh.proximity.closest_point(mug.mesh, pts)
    facing = np.einsum("ij,ij->i", mug.mesh.face_normals[face], eye - pts)
    assert (facing > 0).mean() > 0.99
    # the far side of the mug (what a camera opposite sees) is hardly in the scan: only around the
    # silhouette, which both views graze
    centre = mug.mesh.bounds.mean(0)
    far = depth_scan(mug.mesh, look_at(2 * centre - eye, centre), noise=SensorNoise.clean(), frame="world").points
    gap = np.linalg.norm(far[:, None] - pts[None], axis=2).min(1)
    assert (gap < 0.001).mean() < 0.02


def test_noise_dropout_and_outliers_follow_the_settings(mug):
    clean = scan_view(mug.mesh, view=2, seed=3, noise=SensorNoise.clean())
    noise = SensorNoise(depth_sigma=0.002, dropout=0.2, outliers=0.05)
    noisy = scan_view(mug.mesh, view=2, seed=3, noise=noise)
    assert 0.75 < len(noisy.points) / len(clean.points) < 0.85  # 20 % dropped
    assert 0.03 < noisy.outlier.mean() < 0.07
    # the noise is along each pixel's ray: compare depths pixel by pixel, outliers left out
    by_pixel = {tuple(p): z for p, z in zip(clean.pixels, clean.points[:, 2])}
    z_clean = np.array([by_pixel[tuple(p)] for p in noisy.pixels])
    err = (noisy.points[:, 2] - z_clean)[~noisy.outlier]
    expected = noise.depth_sigma * np.sqrt(np.mean((z_clean[~noisy.outlier] / 0.5) ** 4))
    assert abs(np.mean(err)) < 0.3 * expected
    assert 0.8 < np.std(err) / expected < 1.2
    rays = noisy.points / np.linalg.norm(noisy.points, axis=1, keepdims=True)  # camera frame: rays from 0
    _, dirs = CameraIntrinsics().pixel_rays()
    index = noisy.pixels[:, 1] * CameraIntrinsics().width + noisy.pixels[:, 0]
    assert np.abs(rays - dirs[index]).max() < 1e-9


def test_views_are_seeded_look_at_the_object_and_stay_above_it(mug):
    sphere = ViewSphere()
    centre = mug.mesh.bounds.mean(0)
    a = scan_view(mug.mesh, view=4, seed=1)
    b = scan_view(mug.mesh, view=4, seed=1)
    assert np.array_equal(a.points, b.points) and np.array_equal(a.camera_pose, b.camera_pose)
    poses = [sphere.camera_pose(centre, v, 1) for v in range(20)]
    assert not np.allclose(poses[0], poses[1])
    for T in poses:
        eye = T[:3, 3] - centre
        assert sphere.distance[0] - 1e-9 <= np.linalg.norm(eye) <= sphere.distance[1] + 1e-9
        elevation = np.degrees(np.arcsin(eye[2] / np.linalg.norm(eye)))
        assert sphere.elevation_deg[0] - 1e-9 <= elevation <= sphere.elevation_deg[1] + 1e-9
        assert np.allclose(T[:3, 2], -eye / np.linalg.norm(eye))  # +z looks at the centre
        assert np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3)) and np.isclose(np.linalg.det(T[:3, :3]), 1)
        assert T[:3, 1] @ np.array([0, 0, 1.0]) < 0  # image down is world down
    # camera and world frames hold the same points
    w = scan_view(mug.mesh, view=4, seed=1, frame="world")
    assert np.allclose(w.points, a.in_object_frame()) and np.allclose(w.in_camera_frame(), a.points)


def test_cloud_files_round_trip_and_other_formats_read(tmp_path, mug):
    scan = scan_view(mug.mesh, view=0, seed=0)
    meta = {"frame": "camera", "camera_pose": scan.camera_pose.tolist()}
    path = write_cloud(tmp_path / "c.ply", scan.points, meta)
    back = read_cloud(path)
    assert np.allclose(back.points, scan.points, atol=1e-7) and back.meta == meta
    trimesh.PointCloud(scan.points).export(tmp_path / "ascii.ply", encoding="ascii")
    assert np.allclose(read_cloud(tmp_path / "ascii.ply").points, scan.points, atol=1e-6)
    colours = np.random.default_rng(0).integers(0, 255, (len(scan.points), 4), dtype=np.uint8)
    trimesh.PointCloud(scan.points, colors=colours).export(tmp_path / "rgba.ply")  # binary, x y z + 4 uchar
    assert np.allclose(read_cloud(tmp_path / "rgba.ply").points, scan.points, atol=1e-6)
    np.save(tmp_path / "c.npy", scan.points)
    np.savetxt(tmp_path / "c.xyz", scan.points)
    for name in ("c.npy", "c.xyz"):
        assert np.allclose(read_cloud(tmp_path / name).points, scan.points)


@pytest.mark.parametrize("make, message", [
    (lambda p: np.save(p.with_suffix(".npy"), np.zeros((0, 3))), "0 points; at least 50"),
    (lambda p: np.save(p.with_suffix(".npy"), np.random.default_rng(0).random((3, 3)) * 0.1), "3 points; at least 50"),
    (lambda p: np.save(p.with_suffix(".npy"), np.where(np.arange(300)[:, None] == 7, np.nan, 0.01 * np.arange(900).reshape(300, 3) % 0.1)),
     "1 of 300 points have NaN or infinite coordinates (first at index 7)"),
    (lambda p: np.save(p.with_suffix(".npy"), 100 * np.random.default_rng(0).random((300, 3))),
     "it looks like millimetres: scale it by 0.001"),
    (lambda p: np.save(p.with_suffix(".npy"), np.array([{"a": 1}] * 60, dtype=object)), "not a numeric .npy array"),
    (lambda p: np.save(p.with_suffix(".npy"), np.zeros((60, 2))), "expected (N, 3) coordinates"),
    (lambda p: p.with_suffix(".ply").write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 100\n"
                                                 b"property float x\nproperty float y\nproperty float z\n"
                                                 b"end_header\n" + b"\0" * 40), "truncated PLY"),
    (lambda p: p.with_suffix(".ply").write_bytes(b"\x89PNG\r\n"), "not a PLY file"),
    (lambda p: p.with_suffix(".xyz").write_text("1 2 three\n"), "not three numbers per line"),
])
def test_bad_clouds_are_refused_naming_the_file(tmp_path, make, message):
    make(tmp_path / "cloud")
    path = next(tmp_path.iterdir())
    with pytest.raises(SpecError) as e:
        read_cloud(path)
    assert str(path) in str(e.value) and message in str(e.value)


def test_noise_settings_are_checked():
    with pytest.raises(DexfgError, match="dropout must be a fraction"):
        SensorNoise(dropout=1.5)
    with pytest.raises(DexfgError, match="depth_sigma must be a finite number"):
        SensorNoise(depth_sigma=float("nan"))


def test_scan_command_writes_the_cloud_with_its_ground_truth(tmp_path, capsys):
    out = tmp_path / "scan.ply"
    assert main(["scan", "--category", "mug", "--instance", "0", "--view", "2", "--frame", "world",
                 "--out", str(out), "--render", str(tmp_path / "scan.png"), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    cloud = read_cloud(out)
    assert summary["points"] == len(cloud.points) and cloud.meta["instance"] == "mug_000"
    assert cloud.meta["view"] == 2 and cloud.meta["frame"] == "world"
    assert (tmp_path / "scan.png").read_bytes()[:4] == b"\x89PNG"
    expected = scan_view(get_registry(load_entrypoints=False).category("mug").instance(0).mesh, 2, 0, frame="world")
    assert np.allclose(cloud.points, expected.points, atol=1e-6)
    assert np.allclose(cloud.meta["camera_pose"], expected.camera_pose)


@pytest.mark.parametrize("args, message", [
    (["--out", "x.txt"], "give a file name ending in .ply"),
    (["--out", "x.ply", "--noise", "-1"], "out of range"),
    (["--out", "x.ply", "--instance", "mug_999"], "mug_999"),
    (["--out", "x.ply", "--view", "-2"], "below 0"),
])
def test_scan_command_refuses_bad_arguments(tmp_path, args, message):
    r = run_dexfg(["scan", "--category", "mug", *args], cwd=tmp_path)
    assert r.returncode == 2 and message in r.stderr
    assert list(tmp_path.iterdir()) == []
