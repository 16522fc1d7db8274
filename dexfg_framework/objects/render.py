"""Pictures of objects: the mesh shaded, keypoints as labelled red balls, regions tinted."""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import trimesh

from dexfg_framework.viz import bounds, mesh_triangles, panel, save_figure

if TYPE_CHECKING:
    from dexfg_framework.objects.mesh import ObjectMesh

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
