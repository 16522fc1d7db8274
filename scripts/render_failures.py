"""Where the SR protocol loses grasps: for every (method, category) of evaluated datasets with SR
under 0.85, the failures per phase and a MuJoCo picture strip of one grasp lost in its most common
failing phase.

    MUJOCO_GL=egl .venv/bin/python scripts/render_failures.py DATASET ... --out docs/evaluation/failures.md

The datasets must have been evaluated (`dexfg eval DATASET`, default settings): the table comes
from their evaluation.jsonl, and each strip re-runs the protocol on the chosen grasp with MuJoCo's
offscreen renderer watching (the moments: start, settled, end of the squeeze and of each carry phase
until the hold is lost, then half a second later). The re-run is checked to fail where the evaluation
said it did.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, final_grasp  # noqa: E402
from dexfg_framework.evaluate.protocol import PHASES, simulate_success  # noqa: E402
from dexfg_framework.atomic import atomic_write  # noqa: E402
from dexfg_framework.evaluate.report import (EVAL_FILE, stored_results, failing_cells,  # noqa: E402
                                             failure_table, method_label, summarise)
from dexfg_framework.synth.dataset import GraspDataset  # noqa: E402

BELOW = 0.85
SIZE = 240  # pixels per frame


class StripRecorder:
    """A ``watch`` for simulate_success that renders each moment from a camera following the object."""

    def __init__(self):
        self.frames: list[tuple[str, np.ndarray]] = []
        self.renderer = None

    def __call__(self, moment: str, m, d) -> None:
        import mujoco

        if self.renderer is None:
            for g in range(m.ngeom):  # the object orange, the hand grey (colours only: no physics)
                name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
                m.geom_rgba[g] = (0.95, 0.55, 0.15, 1.0) if name.startswith("obj_g") else (0.6, 0.62, 0.68, 1.0)
            self.renderer = mujoco.Renderer(m, SIZE, SIZE)
            self.body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "object")
            # the whole object's radius about its centre of mass (its convex pieces' bounds)
            size = max(float(np.linalg.norm(d.geom_xpos[g] - d.xipos[self.body]) + m.geom_rbound[g])
                       for g in range(m.ngeom) if m.geom_bodyid[g] == self.body)
            self.distance = float(np.clip(3.5 * size, 0.25, 0.9))  # small objects closer
        cam = mujoco.MjvCamera()
        cam.lookat[:] = d.xipos[self.body]  # following the object: the table's edge shows how far it rose
        cam.distance, cam.azimuth, cam.elevation = self.distance, 135.0, -25.0
        self.renderer.update_scene(d, camera=cam)
        self.frames.append((moment, self.renderer.render().copy()))


def _results(folders: list[str], cfg: EvalConfig) -> list[dict]:
    """The evaluation results of the datasets (their current-settings rows), each with its record."""
    out = []
    for folder in folders:
        ds = GraspDataset.open(folder)
        cached = stored_results(Path(folder) / EVAL_FILE, cfg.hash())
        label = method_label(ds.manifest)
        for record in ds.records():
            if record["key"] in cached:
                out.append(dict(cached[record["key"]], method=label, _record=record, _folder=folder))
    return out


def _pick(rows: list[dict]) -> dict:
    """One grasp lost in the most common failing phase: the one that drifted most there."""
    failed = [r for r in rows if r.get("success") is False]
    phases = [r.get("failed_phase") for r in failed]
    common = max(sorted(set(phases), key=lambda p: PHASES.index(p) if p in PHASES else 99), key=phases.count)
    return max((r for r in failed if r.get("failed_phase") == common), key=lambda r: (r.get("max_drift_cm") or 0, r["key"]))


def _strip(row: dict, cfg: EvalConfig, path: Path) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    record = row["_record"]
    ev = GraspEvaluator(record["hand"], record["category"], cfg, demo=record.get("demo"))
    target = ev.target_of(dict(record, _folder=row["_folder"]))
    q, W, q_cmd, _ = final_grasp(ev.model, record)
    rec = StripRecorder()
    sr = simulate_success(ev.model, target.obj, q, W, ev.protocol_for(target.obj), q_cmd, watch=rec)
    if sr["failed_phase"] != row["failed_phase"]:
        raise SystemExit(f"{record['key']}: the re-run failed in {sr['failed_phase']}, the evaluation in "
                         f"{row['failed_phase']} (evaluation settings changed? run dexfg eval again)")
    frames = rec.frames
    fig, axes = plt.subplots(1, len(frames), figsize=(1.6 * len(frames), 1.85), dpi=90)
    for ax, (moment, img) in zip(np.atleast_1d(axes), frames):
        ax.imshow(img)
        ax.set_title(moment, fontsize=7, color="firebrick" if moment.startswith("lost") else "black")
        ax.axis("off")
    fig.suptitle(f"{row['method']}, {record['key']}: lost in {row['failed_phase']} (largest drift "
                 f"{sr['max_drift_cm']:.1f} cm, tilt {sr['max_tilt_deg']:.0f} deg in the palm frame)", fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return record["key"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("datasets", nargs="+")
    ap.add_argument("--out", default="docs/evaluation/failures.md")
    ap.add_argument("--intro", default="", help="a paragraph for the top of the page (what was evaluated)")
    args = ap.parse_args(argv)
    cfg = EvalConfig()
    results = _results(args.datasets, cfg)
    summary = summarise(results)
    out = Path(args.out)
    lines = ["# Where the SR protocol loses grasps", "", args.intro, "", failure_table(summary, BELOW), ""]
    for m, c, b in failing_cells(summary, BELOW):
        rows = [r for r in results if r["method"] == m and r["category"] == c]
        png = out.parent / out.stem / f"{m.replace('/', '_').replace(' ', '')}_{c}.png"
        key = _strip(_pick(rows), cfg, png)
        print(f"{m} {c}: {key} -> {png}", flush=True)
        lines += [f"**{m}, {c}** (SR {b['success_rate']:.2f}): {key}", "", f"![]({png.relative_to(out.parent)})", ""]
    atomic_write(out, "\n".join(lines))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
