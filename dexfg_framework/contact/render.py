"""Pictures of demonstrations and contact maps.

Panels: the grasp (hand segments in colour on the grey object), the object contact map
Omega_O (colour map on the object surface) and the knuckle-level map (contact points in the
colour of the segment touching them), each seen from the side the contact faces.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial import cKDTree

from dexfg_framework import canonical
from dexfg_framework.viz import bounds, mesh_triangles, panel, save_figure, view_angles

if TYPE_CHECKING:
    from dexfg_framework.contact.extract import ContactMaps
    from dexfg_framework.contact.posed_hand import PosedHand
    from dexfg_framework.objects.mesh import ObjectMesh

_OBJECT = (0.80, 0.80, 0.82)
_UNLABELLED = (0.85, 0.85, 0.85)


def _fibonacci_directions(n: int) -> np.ndarray:
    """(n, 3) unit vectors spread evenly over the sphere."""
    i = np.arange(n) + 0.5
    z = 1 - 2 * i / n
    phi = np.pi * (1 + 5 ** 0.5) * i
    r = np.sqrt(1 - z ** 2)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], 1)


def _contact_camera(maps) -> tuple[float, float]:
    """Elevation and azimuth of the direction that sees the most contact of ContactMaps (contact-weighted
    facing normals), a little above."""
    weight = maps.object_contact if maps.object_in_contact.any() else np.ones(len(maps.object_points))
    dirs = _fibonacci_directions(64)
    score = (weight[:, None] * np.clip(maps.object_normals @ dirs.T, 0, None)).sum(0)
    return view_angles(dirs[int(np.argmax(score))] + np.array([0.0, 0.0, 0.2]))


def _hand_faces(hand):
    cols = np.array([canonical.SEGMENT_COLORS[canonical.SEGMENTS[s]] if s >= 0 else _UNLABELLED
                     for s in hand.triangle_segment])
    return hand.triangles, cols


def render_contact(maps: ContactMaps, obj: ObjectMesh, hand: PosedHand, out: str | Path, title: str = "",
                   size: float = 4.0) -> Path:
    """Render demo + contact map + knuckle-level map of ``maps`` (ContactMaps) to a PNG.

    With ``hand`` None (maps diffused to another instance, where no hand was posed) the
    panels are the contact map and the knuckle-level map from the contact side and the far side.
    """
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for
    from matplotlib.patches import Patch

    obj_tris = mesh_triangles(obj.mesh)
    centres = obj_tris.mean(1)
    _, nearest = cKDTree(maps.object_points).query(centres)
    elev, azim = _contact_camera(maps)

    contact_cols = matplotlib.colormaps["inferno"](0.15 + 0.85 * maps.object_contact[nearest])[:, :3]
    seg = maps.object_segment[nearest]
    knuckle_cols = np.array([canonical.SEGMENT_COLORS[canonical.SEGMENTS[s]] if s >= 0 else _OBJECT for s in seg])
    c_obj, h_obj = bounds(obj_tris, 1.05)
    if hand is None:
        fig = plt.figure(figsize=(3 * size, size + 0.8), dpi=100)
        panel(fig, 0, 3, "contact map $\\Omega_O$", elev, azim, obj_tris, contact_cols, c_obj, h_obj, zoom=1.3)
        panel(fig, 1, 3, "knuckle-level contact map", elev, azim, obj_tris, knuckle_cols, c_obj, h_obj, zoom=1.3)
        panel(fig, 2, 3, "knuckle-level, far side", elev, azim + 180.0, obj_tris, knuckle_cols, c_obj, h_obj,
              zoom=1.3)
    else:
        hand_tris, hand_cols = _hand_faces(hand) if hand.triangles is not None else (np.zeros((0, 3, 3)),
                                                                                     np.zeros((0, 3)))
        scene = np.concatenate([obj_tris, hand_tris])
        scene_cols = np.concatenate([np.tile(_OBJECT, (len(obj_tris), 1)), hand_cols])
        c_scene, h_scene = bounds(scene, 1.05)
        fig = plt.figure(figsize=(4 * size, size + 0.8), dpi=100)
        # the grasp from 55 degrees round, so the hand does not hide the object, and from the far side
        panel(fig, 0, 4, "demonstration", max(elev, 20.0), azim - 55.0, scene, scene_cols, c_scene, h_scene,
              zoom=1.3)
        panel(fig, 1, 4, "demonstration, far side", max(elev, 20.0), azim + 125.0, scene, scene_cols, c_scene,
              h_scene, zoom=1.3)
        panel(fig, 2, 4, "contact map $\\Omega_O$", elev, azim, obj_tris, contact_cols, c_obj, h_obj, zoom=1.3)
        panel(fig, 3, 4, "knuckle-level contact map", elev, azim, obj_tris, knuckle_cols, c_obj, h_obj, zoom=1.3)
    counts = maps.segment_counts()
    handles = [Patch(color=canonical.SEGMENT_COLORS[s], label=f"{s} ({n})") for s, n in counts.items()]
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=8, fontsize=7, frameon=False)
    fig.suptitle(title or f"{obj.name}: {int(maps.object_in_contact.sum())} of {len(maps.object_points)} object "
                 f"points in contact", fontsize=10)
    fig.subplots_adjust(left=0, right=1, top=0.9, bottom=0.12, wspace=0)
    return save_figure(fig, out, dpi=100)


def render_grasp_views(obj: ObjectMesh, hand: PosedHand, out: str | Path, title: str = "", size: float = 3.2,
                       views: tuple[tuple[float, float], ...] = ((20, -90), (20, 0), (20, 90), (20, 180), (85, -90),
                                                                 (-60, -90))) -> Path:
    """Render the posed hand on the object from several (elevation, azimuth) cameras to one PNG.

    Object frame axes are drawn as plot axes (x right at azimuth -90, z up), so the same
    views serve every category; the object is drawn half-transparent-grey, the hand in segment colours.
    """
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for
    from matplotlib.patches import Patch

    obj_tris = mesh_triangles(obj.mesh)
    hand_tris, hand_cols = _hand_faces(hand) if hand.triangles is not None else (np.zeros((0, 3, 3)), np.zeros((0, 3)))
    scene = np.concatenate([obj_tris, hand_tris])
    cols = np.concatenate([np.tile(_OBJECT, (len(obj_tris), 1)), hand_cols])
    centre, half = bounds(scene, 1.02)
    rows = 2 if len(views) > 3 else 1
    per_row = -(-len(views) // rows)
    fig = plt.figure(figsize=(per_row * size, rows * size + 0.7), dpi=100)
    for k, (elev, azim) in enumerate(views):
        panel(fig, k, len(views), f"elev {elev:.0f}, azim {azim:.0f}", elev, azim, scene, cols, centre, half,
              zoom=1.25, rows=rows)
    present = sorted({int(s) for s in np.asarray(hand.triangle_segment) if s >= 0}) if hand.triangles is not None else []
    handles = [Patch(color=canonical.SEGMENT_COLORS[canonical.SEGMENTS[s]], label=canonical.SEGMENTS[s])
               for s in present]
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=9, fontsize=6, frameon=False)
    fig.suptitle(title or obj.name, fontsize=9)
    fig.subplots_adjust(left=0, right=1, top=0.93, bottom=0.07, wspace=0, hspace=0.05)
    return save_figure(fig, out, dpi=100)


def render_knuckle_maps(items: list[tuple[str, ContactMaps, ObjectMesh]], out: str | Path, title: str = "",
                        size: float = 3.2) -> Path:
    """Knuckle-level contact maps of several objects side by side, seen from one direction.

    ``items``: (label, ContactMaps, ObjectMesh) per panel, the first (the demonstrated one)
    choosing the camera; used to show a demonstration diffused across a category.
    """
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for
    from matplotlib.patches import Patch

    elev, azim = _contact_camera(items[0][1])
    fig = plt.figure(figsize=(len(items) * size, size + 0.9), dpi=100)
    present: set[int] = set()
    for k, (label, maps, obj) in enumerate(items):
        tris = mesh_triangles(obj.mesh)
        _, nearest = cKDTree(maps.object_points).query(tris.mean(1))
        seg = maps.object_segment[nearest]
        present |= {int(s) for s in np.unique(seg) if s >= 0}
        cols = np.array([canonical.SEGMENT_COLORS[canonical.SEGMENTS[s]] if s >= 0 else _OBJECT for s in seg])
        c, h = bounds(tris, 1.05)
        panel(fig, k, len(items), label, elev, azim, tris, cols, c, h, zoom=1.3)
    handles = [Patch(color=canonical.SEGMENT_COLORS[canonical.SEGMENTS[s]], label=canonical.SEGMENTS[s])
               for s in sorted(present)]
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=8, fontsize=7, frameon=False)
    fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(left=0, right=1, top=0.88, bottom=0.14, wspace=0)
    return save_figure(fig, out, dpi=100)


def render_grasp_grid(items: list[tuple[str, ObjectMesh, PosedHand]], out: str | Path, title: str = "",
                      views: tuple[tuple[float, float], ...] = ((25, -60), (25, 120)), size: float = 2.6,
                      dpi: int = 80) -> Path:
    """Several grasps side by side (columns), each from the same ``views`` (rows).

    ``items``: (label, ObjectMesh, PosedHand) per column.
    """
    import matplotlib  # lazy: plotting, only when a picture is asked for

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for

    n, rows = len(items), len(views)
    fig = plt.figure(figsize=(n * size, rows * size + 0.5), dpi=dpi)
    for col, (label, obj, hand) in enumerate(items):
        obj_tris = mesh_triangles(obj.mesh, max_faces=6000, edge=0.01)
        hand_tris, hand_cols = _hand_faces(hand)
        scene = np.concatenate([obj_tris, hand_tris])
        cols = np.concatenate([np.tile(_OBJECT, (len(obj_tris), 1)), hand_cols])
        centre, half = bounds(scene, 1.02)
        for r, (elev, azim) in enumerate(views):
            ax = panel(fig, r * n + col, rows * n, label if r == 0 else "", elev, azim, scene, cols, centre, half,
                       zoom=1.3, rows=rows)
            ax.title.set_fontsize(8)
    fig.suptitle(title, fontsize=9)
    fig.subplots_adjust(left=0, right=1, top=0.9, bottom=0, wspace=0, hspace=0)
    return save_figure(fig, out, dpi=dpi)
