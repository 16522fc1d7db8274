"""The shape-completion table of docs/dexfg_net/README.md: voxel IoU and NCD per category on the
held-out test instances, each completed from one noisy single-view scan (view 0, seed 0), with a
picture of one completion per category.

    python benchmarks/completion_table.py [--categories mug hammer ...] [--iterations 300]
        [--out docs/dexfg_net/completion.md] [--pictures docs/dexfg_net/pictures]

Writes a Markdown table (atomically) and prints it.
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from dexfg_framework.atomic import atomic_write
from dexfg_framework.objects.scan import scan_view
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.complete import CompletionConfig, complete_shape
from dexfg_framework.shape.evaluate import completion_metrics
from dexfg_framework.shape.model import ShapeModel
from dexfg_framework.shape.render import render_completion
from dexfg_framework.versions import environment_line

#: the paper's Table (shape completion on its test objects): mean IoU and NCD of its method
PAPER = {"iou": 0.688, "ncd": 0.027}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--categories", nargs="+", default=None)
    ap.add_argument("--iterations", type=int, default=CompletionConfig.iterations)
    ap.add_argument("--out", default="docs/dexfg_net/completion.md")
    ap.add_argument("--pictures", default="docs/dexfg_net/pictures")
    args = ap.parse_args()
    reg = get_registry(load_entrypoints=False)
    names = args.categories or sorted(reg.categories())
    cfg = CompletionConfig(iterations=args.iterations)
    rows, all_iou, all_ncd, seconds = [], [], [], []
    start = time.time()
    for name in names:
        cat = reg.category(name)
        model = ShapeModel.load(cat.weights_path("shape_model"))
        ious, ncds = [], []
        for k, index in enumerate(cat.test_indices):
            obj = cat.instance(index)
            scan = scan_view(obj.mesh, 0, 0)
            truth = obj.mesh.copy()
            truth.apply_transform(np.linalg.inv(scan.camera_pose))
            result = complete_shape(scan.points, model, cat.instance(0).mesh, cfg)
            m = completion_metrics(result.mesh, truth)
            ious.append(m["iou"])
            ncds.append(m["ncd"])
            seconds.append(result.seconds["total"])
            print(f"{obj.name}: IoU {m['iou']:.3f}, NCD {m['ncd']:.4f}, {result.seconds['total']:.1f} s", flush=True)
            if k == 0:
                Path(args.pictures).mkdir(parents=True, exist_ok=True)
                render_completion(scan.points, result.mesh, truth, Path(args.pictures) / f"{name}.png",
                                  title=f"{obj.name}: IoU {m['iou']:.2f}, NCD {m['ncd']:.3f}", size=3.0)
        rows.append((name, len(ious), float(np.mean(ious)), float(np.mean(ncds))))
        all_iou += ious
        all_ncd += ncds
    lines = ["| category | test instances | IoU | NCD |", "|---|---|---|---|"]
    lines += [f"| {n} | {c} | {i:.3f} | {d:.4f} |" for n, c, i, d in rows]
    lines.append(f"| **all** | {len(all_iou)} | **{np.mean(all_iou):.3f}** | **{np.mean(all_ncd):.4f}** |")
    lines.append(f"| paper (its test objects) | | {PAPER['iou']} | {PAPER['ncd']} |")
    text = "\n".join(lines) + "\n\n" + (
        f"Each test instance completed from one noisy scan (view 0, seed 0, default sensor noise), "
        f"{args.iterations} iterations; IoU on a 40^3 lattice over both meshes, NCD point-to-surface. "
        f"Completion time per object: median {statistics.median(seconds):.1f} s, "
        f"{time.time() - start:.0f} s for the table (one run each). {environment_line()}.\n")
    atomic_write(args.out, text)
    print(text)


if __name__ == "__main__":
    main()
