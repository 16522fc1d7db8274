"""DexFG's own planner: batched optimisation of every loss of the paper from the hand mapping."""
from __future__ import annotations

from dataclasses import replace

from dexfg_framework.planners.base import PlannedGrasp, Planner, PlanProblem
from dexfg_framework.optim.optimize import optimize_grasp


class DexFGPlanner(Planner):
    name = "dexfg"
    summary = "the paper's functional grasp optimisation (L_C + L_A + L_G + L_IP + L_SP, AdamW, seeds as a batch)"
    follows_device = True

    def plan(self, problem: PlanProblem, n_grasps: int, seed: int) -> list[PlannedGrasp]:
        cfg = self.config.optim
        if n_grasps > cfg.seeds:  # one optimised seed per grasp at least
            cfg = replace(cfg, seeds=n_grasps)
        res = optimize_grasp(problem.model, problem.target, problem.q_init.float(), problem.wrist_init.float(),
                             cfg, seed=seed)
        out = []
        for i in res.ranked()[:n_grasps]:
            out.append(PlannedGrasp(res.q_all[i:i + 1].double(), res.wrist_all[i:i + 1].double(),
                                    float(res.loss_all[i]),
                                    {"seed_index": i, "convergence_step": res.convergence_step(seed=i),
                                     "loss_start": round(float(res.history[0, i]), 6),
                                     "loss_curve": [round(float(v), 4) for v in res.history[:, i]]}))
        return out
