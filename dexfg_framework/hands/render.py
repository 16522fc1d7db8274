"""Pictures of hands: collision geometry coloured by canonical segment, anchors in red.

Rendered with matplotlib (no display or OpenGL needed). The hand is drawn in its
palm frame, so every hand is seen the same way: fingers up, palm towards the
viewer in the first panel, thumb side in the second, from the fingertips in the third.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch
import trimesh

from dexfg_framework import canonical
from dexfg_framework.hands.geometry import render_mesh
from dexfg_framework.viz import bounds, panel, save_figure, to_plot

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel

_UNLABELLED = (0.85, 0.85, 0.85)


def hand_triangles(model: HandModel, q: torch.Tensor, wrist=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World triangles (F, 3, 3), RGB colours (F, 3) and canonical segment indices (F,; -1 none)
    of a hand in configuration ``q`` (1, Ja)."""
    with torch.no_grad():
        T = model.forward_kinematics(q.double(), wrist).numpy()[0]
    tris: list[np.ndarray] = []
    cols: list[np.ndarray] = []
    segs: list[np.ndarray] = []
    for s in model.shapes:
        m = render_mesh(s)
        Tw = T[model.link_names.index(s.link)] @ s.T_link_shape
        v = m.vertices @ Tw[:3, :3].T + Tw[:3, 3]
        tris.append(v[m.faces])
        seg = model.spec.segments.get(s.link) or ""
        cols.append(np.tile(np.asarray(canonical.SEGMENT_COLORS.get(seg, _UNLABELLED)), (len(m.faces), 1)))
        segs.append(np.full(len(m.faces), canonical.SEGMENT_INDEX.get(seg, -1)))
    return np.concatenate(tris), np.concatenate(cols), np.concatenate(segs)


def render_hand(model: HandModel, q: torch.Tensor, out: str | Path, title: str | None = None,
                show_anchors: bool = True, size: float = 4.0) -> Path:
    """Render a hand in configuration ``q`` (1, Ja) to a PNG with three views; returns the path."""
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for
    from matplotlib.patches import Patch

    tris, cols, _ = hand_triangles(model, q)
    if show_anchors and model.anchor_names:
        # anchors as small red balls among the hand's triangles, so they hide behind fingers
        with torch.no_grad():
            anchors = model.anchors(model.forward_kinematics(q.double())).numpy()[0]
        ball = trimesh.creation.icosphere(subdivisions=1, radius=0.0018)
        balls = (ball.vertices[None] + anchors[:, None])[:, ball.faces].reshape(-1, 3, 3)
        tris = np.concatenate([tris, balls])
        cols = np.concatenate([cols, np.tile((0.9, 0.0, 0.0), (len(balls), 1))])
    tris = to_plot(tris)
    centre, half = bounds(tris, 1.05)
    # camera directions in plot axes: palm side (-Y), thumb side (+X), from the fingertips (+Z)
    views = [("palm side", 15, -70), ("thumb side", 10, 10), ("from the fingertips", 70, -80)]
    fig = plt.figure(figsize=(3 * size, size + 0.6), dpi=100)
    for k, (label, elev, azim) in enumerate(views):
        panel(fig, k, len(views), label, elev, azim, tris, cols, centre, half)
    present = [s for s in canonical.SEGMENTS if s in set(model.spec.segments.values())]
    handles = [Patch(color=canonical.SEGMENT_COLORS[s], label=s) for s in present]
    if show_anchors:
        handles.append(Patch(color="red", label=f"anchors ({len(model.anchor_names)})"))
    fig.legend(handles=handles, loc="lower center", ncol=9, fontsize=6, frameon=False)
    fig.suptitle(title or f"{model.name}: {model.dof} DoF / {model.doa} DoA", fontsize=10)
    fig.subplots_adjust(left=0, right=1, top=0.9, bottom=0.12, wspace=0)
    return save_figure(fig, out, dpi=100)

def render_canonical_hand(model: HandModel, out: str | Path, size: float = 5.0) -> Path:
    """The canonical hand picture: segments in colour, every anchor labelled (palm and back views)."""
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for

    # fingers spread apart so that every label has room (joints not in the model are ignored)
    spread = {"index_mcp_abd": 0.3, "middle_mcp_abd": 0.08, "ring_mcp_abd": -0.15, "little_mcp_abd": -0.4}
    q = model.actuated_from_dict({k: v for k, v in spread.items() if k in model.actuated_joint_names},
                                 torch.float64)
    tris, cols, _ = hand_triangles(model, q)
    with torch.no_grad():
        anchors = model.anchors(model.forward_kinematics(q)).numpy()[0]
    tris, anchors_p = to_plot(tris), to_plot(anchors)
    centre, half = bounds(tris, 1.02)
    # palm view: tips, pads, palm anchors; back view (from the dorsal, radial side): radial and dorsal
    views = [("palm side: tips, pads, palm", 5, -90, lambda n: not n.endswith(("_radial", "_dorsal"))),
             ("back (dorsal): radial (left of each finger) and dorsal", 4, 90,
              lambda n: n.endswith(("_radial", "_dorsal")))]
    fig = plt.figure(figsize=(2 * size, size * 1.25), dpi=100)
    for k, (label, elev, azim, show) in enumerate(views):
        ax = panel(fig, k, len(views), label, elev, azim, tris, cols, centre, half, alpha=0.55)
        sel = [i for i, n in enumerate(model.anchor_names) if show(n)]
        ax.scatter(*anchors_p[sel].T, c="red", s=10, depthshade=False, zorder=5)
        for i in sel:
            name = model.anchor_names[i].replace("_proximal", "_prox").replace("_middle", "_mid")
            radial = name.endswith("_radial")
            ax.text(*anchors_p[i], (name + " ") if radial else (" " + name), fontsize=4.6, zorder=6,
                    ha="right" if radial else "left")
    fig.suptitle(f"The canonical hand ({model.name}): 17 segments, {len(model.anchor_names)} anchors, "
                 f"{model.dof} joints; palm frame x thumb side, y fingers, z out of the palm", fontsize=9)
    fig.subplots_adjust(left=0, right=1, top=0.93, bottom=0.0, wspace=0)
    return save_figure(fig, out, dpi=130)
