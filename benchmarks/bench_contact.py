"""Benchmark: contact extraction for one demonstration (~2048 object points, ~3000 hand points).

    python benchmarks/bench_contact.py [--demo FILE] [--runs 20]

Times ``extract_contact`` (hand SDF at the object samples, knuckle and anchor labels, object SDF
at the hand samples) with the object samples cached, as in a synthesis run; prints the median.
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.contact.demo import load_demo
from dexfg_framework.contact.extract import ContactParams, extract_contact
from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.hands.model import HandModel
from dexfg_framework.registry import get_registry

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--demo", default=str(ROOT / "object_categories" / "mug" / "demos" / "use.start.yaml"))
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--hand-points", type=int, default=3000)
    args = ap.parse_args()
    demo = load_demo(args.demo, get_registry())
    model = HandModel(demo.hand_model.description, surface_points=args.hand_points)
    hand = PosedHand.from_model(model, demo.q, demo.wrist)
    params = ContactParams(n_object_points=2048)
    extract_contact(demo.object, hand, params)  # warm-up: object samples cached
    times = []
    for _ in range(args.runs):
        t = time.perf_counter()
        maps = extract_contact(demo.object, hand, params)
        times.append(time.perf_counter() - t)
    print(f"demo {Path(args.demo).name} on {demo.object.name}: {len(maps.object_points)} object points, "
          f"{len(maps.hand_points)} hand points, {int(maps.object_in_contact.sum())} in contact; "
          f"torch {torch.__version__}, {torch.get_num_threads()} threads")
    print(f"  extract_contact median {statistics.median(times) * 1e3:.1f} ms over {args.runs} runs "
          f"(min {min(times) * 1e3:.1f}, max {max(times) * 1e3:.1f})")


if __name__ == "__main__":
    main()
