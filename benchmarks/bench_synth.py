"""Benchmark: grasp synthesis per object, split by stage (contact diffusion, hand mapping, batched
optimisation, MuJoCo refinement), and the process's peak memory.

    python benchmarks/bench_synth.py [--hand shadow] [--category mug] [--instances 0 1 2] [--steps 200] [--seeds 5]
    python benchmarks/bench_synth.py --hand allegro --batch-table 5 20 100 [--cold] [--baseline-tree DIR]

Prints each object's stage times and the medians; the paper needs 16 s per object on an RTX 3090.
``--batch-table N ...``: seconds per grasp for N grasps (N / 5 objects, 5 grasps each, refined), one
object at a time against all of them optimised as one batch (``dexfg synth --batch-objects``), side
by side, stage by stage; warm caches (a first pass over the objects fills them), or with ``--cold``
each mode from an empty DEXFG_CACHE and a new Synthesizer (signed-distance grids, shape codes,
convex pieces built as a first run builds them).
``--baseline-tree DIR``: also the per-object path of another checkout of this repository (e.g. a
``git worktree`` of the commit an issue was measured on), on the same objects with the same settings,
in a subprocess of this run, after a warm-up pass of its own over them; its row is printed with the
largest batch's, and the speed-up of one batch over it.
``--rounds K`` (with ``--baseline-tree``): K timed passes of each, the baseline's and one batch's
taken in turn (A B, B A, A B, ...) after one warm-up each, so a machine whose speed drifts during the
run slows both alike; prints every round and the median speed-up.

    python benchmarks/bench_synth.py --hand allegro --batch-table 100 --baseline-tree DIR --rounds 3
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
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


#: the baseline checkout's per-object run (argv: tree, hand, category, steps, seeds, objects as JSON)
_BASELINE_RUN = r"""
import json, subprocess, sys, time
tree = sys.argv[1]
sys.path.insert(0, tree)
import dexfg_framework  # the baseline checkout's, first on the path
import torch
from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with
hand, category, steps, seeds, objects = sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]), json.loads(sys.argv[6])
cfg = config_with(SynthConfig(), steps=steps, seeds=seeds, refine=True, grasps=5)
syn = Synthesizer(hand, category, cfg)
for i in objects:  # warm-up pass, as the table's rows have (caches in memory and on disk)
    syn.synthesize_object(i)
t = time.perf_counter()
per_object = [syn.synthesize_object(i) for i in objects]
wall = time.perf_counter() - t
commit = subprocess.run(["git", "-C", tree, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
stages = {k: sum(r[0]["timing"][k] for r in per_object) for k in ("contact", "mapping", "optimization", "refinement")}
print(json.dumps({"wall": wall, "stages": stages, "commit": commit, "module": dexfg_framework.__file__,
                  "threads": torch.get_num_threads()}))
"""


def baseline_per_object(tree: str, hand: str, category: str, cfg: SynthConfig, objects: list[int]) -> dict:
    """Wall and stage seconds of the checkout ``tree``'s per-object path on ``objects`` (a subprocess)."""
    out = subprocess.run([sys.executable, "-c", _BASELINE_RUN, os.path.abspath(tree), hand, category,
                          str(cfg.optim.steps), str(cfg.optim.seeds), json.dumps(objects)],
                         capture_output=True, text=True, cwd=tree, check=False)
    if out.returncode != 0:
        raise SystemExit(f"bench_synth: the baseline tree {tree} failed:\n{out.stderr[-2000:]}")
    result = json.loads(out.stdout.strip().splitlines()[-1])
    if not result["module"].startswith(os.path.abspath(tree)):
        raise SystemExit(f"bench_synth: the baseline ran {result['module']}, not the tree {tree}")
    return result


#: the baseline checkout as a server: a warm-up pass, then one timed pass per "run" line on stdin
_BASELINE_SERVE = _BASELINE_RUN.replace("""t = time.perf_counter()
per_object = [syn.synthesize_object(i) for i in objects]
wall = time.perf_counter() - t
""", """print("ready", flush=True)
for line in sys.stdin:
    if line.strip() != "run":
        break
    t = time.perf_counter()
    per_object = [syn.synthesize_object(i) for i in objects]
    wall = time.perf_counter() - t
    stages = {k: sum(r[0]["timing"][k] for r in per_object) for k in ("contact", "mapping", "optimization", "refinement")}
    print(json.dumps({"wall": wall, "stages": stages, "module": dexfg_framework.__file__}), flush=True)
sys.exit(0)
""")
assert "ready" in _BASELINE_SERVE, "the baseline server script lost its timed loop"


def interleaved_rounds(args, cfg: SynthConfig) -> None:
    """One batch against the baseline tree's per-object path, ``args.rounds`` timed passes each, in turn."""
    n = max(args.batch_table)
    objects = list(range(max(1, n // cfg.grasps)))
    g = len(objects) * cfg.grasps
    tree = os.path.abspath(args.baseline_tree)
    commit = subprocess.run(["git", "-C", tree, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    print(f"{args.hand} on {args.category}: {g} refined grasps ({len(objects)} objects x {cfg.grasps}), "
          f"{cfg.optim.seeds} seeds x {cfg.optim.steps} steps, warm caches; one batch here against the per-object "
          f"path at {commit}, {args.rounds} rounds in turn; {environment_line()}")
    server = subprocess.Popen([sys.executable, "-c", _BASELINE_SERVE, tree, args.hand, args.category,
                               str(cfg.optim.steps), str(cfg.optim.seeds), json.dumps(objects)],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, cwd=tree)
    assert server.stdin is not None and server.stdout is not None

    def baseline_pass() -> float:
        server.stdin.write("run\n")
        server.stdin.flush()
        line = server.stdout.readline()
        if not line:
            raise SystemExit(f"bench_synth: the baseline tree {tree} stopped (its error is above)")
        result = json.loads(line)
        if not result["module"].startswith(tree):
            raise SystemExit(f"bench_synth: the baseline ran {result['module']}, not the tree {tree}")
        return result["wall"]

    _, _, syn = _run(args.hand, args.category, cfg, objects, True, False)  # warm-up here
    if server.stdout.readline().strip() != "ready":  # and the baseline's own warm-up pass
        raise SystemExit(f"bench_synth: the baseline tree {tree} failed to start")
    print("| round | order | per object at " + commit + " (s/grasp) | one batch (s/grasp) | speed-up |")
    print("|---|---|---|---|---|")
    ratios = []
    for r in range(args.rounds):
        walls = {}
        order = ("baseline", "batch") if r % 2 == 0 else ("batch", "baseline")
        for which in order:
            walls[which] = baseline_pass() if which == "baseline" else _run(args.hand, args.category, cfg, objects,
                                                                            True, False, syn)[0]
        ratios.append(walls["baseline"] / walls["batch"])
        print(f"| {r + 1} | {' then '.join(order)} | {walls['baseline'] / g:.2f} | {walls['batch'] / g:.2f} | "
              f"{ratios[-1]:.2f}x |", flush=True)
    server.stdin.close()
    server.wait()
    print(f"median speed-up over {args.rounds} rounds: {statistics.median(ratios):.2f}x "
          f"(range {min(ratios):.2f}-{max(ratios):.2f}x)")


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
        if args.baseline_tree and n == max(args.batch_table):
            base = baseline_per_object(args.baseline_tree, args.hand, args.category, cfg, objects)
            g = len(objects) * grasps
            print(f"| {g} | {len(objects)} | per object at {base['commit']} | {base['wall'] / g:.2f} | "
                  + " | ".join(f"{base['stages'][k] / g:.3f}" for k in STAGES) + f" | {rows[False] / base['wall']:.2f}x |")
            print(f"one batch against the per-object path at {base['commit']} ({base['threads']} torch threads), "
                  f"side by side in this run: {base['wall'] / rows[True]:.2f}x")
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
    ap.add_argument("--baseline-tree", help="with --batch-table: also another checkout's per-object path "
                                            "(a git worktree), side by side at the largest size")
    ap.add_argument("--rounds", type=int, default=0,
                    help="with --baseline-tree: this many timed passes of the baseline and of one batch, in turn")
    args = ap.parse_args()
    cfg = config_with(SynthConfig(), steps=args.steps, seeds=args.seeds, refine=not args.no_refine)
    if args.batch_table and args.baseline_tree and args.rounds > 0:
        interleaved_rounds(args, config_with(cfg, grasps=5))
        return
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
