"""A ContactGrasp-style planner (Brahmbhatt et al., IROS 2019): GraspIt!-sampled grasps refined to
reproduce the demonstration's *universal* object contact map, then ranked by agreement with it.

The contact map says where the object was touched, not by which part of the hand: the refinement
uses only |Omega_O - Omega_O^| (no knuckle-level pairs, no anchors, no hand-side map, no gesture
term, as ContactGrasp has none) with the interpenetration and self-penetration terms; the starts are
the GraspIt!-style sampler's grasps (demonstration-agnostic), as ContactGrasp's are GraspIt!'s.
"""
from __future__ import annotations

from dataclasses import replace


from dexfg_framework.planners.base import PlannedGrasp, Planner, PlanProblem
from dexfg_framework.planners.graspit import GraspItPlanner
from dexfg_framework.optim.losses import LossWeights
from dexfg_framework.optim.optimize import optimize_grasp

UNIVERSAL_CONTACT = LossWeights(hand_map=0.0, lambda1=0.0, lambda2=0.0, anchor=0.0, lambda3=0.0, lambda4=0.0,
                                lambda5=0.0)


class ContactGraspPlanner(Planner):
    name = "contactgrasp"
    summary = "GraspIt!-style samples optimised to a universal (not knuckle-level) contact map, ranked by it"
    samples_per_grasp = 2  # sampled starts refined per grasp kept

    def plan(self, problem: PlanProblem, n_grasps: int, seed: int) -> list[PlannedGrasp]:
        sampler = GraspItPlanner(self.config)
        q0, W0, _ = sampler.sample(problem, n_grasps * self.samples_per_grasp, seed)
        cfg = replace(self.config.optim, seeds=q0.shape[0], weights=UNIVERSAL_CONTACT)
        res = optimize_grasp(problem.model, problem.target, q0.float(), W0.float(), cfg, seed=seed)
        contact = res.terms_all["object_map"]
        order = sorted(range(q0.shape[0]), key=lambda i: float(contact[i]))[:n_grasps]
        return [PlannedGrasp(res.q_all[i:i + 1].double(), res.wrist_all[i:i + 1].double(), float(contact[i]),
                             {"contact_map_error": round(float(contact[i]), 6)}) for i in order]
