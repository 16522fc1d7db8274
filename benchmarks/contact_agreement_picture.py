"""Where a grasp's contact agrees with the demonstration's: object samples both touch (green), only
the demonstration touches (gold: recall's loss) and only the grasp touches (red: precision's loss),
with the hand's surface samples (blue), from three cameras, one row per grasp.

    python benchmarks/contact_agreement_picture.py DATASET OUT.png [INDEX ...] [--title T]

DATASET: a `dexfg synth` folder; INDEX: record numbers in it (default 0). Touches are counted as
functionality precision and recall count them (the evaluator's contact distance, 5 mm).
"""
from __future__ import annotations

import argparse

import dexfg_framework  # noqa: F401  (before torch: the package pins its threads)
import numpy as np

from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.evaluate.metrics import (EvalConfig, GraspEvaluator, demonstration_touches, final_grasp,
                                              grasp_touches)
from dexfg_framework.synth.dataset import GraspDataset

VIEWS = ((20, -90), (20, 0), (80, -90))
COLOURS = {"none": (0.8, 0.8, 0.8, 0.15), "demo": (0.9, 0.7, 0.0, 1.0), "both": (0.0, 0.7, 0.0, 1.0),
           "grasp": (0.9, 0.0, 0.0, 1.0)}


def sample_colours(grasp: np.ndarray, demo: np.ndarray) -> np.ndarray:
    """(N, 4) RGBA per object sample from the (N,) bool touches of the grasp and the demonstration."""
    col = np.tile(COLOURS["none"], (len(grasp), 1))
    col[demo & ~grasp], col[demo & grasp], col[grasp & ~demo] = COLOURS["demo"], COLOURS["both"], COLOURS["grasp"]
    return col


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset")
    ap.add_argument("out")
    ap.add_argument("index", nargs="*", type=int, default=[0])
    ap.add_argument("--title", default="")
    args = ap.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    records = list(GraspDataset.open(args.dataset).records())
    cfg = EvalConfig(simulate=False)
    ev = GraspEvaluator(records[0]["hand"], records[0]["category"], cfg, demo=records[0].get("demo"))
    fig = plt.figure(figsize=(9, 3 * len(args.index)))
    for row, i in enumerate(args.index):
        rec = records[i]
        target = ev.target(rec["instance"])
        q, W, _, _ = final_grasp(ev.model, rec)
        T = ev.model.forward_kinematics(q.double(), W.double())
        grasp = grasp_touches(ev.model, T, target, cfg.contact_distance)[0]
        demo = demonstration_touches(target, cfg.contact_distance)
        both = (grasp & demo).sum()
        p, r = both / max(grasp.sum(), 1), both / max(demo.sum(), 1)
        x, hand = target.object_points.numpy(), PosedHand.from_model(ev.model, q.double(), W.double()).points
        for k, (elev, azim) in enumerate(VIEWS):
            ax = fig.add_subplot(len(args.index), len(VIEWS), row * len(VIEWS) + k + 1, projection="3d")
            ax.scatter(*x.T, c=sample_colours(grasp, demo), s=2)
            ax.scatter(*hand[::3].T, c="b", s=0.5, alpha=0.35)
            ax.view_init(elev, azim)
            ax.set_box_aspect(np.ptp(np.r_[x, hand], 0))
            ax.set_axis_off()
            if k == 0:
                ax.set_title(f"{args.title} {rec['key']}: precision {p:.2f}, recall {r:.2f}".strip(), fontsize=8,
                             loc="left")
    plt.tight_layout()
    plt.savefig(args.out, dpi=70)
    print(args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
