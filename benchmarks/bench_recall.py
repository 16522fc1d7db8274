"""Functionality precision and recall of DexFG grasps under loss-weight overrides (issue 19.4).

    python benchmarks/bench_recall.py --hand allegro --weight coverage=30 [--refine] [--out DIR]
    python benchmarks/bench_recall.py --hand allegro --datasets OUT/dexfg_allegro [--contact-mm 2 5 10 20]
    python benchmarks/bench_recall.py --hand allegro --contact-sides facing --score-sides both facing

Synthesises 5 grasps on each category's first test instance (the quick benchmark's objects) with
the given loss weights and prints each category's precision / recall and their means, of the
optimised grasps or, with ``--refine``, of the MuJoCo-refined ones (no SR simulation: the
functionality metrics only, as ``dexfg eval`` computes them). ``--datasets DIR``: score the
datasets already in DIR/CATEGORY (e.g. a benchmark row's) instead, their final grasps (refined
where refined) and, with ``--optimised``, the optimised ones. ``--contact-mm``: the contact distance
(both sides: the robot hand within it, the demonstration's map at least its value there; the
evaluator's is 5 mm), several for one table. ``--contact-sides``: which samples are the
demonstration's contact points in synthesis (SynthConfig.contact_sides); ``--score-sides``: which
samples count in precision / recall (EvalConfig.contact_sides), several for one table; ``--soft``:
also the fuzzy precision / recall of the paper's contact maps, no distance (metrics.soft_functionality).
"""
from __future__ import annotations

import argparse
import tempfile
import time

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import numpy as np
import torch

from dexfg_framework.cli.synth import weight_arguments
from dexfg_framework.contact.extract import contact_value
from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, final_grasp, recorded_grasp, soft_functionality
from dexfg_framework.synth.dataset import GraspDataset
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
    ap.add_argument("--datasets", default=None, help="score DIR/CATEGORY datasets instead of synthesising")
    ap.add_argument("--optimised", action="store_true", help="with --datasets: the optimised grasps, not the final")
    ap.add_argument("--contact-mm", type=float, nargs="+", default=[5.0])
    ap.add_argument("--contact-sides", choices=["facing", "both"], default="both", help="synthesis")
    ap.add_argument("--score-sides", choices=["facing", "both"], nargs="+", default=["both"], help="scoring")
    ap.add_argument("--soft", action="store_true", help="also the fuzzy precision / recall of the contact maps")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    weights = weight_arguments(args.weight)
    cfg = config_with(grasps=args.grasps, refine=args.refine, weights=weights, contact_sides=args.contact_sides)
    out = args.out or tempfile.mkdtemp(prefix="dexfg-recall-")
    what = (f"datasets in {args.datasets}, their {'optimised' if args.optimised else 'final'} grasps" if args.datasets
            else f"weights {weights or 'default'}, contact sides {args.contact_sides}, "
                 f"{'refined' if args.refine else 'optimised'} grasps")
    print(f"{args.hand}, {what}; {environment_line()}")
    distances = [mm / 1000 for mm in args.contact_mm]
    columns = [(sides, d) for sides in args.score_sides for d in distances] + ([("soft", 0.0)] if args.soft else [])
    P: dict[tuple[str, float], list[float]] = {k: [] for k in columns}
    R: dict[tuple[str, float], list[float]] = {k: [] for k in columns}
    for c in args.categories:
        t0 = time.perf_counter()
        evs = {sides: GraspEvaluator(args.hand, c, EvalConfig(simulate=False, contact_sides=sides))
               for sides in args.score_sides}
        ev = evs[args.score_sides[0]]
        if args.datasets:
            ds = GraspDataset.open(f"{args.datasets}/{c}")
        else:
            ds = synthesize(args.hand, c, f"{out}/{args.hand}/{c}", ev.syn.category.test_indices[:1], cfg)
        scores: dict[tuple[str, float], list[tuple[float, float]]] = {k: [] for k in columns}
        for rec in ds.records():
            q, W = recorded_grasp(ev.model, rec, "optimized") if args.optimised else final_grasp(ev.model, rec)[:2]
            for sides, d in columns:
                if sides == "soft":
                    t = ev.target(rec["instance"])
                    with torch.no_grad():
                        T = ev.model.forward_kinematics(q.double(), W.double())
                        dist = ev.model.signed_distance(T, t.object_points.double()[None])[0].numpy()
                    scores[(sides, d)].append(soft_functionality(contact_value(dist), t.object_contact.numpy()))
                    continue
                e = evs[sides]
                scores[(sides, d)].append(e.precision_recall(e.target(rec["instance"]), q, W, contact_distance=d))
        line = []
        for (sides, d), pr in scores.items():
            ps, rs = [p for p, _ in pr], [r for _, r in pr]
            P[(sides, d)] += ps
            R[(sides, d)] += rs
            line.append(f"{sides} {d * 1000:g} mm P {np.mean(ps):.2f} R {np.mean(rs):.2f}")
        print(f"{c:12s} " + " | ".join(line) + f"  ({time.perf_counter() - t0:.0f} s)", flush=True)
    for sides, d in columns:
        print(f"scored {sides}, contact {d * 1000:g} mm, mean over {len(P[(sides, d)])} grasps: "
              f"precision {np.mean(P[(sides, d)]):.3f} recall {np.mean(R[(sides, d)]):.3f}")

if __name__ == "__main__":
    main()
