"""Benchmark: HandModel forward kinematics, surface points, anchors and collision distances,
forward and backward, for a hand and (``--mesh-copy``) the same hand built from meshes.

    python benchmarks/bench_hand_model.py [--hand shadow | --folder HAND_FOLDER] [--mesh-copy]
        [--batch 1024] [--points 2048] [--runs 10] [--device cpu]

Prints the median (and min/max) wall time of each stage over ``--runs`` runs after one warm-up,
and the peak memory of the process. The collision stage is what the grasp optimisation adds per
step on top of kinematics: the hand's signed distance at ``--points`` object points and the
self-penetration term, forward and backward. ``--mesh-copy`` writes the hand's copy with every
collision primitive as an OBJ mesh (:mod:`dexfg_framework.hands.mesh_copy`) and times it beside
the original, with the ratio: what mesh collision geometry costs against primitives.
"""
from __future__ import annotations

import argparse
import resource
import statistics
import tempfile
import time

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch

from dexfg_framework.hands.model import HandModel
from dexfg_framework.registry import get_registry
from dexfg_framework.versions import environment_line


def _time(fn, runs: int, device: str) -> list[float]:
    out = []
    for _ in range(runs):
        if device.startswith("cuda"):
            torch.cuda.synchronize()
        t = time.perf_counter()
        fn()
        if device.startswith("cuda"):
            torch.cuda.synchronize()
        out.append(time.perf_counter() - t)
    return out


def stage_functions(model: HandModel, batch: int, points: int, device: str) -> dict:
    """name -> a function running that stage once on a fixed random batch of poses."""
    dev = torch.device(device)
    lo, hi = (torch.as_tensor(x, dtype=torch.float32, device=dev) for x in (model.lower, model.upper))
    g = torch.Generator(device="cpu").manual_seed(0)
    q = (lo + (hi - lo) * torch.rand(batch, model.doa, generator=g).to(dev))
    wrist = torch.zeros(batch, 7, device=dev)
    wrist[:, 3] = 1.0
    # object points where a grasped object would be: around the palm, a few centimetres out
    X = (torch.randn(batch, points, 3, generator=g) * 0.04 + torch.tensor([0.0, 0.05, 0.04])).to(dev)

    def forward():
        T = model.forward_kinematics(q, wrist)
        pts, nrm = model.surface_points(T)
        return pts, nrm, model.anchors(T)

    def forward_backward():
        qq = q.detach().requires_grad_()
        T = model.forward_kinematics(qq, wrist)
        pts, nrm = model.surface_points(T)
        loss = pts.square().sum() + nrm.sum() + model.anchors(T).square().sum()
        loss.backward()

    def collision():
        qq = q.detach().requires_grad_()
        T = model.forward_kinematics(qq, wrist)
        loss = torch.relu(0.01 - model.signed_distance(T, X)).sum() + model.self_penetration(T).sum()
        loss.backward()

    return {"fk": lambda: model.forward_kinematics(q, wrist), "fk+surface+anchors forward": forward,
            "fk+surface+anchors forward+backward": forward_backward,
            f"fk+collision ({points} points, self) fwd+bwd": collision}


def bench(model: HandModel, args) -> dict[str, float]:
    fns = stage_functions(model, args.batch, args.points, args.device)
    for fn in fns.values():
        fn()  # warm-up (chain copies, caches)
    kinds: dict[str, int] = {}
    for s in model.shapes:
        kinds[s.kind] = kinds.get(s.kind, 0) + 1
    print(f"hand {model.name}: {model.doa} actuated joints, {len(model.link_names)} links, "
          f"{len(model.surface.points)} surface points, {len(model.anchor_names)} anchors, collision shapes "
          + ", ".join(f"{n} {k}" for k, n in sorted(kinds.items())))
    medians = {}
    for name, fn in fns.items():
        ts = _time(fn, args.runs, args.device)
        medians[name] = statistics.median(ts)
        print(f"  {name:<42} median {medians[name] * 1e3:8.1f} ms  (min {min(ts) * 1e3:.1f}, max {max(ts) * 1e3:.1f})")
    return medians


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--folder", help="a hand folder to load instead of --hand")
    ap.add_argument("--mesh-copy", action="store_true", help="also time the hand with every primitive as a mesh")
    ap.add_argument("--batch", type=int, default=1024)
    ap.add_argument("--points", type=int, default=2048)
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0: leave as is)")
    args = ap.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    model = HandModel.from_folder(args.folder) if args.folder else get_registry().hand_model(args.hand)
    print(f"batch {args.batch}; device {args.device}; {args.runs} runs each; {environment_line()}")
    base = bench(model, args)
    if args.mesh_copy:
        from dexfg_framework.hands.mesh_copy import write_mesh_collision_copy  # lazy: only for this row

        with tempfile.TemporaryDirectory() as tmp:
            t = time.perf_counter()
            meshes = HandModel.from_folder(write_mesh_collision_copy(model, f"{tmp}/{model.name}_meshes"))
            print(f"(mesh copy written and loaded in {time.perf_counter() - t:.1f} s, grids cached by mesh content)")
            copy = bench(meshes, args)
        for name in base:
            print(f"  mesh / primitive {name:<33} {copy[name] / base[name]:.2f}x")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"  peak resident memory {peak:.0f} MiB"
          + (f"; peak CUDA memory {torch.cuda.max_memory_allocated() / 2**20:.0f} MiB"
             if args.device.startswith("cuda") else ""))


if __name__ == "__main__":
    main()
