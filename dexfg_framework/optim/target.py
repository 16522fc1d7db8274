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
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework import canonical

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
                           self.sdf, dict(self.demo_separation))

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
                       hand_contact, sobj.sdf_grid(sdf_resolution), separation)
