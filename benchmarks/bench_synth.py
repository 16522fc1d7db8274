"""Benchmark: grasp synthesis per object, split by stage (contact diffusion, hand mapping, batched
optimisation, MuJoCo refinement), and the process's peak memory.

    python benchmarks/bench_synth.py [--hand shadow] [--category mug] [--instances 0 1 2] [--steps 200] [--seeds 5]

Prints each object's stage times and the medians; the paper needs 16 s per object on an RTX 3090.
"""
from __future__ import annotations

import argparse
import resource
import statistics

import torch

from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--category", default="mug")
    ap.add_argument("--instances", nargs="+", default=["0", "1", "2"])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--no-refine", action="store_true")
    args = ap.parse_args()
    cfg = config_with(SynthConfig(), steps=args.steps, seeds=args.seeds, refine=not args.no_refine)
    syn = Synthesizer(args.hand, args.category, cfg)
    syn.synthesize_one(int(args.instances[0]))  # warm-up: caches (SDF grids, convex pieces, codes)
    print(f"{args.hand} on {args.category}: {args.seeds} seeds x {args.steps} steps; torch {torch.__version__}, "
          f"{torch.get_num_threads()} threads")
    stages: dict[str, list[float]] = {}
    for i in args.instances:
        rec = syn.synthesize_one(int(i))
        t = {k: rec["timing"][k] for k in ("contact", "mapping", "optimization", "refinement", "total")}
        for k, v in t.items():
            stages.setdefault(k, []).append(v)
        print(f"  {rec['instance']}: " + ", ".join(f"{k} {v:.2f} s" for k, v in t.items())
              + f"; loss {rec['loss_start']:.1f} -> {rec['losses']['total']:.1f}")
    print("  median: " + ", ".join(f"{k} {statistics.median(v):.2f} s" for k, v in stages.items())
          + f" (over {len(args.instances)} objects)")
    print(f"  peak resident memory {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")


if __name__ == "__main__":
    main()
