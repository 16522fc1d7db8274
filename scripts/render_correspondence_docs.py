"""Correspondence figures and tables for docs/correspondence/ (needs the shipped shape models).

    .venv/bin/python scripts/render_correspondence_docs.py [--pck] [--pictures]

--pck: `evaluate_keypoints` (the same as `dexfg correspond eval`) for every built-in category,
written to docs/correspondence/pck/<name>.json and the table in docs/correspondence/README.md.
--pictures: each listed demonstration diffused to three held-out instances, and to real scans
from ../shared/reference/objects/ placed in the category frame (skipped when absent).
"""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from dexfg_framework.contact.demo import load_demo
from dexfg_framework.contact.extract import extract_contact
from dexfg_framework.contact.render import render_knuckle_maps
from dexfg_framework.objects.mesh import object_from_file
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.correspond import Correspondence, diffuse_contact
from dexfg_framework.shape.evaluate import evaluate_keypoints
from dexfg_framework.shape.model import ShapeModel

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "correspondence"
SCANS = ROOT.parent / "shared" / "reference" / "objects"
PICTURE_CATEGORIES = ["mug", "spray_bottle", "knife", "pen", "scissors"]
#: real scans placed into a category frame: (category, file, xyz, rpy)
REAL = [("mug", "mug/ocrtoc_mug.ply", (0.0118, 0.0, 0.0407), (0.0, 0.0, math.pi)),  # body axis onto z, base at 0
        ("pen", "pen/ocrtoc_black_marker.ply", (0.0, 0.0, 0.0), (0.0, 0.0, math.pi))]


def pck(reg) -> None:
    rows, results = [], {}
    for name, cat in sorted(reg.categories().items()):
        if cat.weights_path("shape_model") is None:
            continue
        cached = OUT / "pck" / f"{name}.json"  # written by `dexfg correspond eval --json` (reused if newer)
        res = json.loads(cached.read_text()) if cached.is_file() else {}
        if "registration_baseline" not in res or cached.stat().st_mtime < cat.weights_path("shape_model").stat().st_mtime:
            res = evaluate_keypoints(cat, Correspondence.for_category(cat))
            cached.parent.mkdir(parents=True, exist_ok=True)
            cached.write_text(json.dumps(res, indent=1))
        results[name] = res
        b, r = res["baseline"], res["registration_baseline"]
        prior = ShapeModel.load(cat.weights_path("shape_model")).info.get("train_config", {}).get("warp_prior", "box")
        rows.append(f"| {name} | {res['n_keypoints']} | {prior} | {res['pck_0.01']:.3f} | {res['pck_0.02']:.3f} | "
                    f"{b['pck_0.01']:.3f} | {b['pck_0.02']:.3f} | {r['pck_0.01']:.3f} | {r['pck_0.02']:.3f} |")
        print(rows[-1], flush=True)
    n = [r for r in results.values()]
    mean = lambda key, part=None: sum((r[part] if part else r)[key] for r in n) / max(len(n), 1)  # noqa: E731
    rows.append(f"| **mean** | | | **{mean('pck_0.01'):.3f}** | **{mean('pck_0.02'):.3f}** | "
                f"{mean('pck_0.01', 'baseline'):.3f} | {mean('pck_0.02', 'baseline'):.3f} | "
                f"{mean('pck_0.01', 'registration_baseline'):.3f} | {mean('pck_0.02', 'registration_baseline'):.3f} |")
    text = ["# Dense correspondence: keypoint transfer (PCK)", "",
            "Keypoints of each category's template instance carried to its four held-out test instances",
            "(codes inferred from the test meshes with the network fixed), `dexfg correspond eval` on the",
            "shipped shape models. PCK@t: fraction of keypoints within t x the test instance's bounding-box",
            "diagonal. Baselines on the same keypoints: *box*, lay the template's bounding box onto the test",
            "instance's and take the nearest surface point; *registration alone*, the label-free non-rigid",
            "registration of the test instance onto the template instance (`shape/register.py`) without the",
            "shape model. *prior*: the warp prior the category's model was trained with (`box`: pulled towards",
            "each instance's box alignment; `registration`: towards that registration). The paper reports",
            "over 0.34 / 0.64 on its four categories.", "",
            "| category | keypoints | prior | PCK@0.01 | PCK@0.02 | box @0.01 | box @0.02 | registration alone @0.01 | @0.02 |",
            "|---|---|---|---|---|---|---|---|---|", *rows, "", "Per-keypoint and per-instance errors: `pck/<category>.json`.", "",
            *_sweep_section()]
    readme = OUT / "README.md"
    old = readme.read_text() if readme.exists() else ""
    keep = old[old.index("## Contact diffusion"):] if "## Contact diffusion" in old else ""
    readme.write_text("\n".join(text) + ("\n" + keep if keep else ""))


def _sweep_section() -> list[str]:
    """The per-category training settings that were tried (docs/correspondence/settings_sweep.json)."""
    path = OUT / "settings_sweep.json"
    if not path.is_file():
        return []
    sweep = json.loads(path.read_text())
    lines = ["## Training settings per category", "",
             "Every category trains on the defaults (box prior, `w_warp` 0.05, 1500 steps) unless its category.yaml",
             "says otherwise (`shape_training`; recorded in the weights file, `dexfg categories show NAME`). "
             + sweep["about"], "",
             "| category | settings | held-out PCK@0.01 | @0.02 | training-instance PCK@0.01 | @0.02 | shipped |",
             "|---|---|---|---|---|---|---|"]
    for name, runs in sweep.items():
        if name in ("about", "notes"):
            continue
        for r in runs:
            lines.append(f"| {name} | {r['settings']} | {r['test'][0]:.3f} | {r['test'][1]:.3f} | {r['train'][0]:.3f} | "
                         f"{r['train'][1]:.3f} | {'yes' if r.get('chosen') else ''} |")
    return lines + ["", sweep.get("notes", ""), ""]


def pictures(reg, categories: list[str] = PICTURE_CATEGORIES) -> None:
    lines = ["## Contact diffusion", "",
             "Each demonstration's knuckle-level contact map (left) carried to other instances through the",
             "template (`diffuse_contact`, as `dexfg contact --category C --instance I`).", ""]
    for name in categories:
        cat = reg.category(name)
        corr = Correspondence.for_category(cat)
        demo = load_demo(cat.demo_paths()[0], reg, category=cat)
        maps = extract_contact(demo.object, demo.hand)
        items = [(f"{demo.object.name} (demonstration)", maps, demo.object)]
        for i in cat.test_indices[:3]:
            obj = cat.instance(i)
            items.append((f"{obj.name} (held out)", diffuse_contact(maps, demo.object, obj, corr), obj))
        png = OUT / f"{name}_diffused.png"
        render_knuckle_maps(items, png, f"{name}: {demo.spec.description}")
        print(f"wrote {png}", flush=True)
    lines += [f"![]({n}_diffused.png)" for n in PICTURE_CATEGORIES]
    for name, rel, xyz, rpy in REAL:
        if not (SCANS / rel).is_file():
            print(f"skipped {rel}: ../shared/reference is absent")
            continue
        cat = reg.category(name)
        corr = Correspondence.for_category(cat)
        demo = load_demo(cat.demo_paths()[0], reg, category=cat)
        maps = extract_contact(demo.object, demo.hand)
        scan = object_from_file(SCANS / rel, name, 1.0, xyz, rpy)
        items = [(f"{demo.object.name} (demonstration)", maps, demo.object),
                 (f"{scan.name} (real scan)", diffuse_contact(maps, demo.object, scan, corr), scan)]
        png = OUT / f"{name}_to_{scan.name}.png"
        render_knuckle_maps(items, png, f"{name} -> real scan {rel}\n(rpy {tuple(round(a, 3) for a in rpy)}, "
                                        f"xyz {xyz})")
        lines.append(f"![]({png.name})")
        print(f"wrote {png}", flush=True)
    readme = OUT / "README.md"
    old = readme.read_text() if readme.exists() else ""
    head = old[:old.index("## Contact diffusion")] if "## Contact diffusion" in old else old
    readme.write_text(head + "\n".join(lines) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pck", action="store_true")
    ap.add_argument("--pictures", action="store_true")
    ap.add_argument("--real-only", action="store_true", help="with --pictures: only the real scans")
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    reg = get_registry(load_entrypoints=False)
    if args.pck:
        pck(reg)
    if args.pictures:
        pictures(reg, [] if args.real_only else PICTURE_CATEGORIES)


if __name__ == "__main__":
    main()
