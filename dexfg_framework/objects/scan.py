"""A virtual depth camera: single-view partial point clouds of an object, with sensor noise.

The camera is a pinhole (OpenCV convention: +z forward, +x right, +y down in the image) placed on
a sphere around the object and looking at its bounding-box centre. Each pixel's ray is cast
against the mesh (trimesh, with Embree when installed); the first hit is the measured point, so a
clean scan holds only surface the camera sees. Noise, as a structured-light / stereo depth sensor
(RealSense D400-class) shows it:

* Gaussian depth noise along the ray, ``depth_sigma`` at 0.5 m growing with the square of the
  depth (stereo depth error grows with z^2);
* dropout: a fraction of the valid pixels return nothing (specular spots, stereo mismatches);
* outliers: a small fraction of the returns land at a random depth on their ray ("flying pixels").

The object frame is the world frame; the scan keeps the camera pose (camera -> object) and the
intrinsics, so a cloud written in the camera frame still carries its ground truth.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh

from dexfg_framework.errors import DexfgError


@dataclass(frozen=True)
class CameraIntrinsics:
    """A pinhole depth camera with square pixels. Defaults: 320 x 240 pixels over 58 degrees across,
    a PrimeSense / Kinect v1 class sensor (57 x 43 degrees) at half its 640 x 480 resolution."""

    width: int = 320
    height: int = 240
    fov_x_deg: float = 58.0

    @property
    def fx(self) -> float:
        return (self.width / 2) / math.tan(math.radians(self.fov_x_deg) / 2)

    @property
    def cx(self) -> float:
        return self.width / 2

    @property
    def cy(self) -> float:
        return self.height / 2

    def pixel_rays(self) -> tuple[np.ndarray, np.ndarray]:
        """(H*W, 2) pixel (u, v) and (H*W, 3) unit ray directions in the camera frame, row-major."""
        v, u = np.mgrid[0:self.height, 0:self.width]
        u, v = u.ravel() + 0.5, v.ravel() + 0.5  # pixel centres
        d = np.stack([(u - self.cx) / self.fx, (v - self.cy) / self.fx, np.ones_like(u)], axis=1)
        return np.stack([u, v], axis=1), d / np.linalg.norm(d, axis=1, keepdims=True)


@dataclass(frozen=True)
class SensorNoise:
    """Depth-sensor noise; all zero = a clean scan."""

    depth_sigma: float = 0.001  # m, standard deviation of the depth at 0.5 m (scales with depth^2)
    dropout: float = 0.02  # fraction of the valid pixels dropped
    outliers: float = 0.005  # fraction of the returns moved to a random depth on their ray
    outlier_range: float = 0.10  # m, how far before / behind the surface an outlier may land

    def __post_init__(self) -> None:
        for name in ("depth_sigma", "outlier_range"):
            if not (getattr(self, name) >= 0 and math.isfinite(getattr(self, name))):
                raise DexfgError(f"sensor noise {name} must be a finite number >= 0 (got {getattr(self, name)})")
        for name in ("dropout", "outliers"):
            if not 0 <= getattr(self, name) < 1:
                raise DexfgError(f"sensor noise {name} must be a fraction in [0, 1) (got {getattr(self, name)})")

    @classmethod
    def clean(cls) -> SensorNoise:
        return cls(0.0, 0.0, 0.0)


@dataclass(frozen=True)
class ViewSphere:
    """Where views are drawn: uniformly over the part of a sphere around the object between two
    elevations (degrees above the object's xy plane: the table is below, so the default never looks
    from underneath), at a distance drawn from ``distance`` (m)."""

    distance: tuple[float, float] = (0.45, 0.65)
    elevation_deg: tuple[float, float] = (10.0, 75.0)

    def camera_pose(self, centre: np.ndarray, view: int, seed: int) -> np.ndarray:
        """(4, 4) camera -> object pose of view ``view``: a seeded draw, the same for the same
        (seed, view) whatever else was drawn; the camera looks at ``centre`` with the image's up
        towards +z of the object."""
        rng = np.random.default_rng([seed, view])
        lo, hi = (math.sin(math.radians(e)) for e in self.elevation_deg)
        z = rng.uniform(lo, hi)  # uniform in sin(elevation): uniform over the sphere's area
        azimuth = rng.uniform(0.0, 2 * math.pi)
        radius = rng.uniform(*self.distance)
        r_xy = math.sqrt(max(0.0, 1 - z * z))
        eye = centre + radius * np.array([r_xy * math.cos(azimuth), r_xy * math.sin(azimuth), z])
        return look_at(eye, centre)


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray = np.array([0.0, 0.0, 1.0])) -> np.ndarray:
    """(4, 4) pose of a camera at ``eye`` looking at ``target`` (+z forward, +y down, image up ~ ``up``)."""
    forward = np.asarray(target, float) - np.asarray(eye, float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, up)
    if np.linalg.norm(right) < 1e-6:  # looking along ``up``: any right-angle will do
        right = np.cross(forward, np.array([1.0, 0.0, 0.0]))
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = right, down, forward, eye
    return T


@dataclass
class PartialScan:
    """A single-view cloud. ``points`` (N, 3) in ``frame`` ('camera', or 'world': the object's frame);
    ``pixels`` (N, 2) the image coordinates they came from; ``camera_pose`` (4, 4) camera -> object (the ground truth);
    ``outlier`` (N,) which points the noise model made outliers."""

    points: np.ndarray
    pixels: np.ndarray
    camera_pose: np.ndarray
    intrinsics: CameraIntrinsics
    frame: str
    outlier: np.ndarray

    def in_object_frame(self) -> np.ndarray:
        """(N, 3) the points in the object frame."""
        if self.frame == "world":
            return self.points
        return self.points @ self.camera_pose[:3, :3].T + self.camera_pose[:3, 3]

    def in_camera_frame(self) -> np.ndarray:
        """(N, 3) the points in the camera frame."""
        if self.frame == "camera":
            return self.points
        return (self.points - self.camera_pose[:3, 3]) @ self.camera_pose[:3, :3]


def depth_scan(mesh: trimesh.Trimesh, camera_pose: np.ndarray, intrinsics: CameraIntrinsics = CameraIntrinsics(),
               noise: SensorNoise = SensorNoise(), seed: int = 0, frame: str = "camera") -> PartialScan:
    """Render the depth image of ``mesh`` (object frame, metres) from ``camera_pose`` (4, 4, camera ->
    object) and return its points with ``noise`` applied (seeded by ``seed``)."""
    if frame not in ("camera", "world"):
        raise DexfgError(f"scan frame must be 'camera' or 'world' (got {frame!r})")
    pixels, dirs_cam = intrinsics.pixel_rays()
    R, eye = camera_pose[:3, :3], camera_pose[:3, 3]
    dirs = dirs_cam @ R.T
    hits, ray_index, _ = mesh.ray.intersects_location(np.broadcast_to(eye, dirs.shape), dirs, multiple_hits=False)
    order = np.argsort(ray_index, kind="stable")  # pixel order, whatever the ray engine returned
    hits, ray_index = hits[order], ray_index[order]
    rng = np.random.default_rng(seed)
    keep = rng.random(len(ray_index)) >= noise.dropout
    hits, ray_index = hits[keep], ray_index[keep]
    rng_depth = np.linalg.norm(hits - eye, axis=1)  # range along each ray
    z = rng_depth * dirs_cam[ray_index, 2]  # depth (camera z)
    sigma = noise.depth_sigma * (z / 0.5) ** 2
    z_noisy = z + rng.normal(0.0, 1.0, len(z)) * sigma
    outlier = rng.random(len(z)) < noise.outliers
    z_noisy[outlier] = z[outlier] + rng.uniform(-noise.outlier_range, noise.outlier_range, int(outlier.sum()))
    z_noisy = np.maximum(z_noisy, 1e-3)
    points_cam = dirs_cam[ray_index] * (z_noisy / dirs_cam[ray_index, 2])[:, None]
    scan = PartialScan(points_cam, pixels[ray_index].astype(np.int64), np.asarray(camera_pose, float), intrinsics,
                       "camera", outlier)
    if frame == "world":
        scan = PartialScan(scan.in_object_frame(), scan.pixels, scan.camera_pose, intrinsics, "world", outlier)
    return scan


def scan_view(mesh: trimesh.Trimesh, view: int, seed: int = 0, sphere: ViewSphere = ViewSphere(),
              intrinsics: CameraIntrinsics = CameraIntrinsics(), noise: SensorNoise = SensorNoise(),
              frame: str = "camera") -> PartialScan:
    """The scan of ``mesh`` from view ``view`` of ``sphere`` (camera and noise both seeded)."""
    centre = mesh.bounds.mean(axis=0)
    pose = sphere.camera_pose(centre, view, seed)
    return depth_scan(mesh, pose, intrinsics, noise, seed=seed * 100_003 + view, frame=frame)
