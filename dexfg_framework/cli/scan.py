"""``dexfg scan``: a single-view partial point cloud of a category instance (a virtual depth camera)."""
from __future__ import annotations

import json
from pathlib import Path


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
