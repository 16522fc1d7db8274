"""Solid-modelling helpers for generators: manifold3d booleans, in metres.

Every function returns a ``manifold3d.Manifold`` (a watertight solid); combine them with
``a + b`` (union), ``a - b`` (difference), ``a ^ b`` (intersection), then call
:func:`to_trimesh`. Angles are radians here (manifold3d itself takes degrees).
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import trimesh
from manifold3d import CrossSection, JoinType, Manifold

#: Segments on a full circle; ~2.5 mm chords on a 4 cm radius.
CIRCLE_SEGMENTS = 96


def _deg(rpy: Sequence[float]) -> list[float]:
    return [math.degrees(a) for a in rpy]


def place(m: Manifold, xyz: Sequence[float] = (0, 0, 0), rpy: Sequence[float] = (0, 0, 0)) -> Manifold:
    """Rotate by URDF-order roll-pitch-yaw (radians, fixed axes x, y, z), then translate."""
    if any(rpy):
        m = m.rotate([math.degrees(rpy[0]), 0, 0]).rotate([0, math.degrees(rpy[1]), 0]) \
             .rotate([0, 0, math.degrees(rpy[2])])
    return m.translate(list(map(float, xyz)))


def box(size: Sequence[float], center: Sequence[float] = (0, 0, 0)) -> Manifold:
    """Axis-aligned box of full ``size`` centred at ``center``."""
    return Manifold.cube(list(map(float, size)), center=True).translate(list(map(float, center)))


def sphere(radius: float, center: Sequence[float] = (0, 0, 0), segments: int = 48) -> Manifold:
    return Manifold.sphere(float(radius), segments).translate(list(map(float, center)))


def cylinder(radius: float, height: float, center: Sequence[float] = (0, 0, 0), axis: str = "z",
             radius_top: float | None = None, segments: int = CIRCLE_SEGMENTS) -> Manifold:
    """Cylinder (or frustum with ``radius_top``) along ``axis``, centred at ``center``."""
    m = Manifold.cylinder(float(height), float(radius), float(radius if radius_top is None else radius_top),
                          segments, center=True)
    if axis == "x":
        m = m.rotate([0, 90, 0])
    elif axis == "y":
        m = m.rotate([-90, 0, 0])
    return m.translate(list(map(float, center)))


def capsule(p0: Sequence[float], p1: Sequence[float], radius: float, segments: int = 32) -> Manifold:
    """The convex hull of two spheres: a capsule from ``p0`` to ``p1``."""
    return Manifold.batch_hull([sphere(radius, p0, segments), sphere(radius, p1, segments)])


def rounded_box(size: Sequence[float], radius: float, center: Sequence[float] = (0, 0, 0),
                segments: int = 24) -> Manifold:
    """Box of full ``size`` with all edges rounded by ``radius`` (hull of 8 corner spheres)."""
    sx, sy, sz = (float(s) / 2 - radius for s in size)
    if min(sx, sy, sz) <= 0:
        raise ValueError(f"rounding radius {radius} too large for box {tuple(size)}")
    corners = [sphere(radius, (x, y, z), segments) for x in (-sx, sx) for y in (-sy, sy) for z in (-sz, sz)]
    return Manifold.batch_hull(corners).translate(list(map(float, center)))


def hull(*parts: Manifold) -> Manifold:
    return Manifold.batch_hull(list(parts))


def hull_points(points: np.ndarray | Sequence[Sequence[float]]) -> Manifold:
    """Convex hull of a point cloud ((N, 3), metres), e.g. stacked cross-section outlines (lofts)."""
    return Manifold.hull_points(np.asarray(points, dtype=np.float64))


def round_offset(cs: CrossSection, delta: float, segments: int = 0) -> CrossSection:
    """Offset a cross-section by ``delta`` (metres) with round joins of ``segments`` per full circle.

    manifold3d renamed the keyword (``circular_segments`` up to 3.x, ``quality`` from 4.0), so the
    segment count is passed by position, which both accept; ``0`` keeps manifold3d's default.
    """
    if segments:
        return cs.offset(float(delta), JoinType.Round, 2.0, int(segments))
    return cs.offset(float(delta), JoinType.Round)


def extrude_polygon(points_2d: Sequence[Sequence[float]], thickness: float, axis: str = "z",
                    center_offset: float = 0.0, round_radius: float = 0.0) -> Manifold:
    """Extrude a simple polygon (x, y in metres, counter-clockwise) by ``thickness``.

    The slab is centred on the plane ``axis = center_offset``; with ``axis='y'`` the polygon's
    (x, y) become the solid's (x, z). ``round_radius`` rounds the outline's corners.
    """
    cs = CrossSection([np.asarray(points_2d, dtype=np.float64)])
    if round_radius > 0:
        cs = round_offset(round_offset(cs, -round_radius), round_radius)
    m = cs.extrude(float(thickness)).translate([0, 0, -thickness / 2 + center_offset])
    if axis == "y":
        m = m.rotate([90, 0, 0])
    elif axis == "x":
        m = m.rotate([0, 90, 0])
    return m


def revolve_profile(profile_rz: Sequence[Sequence[float]], segments: int = CIRCLE_SEGMENTS) -> Manifold:
    """Solid of revolution about +z from a closed (r >= 0, z) profile (counter-clockwise)."""
    # manifold3d revolves the (x, y) cross-section about its y axis, which becomes z
    return CrossSection([np.asarray(profile_rz, dtype=np.float64)]).revolve(segments)


def torus(major: float, minor: float, center: Sequence[float] = (0, 0, 0), rpy: Sequence[float] = (0, 0, 0),
          segments: int = CIRCLE_SEGMENTS) -> Manifold:
    """Torus in the xy plane (axis z) before ``rpy``: ring radius ``major``, tube radius ``minor``."""
    circle = CrossSection.circle(float(minor), 32).translate([float(major), 0.0])
    return place(circle.revolve(segments), center, rpy)


def loft_x(section: CrossSection, xs: Sequence[float], sy: Sequence[float], sz: Sequence[float],
           zc: Sequence[float] | None = None) -> Manifold:
    """Sweep a (y, z) cross-section along +x through stations ``xs`` (ascending, metres).

    At station ``i`` the section's local (x, y) become world (y, z) scaled by ``sy[i]``, ``sz[i]`` and
    shifted by ``zc[i]`` along z; linear in between (a unit-size section, e.g. ``CrossSection.circle(0.5)``,
    gives an elliptical loft of widths ``sy`` x ``sz``). The ends are flat caps.
    """
    x_at, sy_at, sz_at = (np.asarray(v, dtype=np.float64) for v in (xs, sy, sz))
    zc_at = np.zeros_like(x_at) if zc is None else np.asarray(zc, dtype=np.float64)
    n = len(x_at)
    if n < 2 or np.any(np.diff(x_at) <= 0):
        raise ValueError("loft_x needs >= 2 ascending stations")
    k = np.arange(n, dtype=np.float64)

    def warp(v: np.ndarray) -> np.ndarray:
        w = v[:, 2]
        return np.stack([np.interp(w, k, x_at), v[:, 0] * np.interp(w, k, sy_at),
                         v[:, 1] * np.interp(w, k, sz_at) + np.interp(w, k, zc_at)], axis=1)

    return section.extrude(float(n - 1), n_divisions=n - 2).warp_batch(warp)


def to_trimesh(m: Manifold) -> trimesh.Trimesh:
    """Convert a manifold to a watertight trimesh (float64 vertices, metres)."""
    if m.is_empty():
        raise ValueError("empty solid")
    mesh = m.to_mesh()
    verts = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3]
    faces = np.asarray(mesh.tri_verts, dtype=np.int64)
    out = trimesh.Trimesh(verts, faces, process=True)
    if not out.is_watertight:
        # trimesh's vertex merge can pinch a sliver thinner than its tolerance into zero-volume sheets
        # (scissors instance 33); Manifold's own mesh is watertight, so take it as it is
        exact = trimesh.Trimesh(verts, faces, process=False)
        if exact.is_watertight:
            return exact
    return out
