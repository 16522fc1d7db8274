"""Training data for DexFG-Net: grasps of datasets written by ``dexfg synth``, grouped by object,
each object with its grasp target (the demonstration's contact diffused to it), and the paper's
augmentation (rotation and shift about the category's symmetry axis, limited noise on joints and
palm pose, each augmented grasp re-checked for penetration).

Only training instances are accepted: a record of an instance in its category's ``split.test``
is refused, so the held-out test objects stay unseen.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch
from torch import Tensor

from dexfg_framework.errors import DexfgError
from dexfg_framework.evaluate.metrics import final_grasp
from dexfg_framework.geometry.transforms import axis_angle_to_matrix
from dexfg_framework.synth.dataset import GraspDataset, read_manifest
from dexfg_framework.synth.pipeline import Synthesizer

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.optim.target import GraspTarget
    from dexfg_framework.registry.manager import Registry


@dataclass
class ObjectGrasps:
    """The grasps of one training object."""

    category: str
    category_index: int  # into TrainingSet.categories
    instance: str
    target: GraspTarget
    q: Tensor  # (G, Ja)
    wrist: Tensor  # (G, 4, 4)
    symmetry_axis: np.ndarray | None  # unit axis through the object-frame origin, or None


@dataclass
class TrainingSet:
    hand: str
    model: HandModel
    categories: list[str]
    objects: list[ObjectGrasps]
    sources: list[dict] = field(default_factory=list)  # per dataset: folder, category, records, config hash

    @property
    def grasps(self) -> int:
        return sum(len(o.q) for o in self.objects)

    def fingerprint(self) -> str:
        """A hash of every grasp and object (a checkpoint resumes only on the same data)."""
        h = hashlib.sha256()
        for o in self.objects:
            h.update(f"{o.category}/{o.instance}".encode())
            h.update(o.q.double().numpy().round(6).tobytes())
            h.update(o.wrist.double().numpy().round(6).tobytes())
        return h.hexdigest()[:16]

    def describe(self) -> dict:
        """What was trained on, for the weights file and the docs."""
        per: dict[str, dict] = {}
        for o in self.objects:
            c = per.setdefault(o.category, {"instances": [], "grasps": 0})
            c["instances"].append(o.instance)
            c["grasps"] += len(o.q)
        return {"hand": self.hand, "grasps": self.grasps, "objects": len(self.objects), "categories": per,
                "datasets": self.sources, "fingerprint": self.fingerprint()}


def load_training_set(hand: str, folders: list[str | Path], registry: Registry | None = None,
                      categories: list[str] | None = None, object_samples: int = 1024) -> TrainingSet:
    """The grasps of ``hand`` in the dataset ``folders`` (each written by ``dexfg synth``).

    ``categories``: the category list the networks condition on (default: the datasets', sorted).
    ``object_samples``: object samples each target keeps for the training losses (a seeded subset:
    the object-side terms cost in proportion to it)."""
    if not folders:
        raise DexfgError("no --dataset given: name one or more folders written by `dexfg synth`")
    by_category: dict[str, list[tuple[Path, dict]]] = {}
    sources = []
    synths: dict[str, Synthesizer] = {}
    for folder in map(Path, folders):
        manifest = read_manifest(folder)
        if manifest["hand"] != hand:
            raise DexfgError(f"{folder / 'manifest.json'}: field 'hand' is {manifest['hand']!r}; these networks "
                             f"are for {hand!r} (train one model per hand)")
        cat = manifest["category"]
        if cat not in synths:
            synths[cat] = Synthesizer(hand, cat, registry=registry)
        syn = synths[cat]
        if manifest.get("hand_spec_hash") != syn.model.description.spec_hash():
            raise DexfgError(f"{folder / 'manifest.json'}: hand_spec_hash {manifest.get('hand_spec_hash')!r} is not "
                             f"the installed {hand!r} ({syn.model.description.spec_hash()}): the dataset was made "
                             "with another version of the hand; synthesise it again")
        test = {syn.category.instance_name(i) for i in syn.category.test_indices}
        records = list(GraspDataset.open(folder).records())
        held_out = sorted({r["instance"] for r in records} & test)
        if held_out:
            raise DexfgError(f"{folder}: holds grasps of test instances {held_out} (category {cat!r} split.test); "
                             "the networks are trained on training instances only")
        by_category.setdefault(cat, []).extend((folder, r) for r in records)
        sources.append({"folder": str(folder), "category": cat, "records": len(records),
                        "config_hash": manifest["config_hash"], "planner": (manifest.get("config") or {}).get("planner")})
    cats = sorted(by_category) if categories is None else list(categories)
    missing = [c for c in by_category if c not in cats]
    if missing:
        raise DexfgError(f"datasets of categories {missing} given, but the networks condition on {cats}")
    objects = []
    for cat, rows in sorted(by_category.items()):
        syn = synths[cat]
        axis = syn.category.spec.symmetry_axis
        axis = None if axis is None else np.asarray(axis, dtype=np.float64) / np.linalg.norm(axis)
        grouped: dict[str, list[dict]] = {}
        for _, r in rows:
            grouped.setdefault(r["instance"], []).append(r)
        for name, recs in sorted(grouped.items()):
            grasps = [final_grasp(syn.model, r)[:2] for r in recs]
            q = torch.cat([g[0] for g in grasps]).float()
            W = torch.cat([g[1] for g in grasps]).float()
            target = subsample(syn.target_for(syn.category.instance(name)), object_samples)
            objects.append(ObjectGrasps(cat, cats.index(cat), name, target, q, W, axis))
    if not objects:
        raise DexfgError(f"the datasets {[str(f) for f in folders]} hold no grasp records")
    model = next(iter(synths.values())).model
    return TrainingSet(hand, model, cats, objects, sources)


def subsample(target: GraspTarget, n: int, seed: int = 0) -> GraspTarget:
    """``target`` with a seeded subset of ``n`` of its object samples (all when it has fewer)."""
    if len(target.object_points) <= n:
        return target
    idx = torch.randperm(len(target.object_points), generator=torch.Generator().manual_seed(seed))[:n]
    per_sample = ("object_points", "object_contact", "object_facing", "object_normals")
    return replace(target, **{k: getattr(target, k)[idx] for k in per_sample if getattr(target, k) is not None},
                   _index={})


@dataclass(frozen=True)
class AugmentConfig:
    joints: float = 0.03  # rad, std of the noise on every actuated joint
    translation: float = 0.003  # m, std of the noise on the palm position
    rotation: float = 0.03  # rad, std of the noise on the palm orientation (random axis)
    symmetry_angle: float = 3.1416  # rad: rotation about the symmetry axis drawn from +-this
    symmetry_shift: float = 0.01  # m: shift along the symmetry axis drawn from +-this
    max_extra_penetration: float = 0.002  # m: an augmented grasp deeper than its source by more is dropped


def hand_depth(model: HandModel, target: GraspTarget, q: Tensor, wrist: Tensor) -> Tensor:
    """(B,) deepest hand surface sample inside the object, metres (0 when none is)."""
    T = model.forward_kinematics(q, wrist)
    pts, _ = model.surface_points(T)
    return torch.relu(-target.sdf(pts)).amax(1)


def perturb(model: HandModel, q: Tensor, W: Tensor, gen: torch.Generator, joints: float, translation: float,
            rotation: float) -> tuple[Tensor, Tensor]:
    """Gaussian perturbations of (B, Ja) / (B, 4, 4) grasps: joints (clamped into the limits), then
    the palm's orientation (a random axis) and position; standard deviations in rad, m, rad."""
    B = q.shape[0]
    lo, hi = model.limits(q.dtype)
    q2 = torch.minimum(torch.maximum(q + joints * torch.randn(q.shape, generator=gen, dtype=q.dtype), lo), hi)
    W2 = W.clone()
    W2[:, :3, :3] = axis_angle_to_matrix(rotation * torch.randn((B, 3), generator=gen, dtype=q.dtype)) @ W[:, :3, :3]
    W2[:, :3, 3] = W[:, :3, 3] + translation * torch.randn((B, 3), generator=gen, dtype=q.dtype)
    return q2, W2


@torch.no_grad()
def augment(model: HandModel, obj: ObjectGrasps, q: Tensor, wrist: Tensor, gen: torch.Generator,
            cfg: AugmentConfig = AugmentConfig()) -> tuple[Tensor, Tensor]:
    """Augmented copies of (B, Ja) / (B, 4, 4) grasps of ``obj``; a copy that goes deeper into the
    object than its source by more than ``cfg.max_extra_penetration`` is replaced by the source."""
    B = q.shape[0]
    W_sym = wrist
    if obj.symmetry_axis is not None:
        axis = torch.as_tensor(obj.symmetry_axis, dtype=q.dtype)
        angle = (torch.rand(B, 1, generator=gen, dtype=q.dtype) * 2 - 1) * cfg.symmetry_angle
        shift = (torch.rand(B, 1, generator=gen, dtype=q.dtype) * 2 - 1) * cfg.symmetry_shift
        S = torch.eye(4, dtype=q.dtype).repeat(B, 1, 1)
        S[:, :3, :3] = axis_angle_to_matrix(axis * angle)
        S[:, :3, 3] = axis * shift
        W_sym = S @ wrist
    q2, W2 = perturb(model, q, W_sym, gen, cfg.joints, cfg.translation, cfg.rotation)
    keep = hand_depth(model, obj.target, q2, W2) <= hand_depth(model, obj.target, q, wrist) + cfg.max_extra_penetration
    return torch.where(keep[:, None], q2, q), torch.where(keep[:, None, None], W2, wrist)
