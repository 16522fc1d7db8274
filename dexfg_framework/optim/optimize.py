"""Batched functional grasp optimisation (the paper's step 5, Alg. 1).

From an initial grasp (the hand mapping, or an ablation's init) ``seeds`` perturbed copies are
optimised together as one batch with AdamW on every loss term; the lowest-loss grasp is kept.
Parameters: the actuated joints (clamped to the limits after every step), the palm-frame
translation, and a rotation increment (axis-angle) on the initial palm orientation.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework.geometry.transforms import axis_angle_to_matrix
from dexfg_framework.optim.losses import LossWeights, grasp_losses

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.optim.target import GraspTarget


@dataclass(frozen=True)
class OptimConfig:
    steps: int = 200
    seeds: int = 5
    lr_joints: float = 0.02
    lr_rotation: float = 0.01
    lr_translation: float = 0.002
    weight_decay: float = 0.0  # AdamW's decoupled decay would pull joints to 0; off
    jitter_joints: float = 0.05  # rad, extra seeds only (seed 0 starts exactly at the init)
    jitter_angle: float = 0.05  # rad
    jitter_position: float = 0.005  # m
    weights: LossWeights = field(default_factory=LossWeights)


@dataclass
class OptimResult:
    q: torch.Tensor  # (1, Ja) best grasp
    wrist: torch.Tensor  # (1, 4, 4)
    terms: dict[str, float]  # every loss term of the best grasp
    loss: float
    best_seed: int
    history: np.ndarray  # (steps + 1, seeds) total loss per step
    seconds: float
    q_all: torch.Tensor  # (seeds, Ja) every optimised grasp
    wrist_all: torch.Tensor  # (seeds, 4, 4)
    loss_all: np.ndarray  # (seeds,) their total losses
    terms_all: dict[str, np.ndarray]  # every term, (seeds,) each

    def ranked(self) -> list[int]:
        """Seed indices from the lowest final loss to the highest."""
        return [int(i) for i in np.argsort(self.loss_all, kind="stable")]

    def convergence_step(self, tol: float = 0.01, seed: int | None = None) -> int:
        """First step where a seed's (default: the best seed's) loss stays within ``tol`` (relative)
        of its final value."""
        h = self.history[:, self.best_seed if seed is None else seed]
        final = h[-1]
        ok = np.abs(h - final) <= tol * max(abs(final), 1e-9)
        bad = np.flatnonzero(~ok)
        return int(bad[-1] + 1) if len(bad) else 0


def optimize_grasp(model: HandModel, target: GraspTarget, q0: torch.Tensor, wrist0: torch.Tensor,
                   cfg: OptimConfig = OptimConfig(), seed: int = 0) -> OptimResult:
    """Optimise ``cfg.seeds`` perturbed copies of the (1, Ja) / (1, 4, 4) initial grasp together
    (or, given (seeds, Ja) / (seeds, 4, 4), those starts as they are).

    Runs on the device and in the (floating) dtype of ``q0``; the seeds' jitter is drawn on the CPU
    from ``seed``, so every device starts from the same grasps. The result's tensors stay on that
    device; ``history``, ``loss_all`` and ``terms_all`` are NumPy (one transfer, at the end).
    """
    t0 = time.perf_counter()
    dtype = q0.dtype if q0.is_floating_point() else torch.float32
    device = q0.device
    gen = torch.Generator().manual_seed(seed)
    B = cfg.seeds
    lo, hi = model.limits(dtype, device)
    q_init = model.clamp(q0.to(dtype)).expand(B, -1).clone()
    W_init = wrist0.to(device=device, dtype=dtype).expand(B, -1, -1).clone()
    dq = torch.randn(B, q_init.shape[1], generator=gen) * cfg.jitter_joints
    dr = torch.randn(B, 3, generator=gen) * cfg.jitter_angle
    dt = torch.randn(B, 3, generator=gen) * cfg.jitter_position
    dq[0], dr[0], dt[0] = 0, 0, 0
    if q0.shape[0] == B > 1:  # one start per seed given (e.g. sampled grasps): no jitter
        dq.zero_(), dr.zero_(), dt.zero_()
    dq, dr, dt = (x.to(device=device, dtype=dtype) for x in (dq, dr, dt))
    q = torch.maximum(torch.minimum(q_init + dq, hi), lo).requires_grad_()
    r = dr.clone().requires_grad_()
    t = (W_init[:, :3, 3] + dt).requires_grad_()
    R0 = W_init[:, :3, :3]
    opt = torch.optim.AdamW([{"params": [q], "lr": cfg.lr_joints}, {"params": [r], "lr": cfg.lr_rotation},
                             {"params": [t], "lr": cfg.lr_translation}], weight_decay=cfg.weight_decay)

    def wrist_of(r, t):
        W = torch.zeros(B, 4, 4, dtype=dtype, device=device)
        W[:, :3, :3] = R0 @ axis_angle_to_matrix(r)
        W[:, :3, 3] = t
        W[:, 3, 3] = 1.0
        return W

    history = []  # (B,) per step, kept on the device: no host sync inside the loop
    for _ in range(cfg.steps):
        opt.zero_grad(set_to_none=True)
        terms = grasp_losses(model, q, wrist_of(r, t), target, q_init, W_init, cfg.weights)
        terms["total"].sum().backward()
        history.append(terms["total"].detach().clone())
        opt.step()
        with torch.no_grad():
            q.copy_(torch.maximum(torch.minimum(q, hi), lo))
    with torch.no_grad():
        W = wrist_of(r, t)
        terms = grasp_losses(model, q, W, target, q_init, W_init, cfg.weights)
    history.append(terms["total"])
    terms_np = {k: v.detach().cpu().numpy().copy() for k, v in terms.items()}
    best = int(terms_np["total"].argmin())
    return OptimResult(q[best:best + 1].detach().clone(), W[best:best + 1].clone(),
                       {k: float(v[best]) for k, v in terms_np.items()}, float(terms_np["total"][best]), best,
                       torch.stack(history).cpu().numpy(), time.perf_counter() - t0, q.detach().clone(), W.clone(),
                       terms_np["total"].copy(), terms_np)
