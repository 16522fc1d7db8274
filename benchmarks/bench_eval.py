"""Benchmark: evaluation time per grasp, split into the SR protocol (MuJoCo), OD (MuJoCo), eps-quality,
penetration (voxels), self-penetration (voxels) and functionality.

    python benchmarks/bench_eval.py [--hand allegro] [--category mug] [--instances 16 17 18] [--grasps 2]

Synthesises the grasps first (not timed), then times each metric on each grasp in this process,
one thread; prints every grasp's split and the medians.
"""
from __future__ import annotations

import argparse
import statistics
import time

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, final_grasp, grasp_quality
from dexfg_framework.evaluate.penetration import hand_object_penetration, self_penetration
from dexfg_framework.evaluate.protocol import object_displacement, simulate_success
from dexfg_framework.synth.pipeline import Synthesizer, config_with
from dexfg_framework.versions import environment_line


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="allegro")
    ap.add_argument("--category", default="mug")
    ap.add_argument("--instances", nargs="+", type=int, default=[16, 17, 18])
    ap.add_argument("--grasps", type=int, default=2)
    ap.add_argument("--steps", type=int, default=200)
    args = ap.parse_args()
    torch.set_num_threads(1)
    syn = Synthesizer(args.hand, args.category, config_with(grasps=args.grasps, steps=args.steps))
    records = [r for i in args.instances for r in syn.synthesize_object(i)]
    cfg = EvalConfig()
    ev = GraspEvaluator(args.hand, args.category, cfg)
    ev.evaluate(records[0])  # warm-up: convex pieces, SDF grids, codes
    rows = []
    for r in records:
        target = ev.target(r["instance"])
        q, W, q_cmd, _ = final_grasp(ev.model, r)
        t = {}
        t0 = time.perf_counter()
        simulate_success(ev.model, target.obj, q, W, cfg.protocol, q_cmd)
        t["sr_protocol"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        object_displacement(ev.model, target.obj, q, W, cfg.protocol, q_cmd)
        t["object_displacement"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        grasp_quality(ev.model, q, W, target.obj, cfg)
        t["eps_quality"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        hand_object_penetration(ev.model, q, W, target.obj, cfg.voxel)
        t["penetration"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        self_penetration(ev.model, q, W, cfg.voxel)
        t["self_penetration"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        ev.precision_recall(target, q, W)
        t["functionality"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        ev.evaluate(r)
        t["all (GraspEvaluator.evaluate)"] = time.perf_counter() - t0
        rows.append(t)
        print(r["key"], " ".join(f"{k} {v:.3f}s" for k, v in t.items()), flush=True)
    print(f"\n{args.hand} on {args.category}: {len(rows)} grasps; {environment_line()}; median seconds per grasp")
    for k in rows[0]:
        print(f"  {k:32s} {statistics.median(x[k] for x in rows):.3f}")


if __name__ == "__main__":
    main()
