"""DexFG-Net commands: ``dexfg train sampler|refine``, ``dexfg nets list`` and ``dexfg plan``."""
from __future__ import annotations

import json
import shlex
import sys
import time
from pathlib import Path

from dexfg_framework.cli.common import add_threads, apply_threads


def add_parser(sub, train_sub) -> None:
    from dexfg_framework.cli.common import int_at_least

    for kind, text in (("sampler", "the Variational Grasp Sampler (CVAE) of a hand"),
                       ("refine", "the Iterative Grasp RefineNet of a hand")):
        t = train_sub.add_parser(kind, help=f"train {text} on datasets from `dexfg synth`")
        t.add_argument("--hand", required=True)
        t.add_argument("--dataset", nargs="+", required=True, metavar="DIR",
                       help="dataset folders written by `dexfg synth` for this hand (training instances only)")
        t.add_argument("--out", help="weights file (default: ~/.local/share/dexfg/nets/HAND/KIND.safetensors, or "
                                     "the first folder of DEXFG_NETS)")
        t.add_argument("--steps", type=int_at_least(1), default=None)
        t.add_argument("--seed", type=int_at_least(0), default=None)
        add_threads(t)
        t.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                       help="any other training setting, e.g. w_synthesis=0.2 or net.latent=32 (repeatable)")
        t.add_argument("--no-resume", action="store_true", help="ignore an existing checkpoint and start again")
        t.add_argument("--force", action="store_true", help="overwrite an existing weights file")
        t.set_defaults(func=cmd_train, kind=kind)

    n = sub.add_parser("nets", help="DexFG-Net weights")
    ns = n.add_subparsers(dest="nets_command", required=True)
    ls = ns.add_parser("list", help="installed sampler and RefineNet weights, with their provenance")
    ls.add_argument("--json", action="store_true")
    ls.set_defaults(func=cmd_list)

    p = sub.add_parser("plan", help="functional grasps from a single-view point cloud (DexFG-Net)")
    p.add_argument("--points", required=True, help="the cloud (.ply from `dexfg scan`, .npy or .xyz; camera frame "
                                                    "unless its metadata says world and gives the camera pose)")
    p.add_argument("--category", required=True)
    p.add_argument("--hand", required=True)
    p.add_argument("--grasps", type=int_at_least(1), default=10)
    p.add_argument("--candidates", type=int_at_least(1), default=None,
                   help="grasps sampled and refined per grasp returned (default 4)")
    p.add_argument("--out", required=True, help="dataset folder (new) for the grasps and the completed mesh")
    p.add_argument("--sampler", help="sampler weights (default: the installed one for the hand and category)")
    p.add_argument("--refiner", help="RefineNet weights (default: the installed one)")
    p.add_argument("--refine-steps", type=int_at_least(0), default=None, help="RefineNet steps K (default 3)")
    p.add_argument("--no-sim-refine", action="store_true",
                   help="skip the MuJoCo attempt of each grasp on the completed object (synthesis's step 6)")
    p.add_argument("--iterations", type=int_at_least(0), default=None, help="shape completion steps (default 300)")
    p.add_argument("--seed", type=int_at_least(0), default=0)
    add_threads(p)
    p.add_argument("--render", action="store_true", help="a PNG of the best grasps under OUT/renders/")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_plan)


def cmd_train(args) -> int:
    from dexfg_framework.cli.common import registry, step_progress
    from dexfg_framework.cli.shape import _settings
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.nets.data import load_training_set
    from dexfg_framework.nets.train import config_for, train_network
    from dexfg_framework.nets.weights import default_out

    out = Path(args.out) if args.out else default_out(args.hand, args.kind)
    if out.suffix != ".safetensors":
        raise DexfgError(f"--out {out}: name the weights file *.safetensors")
    if out.is_dir():
        raise DexfgError(f"--out {out}: is a folder; give a .safetensors file name")
    if out.exists() and not args.force:
        raise DexfgError(f"{out} exists; pass --force to train again and overwrite it")
    cfg = config_for(args.kind, steps=args.steps, seed=args.seed, **_settings(args.set))
    apply_threads(args)
    reg = registry("categories")
    reg.hand(args.hand)
    data = load_training_set(args.hand, args.dataset, reg)
    print(f"{args.hand} {args.kind}: {data.grasps} grasps of {len(data.objects)} objects in "
          f"{len(data.categories)} categories ({', '.join(data.categories)})", file=sys.stderr)
    t0 = time.perf_counter()
    progress = step_progress(cfg.steps, lambda step, terms, rate: (
        f"{args.kind}: step {step}/{cfg.steps}  " + "  ".join(f"{k} {v:.4g}" for k, v in terms.items())
        + f"  {rate:.2f} steps/s"))

    command = "dexfg " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    path = train_network(args.kind, data, out, cfg, resume=not args.no_resume, progress=progress, command=command)
    print(file=sys.stderr)
    print(f"wrote {path}: {args.kind} for {args.hand}, {cfg.steps} steps in {time.perf_counter() - t0:.0f} s")
    return 0


def cmd_list(args) -> int:
    from dexfg_framework.cli.common import registry
    from dexfg_framework.nets.weights import installed

    rows = installed(registry("hands"))
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    if not rows:
        print("no DexFG-Net weights installed (train them with `dexfg train sampler` / `dexfg train refine`)")
        return 0
    for r in rows:
        if "problem" in r:
            print(f"{r['path']}: unusable: {r['problem']}")
            continue
        print(f"{r['kind']:<8}{r['hand']:<14}{len(r['categories']):>3} categories  {r['grasps'] or '?'} grasps  "
              f"{r['steps']} steps  {r['train_seconds']} s  made {r['made']}  ({r['where']}: {r['path']})")
        print(f"        command: {r['command']}")
    return 0


def cmd_plan(args) -> int:
    from dexfg_framework.cli.common import registry
    from dexfg_framework.objects.cloud import read_cloud
    from dexfg_framework.synth.dataset import WriterLock, check_output_folder

    config = {"planner": "dexfg-net", "grasps": args.grasps, "seed": args.seed, "candidates": args.candidates,
              "refine_steps": args.refine_steps, "iterations": args.iterations, "sim_refine": not args.no_sim_refine,
              "refine": not args.no_sim_refine}
    check_output_folder(args.out, {"category": args.category})
    lock = WriterLock(args.out).acquire()
    try:
        apply_threads(args)
        cloud = read_cloud(args.points)
        reg = registry("categories")
        from dexfg_framework.nets.plan import NetPlanner

        planner = NetPlanner(args.hand, args.category, reg, args.sampler, args.refiner)
    except BaseException:
        lock.abandon()
        raise
    from dexfg_framework.nets.plan import plan_cloud

    summary = plan_cloud(planner, cloud, args.out, lock, config, render=args.render)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        truth = f"; IoU {summary['iou']:.3f} against {summary['ground_truth']}" if "iou" in summary else ""
        print(f"{args.out}: {len(summary['grasps'])} grasps of {args.hand} on the completed {args.category} "
              f"(completion {summary['completion_seconds']:.1f} s, sampling and refinement "
              f"{summary['sampling_seconds']:.3f} s{truth})")
    return 0
