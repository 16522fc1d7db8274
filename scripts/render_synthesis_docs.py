"""Synthesised grasps of the six robot hands on four categories, and the ablation of mapping inits.

    .venv/bin/python scripts/render_synthesis_docs.py [--renders] [--ablation] [--instance 1]

--renders: docs/synthesis/<hand>.png, one figure per hand with its grasp on each category's
instance (diffused contact, 5 seeds x 200 steps, MuJoCo-refined), two views each.
--ablation: convergence steps of the optimisation from the mapping init vs the mean pose, direct
joint mapping and fingertip-only retargeting (Shadow; refinement off), written as a table to
docs/synthesis/README.md.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from dexfg_framework.contact.author import pose_to_wrist
from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.contact.render import render_grasp_grid
from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "synthesis"
HANDS = ["shadow", "schunk_svh", "hit_dlr_ii", "allegro", "barrett", "parallel_gripper"]
CATEGORIES = ["mug", "spray_bottle", "knife", "pen"]
INITS = ["mapping", "mean", "direct", "fingertip"]


def renders(instance: int) -> None:
    summary = {}
    for hand in HANDS:
        items = []
        for cat in CATEGORIES:
            syn = Synthesizer(hand, cat, SynthConfig())
            rec = syn.synthesize_one(instance)
            q = torch.tensor([[rec["refined"]["q"][n] for n in syn.model.actuated_joint_names]], dtype=torch.float64)
            w = rec["refined"]["wrist"]
            W = pose_to_wrist(w["position"], w["quaternion_wxyz"])
            obj = syn.category.instance(instance).scaled(syn.scale)
            items.append((f"{rec['instance']}", obj, PosedHand.from_model(syn.model, q, W)))
            summary[f"{hand}/{cat}"] = {k: rec[k] for k in ("losses", "timing", "convergence_step")} | {
                "penetration_mm": [rec["refined"]["penetration_before_mm"], rec["refined"]["penetration_after_mm"]],
                "contacts": rec["refined"]["contacts"]}
            print(f"{hand} {cat}: loss {rec['loss_start']:.1f} -> {rec['losses']['total']:.1f}, "
                  f"penetration {rec['refined']['penetration_before_mm']:.1f} -> "
                  f"{rec['refined']['penetration_after_mm']:.1f} mm, {rec['timing']['total']:.1f} s", flush=True)
        render_grasp_grid(items, OUT / f"{hand}.png", f"{hand}: synthesised functional grasps (refined in MuJoCo)")
    (OUT / "renders.json").write_text(json.dumps(summary, indent=1))


def _steps_to(curve: list[float], level: float) -> int:
    """First step at which the (best-so-far) loss curve is at or below ``level``."""
    best = float("inf")
    for k, v in enumerate(curve):
        best = min(best, v)
        if best <= level:
            return k
    return len(curve)


def ablation(instance: int) -> None:
    rows, table = [], {}
    for cat in CATEGORIES:
        curves = {}
        for init in INITS:
            syn = Synthesizer("shadow", cat, config_with(SynthConfig(), init=init, refine=False))
            rec = syn.synthesize_one(instance)
            curves[init] = rec["loss_curve"]
            print(f"{cat} {init}: loss {rec['loss_start']:.1f} -> {rec['losses']['total']:.1f}", flush=True)
        finals = {k: min(c) for k, c in curves.items()}
        lo, hi = min(finals.values()), max(c[0] for c in curves.values())
        level = max(finals.values()) + 0.01 * (hi - lo)  # a loss every init reaches
        steps = {k: _steps_to(c, level) for k, c in curves.items()}
        table[cat] = {"level": level, "steps": steps, "final": finals, "start": {k: c[0] for k, c in curves.items()}}
        ratio = {k: steps[k] / max(steps["mapping"], 1) for k in INITS[1:]}
        rows.append(f"| {cat} | " + " | ".join(f"{steps[k]}" for k in INITS) + " | "
                    + " | ".join(f"{ratio[k]:.1f}x" for k in INITS[1:]) + " | "
                    + " | ".join(f"{finals[k]:.1f}" for k in INITS) + " |")
    (OUT / "ablation.json").write_text(json.dumps(table, indent=1))
    text = ["# Grasp synthesis", "",
            "Pictures: `<hand>.png`, each hand on instance 1 of mug, spray bottle, knife and pen (contact diffused",
            "from the demonstration on instance 0), 5 seeds x 200 steps, refined in MuJoCo "
            "(`scripts/render_synthesis_docs.py --renders`).", "",
            *[f"![]({h}.png)" for h in HANDS], "",
            "## Ablation: initialisation", "",
            f"Shadow on instance {instance} of each category, 5 seeds x 200 steps, no refinement "
            "(`scripts/render_synthesis_docs.py --ablation`).",
            "Convergence steps: the first step at which the best seed's loss reaches a level every init reaches",
            "(the worst final loss plus 1 % of the loss range), so a better start counts. Ratios: steps of the",
            "other inits over the mapping's (counted as at least 1); the paper reports 3.3-5.6x for the mean pose.",
            "", "| category | mapping | mean pose | direct joint | fingertip | mean / mapping | direct / mapping | "
            "fingertip / mapping | final loss (mapping, mean, direct, fingertip) |||| ",
            "|---|---|---|---|---|---|---|---|---|---|---|---|", *rows, ""]
    (OUT / "README.md").write_text("\n".join(text))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renders", action="store_true")
    ap.add_argument("--ablation", action="store_true")
    ap.add_argument("--instance", type=int, default=1)
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    if args.ablation:
        ablation(args.instance)
    if args.renders:
        renders(args.instance)


if __name__ == "__main__":
    main()
