"""Benchmark: HandModel forward kinematics + world surface points + anchors, forward and backward.

    python benchmarks/bench_hand_model.py [--hand shadow] [--batch 1024] [--runs 10] [--device cpu]

Prints the median (and min/max) wall time of each stage over ``--runs`` runs after one warm-up,
and the peak memory of the process.
"""
from __future__ import annotations

import argparse
import resource
import statistics
import time

import torch

from dexfg_framework.registry import get_registry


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--batch", type=int, default=1024)
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0: leave as is)")
    args = ap.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    model = get_registry().hand_model(args.hand)
    dev = torch.device(args.device)
    lo, hi = (torch.as_tensor(x, dtype=torch.float32, device=dev) for x in (model.lower, model.upper))
    g = torch.Generator(device="cpu").manual_seed(0)
    q = (lo + (hi - lo) * torch.rand(args.batch, model.doa, generator=g).to(dev))
    wrist = torch.zeros(args.batch, 7, device=dev)
    wrist[:, 3] = 1.0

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

    def fk_only():
        model.forward_kinematics(q, wrist)

    forward_backward()  # warm-up (chain copies, caches)
    P = len(model.surface.points)
    print(f"hand {model.name}: {model.doa} actuated joints, {len(model.link_names)} links, {P} surface points, "
          f"{len(model.anchor_names)} anchors; batch {args.batch}; device {args.device}; "
          f"torch {torch.__version__}, {torch.get_num_threads()} threads; {args.runs} runs each")
    for name, fn in (("fk", fk_only), ("fk+surface+anchors forward", forward),
                     ("fk+surface+anchors forward+backward", forward_backward)):
        ts = _time(fn, args.runs, args.device)
        print(f"  {name:<38} median {statistics.median(ts) * 1e3:8.1f} ms  "
              f"(min {min(ts) * 1e3:.1f}, max {max(ts) * 1e3:.1f})")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"  peak resident memory {peak:.0f} MiB"
          + (f"; peak CUDA memory {torch.cuda.max_memory_allocated() / 2**20:.0f} MiB"
             if args.device.startswith("cuda") else ""))


if __name__ == "__main__":
    main()
