"""Benchmark: DexFG-Net on a single-view cloud. Shape completion (the paper: ~15 s for 300
iterations on an RTX 3090): seconds per stage (ICP, optimisation, marching cubes) and in total, with
the IoU and NCD reached, for the held-out test instances of a category. Grasps (the paper: 0.25 s to
sample and refine 5 grasps on a GPU): seconds for the installed sampler and RefineNet of each
``--hands`` hand to sample, refine (K steps) and rank ``--grasps`` grasps on each test instance.

    python benchmarks/bench_dexfg_net.py [--category mug] [--runs 3] [--iterations 300] [--device cpu]
        [--hands allegro schunk_svh] [--grasps 5] [--part all|completion|grasps]

Prints medians over runs (each run: every test instance, view 0, seed 0).
"""
from __future__ import annotations

import argparse
import statistics
from dataclasses import replace

import numpy as np
import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.nets.features import RefineFeatures
from dexfg_framework.nets.plan import NetPlanner, PlanConfig
from dexfg_framework.objects.scan import scan_view
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.complete import CompletionConfig, complete_shape
from dexfg_framework.shape.evaluate import completion_metrics
from dexfg_framework.shape.model import ShapeModel
from dexfg_framework.versions import environment_line


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--category", default="mug")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--iterations", type=int, default=CompletionConfig.iterations)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--hands", nargs="+", default=["allegro", "schunk_svh"])
    ap.add_argument("--grasps", type=int, default=5)
    ap.add_argument("--part", choices=["all", "completion", "grasps"], default="all")
    args = ap.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    if args.part in ("all", "grasps"):
        bench_grasps(args)
    if args.part in ("all", "completion"):
        bench_completion(args)


def bench_grasps(args) -> None:
    """Seconds to sample, refine and rank ``args.grasps`` grasps (the target prepared beforehand)."""
    reg = get_registry(load_entrypoints=False)
    print(f"grasp sampling and refinement, {args.category}, {args.grasps} grasps "
          f"(x{PlanConfig.candidates} candidates), device {args.device}")
    print(f"  {environment_line()}")
    for hand in args.hands:
        planner = NetPlanner(hand, args.category, reg, device=args.device)
        cfg = PlanConfig(grasps=args.grasps)
        times = []
        for index in planner.category.test_indices:
            obj = planner.category.instance(index)
            target = planner.syn.target_for(obj).to(args.device)
            features = RefineFeatures(planner.model, target)
            planner.plan_target(target, features, cfg)  # warm-up
            per = [planner.plan_target(target, features, cfg)[1] for _ in range(args.runs)]
            times.append(statistics.median(per))
        print(f"  {hand}: {statistics.median(times):.3f} s per {args.grasps} grasps (median over "
              f"{len(times)} test instances of the median of {args.runs} runs; "
              f"K = {planner.refiner.net.cfg.iterations} RefineNet steps)")  # type: ignore[union-attr]
    print("  aim: <= 0.25 s for 5 grasps on this machine (the paper's figure on a GPU)")


def bench_completion(args) -> None:
    cat = get_registry(load_entrypoints=False).category(args.category)
    model = ShapeModel.load(cat.weights_path("shape_model")).to(args.device)
    template = cat.instance(0).mesh
    cfg = replace(CompletionConfig(), iterations=args.iterations)
    print(f"shape completion, {cat.name}, {args.iterations} iterations, device {args.device}")
    print(f"  {environment_line()}")
    if args.device.startswith("cuda"):
        print(f"  GPU: {torch.cuda.get_device_name(torch.device(args.device))}")
    stages: dict[str, list[float]] = {}
    for index in cat.test_indices:
        obj = cat.instance(index)
        scan = scan_view(obj.mesh, 0, 0)
        truth = obj.mesh.copy()
        truth.apply_transform(np.linalg.inv(scan.camera_pose))
        per_run = []
        for _ in range(args.runs):
            result = complete_shape(scan.points, model, template, cfg)
            per_run.append(result.seconds)
        m = completion_metrics(result.mesh, truth)
        med = {k: statistics.median(r[k] for r in per_run) for k in per_run[0]}
        for k, v in med.items():
            stages.setdefault(k, []).append(v)
        print(f"  {obj.name}: {len(scan.points)} points, " + ", ".join(f"{k} {v:.2f} s" for k, v in med.items())
              + f"; IoU {m['iou']:.3f}, NCD {m['ncd']:.4f}  (median of {args.runs} runs)")
    print("  over the test instances (median): " + ", ".join(f"{k} {statistics.median(v):.2f} s"
                                                           for k, v in stages.items()))
    print("  aim: completion <= 15 s on this machine (the paper's figure on an RTX 3090)")


if __name__ == "__main__":
    main()
