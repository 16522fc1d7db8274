"""What the networks are shown of an object and a grasp, for any hand, in canonical layouts.

* :func:`object_input`: the sampler's (N, 4) points: xyz in decimetres and the demonstrated
  contact value (diffused to the instance), so the sampler sees where the functional part is.
* :class:`RefineFeatures`: the RefineNet input of the paper's Sec. "Iterative Grasp Refinement":
  the knuckle-level contact association field (for each of the 17 canonical segments and 41
  canonical anchors: the vector from the hand part to the nearest point of the contact region
  the demonstration assigns it, its length and whether the pair exists) and the nearest contact
  distances (for a fixed subset of the hand's surface samples: the vector to the nearest object
  sample and the object's signed distance there). Vectors are in the object frame, centimetres
  clipped at 5 cm. Segments and anchors a hand lacks get zeros, so every hand has the same layout.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import torch
from torch import Tensor

from dexfg_framework import canonical

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.optim.target import GraspTarget

CM = 100.0
CLIP_CM = 5.0
HAND_SAMPLES = 128  # hand surface samples given their nearest contact distance


def object_input(target: GraspTarget, n: int, seed: int = 0) -> Tensor:
    """(n, 4) a seeded subset of the target's object samples: xyz / 0.1 m and the contact value."""
    P, C = target.object_points, target.object_contact
    gen = torch.Generator().manual_seed(seed)
    idx = torch.randperm(len(P), generator=gen)[:n] if len(P) >= n else torch.randint(0, len(P), (n,), generator=gen)
    idx = idx.to(P.device)
    return torch.cat([P[idx] / 0.1, C[idx, None]], -1)


def _clip(v: Tensor) -> Tensor:
    """Displacements in cm, each vector's length clipped at CLIP_CM."""
    n = v.norm(dim=-1, keepdim=True)
    return v * (CLIP_CM / n.clamp_min(CLIP_CM))


class RefineFeatures:
    """The refinement features of one hand against one target: ``size`` values per grasp."""

    size = 5 * len(canonical.SEGMENTS) + 5 * len(canonical.ANCHOR_NAMES) + 4 * HAND_SAMPLES

    def __init__(self, model: HandModel, target: GraspTarget):
        self.model = model
        self.target = target
        device = target.object_points.device
        # each segment's hand samples and its own contact region: the matching pairs of the loss's
        # padded pair tensors (every segment there has a region)
        self.seg_ids = list(target.segment_points(model))
        pairs = target.pair_tensors(model)
        if pairs is not None:
            idx, reg, same, _ = pairs
            self.seg_idx = idx.to(device)
            self.seg_reg = reg[same.float().argmax(1)].to(device)
        self.anchor_idx, self.anchor_reg = target.anchor_tensors(model)
        self.anchor_slots = ([canonical.ANCHOR_INDEX[model.anchor_names[int(i)]] for i in self.anchor_idx]
                             if self.anchor_idx is not None else [])
        P = len(model.surface.points)
        self.hand_idx = torch.as_tensor(np.linspace(0, P - 1, HAND_SAMPLES).astype(np.int64), device=device)

    def __call__(self, q: Tensor, wrist: Tensor) -> Tensor:
        """(B, Ja), (B, 4, 4) -> (B, size)."""
        model, target = self.model, self.target
        B = q.shape[0]
        T = model.forward_kinematics(q, wrist)
        pts, _ = model.surface_points(T)
        seg = q.new_zeros(B, len(canonical.SEGMENTS), 5)
        if self.seg_ids:
            H = pts[:, self.seg_idx]  # (B, nS, 48, 3)
            R = self.seg_reg.to(q)  # (nS, 96, 3)
            d = torch.cdist(H, R[None].expand(B, -1, -1, -1))  # (B, nS, 48, 96)
            flat = d.flatten(2).argmin(-1)  # (B, nS)
            hi, ri = flat // R.shape[1], flat % R.shape[1]
            h = torch.gather(H, 2, hi[..., None, None].expand(-1, -1, 1, 3))[:, :, 0]
            r = R[torch.arange(len(self.seg_ids), device=q.device)[None], ri]
            v = _clip((r - h) * CM)
            rows = torch.as_tensor(self.seg_ids, device=q.device)
            seg[:, rows] = torch.cat([v, v.norm(dim=-1, keepdim=True), torch.ones_like(v[..., :1])], -1)
        anc = q.new_zeros(B, len(canonical.ANCHOR_NAMES), 5)
        if self.anchor_slots:
            A = model.anchors(T)[:, self.anchor_idx]  # (B, nA, 3)
            R = self.anchor_reg.to(q)  # (nA, 96, 3)
            d = (A[:, :, None] - R[None]).norm(dim=-1)  # (B, nA, 96)
            r = R[torch.arange(len(self.anchor_slots), device=q.device)[None], d.argmin(-1)]
            v = _clip((r - A) * CM)
            rows = torch.as_tensor(self.anchor_slots, device=q.device)
            anc[:, rows] = torch.cat([v, v.norm(dim=-1, keepdim=True), torch.ones_like(v[..., :1])], -1)
        Hs = pts[:, self.hand_idx]  # (B, HAND_SAMPLES, 3)
        X = target.object_points.to(q)
        nearest = X[torch.cdist(Hs, X[None].expand(B, -1, -1)).argmin(-1)]  # (B, HAND_SAMPLES, 3)
        sdf = (target.sdf(Hs) * CM).clamp(-CLIP_CM, CLIP_CM)[..., None]
        near = torch.cat([_clip((nearest - Hs) * CM), sdf], -1)
        return torch.cat([seg.flatten(1), anc.flatten(1), near.flatten(1)], -1) / CLIP_CM
