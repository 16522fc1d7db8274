"""Benchmark: the category shape model. Training step time (and the whole-run time recorded in
each shipped weights file), the registration warp prior of one instance, code inference for
an unseen instance, and diffusing one demonstration's contact maps to one instance.

    python benchmarks/bench_shape.py [--category mug] [--steps 30] [--runs 5]

Runs on CPU or CUDA (``--device``); prints medians.
"""
from __future__ import annotations

import argparse
import statistics
import time

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.contact.demo import load_demo
from dexfg_framework.contact.extract import extract_contact
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.correspond import Correspondence, diffuse_contact
from dexfg_framework.shape.infer import infer_code_for_mesh
from dexfg_framework.shape.model import ShapeModel
from dexfg_framework.shape.register import register
from dexfg_framework.shape.train import shape_losses, train_config_for, training_data, warp_prior_targets
from dexfg_framework.versions import environment_line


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
    print(f"category {cat.name}; {args.device}; {environment_line()}")

    # one training step of the shipped configuration
    objs, scale, pts, sdf = training_data(cat, cfg)
    model = ShapeModel(cfg.model, len(objs), scale).to(args.device)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    X, S = torch.as_tensor(pts, device=args.device), torch.as_tensor(sdf, device=args.device)
    t = time.perf_counter()
    B = torch.as_tensor(warp_prior_targets(objs, pts, scale, cfg, objs[0]), device=args.device)
    print(f"  warp prior ({cfg.warp_prior}) for {len(objs)} training shapes: {time.perf_counter() - t:.1f} s "
          "(registrations are read from DEXFG_CACHE when made before)")
    gen = torch.Generator().manual_seed(0)

    def step():
        rows = torch.randperm(len(objs), generator=gen)[:cfg.instances_per_step]
        cols = torch.randint(0, X.shape[1], (len(rows), cfg.points_per_instance), generator=gen)
        r, c = rows.to(args.device), cols.to(args.device)
        opt.zero_grad()
        terms = shape_losses(model, X[r[:, None], c], S[r[:, None], c], r, cfg, gen, B[r[:, None], c])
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

    template = cat.instance(0)
    reg_cfg = train_config_for(cat).registration
    t_reg = _median(lambda: register(dst, template, reg_cfg), max(1, args.runs // 2))
    print(f"  registration of {dst.name} onto the template ({reg_cfg.steps} steps, {reg_cfg.n_points} points; "
          f"the warp prior 'registration' needs one per new shape): median {t_reg:.2f} s")
    # not through Correspondence.code, which reads codes inferred before from DEXFG_CACHE
    t_infer = _median(lambda: infer_code_for_mesh(shipped, dst, steps=400, template=template),
                      max(1, args.runs // 2))
    print(f"  code inference for unseen {dst.name} (400 steps, {train_config_for(cat).warp_prior} prior; "
          f"a registration prior read from the cache): median {t_infer:.2f} s")
    corr = Correspondence(shipped, template=template)
    corr.code(dst)
    train_dst = cat.instance(cat.train_indices[1])
    t_diffuse = _median(lambda: diffuse_contact(maps, demo.object, train_dst, corr), args.runs)
    print(f"  diffuse one demo ({len(maps.object_points)} points) to {train_dst.name}: "
          f"median {t_diffuse * 1e3:.0f} ms over {args.runs}")


if __name__ == "__main__":
    main()
