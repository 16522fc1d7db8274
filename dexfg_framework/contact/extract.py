"""Contact extraction, as the paper's equations (section "Knuckle-level Hand-Object Contact").

For object surface samples P_O and the demonstrator hand M_h:

    d(P_O, M_h) = max(0, SDF(P_O | M_h))
    Omega_O     = 1 - 2 (sigmoid(2 d) - 0.5)              d in centimetres

The paper writes d without a unit; with d in centimetres the map is 1 at contact, 0.54 at
5 mm, 0.24 at 1 cm and 0.04 at 2 cm (in metres it would stay above 0.99 for every point
of a hand-sized scene), so ``contact_scale`` is 2 per cm = 200 per metre.

* Contact points O^c: samples within ``contact_distance`` of the hand. With ``sides="facing"``
  only those the hand lies in front of (:func:`faces_hand`): a finger on one face of a part thinner
  than the distance (a key's blade, a mug's wall) comes within it of the far face too, which it
  does not touch. ``sides="both"`` counts every sample within the distance (as before).
  Omega_O itself is the paper's equation either way.
* Knuckle-level labels: each p in O^c takes the segment of its nearest hand sample,
  argmin_j min_{x in P^{M_h^j}} ||p - x||^2 (Alg. 1, line 5).
* Anchor labels: pi(p) = the nearest anchor, Delta(p) = ||p - pi(p)||^2; O^{A_i} are the
  contact points whose nearest anchor is A_i and that lie within ``anchor_radius`` of it.
* Hand side: Omega_{M_h^i} = 1 - 2 (sigmoid(2 max(0, SDF(P^{M_h^i} | O))) - 0.5), concatenated
  over segments; M_h^c are hand samples within ``contact_distance`` of the object.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
import torch
from scipy.spatial import cKDTree

from dexfg_framework import canonical
from dexfg_framework.atomic import atomic_path
from dexfg_framework.errors import DexfgError

if TYPE_CHECKING:
    from dexfg_framework.contact.posed_hand import PosedHand
    from dexfg_framework.objects.mesh import ObjectMesh


@dataclass(frozen=True)
class ContactParams:
    n_object_points: int = 2048
    seed: int = 0
    contact_scale: float = 200.0  # per metre: the paper's sigmoid(2 d) with d in cm
    contact_distance: float = 0.005  # m: O^c and M_h^c
    anchor_radius: float = 0.02  # m: a contact point joins O^{A_i} within this of anchor i
    sides: str = "both"  # O^c: "facing" (samples the hand lies in front of) or "both" (any within the distance)


CONTACT_SIDES = ("facing", "both")
TOUCH_DISTANCE = 1e-3  # m: a sample this close to the hand counts as touched from either side
_SIDE_STEP = 5e-4  # m: the step along the normal that tells which side the hand lies on


ArrayT = TypeVar("ArrayT", np.ndarray, torch.Tensor)


def contact_value(d: ArrayT, scale: float = 200.0) -> ArrayT:
    """The paper's contact map Omega = 1 - 2 (sigmoid(scale * max(0, d)) - 0.5), in [0, 1], of
    signed distances ``d`` in metres (NumPy array or torch tensor, any shape). The default scale is
    the paper's sigmoid(2 d) with d in centimetres."""
    if isinstance(d, torch.Tensor):
        return 1.0 - 2.0 * (torch.sigmoid(scale * torch.relu(d)) - 0.5)
    d = np.maximum(d, 0.0)
    return 1.0 - 2.0 * (1.0 / (1.0 + np.exp(-scale * d)) - 0.5)


def faces_hand(signed_distance, points: ArrayT, normals: ArrayT, distance: ArrayT,
               contact_distance: float) -> ArrayT:
    """(N,) bool: which of the (N, 3) object samples with outward ``normals`` have the hand in front
    of them: within TOUCH_DISTANCE of it (``distance``, (N,), metres; either side), or their nearest
    hand point on the outer side (the distance falls as the sample moves out along its normal), or
    some part of the hand inside the ball of radius contact_distance / 2 that touches the surface at
    the sample from outside (every point of which is within ``contact_distance`` of the sample, in
    front of it; so a finger on the far face of a thin part, the nearest, does not hide one in front).
    ``signed_distance``: (..., 3) -> (...) distance to the hand, of the array type of ``points``
    (NumPy or torch)."""
    ahead = signed_distance(points + _SIDE_STEP * normals)
    behind = signed_distance(points - _SIDE_STEP * normals)
    r = contact_distance / 2
    in_front = signed_distance(points + r * normals) <= r
    return (distance <= TOUCH_DISTANCE) | (ahead <= behind) | in_front


def check_sides(sides: str, where: str = "contact sides") -> str:
    """``sides`` if it is one of CONTACT_SIDES, else a DexfgError naming ``where`` and the value."""
    if sides not in CONTACT_SIDES:
        raise DexfgError(f"{where} {sides!r}: give one of {', '.join(CONTACT_SIDES)}")
    return sides


@dataclass
class ContactMaps:
    """Everything extracted from one demonstration (object frame, metres).

    Object side, (N,) per sample: distance to the hand (clamped at 0), contact value, in-contact
    flag, segment label (-1 off contact), nearest anchor index into ``anchor_names`` (-1 off
    contact or beyond ``anchor_radius``) and its distance, and whether the hand lies in front of it
    (:func:`faces_hand`; all True where ``params.sides`` is "both"). Hand side, (P,) per hand sample.
    """

    object_points: np.ndarray
    object_normals: np.ndarray
    object_distance: np.ndarray
    object_contact: np.ndarray
    object_in_contact: np.ndarray
    object_segment: np.ndarray
    object_anchor: np.ndarray
    object_anchor_distance: np.ndarray
    hand_points: np.ndarray
    hand_segment: np.ndarray
    hand_distance: np.ndarray
    hand_contact: np.ndarray
    hand_in_contact: np.ndarray
    anchor_names: list[str]
    anchors: np.ndarray
    params: ContactParams = field(default_factory=ContactParams)
    object_faces_hand: np.ndarray | None = None  # (N,) bool; None (sides "both", maps saved before it): all

    def __post_init__(self):
        if self.object_faces_hand is None:
            self.object_faces_hand = np.ones(len(self.object_points), dtype=bool)

    def segment_counts(self) -> dict[str, int]:
        """Object contact points per canonical segment (segments with none left out)."""
        ids, n = np.unique(self.object_segment[self.object_segment >= 0], return_counts=True)
        return {canonical.SEGMENTS[i]: int(c) for i, c in zip(ids, n)}

    def anchor_counts(self) -> dict[str, int]:
        ids, n = np.unique(self.object_anchor[self.object_anchor >= 0], return_counts=True)
        return {self.anchor_names[i]: int(c) for i, c in zip(ids, n)}

    def hand_contact_by_segment(self) -> dict[str, float]:
        """Mean hand-side contact value of each segment's samples."""
        out = {}
        for i, name in enumerate(canonical.SEGMENTS):
            sel = self.hand_segment == i
            if sel.any():
                out[name] = float(self.hand_contact[sel].mean())
        return out

    def summary(self) -> dict:
        return {
            "n_object_points": int(len(self.object_points)),
            "n_contact_points": int(self.object_in_contact.sum()),
            "segment_counts": self.segment_counts(),
            "anchor_counts": self.anchor_counts(),
            "n_hand_points": int(len(self.hand_points)),
            "n_hand_contact_points": int(self.hand_in_contact.sum()),
            "max_object_contact": float(self.object_contact.max()),
            "params": self.params.__dict__,
        }

    def save(self, path: Path | str) -> Path:
        """Write all arrays to an ``.npz`` (no pickles) atomically."""
        path = Path(path)
        arrays: dict[str, Any] = {k: v for k, v in self.__dict__.items() if isinstance(v, np.ndarray)}
        arrays["anchor_names"] = np.array(self.anchor_names, dtype="U40")
        arrays["params"] = np.array(json.dumps(self.params.__dict__))
        with atomic_path(path, ".npz") as tmp:
            np.savez_compressed(tmp, **arrays)
        return path

    @classmethod
    def load(cls, path: Path | str) -> ContactMaps:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
        names = [str(x) for x in data.pop("anchor_names")]
        params = ContactParams(**json.loads(str(data.pop("params"))))
        return cls(**data, anchor_names=names, params=params)


def extract_contact(obj: ObjectMesh, hand: PosedHand, params: ContactParams = ContactParams()) -> ContactMaps:
    """Contact maps of a demonstration: ``obj`` an ObjectMesh, ``hand`` a PosedHand, same frame."""
    P, N = obj.sample_surface(params.n_object_points, params.seed)
    d_obj = np.maximum(hand.signed_distance(P), 0.0)
    omega_o = contact_value(d_obj, params.contact_scale)
    in_contact = d_obj <= params.contact_distance
    facing = None  # "both": not computed (three more hand SDF queries at every extraction), all facing
    if check_sides(params.sides, "ContactParams.sides") == "facing":
        facing = faces_hand(hand.signed_distance, P, N, d_obj, params.contact_distance)
        in_contact &= facing

    labelled = hand.segment >= 0
    seg = np.full(len(P), -1, dtype=np.int64)
    if in_contact.any() and labelled.any():
        _, nearest = cKDTree(hand.points[labelled]).query(P[in_contact])
        seg[in_contact] = hand.segment[labelled][nearest]

    anchor = np.full(len(P), -1, dtype=np.int64)
    anchor_d = np.full(len(P), np.inf)
    if in_contact.any() and len(hand.anchors):
        dist, idx = cKDTree(hand.anchors).query(P[in_contact])
        close = dist <= params.anchor_radius
        rows = np.flatnonzero(in_contact)
        anchor[rows[close]] = idx[close]
        anchor_d[rows] = dist

    d_hand = np.maximum(obj.signed_distance_exact(hand.points), 0.0)
    return ContactMaps(
        object_points=P, object_normals=N, object_distance=d_obj, object_contact=omega_o,
        object_in_contact=in_contact, object_segment=seg, object_anchor=anchor, object_anchor_distance=anchor_d,
        hand_points=hand.points, hand_segment=hand.segment, hand_distance=d_hand,
        hand_contact=contact_value(d_hand, params.contact_scale), hand_in_contact=d_hand <= params.contact_distance,
        anchor_names=list(hand.anchor_names), anchors=hand.anchors, params=params, object_faces_hand=facing)
