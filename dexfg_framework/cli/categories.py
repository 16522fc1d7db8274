"""``dexfg categories list | show | check | align``."""
from __future__ import annotations

import json

from dexfg_framework.cli.common import add_threads, apply_threads, registry, report_check


def add_parser(sub) -> None:
    p = sub.add_parser("categories", help="installed object categories")
    cs = p.add_subparsers(dest="categories_command", required=True)
    ls = cs.add_parser("list", help="list installed categories")
    ls.add_argument("--json", action="store_true")
    ls.set_defaults(func=cmd_list)
    sh = cs.add_parser("show", help="details of one category")
    sh.add_argument("name")
    sh.add_argument("--json", action="store_true")
    sh.add_argument("--render", metavar="PNG", help="also render an instance (see --instance)")
    sh.add_argument("--instance", default="0")
    sh.set_defaults(func=cmd_show)
    al = cs.add_parser("align", help="bring a mesh file into a category's frame (unit, rotation, position found "
                                     "by the category's shape model) and write it")
    al.add_argument("file", help="a mesh file (OBJ/STL/PLY/GLB/OFF) in any pose, in m, mm, cm or inches")
    al.add_argument("--category", required=True)
    al.add_argument("--out", required=True, help="the placed mesh (.ply, .obj, .stl)")
    al.add_argument("--render", metavar="PNG", help="also a picture of it over the category template")
    al.add_argument("--json", action="store_true")
    add_threads(al)
    al.set_defaults(func=cmd_align)
    ck = cs.add_parser("check", help="validate a category folder (and build every instance)")
    ck.add_argument("path")
    ck.set_defaults(func=cmd_check)


def _registry():
    return registry('categories')


def _summary(cat) -> dict:
    return {
        "name": cat.name,
        "description": cat.spec.description,
        "instances": cat.n_instances,
        "test_instances": len(cat.test_indices),
        "extra_instances": len(cat.extra_indices),
        "keypoints": list(cat.spec.keypoints),
        "regions": list(cat.spec.regions),
        "demos": [str(p.relative_to(cat.folder)) if p.is_relative_to(cat.folder) else str(p) for p in cat.demo_paths()],
        "added_instances": [{"name": m.name, "package": package, "file": str(folder / m.file)}
                            for folder, m, package in cat.added],
        "generator": cat.spec.generator.name if cat.spec.generator else None,
        "source": cat.source,
        "folder": str(cat.folder),
    }


def cmd_list(args) -> int:
    rows = [_summary(c) for c in _registry().categories().values()]
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print(f"{'name':<16}{'inst':>5}{'test':>5}{'kp':>4}  {'regions':<40}{'demos':>6}  source")
    for r in rows:
        print(f"{r['name']:<16}{r['instances']:>5}{r['test_instances']:>5}{len(r['keypoints']):>4}  "
              f"{','.join(r['regions']):<40}{len(r['demos']):>6}  {r['source']}")
    return 0


def cmd_show(args) -> int:
    cat = _registry().category(args.name)
    info = _summary(cat)
    info["test_indices"] = cat.test_indices
    info["instance_names"] = cat.instance_names
    info["canonical_frame"] = cat.spec.canonical_frame.model_dump()
    info["symmetry_axis"] = cat.spec.symmetry_axis
    obj = cat.instance(args.instance)
    info["shown_instance"] = {"name": obj.name, "extents_m": obj.mesh.extents.round(4).tolist(),
                              "watertight": bool(obj.mesh.is_watertight), "faces": int(len(obj.mesh.faces)),
                              "params": {k: round(v, 5) for k, v in obj.params.items()}}
    weights = {}
    for kind in cat.spec.weights:
        path = cat.weights_path(kind)
        entry: dict[str, object] = {"file": str(path)}
        if kind == "shape_model" and path is not None and path.is_file():
            from dexfg_framework.shape.model import ShapeModel

            made = ShapeModel.load(path).info
            entry.update({k: made.get(k) for k in ("command", "seed", "steps", "train_seconds", "threads",
                                                   "final_sdf_l1", "made", "torch")})
        weights[kind] = entry
    info["weights"] = weights
    info["shape_training"] = dict(cat.spec.shape_training)
    info["synthesis"] = cat.spec.synthesis.model_dump() if cat.spec.synthesis else None
    if args.render:
        from dexfg_framework.objects.render import render_object

        render_object(obj, args.render, title=f"{obj.name}")
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    print(f"{cat.name}: {cat.spec.description}")
    print(f"  source: {cat.source}  folder: {cat.folder}")
    extra = (f"; {len(cat.extra_indices)} more for grasp datasets ({cat.instance_name(cat.extra_indices[0])} on)"
             if cat.extra_indices else "")
    print(f"  {cat.n_instances} instances ({info['generator'] or 'mesh files'}); test: {cat.test_indices}{extra}")
    f = cat.spec.canonical_frame
    print(f"  canonical frame: origin at {f.origin}, up {f.up}, functional {f.functional}; "
          f"symmetry axis {cat.spec.symmetry_axis}")
    print(f"  keypoints: {', '.join(cat.spec.keypoints)}")
    print(f"  regions: {', '.join(cat.spec.regions)}")
    print(f"  demos: {', '.join(cat.spec.demos) or '(none)'}")
    s = info["shown_instance"]
    print(f"  {s['name']}: {s['extents_m']} m, {s['faces']} faces, watertight {s['watertight']}")
    for kind, w in weights.items():
        made_by = f": `{w.get('command')}`, seed {w.get('seed')}, {w.get('steps')} steps, {w.get('train_seconds')} s " \
                  f"({w.get('threads')} threads, {w.get('made')})" if w.get("command") else ""
        print(f"  weights.{kind}: {w['file']}{made_by}")
    if info["shape_training"]:
        print(f"  shape_training: {info['shape_training']}")
    if info["synthesis"]:
        if info["synthesis"]["weights"]:
            print(f"  synthesis.weights (over the paper's; `dexfg synth --paper-weights` leaves them out): "
                  f"{info['synthesis']['weights']}")
        for hand, weights in info["synthesis"]["hands"].items():
            print(f"  synthesis.hands.{hand} (over the paper's and the category's, for {hand} only; "
                  f"`--paper-weights` leaves them out): {weights}")
    if args.render:
        print(f"  wrote {args.render}")
    return 0


def cmd_check(args) -> int:
    from dexfg_framework.registry import get_registry
    from dexfg_framework.registry.category_checks import check_category

    return report_check(args.path, check_category(args.path, get_registry()))


def cmd_align(args) -> int:
    from pathlib import Path

    from dexfg_framework.atomic import atomic_path
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.shape.canonicalise import auto_mesh_instance
    from dexfg_framework.shape.render import render_alignment

    apply_threads(args)
    out = Path(args.out)
    if out.suffix.lower() not in (".ply", ".obj", ".stl"):
        raise DexfgError(f"--out {out}: name the placed mesh *.ply, *.obj or *.stl")
    if args.render and not args.render.lower().endswith(".png"):
        raise DexfgError(f"--render {args.render!r}: name the picture *.png")
    cat = _registry().category(args.category)
    obj, found = auto_mesh_instance(args.file, cat)
    with atomic_path(out, out.suffix) as tmp:
        obj.mesh.export(tmp)
    found = {"file": args.file, "out": str(out), "object": obj.name, **found}
    if args.render:
        p = found["placement"]
        render_alignment(obj.mesh, cat.instance(0).mesh, args.render,
                         title=f"{Path(args.file).name} in the {cat.name} frame (blue) over {cat.instance(0).name} "
                               f"(orange): unit {found['unit']}, residual {p['residual_mm']} mm")
        found["render"] = args.render
    if args.json:
        print(json.dumps(found, indent=2))
        return 0
    p = found["placement"]
    print(f"{args.file} -> {out}: unit {found['unit']}, scale {p['scale']}, rpy {p['rpy']} rad, xyz {p['xyz']} m; "
          f"signed-distance residual {p['residual_mm']} mm over {found['starts']} starts")
    r = found.get("runner_up")
    if r:
        print(f"  runner-up: residual {r['residual_mm']} mm, {r['angle_to_best_deg']} deg away")
    return 0
