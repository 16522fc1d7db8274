"""Synthesised grasps of the six robot hands on four categories, and the ablation of mapping inits.

    .venv/bin/python scripts/render_synthesis_docs.py [--renders] [--ablation] [--instance 1]

--renders: docs/synthesis/<hand>.png, one figure per hand with its grasp on each category's
instance (diffused contact, 5 seeds x 200 steps, MuJoCo-refined), two views each.
--against-demo CATEGORY: the demonstration beside Shadow's, Schunk SVH's and Allegro's refined grasps
on the demonstrated instance (instance 0), to compare the gestures: docs/synthesis/<category>_vs_demo.png.
--ablation: convergence steps of the optimisation from the mapping init vs the mean pose, direct
joint mapping and fingertip-only retargeting (--ablation-hand, default Shadow, all ten categories,
--ablation-instances x --ablation-seeds runs each, the extra seeds' jitter scaled by --ablation-jitter,
in --workers processes; refinement off), kept per hand and jitter in docs/synthesis/ablation.json and
written as tables to docs/synthesis/README.md.
"""
from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.atomic import atomic_write
from dexfg_framework.contact.author import pose_to_wrist
from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.contact.render import render_grasp_grid
from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "synthesis"
HANDS = ["shadow", "schunk_svh", "hit_dlr_ii", "allegro", "barrett", "parallel_gripper"]
CATEGORIES = ["mug", "spray_bottle", "knife", "pen"]  # renders: in this order (pen last: its model trains last)
INITS = ["mapping", "mean", "direct", "fingertip"]


def renders(instance: int) -> None:
    """Synthesise every (category, hand) pair (kept in renders.json, so a second call resumes), then draw."""
    path = OUT / "renders.json"
    done = json.loads(path.read_text()) if path.is_file() else {}
    for cat in CATEGORIES:
        for hand in HANDS:
            key = f"{hand}/{cat}"
            if key in done:
                continue
            syn = Synthesizer(hand, cat, SynthConfig())
            rec = syn.synthesize_one(instance)
            done[key] = {"instance": rec["instance"], "scale": rec["scale"], "refined": rec["refined"],
                         "losses": rec["losses"], "timing": rec["timing"], "loss_start": rec["loss_start"],
                         "convergence_step": rec["convergence_step"]}
            atomic_write(path, json.dumps(done, indent=1))
            print(f"{hand} {cat}: loss {rec['loss_start']:.1f} -> {rec['losses']['total']:.1f}, penetration "
                  f"{rec['refined']['penetration_before_mm']:.1f} -> {rec['refined']['penetration_after_mm']:.1f} mm, "
                  f"{rec['refined']['contacts']} contacts, {rec['timing']['total']:.1f} s", flush=True)
    from dexfg_framework.registry import get_registry

    reg = get_registry(load_entrypoints=False)
    for hand in HANDS:
        model = reg.hand_model(hand)
        items = []
        for cat in CATEGORIES:
            r = done[f"{hand}/{cat}"]
            q = torch.tensor([[r["refined"]["q"][n] for n in model.actuated_joint_names]], dtype=torch.float64)
            W = pose_to_wrist(r["refined"]["wrist"]["position"], r["refined"]["wrist"]["quaternion_wxyz"])
            obj = reg.category(cat).instance(r["instance"]).scaled(r["scale"])
            items.append((r["instance"], obj, PosedHand.from_model(model, q, W)))
        render_grasp_grid(items, OUT / f"{hand}.png", f"{hand}: synthesised functional grasps (refined in MuJoCo)")
        print(f"wrote {OUT / (hand + '.png')}", flush=True)


def against_demo(category: str, hands=("shadow", "schunk_svh", "allegro")) -> Path:
    """The human demonstration and each hand's refined grasp on the same (demonstrated) instance."""
    from dexfg_framework.contact.demo import load_demo
    from dexfg_framework.registry import get_registry

    reg = get_registry(load_entrypoints=False)
    cat = reg.category(category)
    demo = load_demo(cat.demo_paths()[0], reg, category=cat)
    items = [(f"demonstration ({demo.object.name})", demo.object, demo.hand)]
    for hand in hands:
        rec = Synthesizer(hand, category, SynthConfig()).synthesize_one(0)
        model = reg.hand_model(hand)
        r = rec["refined"]
        q = torch.tensor([[r["q"][n] for n in model.actuated_joint_names]], dtype=torch.float64)
        W = pose_to_wrist(r["wrist"]["position"], r["wrist"]["quaternion_wxyz"])
        obj = cat.instance(rec["instance"]).scaled(rec["scale"])
        items.append((f"{hand} (refined)", obj, PosedHand.from_model(model, q, W)))
        print(f"{hand} {category}: loss {rec['losses']['total']:.1f}", flush=True)
    out = OUT / f"{category}_vs_demo.png"
    render_grasp_grid(items, out, f"{category}: the demonstration and the synthesised grasps on the same instance")
    print(f"wrote {out}", flush=True)
    return out


def _steps_to(curve: list[float], level: float) -> int:
    """First step at which the (best-so-far) loss curve is at or below ``level``."""
    best = float("inf")
    for k, v in enumerate(curve):
        best = min(best, v)
        if best <= level:
            return k
    return len(curve)


ABLATION_CATEGORIES = ["mug", "spray_bottle", "knife", "pen", "key", "scissors", "hammer", "camera", "flashlight",
                       "phone"]


def _convergence_steps(curves: dict[str, list[float]]) -> tuple[dict[str, int], dict[str, int]]:
    """Each init's convergence step, two ways: ``shared``, the first step its best-so-far loss reaches
    a level every init reaches (the worst final loss plus 1 % of the loss range), so a better start
    counts; ``own``, the first step it comes within 1 % of its own decrease of its own final loss (the
    paper's "converges" read off each curve)."""
    finals = {k: min(c) for k, c in curves.items()}
    lo, hi = min(finals.values()), max(c[0] for c in curves.values())
    level = max(finals.values()) + 0.01 * (hi - lo)
    shared = {k: _steps_to(c, level) for k, c in curves.items()}
    own = {k: _steps_to(c, finals[k] + 0.01 * (c[0] - finals[k])) for k, c in curves.items()}
    return shared, own


def _ablation_job(job: tuple[str, str, int, list[int], str, float]) -> list[tuple[str, str, int, int, list[float]]]:
    category, init, seed, instances, hand, jitter = job
    from dataclasses import replace

    from dexfg_framework.optim.losses import category_weights
    from dexfg_framework.registry import get_registry

    torch.set_num_threads(1)
    # as `dexfg synth`: the category's own loss weights and demonstration (for this hand), no refinement
    cat = get_registry().category(category)
    cfg = config_with(SynthConfig(), init=init, refine=False, seed=seed,
                      category_weights=category_weights(cat, "dexfg", hand), demo=cat.demo_for(hand))
    o = cfg.optim
    cfg = replace(cfg, optim=replace(o, jitter_joints=o.jitter_joints * jitter, jitter_angle=o.jitter_angle * jitter,
                                     jitter_position=o.jitter_position * jitter))
    syn = Synthesizer(hand, category, cfg)
    return [(category, init, seed, i, syn.synthesize_one(i)["loss_curve"]) for i in instances]


def _mean_sd(values: list[float]) -> str:
    t = torch.tensor(values, dtype=torch.float64)
    return f"{float(t.mean()):.0f} ± {float(t.std()) if len(values) > 1 else 0.0:.0f}"


def _variant_name(hand: str, jitter: float) -> str:
    return hand if jitter == 1 else f"{hand}, seeds' jitter x{jitter:g}"


def ablation(instances: list[int], seeds: list[int], workers: int, hand: str = "shadow", jitter: float = 1.0) -> None:
    """Convergence steps of every init on every category, over ``instances`` x ``seeds`` runs, for
    ``hand`` with the seeds' jitter scaled by ``jitter``; kept in ablation.json beside the other
    hands' and jitters' (a run replaces only its own variant)."""
    import multiprocessing as mp
    import time

    jobs = [(c, init, s, instances, hand, jitter) for c in ABLATION_CATEGORIES for init in INITS for s in seeds]
    runs: dict[tuple[str, int, int], dict[str, list[float]]] = {}
    t0 = time.perf_counter()
    with mp.get_context("spawn").Pool(workers) as pool:
        for done in pool.imap_unordered(_ablation_job, jobs):
            for category, init, seed, i, curve in done:
                runs.setdefault((category, seed, i), {})[init] = curve
            print(f"{hand} x{jitter:g} {done[0][0]} {done[0][1]} seed {done[0][2]}: done "
                  f"({time.perf_counter() - t0:.0f} s)", flush=True)
    table: dict[str, dict] = {}
    for (category, seed, i), curves in sorted(runs.items()):
        shared, own = _convergence_steps(curves)
        entry = table.setdefault(category, {"runs": []})
        entry["runs"].append({"instance": i, "seed": seed, "shared": shared, "own": own,
                              "start": {k: c[0] for k, c in curves.items()},
                              "final": {k: min(c) for k, c in curves.items()}})
    variants = _load_ablation()
    variants[_variant_name(hand, jitter)] = {
        "hand": hand, "jitter": jitter, "instances": instances, "seeds": seeds, "table": table,
        "date": time.strftime("%Y-%m-%d"), "minutes": round((time.perf_counter() - t0) / 60, 1),
        "settings": "the current defaults with each category's own loss weights for the hand"}
    atomic_write(OUT / "ablation.json", json.dumps({"variants": variants}, indent=1))
    _ablation_readme(variants)


def _load_ablation() -> dict[str, dict]:
    """ablation.json's variants (hand and jitter -> its runs), empty when there is none yet."""
    path = OUT / "ablation.json"
    return json.loads(path.read_text())["variants"] if path.is_file() else {}


def _ratios(table: dict, definition: str) -> dict[str, list[float]]:
    """Per init other than the mapping: each category's mean steps over the mapping's (floor 1 step)."""
    ratios: dict[str, list[float]] = {k: [] for k in INITS[1:]}
    for entry in table.values():
        mean = {k: statistics.fmean(r[definition][k] for r in entry["runs"]) for k in INITS}
        for k in INITS[1:]:
            ratios[k].append(mean[k] / max(mean["mapping"], 1.0))
    return ratios


def _ablation_rows(table: dict, definition: str) -> list[str]:
    """Table rows per category, and a last one: the median ratio over the categories."""
    rows = []
    ratios = _ratios(table, definition)
    for n, (category, entry) in enumerate(table.items()):
        steps = {k: [r[definition][k] for r in entry["runs"]] for k in INITS}
        rows.append(f"| {category} | " + " | ".join(_mean_sd(steps[k]) for k in INITS) + " | "
                    + " | ".join(f"{ratios[k][n]:.1f}x" for k in INITS[1:]) + " |")
    rows.append("| **median over the categories** | | | | | "
                + " | ".join(f"**{statistics.median(v):.1f}x**" for v in ratios.values()) + " |")
    return rows


def _start_rows(table: dict) -> list[str]:
    """Per category: each init's starting and final loss, medians over the runs."""
    rows = []
    for category, entry in table.items():
        cells = [f"{statistics.median(r['start'][k] for r in entry['runs']):.1f} -> "
                 f"{statistics.median(r['final'][k] for r in entry['runs']):.1f}" for k in INITS]
        rows.append(f"| {category} | " + " | ".join(cells) + " |")
    return rows


def _ablation_readme(variants: dict[str, dict]) -> None:
    head = ["| category | mapping | mean pose | direct joint | fingertip | mean / mapping | direct / mapping | "
            "fingertip / mapping |", "|---|---|---|---|---|---|---|---|"]
    summary = ["| hand, seeds' jitter | runs per category and init | mean / mapping (shared; own) | "
               "direct / mapping (shared; own) | fingertip / mapping (shared; own) |", "|---|---|---|---|---|"]
    sections = []
    for name, v in variants.items():
        n = len(v["instances"]) * len(v["seeds"])
        shared, own = _ratios(v["table"], "shared"), _ratios(v["table"], "own")
        summary.append(f"| {name} | {n} | " + " | ".join(
            f"{statistics.median(shared[k]):.1f}x; {statistics.median(own[k]):.1f}x" for k in INITS[1:]) + " |")
        flag = f" --ablation-hand {v['hand']}" + (f" --ablation-jitter {v['jitter']:g}" if v["jitter"] != 1 else "")
        sections += [
            f"### {name}", "",
            f"{v['hand']} on the ten categories, instances {', '.join(map(str, v['instances']))} x seeds "
            f"{', '.join(map(str, v['seeds']))} ({n} runs per category and init), 5 seeds x 200 steps each"
            + (f", the extra seeds' jitter {v['jitter']:g}x the default (0.05 rad joints and angle, 5 mm)"
               if v["jitter"] != 1 else "") + f", no refinement; {v['settings']} ({v['date']}"
            + (f", {v['minutes']} min" if "minutes" in v else "") + f"; `scripts/render_synthesis_docs.py --ablation{flag}`).", "",
            "**Shared level**:", "", *head, *_ablation_rows(v["table"], "shared"), "",
            "**Own convergence**:", "", *head, *_ablation_rows(v["table"], "own"), "",
            "Loss at the start -> at the end (medians over the runs):", "",
            "| category | mapping | mean pose | direct joint | fingertip |", "|---|---|---|---|---|",
            *_start_rows(v["table"]), ""]
    text = ["# Grasp synthesis", "",
            "Pictures: `<hand>.png`, each hand on instance 1 of mug, spray bottle, knife and pen (contact diffused",
            "from the demonstration on instance 0), 5 seeds x 200 steps, refined in MuJoCo "
            "(`scripts/render_synthesis_docs.py --renders`).", "",
            *[f"![]({h}.png)" for h in HANDS], "",
            "## Ablation: initialisation", "",
            "Steps to convergence of the optimisation from the mapping init (the paper's) against the mean "
            "pose, direct joint mapping and fingertip-only retargeting. Two definitions: **shared level**, "
            "the first step at which the best-so-far loss reaches a level every init of the run reaches (the "
            "worst final loss plus 1 % of the loss range), so a better start counts; **own convergence**, the "
            "first step within 1 % of the init's own decrease from its own final loss (how far along its own "
            "curve each init is, whatever level it ends at). Tables: mean ± standard deviation over the runs; "
            "ratios: the other init's mean steps over the mapping's (at least 1 step). The paper reports "
            "3.3-5.6x for the mean pose and 1.7-3.3x for direct joint mapping (its CS, Fig. 9).", "",
            "Median ratio over the ten categories:", "", *summary, "", *sections]
    atomic_write(OUT / "README.md", "\n".join(text) + _against_demo_section())


def _against_demo_section() -> str:
    pictures = sorted(OUT.glob("*_vs_demo.png"))
    if not pictures:
        return ""
    return "\n".join(["", "## Against the demonstration", "",
                      "The demonstration (left) and the refined grasps of three hands on the demonstrated instance",
                      "(`scripts/render_synthesis_docs.py --against-demo CATEGORY`).", "",
                      *[f"![]({p.name})" for p in pictures], ""])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renders", action="store_true")
    ap.add_argument("--ablation", action="store_true")
    ap.add_argument("--against-demo", metavar="CATEGORY")
    ap.add_argument("--instance", type=int, default=1)
    ap.add_argument("--ablation-instances", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--ablation-seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--ablation-hand", default="shadow")
    ap.add_argument("--ablation-jitter", type=float, default=1.0, help="scale of the extra seeds' jitter")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    if args.ablation:
        ablation(args.ablation_instances, args.ablation_seeds, args.workers, args.ablation_hand,
                 args.ablation_jitter)
    if args.renders:
        renders(args.instance)
    if args.against_demo:
        against_demo(args.against_demo)
        readme = OUT / "README.md"
        text = readme.read_text()
        text = text[:text.index("\n## Against the demonstration")] if "## Against the demonstration" in text else text
        atomic_write(readme, text.rstrip("\n") + "\n" + _against_demo_section())


if __name__ == "__main__":
    main()
