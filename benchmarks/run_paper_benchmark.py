"""The paper's simulation benchmark (Tables V, VI and the loss ablation), repeatable with one command.

    python benchmarks/run_paper_benchmark.py --out out/paper_benchmark --report docs/evaluation/report.md
    python benchmarks/run_paper_benchmark.py --quick --out out/paper_benchmark_quick --report out/quick.md

Setup, as the paper's: the ten categories, their four held-out test instances each, five grasps per
instance and method; Allegro for the comparison with the baselines (DexPilot, GraspIt!-style,
ContactGrasp-style; run as their sources are, without DexFG's MuJoCo refinement) and for the loss
ablation (DexFG without refinement, one term removed at a time, as the paper's ablation); Schunk
SVH for DexFG's own row. Every dataset and every evaluation is resumable: run it again after an
interruption and it goes on. ``--instances`` / ``--rows`` run a smaller version (said in the report);
``--quick`` is the five comparison rows on one test instance per category. The ``*_paper_mapping``
rows are DexFG with the paper's mapping (``--free-finger-weight 1``: every finger alike) beside the
default, which weighs the fingers that do not touch the object in the demonstration less; the
``init_*`` rows are DexFG Allegro started from the mean pose, direct joint mapping and fingertip-only
retargeting instead of the mapping (the paper's Fig. 9 compares SR and OD of these inits; their
convergence steps are ``scripts/render_synthesis_docs.py --ablation``); the ``coverage_unrefined_*``
rows are DexFG's optimised grasps with the optional surface-coverage term (``COVERAGE``), unrefined:
the functionality recall the optimisation reaches when it may keep the paper's level of penetration
(issue 19.4; beside ``ablation_none`` and ``ablation_none_svh``, the same without the term). The
report puts ours beside the paper's numbers in every cell the paper has, lists the cells where ours
is worse, and gives the object masses used.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: the optional surface-coverage term (docs/evaluation/README.md, "Coverage measured from the surface")
COVERAGE = {"surface_coverage": 30.0, "coverage_margin": 0.1}
#: surface coverage with the optional spill term (the hand kept off the samples the demonstration did
#: not touch): chosen on the quick objects, the same on training instances (docs/evaluation/README.md,
#: "Precision: the spill term")
SPILL = {"surface_coverage": 60.0, "coverage_margin": 0.1, "spill": 2.0}
#: the spill setting with the fingers kept out of each other (L_SP's weight up), per hand, chosen on
#: training instances (docs/evaluation/README.md, "Fingers inside each other, and a refinement that
#: keeps contact"); refined with a penetration tolerance (TOLERANCE_MM) so the contact is kept
FUNCTIONAL = {"allegro": {"surface_coverage": 75.0, "coverage_margin": 0.1, "spill": 3.0, "lambda7": 20.0},
              "schunk_svh": {"surface_coverage": 100.0, "coverage_margin": 0.1, "spill": 4.0, "lambda7": 5.0}}
#: Allegro's functional rows optimise 10 seeds for 400 steps and keep the best 5 (chosen with the weights)
FUNCTIONAL_SEARCH = {"allegro": {"seeds": 10, "steps": 400}, "schunk_svh": {}}
#: per category, over FUNCTIONAL's weights: more spill where the robot's fingers spread past the
#: demonstrated contact, more surface coverage where they cover too little of it (chosen on training
#: instances; docs/evaluation/README.md, "Weights per category"); their rows are labelled BY_CATEGORY
FUNCTIONAL_BY_CATEGORY: dict[str, dict[str, dict[str, float]]] = {
    "allegro": {"spray_bottle": {"spill": 20.0}, "mug": {"spill": 10.0}, "camera": {"spill": 6.0},
                "knife": {"surface_coverage": 150.0, "spill": 1.5}, "key": {"surface_coverage": 150.0},
                "flashlight": {"surface_coverage": 150.0}, "pen": {"surface_coverage": 150.0, "lambda7": 40.0}},
    "schunk_svh": {}}
BY_CATEGORY = " weights-by-category"
#: their refinement, chosen on the same training grasps refined again (docs/evaluation/README.md,
#: "Weights per category"): the fingers' contacts with each other resolved, hand-object penetration up
#: to 20 mm (MuJoCo's, on the object's convex pieces) left, no closing step
FUNCTIONAL_BY_CATEGORY_REFINE = {"refine_tolerance_mm": 20.0, "close_deg": 0.0}
TOLERANCE_MM = 6.0
#: row name -> (planner, hand, loss terms off, refine[, config_with overrides])
ROWS: dict[str, tuple] = {
    "dexfg_allegro": ("dexfg", "allegro", (), True),
    "dexpilot_allegro": ("dexpilot", "allegro", (), False),
    "graspit_allegro": ("graspit", "allegro", (), False),
    "contactgrasp_allegro": ("contactgrasp", "allegro", (), False),
    "dexfg_svh": ("dexfg", "schunk_svh", (), True),
    "ablation_none": ("dexfg", "allegro", (), False),
    "ablation_no_LC": ("dexfg", "allegro", ("L_C",), False),
    "ablation_no_LA": ("dexfg", "allegro", ("L_A",), False),
    "ablation_no_LSP": ("dexfg", "allegro", ("L_SP",), False),
    "ablation_no_LIP": ("dexfg", "allegro", ("L_IP",), False),
    # the paper's mapping (every finger's task vectors and joint goals alike), beside the default
    "dexfg_allegro_paper_mapping": ("dexfg", "allegro", (), True, {"free_finger_weight": 1.0}),
    "dexfg_svh_paper_mapping": ("dexfg", "schunk_svh", (), True, {"free_finger_weight": 1.0}),
    # the init ablation's success and displacement (the paper's Fig. 9 reports SR, OD and CS per init)
    "init_mean_allegro": ("dexfg", "allegro", (), True, {"init": "mean"}),
    "init_direct_allegro": ("dexfg", "allegro", (), True, {"init": "direct"}),
    "init_fingertip_allegro": ("dexfg", "allegro", (), True, {"init": "fingertip"}),
    # issue 19.4: the optimised grasps with the optional surface-coverage term, unrefined (recall at
    # the penetration the paper's grasps keep), beside ablation_none / ablation_none_svh (without it)
    "coverage_unrefined_allegro": ("dexfg", "allegro", (), False, {"weights": COVERAGE}),
    "coverage_unrefined_svh": ("dexfg", "schunk_svh", (), False, {"weights": COVERAGE}),
    "ablation_none_svh": ("dexfg", "schunk_svh", (), False),
    # issue 19.4: precision with recall, unrefined (both hands) and refined
    "spill_unrefined_allegro": ("dexfg", "allegro", (), False, {"weights": SPILL}),
    "spill_unrefined_svh": ("dexfg", "schunk_svh", (), False, {"weights": SPILL}),
    "spill_allegro": ("dexfg", "allegro", (), True, {"weights": SPILL}),
    # issue 19.4: the same with the fingers kept apart, unrefined and refined with a tolerance
    "functional_unrefined_allegro": ("dexfg", "allegro", (), False,
                                     {"weights": FUNCTIONAL["allegro"], **FUNCTIONAL_SEARCH["allegro"]}),
    "functional_allegro": ("dexfg", "allegro", (), True, {"weights": FUNCTIONAL["allegro"],
                                                          **FUNCTIONAL_SEARCH["allegro"],
                                                          "refine_tolerance_mm": TOLERANCE_MM}),
    "functional_unrefined_svh": ("dexfg", "schunk_svh", (), False, {"weights": FUNCTIONAL["schunk_svh"]}),
    "functional_svh": ("dexfg", "schunk_svh", (), True,
                       {"weights": FUNCTIONAL["schunk_svh"], "refine_tolerance_mm": TOLERANCE_MM}),
    # the same with some weights chosen per category (FUNCTIONAL_BY_CATEGORY)
    "functional_bycat_unrefined_allegro": ("dexfg", "allegro", (), False,
                                           {"weights": FUNCTIONAL["allegro"], **FUNCTIONAL_SEARCH["allegro"],
                                            "weights_by_category": FUNCTIONAL_BY_CATEGORY["allegro"]}),
    "functional_bycat_allegro": ("dexfg", "allegro", (), True,
                                 {"weights": FUNCTIONAL["allegro"], **FUNCTIONAL_SEARCH["allegro"],
                                  **FUNCTIONAL_BY_CATEGORY_REFINE,
                                  "weights_by_category": FUNCTIONAL_BY_CATEGORY["allegro"]}),
}
#: rows that --quick leaves out unless --rows names them
EXTRA_ROW_PREFIXES = ("ablation_", "init_", "coverage_", "spill_", "functional_")
CATEGORIES = ["spray_bottle", "mug", "knife", "pen", "key", "camera", "phone", "flashlight", "hammer", "scissors"]

#: the paper's Table V, SR per category in CATEGORIES' order, and its average
PAPER_SR = {
    "dexfg_allegro": ([0.80, 0.60, 0.60, 0.65, 0.75, 0.75, 0.80, 0.85, 0.75, 0.55], 0.710),
    "dexfg_svh": ([0.85, 0.70, 0.60, 0.75, 0.75, 0.70, 0.80, 0.85, 0.75, 0.70], 0.750),
    "dexpilot_allegro": ([0.75, 0.50, 0.40, 0.25, 0.45, 0.80, 0.85, 0.90, 0.85, 0.30], 0.605),
    "contactgrasp_allegro": ([0.85, 0.55, 0.70, 0.40, 0.30, 0.65, 0.75, 0.60, 0.65, 0.40], 0.585),
}
#: Table VI's columns: (summary key, header, digits, higher is better)
METRICS = [("eps_graspit_linf", "eps (GraspIt! L-inf)", 2, True), ("hand_rotation_distance", "HRD (rad)", 2, False),
           ("precision", "precision", 3, True), ("recall", "recall", 3, True),
           ("penetration_depth_cm", "pen. depth (cm)", 2, False), ("penetration_volume_cm3", "pen. vol. (cm³)", 2, False),
           ("self_penetration_depth_cm", "self-pen. depth (cm)", 2, False),
           ("self_penetration_volume_cm3", "self-pen. vol. (cm³)", 2, False)]
#: the paper's Table VI (Allegro) and its loss ablation, in METRICS' order (None: not given)
PAPER_VI = {
    "graspit_allegro": [0.38, 1.43, 0.310, 0.349, 1.92, 1.79, 0.0, 0.0],
    "contactgrasp_allegro": [0.45, 0.87, 0.532, 0.538, 3.02, 4.36, 0.42, 0.78],
    "dexpilot_allegro": [0.57, 0.0, 0.574, 0.686, 3.43, 6.14, 0.89, 1.42],
    "dexfg_allegro": [0.42, 0.40, 0.702, 0.855, 0.94, 1.68, 0.25, 0.43],
    "ablation_none": [None, None, 0.65, 0.78, 1.75, 3.43, 0.44, 0.79],
    "ablation_no_LC": [None, None, 0.60, 0.72, 2.21, 4.22, 0.47, 0.87],
    "ablation_no_LA": [None, None, 0.61, 0.69, 2.17, 3.91, 0.51, 0.93],
    "ablation_no_LSP": [None, None, 0.63, 0.77, 1.81, 3.57, 1.84, 4.65],
    "ablation_no_LIP": [None, None, 0.57, 0.70, 3.90, 14.6, 0.52, 1.10],
}

#: the paper's functional contact consistency table (tab:anchor_points_alignment): the synthesis's
#: grasps before refinement, with knuckle-level contact and anchor points (KLC+APL), precision and
#: recall per category (its hand is not stated)
PAPER_CONTACT = {"spray_bottle": (0.752, 0.853), "mug": (0.689, 0.765), "knife": (0.793, 0.822),
                 "pen": (0.764, 0.874), "key": (0.781, 0.929)}
#: our rows of synthesised grasps set beside it: unrefined first, then the refined defaults
CONTACT_ROWS = ["ablation_none", "coverage_unrefined_allegro", "spill_unrefined_allegro", "functional_unrefined_allegro",
                "functional_bycat_unrefined_allegro",
                "ablation_none_svh", "coverage_unrefined_svh", "spill_unrefined_svh", "functional_unrefined_svh",
                "dexfg_allegro", "dexfg_svh", "spill_allegro", "functional_allegro", "functional_svh",
                "functional_bycat_allegro"]


def _row_config(row: str, category: str | None, **more):
    """The SynthConfig of ``row``'s grasps on ``category`` (None: without any category's own weights):
    DexFG's rows with the category's own loss weights, as `dexfg synth` (the baselines get none), and
    the row's per-category weights over its own; ``more``: further config_with settings."""
    from dexfg_framework.optim.losses import category_weights
    from dexfg_framework.registry import get_registry
    from dexfg_framework.synth.pipeline import config_with

    planner, hand, off, refine, *overrides = ROWS[row]
    extra = dict(overrides[0]) if overrides else {}
    by_category = extra.pop("weights_by_category", {})
    if category in by_category:
        extra["weights"] = {**extra.get("weights", {}), **by_category[category]}
    cat = get_registry().category(category) if category else None
    return config_with(planner=planner, refine=refine, off=off, demo=cat.demo_for(hand) if cat else None,
                       category_weights=category_weights(cat, planner, hand) if cat else None, **extra, **more)


def _row_relabels(out: Path, rows: list[str]) -> dict[tuple[str, str], str]:
    """(dataset label, category) -> row label, for the rows whose weights differ by category: their
    datasets' labels (which name each category's weights) all become one, the row's weights without
    the per-category ones, suffixed BY_CATEGORY, so the row is one method in the tables."""
    from dexfg_framework.evaluate.report import method_label

    relabel = {}
    for row in rows:
        if not (ROWS[row][4:] and ROWS[row][4].get("weights_by_category")):
            continue
        head, unrefined, tail = method_label({"hand": ROWS[row][1],
                                              "config": _row_config(row, None).as_dict()}).partition(" (no refine)")
        base = head + BY_CATEGORY + unrefined + tail
        for manifest in sorted((out / row).glob("*/manifest.json")):
            relabel[(method_label(json.loads(manifest.read_text())), manifest.parent.name)] = base
    return relabel


def _row_labels(out: Path, rows: list[str], summary: dict,
                relabel: dict[tuple[str, str], str]) -> dict[str, str]:
    """Row name -> the method label the evaluation gives its datasets (read from a manifest, then
    ``relabel``, :func:`_row_relabels`' map)."""
    from dexfg_framework.evaluate.report import method_label

    labels = {}
    for row in rows:
        manifest = next(iter(sorted((out / row).glob("*/manifest.json"))), None)
        label = method_label(json.loads(manifest.read_text())) if manifest else None
        label = relabel.get((label, manifest.parent.name), label) if manifest else None
        if label in summary["methods"]:
            labels[row] = label
    return labels


def _cell(ours, paper, digits: int) -> str:
    o = "-" if ours is None else f"{ours:.{digits}f}"
    return o if paper is None else f"{o} / {paper:g}"


def paper_side_by_side(summary: dict, labels: dict[str, str]) -> tuple[str, list[str]]:
    """Markdown tables of ours / the paper's for every row the paper has, per category SR and every
    Table VI metric, and the list of cells where ours is worse than the paper's."""
    cats = [c for c in CATEGORIES if c in summary["categories"]]
    worse: list[str] = []
    sr = ["| row (ours / paper) | " + " | ".join(cats) + " | average |", "|---|" + "---|" * (len(cats) + 1)]
    for row, (per_cat, avg) in PAPER_SR.items():
        if row not in labels:
            continue
        e = summary["methods"][labels[row]]
        cells = []
        for c in cats:
            ours, paper = e["categories"].get(c, {}).get("success_rate"), per_cat[CATEGORIES.index(c)]
            cells.append(_cell(ours, paper, 2))
            if ours is not None and ours < paper:
                worse.append(f"{row} SR {c}: {ours:.2f} < {paper:g}")
        sr.append(f"| {row} | " + " | ".join(cells) + f" | **{_cell(e['success_rate'], avg, 3)}** |")
        if e["success_rate"] is not None and e["success_rate"] < avg:
            worse.append(f"{row} SR average: {e['success_rate']:.3f} < {avg:g}")
    vi = ["| row (ours / paper) | " + " | ".join(h for _, h, _, _ in METRICS) + " |", "|---|" + "---|" * len(METRICS)]
    for row, paper in PAPER_VI.items():
        if row not in labels:
            continue
        e = summary["methods"][labels[row]]
        vi.append(f"| {row} | " + " | ".join(_cell(e.get(k), p, d) for (k, _, d, _), p in zip(METRICS, paper)) + " |")
        for (k, h, d, up), p in zip(METRICS, paper):
            ours = e.get(k)
            if p is not None and ours is not None and (ours < p if up else ours > p):
                worse.append(f"{row} {h}: {ours:.{d}f} {'<' if up else '>'} {p:g}")
    text = ("### Beside the paper\n\nOurs / the paper's, for each row the paper has (Table V's success per "
            "category, Table VI's metrics and its loss ablation; the paper's DexFG row in Table VI is its DexFG-Net "
            "and its ablation uses the variational sampler, ours the optimisation without refinement).\n\n"
            + "\n".join(sr) + "\n\n" + "\n".join(vi) + "\n")
    return text, worse


def contact_consistency_table(summary: dict, labels: dict[str, str]) -> tuple[str, list[str]]:
    """Our synthesised grasps' precision / recall on the paper's five categories beside its contact
    consistency table (the synthesis before refinement), with the mean over the five; and the cells
    where ours is below it. "" when no row of CONTACT_ROWS was run."""
    rows = [r for r in CONTACT_ROWS if r in labels]
    cats = [c for c in PAPER_CONTACT if c in summary["categories"]]
    if not rows or not cats:
        return "", []
    worse: list[str] = []
    lines = ["| row (precision / recall, ours; the paper's below) | " + " | ".join(cats) + " | mean of these |",
             "|---|" + "---|" * (len(cats) + 1)]
    paper_mean = [sum(PAPER_CONTACT[c][k] for c in cats) / len(cats) for k in (0, 1)]
    lines.append("| the paper, KLC+APL (before refinement) | " + " | ".join(
        f"{PAPER_CONTACT[c][0]:.3f} / {PAPER_CONTACT[c][1]:.3f}" for c in cats)
        + f" | {paper_mean[0]:.3f} / {paper_mean[1]:.3f} |")
    for row in rows:
        e = summary["methods"][labels[row]]["categories"]
        pr = [(e.get(c, {}).get("precision"), e.get(c, {}).get("recall")) for c in cats]
        got = [v for v in pr if v[0] is not None and v[1] is not None]
        mean = [sum(v[k] for v in got) / len(got) for k in (0, 1)] if len(got) == len(cats) else None
        lines.append(f"| {row} | " + " | ".join("-" if v[0] is None else f"{v[0]:.3f} / {v[1]:.3f}" for v in pr)
                     + (f" | **{mean[0]:.3f} / {mean[1]:.3f}** |" if mean else " | - |"))
        for c, (p, r) in zip(cats, pr):
            for name, ours, paper in (("precision", p, PAPER_CONTACT[c][0]), ("recall", r, PAPER_CONTACT[c][1])):
                if ours is not None and ours < paper:
                    worse.append(f"{row} {name} {c} (contact table): {ours:.3f} < {paper:g}")
    text = ("### Functionality of the synthesis beside the paper's contact consistency table\n\n"
            "The paper measures its synthesis's grasps before refinement on five categories (KLC+APL, its hand "
            "not stated); ours on the same categories' test instances, per grasp as the evaluator averages, "
            "unrefined rows first, then the refined defaults.\n\n" + "\n".join(lines) + "\n")
    return text, worse


INIT_ROWS = {"dexfg_allegro": "mapping (the paper's)", "init_mean_allegro": "mean pose",
             "init_direct_allegro": "direct joint mapping", "init_fingertip_allegro": "fingertip retargeting"}


def init_table(summary: dict, labels: dict[str, str]) -> str:
    """SR per category, SR average and median object displacement of DexFG Allegro from each init
    (the paper's Fig. 9 compares SR, OD and convergence steps of these inits; it gives no numbers)."""
    rows = [r for r in INIT_ROWS if r in labels]
    if len(rows) < 2:
        return ""
    cats = [c for c in CATEGORIES if c in summary["categories"]]
    lines = ["### The initialisation, by success (DexFG Allegro, refined)", "",
             "| init | " + " | ".join(cats) + " | SR average | OD median (cm) | precision | recall |",
             "|---|" + "---|" * (len(cats) + 4)]
    for r in rows:
        e = summary["methods"][labels[r]]
        lines.append(f"| {INIT_ROWS[r]} | " + " | ".join(_cell(e["categories"].get(c, {}).get("success_rate"), None, 2)
                                                         for c in cats)
                     + f" | **{_cell(e['success_rate'], None, 3)}** | {_cell(e['object_displacement_median'], None, 2)} | "
                       f"{_cell(e['precision'], None, 3)} | {_cell(e['recall'], None, 3)} |")
    return "\n".join(lines) + "\n"


def masses_table(categories: list[str]) -> str:
    """The object mass each category's SR and OD protocols use, with its source."""
    from dexfg_framework.registry import get_registry

    reg = get_registry()
    lines = ["| category | mass (kg) | source |", "|---|---|---|"]
    for c in categories:
        m = reg.category(c).spec.mass
        lines.append(f"| {c} | {m.kg:g} | {m.source} |" if m else f"| {c} | solid, 1000 kg/m³ | - |")
    return "\n".join(lines)


def _setup_job(job):
    """The expensive per-object setup every row shares: the instance's shape code (inferred, cached on
    disk), so that two rows do not infer the same code at once in two workers."""
    category, instance = job
    import torch

    torch.set_num_threads(1)
    from dexfg_framework.registry import get_registry
    from dexfg_framework.shape.correspond import Correspondence

    t0 = time.perf_counter()
    cat = get_registry().category(category)
    Correspondence.for_category(cat).code(cat.instance(instance))
    return category, instance, time.perf_counter() - t0


def _synth_job(job):
    row, category, out, instances, grasps, sides = job
    import torch

    torch.set_num_threads(1)
    from dexfg_framework.registry import get_registry
    from dexfg_framework.synth.pipeline import synthesize

    hand = ROWS[row][1]
    t0 = time.perf_counter()
    cat = get_registry().category(category)
    cfg = _row_config(row, category, grasps=grasps, contact_sides=sides)
    test = list(cat.spec.split.test)[:instances]
    try:
        ds = synthesize(hand, category, out, test, cfg)
    except Exception as e:  # reported, the other jobs go on; a rerun resumes this one
        return row, category, f"FAILED {type(e).__name__}: {e}", time.perf_counter() - t0
    return row, category, len(ds), time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/paper_benchmark")
    ap.add_argument("--report", default=None, help="Markdown report (CSV and plots beside it)")
    ap.add_argument("--rows", nargs="+", default=None, choices=list(ROWS),
                    help="default: every row (--quick: the five comparison rows)")
    ap.add_argument("--categories", nargs="+", default=CATEGORIES)
    ap.add_argument("--instances", type=int, default=4, help="test instances per category (paper: 4)")
    ap.add_argument("--grasps", type=int, default=5, help="grasps per instance (paper: 5)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--evaluate-only", action="store_true")
    ap.add_argument("--contact-sides", choices=["facing", "both"], default="both",
                    help="which object samples within 5 mm of a hand are contact, in synthesis (the demonstration's "
                         "regions) and in functionality precision / recall alike (SynthConfig, EvalConfig)")
    ap.add_argument("--intro", default="", help="a paragraph for the top of the report (how its data was made)")
    ap.add_argument("--quick", action="store_true",
                    help="one test instance per category and the five comparison rows (Tables V and VI; "
                         "the loss ablation only when --rows names it)")
    args = ap.parse_args(argv)
    if args.quick:
        args.instances = 1
    command = ("python benchmarks/run_paper_benchmark.py" + (" --quick" if args.quick else "")
               + (f" --rows {' '.join(args.rows)}" if args.rows else "")
               + (f" --instances {args.instances}" if args.instances != 4 and not args.quick else "")
               + (f" --contact-sides {args.contact_sides}" if args.contact_sides != "both" else "")
               + f" --out {args.out} --report {args.report}")
    if args.rows is None:
        args.rows = [r for r in ROWS if not (args.quick and (r.startswith(EXTRA_ROW_PREFIXES)
                                                             or r.endswith("_paper_mapping")))]
    out = Path(args.out)
    jobs = [(r, c, str(out / r / c), args.instances, args.grasps, args.contact_sides)
            for r in args.rows for c in args.categories]
    t0 = time.perf_counter()
    t_setup = 0.0
    if not args.evaluate_only:
        import multiprocessing as mp

        from dexfg_framework.registry import get_registry

        registry = get_registry()
        objects = [(c, i) for c in args.categories for i in list(registry.category(c).spec.split.test)[:args.instances]]
        with mp.get_context("spawn").Pool(args.workers) as pool:
            for cat, inst, sec in pool.imap_unordered(_setup_job, objects):
                print(f"setup {cat:12s} {str(inst):>4s} shape code {sec:6.1f} s  (elapsed {time.perf_counter() - t0:.0f} s)",
                      flush=True)
            t_setup = time.perf_counter() - t0
            for row, cat, n, sec in pool.imap_unordered(_synth_job, jobs):
                print(f"synth {row:22s} {cat:12s} {n} grasps {sec:7.1f} s  (elapsed {time.perf_counter() - t0:.0f} s)",
                      flush=True)
    t_synth = time.perf_counter() - t0
    from dexfg_framework.evaluate.metrics import EvalConfig
    from dexfg_framework.evaluate.report import evaluate_datasets, markdown_tables, summarise, write_report

    cfg = EvalConfig(contact_sides=args.contact_sides)
    folders = [folder for _, _, folder, *_ in jobs if (Path(folder) / "manifest.json").is_file()]
    t1 = time.perf_counter()
    results = evaluate_datasets(folders, cfg, args.workers)
    relabel = _row_relabels(out, args.rows)
    for r in results:
        r["method"] = relabel.get((r["method"], r["category"]), r["method"])
    print(f"eval  {len(results)} grasps in {time.perf_counter() - t1:.1f} s", flush=True)
    summary = summarise(results)
    summary["eval_config"] = cfg.as_dict()
    summary["setup"] = {"rows": args.rows, "categories": args.categories, "instances_per_category": args.instances,
                        "grasps_per_instance": args.grasps, "setup_seconds": round(t_setup, 1),
                        "synthesis_seconds": round(t_synth - t_setup, 1),
                        "total_seconds": round(time.perf_counter() - t0, 1)}
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    print(markdown_tables(summary))
    if args.report:
        lines = ["| method | categories | objects | grasps |", "|---|---|---|---|"]
        for m in summary["methods"]:
            rm = [r for r in results if r["method"] == m]
            lines.append(f"| {m} | {len({r['category'] for r in rm})} | {len({(r['category'], r['instance']) for r in rm})}"
                         f" | {len(rm)} |")
        masses = ("each category's mass from its category.yaml" if cfg.masses == "category"
                  else "solid, 1000 kg/m³ x volume")
        made = ("tables from the datasets and evaluations made before (cached), " if args.evaluate_only else
                f"setup (shape codes of the test instances) {t_setup / 60:.1f} min, "
                f"synthesis {(t_synth - t_setup) / 60:.1f} min, ")
        setup = (f"Setup: the held-out test instances of each category, {args.grasps} grasps per object and method "
                 f"(what each row holds is below). Command: `{command}` "
                 f"(`--rows`, `--instances`, `--quick` for a smaller run); this run: "
                 f"{made}"
                 f"{os.cpu_count()} CPU cores, {(time.perf_counter() - t0) / 60:.1f} min"
                 f"{' (--quick: one test instance per category)' if args.quick else ''}. Object masses: {masses}.\n\n" + "\n".join(lines) + "\n")
        labels = _row_labels(out, args.rows, summary, relabel)
        side, worse = (paper_side_by_side(summary, labels)  # rows the paper has (not only the extra rows)
                       if any(r in labels for r in (*PAPER_SR, *PAPER_VI)) else ("", []))
        contact, worse_contact = contact_consistency_table(summary, labels)
        side, worse = side + ("\n" + contact if contact else ""), worse + worse_contact
        if side:
            setup += ("\n" + side + "\n**Where ours is worse than the paper** (every cell above, computed from the "
                      "tables):\n\n" + "\n".join(f"- {w}" for w in worse) + "\n")
        setup += "\n### Object masses\n\n" + masses_table(args.categories) + "\n\n" + init_table(summary, labels)
        if args.intro:
            setup = args.intro + "\n\n" + setup
        write_report(summary, results, args.report, cfg, "DexFG paper benchmark (simulation)", setup)
    return 0


if __name__ == "__main__":
    sys.exit(main())
