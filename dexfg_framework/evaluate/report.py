"""Evaluation of grasp datasets: per-grasp results cached beside each dataset, aggregated into
per-method, per-category tables (Markdown, CSV, JSON) and plots.

A *method* is what made a dataset: its planner and hand, with the loss terms switched off and
whether it was refined (``dexfg/allegro -L_A (no refine)``). Results are kept in
``DIR/evaluation.jsonl`` keyed by record and evaluation config, so an interrupted evaluation
resumes and a changed config re-evaluates.
"""
from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path

import numpy as np

from dexfg_framework.atomic import atomic_write
from dexfg_framework.evaluate.metrics import EvalConfig, evaluate_records
from dexfg_framework.evaluate.protocol import PHASES
from dexfg_framework.optim.losses import LossWeights
from dexfg_framework.optim.optimize import OptimConfig
from dexfg_framework.retarget.mapping import MappingConfig
from dexfg_framework.sim.refine import RefineConfig
from dexfg_framework.synth.dataset import EVAL_LOCK_FILE, GraspDataset, WriterLock, count_codes
from dexfg_framework.synth.pipeline import LOSS_GROUPS
from dexfg_framework.versions import code_fingerprint

EVAL_FILE = "evaluation.jsonl"
#: JSON fields of the summary and the metrics they average.
SUMMARY_METRICS = ["success_rate", "eps_quality", "eps_graspit_l1", "eps_graspit_linf", "q1_dexgraspnet",
                   "object_displacement", "hand_rotation_distance",
                   "penetration_depth_cm", "penetration_volume_cm3", "self_penetration_depth_cm",
                   "self_penetration_volume_cm3", "precision", "recall"]
_FIELD = {"success_rate": "success", "object_displacement": "object_displacement_cm"}
EPS_NOTE = ("eps: Ferrari-Canny quality of the grasp's contacts (object samples within 2 mm of the hand, "
            "friction mu 0.5, 8-edge cones). The headline column is GraspIt!'s L-infinity variant (unit normal "
            "force per contact, torque over the object's largest radius from its centre of mass), the one at the "
            "paper's magnitude; GraspIt!'s L1, DexGraspNet's Q1 and DexFG's own normalisation beside it "
            "(docs/evaluation/README.md gives each definition).")


def method_label(manifest: dict) -> str:
    """A short name for what made a dataset, from its manifest's config."""
    cfg = manifest.get("config") or {}
    label = f"{cfg.get('planner', 'dexfg')}/{manifest.get('hand')}"
    optim = cfg.get("optim") or {}
    weights = optim.get("weights") or {}
    zero = {k for k, v in weights.items() if v == 0 and getattr(LossWeights(), k, 0) != 0}
    off = [g for g, ws in LOSS_GROUPS.items() if all(w in zero for w in ws)]
    off += sorted(zero - {w for g in off for w in LOSS_GROUPS[g]})
    if off and cfg.get("planner", "dexfg") == "dexfg":
        label += " -" + ",".join(off)
    # the optional surface-coverage term, when on (not ``coverage``: categories turn that on for one
    # hand, e.g. the Schunk SVH's mug and scissors, and a row's label is the same in every category)
    if weights.get("surface_coverage"):
        label += f" surface-coverage={weights['surface_coverage']:g}"
    if weights.get("spill"):
        label += f" spill={weights['spill']:g}"
    if weights.get("lambda7", LossWeights().lambda7) not in (LossWeights().lambda7, 0):  # 0: named by -L_SP
        label += f" self-pen={weights['lambda7']:g}"
    if cfg.get("planner", "dexfg") == "dexfg":  # a wider search than the default 5 seeds x 200 steps
        for key, default in (("seeds", OptimConfig().seeds), ("steps", OptimConfig().steps)):
            if optim.get(key, default) != default:
                label += f" {key}={optim[key]}"
    if cfg.get("init", "mapping") != "mapping":
        label += f" init={cfg['init']}"
    elif cfg.get("planner", "dexfg") == "dexfg":
        # a dataset made before the setting existed has the paper's mapping, 1
        weight = (cfg.get("mapping") or {}).get("free_finger_weight", 1.0)
        if weight != MappingConfig().free_finger_weight:
            label += f" free-finger={weight:g}"
    if cfg.get("planner") == "dexfg-net" and cfg.get("refine_steps") == 0:
        label += " (no RefineNet)"
    if cfg.get("planner") == "dexfg-net" and cfg.get("object") == "mesh":
        label += " (full mesh)"
    if not cfg.get("refine", True):
        label += " (no refine)"
    else:  # a dataset made before the closing step existed had none
        refinement = cfg.get("refinement") or {}
        close = refinement.get("close_deg", 0.0)
        if close != RefineConfig().close_deg:
            label += f" close={close:g}deg" if close else " no-close"
        tolerance = refinement.get("penetration_tolerance", 0.0)
        if tolerance:
            label += f" tolerance={tolerance * 1000:g}mm"
        if refinement.get("reopen_untouched"):
            label += " reopen-untouched"
    return label


def stored_results(path: Path, config_hash: str) -> dict[str, dict]:
    """key -> result: the results in a dataset's evaluation file (``EVAL_FILE``) made with
    ``config_hash`` (an :class:`EvalConfig`'s hash); cut or foreign lines are skipped. Only reads."""
    cached: dict[str, dict] = {}
    if not path.is_file():
        return cached
    for line in path.read_bytes().splitlines():
        try:
            r = json.loads(line.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):  # a line cut by a kill: re-evaluated
            continue
        if isinstance(r, dict) and r.get("eval_config_hash") == config_hash and isinstance(r.get("key"), str):
            cached[r["key"]] = r
    return cached


def evaluate_datasets(folders, cfg: EvalConfig = EvalConfig(), workers: int | None = None,
                      progress=None, threads: int = 1) -> list[dict]:
    """Every record of the datasets evaluated in one pool of workers (cached results reused);
    returns the results, each with its dataset's ``method``; ``threads``: torch threads per worker.

    ``folders``: dataset folders or open :class:`GraspDataset` s. The records are only read; each
    folder's ``evaluation.jsonl`` is appended to (never rewritten: results of other configs stay)
    under its own lock, so two evaluations of one folder cannot interleave.
    """
    h = cfg.hash()
    sets = []
    locks = []
    try:
        for item in folders:
            ds = item if isinstance(item, GraspDataset) else GraspDataset.open(item)
            locks.append(WriterLock(ds.folder, EVAL_LOCK_FILE).acquire())
            cached = stored_results(ds.folder / EVAL_FILE, h)
            sets.append((ds, method_label(ds.manifest), list(ds.records()), cached))
        todo = []
        for k, (ds, _, records, cached) in enumerate(sets):
            for r in records:
                if r["key"] not in cached:
                    todo.append(dict(r, _dataset=k, _folder=str(ds.folder)))
        files = []
        for ds, *_ in sets:
            f = (ds.folder / EVAL_FILE).open("ab")
            if f.tell() and (ds.folder / EVAL_FILE).read_bytes()[-1:] != b"\n":
                f.write(b"\n")  # close a line cut by a kill, so the next result starts on its own line
            files.append(f)
        try:
            def done(res):
                k = res.pop("_dataset")
                res.pop("_folder", None)
                res["eval_config_hash"] = h
                res["eval_code"] = code_fingerprint()
                f = files[k]
                f.write((json.dumps(res, sort_keys=True) + "\n").encode())
                f.flush()
                os.fsync(f.fileno())
                sets[k][3][res["key"]] = res
                if progress:
                    progress(res)

            for _ in evaluate_records(todo, cfg, workers, done, threads):
                pass
        finally:
            for f in files:
                f.close()
    finally:
        for lock in locks:
            lock.release()
    out = []
    for ds, label, records, cached in sets:
        for r in records:
            res = dict(cached[r["key"]])
            res["method"] = label
            res["made_by_code"] = ds.made_by(r)
            out.append(res)
    return out


def _mean(values) -> float | None:
    v = [float(x) for x in values if x is not None]
    return round(float(np.mean(v)), 6) if v else None


def summarise(results: list[dict]) -> dict:
    """The summary JSON of a list of per-grasp results: overall, per method and per category."""
    def block(rs: list[dict]) -> dict:
        out: dict = {"n_grasps": len(rs)}
        for name in SUMMARY_METRICS:
            field = _FIELD.get(name, name)
            vals = [r.get(field) for r in rs]
            out[name] = _mean([float(v) for v in vals if v is not None])
        od = [float(r["object_displacement_cm"]) for r in rs if r.get("object_displacement_cm") is not None]
        out["object_displacement_median"] = round(float(np.median(od)), 6) if od else None
        t = [r.get("time_planning_s") for r in rs if r.get("time_planning_s") is not None]
        out["seconds_per_grasp"] = _mean(t)
        out["eval_seconds_per_grasp"] = _mean([r.get("eval_seconds") for r in rs])
        phases: dict[str, int] = {}
        for r in rs:
            if r.get("success") is False:
                phase = str(r.get("failed_phase") or "unknown")
                phases[phase] = phases.get(phase, 0) + 1
        out["failed_phases"] = dict(sorted(phases.items()))
        return out

    methods = sorted({r.get("method", "?") for r in results})
    categories = sorted({r["category"] for r in results})
    summary = block(results)
    summary["methods"] = {}
    for m in methods:
        rm = [r for r in results if r.get("method", "?") == m]
        entry = block(rm)
        entry["categories"] = {c: block([r for r in rm if r["category"] == c]) for c in categories
                               if any(r["category"] == c for r in rm)}
        entry["code"] = {"made": count_codes(r.get("made_by_code") for r in rm),
                         "evaluated": count_codes(r.get("eval_code") for r in rm)}
        summary["methods"][m] = entry
    summary["categories"] = {c: block([r for r in results if r["category"] == c]) for c in categories}
    return summary


def code_table(summary: dict) -> str:
    """Which code made each row's grasps and which evaluated them (Markdown), with a warning
    naming the rows made or evaluated by more than one version of the code."""
    methods = summary["methods"]

    def cell(codes: dict[str, int]) -> str:
        return ", ".join(f"`{c}` {n}" if len(codes) > 1 else f"`{c}`" for c, n in codes.items())

    mixed = [m for m, e in methods.items() if "code" in e
             and (len(e["code"]["made"]) > 1 or len(e["code"]["evaluated"]) > 1)]
    lines = ["### The code behind each row", "",
             "Fingerprints of the package's sources (`dexfg --version`'s `code`): the code that made the "
             "grasps and the code that evaluated them (with counts where a row has more than one).", ""]
    if mixed:
        lines += [f"**Mixed code**: {', '.join(mixed)} hold grasps made or evaluated by more than one version "
                  "of the code, so their figures may not reproduce with any one version.", ""]
    lines += ["| method | made by | evaluated by |", "|---|---|---|"]
    for m, e in methods.items():
        if "code" in e:
            lines.append(f"| {m} | {cell(e['code']['made'])} | {cell(e['code']['evaluated'])} |")
    return "\n".join(lines) + "\n"


def _fmt(v, digits=3) -> str:
    return "-" if v is None else f"{v:.{digits}f}"


def markdown_tables(summary: dict) -> str:
    """Table V (SR by category, time per grasp) and Table VI (quality, functionality, penetration)."""
    methods = summary["methods"]
    cats = sorted(summary["categories"])
    lines = ["### Success rate by category (the paper's Table V)", "",
             "| method | time/grasp (s) | " + " | ".join(cats) + " | average |",
             "|---|---|" + "---|" * len(cats) + "---|"]
    for m, e in methods.items():
        row = [_fmt(e["categories"].get(c, {}).get("success_rate"), 2) for c in cats]
        lines.append(f"| {m} | {_fmt(e['seconds_per_grasp'], 2)} | " + " | ".join(row)
                     + f" | {_fmt(e['success_rate'], 3)} |")
    lines += ["", "### Quality, functionality and penetration (the paper's Table VI)", "", EPS_NOTE, "",
              "| method | grasps | eps (GraspIt! L-inf) | eps L1 (GraspIt!) | Q1 (DexGraspNet) | eps (DexFG's own) "
              "| HRD (rad) | precision | recall | pen. depth (cm) | pen. volume (cm³) "
              "| self-pen. depth (cm) | self-pen. volume (cm³) | OD median (cm) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for m, e in methods.items():
        lines.append(f"| {m} | {e['n_grasps']} | {_fmt(e.get('eps_graspit_linf'))} | {_fmt(e.get('eps_graspit_l1'))} | "
                     f"{_fmt(e.get('q1_dexgraspnet'))} | {_fmt(e['eps_quality'])} | "
                     f"{_fmt(e['hand_rotation_distance'], 2)} | "
                     f"{_fmt(e['precision'])} | {_fmt(e['recall'])} | {_fmt(e['penetration_depth_cm'], 2)} | "
                     f"{_fmt(e['penetration_volume_cm3'], 2)} | {_fmt(e['self_penetration_depth_cm'], 2)} | "
                     f"{_fmt(e['self_penetration_volume_cm3'], 2)} | {_fmt(e['object_displacement_median'], 2)} |")
    failures = failure_table(summary)
    if failures:
        lines += ["", failures]
    lines += ["", code_table(summary)]
    return "\n".join(lines) + "\n"


def failing_cells(summary: dict, below: float = 0.85) -> list[tuple[str, str, dict]]:
    """(method, category, summary block) of every cell with SR under ``below`` and failures counted."""
    return [(m, c, b) for m, e in summary["methods"].items() for c, b in sorted(e["categories"].items())
            if b.get("success_rate") is not None and b["success_rate"] < below and b.get("failed_phases")]


def failure_table(summary: dict, below: float = 0.85) -> str:
    """Where the SR protocol loses the grasps of every (method, category) under ``below``: failures
    per phase (squeeze, lift, hold, each shake), as a Markdown table ("" when none is under)."""
    rows = failing_cells(summary, below)
    if not rows:
        return ""
    phases = [p for p in PHASES if any(p in b["failed_phases"] for *_, b in rows)]
    phases += sorted({p for *_, b in rows for p in b["failed_phases"]} - set(phases))
    lines = [f"### Where the grasps fail (categories with SR under {below}; failed grasps per phase)", "",
             "| method | category | grasps | SR | " + " | ".join(phases) + " |",
             "|---|---|---|---|" + "---|" * len(phases)]
    for m, c, b in rows:
        lines.append(f"| {m} | {c} | {b['n_grasps']} | {_fmt(b['success_rate'], 2)} | "
                     + " | ".join(str(b["failed_phases"].get(p, 0)) for p in phases) + " |")
    return "\n".join(lines) + "\n"


def csv_table(summary: dict) -> str:
    """One row per (method, category) and per method overall."""
    buf = io.StringIO()
    w = csv.writer(buf)
    cols = ["n_grasps", *SUMMARY_METRICS, "object_displacement_median", "seconds_per_grasp"]
    w.writerow(["method", "category", *cols])
    for m, e in summary["methods"].items():
        for c, b in e["categories"].items():
            w.writerow([m, c, *[b.get(k) for k in cols]])
        w.writerow([m, "all", *[e.get(k) for k in cols]])
    return buf.getvalue()


def plots(summary: dict, results: list[dict], out_dir: Path) -> list[Path]:
    """Per-category SR bars and penetration-depth histograms (PNG); returns the files."""
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for

    out_dir.mkdir(parents=True, exist_ok=True)
    methods = list(summary["methods"])
    cats = sorted(summary["categories"])
    files = []
    # one colour per method (matplotlib's default cycle repeats after ten)
    colours = plt.get_cmap("tab10" if len(methods) <= 10 else "tab20")
    fig, ax = plt.subplots(figsize=(12, 3.8), dpi=80)
    width = 0.8 / max(len(methods), 1)
    for k, m in enumerate(methods):
        sr = [summary["methods"][m]["categories"].get(c, {}).get("success_rate") or 0.0 for c in cats]
        ax.bar(np.arange(len(cats)) + k * width - 0.4 + width / 2, sr, width, label=m, color=colours(k % 20))
    ax.set_xticks(np.arange(len(cats)), cats, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1.02)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title("Simulation success by category")
    fig.tight_layout()
    files.append(out_dir / "success_by_category.png")
    fig.savefig(files[-1])
    plt.close(fig)
    fig, axes = plt.subplots(1, 2, figsize=(12, 3.4), dpi=80)
    for k, m in enumerate(methods):
        rm = [r for r in results if r.get("method") == m]
        for ax, field, name in ((axes[0], "penetration_depth_cm", "hand-object penetration depth (cm)"),
                                (axes[1], "self_penetration_depth_cm", "self-penetration depth (cm)")):
            v = [r[field] for r in rm if r.get(field) is not None]
            ax.hist(v, bins=np.linspace(0, 3, 31), histtype="step", label=m, color=colours(k % 20))
            ax.set_xlabel(name)
    axes[0].set_ylabel("grasps")
    axes[1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    files.append(out_dir / "penetration_histograms.png")
    fig.savefig(files[-1])
    plt.close(fig)
    return files


def write_report(summary: dict, results: list[dict], path: str | Path, cfg: EvalConfig, title: str = "",
                 extra: str = "") -> list[Path]:
    """Markdown report (tables, config, plots), a CSV beside it and the plots; written atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    pngs = plots(summary, results, path.parent)
    text = [f"# {title or 'DexFG grasp evaluation'}", "", extra, markdown_tables(summary), "",
            *[f"![{p.stem}]({p.name})" for p in pngs], "", "## Evaluation config", "", "```json",
            json.dumps(cfg.as_dict(), indent=2), "```", ""]
    atomic_write(path, "\n".join(text))
    csv_path = atomic_write(path.with_suffix(".csv"), csv_table(summary))
    return [path, csv_path, *pngs]
