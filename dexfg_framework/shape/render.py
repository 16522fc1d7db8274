"""Pictures of a shape completion: the observed cloud, the completed mesh, the ground truth."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from dexfg_framework.viz import bounds, mesh_triangles, panel, save_figure, view_angles

_COMPLETION = (0.35, 0.6, 0.9)
_TRUTH = (0.85, 0.6, 0.3)


def render_completion(points: np.ndarray, completed: trimesh.Trimesh, truth: trimesh.Trimesh | None,
                      out: str | Path, camera: np.ndarray | None = None, title: str = "",
                      size: float = 4.0) -> Path:
    """Three views (one frame, ``camera`` (3,) the camera's position in it, default the origin): the
    (N, 3) cloud on the translucent completion seen from the camera, the completion from the other
    side, and the truth (orange) with the completion (blue) when it is known."""
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for

    tris = mesh_triangles(completed, edge=0.01)
    cols = np.tile(_COMPLETION, (len(tris), 1))
    all_tris = tris
    if truth is not None:
        t_tris = mesh_triangles(truth, edge=0.01)
        all_tris = np.concatenate([tris, t_tris])
    centre, half = bounds(all_tris, 1.05)
    elev, azim = view_angles((np.zeros(3) if camera is None else np.asarray(camera, float)) - centre)
    fig = plt.figure(figsize=(3 * size, size + 0.4), dpi=100)
    ax = panel(fig, 0, 3, "cloud on the completion", elev, azim, tris, cols, centre, half, alpha=0.35)
    ax.scatter(*points.T, s=0.5, c="k", depthshade=False, zorder=5)
    panel(fig, 1, 3, "completion, from behind", -elev, azim + 180, tris, cols, centre, half)
    if truth is not None:
        both = np.concatenate([np.tile(_COMPLETION, (len(tris), 1)), np.tile(_TRUTH, (len(t_tris), 1))])
        panel(fig, 2, 3, "truth (orange) and completion (blue)", 10.0, azim + 90, all_tris, both, centre, half,
              alpha=0.45)
    fig.suptitle(title, fontsize=10, y=0.99)
    fig.subplots_adjust(left=0, right=1, top=0.84, bottom=0.02, wspace=0)
    return save_figure(fig, out, dpi=100)


def render_alignment(placed: trimesh.Trimesh, template: trimesh.Trimesh, out: str | Path, title: str = "",
                     size: float = 3.0) -> Path:
    """A mesh placed in its category frame (blue) over the category template (orange), seen from the
    front (-y), the side (+x) and above, with the frame's axes (x red, y green, z blue)."""
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for

    a, b = mesh_triangles(placed, edge=0.01), mesh_triangles(template, edge=0.01)
    tris = np.concatenate([a, b])
    cols = np.concatenate([np.tile(_COMPLETION, (len(a), 1)), np.tile(_TRUTH, (len(b), 1))])
    centre, half = bounds(tris, 1.1)
    fig = plt.figure(figsize=(3 * size, size + 0.4), dpi=100)
    for k, (label, elev, azim) in enumerate((("front (-y)", 10.0, -90.0), ("side (+x)", 10.0, 0.0),
                                             ("above (+z)", 89.0, -90.0))):
        ax = panel(fig, k, 3, label, elev, azim, tris, cols, centre, half, alpha=0.45)
        for axis, colour in zip(np.eye(3), ("r", "g", "b")):
            ax.plot(*np.stack([np.zeros(3), axis * half * 0.8]).T, c=colour, lw=1.5)
    fig.suptitle(title, fontsize=10, y=0.99)
    fig.subplots_adjust(left=0, right=1, top=0.84, bottom=0.02, wspace=0)
    return save_figure(fig, out, dpi=100)
