"""Probe for issue 19.4: where the MuJoCo refinement loses functionality recall, per grasp.

    .venv/bin/python benchmarks/refine_recall_probe.py DATASET [DATASET ...] [--rerefine own|default --stall-deg 10 --tolerance-mm 0]

DATASET: dataset folders of refined DexFG grasps (e.g. ``bench_recall.py --refine --out DIR``'s
DIR/HAND/CATEGORY; nothing in them is changed). For each grasp: recall of the optimised and of the
refined grasp, and of the two mixed (the optimised joints at the refined palm pose: what the palm's
motion alone costs; the refined joints at the optimised palm pose: what the fingers' motion costs);
the largest joint change; the palm's motion; and, at the optimised grasp as placed in MuJoCo, the
deepest hand-object penetration and the hand body it is on (what the refinement has to push out).

``--rerefine own``: the optimised grasps refined again with another closing step, each flexion servo
stopped when the link it moves itself (not any link below it, as ``sim/refine.py``'s closing step)
touches the object or its servo lags its command by ``--stall-deg`` (a finger that wraps, as an
underactuated hand closes), then scored with the SR protocol as ``dexfg eval`` does.
``--rerefine default``: refined again as ``sim/refine.py`` does; with either, ``--tolerance-mm T``
(the refinement's penetration tolerance) and ``--close-deg D`` (its closing step), e.g.
``--rerefine default --tolerance-mm 6`` for the tolerance table of docs/evaluation/README.md;
``--reopen-untouched``: the closing step's untouched fingers sent back (RefineConfig.reopen_untouched).
"""
import argparse
import dataclasses
import time

import dexfg_framework  # noqa: F401  (first: it sets OMP_WAIT_POLICY before torch loads OpenMP)
import mujoco
import numpy as np
import torch

import dexfg_framework.sim.refine as R
from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, recorded_grasp
from dexfg_framework.sim.scene import build_scene
from dexfg_framework.synth.dataset import GraspDataset
from dexfg_framework.synth.pipeline import refined_record
from dexfg_framework.versions import environment_line


def deepest_contact(ev: GraspEvaluator, obj, q: torch.Tensor, W: torch.Tensor) -> tuple[float, str]:
    """MuJoCo's deepest hand-object penetration (m) with the hand placed at (1, Ja) ``q`` and
    (1, 4, 4) ``W``, and the hand body it is on."""
    m, idx = build_scene(ev.model, obj, object_free=False, gravity=False)
    d = mujoco.MjData(m)
    R.reset_hand(m, d, idx, ev.model, q[0].numpy(), W[0].numpy(), q[0].numpy())
    deepest, body = 0.0, "-"
    for c, g in R._object_contacts(d, idx):
        if -c.dist > deepest:
            deepest, body = -float(c.dist), mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(m.geom_bodyid[g]))
    return deepest, body


def own_link_closing(stall_deg: float):
    """A ``close_to_contact`` replacement: each flexion servo stops when its own link touches the
    object or it lags its command by ``stall_deg``."""
    def close(m, d, idx, model, command, cfg, margins=None):
        step = R.joint_steps(model, np.radians(cfg.close_deg), cfg.close_prismatic) / cfg.close_contact_steps
        direction = R.closing_direction(model)
        own = [int(m.jnt_bodyid[m.actuator_trnid[a, 0]]) for a in range(m.nu)]
        qadr = np.array([int(m.jnt_qposadr[m.actuator_trnid[a, 0]]) for a in range(m.nu)])
        stopped = direction == 0
        target = command.astype(np.float64).copy()
        for _ in range(cfg.close_contact_steps):
            touching = R._touching_bodies(m, d, idx, margins)
            stalled = np.abs(target - d.qpos[qadr]) > np.radians(stall_deg)
            stopped |= np.array([own[a] in touching for a in range(m.nu)]) | stalled
            target = np.where(stopped, target, np.clip(target + direction * step, model.lower, model.upper))
            d.ctrl[:] = target
            mujoco.mj_step(m, d)
        return target
    return close


def probe(folder: str) -> np.ndarray:
    """(G, 7) per grasp: recall optimised, refined, palm-only, fingers-only; max |dq| (rad); palm
    motion (mm); MuJoCo's deepest penetration at the optimised grasp (mm)."""
    recs = list(GraspDataset.open(folder).records())
    ev = GraspEvaluator(recs[0]["hand"], recs[0]["category"], EvalConfig(simulate=False), demo=recs[0].get("demo"))
    rows, bodies = [], []
    for rec in recs:
        t = ev.target(rec["instance"])
        qo, Wo = recorded_grasp(ev.model, rec, "optimized")
        qr, Wr = recorded_grasp(ev.model, rec, "refined")
        recall = [ev.precision_recall(t, q, W)[1] for q, W in ((qo, Wo), (qr, Wr), (qo, Wr), (qr, Wo))]
        depth, body = deepest_contact(ev, t.obj, qo, Wo)
        bodies.append(body)
        rows.append(recall + [float((qr - qo).abs().max()), float((Wr[0, :3, 3] - Wo[0, :3, 3]).norm()) * 1000,
                              depth * 1000])
    a = np.array(rows)
    names, counts = np.unique(bodies, return_counts=True)
    print(f"{recs[0]['hand']:11s} {recs[0]['category']:12s} R opt {a[:, 0].mean():.3f} refined {a[:, 1].mean():.3f} "
          f"palm-only {a[:, 2].mean():.3f} fingers-only {a[:, 3].mean():.3f} | max dq {a[:, 4].mean():.2f} rad, "
          f"palm {a[:, 5].mean():.1f} mm | deepest at the optimised grasp {a[:, 6].mean():.1f} mm "
          f"({', '.join(f'{n} x{c}' for n, c in zip(names, counts))})", flush=True)
    return a


def rerefine(folder: str, cfg: R.RefineConfig) -> list[tuple[float, ...]]:
    """(precision, recall, success, penetration depth cm, self-penetration volume cm3) of each
    record's optimised grasp refined with ``cfg`` (and the closing step in ``R.close_to_contact``),
    the SR protocol as ``dexfg eval``'s."""
    recs = list(GraspDataset.open(folder).records())
    ev = GraspEvaluator(recs[0]["hand"], recs[0]["category"], EvalConfig(), demo=recs[0].get("demo"))
    out = []
    for rec in recs:
        q, W = recorded_grasp(ev.model, rec, "optimized")
        rr = R.refine_grasp(ev.model, ev.target(rec["instance"]).obj, q, W, cfg)
        e = ev.evaluate({**rec, "refined": refined_record(ev.model, rr)})
        out.append((e["precision"], e["recall"], float(e["success"]), e["penetration_depth_cm"],
                    e["self_penetration_volume_cm3"]))
    a = np.array(out)
    print(f"{recs[0]['hand']:11s} {recs[0]['category']:12s} re-refined: P {a[:, 0].mean():.3f} R {a[:, 1].mean():.3f} "
          f"SR {a[:, 2].mean():.2f} pen. depth {a[:, 3].mean():.2f} cm self-pen. {a[:, 4].mean():.2f} cm3", flush=True)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("datasets", nargs="+")
    ap.add_argument("--rerefine", choices=["own", "default"], default=None,
                    help="refine again: with the own-link closing step, or sim/refine.py's")
    ap.add_argument("--stall-deg", type=float, default=10.0)
    ap.add_argument("--tolerance-mm", type=float, default=0.0,
                    help="with --rerefine: RefineConfig.penetration_tolerance, mm")
    ap.add_argument("--close-deg", type=float, default=None, help="with --rerefine: RefineConfig.close_deg")
    ap.add_argument("--reopen-untouched", action="store_true",
                    help="with --rerefine default: RefineConfig.reopen_untouched")
    args = ap.parse_args()
    if not args.rerefine and (args.tolerance_mm or args.close_deg is not None or args.reopen_untouched):
        ap.error("--tolerance-mm, --close-deg and --reopen-untouched go with --rerefine")
    torch.set_num_threads(1)
    print(environment_line())
    t0 = time.perf_counter()
    if args.rerefine:
        if args.rerefine == "own":
            R.close_to_contact = own_link_closing(args.stall_deg)
        cfg = R.RefineConfig(penetration_tolerance=args.tolerance_mm / 1000, reopen_untouched=args.reopen_untouched)
        if args.close_deg is not None:
            cfg = dataclasses.replace(cfg, close_deg=args.close_deg)
        a = np.array([x for f in args.datasets for x in rerefine(f, cfg)])
        print(f"all {len(a)} grasps, closing '{args.rerefine}' (stall {args.stall_deg:g} deg, close "
              f"{cfg.close_deg:g} deg{', untouched reopened' if cfg.reopen_untouched else ''}, tolerance "
              f"{args.tolerance_mm:g} mm): precision "
              f"{a[:, 0].mean():.3f} recall {a[:, 1].mean():.3f} SR {a[:, 2].mean():.3f} pen. depth "
              f"{a[:, 3].mean():.2f} cm self-pen. vol. {a[:, 4].mean():.2f} cm3 "
              f"({time.perf_counter() - t0:.0f} s)")
        return
    a = np.concatenate([probe(f) for f in args.datasets])
    print(f"all {len(a)} grasps: recall optimised {a[:, 0].mean():.3f} refined {a[:, 1].mean():.3f} palm-only "
          f"{a[:, 2].mean():.3f} fingers-only {a[:, 3].mean():.3f}; deepest penetration at the optimised grasp "
          f"median {np.median(a[:, 6]):.1f} mm, > 5 mm in {int((a[:, 6] > 5).sum())} "
          f"({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
