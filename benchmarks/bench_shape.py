"""Benchmark: the category shape model. Training step time (and the whole-run time recorded in
each shipped weights file), code inference for an unseen instance, and diffusing one
demonstration's contact maps to one instance.

    python benchmarks/bench_shape.py [--category mug] [--steps 30] [--runs 5]

Runs on CPU or CUDA (``--device``); prints medians.
"""
from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
import torch

from dexfg_framework.contact.demo import load_demo
from dexfg_framework.contact.extract import extract_contact
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.correspond import Correspondence, diffuse_contact
from dexfg_framework.shape.model import ShapeModel
from dexfg_framework.shape.train import shape_losses, train_config_for, training_data


def _median(f, runs: int) -> float:
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--category", default="mug")
    ap.add_argument("--steps", type=int, default=30, help="training steps timed")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--device", default="cpu")
    args = ap.parse_args()
    reg = get_registry(load_entrypoints=False)
    cat = reg.category(args.category)
    cfg = train_config_for(cat)
    print(f"category {cat.name}; torch {torch.__version__}, {torch.get_num_threads()} threads, {args.device}")

    # one training step of the shipped configuration
    objs, scale, pts, sdf = training_data(cat, cfg)
    model = ShapeModel(cfg.model, len(objs), scale).to(args.device)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    X, S = torch.as_tensor(pts, device=args.device), torch.as_tensor(sdf, device=args.device)
    boxes = torch.as_tensor(np.stack([o.mesh.bounds for o in objs]) / scale, dtype=torch.float32,
                            device=args.device)
    gen = torch.Generator().manual_seed(0)

    def step():
        rows = torch.randperm(len(objs), generator=gen)[:cfg.instances_per_step]
        cols = torch.randint(0, X.shape[1], (len(rows), cfg.points_per_instance), generator=gen)
        r, c = rows.to(args.device), cols.to(args.device)
        opt.zero_grad()
        terms = shape_losses(model, X[r[:, None], c], S[r[:, None], c], r, cfg, gen, boxes)
        terms["total"].backward()
        opt.step()
        if args.device != "cpu":
            torch.cuda.synchronize()

    step()
    t_step = _median(step, args.steps)
    print(f"  training step ({cfg.instances_per_step} shapes x {cfg.points_per_instance} samples): "
          f"median {t_step * 1e3:.0f} ms over {args.steps}; {cfg.steps} steps ~ {t_step * cfg.steps / 60:.1f} min")

    for c in reg.categories().values():
        p = c.weights_path("shape_model")
        if p and p.is_file():
            info = ShapeModel.load(p).info
            print(f"  shipped {c.name:<13} {info.get('steps')} steps in {info.get('train_seconds')} s "
                  f"(threads {info.get('threads')}), final SDF L1 {info.get('final_sdf_l1')}")

    path = cat.weights_path("shape_model")
    if not path or not path.is_file() or not cat.demo_paths():
        print("  (no shipped shape model or demonstration: correspondence timings skipped)")
        return
    shipped = ShapeModel.load(path)
    demo = load_demo(cat.demo_paths()[0], reg, category=cat)
    maps = extract_contact(demo.object, demo.hand)
    dst = cat.instance(cat.test_indices[0])

    def infer():
        Correspondence(shipped).code(dst)

    t_infer = _median(infer, max(1, args.runs // 2))
    print(f"  code inference for unseen {dst.name} (400 steps): median {t_infer:.2f} s")
    corr = Correspondence(shipped)
    corr.code(dst)
    train_dst = cat.instance(cat.train_indices[1])
    t_diffuse = _median(lambda: diffuse_contact(maps, demo.object, train_dst, corr), args.runs)
    print(f"  diffuse one demo ({len(maps.object_points)} points) to {train_dst.name}: "
          f"median {t_diffuse * 1e3:.0f} ms over {args.runs}")


if __name__ == "__main__":
    main()
