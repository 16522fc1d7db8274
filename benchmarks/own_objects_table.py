"""The real-scan table of docs/own_objects.md from `dexfg eval` report CSVs.

    python benchmarks/own_objects_table.py --scans /work/data/scans/report.csv \
        --procedural allegro=docs/evaluation/report.csv shadow=/work/data/shadow_test/report.csv

Each hand gets two rows: the reference scans (SR per category; SR, precision, recall and
penetration over all its grasps) and the same categories' procedural test instances (SR per
category; the means over the categories, which hold equally many grasps each).
"""
from __future__ import annotations

import argparse
import csv

CATEGORIES = ["hammer", "knife", "mug", "pen", "scissors", "spray_bottle"]


def rows_of(path: str) -> dict[tuple[str, str], dict]:
    """(method, category) -> the report row (floats where they parse)."""
    out = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out[(r["method"], r["category"])] = {k: _num(v) for k, v in r.items()}
    return out


def _num(v: str):
    try:
        return float(v)
    except ValueError:
        return v


def table(scans: dict, procedural: dict[str, dict]) -> str:
    head = ("| hand | " + " | ".join(c.replace("_", " ") for c in CATEGORIES)
            + " | SR (all grasps; procedural: mean of the six) | precision | recall | pen. depth (cm) |")
    lines = [head, "|" + "---|" * (len(CATEGORIES) + 5)]
    for hand, proc in procedural.items():
        method = f"dexfg/{hand}"
        every = scans[(method, "all")]
        lines.append(f"| {hand}, real scans ({int(every['n_grasps'])} grasps) | "
                     + " | ".join(f"{scans[(method, c)]['success_rate']:.2f}" for c in CATEGORIES)
                     + f" | {every['success_rate']:.3f} | {every['precision']:.2f} | {every['recall']:.2f} | "
                       f"{every['penetration_depth_cm']:.2f} |")
        cats = [proc[(method, c)] for c in CATEGORIES]
        n = int(sum(c["n_grasps"] for c in cats))

        def mean(key: str) -> float:
            return sum(c[key] for c in cats) / len(cats)

        lines.append(f"| {hand}, procedural test instances ({n} grasps) | "
                     + " | ".join(f"{c['success_rate']:.2f}" for c in cats)
                     + f" | {mean('success_rate'):.3f} | {mean('precision'):.2f} | {mean('recall'):.2f} | "
                       f"{mean('penetration_depth_cm'):.2f} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scans", required=True, help="report.csv of `dexfg eval` on the scan datasets")
    ap.add_argument("--procedural", nargs="+", required=True, metavar="HAND=CSV",
                    help="report.csv of the same categories' procedural test instances, per hand")
    args = ap.parse_args()
    procedural = {}
    for item in args.procedural:
        hand, _, path = item.partition("=")
        procedural[hand] = rows_of(path)
    print(table(rows_of(args.scans), procedural))


if __name__ == "__main__":
    main()
