"""``dexfg contact`` (extract and render a demonstration's contact maps) and ``dexfg demo ...``."""
from __future__ import annotations

import json
from pathlib import Path

from dexfg_framework.cli.common import add_mesh_arguments, add_threads, apply_threads, meshes_of


def add_parser(sub) -> None:
    from dexfg_framework.cli.common import int_at_least

    c = sub.add_parser("contact", help="extract a demonstration's contact maps and render them")
    c.add_argument("--category", help="use this category's first demonstration")
    c.add_argument("--instance", help="carry the contact to this instance by contact diffusion (default: the "
                                      "demonstration's own)")
    c.add_argument("--demo", help="a demonstration file instead of the category's")
    add_mesh_arguments(c, what="carry the contact by contact diffusion to")
    c.add_argument("--out", help="PNG to write")
    c.add_argument("--save", help="write the contact maps to this .npz")
    c.add_argument("--json", action="store_true", help="print the per-segment counts as JSON")
    c.add_argument("--points", type=int_at_least(1), default=2048, help="object surface samples")
    c.add_argument("--contact-sides", choices=["facing", "both"], default="both",
                   help="which samples within 5 mm of the hand are contact points: facing (those the hand lies in "
                        "front of, not the far face of a thin part) or both (every one, default)")
    add_threads(c)
    c.set_defaults(func=cmd_contact)

    d = sub.add_parser("demo", help="author and inspect demonstrations")
    ds = d.add_subparsers(dest="demo_command", required=True)
    a = ds.add_parser("author", help="optimise a starting grasp so its targets touch their regions; save it")
    a.add_argument("start", help="a demo file with the starting wrist, joints and targets")
    a.add_argument("--out", required=True, help="demonstration file to write")
    a.add_argument("--steps", type=int_at_least(0), default=400)
    a.add_argument("--starts", type=int_at_least(1), default=6, help="perturbed starts optimised together")
    a.add_argument("--seed", type=int_at_least(0), default=0)
    a.add_argument("--render", help="also render the demo's contact maps to this PNG")
    a.set_defaults(func=cmd_author)
    v = ds.add_parser("show", help="render a demonstration's grasp from six sides")
    v.add_argument("demo", help="a demonstration file")
    v.add_argument("--out", required=True, help="PNG to write")
    v.set_defaults(func=cmd_show)


def _demo_for(args):
    from dexfg_framework.contact.demo import load_demo
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.registry import get_registry

    reg = get_registry()
    if args.demo:
        return load_demo(args.demo, reg)
    if not args.category:
        raise DexfgError("give --category C (its first demonstration) or --demo FILE")
    cat = reg.category(args.category)
    paths = cat.demo_paths()
    if not paths:
        raise DexfgError(f"category {cat.name!r} has no demonstrations (category.yaml demos: [])")
    return load_demo(paths[0], reg, category=cat)


def cmd_contact(args) -> int:
    from dexfg_framework.contact.extract import ContactParams, extract_contact
    from dexfg_framework.contact.render import render_contact
    from dexfg_framework.errors import DexfgError

    apply_threads(args)
    demo = _demo_for(args)
    if args.out and not args.out.lower().endswith(".png"):
        raise DexfgError(f"--out {args.out!r}: name the picture *.png")
    maps = extract_contact(demo.object, demo.hand, ContactParams(n_object_points=args.points, sides=args.contact_sides))
    obj, hand, how = demo.object, demo.hand, "demonstrated"
    if args.instance is not None and args.mesh:
        raise DexfgError("give --instance or --mesh, not both")
    if args.mesh or (args.instance is not None and demo.category.index_of(args.instance) != demo.object.index):
        from dexfg_framework.shape.correspond import Correspondence, diffuse_contact

        corr = Correspondence.for_category(demo.category)
        if args.mesh:
            obj = meshes_of(args, demo.category)[0]
        else:
            obj = demo.category.instance(args.instance)
        maps = diffuse_contact(maps, demo.object, obj, corr, n_points=args.points)
        hand, how = None, f"diffused from {demo.object.name}"
    summary = {"demo": str(demo.path), "object": obj.name, "hand": demo.hand.label, "contact": how,
               **maps.summary()}
    if args.save:
        maps.save(args.save)
    if args.out:
        render_contact(maps, obj, hand, args.out,
                       title=f"{obj.name} ({how}), {demo.spec.description or demo.spec.intent}")
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    print(f"{summary['object']} ({summary['demo']}): {summary['n_contact_points']} of "
          f"{summary['n_object_points']} object points in contact; hand points in contact "
          f"{summary['n_hand_contact_points']} of {summary['n_hand_points']}")
    for seg, n in summary["segment_counts"].items():
        print(f"  {seg:<20}{n:>6}")
    if args.out:
        print(f"wrote {args.out}")
    return 0


def cmd_author(args) -> int:
    from dexfg_framework.contact.author import AuthorConfig, author_grasp, wrist_to_pose
    from dexfg_framework.contact.demo import load_demo, save_demo
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.registry import get_registry
    from dexfg_framework.specs.demo import WristPose

    start = load_demo(args.start, get_registry())
    if start.hand_model is None or start.q is None or start.wrist is None:
        raise DexfgError(f"{args.start}: authoring needs a registered demonstrator hand, not a hand mesh")
    if not start.spec.targets:
        raise DexfgError(f"{args.start}: list targets (segment or anchor: region) to author a grasp")
    cfg = AuthorConfig(steps=args.steps, starts=args.starts, seed=args.seed)
    res = author_grasp(start.hand_model, start.object, dict(start.spec.targets), start.q, start.wrist, cfg)
    pos, quat = wrist_to_pose(res.wrist)
    joints = start.hand_model.to_canonical(res.q)
    record = {"steps": cfg.steps, "starts": cfg.starts, "seed": cfg.seed, "loss": round(res.loss, 6),
              "max_penetration_mm": round(res.max_penetration * 1000, 3),
              "object_in_hand_mm": round(res.object_in_hand * 1000, 3),
              "self_penetration": round(res.self_penetration, 6),
              "worst_target_mm": round(max(res.target_distance.values()) * 1000, 3),
              "start": str(Path(args.start).name)}
    spec = start.spec.model_copy(update={"wrist": WristPose(position=tuple(pos), quaternion_wxyz=tuple(quat)),
                                         "joints": joints, "authoring": record})
    out = save_demo(spec, args.out)
    print(f"wrote {out}: loss {res.loss:.4f}, deepest penetration {res.max_penetration * 1000:.2f} mm "
          f"(object into hand {res.object_in_hand * 1000:.2f} mm), "
          f"self-penetration {res.self_penetration:.4f}")
    for k, dist in res.target_distance.items():
        print(f"  {k:<24}-> {start.spec.targets[k]:<12}{dist * 1000:7.2f} mm")
    if args.render:
        from dexfg_framework.contact.extract import extract_contact
        from dexfg_framework.contact.render import render_contact

        demo = load_demo(out, get_registry())
        maps = extract_contact(demo.object, demo.hand)
        render_contact(maps, demo.object, demo.hand, args.render, title=f"{demo.object.name}: {spec.description}")
        print(f"wrote {args.render}")
    return 0


def cmd_show(args) -> int:
    from dexfg_framework.contact.demo import load_demo
    from dexfg_framework.registry import get_registry
    from dexfg_framework.contact.render import render_grasp_views
    from dexfg_framework.errors import DexfgError

    if not args.out.lower().endswith(".png"):
        raise DexfgError(f"--out {args.out!r}: name the picture *.png")
    demo = load_demo(args.demo, get_registry())
    render_grasp_views(demo.object, demo.hand, args.out,
                       title=f"{demo.object.name}, {demo.spec.description or demo.spec.intent}")
    print(f"wrote {args.out}")
    return 0
