"""Author a demonstration: pose the demonstrator hand so chosen segments or anchors touch
named regions of an object, without penetrating it, and save the grasp as a demo file.

The author gives a rough starting pose (wrist and canonical joints) and targets such as
``index_distal_pad: trigger``; a batch of perturbed starts is optimised with Adam on

    sum_targets dist(target, region surface) + w_pen * sum relu(-SDF_O(hand points) - tol)
    + w_pen * sum relu(-SDF_H(object points) - tol) + w_self * self-penetration + w_reg * |q - q_start|_1

with joints kept inside their limits, and the best start is kept. The region ``surface`` is the
whole object (for meshes from files, which have no named regions).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from dexfg_framework import canonical
from dexfg_framework.errors import DexfgError
from dexfg_framework.geometry.transforms import axis_angle_to_matrix, matrix_to_quaternion, quaternion_to_matrix

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh


@dataclass
class AuthorConfig:
    steps: int = 400
    starts: int = 6
    lr: float = 0.01
    seed: int = 0
    w_penetration: float = 5.0  # per metre of summed penetration depth over the hand samples
    w_self: float = 10.0
    w_regular: float = 0.02
    w_untargeted: float = 0.0  # push untargeted fingertips away from the object (unused by default)
    jitter_position: float = 0.01  # m, perturbation of the extra starts
    jitter_angle: float = 0.15  # rad
    region_points: int = 3000
    sdf_resolution: int = 128  # grid for the penetration term (cell ~1.5 mm on a mug)
    # depth allowed before the penetration term acts: absorbs the grid's interpolation error at
    # edges, which would otherwise hold a touching hand a few millimetres off (like soft skin)
    penetration_tolerance: float = 0.0005
    # object surface samples tested against the hand's own signed distance: the penetration is
    # two-sided, so a thin object part (a scissor ring, a key) cannot slip between hand samples
    object_points: int = 2048


@dataclass
class AuthorResult:
    q: torch.Tensor  # (1, Ja)
    wrist: torch.Tensor  # (1, 4, 4)
    target_distance: dict[str, float]  # m, per target
    max_penetration: float  # m, deepest hand sample inside the object
    object_in_hand: float  # m, deepest object sample inside the hand
    self_penetration: float
    loss: float
    history: list[float] = field(default_factory=list)


#: Hand samples per targeted segment used by the attraction term.
_SEGMENT_SAMPLES = 128


def _target_points(model, key: str):
    """Which hand geometry a target names: ('anchor', index) or ('segment', sample mask)."""
    if key in model.anchor_names:
        return "anchor", model.anchor_names.index(key)
    if key in canonical.SEGMENT_INDEX:
        idx = np.flatnonzero(model.surface.segment == canonical.SEGMENT_INDEX[key])
        if len(idx) == 0:
            raise DexfgError(f"hand {model.name!r} has no surface on segment {key!r}")
        # an evenly spread subset is enough to find the segment's closest point, and much cheaper
        pick = np.linspace(0, len(idx) - 1, min(len(idx), _SEGMENT_SAMPLES)).astype(int)
        return "segment", torch.as_tensor(idx[pick])
    raise DexfgError(f"target {key!r} is neither a canonical anchor nor a segment of hand {model.name!r}")


def author_grasp(model: HandModel, obj: ObjectMesh, targets: dict[str, str], q_start: torch.Tensor,
                 wrist_start: torch.Tensor,
                 cfg: AuthorConfig = AuthorConfig()) -> AuthorResult:
    """Optimise the demonstrator hand's pose so ``targets`` (segment/anchor -> region) touch the object.

    Args:
        model: the demonstrator HandModel; obj: an ObjectMesh with regions.
        q_start: (1, Ja) starting joints; wrist_start: (1, 4, 4) starting palm-frame pose.
    """
    dtype = torch.float64
    torch.manual_seed(cfg.seed)
    goals = _region_goals(model, obj, targets, cfg)
    lo, hi = (torch.as_tensor(x, dtype=dtype) for x in (model.lower, model.upper))
    q0 = q_start.to(dtype).expand(cfg.starts, -1).clone()
    r_init, t_init = _perturbed_starts(wrist_start, cfg)
    loss_fn = _AuthorLoss(model, obj, goals, q0, wrist_start[0, :3, :3].to(dtype), cfg)
    q = q0.clone().requires_grad_()
    r = r_init.requires_grad_()
    t = t_init.requires_grad_()
    # a short second-moment memory: a penetration spike must not stall the small target
    # gradients that follow it for hundreds of steps (as Adam's default beta2 = 0.999 does)
    opt = torch.optim.Adam([{"params": [q], "lr": cfg.lr * 3}, {"params": [r], "lr": cfg.lr},
                            {"params": [t], "lr": cfg.lr * 0.2}], betas=(0.8, 0.9))
    # a cosine schedule damps Adam's overshoot as the hand settles onto the object
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=max(cfg.steps, 1), eta_min=cfg.lr * 0.05)
    history = []
    for _ in range(cfg.steps):
        opt.zero_grad()
        loss, *_ = loss_fn(q, r, t)
        loss.sum().backward()
        opt.step()
        schedule.step()
        with torch.no_grad():
            q.copy_(torch.maximum(torch.minimum(q, hi), lo))
        history.append(float(loss.detach().min()))
    with torch.no_grad():
        loss, _, _, self_pen, W = loss_fn(q, r, t)
        best = int(loss.argmin())
        return _report(model, obj, goals, q[best:best + 1].detach().clone(), W[best:best + 1].detach().clone(),
                       float(self_pen[best]), float(loss[best]), history, cfg)


#: A target as the loss sees it: (target key, what it names on the hand, (M, 3) region surface points).
_Goal = tuple[str, tuple[str, Any], torch.Tensor]


def _region_goals(model: HandModel, obj: ObjectMesh, targets: dict[str, str], cfg: AuthorConfig) -> list[_Goal]:
    """Each target with the hand geometry it names and the surface samples of its region."""
    P, _ = obj.sample_surface(cfg.region_points, cfg.seed + 7)
    masks = obj.region_masks(P)
    masks["surface"] = np.ones(len(P), dtype=bool)  # the whole object, for meshes without regions
    goals = []
    for key, region in targets.items():
        if region not in masks:
            raise DexfgError(f"object {obj.name!r} has no region {region!r} (has {', '.join(masks)})")
        pts = P[masks[region]]
        if len(pts) == 0:
            raise DexfgError(f"region {region!r} of {obj.name!r} contains no surface")
        goals.append((key, _target_points(model, key), torch.as_tensor(pts, dtype=torch.float64)))
    return goals


def _perturbed_starts(wrist_start: torch.Tensor, cfg: AuthorConfig) -> tuple[torch.Tensor, torch.Tensor]:
    """(starts, 3) axis-angle offsets and (starts, 3) palm positions: the first start exactly the
    author's, the rest perturbed by ``jitter_angle`` / ``jitter_position``."""
    rng = np.random.default_rng(cfg.seed)
    B, dtype = cfg.starts, torch.float64
    r_init = torch.zeros(B, 3, dtype=dtype)
    t_init = wrist_start[0, :3, 3].to(dtype).expand(B, 3).clone()
    if B > 1:
        r_init[1:] = torch.as_tensor(rng.normal(0, cfg.jitter_angle, (B - 1, 3)), dtype=dtype)
        t_init[1:] += torch.as_tensor(rng.normal(0, cfg.jitter_position, (B - 1, 3)), dtype=dtype)
    return r_init, t_init


class _AuthorLoss:
    """The authoring loss of a batch of poses (see the module docstring)."""

    def __init__(self, model: HandModel, obj: ObjectMesh, goals: list[_Goal], q0: torch.Tensor, R0: torch.Tensor,
                 cfg: AuthorConfig):
        self.model, self.goals, self.q0, self.R0, self.cfg = model, goals, q0, R0, cfg
        self.sdf = obj.sdf_grid(cfg.sdf_resolution)
        X_np, _ = obj.sample_surface(cfg.object_points, cfg.seed + 11)
        self.X = torch.as_tensor(X_np, dtype=torch.float64)[None].expand(len(q0), -1, -1)

    def __call__(self, q: torch.Tensor, r: torch.Tensor, t: torch.Tensor):
        """(B, Ja) joints, (B, 3) axis-angle offsets from the start, (B, 3) palm positions ->
        (B,) loss, (B, targets) distances (m), (B,) penetration, (B,) self-penetration, (B, 4, 4) palm poses."""
        model, cfg, B = self.model, self.cfg, len(q)
        W = torch.zeros(B, 4, 4, dtype=q.dtype)
        W[:, :3, :3] = self.R0 @ axis_angle_to_matrix(r)
        W[:, :3, 3] = t
        W[:, 3, 3] = 1
        T = model.forward_kinematics(q, W)
        pts, _ = model.surface_points(T)
        anchors = model.anchors(T)
        dists = []
        for _, (kind, which), region_pts in self.goals:
            x = anchors[:, which:which + 1] if kind == "anchor" else pts[:, which]
            dists.append(torch.cdist(x, region_pts[None].expand(B, -1, -1)).amin(dim=(1, 2)))  # (B,)
        dist = torch.stack(dists, 1)
        pen = torch.relu(-self.sdf(pts) - cfg.penetration_tolerance).sum(1)
        pen = pen + torch.relu(-model.signed_distance(T, self.X) - cfg.penetration_tolerance).sum(1)
        self_pen = model.self_penetration(T)
        reg = (q - self.q0).abs().sum(1)
        loss = dist.sum(1) + cfg.w_penetration * pen + cfg.w_self * self_pen + cfg.w_regular * reg
        return loss, dist, pen, self_pen, W


def _report(model: HandModel, obj: ObjectMesh, goals: list[_Goal], q: torch.Tensor, W: torch.Tensor,
            self_pen: float, loss: float, history: list[float], cfg: AuthorConfig) -> AuthorResult:
    """The chosen (1, Ja) grasp at palm pose (1, 4, 4) measured at full resolution: exact (not grid)
    penetration, and target distances over every sample of a segment and of its region."""
    T = model.forward_kinematics(q, W)
    pts, _ = model.surface_points(T)
    exact = obj.signed_distance_exact(pts[0].numpy())
    X_full, _ = obj.sample_surface(8192, cfg.seed + 13)
    in_hand = model.signed_distance(T, torch.as_tensor(X_full, dtype=q.dtype)[None])[0]
    anchors = model.anchors(T)
    full = {}
    for key, (kind, which), region_pts in goals:
        x = anchors[0, which:which + 1] if kind == "anchor" else \
            pts[0, torch.as_tensor(model.surface.segment == canonical.SEGMENT_INDEX[key])]
        full[key] = float(torch.cdist(x, region_pts).min())
    return AuthorResult(q, W, full, float(max(0.0, -exact.min())), max(0.0, -float(in_hand.min())), self_pen,
                        loss, history)


def wrist_to_pose(W: torch.Tensor) -> tuple[list[float], list[float]]:
    """(1, 4, 4) -> (position, wxyz quaternion) lists."""
    return W[0, :3, 3].tolist(), matrix_to_quaternion(W[0, :3, :3]).tolist()


def pose_to_wrist(position, quaternion_wxyz) -> torch.Tensor:
    W = torch.eye(4, dtype=torch.float64)[None].clone()
    W[0, :3, :3] = quaternion_to_matrix(torch.as_tensor(quaternion_wxyz, dtype=torch.float64))
    W[0, :3, 3] = torch.as_tensor(position, dtype=torch.float64)
    return W
