"""Benchmark: grasp synthesis per object, split by stage (contact diffusion, hand mapping, batched
optimisation, MuJoCo refinement), and the process's peak memory.

    python benchmarks/bench_synth.py [--hand shadow] [--category mug] [--instances 0 1 2] [--steps 200] [--seeds 5]
    python benchmarks/bench_synth.py --hand allegro --batch-table 5 20 100 [--cold]

Prints each object's stage times and the medians; the paper needs 16 s per object on an RTX 3090.
``--batch-table N ...``: seconds per grasp for N grasps (N / 5 objects, 5 grasps each, refined), one
object at a time against all of them optimised as one batch (``dexfg synth --batch-objects``), side
by side, stage by stage; warm caches (a first pass over the objects fills them), or with ``--cold``
each mode from an empty DEXFG_CACHE and a new Synthesizer (signed-distance grids, shape codes,
convex pieces built as a first run builds them).
"""
from __future__ import annotations

import argparse
import os
import resource
import statistics
import tempfile
import time

from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with
from dexfg_framework.versions import environment_line

STAGES = ("contact", "mapping", "optimization", "refinement")


def _stage_sums(per_object: list[list[dict]]) -> dict[str, float]:
    """Seconds per stage summed over the objects (each object's records share its timing)."""
    return {k: sum(records[0]["timing"][k] for records in per_object) for k in STAGES}


def _run(hand: str, category: str, cfg: SynthConfig, objects: list[int], batched: bool, cold: bool,
         syn: Synthesizer | None = None) -> tuple[float, dict[str, float], Synthesizer]:
    """(wall seconds, stage seconds) of synthesising ``objects``; ``cold``: a fresh cache and Synthesizer."""
    if cold:
        os.environ["DEXFG_CACHE"] = tempfile.mkdtemp(prefix="dexfg-cold-")
        syn = None
    syn = syn or Synthesizer(hand, category, cfg)
    t = time.perf_counter()
    per_object = syn.synthesize_objects(objects) if batched else [syn.synthesize_object(i) for i in objects]
    return time.perf_counter() - t, _stage_sums(per_object), syn


def batch_table(args, cfg: SynthConfig) -> None:
    """Seconds per grasp at each size, one object at a time against one batch."""
    grasps = cfg.grasps
    print(f"{args.hand} on {args.category}: {grasps} refined grasps per object, {cfg.optim.seeds} seeds x "
          f"{cfg.optim.steps} steps; {'cold' if args.cold else 'warm'} caches; {environment_line()}")
    print("| grasps | objects | mode | s/grasp | contact | mapping | optimisation | refinement | speed-up |")
    print("|---|---|---|---|---|---|---|---|---|")
    syn = None
    for n in args.batch_table:
        objects = list(range(max(1, n // grasps)))
        if not args.cold and syn is None:
            _, _, syn = _run(args.hand, args.category, cfg, list(range(max(args.batch_table) // grasps)), True, False)
        rows = {}
        for batched in (False, True):
            wall, stages, syn = _run(args.hand, args.category, cfg, objects, batched, args.cold, syn)
            rows[batched] = wall
            g = len(objects) * grasps
            print(f"| {g} | {len(objects)} | {'one batch' if batched else 'per object'} | {wall / g:.2f} | "
                  + " | ".join(f"{stages[k] / g:.3f}" for k in STAGES) + f" | {rows[False] / wall:.2f}x |")
    print(f"peak resident memory {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--category", default="mug")
    ap.add_argument("--instances", nargs="+", default=["0", "1", "2"])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--no-refine", action="store_true")
    ap.add_argument("--batch-table", type=int, nargs="+", help="grasp counts (5 per object): per object vs one batch")
    ap.add_argument("--cold", action="store_true", help="with --batch-table: empty caches for each mode")
    args = ap.parse_args()
    cfg = config_with(SynthConfig(), steps=args.steps, seeds=args.seeds, refine=not args.no_refine)
    if args.batch_table:
        batch_table(args, config_with(cfg, grasps=5))
        return
    syn = Synthesizer(args.hand, args.category, cfg)
    syn.synthesize_one(int(args.instances[0]))  # warm-up: caches (SDF grids, convex pieces, codes)
    print(f"{args.hand} on {args.category}: {args.seeds} seeds x {args.steps} steps; {environment_line()}")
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
