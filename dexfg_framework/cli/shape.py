"""``dexfg train shape`` (the category shape model) and ``dexfg correspond eval``."""
from __future__ import annotations

import json
import shlex
import sys
from pathlib import Path

from dexfg_framework.cli.common import add_mesh_arguments, add_threads, apply_threads, meshes_of


def add_parser(sub):
    """Add ``train`` (with ``train shape``) and ``correspond``; returns ``train``'s subparsers (the
    networks add theirs)."""
    from dexfg_framework.cli.common import int_at_least

    t = sub.add_parser("train", help="train models")
    ts = t.add_subparsers(dest="train_command", required=True)
    s = ts.add_parser("shape", help="train a category's shape model (deep implicit template)")
    s.add_argument("--category", required=True)
    s.add_argument("--out", help="weights file (default: the category's weights.shape_model, or "
                                 "CATEGORY_FOLDER/weights/shape_model.safetensors)")
    s.add_argument("--steps", type=int_at_least(1), default=None, help="training steps (default 1500)")
    s.add_argument("--seed", type=int_at_least(0), default=0)
    add_threads(s)
    s.add_argument("--checkpoint-every", type=int_at_least(1), default=None)
    s.add_argument("--w-warp", type=float, default=None,
                   help="weight of the point-wise warp regulariser (default: category.yaml shape_training, else 0.05)")
    s.add_argument("--warp-prior", choices=["box", "identity", "registration"], default=None,
                   help="what that regulariser pulls the warp towards: box alignment, no warp, or a non-rigid "
                        "registration onto the template instance (default: category.yaml, else box)")
    s.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="any other training setting, e.g. w_pair=0.1 or samples.far_sigma=0.015 (repeatable)")
    s.add_argument("--no-resume", action="store_true", help="ignore an existing checkpoint and start again")
    s.add_argument("--force", action="store_true", help="overwrite an existing weights file")
    s.set_defaults(func=cmd_train_shape)

    c = sub.add_parser("correspond", help="dense shape correspondence")
    cs = c.add_subparsers(dest="correspond_command", required=True)
    e = cs.add_parser("eval", help="PCK of keypoint transfer to the held-out test instances, beside a baseline")
    e.add_argument("--category", required=True)
    e.add_argument("--weights", help="a shape model file instead of the category's")
    e.add_argument("--json", action="store_true")
    add_threads(e)
    e.set_defaults(func=cmd_eval)
    m = cs.add_parser("map", help="carry the category template's keypoints onto a mesh file (its code is inferred)")
    m.add_argument("--category", required=True)
    add_mesh_arguments(m, what="map onto")
    m.add_argument("--json", action="store_true")
    add_threads(m)
    m.set_defaults(func=cmd_map)
    return ts


def cmd_train_shape(args) -> int:
    from dexfg_framework.cli.common import registry, step_progress
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.shape.train import train_config_for, train_shape_model

    apply_threads(args)
    cat = registry("categories").category(args.category)
    out = Path(args.out) if args.out else (cat.weights_path("shape_model")
                                           or cat.folder / "weights" / "shape_model.safetensors")
    if out.suffix != ".safetensors":
        raise DexfgError(f"--out {out}: name the weights file *.safetensors")
    if out.exists() and not args.force:
        raise DexfgError(f"{out} exists; pass --force to train again and overwrite it")
    cfg = train_config_for(cat, steps=args.steps, seed=args.seed, checkpoint_every=args.checkpoint_every,
                           w_warp=args.w_warp, warp_prior=args.warp_prior, **_settings(args.set))
    progress = step_progress(cfg.steps, lambda step, terms, rate: (
        f"{cat.name}: step {step}/{cfg.steps}  sdf L1 {terms['sdf']:.5f}  total {terms['total']:.5f}  "
        f"{rate:.1f} steps/s"))

    command = "dexfg " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    model = train_shape_model(cat, out, cfg, resume=not args.no_resume, progress=progress, command=command)
    print(file=sys.stderr)
    print(f"wrote {out}: {len(model.instances)} training shapes, {cfg.steps} steps, "
          f"{model.info['train_seconds']} s, final SDF L1 {model.info['final_sdf_l1']} (normalised)")
    if cat.weights_path("shape_model") is None or cat.weights_path("shape_model").resolve() != out.resolve():
        print(f"to use it, add to {cat.folder / 'category.yaml'}:  weights: {{shape_model: "
              f"{out.relative_to(cat.folder) if out.is_relative_to(cat.folder) else out}}}")
    return 0


def _settings(pairs: list[str]) -> dict:
    """``--set NAME=VALUE`` pairs -> a nested mapping (``samples.far_sigma=0.01`` -> {samples: {...}})."""
    import yaml

    from dexfg_framework.errors import DexfgError

    out: dict = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise DexfgError(f"--set {pair!r}: expected NAME=VALUE, e.g. w_pair=0.1")
        *parents, leaf = name.split(".")
        node = out
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = yaml.safe_load(value)
    return out


def cmd_eval(args) -> int:
    from dexfg_framework.cli.common import registry
    from dexfg_framework.shape.correspond import Correspondence
    from dexfg_framework.shape.evaluate import evaluate_keypoints
    from dexfg_framework.shape.model import ShapeModel

    apply_threads(args)
    cat = registry("categories").category(args.category)
    corr = (Correspondence(ShapeModel.load(args.weights), template=cat.instance(0))
            if args.weights else Correspondence.for_category(cat))
    res = evaluate_keypoints(cat, corr)
    if args.json:
        print(json.dumps(res, indent=2))
        return 0
    b = res["baseline"]
    print(f"{cat.name}: {res['n_keypoints']} keypoints on {len(res['instances'])} test instances "
          f"({', '.join(res['instances'])})")
    print(f"  {'method':<28}{'PCK@0.01':>10}{'PCK@0.02':>10}")
    print(f"  {'template correspondence':<28}{res['pck_0.01']:>10.3f}{res['pck_0.02']:>10.3f}")
    print(f"  {'bounding-box baseline':<28}{b['pck_0.01']:>10.3f}{b['pck_0.02']:>10.3f}")
    rb = res["registration_baseline"]
    print(f"  {'registration alone':<28}{rb['pck_0.01']:>10.3f}{rb['pck_0.02']:>10.3f}")
    for k, v in res["per_keypoint"].items():
        print(f"  {k:<28}mean error {v:.4f} of the diagonal")
    return 0


def cmd_map(args) -> int:
    import numpy as np

    from dexfg_framework.cli.common import registry
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.shape.correspond import Correspondence

    apply_threads(args)
    if not args.mesh:
        raise DexfgError("give --mesh FILE: the mesh to map the template's keypoints onto")
    cat = registry("categories").category(args.category)
    obj = meshes_of(args, cat)[0]
    corr = Correspondence.for_category(cat)
    src = cat.instance(0)
    names = [k for k in cat.spec.keypoints if k in src.keypoints]
    mapped = corr.map_points(src, np.stack([src.keypoints[k] for k in names]), obj) if names else np.zeros((0, 3))
    res = {"category": cat.name, "mesh": obj.source["source"], "object": obj.name, "sha256": obj.source["sha256"],
           "extents_m": [round(float(v), 5) for v in obj.mesh.extents], "template": src.name,
           "code_norm": round(float(corr.code(obj).norm()), 4),
           "keypoints": {k: [round(float(v), 5) for v in p] for k, p in zip(names, mapped)}}
    if args.json:
        print(json.dumps(res, indent=2))
        return 0
    print(f"{obj.name} ({res['mesh']}): {len(names)} keypoints of {src.name} carried onto it "
          f"(shape code norm {res['code_norm']})")
    for k, p in res["keypoints"].items():
        print(f"  {k:<24}{p}")
    return 0
