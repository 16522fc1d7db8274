"""Shared plotting helpers: shaded triangle panels with matplotlib (no display or OpenGL needed)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from dexfg_framework.atomic import atomic_path


def to_plot(p: np.ndarray) -> np.ndarray:
    """Palm frame (x thumb, y fingers, z palmar) -> plot axes: fingers up (+Z), palm towards -Y."""
    # a camera at azimuth -90 (on -Y) then sees the palm with the thumb on the right
    return np.stack([p[..., 0], -p[..., 2], p[..., 1]], -1)


def view_angles(direction: np.ndarray) -> tuple[float, float]:
    """Elevation and azimuth (degrees, matplotlib's ``view_init``) of a camera placed along
    ``direction`` (3,) from the scene."""
    d = direction / max(float(np.linalg.norm(direction)), 1e-9)
    return float(np.degrees(np.arcsin(np.clip(d[2], -1, 1)))), float(np.degrees(np.arctan2(d[1], d[0])))


def shade(tris: np.ndarray, cols: np.ndarray, light: np.ndarray) -> np.ndarray:
    """Two-sided Lambert shading of (F, 3, 3) triangles with (F, 3) colours."""
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True).clip(1e-12)
    lam = np.abs(n @ light)
    return np.clip(cols * (0.45 + 0.55 * lam[:, None]), 0, 1)


def bounds(tris: np.ndarray, pad: float) -> tuple[np.ndarray, float]:
    """Centre and half-width of a cube around the triangles, padded by ``pad``."""
    lo, hi = tris.reshape(-1, 3).min(0), tris.reshape(-1, 3).max(0)
    return (lo + hi) / 2, float((hi - lo).max() / 2 * pad)


def panel(fig, k: int, n: int, label: str, elev: float, azim: float, tris: np.ndarray, cols: np.ndarray,
          centre: np.ndarray, half: float, alpha: float = 1.0, zoom: float = 1.0, rows: int = 1):
    """One 3D view of shaded triangles (plot axes), lit from the camera; returns the axes.

    Panel ``k`` of ``n`` laid out in ``rows`` rows.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # lazy: plotting, only when a picture is asked for

    ax = fig.add_subplot(rows, -(-n // rows), k + 1, projection="3d", computed_zorder=False)
    ax.view_init(elev=elev, azim=azim)
    e, a = np.radians(elev), np.radians(azim)
    light = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    ax.add_collection3d(Poly3DCollection(tris, facecolors=shade(tris, cols, light), edgecolors="none",
                                         linewidths=0, alpha=alpha, zorder=1))
    for i, c in enumerate("xyz"):
        getattr(ax, f"set_{c}lim")(centre[i] - half, centre[i] + half)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    ax.set_axis_off()
    ax.set_title(label, fontsize=9)
    return ax


def save_figure(fig, out: str | Path, dpi: int) -> Path:
    """Write the figure to ``out`` atomically (a temporary file, then a rename)."""
    import matplotlib.pyplot as plt  # lazy: plotting, only when a picture is asked for

    out = Path(out)
    try:
        with atomic_path(out, out.suffix or ".png") as tmp:
            fig.savefig(tmp, dpi=dpi)
    finally:
        plt.close(fig)
    return out


def mesh_triangles(mesh, max_faces: int = 12000, edge: float = 0.006) -> np.ndarray:
    """(F, 3, 3) triangles of a mesh for pictures: dense meshes decimated, long faces split.

    Matplotlib sorts whole triangles by depth and colours them flat, so long thin faces (the
    sides of a cylinder, a phone's flat back) must be split to draw and colour correctly.
    """
    if len(mesh.faces) > max_faces:
        mesh = mesh.simplify_quadric_decimation(face_count=max_faces)
    v, f = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, max_edge=edge, max_iter=6)
    if len(f) > 2 * max_faces:  # a big object: coarser pieces
        v, f = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, max_edge=edge * 2, max_iter=6)
    return v[f]
