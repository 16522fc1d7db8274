"""Automatic category frame: held-out instances in random poses and units brought back into their
category frame by the shape model (``shape/canonicalise.py``). Prints, per category, how many of
the poses come back within 5 degrees (and the unit exactly), the angle and vertex errors, the
fit residual and the seconds per mesh.

    python benchmarks/bench_canonicalise.py [--categories mug pen knife hammer] [--poses 10] [--threads 1]

Pose k: a uniformly random rotation (seed k), a shift of up to 0.2 m, and the file unit cycling
through m, mm, cm, in; the instance is the category's first test instance.
"""
from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import torch
from scipy.spatial.transform import Rotation

from dexfg_framework.registry import get_registry
from dexfg_framework.shape.canonicalise import UNITS, canonicalise, category_size_range, rotation_deg
from dexfg_framework.shape.model import ShapeModel
from dexfg_framework.versions import environment_line


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--categories", nargs="+", default=["mug", "pen", "knife", "hammer"])
    ap.add_argument("--poses", type=int, default=10)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    reg = get_registry(load_entrypoints=False)
    units = list(UNITS.items())
    print(environment_line())
    print("| category | within 5 deg and unit right | median angle (deg) | worst angle (deg) | median max vertex "
          "error (mm) | median residual (mm) | median s per mesh |")
    print("|---|---|---|---|---|---|---|")
    for name in args.categories:
        cat = reg.category(name)
        model = ShapeModel.load(cat.weights_path("shape_model"))
        template, size = cat.instance(0).mesh, category_size_range(cat)
        obj = cat.instance(cat.test_indices[0])
        angles, verts, residuals, seconds, ok = [], [], [], [], 0
        for k in range(args.poses):
            unit_name, unit = units[k % len(units)]
            R = Rotation.random(random_state=k).as_matrix()
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = R / unit, np.random.default_rng(k).uniform(-0.2, 0.2, 3) / unit
            mesh = obj.mesh.copy()
            mesh.apply_transform(T)
            t0 = time.perf_counter()
            found = canonicalise(mesh, model, template, size)
            seconds.append(time.perf_counter() - t0)
            angle = rotation_deg(found.best.rotation, R.T)
            M = found.best.matrix()
            back = mesh.vertices @ M[:3, :3].T + M[:3, 3]
            verts.append(float(np.abs(back - obj.mesh.vertices).max()) * 1000)
            angles.append(angle)
            residuals.append(found.best.residual * 1000)
            ok += angle < 5.0 and found.unit == unit_name
            print(f"  {name} pose {k} ({unit_name}): {angle:.1f} deg, unit {found.unit}, max vertex error "
                  f"{verts[-1]:.1f} mm, residual {residuals[-1]:.2f} mm, {seconds[-1]:.1f} s", flush=True)
        print(f"| {name} | {ok} / {args.poses} | {statistics.median(angles):.1f} | {max(angles):.1f} | "
              f"{statistics.median(verts):.1f} | {statistics.median(residuals):.2f} | {statistics.median(seconds):.1f} |",
              flush=True)


if __name__ == "__main__":
    main()
