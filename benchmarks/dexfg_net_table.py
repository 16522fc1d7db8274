"""The paper's Table VI for DexFG-Net: success rate per category in MuJoCo (the project's SR
protocol) of grasps planned from single-view partial clouds of the held-out test instances.

For every category and test instance: one `dexfg scan` cloud (view 0, seed 0, default sensor
noise), one shape completion (shared by the hands), then for each hand `--grasps` grasps sampled,
refined and ranked by the installed networks, written as a dataset (OUT/HAND/CATEGORY/INSTANCE)
and evaluated by `dexfg eval`'s code on the ground-truth instance. Prints a markdown table beside
the paper's rows and the optimisation-based synthesis of the same instances (docs/evaluation).

    python benchmarks/dexfg_net_table.py --out /tmp/dexfg_net_table [--hands allegro schunk_svh]
        [--instances 4] [--grasps 5] [--categories ...] [--workers 2] [--markdown docs/dexfg_net/table6.md]
"""
from __future__ import annotations

import argparse
import csv
import json
import statistics
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.evaluate.metrics import EvalConfig
from dexfg_framework.evaluate.report import evaluate_datasets, summarise
from dexfg_framework.nets.plan import NetPlanner, complete_cloud, plan_cloud, plan_instance
from dexfg_framework.objects.cloud import read_cloud, write_cloud
from dexfg_framework.objects.scan import SensorNoise, ViewSphere, scan_view
from dexfg_framework.registry import get_registry
from dexfg_framework.synth.dataset import WriterLock
from dexfg_framework.versions import environment_line

ROOT = Path(__file__).resolve().parents[1]
CATEGORIES = ["spray_bottle", "mug", "knife", "pen", "key", "camera", "phone", "flashlight", "hammer", "scissors"]
#: the paper's Table VI (DexFG-Net, Allegro; and its Schunk hand row), in CATEGORIES order
PAPER = {"allegro": [0.80, 0.60, 0.60, 0.65, 0.75, 0.75, 0.80, 0.85, 0.75, 0.55],
         "schunk_svh": [0.85, 0.70, 0.60, 0.75, 0.75, 0.70, 0.80, 0.85, 0.75, 0.70]}


def scan_cloud(cat, index: int, folder: Path) -> Path:
    obj = cat.instance(index)
    path = folder / f"{obj.name}.ply"
    if not path.is_file():
        scan = scan_view(obj.mesh, 0, 0)
        write_cloud(path, scan.points, {"frame": scan.frame, "camera_pose": scan.camera_pose.tolist(),
                                        "category": cat.name, "instance": obj.name, "instance_index": index,
                                        "view": 0, "seed": 0, "noise": asdict(SensorNoise()),
                                        "view_sphere": asdict(ViewSphere())})
    return path


def optimisation_rows() -> dict[str, dict[str, float]]:
    """SR per category of the optimisation-based synthesis on the test instances (docs/evaluation)."""
    out: dict[str, dict[str, float]] = {}
    path = ROOT / "docs" / "evaluation" / "report.csv"
    if path.is_file():
        for row in csv.DictReader(path.open()):
            if row["method"] in ("dexfg/allegro", "dexfg/schunk_svh"):
                out.setdefault(row["method"].split("/")[1], {})[row["category"]] = float(row["success_rate"])
    return out


def completed(cloud, cat, config, folder: Path):
    """The cloud's completion, kept in ``folder`` (npz: mesh, code, pose, scale, seconds) so later
    runs (another hand) reuse it."""
    import trimesh

    from dexfg_framework.objects.cloud import camera_frame_points
    from dexfg_framework.shape.complete import Completion

    path = folder / f"{cloud.path.stem}.npz"
    if path.is_file():
        z = np.load(path)
        c = Completion(trimesh.Trimesh(z["vertices"], z["faces"], process=False), torch.as_tensor(z["code"]),
                       z["pose"], float(z["scale"]), [], dict(zip(["icp", "optimisation", "mesh", "total"],
                                                                  z["seconds"].tolist())))
        return c, camera_frame_points(cloud)[1]
    c, to_cloud = complete_cloud(cloud, cat, config)
    np.savez(path, vertices=c.mesh.vertices, faces=c.mesh.faces, code=c.code.numpy(), pose=c.pose, scale=c.scale,
             seconds=np.array([c.seconds[k] for k in ("icp", "optimisation", "mesh", "total")]))
    return c, to_cloud


def plan_all(args, reg) -> tuple[list[Path], dict]:
    folders, stats = [], {"completion": [], "sampling": [], "iou": []}
    (args.out / "completions").mkdir(parents=True, exist_ok=True)
    for name in args.categories:
        cat = reg.category(name)
        planners = {h: NetPlanner(h, name, reg) for h in args.hands}
        for index in cat.test_indices[:args.instances]:
            cloud = read_cloud(scan_cloud(cat, index, args.out / "clouds"))
            base = {"planner": "dexfg-net", "grasps": args.grasps, "seed": 0, "candidates": None,
                    "refine_steps": None, "iterations": None, "sim_refine": True, "refine": True}
            done = completed(cloud, cat, base, args.out / "completions")
            stats["completion"].append(done[0].seconds["total"])
            for hand, planner in planners.items():
                for variant, steps in (("", None), ("-sampler-only", 0)):
                    config = dict(base, refine_steps=steps)
                    out = args.out / f"{hand}{variant}" / name / cat.instance_name(index)
                    folders.append(out)
                    if (out / "manifest.json").is_file():
                        continue
                    out.parent.mkdir(parents=True, exist_ok=True)
                    summary = plan_cloud(planner, cloud, out, WriterLock(out).acquire(), config, completed=done)
                    stats["sampling"].append(summary["sampling_seconds"])
                    stats["iou"].append(summary["iou"])
                    print(f"{hand}{variant} {cat.instance_name(index)}: IoU {summary['iou']:.3f}, sampling "
                          f"{summary['sampling_seconds']:.3f} s, best score {summary['grasps'][0]['score']:.3f}",
                          flush=True)
        if args.full_meshes:  # the paper's setting for its Table VI: complete meshes
            for index in cat.test_indices[:args.full_mesh_instances or args.instances]:
                for hand, planner in planners.items():
                    out = args.out / f"{hand}-mesh" / name / cat.instance_name(index)
                    folders.append(out)
                    if not (out / "manifest.json").is_file():
                        plan_instance(planner, index, out, {"planner": "dexfg-net", "grasps": args.grasps, "seed": 0,
                                                            "sim_refine": True, "refine": True, "object": "mesh"})
    return folders, stats


def table(summary: dict, hands: list[str], categories: list[str]) -> str:
    opt = optimisation_rows()
    cols = categories
    lines = ["| method | " + " | ".join(cols) + " | average |", "|---" * (len(cols) + 2) + "|"]
    for hand in hands:
        for label, method in (("sampler + RefineNet, partial clouds", f"dexfg-net/{hand}"),
                              ("sampler only, partial clouds", f"dexfg-net/{hand} (no RefineNet)"),
                              ("sampler + RefineNet, full meshes", f"dexfg-net/{hand} (full mesh)")):
            m = summary["methods"].get(method, {})
            vals = [m.get("categories", {}).get(c, {}).get("success_rate") for c in cols]
            got = [v for v in vals if v is not None]
            if not m:
                continue
            lines.append(f"| DexFG-Net {hand}, {label} (ours, {m.get('n_grasps', '?')} grasps) | "
                         + " | ".join("-" if v is None else f"{v:.2f}" for v in vals)
                         + (f" | {sum(got) / len(got):.3f} |" if got else " | - |"))
        if hand in opt:
            o = [opt[hand].get(c) for c in cols]
            og = [v for v in o if v is not None]
            lines.append(f"| optimisation {hand} (ours, full meshes, 4 instances) | "
                         + " | ".join("-" if v is None else f"{v:.2f}" for v in o) + f" | {sum(og) / len(og):.3f} |")
        if hand in PAPER:
            p = [PAPER[hand][CATEGORIES.index(c)] for c in cols]
            lines.append(f"| paper DexFG-Net {hand} | " + " | ".join(f"{v:.2f}" for v in p)
                         + f" | {sum(p) / len(p):.3f} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--hands", nargs="+", default=["allegro", "schunk_svh"])
    ap.add_argument("--categories", nargs="+", default=CATEGORIES)
    ap.add_argument("--instances", type=int, default=4, help="test instances per category (at most 4)")
    ap.add_argument("--grasps", type=int, default=5)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--markdown", type=Path, default=None)
    ap.add_argument("--full-meshes", action="store_true", help="also plan on the test instances' own meshes")
    ap.add_argument("--full-mesh-instances", type=int, default=None,
                    help="test instances per category for the full-mesh rows (default: --instances)")
    ap.add_argument("--complete-only", action="store_true", help="only scan and complete the clouds (kept for later runs)")
    args = ap.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    (args.out / "clouds").mkdir(parents=True, exist_ok=True)
    reg = get_registry(load_entrypoints=False)
    if args.complete_only:
        (args.out / "completions").mkdir(parents=True, exist_ok=True)
        for name in args.categories:
            cat = reg.category(name)
            for index in cat.test_indices[:args.instances]:
                cloud = read_cloud(scan_cloud(cat, index, args.out / "clouds"))
                c, _ = completed(cloud, cat, {"seed": 0, "iterations": None}, args.out / "completions")
                print(f"{cloud.path.stem}: completed in {c.seconds['total']:.1f} s", flush=True)
        return
    t0 = time.perf_counter()
    folders, stats = plan_all(args, reg)
    t_plan = time.perf_counter() - t0
    results = evaluate_datasets(folders, EvalConfig(), args.workers)
    summary = summarise(results)
    text = table(summary, args.hands, args.categories)
    def med(values, digits):
        return f"{statistics.median(values):.{digits}f}" if values else "-"

    head = (f"{environment_line()}\n\nDexFG-Net: {len(folders)} datasets, {len(results)} grasps; completion median "
            f"{med(stats['completion'], 1)} s over {len(stats['completion'])} clouds; sampling + RefineNet median "
            f"{med(stats['sampling'], 3)} s per {args.grasps} grasps (x{4} candidates) over "
            f"{len(stats['sampling'])} plans made in this run; planning {t_plan:.0f} s, evaluation "
            f"{time.perf_counter() - t0 - t_plan:.0f} s\n")
    per = {m: {k: v for k, v in e.items() if k != "categories"} for m, e in summary["methods"].items()}
    print(head)
    print(text)
    print(json.dumps(per, indent=1))
    if args.markdown:
        args.markdown.write_text(head + "\n" + text + "\n")
        (args.out / "summary.json").write_text(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
