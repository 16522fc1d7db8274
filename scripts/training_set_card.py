"""The training set's card table (docs/datasets.md), computed from the data: for each hand and
category of ``OUT/HAND/CATEGORY`` the grasps, objects (extra instances), evaluated grasps, SR,
mean penetration depth and the median synthesis time per grasp; then a line per hand and the total.

    python scripts/training_set_card.py datasets/training_set

Only reads (the dataset folders are opened read-only, the evaluation files parsed).
"""
from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from dexfg_framework.evaluate.metrics import EvalConfig
from dexfg_framework.evaluate.report import EVAL_FILE, stored_results
from dexfg_framework.synth.dataset import GraspDataset

HANDS = ["allegro", "schunk_svh", "shadow", "hit_dlr_ii", "barrett", "parallel_gripper"]


def _mean(values: list[float], digits: int = 3) -> str:
    return f"{sum(values) / len(values):.{digits}f}" if values else ""


def dataset_row(folder: Path, eval_hash: str) -> dict:
    """One dataset's figures: grasps, objects, extra objects, evaluated, SR, penetration, s/grasp."""
    ds = GraspDataset.open(folder)
    records = list(ds.records())
    results = stored_results(folder / EVAL_FILE, eval_hash)
    evaluated = [results[r["key"]] for r in records if r["key"] in results]
    instances = {r["instance_index"] for r in records}
    return {"grasps": len(records), "objects": len(instances),
            "extra": sum(1 for i in instances if i >= 20),
            "evaluated": len(evaluated),
            "success": [float(e["success"]) for e in evaluated],
            "penetration": [e["penetration_depth_cm"] for e in evaluated],
            "per_grasp": [r["timing"]["per_grasp"] for r in records if r.get("timing")]}


def card(out: Path) -> str:
    """The Markdown table of every dataset under ``out``, per-hand lines and the total."""
    eval_hash = EvalConfig().hash()
    lines = ["| hand | category | grasps | objects (extra) | evaluated | SR | penetration (cm) | s/grasp (median) |",
             "|---|---|---|---|---|---|---|---|"]
    totals = []
    hands = [h for h in HANDS if (out / h).is_dir()] + sorted(
        p.name for p in out.iterdir() if p.is_dir() and p.name not in HANDS)
    for hand in hands:
        rows = [(c.name, dataset_row(c, eval_hash)) for c in sorted((out / hand).iterdir())
                if (c / "manifest.json").is_file()]
        for category, r in rows:
            median = f"{statistics.median(r['per_grasp']):.2f}" if r["per_grasp"] else ""
            lines.append(f"| {hand} | {category} | {r['grasps']} | {r['objects']} ({r['extra']}) | "
                         f"{r['evaluated']} | {_mean(r['success'], 2)} | "
                         f"{_mean(r['penetration'])} | {median} |")
        success = [s for _, r in rows for s in r["success"]]
        totals.append((hand, sum(r["grasps"] for _, r in rows), sum(r["evaluated"] for _, r in rows),
                       len(rows), success))
    lines.append("")
    for hand, grasps, evaluated, n, success in totals:
        sr = f", SR {sum(success) / len(success):.3f}" if success else ""
        lines.append(f"- {hand}: {grasps} grasps over {n} categories, {evaluated} evaluated{sr}")
    lines.append(f"- total: {sum(t[1] for t in totals)} grasps, {sum(t[2] for t in totals)} evaluated")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path, help="the training set's folder (OUT of make_training_set.sh)")
    args = parser.parse_args(argv)
    if not args.out.is_dir():
        print(f"training_set_card: {args.out}: not a folder", file=sys.stderr)
        return 2
    print(card(args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
