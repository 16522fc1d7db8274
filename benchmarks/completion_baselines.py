"""The paper's shape-completion table with its baselines: the 3-D CNN voxel completers after Varley
et al. 2017 (32^3) and Lundell et al. 2019 (40^3, MC dropout), trained here on 5 partial views of
every training instance of the ten categories, beside our completion (docs/dexfg_net/completion.md,
from `benchmarks/completion_table.py`) and the paper's figures.

    python benchmarks/completion_baselines.py --work /tmp/voxel_baselines [--steps 1500] [--views 5]
        [--markdown docs/dexfg_net/completion_baselines.md] [--pictures docs/dexfg_net/pictures]

The views and the trained networks are kept in ``--work`` (a later run with the same settings
reuses them). Test clouds are the ones the completion table uses (view 0, seed 0, default sensor
noise, each held-out test instance). Metrics for every method: IoU and NCD of the completed mesh
against the true mesh (`shape.evaluate.completion_metrics`, the metric of our column); for the
voxel methods also the IoU of the predicted grid against the binvox-style truth grid in the same
grid (the papers' own measure), and the "grid ceiling": the truth grid itself, meshed, under the
common metric (the best a completer at that resolution can score).
"""
from __future__ import annotations

import argparse
import json
import re
import statistics
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.atomic import atomic_path, atomic_write
from dexfg_framework.objects.scan import scan_view
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.evaluate import completion_metrics
from dexfg_framework.shape.render import render_completion
from dexfg_framework.shape.voxel_baselines import (BASELINES, VoxelViews, complete_voxels, load_voxel_net,
                                                   save_voxel_net, train_voxel_net, training_views, voxel_mesh,
                                                   voxelise_mesh)
from dexfg_framework.versions import environment_line

ROOT = Path(__file__).resolve().parents[1]
CATEGORIES = ["spray_bottle", "mug", "knife", "pen", "key", "camera", "phone", "flashlight", "hammer", "scissors"]
#: the paper's shape-completion table (its test objects): (IoU, NCD) of Varley-17, Lundell-19, ours
PAPER = {"spray_bottle": ((0.502, 0.050), (0.528, 0.043), (0.798, 0.028)),
         "mug": ((0.523, 0.047), (0.548, 0.039), (0.735, 0.027)),
         "knife": ((0.513, 0.037), (0.544, 0.033), (0.719, 0.013)),
         "pen": ((0.498, 0.044), (0.514, 0.041), (0.614, 0.026)),
         "camera": ((0.559, 0.056), (0.598, 0.048), (0.780, 0.037)),
         "phone": ((0.573, 0.046), (0.602, 0.035), (0.784, 0.026)),
         "flashlight": ((0.502, 0.048), (0.562, 0.038), (0.728, 0.029)),
         "hammer": ((0.482, 0.054), (0.503, 0.045), (0.587, 0.030)),
         "scissors": ((0.449, 0.049), (0.480, 0.040), (0.606, 0.027)),
         "average": ((0.476, 0.049), (0.535, 0.041), (0.688, 0.027))}


def views_for(args, reg) -> dict[str, VoxelViews]:
    """The training views (cached in --work as packed bits)."""
    path = args.work / f"views_{args.views}_seed{args.view_seed}.npz"
    configs = list(BASELINES.values())
    if path.is_file():
        z = np.load(path)
        out = {}
        for c in configs:
            shape = (-1,) + (c.resolution,) * 3
            out[c.name] = VoxelViews(c.resolution, np.unpackbits(z[f"{c.name}_x"]).astype(bool).reshape(shape),
                                     np.unpackbits(z[f"{c.name}_y"]).astype(bool).reshape(shape),
                                     json.loads(str(z["sources"])))
        return out
    t0 = time.perf_counter()
    cats = [reg.category(n) for n in CATEGORIES]
    data = training_views(cats, configs, args.views, args.view_seed, progress=lambda n: print(f"views: {n}", flush=True))
    arrays = {}
    for name, v in data.items():
        arrays[f"{name}_x"] = np.packbits(v.inputs)
        arrays[f"{name}_y"] = np.packbits(v.targets)
    sources = next(iter(data.values())).sources
    with atomic_path(path, ".npz") as tmp:
        np.savez(tmp, sources=json.dumps(sources), **arrays)
    print(f"views: {len(sources)} in {time.perf_counter() - t0:.0f} s", flush=True)
    return data


def trained(args, name: str, views: VoxelViews):
    path = args.work / f"{name}.safetensors"
    want = {"steps": args.steps, "seed": args.seed, "views": len(views.inputs)}
    if path.is_file():
        net = load_voxel_net(path)
        if all(net.info.get(k) == v for k, v in want.items()) and net.net.cfg == BASELINES[name]:
            return net
    cfg = BASELINES[name]
    print(f"training {name} ({cfg.resolution}^3) on {len(views.inputs)} views, {args.steps} steps", flush=True)
    net = train_voxel_net(cfg, views, steps=args.steps, seed=args.seed,
                          progress=lambda s, loss: print(f"  {name} step {s}: loss {loss:.4f}", flush=True)
                          if s % 250 == 0 else None)
    save_voxel_net(path, net, {"command": "python benchmarks/completion_baselines.py " + " ".join(args.argv),
                               "training_views": f"{args.views} views (seed {args.view_seed}) of every training "
                                                 f"instance of {', '.join(CATEGORIES)}"})
    print(f"  {name}: {net.info['seconds']:.0f} s", flush=True)
    return net


def ours_from_table(path: Path) -> dict[str, tuple[float, float]]:
    """Our completion's IoU / NCD per category from benchmarks/completion_table.py's Markdown."""
    out = {}
    if path.is_file():
        for line in path.read_text().splitlines():
            m = re.match(r"\|\s*(\*\*all\*\*|[a-z_]+)\s*\|\s*\d+\s*\|\s*\**([\d.]+)\**\s*\|\s*\**([\d.]+)\**\s*\|", line)
            if m:
                out["average" if m.group(1) == "**all**" else m.group(1)] = (float(m.group(2)), float(m.group(3)))
    return out


def evaluate(args, reg, nets) -> dict:
    rows: dict = {name: {} for name in nets}
    seconds: dict[str, list[float]] = {name: [] for name in nets}
    for cat_name in CATEGORIES:
        cat = reg.category(cat_name)
        for k, index in enumerate(cat.test_indices):
            obj = cat.instance(index)
            scan = scan_view(obj.mesh, 0, 0)
            points = scan.in_camera_frame()
            truth = obj.mesh.copy()
            truth.apply_transform(np.linalg.inv(scan.camera_pose))
            for name, net in nets.items():
                done = complete_voxels(net.net, points, seed=0)
                seconds[name].append(done.seconds)
                truth_grid = voxelise_mesh(truth, done.frame)
                pred_grid = done.probability > 0.5
                union = int((truth_grid | pred_grid).sum())
                grid_iou = int((truth_grid & pred_grid).sum()) / union if union else 0.0
                ceiling = completion_metrics(voxel_mesh(truth_grid.astype(np.float32), done.frame), truth)
                if done.mesh is None:
                    m = {"iou": 0.0, "ncd": float("nan")}
                else:
                    m = completion_metrics(done.mesh, truth)
                rows[name].setdefault(cat_name, []).append(
                    {"instance": obj.name, "iou": m["iou"], "ncd": m["ncd"], "grid_iou": grid_iou,
                     "ceiling_iou": ceiling["iou"], "ceiling_ncd": ceiling["ncd"], "empty": done.mesh is None})
                print(f"{name} {obj.name}: IoU {m['iou']:.3f} NCD {m['ncd']:.4f} grid IoU {grid_iou:.3f} "
                      f"(ceiling {ceiling['iou']:.3f}) {done.seconds:.2f} s", flush=True)
                if k == 0 and args.pictures and cat_name in ("mug", "spray_bottle", "hammer") and done.mesh is not None:
                    render_completion(points, done.mesh, truth, args.pictures / f"{name}_{cat_name}.png",
                                      title=f"{name} {obj.name}: IoU {m['iou']:.2f}, NCD {m['ncd']:.3f}", size=3.0)
    return {"rows": rows, "seconds": seconds}


def mean(values) -> float:
    v = [x for x in values if x == x]
    return float(np.mean(v)) if v else float("nan")


def table(result: dict, ours: dict) -> str:
    rows = result["rows"]
    names = list(rows)
    head = ("| category | " + " | ".join(f"{n} IoU | {n} NCD" for n in names) + " | ours IoU | ours NCD | "
            + " | ".join(f"{n} grid IoU | {n} grid ceiling IoU" for n in names)
            + " | paper Varley-17 | paper Lundell-19 | paper ours |")
    lines = [head, "|---" * (head.count("|") - 1) + "|"]
    for cat in CATEGORIES + ["average"]:
        cells = []
        for n in names:
            got = [r for c, rs in rows[n].items() for r in rs] if cat == "average" else rows[n][cat]
            cells += [f"{mean(r['iou'] for r in got):.3f}", f"{mean(r['ncd'] for r in got):.4f}"]
        o = ours.get(cat)
        cells += [f"{o[0]:.3f}", f"{o[1]:.4f}"] if o else ["-", "-"]
        for n in names:
            got = [r for c, rs in rows[n].items() for r in rs] if cat == "average" else rows[n][cat]
            cells += [f"{mean(r['grid_iou'] for r in got):.3f}", f"{mean(r['ceiling_iou'] for r in got):.3f}"]
        p = PAPER.get(cat)
        cells += [f"{a:.3f} / {b:.3f}" for a, b in p] if p else ["-"] * 3
        label = "**all (40)**" if cat == "average" else cat
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> None:
    import sys

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, required=True)
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--views", type=int, default=5)
    ap.add_argument("--view-seed", type=int, default=1)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--markdown", type=Path, default=None)
    ap.add_argument("--pictures", type=Path, default=None)
    args = ap.parse_args()
    args.argv = sys.argv[1:]
    if args.threads:
        torch.set_num_threads(args.threads)
    args.work.mkdir(parents=True, exist_ok=True)
    if args.pictures:
        args.pictures.mkdir(parents=True, exist_ok=True)
    reg = get_registry(load_entrypoints=False)
    views = views_for(args, reg)
    nets = {name: trained(args, name, views[name]) for name in BASELINES}
    t0 = time.perf_counter()
    result = evaluate(args, reg, nets)
    ours = ours_from_table(ROOT / "docs" / "dexfg_net" / "completion.md")
    text = table(result, ours)
    trainings = "; ".join(f"{n}: {asdict(net.net.cfg)['resolution']}^3, "
                          f"{sum(p.numel() for p in net.net.parameters()) / 1e6:.1f} M parameters, "
                          f"{net.info['steps']} steps of {net.info['batch']} in {net.info['seconds']:.0f} s"
                          for n, net in nets.items())
    times = "; ".join(f"{n} median {statistics.median(s):.2f} s per completion" for n, s in result["seconds"].items())
    empty = {n: sum(r["empty"] for rs in rows.values() for r in rs) for n, rows in result["rows"].items()}
    foot = (f"\n\n{len(next(iter(views.values())).inputs)} training views ({args.views} per training instance, view "
            f"seed {args.view_seed}). {trainings}. {times} (evaluation {time.perf_counter() - t0:.0f} s). Empty "
            f"completions (IoU 0, NCD left out): {empty}. {environment_line()}.\n")
    print(text + foot)
    (args.work / "result.json").write_text(json.dumps(result, indent=1))
    if args.markdown:
        atomic_write(args.markdown, text + foot)


if __name__ == "__main__":
    main()
