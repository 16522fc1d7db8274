"""DexPilot-style kinematic retargeting of the demonstration (Handa et al., ICRA 2020): no object term.

Task vectors r_i between the palm origin and the fingertips and between fingertips; the robot's
joints minimise

    C(q) = 1/2 sum_i s(d_i) || r_i(q) - f(d_i) r^_i ||^2 + gamma ||q||^2

where r^_i is the human vector's direction and d_i its length, with DexPilot's distance switch:
f(d) = beta d, s = 1 for ordinary vectors; a thumb-to-finger vector shorter than eps is pulled to
eta1 with weight 200 (S1, a pinch), a finger-to-finger vector whose two fingers are both in S1 is
held at eta2 with weight 400 (S2, keep pinching fingers apart). Parameters are DexPilot's
(eps = 3 cm, eta1 = 1e-4 m, eta2 = 3 cm, gamma = 2.5e-3), solved with NLopt SLSQP as DexPilot
does, except beta: DexPilot's 1.6 was its Allegro-to-operator size ratio; here it is the hand's
own object scale (1.25 for Allegro), so the vectors scale with the object the hand grasps. The
palm pose is the demonstration's, carried to the object; the object is never looked at.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework.errors import DexfgError
from dexfg_framework.planners.base import PlannedGrasp, Planner, PlanProblem

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel


@dataclass(frozen=True)
class DexPilotConfig:
    eps: float = 0.03
    eta1: float = 1e-4
    eta2: float = 0.03
    w_s1: float = 200.0
    w_s2: float = 400.0
    gamma: float = 2.5e-3
    beta: float | None = None  # None: the hand's object scale
    max_evaluations: int = 300


def dexpilot_retarget(human: HandModel, q_human: torch.Tensor, robot: HandModel, finger_map: dict[str, str],
                      cfg: DexPilotConfig = DexPilotConfig()) -> tuple[torch.Tensor, dict]:
    """(1, Ja) robot joints retargeted from the human's (1, Jh) by DexPilot's cost, and figures."""
    import nlopt  # lazy: NLopt, only when solving

    dt = torch.float64
    beta = robot.spec.object_scale if cfg.beta is None else cfg.beta
    with torch.no_grad():
        kp_h = human.keypoints(human.forward_kinematics(q_human.to(dt)))[0]
    h_names, r_names = human.keypoint_names, robot.keypoint_names
    fingers = [f for f in robot.fingers if f in finger_map and f"{f}_tip" in r_names
               and f"{finger_map[f]}_tip" in h_names]
    if len(fingers) < 1:
        raise DexfgError(f"hand {robot.name!r}: no fingertip keypoint to retarget (DexPilot)")
    r_tip = [r_names.index(f"{f}_tip") for f in fingers]
    h_tip = torch.stack([kp_h[h_names.index(f"{finger_map[f]}_tip")] for f in fingers])  # (F, 3)
    # vectors: palm -> each tip (origin -1), then tip a -> tip b for a < b
    pairs = [(-1, a) for a in range(len(fingers))] + [(a, b) for a in range(len(fingers))
                                                     for b in range(a + 1, len(fingers))]

    def point(P, k):
        return torch.zeros(3, dtype=dt) if k < 0 else P[k]

    thumb = fingers.index("thumb") if "thumb" in fingers else None
    d = {p: float((point(h_tip, p[1]) - point(h_tip, p[0])).norm()) for p in pairs}
    s1 = {p for p in pairs if thumb is not None and thumb in p and -1 not in p and d[p] < cfg.eps}
    pinching = {p[0] if p[1] == thumb else p[1] for p in s1}
    s2 = {p for p in pairs if -1 not in p and thumb not in p and p[0] in pinching and p[1] in pinching}
    goals, weights = [], []
    for p in pairs:
        v = point(h_tip, p[1]) - point(h_tip, p[0])
        u = v / max(float(v.norm()), 1e-9)
        goal, weight = (u * cfg.eta1, cfg.w_s1) if p in s1 else (u * cfg.eta2, cfg.w_s2) if p in s2 else (v * beta, 1.0)
        goals.append(goal)
        weights.append(weight)
    G = torch.stack(goals)
    Wt = torch.tensor(weights, dtype=dt)
    ia = torch.tensor([p[0] for p in pairs])
    ib = torch.tensor([p[1] for p in pairs])
    lo, hi = np.asarray(robot.lower, np.float64), np.asarray(robot.upper, np.float64)

    def cost(q):
        tips = robot.keypoints(robot.forward_kinematics(q[None]))[0, r_tip]  # (F, 3)
        P = torch.cat([tips, torch.zeros(1, 3, dtype=dt)])  # index -1 -> the palm origin
        r = P[ib] - P[ia]
        return 0.5 * (Wt * (r - G).pow(2).sum(-1)).sum() + cfg.gamma * q.pow(2).sum()

    best: dict = {"f": np.inf, "x": None, "n": 0}

    def objective(x, grad):
        q = torch.tensor(x, dtype=dt, requires_grad=True)
        c = cost(q)
        if grad.size > 0:
            grad[:] = torch.autograd.grad(c, q)[0].numpy()
        best["n"] += 1
        if c.item() < best["f"]:
            best["f"], best["x"] = c.item(), np.array(x)
        return c.item()

    x0 = np.clip(np.zeros(len(lo)), lo, hi)
    opt = nlopt.opt(nlopt.LD_SLSQP, len(x0))
    opt.set_lower_bounds(lo), opt.set_upper_bounds(hi)
    opt.set_min_objective(objective)
    opt.set_maxeval(cfg.max_evaluations)
    opt.set_xtol_rel(1e-6)
    try:
        opt.optimize(x0)
    except (nlopt.RoundoffLimited, RuntimeError, ValueError):
        pass
    x = best["x"] if best["x"] is not None else x0
    info = {"cost": round(best["f"], 6), "evaluations": best["n"], "pinch_s1": len(s1), "pinch_s2": len(s2),
            "vectors": len(pairs), "beta": beta}
    return torch.tensor(np.clip(x, lo, hi), dtype=dt)[None], info


class DexPilotPlanner(Planner):
    name = "dexpilot"
    summary = "DexPilot retargeting of the demonstration's fingertip vectors (no object term)"

    def plan(self, problem: PlanProblem, n_grasps: int, seed: int) -> list[PlannedGrasp]:
        q, info = dexpilot_retarget(problem.human, problem.q_human, problem.model, problem.finger_map)
        # a deterministic retargeting gives one grasp; the rest are the same grasp (as DexPilot would)
        return [PlannedGrasp(q.clone(), problem.wrist_init.double().clone(), info["cost"], dict(info))
                for _ in range(n_grasps)]
