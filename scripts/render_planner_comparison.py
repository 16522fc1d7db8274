"""The Allegro grasps of every planner of the paper benchmark on the same objects, side by side.

    .venv/bin/python scripts/render_planner_comparison.py [--bench out/paper_benchmark] [--out docs/evaluation/planners.png]

Reads the benchmark datasets (benchmarks/run_paper_benchmark.py), takes each planner's best grasp
(#0) on the first test instance of each category, and draws one figure per category group.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.contact.render import render_grasp_grid
from dexfg_framework.evaluate.metrics import GraspEvaluator, final_grasp

ROOT = Path(__file__).resolve().parents[1]
ROWS = ["dexfg_allegro", "dexpilot_allegro", "graspit_allegro", "contactgrasp_allegro"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default=str(ROOT / "out" / "paper_benchmark"))
    ap.add_argument("--out", default=str(ROOT / "docs" / "evaluation"))
    ap.add_argument("--categories", nargs="+", default=["mug", "spray_bottle", "knife", "pen", "key", "scissors"])
    args = ap.parse_args()
    bench = Path(args.bench)
    evaluators = {}
    for cat in args.categories:
        items = []
        for row in ROWS:
            shard = bench / row / cat / "shards" / "shard-00000.jsonl"
            if not shard.is_file():
                continue
            rec = json.loads(shard.read_text().splitlines()[0])
            ev = evaluators.setdefault(cat, GraspEvaluator(rec["hand"], cat))
            q, W, _, which = final_grasp(ev.model, rec)
            obj = ev.target(rec["instance"]).obj
            res = {}
            results = bench / row / cat / "evaluation.jsonl"
            if results.is_file():
                for line in results.read_text().splitlines():
                    r = json.loads(line)
                    if r["key"] == rec["key"]:
                        res = r
            label = (f"{rec['planner']} ({which})\nSR {'ok' if res.get('success') else 'fail'}, "
                     f"P {res.get('precision', 0):.2f} R {res.get('recall', 0):.2f}")
            items.append((label, obj, PosedHand.from_model(ev.model, q, W)))
        if items:
            out = Path(args.out) / f"planners_{cat}.png"
            render_grasp_grid(items, out, title=f"Allegro on {rec['instance']}: each planner's best grasp", dpi=70)
            print(out)


if __name__ == "__main__":
    main()
