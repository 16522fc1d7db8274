"""``dexfg synth`` (functional grasp synthesis into a dataset), ``dexfg dataset show`` and ``repair``."""
from __future__ import annotations

import json
import sys
from typing import Any

from dexfg_framework.cli.common import add_mesh_arguments, add_threads, apply_threads, meshes_of


def add_parser(sub) -> None:
    from dexfg_framework.cli.common import int_at_least

    s = sub.add_parser("synth", help="synthesise functional grasps for a hand on a category's objects")
    s.add_argument("--hand", required=True)
    s.add_argument("--category", required=True)
    s.add_argument("--instances", nargs="+", help="instance names or indices (default: all)")
    s.add_argument("--objects", type=int_at_least(1), help="the first N instances")
    s.add_argument("--split", choices=["train", "test"], default=None,
                   help="only the category's training (or held-out test) instances")
    add_mesh_arguments(s, many=True, what="also (or, without --instances/--objects, only) synthesise on")
    s.add_argument("--seeds", type=int_at_least(1), default=None, help="grasps optimised together per object (default 5)")
    s.add_argument("--steps", type=int_at_least(0), default=None, help="optimisation steps (default 200)")
    s.add_argument("--planner", default=None,
                   help="grasp planner: dexfg (default), dexpilot, graspit, contactgrasp, or a plugin's")
    s.add_argument("--grasps", type=int_at_least(1), default=None, help="grasps kept per object (default 1)")
    s.add_argument("--init", choices=["mapping", "mean", "direct", "fingertip"], default=None)
    s.add_argument("--off", nargs="+", default=(), metavar="TERM",
                   help="loss terms (L_C, L_A, L_G, L_IP, L_SP) or weights set to 0 (ablations)")
    s.add_argument("--weight", nargs="+", default=(), metavar="NAME=VALUE",
                   help="loss weights by name (LossWeights), e.g. coverage=30 (each region covered by its segment)")
    s.add_argument("--paper-weights", action="store_true",
                   help="the paper's loss weights, without the category's own (synthesis.weights in its "
                        "category.yaml, e.g. the pen's gesture weight; `dexfg categories show C` lists them)")
    s.add_argument("--demo", default=None, metavar="NAME",
                   help="the category's demonstration to make the grasps from, by file name or its first part "
                        "(e.g. use); default: the one the category names for this hand (synthesis.demos in its "
                        "category.yaml), else its first")
    s.add_argument("--contact-sides", choices=["facing", "both"], default=None,
                   help="which object samples within 5 mm of the demonstrating hand are its contact points: "
                        "facing (those the hand lies in front of, not the far face of a thin wall or blade) "
                        "or both (every one; default)")
    s.add_argument("--no-refine", action="store_true", help="skip the MuJoCo refinement")
    s.add_argument("--refine-mode", choices=["reset", "approach"], default=None,
                   help="reset: the grasp placed and resolved by MuJoCo (default); approach: backed off, moved in, closed")
    s.add_argument("--close-deg", type=float, default=None,
                   help="after the refinement, close each finger onto the object by up to this many degrees, "
                        "stopping at contact (default 30; 0: no closing step, the paper's refinement)")
    s.add_argument("--refine-tolerance", type=float, default=None, metavar="MM",
                   help="hand-object penetration the refinement leaves where the optimisation put it, mm; only "
                        "deeper penetration is pushed out (default 0: all of it; the paper's refined grasps keep 9.4 mm)")
    s.add_argument("--reopen-untouched", action="store_true", default=None,
                   help="in the refinement's closing step, fingers whose links touch nothing go back to their "
                        "optimised joints instead of staying closed by --close-deg")
    s.add_argument("--free-finger-weight", type=float, default=None,
                   help="the mapping's weight for fingers that do not touch the object in the demonstration, "
                        "task vectors and joint goals alike (default 0.2; 1: the paper, every finger alike)")
    s.add_argument("--seed", type=int_at_least(0), default=None)
    s.add_argument("--render", action="store_true", help="a PNG per object under OUT/renders/")
    s.add_argument("--out", required=True, help="dataset folder (created, or resumed)")
    add_threads(s)
    s.add_argument("--executor", choices=["serial", "local", "ray"], default="serial",
                   help="where objects are synthesised: this process (default), --workers local processes, or "
                        "a Ray cluster (pip install 'dexfg-framework[ray]'); this process writes every record")
    s.add_argument("--workers", type=int_at_least(1), default=None,
                   help="worker processes (local) or CPUs of a Ray cluster started here (default: the cores)")
    s.add_argument("--address", default=None,
                   help="with --executor ray: a running cluster (auto, or HOST:PORT; default: start one here)")
    s.add_argument("--batch-objects", type=int_at_least(1), default=1,
                   help="objects whose grasps are optimised as one batch (default 1; the same records, faster "
                        "per grasp on larger batches: docs/benchmarks.md)")
    s.add_argument("--device", default="cpu",
                   help="where the optimisation runs: cpu (default), cuda or cuda:N (mapping and MuJoCo stay on the CPU)")
    s.set_defaults(func=cmd_synth)

    d = sub.add_parser("dataset", help="inspect grasp datasets")
    ds = d.add_subparsers(dest="dataset_command", required=True)
    v = ds.add_parser("show", help="summary of a dataset folder")
    v.add_argument("folder")
    v.add_argument("--json", action="store_true")
    v.set_defaults(func=cmd_show)
    r = ds.add_parser("repair", help="move damaged lines of a dataset's shards to quarantine files (takes the lock)")
    r.add_argument("folder")
    r.set_defaults(func=cmd_repair)
    formats = ["dexgraspnet", "bodex", "dexfg-authors"]  # synth.formats.FORMATS (not imported at start-up)
    e = ds.add_parser("export", help="write a dataset in DexGraspNet, BODex or the DexFG authors' format "
                                     "(frames: docs/datasets.md)")
    e.add_argument("folder")
    e.add_argument("--format", required=True, choices=formats)
    e.add_argument("--out", required=True, help="a new (or empty) folder")
    e.add_argument("--json", action="store_true")
    e.set_defaults(func=cmd_export)
    i = ds.add_parser("import", help="read DexGraspNet, BODex or DexFG-authors grasp files into a DexFG dataset "
                                     "that `dexfg eval` evaluates")
    i.add_argument("source", help="the folder of grasp files (.npy)")
    i.add_argument("--format", required=True, choices=formats)
    i.add_argument("--hand", required=True)
    i.add_argument("--category", required=True)
    i.add_argument("--out", required=True, help="dataset folder (created, or resumed)")
    i.set_defaults(func=cmd_import)


def cmd_synth(args) -> int:
    from dexfg_framework.cli.common import registry
    from dexfg_framework.synth.dataset import WriterLock, check_output_folder
    from dexfg_framework.synth.executors import check_executor
    from dexfg_framework.optim.losses import category_weights
    from dexfg_framework.synth.pipeline import config_with, instance_list, resolve_device, synthesize

    settings = dict(steps=args.steps, seeds=args.seeds, init=args.init, refine=not args.no_refine,
                    seed=args.seed, off=tuple(args.off), planner=args.planner, grasps=args.grasps,
                    refine_mode=args.refine_mode, weights=weight_arguments(args.weight),
                    close_deg=args.close_deg, free_finger_weight=args.free_finger_weight,
                    contact_sides=args.contact_sides, refine_tolerance_mm=args.refine_tolerance,
                    reopen_untouched=args.reopen_untouched)
    config_with(**settings)  # the arguments checked before anything else
    # --out first: a file, an uncreatable path, another run's dataset or a second writer is refused
    # before the registry, the hand and the category are loaded
    device = resolve_device(args.device)
    check_executor(args.executor, args.workers, args.address)
    check_output_folder(args.out, {"category": args.category})
    lock = WriterLock(args.out).acquire()
    try:
        apply_threads(args)
        reg = registry("categories")
        cat = reg.category(args.category)
        # the category's own weights under the command line's; the config (and its hash) is then final
        own = None if args.paper_weights else category_weights(cat, args.planner, args.hand)
        cfg = config_with(category_weights=own, demo=cat.demo_for(args.hand, args.demo), **settings)
        check_output_folder(args.out, {"category": args.category, "config_hash": cfg.hash()})
        reg.hand(args.hand)  # a clear error for an unknown hand before any work
        if args.planner:
            reg.planner(args.planner)
        idx = instance_list(cat, args.instances, args.objects, args.split)
        meshes = meshes_of(args, cat)
    except BaseException:
        lock.abandon()
        raise
    from tqdm import tqdm

    bar: dict[str, Any] = {"b": None}

    def progress(done: int, total: int, name: str) -> None:
        if bar["b"] is None:
            bar["b"] = tqdm(total=total, desc=f"{args.hand} on {cat.name}", unit="object", file=sys.stderr)
        bar["b"].n = done
        bar["b"].set_postfix_str(name)
        bar["b"].refresh()

    ds = synthesize(args.hand, cat.name, args.out, idx, cfg, render=args.render, registry=reg, progress=progress,
                    lock=lock, device=device, meshes=meshes, executor=args.executor, workers=args.workers,
                    address=args.address, threads=args.threads, batch_objects=args.batch_objects)
    if bar["b"] is not None:
        bar["b"].close()
    s = ds.summary()
    print(f"{args.out}: {s['records']} grasps of {s['hand']} on {s['category']} "
          f"({len(s['instances'])} instances, planner {cfg.planner}), mean {s['mean_seconds']} s per object")
    return 0


def cmd_show(args) -> int:
    from dexfg_framework.cli.common import damaged_exit, print_problem
    from dexfg_framework.synth.dataset import NOT_RECORDED, GraspDataset

    ds = GraspDataset.open(args.folder, on_problem=print_problem)
    s = ds.summary()
    if args.json:
        print(json.dumps(s, indent=2))
    else:
        print(f"{s['folder']}: {s['records']} grasps, hand {s['hand']}, category {s['category']}")
        print(f"  instances: {', '.join(s['instances'])}")
        print(f"  refined in MuJoCo: {s['refined']}; mean {s['mean_seconds']} s per object; "
              f"DexFG {s['framework_version']}, hand spec {str(s['hand_spec_hash'])[:12]}, "
              f"code {s['code'] or NOT_RECORDED}")
        if s["code_resumed"]:  # records from more than one version of the code
            print(f"  resumed by other code: {', '.join(s['code_resumed'])}")
            print("  records by code: " + ", ".join(f"{c} {n}" for c, n in s["records_by_code"].items()))
    return damaged_exit([ds])


def cmd_repair(args) -> int:
    from dexfg_framework.cli.common import print_problem
    from dexfg_framework.synth.dataset import GraspDataset, WriterLock, read_manifest

    manifest = read_manifest(args.folder)  # a folder that is not a dataset is refused, untouched
    with WriterLock(args.folder).acquire() as lock:
        ds = GraspDataset(args.folder, manifest, lock, on_problem=print_problem)
    print(f"{args.folder}: {len(ds)} records; {len(ds.quarantined)} damaged line(s) moved to quarantine")
    return 0


def cmd_export(args) -> int:
    from dexfg_framework.synth.formats import export_dataset

    res = export_dataset(args.folder, args.format, args.out)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"{args.folder} -> {res['out']}: {res['grasps']} grasps of {res['objects']} objects as {res['format']}")
    return 0


def cmd_import(args) -> int:
    from dexfg_framework.synth.formats import import_dataset

    ds = import_dataset(args.source, args.format, args.hand, args.category, args.out)
    print(f"{args.source} -> {args.out}: {len(ds)} grasps of {args.hand} on {args.category} from {args.format}")
    return 0


def weight_arguments(items) -> dict[str, float]:
    """``--weight NAME=VALUE ...`` as {name: value} (the names and values are checked by config_with)."""
    from dexfg_framework.errors import DexfgError

    out: dict[str, float] = {}
    for item in items:
        name, sep, value = item.partition("=")
        try:
            if not sep:
                raise ValueError
            out[name.strip()] = float(value)
        except ValueError:
            raise DexfgError(f"--weight {item!r}: give NAME=VALUE, e.g. coverage=30") from None
    return out
