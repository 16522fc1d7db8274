"""Benchmark: parallel efficiency of synthesis across worker processes and a local Ray cluster.

    python benchmarks/bench_scale.py [--hand allegro] [--category mug] [--instances 0 1 2 3]
                                     [--workers 2] [--grasps 5] [--steps 200] [--work DIR]

Runs the same objects serially (one process, one torch thread) and with ``--executor local`` and
``--executor ray`` (``--workers`` processes of one thread each), each into a fresh dataset after
one warm-up run that fills the on-disk caches (signed-distance grids, codes, convex pieces), and
prints wall time, seconds per grasp and the parallel efficiency T_serial / (workers x T_parallel).
It also checks that every run wrote the same records (timing aside).
"""
from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from dexfg_framework.versions import environment_line

ROOT = Path(__file__).resolve().parents[1]


def records(folder: Path) -> dict[str, dict]:
    out = {}
    for shard in sorted((folder / "shards").glob("*.jsonl")):
        for line in shard.read_text().splitlines():
            r = json.loads(line)
            r.pop("timing")
            out[r["key"]] = r
    return out


def run(args, out: Path, extra: list[str]) -> float:
    cmd = [sys.executable, "-m", "dexfg_framework.cli.main", "synth", "--hand", args.hand, "--category",
           args.category, "--instances", *args.instances, "--grasps", str(args.grasps), "--steps", str(args.steps),
           "--threads", "1", "--out", str(out), *extra]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="allegro")
    ap.add_argument("--category", default="mug")
    ap.add_argument("--instances", nargs="+", default=["0", "1", "2", "3"])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--grasps", type=int, default=5)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--work", default=None, help="folder for the datasets (default: a temporary one)")
    args = ap.parse_args()
    work = Path(args.work or tempfile.mkdtemp(prefix="bench_scale_"))
    work.mkdir(parents=True, exist_ok=True)
    print(f"{args.hand} on {args.category}, objects {' '.join(args.instances)}, {args.grasps} grasps each, "
          f"{args.steps} steps; {environment_line()} (in the benchmark process; each run uses 1 thread per process)")
    run(args, work / "warmup", [])  # caches
    runs = {"serial": [], "local": ["--executor", "local", "--workers", str(args.workers)],
            "ray": ["--executor", "ray", "--workers", str(args.workers)]}
    times, recs = {}, {}
    for name, extra in runs.items():
        out = work / name
        shutil.rmtree(out, ignore_errors=True)
        try:
            times[name] = run(args, out, extra)
        except subprocess.CalledProcessError as e:
            print(f"  {name}: failed ({e}); is Ray installed (pip install 'dexfg-framework[ray]')?")
            continue
        recs[name] = records(out)
    n = len(args.instances) * args.grasps
    for name, t in times.items():
        workers = 1 if name == "serial" else args.workers
        eff = times["serial"] / (workers * t) if "serial" in times else float("nan")
        same = "same records as serial" if recs[name] == recs.get("serial") else "RECORDS DIFFER from serial"
        print(f"  {name:6s} ({workers} worker{'s' if workers > 1 else ''}): {t:7.1f} s, {t / n:5.2f} s per grasp, "
              f"efficiency {eff:.2f}; {same}")


if __name__ == "__main__":
    main()
