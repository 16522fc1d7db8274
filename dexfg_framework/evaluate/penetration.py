"""Penetration metrics: hand-object and hand self-penetration depth (cm) and volume (cm^3).

Volumes are voxel counts: centres of a regular grid of cubes whose signed distances to both
bodies are negative, times the voxel volume. Metres inside; the reported values say their unit.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework.errors import DexfgError

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh

#: Voxels per hand SDF evaluation (a (1, N, shapes, 3) tensor is built for each chunk).
_HAND_CHUNK = 32_768


def _grid_shape(lo, hi, voxel: float) -> tuple[np.ndarray, np.ndarray]:
    lo = np.asarray(lo, dtype=np.float64).reshape(3)
    hi = np.asarray(hi, dtype=np.float64).reshape(3)
    if not voxel > 0:
        raise DexfgError(f"voxel must be > 0, got {voxel}")
    # a tolerance of 1e-6 voxel keeps a box of exactly k voxels from growing a (k+1)-th layer
    n = np.maximum(np.ceil((hi - lo) / voxel - 1e-6), 0).astype(np.int64)
    return lo, n


def _voxel_chunks(lo, hi, voxel: float, chunk: int, boxes: np.ndarray | None = None) -> Iterator[np.ndarray]:
    """The centres of :func:`voxel_centres`, (m <= chunk, 3) at a time, in its order; with ``boxes``
    ((K, 2, 3) [lo, hi] each), only those inside at least one box (each box grown by a voxel), found
    a slab of at most ``chunk`` voxels at a time (memory stays O(chunk) for fine voxels)."""
    lo, n = _grid_shape(lo, hi, voxel)
    chunk = max(int(chunk), 1)

    def centres(flat: np.ndarray) -> np.ndarray:
        return lo + (np.stack(np.unravel_index(flat, n), -1) + 0.5) * voxel

    if boxes is None:
        total = int(np.prod(n))
        for start in range(0, total, chunk):
            yield centres(np.arange(start, min(start + chunk, total)))
        return
    # centre i sits at lo + (i + 0.5) voxel: each box's index ranges, one voxel wider (conservative)
    first = np.clip(np.floor((boxes[:, 0] - lo) / voxel - 0.5).astype(np.int64) - 1, 0, n)
    last = np.clip(np.ceil((boxes[:, 1] - lo) / voxel - 0.5).astype(np.int64) + 2, 0, n)
    plane = int(n[1] * n[2])
    slab = max(1, chunk // max(plane, 1))
    for x0 in range(0, int(n[0]), slab):
        x1 = min(x0 + slab, int(n[0]))
        inside = np.zeros((x1 - x0, n[1], n[2]), dtype=bool)
        for a, b in zip(first, last):
            if a[0] < x1 and b[0] > x0:
                inside[max(a[0], x0) - x0:min(b[0], x1) - x0, a[1]:b[1], a[2]:b[2]] = True
        flat = np.flatnonzero(inside) + x0 * plane
        for start in range(0, len(flat), chunk):
            yield centres(flat[start:start + chunk])


def voxel_centres(lo, hi, voxel: float) -> np.ndarray:
    """(M, 3) centres of the cubes of edge ``voxel`` covering the box [lo, hi], anchored at lo.

    ``ceil((hi - lo) / voxel)`` cubes per axis (x slowest); a box whose size is a multiple of
    ``voxel`` is covered exactly; an empty box gives (0, 3).
    """
    lo, n = _grid_shape(lo, hi, voxel)
    axes = [lo[i] + (np.arange(n[i]) + 0.5) * voxel for i in range(3)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)


def overlap_volume(sdf_a: Callable[[np.ndarray], np.ndarray], sdf_b: Callable[[np.ndarray], np.ndarray],
                   lo, hi, voxel: float = 0.0025, chunk: int = 200_000, boxes_a: np.ndarray | None = None) -> float:
    """Volume inside both of two bodies, m^3, by voxel counting over [lo, hi].

    Args:
        sdf_a, sdf_b: (M, 3) -> (M,) signed distance, negative inside. ``sdf_b`` is only asked
            about the voxels inside ``a``.
        lo, hi: (3,) the box to count over, metres.
        voxel: cube edge, metres.
        chunk: voxels per evaluation (bounds memory).
        boxes_a: optional (K, 2, 3) boxes [lo, hi] that hold every point inside ``a`` (e.g.
            :meth:`HandModel.shape_bounds`): voxels outside all of them are not asked about.

    Returns:
        ``#{centres with sdf_a < 0 and sdf_b < 0} * voxel^3``.
    """
    count = 0
    for x in _voxel_chunks(lo, hi, voxel, chunk, boxes_a):
        ina = np.asarray(sdf_a(x)).reshape(-1) < 0
        if ina.any():
            count += int((np.asarray(sdf_b(x[ina])).reshape(-1) < 0).sum())
    return count * voxel ** 3


def _posed(model, q, wrist):
    """(T_world_link (1, L, 4, 4), surface points (P, 3)) in float64, no grad."""
    q = torch.as_tensor(q, dtype=torch.float64).reshape(1, -1)
    if isinstance(wrist, (torch.Tensor, np.ndarray)):
        wrist = torch.as_tensor(wrist, dtype=torch.float64)
    T = model.forward_kinematics(q, wrist)
    pts, _ = model.surface_points(T)
    return T, pts[0]


def _hand_sdf(model, T, per_link: bool = False) -> Callable[[np.ndarray], np.ndarray]:
    def f(x: np.ndarray) -> np.ndarray:
        xt = torch.as_tensor(x, dtype=torch.float64)[None]
        return model.signed_distance(T, xt, per_link=per_link)[0].numpy()
    return f


@torch.no_grad()
def hand_object_penetration(model: HandModel, q, wrist, obj: ObjectMesh, voxel: float = 0.0025) -> dict:
    """How deep and how much the hand sinks into the object.

    Args:
        model: a HandModel; q: (1, Ja) actuated joints; wrist: (1, 4, 4) palm pose in the
            object frame (or any form :meth:`HandModel.forward_kinematics` takes).
        obj: an ObjectMesh (exact libigl signed distance).
        voxel: cube edge of the volume count, metres.

    Returns:
        ``depth_cm``: max over the hand's surface samples of their depth inside the object
        (clipped at 0); ``volume_cm3``: voxels inside both hand and object, counted over the
        intersection of the object's and the hand samples' bounding boxes.
    """
    T, pts = _posed(model, q, wrist)
    p = pts.numpy()
    d = obj.signed_distance_exact(p)
    depth = max(float(-d.min()), 0.0) if len(d) else 0.0
    lo = np.maximum(obj.mesh.bounds[0], p.min(0))
    hi = np.minimum(obj.mesh.bounds[1], p.max(0))
    volume = 0.0
    if (hi > lo).all():
        volume = overlap_volume(_hand_sdf(model, T), obj.signed_distance_exact, lo, hi, voxel, chunk=_HAND_CHUNK,
                                boxes_a=model.shape_bounds(T)[0].numpy())
    return {"depth_cm": 100.0 * depth, "volume_cm3": 1e6 * volume}


@torch.no_grad()
def self_penetration(model: HandModel, q, wrist=None, voxel: float = 0.0025) -> dict:
    """How deep and how much links that may collide (``link_collision_allowed``) overlap.

    Args:
        model: a HandModel; q: (1, Ja) actuated joints; wrist: (1, 4, 4) palm pose (None: identity).
        voxel: cube edge of the volume count, metres.

    Returns:
        ``depth_cm``: max over allowed pairs (i, j) of the depth of link i's surface samples inside
        link j; ``volume_cm3``: voxels over the hand samples' bounding box inside at least two
        links that may collide with each other (jointed neighbours and excluded pairs do not count).
    """
    T, pts = _posed(model, q, wrist)
    allowed = model.link_collision_allowed()  # (L, L), symmetric
    sdf = _hand_sdf(model, T, per_link=True)
    d = sdf(pts.numpy())  # (P, L), +inf for links without geometry
    pen = np.where(allowed[model.surface.link_index], np.clip(-d, 0.0, None), 0.0)
    depth = float(pen.max()) if pen.size else 0.0
    allowed_f = allowed.astype(np.float64)
    count = 0
    boxes = model.shape_bounds(T)[0].numpy()
    hand_sdf = _hand_sdf(model, T)
    for x in _voxel_chunks(pts.numpy().min(0), pts.numpy().max(0), voxel, _HAND_CHUNK, boxes):
        # only voxels inside the hand (the min over its shapes < 0, without the per-link scatter) can
        # be inside two links: the others are left out of the per-link query, the count unchanged
        x = x[hand_sdf(x) < 0]
        if not len(x):
            continue
        inside = sdf(x) < 0  # (m, L)
        # a voxel counts if some link it is in has an allowed partner it is also in
        partner = (inside.astype(np.float64) @ allowed_f) > 0
        count += int((inside & partner).any(1).sum())
    return {"depth_cm": 100.0 * depth, "volume_cm3": 1e6 * count * voxel ** 3}
