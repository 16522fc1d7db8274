"""Correspondence evaluation by keypoint transfer (the paper's PCK), with a bounding-box baseline;
and the shape-completion metrics (voxel IoU, normalised chamfer distance).

Every named keypoint of the template instance is carried to each held-out test instance and
compared with that instance's own keypoint (known exactly from the generator's parameters).
PCK@t is the fraction of keypoints closer than ``t`` times the test instance's bounding-box
diagonal. Two baselines on the same keypoints: ``baseline`` aligns the two bounding boxes
(per-axis scale and offset) and takes the nearest surface point of the test instance;
``registration_baseline`` registers the test instance onto the template instance without the
shape model (:mod:`dexfg_framework.shape.register`, the settings the model's registration
prior uses) and takes the test-instance surface point that lands nearest the keypoint.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial import cKDTree
import torch
import trimesh

from dexfg_framework.errors import DexfgError
from dexfg_framework.shape.infer import trained_config
from dexfg_framework.shape.register import RegistrationConfig, registration_to

if TYPE_CHECKING:
    from dexfg_framework.objects.category import Category
    from dexfg_framework.objects.mesh import ObjectMesh

THRESHOLDS = (0.01, 0.02)


def bbox_transfer(src: ObjectMesh, points: np.ndarray, dst: ObjectMesh, n_candidates: int = 30_000, seed: int = 0) -> np.ndarray:
    """(N, 3) points of ``src`` -> ``dst`` by matching bounding boxes, then the nearest surface point."""
    lo_s, hi_s = src.mesh.bounds
    lo_d, hi_d = dst.mesh.bounds
    t = (np.asarray(points) - lo_s) / np.maximum(hi_s - lo_s, 1e-9)
    moved = lo_d + t * (hi_d - lo_d)
    cand, _ = dst.sample_surface(n_candidates, seed + 101)
    return cand[cKDTree(cand).query(moved)[1]]


def registration_transfer(src: ObjectMesh, points: np.ndarray, dst: ObjectMesh, cfg=None, seed: int = 0,
                          n_candidates: int = 30_000) -> np.ndarray:
    """(N, 3) points of ``src`` -> ``dst`` through a registration of ``dst`` onto ``src`` (cached)."""

    field = registration_to(dst, src, cfg or RegistrationConfig(), seed)
    cand, _ = dst.sample_surface(n_candidates, seed + 101)
    with torch.no_grad():
        u = field(torch.as_tensor(cand, dtype=torch.float32)).numpy()
    return cand[cKDTree(u).query(np.asarray(points))[1]]


def pck_table(errors: np.ndarray, diagonals: np.ndarray) -> dict[str, float]:
    rel = errors / diagonals
    return {f"pck_{t}": float((rel < t).mean()) if len(rel) else float("nan") for t in THRESHOLDS}


def evaluate_keypoints(category: Category, corr, instances: list[int] | None = None) -> dict:
    """PCK of keypoint transfer from instance 0 to ``instances`` (default: the test split).

    Returns a JSON-ready dict: ``pck_0.01``, ``pck_0.02``, ``n_keypoints``, ``baseline`` and
    ``registration_baseline`` (same keys), ``per_keypoint`` mean relative errors and
    ``per_instance`` details.
    """
    made = trained_config(corr.model)
    src = category.instance(0)
    names = [k for k in category.spec.keypoints if k in src.keypoints]
    if not names:
        raise DexfgError(f"category {category.name!r} has no keypoints to evaluate")
    k_src = np.stack([src.keypoints[k] for k in names])
    idx = category.test_indices if instances is None else instances
    errs, base_errs, reg_errs, diags, per_instance = [], [], [], [], []
    for i in idx:
        dst = category.instance(i)
        truth = np.stack([dst.keypoints[k] for k in names])
        pred = corr.map_points(src, k_src, dst)
        base = bbox_transfer(src, k_src, dst)
        registered = registration_transfer(src, k_src, dst, made.registration, made.seed)
        e = np.linalg.norm(pred - truth, axis=1)
        b = np.linalg.norm(base - truth, axis=1)
        r = np.linalg.norm(registered - truth, axis=1)
        errs.append(e)
        base_errs.append(b)
        reg_errs.append(r)
        diags.append(np.full(len(names), dst.diagonal))
        per_instance.append({"instance": dst.name, "diagonal_m": round(dst.diagonal, 5),
                             "error_mm": {k: round(float(v) * 1000, 2) for k, v in zip(names, e)},
                             "baseline_error_mm": {k: round(float(v) * 1000, 2) for k, v in zip(names, b)},
                             "registration_error_mm": {k: round(float(v) * 1000, 2) for k, v in zip(names, r)}})
    e, b, d = np.concatenate(errs), np.concatenate(base_errs), np.concatenate(diags)
    r = np.concatenate(reg_errs)
    rel = (e / d).reshape(len(idx), len(names))
    return {"category": category.name, "instances": [p["instance"] for p in per_instance],
            "n_keypoints": int(e.size), **pck_table(e, d), "baseline": {**pck_table(b, d), "n_keypoints": int(b.size)},
            "registration_baseline": {**pck_table(r, d), "n_keypoints": int(r.size)},
            "per_keypoint": {k: round(float(v), 4) for k, v in zip(names, rel.mean(0))},
            "per_instance": per_instance}


def completion_metrics(predicted: trimesh.Trimesh, truth: trimesh.Trimesh, resolution: int = 40, samples: int = 10_000, seed: int = 0) -> dict[str, float]:
    """The paper's shape-completion metrics of a ``predicted`` mesh against the ``truth`` (trimesh
    meshes in the same frame, metres).

    ``iou``: voxel intersection over union on a ``resolution``^3 lattice of cubic cells over both
    meshes' bounding box (a cell is occupied when its centre is inside; Varley et al. and Lundell
    et al. voxelise at 32^3-40^3). ``ncd``: the chamfer distance (the mean distance from ``samples``
    surface samples of each mesh to the other mesh's surface, the two directions summed) divided by
    the diagonal of the truth's bounding box. Distances go to the surface, not to the other mesh's
    samples, so two copies of one mesh score 0 whatever the sample count.
    """
    lo = np.minimum(predicted.bounds[0], truth.bounds[0])
    hi = np.maximum(predicted.bounds[1], truth.bounds[1])
    cell = float((hi - lo).max()) / resolution
    axes = [np.arange(lo[i] + cell / 2, hi[i], cell) for i in range(3)]
    centres = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    a, b = truth.contains(centres), predicted.contains(centres)
    union = int((a | b).sum())
    pa, _ = trimesh.sample.sample_surface(truth, samples, seed=seed)
    pb, _ = trimesh.sample.sample_surface(predicted, samples, seed=seed + 1)
    chamfer = float(trimesh.proximity.closest_point(predicted, pa)[1].mean()
                    + trimesh.proximity.closest_point(truth, pb)[1].mean())
    return {"iou": (int((a & b).sum()) / union) if union else 0.0,
            "ncd": chamfer / float(np.linalg.norm(truth.extents))}
