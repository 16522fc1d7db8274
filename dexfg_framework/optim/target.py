"""What a grasp is optimised towards: a demonstration's contact maps on one object, re-labelled
for one robot hand.

Contact maps come from the demonstration (on the template instance) or from contact diffusion
(any other instance). The finger-drop rules decide which demonstrated finger each robot finger
plays: contact of dropped fingers is left out, and a stand-in finger takes over the segment and
anchor labels of the finger it plays (a gripper's right finger playing the middle finger gets
``middle_distal``'s contact region as its ``index_distal``'s). The object and its contact are
scaled by the hand's object scale.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from dexfg_framework import canonical
from dexfg_framework.geometry.sdf import SDFGrid, SDFGridStack

if TYPE_CHECKING:
    from dexfg_framework.contact.extract import ContactMaps
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh

SEGMENT_SAMPLES = 48  # hand samples per segment in the pair-wise terms
REGION_SAMPLES = 96  # object samples per contact region


def _rename(name: str, played_by: dict[str, str]) -> str | None:
    """A demo segment/anchor name -> the robot's, through finger -> robot finger (None: dropped)."""
    if name.startswith("palm"):
        return name
    finger, rest = name.split("_", 1)
    if finger not in played_by:
        return None
    out = f"{played_by[finger]}_{rest}"
    return out if out in canonical.SEGMENT_INDEX or out in canonical.ANCHORS else None


@dataclass
class GraspTarget:
    """Tensors of one (hand, object) optimisation problem; lengths in metres, object frame."""

    obj: ObjectMesh  # scaled by the hand's object scale
    object_points: torch.Tensor  # (N, 3)
    object_contact: torch.Tensor  # (N,) Omega_O^
    segment_regions: dict[int, torch.Tensor]  # robot canonical segment -> (M, 3) its contact region
    anchor_regions: dict[str, torch.Tensor]  # anchor name -> (M, 3)
    hand_segment_contact: dict[int, float]  # segment -> mean demo hand contact Omega_M^
    sdf: Callable[[torch.Tensor], torch.Tensor]  # the object's SDF (an SDFGrid): (..., 3) -> (...), metres
    # (segment, region segment) -> how far the demonstrating hand's segment was from that region, cm
    demo_separation: dict[tuple[int, int], float] = field(default_factory=dict)
    # (N,) bool: the samples the demonstrating hand lies in front of, where its contact counts
    # (ContactParams.sides "facing"); None: all of them ("both")
    object_facing: torch.Tensor | None = None
    object_normals: torch.Tensor | None = None  # (N, 3) outward normals of object_points
    _index: dict = field(default_factory=dict, repr=False)

    def to(self, device: torch.device | str) -> GraspTarget:
        """This target with its tensors on ``device`` (moved once, not at every loss evaluation);
        the SDF grid keeps one copy per device itself."""
        device = torch.device(device)
        if self.object_points.device == device:
            return self
        move = {k: v.to(device) for k, v in self.segment_regions.items()}
        return GraspTarget(self.obj, self.object_points.to(device), self.object_contact.to(device), move,
                           {k: v.to(device) for k, v in self.anchor_regions.items()}, dict(self.hand_segment_contact),
                           self.sdf, dict(self.demo_separation),
                           None if self.object_facing is None else self.object_facing.to(device),
                           None if self.object_normals is None else self.object_normals.to(device))

    def as_batch(self, model: HandModel) -> TargetBatch:
        """This target alone as a :class:`TargetBatch` (built once per hand)."""
        key = ("batch", model.cache_key)
        if key not in self._index:
            self._index[key] = TargetBatch.of([self], model)
        return self._index[key]

    def segment_points(self, model: HandModel) -> dict[int, torch.Tensor]:
        """Robot surface-sample indices of each segment that has a contact region (subsampled)."""
        key = ("seg", model.cache_key)
        if key not in self._index:
            out = {}
            for s in self.segment_regions:
                idx = np.flatnonzero(model.surface.segment == s)
                if len(idx):
                    pick = np.linspace(0, len(idx) - 1, min(len(idx), SEGMENT_SAMPLES)).astype(int)
                    out[s] = torch.as_tensor(idx[pick])
            self._index[key] = out
        return self._index[key]

    def pair_tensors(self, model: HandModel):
        """Padded tensors for the pair-wise terms: (nS, SEGMENT_SAMPLES) hand-sample indices of the
        segments this hand has, (nR, REGION_SAMPLES, 3) region points, the (nS, nR) bool mask
        of matching pairs and the (nS, nR) demonstration's segment-to-region distances in cm (inf:
        unknown). Padding repeats samples, so minima are unchanged."""
        key = ("pairs", model.cache_key)
        if key not in self._index:
            segs = self.segment_points(model)
            if not segs:
                self._index[key] = None
            else:
                seg_ids = list(segs)
                idx = torch.stack([torch.as_tensor(np.resize(segs[s].numpy(), SEGMENT_SAMPLES)) for s in seg_ids])
                reg_ids = list(self.segment_regions)
                reg = torch.stack([torch.as_tensor(np.resize(self.segment_regions[r].cpu().numpy(), (REGION_SAMPLES, 3)))
                                   for r in reg_ids])
                same = torch.tensor([[s == r for r in reg_ids] for s in seg_ids])
                sep = torch.tensor([[self.demo_separation.get((s, r), float("inf")) for r in reg_ids]
                                    for s in seg_ids])
                self._index[key] = (idx, reg, same, sep)
        return self._index[key]

    def anchor_tensors(self, model: HandModel):
        """(nA,) indices into the hand's anchors and (nA, REGION_SAMPLES, 3) their regions (padded)."""
        key = ("anchors", model.cache_key)
        if key not in self._index:
            names = [a for a in self.anchor_regions if a in model.anchor_names]
            if not names:
                self._index[key] = (None, None)
            else:
                idx = torch.tensor([model.anchor_names.index(a) for a in names])
                reg = torch.stack([torch.as_tensor(np.resize(self.anchor_regions[a].cpu().numpy(), (REGION_SAMPLES, 3)))
                                   for a in names])
                self._index[key] = (idx, reg)
        return self._index[key]

    def hand_segment_contact_index(self, model: HandModel) -> list[tuple[torch.Tensor, float]]:
        key = ("hand", model.cache_key)
        if key not in self._index:
            out = []
            for s, value in self.hand_segment_contact.items():
                idx = np.flatnonzero(model.surface.segment == s)
                if len(idx):
                    out.append((torch.as_tensor(idx), value))
            self._index[key] = out
        return self._index[key]


def make_target(maps: ContactMaps, obj: ObjectMesh, finger_map: dict[str, str], scale: float = 1.0,
                sdf_resolution: int = 64, seed: int = 0) -> GraspTarget:
    """A GraspTarget from ContactMaps on ``obj`` for a hand whose fingers play ``finger_map``.

    Args:
        maps: ContactMaps on ``obj`` (demonstrated or diffused).
        finger_map: robot finger -> demonstrated finger (see retarget.finger_assignment).
        scale: the hand's object scale (the object and its contact points are scaled by it).
    """
    played_by = {h: r for r, h in finger_map.items()}
    rng = np.random.default_rng(seed)
    P = maps.object_points * scale
    regions: dict[int, list[int]] = {}
    for i in np.flatnonzero(maps.object_in_contact & (maps.object_segment >= 0)):
        name = _rename(canonical.SEGMENTS[maps.object_segment[i]], played_by)
        if name is not None:
            regions.setdefault(canonical.SEGMENT_INDEX[name], []).append(int(i))
    anchors: dict[str, list[int]] = {}
    for i in np.flatnonzero(maps.object_anchor >= 0):
        name = _rename(maps.anchor_names[maps.object_anchor[i]], played_by)
        if name is not None:
            anchors.setdefault(name, []).append(int(i))

    def pick(rows: list[int]) -> torch.Tensor:
        idx = np.asarray(rows)
        if len(idx) > REGION_SAMPLES:
            idx = rng.choice(idx, REGION_SAMPLES, replace=False)
        return torch.as_tensor(P[idx], dtype=torch.float32)

    hand_contact = {}
    for name, value in maps.hand_contact_by_segment().items():
        renamed = _rename(name, played_by)
        if renamed is not None and renamed in canonical.SEGMENT_INDEX:
            hand_contact[canonical.SEGMENT_INDEX[renamed]] = float(value)
    # how far each demonstrating segment was from every other segment's region (scaled, cm)
    separation: dict[tuple[int, int], float] = {}
    hand_seg = np.asarray(maps.hand_segment)
    for hs in np.unique(hand_seg[hand_seg >= 0]):
        name = _rename(canonical.SEGMENTS[hs], played_by)
        if name is None or name not in canonical.SEGMENT_INDEX:
            continue
        H = maps.hand_points[hand_seg == hs] * scale
        for r, rows in regions.items():
            d = np.linalg.norm(H[:, None] - P[np.asarray(rows)][None], axis=-1).min()
            separation[(canonical.SEGMENT_INDEX[name], r)] = float(d) * 100.0
    contact = maps.object_contact.copy()
    dropped = maps.object_in_contact & (maps.object_segment >= 0) & np.array(
        [_rename(canonical.SEGMENTS[s], played_by) is None if s >= 0 else False for s in maps.object_segment])
    contact[dropped] = 0.0  # contact made by a finger this hand does not have is not asked for
    sobj = obj.scaled(scale)
    return GraspTarget(sobj, torch.as_tensor(P, dtype=torch.float32), torch.as_tensor(contact, dtype=torch.float32),
                       {s: pick(r) for s, r in regions.items()}, {a: pick(r) for a, r in anchors.items()},
                       hand_contact, sobj.sdf_grid(sdf_resolution), separation,
                       torch.as_tensor(maps.object_faces_hand) if maps.params.sides == "facing" else None,
                       torch.as_tensor(maps.object_normals, dtype=torch.float32))


def _pad(tensors: list[torch.Tensor], length: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Stack (n_k, ...) tensors into (K, length, ...) by repeating each one's last row; and the
    (K, length) mask of the real rows. An empty tensor is padded with zeros (all masked)."""
    out, mask = [], torch.zeros(len(tensors), length, dtype=torch.bool)
    for k, t in enumerate(tensors):
        n = t.shape[0]
        mask[k, :n] = True
        if n == 0:
            out.append(torch.zeros(length, *t.shape[1:], dtype=t.dtype))
        else:
            out.append(torch.cat([t, t[-1:].expand(length - n, *t.shape[1:])]) if n < length else t)
    return torch.stack(out), mask


@dataclass
class TargetBatch:
    """Several GraspTargets for one hand laid out as padded tensors, so one batch of grasps can
    optimise towards different objects (row b towards target ``rows[b]``). Padding is masked out:
    every loss of a row equals its target's own (up to float rounding).

    Build with :meth:`of`; :meth:`for_rows` gives the (B, ...) tensors of a batch's rows.
    """

    targets: list[GraspTarget]
    tensors: dict[str, torch.Tensor]  # (K, ...) each, float32 / long / bool
    sdf_stack: SDFGridStack | None  # an SDFGridStack of the targets' grids (None: a target's SDF is not a grid)
    _rows: dict = field(default_factory=dict, repr=False)

    @classmethod
    def of(cls, targets: list[GraspTarget], model: HandModel) -> TargetBatch:
        t: dict[str, torch.Tensor] = {}
        N = max(len(g.object_points) for g in targets)
        t["X"], t["X_mask"] = _pad([g.object_points.cpu() for g in targets], N)
        t["contact"], _ = _pad([g.object_contact.cpu() for g in targets], N)
        pairs = [g.pair_tensors(model) for g in targets]
        nS = max([p[0].shape[0] for p in pairs if p is not None] + [1])
        nR = max([p[1].shape[0] for p in pairs if p is not None] + [1])
        empty = (torch.zeros(0, SEGMENT_SAMPLES, dtype=torch.long), torch.zeros(0, REGION_SAMPLES, 3),
                 torch.zeros(0, 0, dtype=torch.bool), torch.zeros(0, 0))
        pairs = [p if p is not None else empty for p in pairs]
        t["pair_idx"], t["pair_s"] = _pad([p[0] for p in pairs], nS)
        t["pair_reg"], t["pair_r"] = _pad([p[1].cpu() for p in pairs], nR)
        same, sep = torch.zeros(len(targets), nS, nR, dtype=torch.bool), torch.full((len(targets), nS, nR), float("inf"))
        for k, p in enumerate(pairs):
            same[k, :p[2].shape[0], :p[2].shape[1]] = p[2]
            sep[k, :p[3].shape[0], :p[3].shape[1]] = p[3]
        t["pair_same"], t["pair_sep"] = same, sep
        anchors = [g.anchor_tensors(model) if g.anchor_regions else (None, None) for g in targets]
        nA = max([a[0].shape[0] for a in anchors if a[0] is not None] + [1])
        t["anchor_idx"], t["anchor_mask"] = _pad([a[0] if a[0] is not None else torch.zeros(0, dtype=torch.long)
                                                  for a in anchors], nA)
        t["anchor_reg"], _ = _pad([a[1].cpu() if a[1] is not None else torch.zeros(0, REGION_SAMPLES, 3)
                                   for a in anchors], nA)
        P = len(model.surface.points)
        hands = [g.hand_segment_contact_index(model) for g in targets]
        nH = max([len(h) for h in hands] + [1])
        weights, values = torch.zeros(len(targets), nH, P), torch.zeros(len(targets), nH)
        hmask = torch.zeros(len(targets), nH, dtype=torch.bool)
        for k, h in enumerate(hands):
            for i, (idx, value) in enumerate(h):
                weights[k, i, idx] = 1.0 / len(idx)  # a mean over the segment's samples
                values[k, i], hmask[k, i] = value, True
        t["hand_w"], t["hand_value"], t["hand_mask"] = weights, values, hmask
        grids = [g.sdf for g in targets if isinstance(g.sdf, SDFGrid)]
        stack = SDFGridStack(grids) if len(grids) == len(targets) else None
        return cls(list(targets), t, stack)

    def for_rows(self, rows: torch.Tensor, dtype: torch.dtype, device: torch.device) -> dict[str, Any]:
        """The (B, ...) tensors of rows ``rows`` ((B,) long target indices), on ``device``, floats in
        ``dtype`` (and under ``any``, which terms have anything to compute); built once per rows,
        dtype and device."""
        key = (tuple(rows.tolist()), dtype, str(device))
        if key not in self._rows:
            r = rows.cpu()
            self._rows[key] = {k: (v[r].to(device=device, dtype=dtype) if v.is_floating_point() else v[r].to(device))
                               for k, v in self.tensors.items()}
            self._rows[key]["rows"] = rows.to(device)
            # which terms have anything to compute, decided once (not a device sync every step)
            self._rows[key]["any"] = {name: bool(self.tensors[mask][r].any())
                                      for name, mask in (("hand", "hand_mask"), ("pairs", "pair_s"),
                                                         ("anchors", "anchor_mask"))}
        return self._rows[key]

    def sdf(self, pts: torch.Tensor, rows: torch.Tensor) -> torch.Tensor:
        """(B, P, 3) points, row b in target ``rows[b]``'s object frame -> (B, P) its SDF, metres."""
        if self.sdf_stack is not None:
            return self.sdf_stack.at(pts, rows)
        out = pts.new_zeros(pts.shape[:2])
        for k in rows.unique().tolist():
            sel = rows == k
            out[sel] = self.targets[k].sdf(pts[sel])
        return out
