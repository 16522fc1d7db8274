"""Grasps of datasets side by side, each the record's final grasp (refined when it was), from three
views, labelled with its SR outcome when the dataset has been evaluated:

    .venv/bin/python scripts/render_grasps.py --out FILE DIR:KEY [DIR:KEY ...] [--labels A B ...]

e.g. docs/evaluation/failures/svh_pen_tripod.png: the same pen's grasps with the paper's weights and
with the pen's own (docs/evaluation/failures.md). Only reads the datasets.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import dexfg_framework  # noqa: E402,F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch  # noqa: E402

from dexfg_framework.contact.posed_hand import PosedHand  # noqa: E402
from dexfg_framework.contact.render import render_grasp_grid  # noqa: E402
from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, final_grasp  # noqa: E402
from dexfg_framework.evaluate.report import EVAL_FILE, stored_results  # noqa: E402
from dexfg_framework.synth.dataset import GraspDataset  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("grasps", nargs="+", metavar="DIR:KEY", help="a dataset folder and a record key")
    ap.add_argument("--labels", nargs="+", default=None, help="a label per grasp (default: DIR's name)")
    ap.add_argument("--title", default="")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    if args.labels and len(args.labels) != len(args.grasps):
        ap.error(f"--labels: give {len(args.grasps)} labels, one per grasp")
    evaluators: dict[tuple[str, str], GraspEvaluator] = {}
    datasets: dict[str, tuple[dict, dict]] = {}  # folder -> (key -> record, key -> stored result)
    items = []
    for n, item in enumerate(args.grasps):
        folder, sep, key = item.rpartition(":")
        if not sep:
            ap.error(f"{item!r}: give DIR:KEY")
        if folder not in datasets:
            datasets[folder] = ({r["key"]: r for r in GraspDataset.open(folder).records()},
                                stored_results(Path(folder) / EVAL_FILE, EvalConfig().hash()))
        records, results = datasets[folder]
        if key not in records:
            ap.error(f"{folder}: no record {key!r}")
        record = records[key]
        which_ev = (record["hand"], record["category"], record.get("demo"))
        if which_ev not in evaluators:
            evaluators[which_ev] = GraspEvaluator(*which_ev[:2], demo=which_ev[2])
        ev = evaluators[which_ev]
        q, W, _, which = final_grasp(ev.model, record)
        result = results.get(key)
        outcome = "" if result is None else (" held" if result["success"] else f" lost in {result['failed_phase']}")
        label = args.labels[n] if args.labels else Path(folder).name
        items.append((f"{label}\n{key} ({which}){outcome}", ev.target(record["instance"]).obj,
                      PosedHand.from_model(ev.model, q, W)))
    path = render_grasp_grid(items, args.out, title=args.title, views=((25, -60), (25, 120), (80, 0)))
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
