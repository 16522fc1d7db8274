"""Human-to-robot hand grasp mapping (the paper's step 3, "Hand Grasp Mapping").

    S(q_h, q) = sum_i w_i || F_i(q_h) - F_i(q) ||    task vectors: fingertip and DIP to the palm origin, cm
    J(q_h, q) = sum_j w_j | q_h^j - q^j |             direct joint mapping through the canonical joints
    E = a1 * S + a2 * J,   a1 = 1, a2 = 5

w is 1 for the fingers that touch the object in the demonstration and ``free_finger_weight`` (0.2)
for the others; the paper weighs every finger alike (``free_finger_weight`` 1, ``dexfg synth
--free-finger-weight 1``). On the SVH the paper's cost gives up the pen demo's opposed thumb (0.92
rad -> 0.00), because opposing it also cups the palm under the ring and little fingers, which do
not touch the pen; weighted 0.2 they keep it (0.92). docs/evaluation/failures.md has the figures.

S is in centimetres, as the paper's contact distances: in metres the task term would be a
hundredth of the joint term and the mapping would be direct joint mapping alone. E is
minimised over the robot's actuated joints within their limits with NLopt's SLSQP and analytic
(autograd) gradients. Both hands are expressed in their palm frames, which are canonical, so the
wrist pose carries over unchanged (its position scaled with the object for hands that grasp a
scaled object). The finger-drop rules decide which human finger each robot finger reproduces:
dropped fingers are left out, and a stand-in finger (a gripper's right finger) plays whichever of
its candidate fingers touched the object most in the demonstration.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework import canonical
from dexfg_framework.errors import DexfgError

if TYPE_CHECKING:
    from dexfg_framework.contact.extract import ContactMaps
    from dexfg_framework.hands.model import HandModel


@dataclass(frozen=True)
class MappingConfig:
    a1: float = 1.0  # task-vector (fingertip / DIP) term, per centimetre (see task_unit)
    a2: float = 5.0  # direct joint term, per radian
    max_evaluations: int = 300
    xtol_rel: float = 1e-6
    ftol_abs: float = 1e-9
    smooth: float = 1e-4  # |x| ~ sqrt(x^2 + smooth^2): differentiable at 0
    task_unit: float = 100.0  # task vectors measured in centimetres
    #: weight of the task vectors and joint goals of fingers that do not touch the object in the
    #: demonstration (1: the paper, every finger alike; see map_grasp's ``finger_contact``). Below
    #: 1, a hand that cannot copy every finger at once (the SVH cups its ring and little fingers
    #: with its thumb opposition) keeps the gesture of the fingers that hold the object.
    free_finger_weight: float = 0.2


@dataclass
class MappingResult:
    q: torch.Tensor  # (1, Ja) robot actuated joints
    cost: float
    cost_start: float
    task_term: float
    joint_term: float
    evaluations: int
    seconds: float
    finger_map: dict[str, str]  # robot finger -> human finger it reproduces
    status: str = ""
    history: list[float] = field(default_factory=list)


def finger_assignment(robot: HandModel, finger_contact: dict[str, int] | None = None) -> dict[str, str]:
    """robot finger -> demonstrated finger it plays, from the hand's finger rules.

    ``finger_contact``: demo contact points per canonical finger (stand-ins pick the largest).
    """
    rules = robot.spec.fingers
    stand_in: dict[str, list[str]] = {str(k): [str(p) for p in v] for k, v in rules.stand_in.items()}
    out: dict[str, str] = {}
    for f in robot.fingers:
        if f in rules.drop:
            continue
        plays = stand_in.get(f)
        if plays:
            counts = finger_contact or {}
            out[f] = max(plays, key=lambda p: (counts.get(p, 0), -plays.index(p)))
        else:
            out[f] = f
    return out


def finger_contact_counts(maps: ContactMaps) -> dict[str, int]:
    """Contact points per canonical finger from ContactMaps' knuckle-level labels."""
    counts: dict[str, int] = {}
    for seg, n in maps.segment_counts().items():
        finger = seg.split("_")[0]
        if finger in canonical.FINGERS:
            counts[finger] = counts.get(finger, 0) + n
    return counts


def _rename_finger(joint: str, finger_map: dict[str, str]) -> str | None:
    """Canonical robot joint -> the human joint it copies (None if its finger plays no one)."""
    finger, rest = joint.split("_", 1)
    if finger not in finger_map:
        return None
    return f"{finger_map[finger]}_{rest}"


def _finger_weight(human_finger: str, finger_contact: dict[str, int] | None, free_finger_weight: float) -> float:
    """1 for a human finger with demo contact (or when contact is not given), else ``free_finger_weight``."""
    return 1.0 if finger_contact is None or finger_contact.get(human_finger, 0) > 0 else free_finger_weight


@dataclass
class _TaskVectors:
    """The task term's data: robot keypoint indices (P,), their goal vectors (P, 3), palm frame,
    and weights (P,)."""

    robot_index: torch.Tensor
    goal: torch.Tensor
    weight: torch.Tensor


@dataclass
class _JointGoals:
    """The joint term's data: robot joint indices (G,), their canonical scale/offset, goal angles
    and weights (G,)."""

    index: torch.Tensor
    scale: torch.Tensor
    offset: torch.Tensor
    goal: torch.Tensor
    weight: torch.Tensor


def _task_vectors(human: HandModel, q_human: torch.Tensor, robot: HandModel, finger_map: dict[str, str],
                  object_scale: float, finger_contact: dict[str, int] | None = None,
                  free_finger_weight: float = 1.0) -> _TaskVectors:
    """F_i of the paper: from each human fingertip/DIP the robot finger reproduces to the palm origin.

    Each vector is weighted by the human finger it copies (:func:`_finger_weight`: ``finger_contact``
    holds the demo's contact points per human finger)."""
    with torch.no_grad():
        kp_h = human.keypoints(human.forward_kinematics(q_human))[0] * object_scale  # (Kh, 3) palm frame
    h_names = human.keypoint_names
    pairs = []
    for k, name in enumerate(robot.keypoint_names):
        finger, which = name.split("_", 1)
        src = f"{finger_map[finger]}_{which}" if finger in finger_map else None
        if src in h_names:
            pairs.append((k, h_names.index(src)))
    if not pairs:
        raise DexfgError(f"hand {robot.name!r}: no fingertip/DIP keypoint to retarget (keypoints "
                         f"{robot.keypoint_names}, finger map {finger_map})")
    weight = [_finger_weight(h_names[p[1]].split("_", 1)[0], finger_contact, free_finger_weight) for p in pairs]
    return _TaskVectors(torch.tensor([p[0] for p in pairs]), -kp_h[[p[1] for p in pairs]],
                        torch.tensor(weight, dtype=kp_h.dtype))


def _joint_goals(human_canon: dict[str, float], robot: HandModel, finger_map: dict[str, str],
                 finger_contact: dict[str, int] | None = None, free_finger_weight: float = 1.0) -> _JointGoals:
    """The human's canonical angles each robot joint in the joint map should copy, each weighted by
    its finger (:func:`_finger_weight`)."""
    rows, scales, offsets, goals, weights = [], [], [], [], []
    for joint, entry in robot.spec.joint_map.items():
        src = _rename_finger(entry.canonical, finger_map) if entry.canonical.split("_")[0] in canonical.FINGERS else None
        if src is None or src not in human_canon:
            continue
        rows.append(robot.joint_names.index(joint))
        scales.append(entry.scale)
        offsets.append(entry.offset)
        goals.append(human_canon[src])
        weights.append(_finger_weight(src.split("_", 1)[0], finger_contact, free_finger_weight))
    f64 = torch.float64
    return _JointGoals(torch.tensor(rows, dtype=torch.long), torch.tensor(scales, dtype=f64),
                       torch.tensor(offsets, dtype=f64), torch.tensor(goals, dtype=f64),
                       torch.tensor(weights, dtype=f64))


def _solve_slsqp(objective, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, cfg: MappingConfig) -> str:
    """Run NLopt's LD_SLSQP from ``x0`` within [lo, hi]; returns its status in words."""
    import nlopt  # lazy: NLopt, only when solving

    opt = nlopt.opt(nlopt.LD_SLSQP, len(x0))
    opt.set_lower_bounds(lo)
    opt.set_upper_bounds(hi)
    opt.set_min_objective(objective)
    opt.set_maxeval(cfg.max_evaluations)
    opt.set_xtol_rel(cfg.xtol_rel)
    opt.set_ftol_abs(cfg.ftol_abs)
    try:
        opt.optimize(x0)
    except (nlopt.RoundoffLimited, RuntimeError, ValueError) as e:  # SLSQP gave up: the caller keeps its best point
        return f"stopped early ({type(e).__name__})"
    return {nlopt.SUCCESS: "success", nlopt.FTOL_REACHED: "ftol reached", nlopt.XTOL_REACHED: "xtol reached",
            nlopt.MAXEVAL_REACHED: "evaluation limit"}.get(opt.last_optimize_result(), "ok")


def map_grasp(human: HandModel, q_human: torch.Tensor, robot: HandModel, finger_map: dict[str, str] | None = None,
              cfg: MappingConfig = MappingConfig(), object_scale: float | None = None,
              start: torch.Tensor | None = None, finger_contact: dict[str, int] | None = None) -> MappingResult:
    """Map the human hand's (1, Jh) joints onto ``robot`` (HandModel); returns its (1, Ja) joints.

    ``object_scale`` (default the robot's ``object_scale``) scales the human task vectors, as the
    robot grasps the object scaled by that factor. ``start``: (1, Ja) robot joints SLSQP starts
    from (clamped to the limits); default the direct joint mapping. ``finger_contact``: the
    demonstration's contact points per human finger, for ``cfg.free_finger_weight``.
    """
    t0 = time.perf_counter()
    dtype = torch.float64
    finger_map = finger_map if finger_map is not None else finger_assignment(robot)
    s = robot.spec.object_scale if object_scale is None else object_scale
    task_vectors = _task_vectors(human, q_human.to(dtype), robot, finger_map, s, finger_contact,
                                 cfg.free_finger_weight)
    human_canon = human.to_canonical(q_human.to(dtype))
    goals = _joint_goals(human_canon, robot, finger_map, finger_contact, cfg.free_finger_weight)
    lo = np.asarray(robot.lower, dtype=np.float64)
    hi = np.asarray(robot.upper, dtype=np.float64)

    def terms(q: torch.Tensor):
        T = robot.forward_kinematics(q[None])
        F = -robot.keypoints(T)[0, task_vectors.robot_index]
        distance = torch.sqrt(((F - task_vectors.goal) * cfg.task_unit).pow(2).sum(-1) + cfg.smooth ** 2)
        task = (task_vectors.weight * distance).sum()
        if len(goals.index):
            full = robot.full_joint_angles(q[None])[0]
            canon = (full[goals.index] - goals.offset) / goals.scale
            joint = (goals.weight * torch.sqrt((canon - goals.goal).pow(2) + cfg.smooth ** 2)).sum()
        else:
            joint = task.new_zeros(())
        return task, joint

    history: list[float] = []
    best: dict = {"f": np.inf, "x": None}

    def objective(x, grad):
        q = torch.tensor(x, dtype=dtype, requires_grad=True)
        task, joint = terms(q)
        e = cfg.a1 * task + cfg.a2 * joint
        if grad.size > 0:
            (g,) = torch.autograd.grad(e, q)
            grad[:] = g.numpy()
        f = e.item()
        history.append(f)
        if f < best["f"] and np.all(x >= lo - 1e-9) and np.all(x <= hi + 1e-9):
            best["f"], best["x"] = f, np.array(x, dtype=np.float64)
        return f

    # start: the direct joint mapping (each robot finger copies the human finger it plays), clamped
    if start is None:
        x0 = robot.from_canonical(direct_joint_angles(human_canon, finger_map), dtype)[0].numpy().astype(np.float64)
    else:
        x0 = start.detach().to(dtype).reshape(-1).cpu().numpy()
        if x0.shape != lo.shape:
            raise DexfgError(f"hand {robot.name!r}: start must have shape (1, {len(lo)}), got {tuple(start.shape)}")
    x0 = np.clip(x0, lo, hi)
    start_cost = objective(x0, np.zeros(0))
    status = _solve_slsqp(objective, x0, lo, hi, cfg)
    x = best["x"] if best["x"] is not None else x0
    with torch.no_grad():
        task, joint = terms(torch.tensor(x, dtype=dtype))
    cost = cfg.a1 * float(task) + cfg.a2 * float(joint)
    return MappingResult(torch.tensor(x, dtype=dtype)[None], cost, start_cost, float(task), float(joint),
                         len(history), time.perf_counter() - t0, dict(finger_map), status, history)


def direct_joint_angles(human_canon: dict[str, float], finger_map: dict[str, str]) -> dict[str, float]:
    """Canonical angles for the robot's fingers, each copied from the human finger it plays."""
    out = {}
    for r, h in finger_map.items():
        for k, v in human_canon.items():
            finger, rest = k.split("_", 1)
            if finger == h:
                out[f"{r}_{rest}"] = v
    return out
