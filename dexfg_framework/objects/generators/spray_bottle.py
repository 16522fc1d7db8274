"""Trigger spray bottles (household cleaner type, about 500 ml).

Canonical frame: origin at the centre of the base, +z up, the nozzle points +x.

The bottle is a loft (convex hull) of superellipse cross-sections with a rounded base
edge and a shoulder that narrows to a round neck (optionally set back towards -x, as on
many cleaner bottles); the neck carries the screw closure, the sprayer shroud sits on the
closure and reaches forward to the nozzle, and a curved trigger hangs under the front of
the shroud with a finger gap in front of the neck.

Dimension ranges, from household trigger-spray bottles of 400-750 ml (Windex/Cif/Mr
Muscle type cleaners and generic 500 ml HDPE/PET sprayer bottles) and the standard 28 mm
(28/400, 28/410) trigger sprayers fitted to them:

* bottle body 7.5-10 cm wide (along the nozzle), 4.5-6.8 cm deep, 14-19.5 cm from the
  base to the top of the shoulder; overall height with the sprayer 22-30 cm;
* a 28 mm neck finish (neck radius 13.5-17.5 mm, grip necks are wider), 1.2-4.5 cm of
  neck below a 1.2-1.8 cm tall, 31-35 mm wide closure;
* sprayer shroud 4.2-6 cm above the closure, 2.4-3.4 cm wide, its front face 5-6.8 cm
  ahead of the neck axis, a 6-12 mm nozzle cap;
* trigger lever 4-5.8 cm long, 1.2-1.8 cm wide, 5-8 mm thick, 1.8-2.6 cm of finger gap
  between the lever and the closure.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dexfg_framework.objects.generator import GeneratedObject, Param, Region, ShapeGenerator, box_region
from dexfg_framework.objects.shapes import (cylinder, extrude_polygon, hull, hull_points, rounded_box, sphere,
                                            to_trimesh)

_RING = 64           # points on a body cross-section
_BASE_STEPS = 5      # cross-sections on the rounded base edge
_SHOULDER_STEPS = 9  # cross-sections on the shoulder
_TRIGGER_NODES = 12  # nodes along the trigger centre line
_TRIGGER_FLAT = 0.3  # the top part of the trigger (fraction of its length) has constant thickness


def _superellipse(a: float, b: float, n: float, cx: float, z: float) -> np.ndarray:
    """(RING, 3) points of the superellipse |x/a|^n + |y/b|^n = 1 centred at (cx, 0, z); point 0 at +x."""
    t = np.linspace(0.0, 2 * math.pi, _RING, endpoint=False)
    c, s = np.cos(t), np.sin(t)
    x = a * np.sign(c) * np.abs(c) ** (2.0 / n)
    y = b * np.sign(s) * np.abs(s) ** (2.0 / n)
    return np.column_stack([cx + x, y, np.full_like(x, z)])


def _box_between(lo, hi):
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    return box_region((lo + hi) / 2, (hi - lo) / 2)


class SprayBottleGenerator(ShapeGenerator):
    name = "spray_bottle"
    version = 1
    description = ("trigger spray bottle (~500 ml cleaner): oval body, neck, closure, sprayer shroud, "
                   "nozzle on +x, trigger")
    params = {
        "body_width": Param(0.075, 0.100, 0.085),     # along x (nozzle direction)
        "body_depth": Param(0.045, 0.068, 0.056),     # along y
        "body_height": Param(0.140, 0.195, 0.165),    # base to the top of the shoulder (neck base)
        "shoulder": Param(0.12, 0.32, 0.20),          # shoulder height / body height
        "squareness": Param(2.0, 4.0, 2.6),           # superellipse exponent of the cross-section (2 = ellipse)
        "taper": Param(0.88, 1.04, 0.97),             # width below the shoulder / width at the base
        "base_round": Param(0.005, 0.012, 0.008),     # base edge radius
        "neck_offset": Param(-0.35, 0.0, -0.15),      # neck axis x / half body width (negative: set back)
        "neck_radius": Param(0.0135, 0.0175, 0.0150),
        "neck_length": Param(0.012, 0.045, 0.025),
        "cap_radius": Param(0.0155, 0.0175, 0.0162),  # closure, 28 mm finish
        "cap_height": Param(0.012, 0.018, 0.015),
        "head_height": Param(0.042, 0.060, 0.050),    # closure top to the shroud top (at the back)
        "head_reach": Param(0.050, 0.068, 0.058),     # neck axis to the shroud's front face
        "head_width": Param(0.024, 0.034, 0.028),
        "head_back": Param(0.002, 0.010, 0.005),      # shroud overhang behind the closure (at the top)
        "head_drop": Param(0.0, 0.010, 0.004),        # the top slopes down by this much towards the front
        "front_height": Param(0.018, 0.026, 0.022),   # height of the shroud's front (nozzle) block
        "nozzle_radius": Param(0.0045, 0.0065, 0.0055),
        "nozzle_length": Param(0.006, 0.012, 0.009),
        "trigger_length": Param(0.040, 0.058, 0.050),  # below the shroud's underside
        "trigger_width": Param(0.012, 0.018, 0.015),
        "trigger_thickness": Param(0.005, 0.008, 0.0065),  # at the lower end
        "trigger_taper": Param(1.2, 1.8, 1.5),         # thickness at the top / at the lower end
        "trigger_gap": Param(0.018, 0.026, 0.022),     # closure front to the trigger's back face
        "trigger_tilt": Param(0.0, 0.25, 0.12),        # forward lean of the lever, dx/dz
        "trigger_bow": Param(0.0, 0.10, 0.05),         # forward bow of the middle (concave finger face), / length
        "trigger_flare": Param(0.0, 0.15, 0.08),       # forward curl of the lower end, / length
    }
    keypoint_names = ("nozzle_tip", "trigger_tip", "trigger_top", "head_top", "base_center", "neck_back",
                      "body_front")
    region_names = ("trigger", "head", "nozzle", "neck", "body")

    def build(self, p):
        lay = _Layout.of(p)
        # parts made and joined in this order: the mesh's vertex and face order (and so every seeded
        # surface sample, and the shipped shape models) depends on it
        body = _body(p, lay)
        neck, closure = _neck_and_closure(p, lay)
        head, nozzle = _shroud(p, lay), _nozzle(p, lay)
        trigger = _trigger(p, lay)
        solid = body + neck + closure + head + nozzle + trigger.solid
        return GeneratedObject(to_trimesh(solid), _keypoints(p, lay, trigger), _regions(p, lay, trigger))


@dataclass(frozen=True)
class _Layout:
    """Heights and positions the parts share (metres, canonical frame)."""

    a0: float       # half width of the body at the base (x)
    b0: float       # half depth of the body at the base (y)
    Hb: float       # body height: base to the neck base
    zs: float       # shoulder start
    rn: float       # neck radius
    x0: float       # neck axis x
    rc: float       # closure radius
    z_cb: float     # closure bottom
    z_c: float      # closure top
    z_top: float    # shroud top, at the back
    z_ft: float     # top of the shroud's front block
    z_u: float      # underside of the front block
    z_n: float      # nozzle axis height
    x_back: float   # shroud back, at the top
    x_front: float  # shroud front face
    taper: float    # width below the shoulder / width at the base

    @classmethod
    def of(cls, p) -> _Layout:
        a0, b0 = p["body_width"] / 2, p["body_depth"] / 2
        Hb, rn = p["body_height"], p["neck_radius"]
        x0 = p["neck_offset"] * a0
        rc = max(p["cap_radius"], rn + 0.0012)
        z_cb = Hb + p["neck_length"]
        z_c = z_cb + p["cap_height"]
        z_top = z_c + p["head_height"]
        z_ft = z_top - p["head_drop"]
        z_u = z_ft - p["front_height"]
        return cls(a0, b0, Hb, Hb * (1 - p["shoulder"]), rn, x0, rc, z_cb, z_c, z_top, z_ft, z_u,
                   z_u + p["front_height"] / 2, x0 - rc - p["head_back"], x0 + p["head_reach"], p["taper"])

    def half_widths(self, z: float) -> tuple[float, float]:
        """Body half width and depth on the straight part: a linear taper from the base to the shoulder."""
        f = 1 + (self.taper - 1) * z / self.zs
        return self.a0 * f, self.b0 * f

    @property
    def shroud_x0(self) -> float:
        """The shroud's back end."""
        return min(self.x_back, self.x0 - self.rc - 0.0015)


def _body(p, lay: _Layout):
    """Loft of cross-sections (base fillet, straight wall, shoulder), the neck base on top."""
    n_exp, rb, rn, zs, Hb = p["squareness"], p["base_round"], lay.rn, lay.zs, lay.Hb
    rings = []
    for th in np.linspace(0, math.pi / 2, _BASE_STEPS):
        z = rb * (1 - math.cos(th))
        a, b = lay.half_widths(z)
        d = rb * (1 - math.sin(th))
        rings.append(_superellipse(a - d, b - d, n_exp, 0.0, z))
    z_mid = zs / 2
    a, b = lay.half_widths(z_mid)
    rings.append(_superellipse(a, b, n_exp, 0.0, z_mid))
    a_s, b_s = lay.half_widths(zs)
    for ph in np.linspace(0, math.pi / 2, _SHOULDER_STEPS):
        k = math.cos(ph)
        rings.append(_superellipse(rn + (a_s - rn) * k, rn + (b_s - rn) * k, 2 + (n_exp - 2) * k,
                                   lay.x0 * (1 - k), zs + (Hb - zs) * math.sin(ph)))
    return hull_points(np.concatenate(rings))


def _neck_and_closure(p, lay: _Layout):
    """The neck cylinder (reaching into the body) and the closure on it."""
    neck = cylinder(lay.rn, lay.z_cb - lay.Hb + 0.004, (lay.x0, 0, (lay.Hb - 0.004 + lay.z_cb) / 2 + 0.0005))
    cap = cylinder(lay.rc, p["cap_height"], (lay.x0, 0, (lay.z_cb + lay.z_c) / 2))
    return neck, cap


def _shroud(p, lay: _Layout):
    """The sprayer head: a side profile in (x, z) extruded along y, its edges rounded."""
    W, x0, rc, zb = p["head_width"], lay.x0, lay.rc, lay.z_c - 0.001
    prof = [(x0 - rc - 0.0015, zb), (x0 + rc + 0.001, zb), (x0 + rc + 0.004, lay.z_u),
            (lay.x_front, lay.z_u), (lay.x_front, lay.z_ft), (lay.x_back, lay.z_top)]
    head = extrude_polygon(prof, W, axis="y", round_radius=0.003)
    hx0, hx1 = lay.shroud_x0, lay.x_front
    return head ^ rounded_box((hx1 - hx0 + 1e-4, W, lay.z_top - zb + 1e-4), min(0.3 * W, 0.008),
                              ((hx0 + hx1) / 2, 0, (zb + lay.z_top) / 2))


def _nozzle(p, lay: _Layout):
    lnz = p["nozzle_length"]
    return cylinder(p["nozzle_radius"], lnz + 0.002, (lay.x_front + lnz / 2 - 0.001, 0, lay.z_n), axis="x",
                    segments=32)


@dataclass
class _Trigger:
    """The trigger lever: its centre line ``nodes`` (N, 3) at parameters ``s`` (N,), half thickness
    ``radii`` (N,), thickness at the top ``t_top``, and the solid."""

    nodes: np.ndarray
    s: np.ndarray
    radii: np.ndarray
    t_top: float
    solid: object


def _trigger(p, lay: _Layout) -> _Trigger:
    """A stadium-section band swept along a curved centre line, thicker at the top."""
    t, wt, Lt = p["trigger_thickness"], p["trigger_width"], p["trigger_length"]
    t_top = min(t * p["trigger_taper"], wt - 0.003)
    Lt = min(Lt, lay.z_u - (lay.Hb + 0.006))            # stay above the shoulder
    gap = min(p["trigger_gap"], p["head_reach"] - lay.rc - t_top - 0.004)
    x_t0 = lay.x0 + lay.rc + gap + t_top / 2            # centre line at the top (back face = gap)
    s = np.linspace(0.0, 1.0, _TRIGGER_NODES)
    zt = lay.z_u + 0.004 - (Lt + 0.004) * s
    depth = (lay.z_u + 0.004 - zt)                      # below the top node
    xt = (x_t0 + p["trigger_tilt"] * depth + p["trigger_bow"] * Lt * np.sin(math.pi * s)
          + p["trigger_flare"] * Lt * np.clip((s - 0.75) / 0.25, 0, 1) ** 2)
    rt = np.where(s <= _TRIGGER_FLAT, t_top / 2,
                  t_top / 2 + (t / 2 - t_top / 2) * (s - _TRIGGER_FLAT) / (1 - _TRIGGER_FLAT))
    # keep the back face clear of the closure by the gap everywhere
    xt = xt + max(0.0, float(np.max((x_t0 - t_top / 2) - (xt - rt))))
    nodes = np.column_stack([xt, np.zeros_like(xt), zt])
    solid = None
    for q0, q1, r0, r1 in zip(nodes[:-1], nodes[1:], rt[:-1], rt[1:]):
        seg = hull(*[sphere(r, q + np.array([0, sy * (wt / 2 - r), 0]), 16)
                     for q, r in ((q0, r0), (q1, r1)) for sy in (-1, 1)])
        solid = seg if solid is None else solid + seg
    return _Trigger(nodes, s, rt, t_top, solid)


def _keypoints(p, lay: _Layout, trig: _Trigger) -> dict[str, np.ndarray]:
    nodes, zt = trig.nodes, trig.nodes[:, 2]
    # trigger_top: on the lever's front face, just under the shroud
    z_star = lay.z_u - 0.006
    j = int(np.searchsorted(-zt, -z_star)) - 1
    j = min(max(j, 0), int(np.sum(trig.s <= _TRIGGER_FLAT)) - 2)  # a segment of constant thickness
    u = (zt[j] - z_star) / (zt[j] - zt[j + 1])
    q = nodes[j] + u * (nodes[j + 1] - nodes[j])
    dseg = nodes[j + 1] - nodes[j]
    nrm = np.array([-dseg[2], 0.0, dseg[0]])            # the +x side normal of a downward segment
    nrm = nrm / np.linalg.norm(nrm) * (1 if nrm[0] > 0 else -1)

    def top_z(x):  # the shroud's top edge (x_back, z_top) -> (x_front, z_ft)
        return lay.z_top + (lay.z_ft - lay.z_top) * (x - lay.x_back) / (lay.x_front - lay.x_back)

    z_mid = lay.zs / 2
    a_m, _ = lay.half_widths(z_mid)
    return {
        "nozzle_tip": np.array([lay.x_front + p["nozzle_length"], 0.0, lay.z_n]),
        "trigger_tip": nodes[-1] - np.array([0.0, 0.0, p["trigger_thickness"] / 2]),
        "trigger_top": q + nrm * trig.t_top / 2,
        "head_top": np.array([lay.x0, 0.0, top_z(lay.x0)]),
        "base_center": np.array([0.0, 0.0, 0.0]),
        "neck_back": np.array([lay.x0 - lay.rn, 0.0, (lay.Hb + lay.z_cb) / 2]),
        "body_front": np.array([a_m, 0.0, z_mid]),
    }


def _regions(p, lay: _Layout, trig: _Trigger) -> dict[str, Region]:
    a_s, b_s = lay.half_widths(lay.zs)
    a_max, b_max = max(lay.a0, a_s), max(lay.b0, b_s)
    xt, zt, t_top, t = trig.nodes[:, 0], trig.nodes[:, 2], trig.t_top, p["trigger_thickness"]
    wt, W, lnz, rnz = p["trigger_width"], p["head_width"], p["nozzle_length"], p["nozzle_radius"]
    x0, rc, z_u, z_c, Hb = lay.x0, lay.rc, lay.z_u, lay.z_c, lay.Hb
    tx0, tx1 = float(xt.min()) - t_top / 2 - 0.002, float(xt.max()) + t_top / 2 + 0.002
    tz0 = float(zt[-1]) - t / 2 - 0.002
    return {
        "trigger": Region("trigger", (box_region(((tx0 + tx1) / 2, 0, (tz0 + z_u - 0.001) / 2),
                                                 ((tx1 - tx0) / 2, wt / 2 + 0.002, (z_u - 0.001 - tz0) / 2)),)),
        "head": Region("head", (  # over the closure at full height, in front of it only above the trigger
            _box_between((lay.shroud_x0 - 0.003, -W / 2 - 0.003, z_c - 0.002),
                         (x0 + rc + 0.006, W / 2 + 0.003, lay.z_top + 0.003)),
            _box_between((x0 + rc + 0.006, -W / 2 - 0.003, z_u - 0.0015),
                         (lay.x_front - 0.004, W / 2 + 0.003, lay.z_top + 0.003)))),
        "nozzle": Region("nozzle", (box_region((lay.x_front + (lnz - 0.004) / 2 + 0.0015, 0, lay.z_n),
                                               ((lnz + 0.004) / 2 + 0.0015, rnz + 0.004, rnz + 0.004)),)),
        "neck": Region("neck", (box_region((x0, 0, (Hb + z_c) / 2), (rc + 0.003, rc + 0.003, (z_c - Hb) / 2)),)),
        "body": Region("body", (box_region((0, 0, Hb / 2 - 0.0015),
                                           (a_max + 0.004, b_max + 0.004, Hb / 2 + 0.0015)),)),
    }
