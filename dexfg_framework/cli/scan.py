"""``dexfg scan`` (a single-view partial point cloud of a category instance, from a virtual depth
camera) and ``dexfg complete`` (shape completion of such a cloud with the category's shape model)."""
from __future__ import annotations

import json
from pathlib import Path

from dexfg_framework.cli.common import add_threads, apply_threads


def add_parser(sub) -> None:
    from dexfg_framework.cli.common import float_in, int_at_least

    s = sub.add_parser("scan", help="a partial point cloud of an instance from a virtual depth camera")
    s.add_argument("--category", required=True)
    s.add_argument("--instance", default="0", help="instance name or index (default 0, the template)")
    s.add_argument("--view", type=int_at_least(0), default=0, help="which seeded view on the sphere (default 0)")
    s.add_argument("--seed", type=int_at_least(0), default=0)
    s.add_argument("--noise", type=float_in(0.0, 0.05), default=None, metavar="SIGMA",
                   help="depth noise standard deviation at 0.5 m, metres (default 0.001)")
    s.add_argument("--dropout", type=float_in(0.0, 1.0, high_open=True), default=None,
                   help="fraction of pixels dropped (default 0.02)")
    s.add_argument("--outliers", type=float_in(0.0, 1.0, high_open=True), default=None,
                   help="fraction of points moved along their ray (default 0.005)")
    s.add_argument("--clean", action="store_true", help="no noise, dropout or outliers")
    s.add_argument("--frame", choices=["camera", "world"], default="camera",
                   help="points in the camera frame (default) or the world (the object's canonical) frame")
    s.add_argument("--out", required=True, help="the cloud, a .ply file (the camera pose is in its header)")
    s.add_argument("--render", metavar="PNG", help="also a picture: depth image and cloud over the mesh")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=cmd_scan)

    c = sub.add_parser("complete", help="complete an object's shape from a single-view point cloud")
    c.add_argument("--points", required=True, help="the cloud: .ply (a `dexfg scan` file carries its camera), "
                                                    ".npy or .xyz; without a camera pose, the camera frame")
    c.add_argument("--category", required=True)
    c.add_argument("--out", required=True, help="the completed mesh (.ply, .obj, .stl or .off), in the cloud's frame")
    c.add_argument("--iterations", type=int_at_least(0), default=None, help="optimisation steps (default 300)")
    c.add_argument("--seed", type=int_at_least(0), default=0)
    add_threads(c)
    c.add_argument("--render", metavar="PNG", help="also a picture: cloud, completion and (when known) truth")
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=cmd_complete)


def cmd_scan(args) -> int:
    from dataclasses import asdict, replace

    from dexfg_framework.cli.common import registry
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.objects.cloud import write_cloud
    from dexfg_framework.objects.scan import SensorNoise, ViewSphere, scan_view

    out = Path(args.out)
    if out.suffix.lower() != ".ply":
        raise DexfgError(f"--out {out}: the cloud is written as PLY; give a file name ending in .ply")
    if out.is_dir():
        raise DexfgError(f"--out {out}: is a folder; give a .ply file name")
    noise = SensorNoise.clean() if args.clean else SensorNoise()
    for name, value in (("depth_sigma", args.noise), ("dropout", args.dropout), ("outliers", args.outliers)):
        if value is not None:
            noise = replace(noise, **{name: value})
    cat = registry("categories").category(args.category)
    index = cat.index_of(int(args.instance) if args.instance.isdigit() else args.instance)
    obj = cat.instance(index)
    sphere = ViewSphere()
    scan = scan_view(obj.mesh, args.view, args.seed, sphere, noise=noise, frame=args.frame)
    if len(scan.points) == 0:
        raise DexfgError(f"view {args.view} of {obj.name} sees nothing of the object")
    meta = {"frame": scan.frame, "camera_pose": scan.camera_pose.tolist(), "intrinsics": asdict(scan.intrinsics),
            "category": cat.name, "instance": obj.name, "instance_index": index, "view": args.view,
            "seed": args.seed, "noise": asdict(noise), "view_sphere": asdict(sphere),
            "note": "camera_pose: camera -> world (the object's canonical frame, metres); the object's "
                    "pose in the camera frame is its inverse"}
    write_cloud(out, scan.points, meta)
    if args.render:
        from dexfg_framework.objects.render import render_scan

        render_scan(obj, scan, args.render, title=f"{obj.name}, view {args.view} (seed {args.seed})")
    summary = {"out": str(out), "points": len(scan.points), "outliers": int(scan.outlier.sum()), **meta}
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{out}: {len(scan.points)} points of {obj.name} from view {args.view} ({scan.frame} frame)")
    return 0


_MESH_SUFFIXES = (".ply", ".obj", ".stl", ".off")


def cmd_complete(args) -> int:
    from dexfg_framework.atomic import atomic_path
    from dexfg_framework.cli.common import registry
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.objects.cloud import camera_frame_points, camera_pose_of, read_cloud
    from dexfg_framework.shape.complete import CompletionConfig, complete_shape
    from dexfg_framework.shape.evaluate import completion_metrics
    from dexfg_framework.shape.model import category_shape_model

    out = Path(args.out)
    if out.suffix.lower() not in _MESH_SUFFIXES:
        raise DexfgError(f"--out {out}: give a mesh file name ending in {', '.join(_MESH_SUFFIXES)}")
    if out.is_dir():
        raise DexfgError(f"--out {out}: is a folder; give a mesh file name")
    apply_threads(args)
    cloud = read_cloud(args.points)
    cat = registry("categories").category(args.category)
    model = category_shape_model(cat)
    # the fit works in the camera frame; a world-frame scan goes there and its result comes back
    camera = camera_pose_of(cloud)
    world = cloud.meta.get("frame") == "world"
    points, to_cloud_frame = camera_frame_points(cloud)
    cfg = CompletionConfig(seed=args.seed, **({"iterations": args.iterations} if args.iterations is not None else {}))
    result = complete_shape(points, model, cat.instance(0).mesh, cfg)
    mesh = result.mesh.copy()
    mesh.apply_transform(to_cloud_frame)
    with atomic_path(out, out.suffix) as tmp:
        mesh.export(tmp)
    summary = {"out": str(out), "frame": "world" if world else "camera", "category": cat.name,
               "points": len(cloud.points), "iterations": cfg.iterations, "vertices": len(mesh.vertices),
               "watertight": bool(mesh.is_watertight), "scale": result.scale,
               "seconds": {k: round(v, 3) for k, v in result.seconds.items()},
               "completion_seconds": round(result.seconds["total"], 3),
               "loss_first": result.history[0] if result.history else None,
               "loss_last": result.history[-1] if result.history else None}
    truth = _ground_truth(cloud.meta, cat, world, camera)
    if truth is not None:
        summary.update({k: round(v, 5) for k, v in completion_metrics(mesh, truth[1]).items()})
        summary["ground_truth"] = truth[0]
    if args.render:
        from dexfg_framework.shape.render import render_completion

        render_completion(cloud.points, mesh, None if truth is None else truth[1], args.render,
                          camera=to_cloud_frame[:3, 3], title=f"{cat.name}: completion" + (f" of {truth[0]}, IoU {summary['iou']:.2f}"
                                                             if truth is not None else ""))
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        extra = f", IoU {summary['iou']:.3f}, NCD {summary['ncd']:.4f} against {truth[0]}" if truth else ""
        print(f"{out}: completed {cat.name} from {len(cloud.points)} points in "
              f"{summary['completion_seconds']:.1f} s{extra}")
    return 0


def _ground_truth(meta: dict, cat, world: bool, camera):
    """(instance name, its mesh in the cloud's frame) when the cloud's metadata names an instance of
    this category, else None."""
    import numpy as np

    name = meta.get("instance")
    if meta.get("category") != cat.name or not isinstance(name, str) or name not in cat.instance_names:
        return None
    mesh = cat.instance(name).mesh.copy()
    if not world:
        if camera is None:
            return None
        mesh.apply_transform(np.linalg.inv(camera))
    return name, mesh
