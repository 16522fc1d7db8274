"""Functionality precision and recall of DexFG grasps under loss-weight overrides (issue 19.4).

    python benchmarks/bench_recall.py --hand allegro --weight coverage=30 [--refine] [--out DIR]

Synthesises 5 grasps on each category's first test instance (the quick benchmark's objects) with
the given loss weights and prints each category's precision / recall and their means, of the
optimised grasps or, with ``--refine``, of the MuJoCo-refined ones (no SR simulation: the
functionality metrics only, as ``dexfg eval`` computes them).
"""
from __future__ import annotations

import argparse
import tempfile
import time

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import numpy as np
import torch

from dexfg_framework.cli.synth import weight_arguments
from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, final_grasp
from dexfg_framework.synth.pipeline import config_with, synthesize
from dexfg_framework.versions import environment_line

CATEGORIES = ["spray_bottle", "mug", "knife", "pen", "key", "camera", "phone", "flashlight", "hammer", "scissors"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="allegro")
    ap.add_argument("--weight", nargs="*", default=(), metavar="NAME=VALUE")
    ap.add_argument("--refine", action="store_true", help="score the refined grasps (default: the optimised ones)")
    ap.add_argument("--categories", nargs="+", default=CATEGORIES)
    ap.add_argument("--grasps", type=int, default=5)
    ap.add_argument("--out", default=None, help="dataset folders go here (default: a temporary folder)")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    weights = weight_arguments(args.weight)
    cfg = config_with(grasps=args.grasps, refine=args.refine, weights=weights)
    out = args.out or tempfile.mkdtemp(prefix="dexfg-recall-")
    print(f"{args.hand}, weights {weights or 'default'}, "
          f"{'refined' if args.refine else 'optimised'} grasps; {environment_line()}")
    P, R = [], []
    for c in args.categories:
        t0 = time.perf_counter()
        ev = GraspEvaluator(args.hand, c, EvalConfig(simulate=False))
        test = ev.syn.category.test_indices[:1]
        ds = synthesize(args.hand, c, f"{out}/{args.hand}/{c}", test, cfg)
        ps, rs = [], []
        for rec in ds.records():
            q, W, _, _ = final_grasp(ev.model, rec)
            p, r = ev.precision_recall(ev.target(rec["instance"]), q, W)
            ps.append(p)
            rs.append(r)
        P += ps
        R += rs
        print(f"{c:12s} precision {np.mean(ps):.2f} recall {np.mean(rs):.2f}  ({time.perf_counter() - t0:.0f} s)", flush=True)
    print(f"mean over {len(P)} grasps: precision {np.mean(P):.3f} recall {np.mean(R):.3f}")


if __name__ == "__main__":
    main()
