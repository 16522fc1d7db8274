"""The paper's functional grasp losses (step 5), for any hand, batched over B grasps.

    L = L_C + L_A + L_G + L_IP + L_SP

* L_C, contact consistency: |Omega_O - Omega_O^| (object contact map from the hand's signed
  distance at the object samples) + |Omega_M - Omega_M^| (hand contact map from the object's SDF
  at the hand samples, compared per segment with the demonstrating hand's) + lambda1 * sum_i
  dis(M^i, O^{M^i}) (each hand segment to the object region its demo counterpart touched)
  - lambda2 * sum_i sum_{j != i} min(dis(M^i, O^{M^j}), d1) (other segments' regions repel,
  truncated at d1; the paper prints max, which would have no gradient below d1). An addition
  (``demo_floor``, on by default): each pair is truncated at the smaller of d1 and the distance
  the demonstrating hand's segment i itself kept from region j. Without it, neighbouring phalanges
  (always within d1 of each other's regions) and tight precision grasps (a pen's tripod regions lie
  1-2 cm apart) are pushed apart by more than the attraction pulls them in, and the optimum leaves
  the demonstrated grasp; with it, the demonstration's own configuration is a minimum of the term.
  Optional (``coverage``, off by default: an addition, issue 19.4): each segment's own region
  covered, not just touched: sum_i mean_{o in O^{M^i}} dis(o, M^i). It raises the optimised
  grasps' functionality recall (0.55 to 0.79 at weight 30, Allegro, docs/evaluation/README.md)
  but the MuJoCo refinement gives most of that back, so it is not the default.
  Optional (``surface_coverage``, off by default, issue 19.4): the same region covered from the
  surface: sum_i mean_{o in O^{M^i}} relu(SDF_{M^i}(o) - m), the exact distance of each region sample
  to segment i's collision shapes beyond a margin m (``coverage_margin``, cm, below the 5 mm contact
  distance), so a segment is pulled until its region lies within m of it and no deeper, and the
  penetration terms keep it on the surface (``coverage`` measures to the segment's surface samples
  and pulls as long as the mean falls, into the object).
  Optional (``spill``, off by default, issue 19.4): the demonstrated regions' complement kept
  clear: sum_o [o outside the demonstration's contact] * relu(s - SDF_hand(o)), s
  (``spill_distance``, cm) the contact distance, so the object samples the demonstration did not
  touch are not touched either (functionality precision).
* L_A, anchors: sum_i [dis(A^i, O^{A^i}) > d2] * dis(A^i, O^{A^i}).
* L_G, gesture: lambda3 |q - q^|_1 + lambda4 |t - t^|_1 + lambda5 D(R, R^) (quaternion distance).
* L_IP, interpenetration: lambda6 * sum relu(-SDF_hand(object samples)); also (an addition,
  switchable) the hand samples inside the object from its SDF grid, so thin parts cannot slip
  between object samples.
* L_SP, self-penetration: lambda7 * the hand model's self-penetration.

Lengths are in centimetres inside the losses, as the paper's thresholds (d1 = 2.5 cm, d2 = 1 cm)
and contact map (sigmoid of 2d, d in cm). Every term can be switched off by a zero weight.
"""
from __future__ import annotations

from dataclasses import dataclass
from dataclasses import replace
from typing import TYPE_CHECKING

import torch

from dexfg_framework.contact.extract import contact_value
from dexfg_framework.errors import DexfgError
from dexfg_framework.geometry.distance import set_distance
from dexfg_framework.geometry.transforms import rotation_angle
from dexfg_framework.optim.target import TargetBatch

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.optim.target import GraspTarget

CM = 100.0  # metres -> centimetres


@dataclass(frozen=True)
class LossWeights:
    object_map: float = 1.0  # |Omega_O - Omega_O^|
    hand_map: float = 1.0  # |Omega_M - Omega_M^|
    lambda1: float = 5.0  # pair-wise attraction
    coverage: float = 0.0  # each region sample to its segment (mean, cm): the region covered, not just touched
    surface_coverage: float = 0.0  # each region sample's distance to its segment beyond coverage_margin (mean)
    coverage_margin: float = 0.3  # cm: surface_coverage asks no closer than this
    spill: float = 0.0  # hand within spill_distance of object samples the demonstration did not touch (sum, cm)
    spill_distance: float = 0.5  # cm: the contact distance of functionality precision and recall
    lambda2: float = 2.0  # non-pair repulsion
    d1: float = 2.5  # cm, repulsion truncation
    demo_floor: float = 1.0  # 1: truncate each pair at min(d1, the demonstration's own distance); 0: at d1
    anchor: float = 1.0  # L_A
    d2: float = 1.0  # cm, anchor activation
    lambda3: float = 5.0  # joints
    lambda4: float = 5.0  # translation
    lambda5: float = 2.0  # rotation
    lambda6: float = 1.0  # object samples inside the hand
    hand_in_object: float = 1.0  # hand samples inside the object (an addition to the paper)
    lambda7: float = 1.0  # self-penetration

    def without(self, *names: str) -> LossWeights:
        """A copy with the named weights set to 0 (ablations)."""
        return replace(self, **{n: 0.0 for n in names})


def category_weights(category, planner: str | None = "dexfg", hand: str | None = None) -> dict[str, float]:
    """A category's own loss weights for ``planner``'s optimisation of ``hand``'s grasps: its
    category.yaml's ``synthesis.weights``, then ``synthesis.hands[hand]`` over them; {} without
    them, or for a planner other than DexFG's (None: the default, DexFG's), which does not optimise
    these losses. Every name (every hand's too, ``hand`` or not) is checked against
    :class:`LossWeights`."""
    spec = category.spec.synthesis
    if spec is None or planner not in (None, "dexfg"):
        return {}
    fields = LossWeights.__dataclass_fields__
    for where, weights in [("synthesis.weights", spec.weights)] + [
            (f"synthesis.hands.{h}", w) for h, w in spec.hands.items()]:
        bad = [n for n in weights if n not in fields]
        if bad:
            raise DexfgError(f"{category.folder / 'category.yaml'}: {where}: {', '.join(bad)} "
                             f"{'is' if len(bad) == 1 else 'are'} not a loss weight (have {', '.join(fields)})")
    return {**spec.weights, **spec.hands.get(hand or "", {})}


def grasp_losses(model: HandModel, q: torch.Tensor, wrist: torch.Tensor, target: GraspTarget | TargetBatch,
                 init_q: torch.Tensor, init_wrist: torch.Tensor, w: LossWeights = LossWeights(),
                 rows: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
    """Every loss term, (B,) each, and their sum under ``total``.

    Args:
        model: the robot HandModel; q: (B, Ja); wrist: (B, 4, 4) palm-frame poses in the object frame.
        target: a :class:`~dexfg_framework.optim.target.GraspTarget` for this hand and object, or a
            :class:`~dexfg_framework.optim.target.TargetBatch` of several with ``rows`` ((B,) long:
            the target of each row; default: all the first).
        init_q, init_wrist: (B, Ja), (B, 4, 4) the initial grasp (gesture consistency).
    """
    batch = target if isinstance(target, TargetBatch) else target.as_batch(model)
    B = q.shape[0]
    rows = torch.zeros(B, dtype=torch.long) if rows is None else rows
    t = batch.for_rows(rows, q.dtype, q.device)
    T = model.forward_kinematics(q, wrist)
    pts, _ = model.surface_points(T)  # (B, P, 3)
    out: dict[str, torch.Tensor] = {}
    zero = q.new_zeros(B)

    # object side: the hand's signed distance at the object samples (padding masked out)
    mask = t["X_mask"]
    d_obj = model.signed_distance(T, t["X"])  # (B, N) metres
    omega_o = contact_value(d_obj)
    out["object_map"] = ((omega_o - t["contact"]).abs() * mask).sum(1) / mask.sum(1) if w.object_map else zero
    out["interpenetration"] = (torch.relu(-d_obj) * mask).sum(1) * CM if w.lambda6 else zero
    out["spill"] = _spill(d_obj, t["contact"], mask, w.spill_distance) if w.spill else zero

    # hand side: the object's SDF at the hand samples
    d_hand = batch.sdf(pts, t["rows"])  # (B, P) metres
    out["hand_in_object"] = torch.relu(-d_hand).sum(1) * CM if w.hand_in_object else zero
    hm = t["hand_mask"]
    if w.hand_map and t["any"]["hand"]:
        seg = torch.einsum("bp,bhp->bh", contact_value(d_hand), t["hand_w"])  # each segment's mean
        out["hand_map"] = ((seg - t["hand_value"]).abs() * hm).sum(1) / hm.sum(1).clamp_min(1)
    else:
        out["hand_map"] = zero

    # pair-wise attraction and non-pair repulsion between segments and contact regions
    if (w.lambda1 or w.lambda2) and t["any"]["pairs"]:
        idx, reg = t["pair_idx"], t["pair_reg"]  # (B, nS, Ks), (B, nR, Kr, 3)
        hand = torch.gather(pts, 1, idx.reshape(B, -1, 1).expand(-1, -1, 3))  # (B, nS * Ks, 3)
        d = set_distance(hand.reshape(*idx.shape, 3), reg) * CM  # (B, nS, nR)
        valid = t["pair_s"][:, :, None] & t["pair_r"][:, None, :]
        same = t["pair_same"]
        out["attraction"] = (d * (same & valid)).sum((1, 2))
        sep = t["pair_sep"]
        floor = torch.clamp(sep, max=w.d1) if w.demo_floor else torch.full_like(sep, w.d1)
        out["repulsion"] = (torch.minimum(d, floor) * (~same & valid)).sum((1, 2))
        out["coverage"] = _coverage(hand.reshape(*idx.shape, 3), reg, same & valid) if w.coverage else zero
        out["surface_coverage"] = (_surface_coverage(model, T, idx, reg, same & valid, w.coverage_margin)
                                   if w.surface_coverage else zero)
    else:
        out["attraction"], out["repulsion"], out["coverage"], out["surface_coverage"] = zero, zero, zero, zero

    # anchors: each active anchor to the nearest point of its contact region
    am = t["anchor_mask"]
    if w.anchor and t["any"]["anchors"]:
        A = torch.gather(model.anchors(T), 1, t["anchor_idx"][..., None].expand(-1, -1, 3))  # (B, nA, 3)
        d = (A[:, :, None] - t["anchor_reg"]).norm(dim=-1).amin(-1) * CM  # (B, nA)
        out["anchor"] = (torch.where(d > w.d2, d, torch.zeros_like(d)) * am).sum(1)
    else:
        out["anchor"] = zero

    # gesture consistency
    out["gesture_joints"] = (q - init_q).abs().sum(1)
    out["gesture_translation"] = (wrist[:, :3, 3] - init_wrist[:, :3, 3]).abs().sum(1) * CM
    out["gesture_rotation"] = rotation_angle(init_wrist[:, :3, :3], wrist[:, :3, :3])
    out["self_penetration"] = model.self_penetration(T) * CM if w.lambda7 else zero

    out["total"] = (w.object_map * out["object_map"] + w.hand_map * out["hand_map"]
                    + w.lambda1 * out["attraction"] - w.lambda2 * out["repulsion"] + w.coverage * out["coverage"]
                    + w.surface_coverage * out["surface_coverage"] + w.spill * out["spill"]
                    + w.anchor * out["anchor"]
                    + w.lambda3 * out["gesture_joints"] + w.lambda4 * out["gesture_translation"]
                    + w.lambda5 * out["gesture_rotation"] + w.lambda6 * out["interpenetration"]
                    + w.hand_in_object * out["hand_in_object"] + w.lambda7 * out["self_penetration"])
    return out


def _spill(d_obj: torch.Tensor, contact: torch.Tensor, mask: torch.Tensor, distance: float) -> torch.Tensor:
    """(B,) the sum over the object samples of how far (cm) the hand comes within ``distance``
    (cm) of each sample the demonstration did not touch (its contact map below the map's value at
    ``distance``, as :func:`~dexfg_framework.evaluate.metrics.demonstration_touches` counts).

    d_obj: (B, N) the hand's signed distance at the object samples, metres; contact: (B, N) the
    demonstration's diffused contact map; mask: (B, N) 1 for real samples, 0 for padding.
    """
    at = contact_value(torch.tensor(distance / CM, dtype=d_obj.dtype, device=d_obj.device))
    outside = contact < at - 1e-6
    near = torch.relu(distance - d_obj * CM)  # deeper inside the hand counts more, without a cap
    return (near * outside * mask).sum(1)  # a sum, as the interpenetration term's


def _surface_coverage(model: HandModel, T: torch.Tensor, idx: torch.Tensor, reg: torch.Tensor, same: torch.Tensor,
                      margin: float) -> torch.Tensor:
    """(B,) sum over segments of the mean over their own region's samples of relu(d - margin), d the
    exact distance (cm) of the sample to the segment's collision shapes.

    T: (B, L, 4, 4) link poses; idx: (B, nS, Ks) each pair row's hand-sample indices (their segment
    is the row's); reg: (B, nR, Kr, 3) region samples; same: (B, nS, nR) bool, a segment's own
    (valid) region; margin: cm.
    """
    B, nS = idx.shape[:2]
    has = same.any(-1)  # (B, nS)
    own = same.float().argmax(-1)  # (B, nS)
    r = torch.gather(reg, 1, own[..., None, None].expand(-1, -1, reg.shape[2], 3))  # (B, nS, Kr, 3)
    seg = torch.as_tensor(model.surface.segment, device=idx.device)[idx[:, :, 0]]  # (B, nS) canonical ids
    shape_seg = torch.as_tensor(model.shape_segments, device=idx.device)  # (S,)
    d = model.shape_signed_distance(T, r.reshape(B, -1, 3)).reshape(B, nS, r.shape[2], -1)  # (B, nS, Kr, S)
    mine = (shape_seg[None, None, :] == seg[:, :, None])[:, :, None, :]  # (B, nS, 1, S)
    d = torch.where(mine, d, torch.full_like(d, float("inf"))).amin(-1)  # (B, nS, Kr) metres
    d = torch.where(torch.isfinite(d), d, torch.zeros_like(d))  # a segment without shapes asks nothing
    return (torch.relu(d * CM - margin).mean(-1) * has).sum(1)


def _coverage(hand: torch.Tensor, reg: torch.Tensor, same: torch.Tensor) -> torch.Tensor:
    """(B,) sum over segments of the mean distance (cm) from each sample of the segment's own contact
    region to the nearest of its hand samples: 0 only where the segment lies along all of its region.

    hand: (B, nS, Ks, 3) segment samples; reg: (B, nR, Kr, 3) region samples; same: (B, nS, nR) bool,
    a segment's own (valid) region. The nearest hand sample is found without autograd and only its
    distance is differentiated (as :func:`~dexfg_framework.geometry.distance.set_distance`).
    """
    B, nS, Ks, _ = hand.shape
    has = same.any(-1)  # (B, nS)
    own = same.float().argmax(-1)  # (B, nS): the segment's region (any, where it has none)
    r = torch.gather(reg, 1, own[..., None, None].expand(-1, -1, reg.shape[2], 3))  # (B, nS, Kr, 3)
    with torch.no_grad():
        near = torch.cdist(r.reshape(B * nS, -1, 3), hand.reshape(B * nS, Ks, 3)).argmin(-1)  # (B nS, Kr)
    h = torch.gather(hand.reshape(B * nS, Ks, 3), 1, near[..., None].expand(-1, -1, 3)).reshape(r.shape)
    d = (h - r).norm(dim=-1).mean(-1) * CM  # (B, nS)
    return (d * has).sum(1)
