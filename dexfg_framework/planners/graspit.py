"""A GraspIt!-style sampler (Miller & Allen 2004): simulated annealing over palm pose and posture on a
contact energy, then auto-grasp; demonstration-agnostic.

As GraspIt!'s planner: the state is the palm pose (position, orientation) and a 2-D posture in
eigengrasp-like synergies (amplitude of the thumb, amplitude of the other fingers, each from the
hand's ``open`` to its ``closed`` pose); the energy is GraspIt!'s contact energy over *virtual
contacts* on the palmar pads (the hand's pad and tip anchors with the surface normal there):
distance to the object (cm) plus the misalignment 1 - cos between the pad's normal and the object's
inward normal, with collisions (penetration, cm) penalised, as GraspIt! rejects colliding states.
Annealing: geometric cooling, Gaussian neighbours shrinking with the temperature, Metropolis
acceptance; several chains as one batch; the state in float64, the energies in float32 (1.35x
faster; the final states' energies recomputed in float64). Not exact: a float32 energy error flips
a Metropolis decision when the draw lands within it, and the chain goes elsewhere; observed on the
quick benchmark's ten Allegro objects, all 200 chains ended in the same states as with float64.
Each final state is then auto-grasped (every finger closes until it touches the object,
kinematically, as GraspIt!'s autoGrasp), and the grasps are ranked by
eps-quality (the "quality" of GraspIt!'s potential-quality energy), then by energy. Starts: palm on
a sphere around the object, approaching its centre, random roll. Nothing of the demonstration is used.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework import canonical
from dexfg_framework.contact.quality import grasp_quality
from dexfg_framework.geometry.transforms import axis_angle_to_matrix
from dexfg_framework.planners.base import PlannedGrasp, Planner, PlanProblem

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel

CM = 100.0


@dataclass(frozen=True)
class AnnealConfig:
    iterations: int = 1500
    chains_per_grasp: int = 4  # chains run; the best n_grasps are kept (GraspIt!: 200 sampled, top 20)
    t_start: float = 1.0
    t_end: float = 0.005
    step_position: float = 0.01  # m, at the start temperature
    step_rotation: float = 0.25  # rad
    step_posture: float = 0.15
    min_step: float = 0.1  # fraction of the start step kept at the end
    collision_weight: float = 20.0
    standoff: float = 0.04  # m beyond the object's bounding radius at the start
    object_points: int = 384
    close_levels: int = 24
    #: dtype of the energy evaluations ("float32" or "float64"). The state (palm pose, posture) and
    #: the Metropolis test stay float64, so rotations do not drift.
    energy_dtype: str = "float32"


def finger_groups(model: HandModel) -> dict[str, np.ndarray]:
    """finger -> (Ja,) bool mask of its actuated joints; joints of no finger go to ``hand``."""
    groups: dict[str, list[int]] = {}
    for k, j in enumerate(model.actuated_joint_names):
        entry = model.spec.joint_map.get(j)
        f = entry.canonical.split("_")[0] if entry is not None else "hand"
        groups.setdefault(f if f in canonical.FINGERS else "hand", []).append(k)
    out = {}
    for f, idx in groups.items():
        m = np.zeros(len(model.actuated_joint_names), bool)
        m[idx] = True
        out[f] = m
    return out


def virtual_contacts(model: HandModel) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Virtual contacts on the palmar side: (V,) link index, (V, 3) link-frame point, (V, 3) normal."""
    names = model.anchor_names
    c = model._t(torch.float64, torch.device("cpu"))
    keep = [i for i, n in enumerate(names) if n.endswith("_pad") or n.endswith("_tip") or n == "palm_center"]
    link = c["anchor_link"][keep]
    xyz = c["anchor_xyz"][keep]
    S = model.surface
    normals = []
    for li, p in zip(link.tolist(), xyz.numpy()):
        on = np.flatnonzero(S.link_index == li)
        k = on[np.argmin(np.linalg.norm(S.points[on] - p, axis=1))]
        normals.append(S.normals[k])
    return link, xyz, torch.as_tensor(np.array(normals), dtype=torch.float64)


class GraspItPlanner(Planner):
    name = "graspit"
    summary = "GraspIt!-style simulated annealing on a contact energy over palm pose and posture, then auto-grasp"
    uses_demo = False
    anneal = AnnealConfig()

    def _posture(self, model, a: torch.Tensor, q_open, q_closed, thumb_mask) -> torch.Tensor:
        """(B, 2) synergy amplitudes -> (B, Ja) joints."""
        amp = torch.where(torch.as_tensor(thumb_mask)[None], a[:, :1], a[:, 1:2])
        return q_open + amp.clamp(0, 1) * (q_closed - q_open)

    def energies(self, model: HandModel, obj_sdf, obj_pts, q, W, vc):
        """(B,) GraspIt!-style contact energy of grasps (B, Ja), (B, 4, 4) on the object."""
        link, xyz, nrm = vc
        T = model.forward_kinematics(q, W)
        Tl = T[:, link]
        p = (Tl[..., :3, :3] @ xyz[None, ..., None])[..., 0] + Tl[..., :3, 3]  # (B, V, 3)
        n = (Tl[..., :3, :3] @ nrm[None, ..., None])[..., 0]
        pg = p.detach().clone().requires_grad_(True)
        with torch.enable_grad():
            d = obj_sdf(pg)
            (g,) = torch.autograd.grad(d.sum(), pg)
        d = d.detach()
        inward = -g / g.norm(dim=-1, keepdim=True).clamp_min(1e-9)
        cos = (n * inward).sum(-1)
        contact = (d.abs() * CM + (1.0 - cos)).mean(1)
        pen_obj = torch.relu(-model.signed_distance(T, obj_pts[None].expand(q.shape[0], -1, -1))).sum(1)
        pts, _ = model.surface_points(T)
        pen_hand = torch.relu(-obj_sdf(pts)).sum(1)
        return contact + self.anneal.collision_weight * (pen_obj + pen_hand) * CM

    def autograsp(self, model: HandModel, obj_sdf, q: torch.Tensor, W: torch.Tensor,
                  q_closed: torch.Tensor) -> torch.Tensor:
        """Close every finger of (B, Ja) ``q`` towards ``q_closed`` until it touches the object (kinematic)."""
        groups = finger_groups(model)
        seg_finger = np.array([canonical.SEGMENTS[s].split("_")[0] if s >= 0 else "" for s in model.surface.segment])
        L = self.anneal.close_levels
        B = q.shape[0]
        levels = torch.linspace(0, 1, L + 1, dtype=q.dtype)
        qs = q[:, None] + levels[None, :, None] * (q_closed - q)[:, None]  # (B, L+1, Ja)
        T = model.forward_kinematics(qs.reshape(-1, q.shape[1]), W.repeat_interleave(L + 1, 0))
        pts, _ = model.surface_points(T)
        d = obj_sdf(pts).reshape(B, L + 1, -1)  # (B, L+1, P)
        out = q.clone()
        for f, mask in groups.items():
            on = np.flatnonzero(seg_finger == f) if f != "hand" else np.flatnonzero(seg_finger != "palm")
            if not len(on):
                continue
            touching = (d[:, :, on] < 1e-3).any(-1)  # (B, L+1)
            first = torch.where(touching.any(1), touching.float().argmax(1), torch.full((B,), L))
            m = torch.as_tensor(mask)
            out[:, m] = qs[torch.arange(B), first][:, m]
        return out

    def sample(self, problem: PlanProblem, chains: int, seed: int):
        """Anneal ``chains`` states; returns (q (C, Ja), W (C, 4, 4), energy (C,)) after auto-grasp."""
        cfg, model, target = self.anneal, problem.model, problem.target
        dt = torch.float64
        gen = torch.Generator().manual_seed(seed)
        obj = target.obj
        obj_sdf = target.sdf
        P = torch.as_tensor(obj.sample_surface(cfg.object_points, seed)[0], dtype=dt)
        centre = P.mean(0)
        radius = float((P - centre).norm(dim=1).max())
        q_open = model.clamp(model.named_pose("open", dt))
        q_closed = model.clamp(model.named_pose("closed", dt))
        groups = finger_groups(model)
        thumb_mask = groups.get("thumb", np.zeros(model.doa, bool))
        ed = {"float32": torch.float32, "float64": torch.float64}[cfg.energy_dtype]
        vc = tuple(v.to(ed) if v.is_floating_point() else v for v in virtual_contacts(model))
        P_e = P.to(ed)
        C = chains
        # starts: palm +z (approach) towards the centre from a random direction, random roll
        u = torch.randn(C, 3, generator=gen, dtype=dt)
        u = u / u.norm(dim=1, keepdim=True)
        z = -u
        tmp = torch.randn(C, 3, generator=gen, dtype=dt)
        x = torch.linalg.cross(z, tmp)
        x = x / x.norm(dim=1, keepdim=True)
        y = torch.linalg.cross(z, x)
        R = torch.stack([x, y, z], -1)
        t = centre + u * (radius + cfg.standoff)
        a = torch.full((C, 2), 0.2, dtype=dt)

        def pose(R, t):
            W = torch.eye(4, dtype=dt).repeat(C, 1, 1)
            W[:, :3, :3], W[:, :3, 3] = R, t
            return W

        def energy(a, R, t):
            q = self._posture(model, a, q_open, q_closed, thumb_mask)
            return self.energies(model, obj_sdf, P_e, q.to(ed), pose(R, t).to(ed), vc).to(dt)

        with torch.no_grad():
            E = energy(a, R, t)
            for k in range(cfg.iterations):
                frac = k / max(cfg.iterations - 1, 1)
                T = cfg.t_start * (cfg.t_end / cfg.t_start) ** frac
                s = max(math.sqrt(T / cfg.t_start), cfg.min_step)
                t_new = t + torch.randn(C, 3, generator=gen, dtype=dt) * cfg.step_position * s
                R_new = R @ axis_angle_to_matrix(torch.randn(C, 3, generator=gen, dtype=dt) * cfg.step_rotation * s)
                a_new = (a + torch.randn(C, 2, generator=gen, dtype=dt) * cfg.step_posture * s).clamp(0, 1)
                E_new = energy(a_new, R_new, t_new)
                accept = (E_new < E) | (torch.rand(C, generator=gen, dtype=dt) < torch.exp(-(E_new - E) / T))
                t = torch.where(accept[:, None], t_new, t)
                R = torch.where(accept[:, None, None], R_new, R)
                a = torch.where(accept[:, None], a_new, a)
                E = torch.where(accept, E_new, E)
            W = pose(R, t)
            if ed != dt:  # the energies returned (ranking ties, records) in the state's precision
                E = self.energies(model, obj_sdf, P, self._posture(model, a, q_open, q_closed, thumb_mask), W,
                                  virtual_contacts(model))
            q = self.autograsp(model, obj_sdf, self._posture(model, a, q_open, q_closed, thumb_mask), W, q_closed)
        return q, W, E

    def plan(self, problem: PlanProblem, n_grasps: int, seed: int) -> list[PlannedGrasp]:
        q, W, E = self.sample(problem, n_grasps * self.anneal.chains_per_grasp, seed)
        eps = [grasp_quality(problem.model, q[i:i + 1], W[i:i + 1], problem.target.obj, published=False)["eps_quality"]
               for i in range(q.shape[0])]
        order = sorted(range(q.shape[0]), key=lambda i: (-eps[i], float(E[i])))[:n_grasps]
        return [PlannedGrasp(q[i:i + 1].clone(), W[i:i + 1].clone(), float(E[i]),
                             {"energy": round(float(E[i]), 5), "eps_quality": round(eps[i], 5),
                              "iterations": self.anneal.iterations}) for i in order]
