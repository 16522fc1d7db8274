"""Probe for issue 19.4 (recall through refinement): MuJoCo refinement, then a short polish in torch
from the refined grasp that keeps the contact terms with the penetration terms scaled up, then
MuJoCo again; SR, precision, recall and MuJoCo's deepest penetration, as made and polished.

    .venv/bin/python benchmarks/refine_polish_probe.py DATASET --grasps 40 --penetration-x 10 --steps 40

DATASET: a dataset folder of DexFG grasps (its records' optimised grasps are re-refined; nothing in it
is changed). The polish optimises the joints and the palm position (rotation held) with Adam, the
category's own loss weights for the hand, the gesture terms relative to the refined grasp.
"""
import argparse
from dataclasses import replace

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import numpy as np
import torch

import dexfg_framework.sim.refine as R
from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, recorded_grasp
from dexfg_framework.evaluate.protocol import simulate_success
from dexfg_framework.optim.losses import LossWeights, category_weights, grasp_losses
from dexfg_framework.synth.dataset import GraspDataset

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("dataset")
ap.add_argument("--grasps", type=int, default=40)
ap.add_argument("--penetration-x", type=float, default=10.0)
ap.add_argument("--steps", type=int, default=40)
args = ap.parse_args()
torch.set_num_threads(1)
folder, n, pen_x, steps = args.dataset, args.grasps, args.penetration_x, args.steps
import importlib.metadata as _md  # noqa: E402

print(f"torch {torch.__version__}, pytorch_kinematics {_md.version('pytorch_kinematics')}, mujoco "
      f"{_md.version('mujoco')}, numpy {np.__version__}, threads {torch.get_num_threads()}")
recs = list(GraspDataset.open(folder).records())[:n]
ev = GraspEvaluator(recs[0]["hand"], recs[0]["category"], EvalConfig(), demo=recs[0].get("demo"))
m = ev.model
w = replace(LossWeights(), **category_weights(ev.syn.category, "dexfg", recs[0]["hand"]))
w = replace(w, lambda6=w.lambda6 * pen_x, hand_in_object=w.hand_in_object * pen_x)


def polish(rr: R.RefineResult, target) -> tuple[torch.Tensor, torch.Tensor]:
    """``steps`` Adam steps from the refined grasp on the losses ``w``: joints and palm position."""
    q0, W0 = rr.q.clone(), rr.wrist.clone()
    qv = q0.clone().requires_grad_(True)
    tv = W0[:, :3, 3].clone().requires_grad_(True)
    opt = torch.optim.Adam([{"params": [qv], "lr": 0.01}, {"params": [tv], "lr": 0.0005}])

    def palm(t: torch.Tensor) -> torch.Tensor:
        W = W0.clone()
        W[:, :3, 3] = t
        return W

    for _ in range(steps):
        loss = grasp_losses(m, m.clamp(qv), palm(tv), target, q0, W0, w)["total"].sum()
        opt.zero_grad()
        loss.backward()
        opt.step()
    return m.clamp(qv.detach()), palm(tv.detach())


def score(rr: R.RefineResult, eval_target) -> tuple[bool, float, float, float]:
    """SR, precision, recall and MuJoCo's deepest penetration (mm) of a refined grasp."""
    sr = simulate_success(m, eval_target.obj, rr.q, rr.wrist, ev.protocol_for(eval_target.obj), rr.command)
    p, rc = ev.precision_recall(eval_target, rr.q, rr.wrist)
    return bool(sr["success"]), p, rc, rr.penetration_after * 1000


res: dict[str, list] = {"made": [], "polished": []}
for rec in recs:
    et = ev.target_of(dict(rec, _folder=folder))  # the target the record is scored on is the one polished towards
    q, W = recorded_grasp(m, rec, "optimized")
    made = R.refine_grasp(m, et.obj, q, W, R.RefineConfig())
    res["made"].append(score(made, et))
    res["polished"].append(score(R.refine_grasp(m, et.obj, *polish(made, et), R.RefineConfig()), et))
for tag, v in res.items():
    a = np.array(v, dtype=float)
    print(tag, f"pen x{pen_x:g} steps {steps}", "SR %.3f P %.3f R %.3f pen_after %.2f mm" % tuple(a.mean(0)), len(v), flush=True)
