"""``dexfg eval`` (the paper's metrics on grasp datasets) and ``dexfg planners list``."""
from __future__ import annotations

import json
import sys

from dexfg_framework.cli.common import add_threads


def add_parser(sub) -> None:
    from dexfg_framework.cli.common import int_at_least

    e = sub.add_parser("eval", help="evaluate grasp datasets: SR, eps-quality, OD, HRD, penetration, functionality")
    e.add_argument("folders", nargs="+", help="dataset folders (from dexfg synth)")
    e.add_argument("--json", action="store_true", help="print the summary as JSON")
    e.add_argument("--report", help="write a Markdown report here (with a CSV and PNG plots beside it)")
    e.add_argument("--workers", type=int_at_least(1), default=None, help="processes (default: the CPU count)")
    e.add_argument("--no-sim", action="store_true", help="skip the MuJoCo SR and OD simulations")
    e.add_argument("--masses", choices=["category", "solid"], default="category",
                   help="object masses in the SR and OD protocols: each category's real mass (category.yaml "
                        "mass:, default) or solid at 1000 kg/m3 (density x volume, the earlier setting)")
    e.add_argument("--contact-sides", choices=["facing", "both"], default="both",
                   help="functionality precision / recall: which object samples within 5 mm of a hand count, the "
                        "robot's and the demonstration's alike: facing (those the hand lies in front of) or both "
                        "(every one, default)")
    add_threads(e, per_worker=True)
    e.set_defaults(func=cmd_eval)

    p = sub.add_parser("planners", help="grasp planners (DexFG's and the baselines, plus plugins')")
    ps = p.add_subparsers(dest="planners_command", required=True)
    ls = ps.add_parser("list", help="installed planners")
    ls.set_defaults(func=cmd_planners)


def cmd_eval(args) -> int:
    from dataclasses import replace

    from tqdm import tqdm

    from dexfg_framework.errors import DexfgError
    from dexfg_framework.evaluate.metrics import EvalConfig
    from dexfg_framework.evaluate.report import evaluate_datasets, markdown_tables, summarise, write_report
    from dexfg_framework.cli.common import damaged_exit, print_problem
    from dexfg_framework.synth.dataset import GraspDataset

    cfg = EvalConfig(masses=args.masses, contact_sides=args.contact_sides)
    if args.no_sim:
        cfg = replace(cfg, simulate=False)
    datasets = [GraspDataset.open(f, on_problem=print_problem) for f in args.folders]  # all checked before any work
    total = sum(len(d) for d in datasets)
    with tqdm(total=total, desc="evaluating", unit="grasp", file=sys.stderr) as bar:
        results = evaluate_datasets(datasets, cfg, args.workers, progress=lambda r: bar.update(1),
                                     threads=args.threads or 1)
    if not results:
        raise DexfgError(f"{', '.join(args.folders)}: no grasp records to evaluate")
    summary = summarise(results)
    summary["eval_config"] = cfg.as_dict()
    if args.report:
        files = write_report(summary, results, args.report, cfg)
        print(f"report: {', '.join(str(p) for p in files)}", file=sys.stderr)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(markdown_tables(summary))
    return damaged_exit(datasets)


def cmd_planners(args) -> int:
    from dexfg_framework.cli.common import registry

    reg = registry("planners")
    for name, cls in reg.planners().items():
        print(f"{name:14s} {'uses the demo' if cls.uses_demo else 'demo-agnostic':14s} {cls.summary}  [{cls.__module__}]")
    return 0
