"""Pictures of objects: the mesh shaded, keypoints as labelled red balls, regions tinted."""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import trimesh

from dexfg_framework.viz import bounds, mesh_triangles, panel, save_figure, view_angles

if TYPE_CHECKING:
    from dexfg_framework.objects.mesh import ObjectMesh
    from dexfg_framework.objects.scan import PartialScan

_REGION_COLOURS = [(0.95, 0.55, 0.15), (0.2, 0.6, 0.9), (0.3, 0.75, 0.3), (0.8, 0.3, 0.7), (0.9, 0.8, 0.2),
                   (0.5, 0.5, 0.9)]
_BASE = (0.78, 0.78, 0.80)


def _object_triangles(obj) -> tuple[np.ndarray, np.ndarray]:
    tris = mesh_triangles(obj.mesh, edge=0.008)
    cols = np.tile(_BASE, (len(tris), 1))
    centres = tris.mean(1)
    for k, region in enumerate(obj.regions.values()):
        cols[region.contains(centres)] = _REGION_COLOURS[k % len(_REGION_COLOURS)]
    return tris, cols


def render_object(obj: ObjectMesh, out: str | Path, title: str | None = None, size: float = 4.0) -> Path:
    """Render a generated object / ObjectMesh (``mesh``, ``keypoints``, ``regions``) from three sides."""
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for
    from matplotlib.patches import Patch

    tris, cols = _object_triangles(obj)
    kp = {k: np.asarray(v, dtype=float) for k, v in obj.keypoints.items()}
    if kp:
        ball = trimesh.creation.icosphere(subdivisions=1, radius=0.002)
        balls = (ball.vertices[None] + np.stack(list(kp.values()))[:, None])[:, ball.faces].reshape(-1, 3, 3)
        tris = np.concatenate([tris, balls])
        cols = np.concatenate([cols, np.tile((0.9, 0.0, 0.0), (len(balls), 1))])
    centre, half = bounds(tris, 1.1)
    views = [("front (-y)", 20, -90), ("side (+x)", 20, 0), ("top", 80, -90)]
    fig = plt.figure(figsize=(3 * size, size + 0.6), dpi=100)
    for k, (label, elev, azim) in enumerate(views):
        ax = panel(fig, k, len(views), label, elev, azim, tris, cols, centre, half)
        if k == 0:
            for name, p in kp.items():
                ax.text(*p, " " + name, fontsize=5, zorder=6)
    handles = [Patch(color=_REGION_COLOURS[k % len(_REGION_COLOURS)], label=n) for k, n in enumerate(obj.regions)]
    handles.append(Patch(color="red", label="keypoints"))
    fig.legend(handles=handles, loc="lower center", ncol=8, fontsize=7, frameon=False)
    ext = np.round(obj.mesh.extents * 100, 1)
    fig.suptitle(title or f"{ext[0]} x {ext[1]} x {ext[2]} cm", fontsize=10)
    fig.subplots_adjust(left=0, right=1, top=0.9, bottom=0.1, wspace=0)
    return save_figure(fig, out, dpi=100)


def render_scan(obj: ObjectMesh, scan: PartialScan, out: str | Path, title: str | None = None,
                size: float = 4.0) -> Path:
    """A partial scan beside its object: the depth image, then the cloud (blue, outliers red) over the
    translucent mesh seen from the camera and from 90 degrees to its side."""
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for
    import matplotlib.ticker  # lazy: plotting, only when a picture is asked for

    fig = plt.figure(figsize=(3 * size, size + 0.4), dpi=100)
    ax = fig.add_subplot(1, 3, 1)
    depth = np.full((scan.intrinsics.height, scan.intrinsics.width), np.nan)
    depth[scan.pixels[:, 1], scan.pixels[:, 0]] = scan.in_camera_frame()[:, 2]
    (u0, v0), (u1, v1) = scan.pixels.min(0) - 4, scan.pixels.max(0) + 5  # the object's part of the image
    image = ax.imshow(depth[max(v0, 0):v1, max(u0, 0):u1], cmap="viridis")
    bar = fig.colorbar(image, ax=ax, fraction=0.05, pad=0.02, label="depth (m)", orientation="horizontal")
    bar.ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.2f"))
    ax.set_title(f"depth image, cropped ({len(scan.points)} points)", fontsize=9)
    ax.set_axis_off()
    tris, cols = _object_triangles(obj)
    centre, half = bounds(tris, 1.05)
    elev, azim = view_angles(scan.camera_pose[:3, 3] - centre)
    pts = scan.in_object_frame()
    # from the camera the cloud covers the object; from the side it is a shell on the camera's side
    for k, (label, e, a) in enumerate([("from the camera", elev, azim),
                                       ("from the side (camera on the left)", 0.0, azim + 90)]):
        ax3 = panel(fig, k + 1, 3, label, e, a, tris, cols, centre, half, alpha=0.25)
        ax3.scatter(*pts[~scan.outlier].T, s=0.6, c="tab:blue", depthshade=False, zorder=5)
        ax3.scatter(*pts[scan.outlier].T, s=2.0, c="red", depthshade=False, zorder=6)
    fig.suptitle(title or "partial scan", fontsize=10)
    fig.subplots_adjust(left=0.02, right=0.98, top=0.88, bottom=0.12, wspace=0.05)
    return save_figure(fig, out, dpi=100)
