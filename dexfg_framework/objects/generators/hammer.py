"""Claw hammers: an oval handle with a steel head, a round striking face and a curved, split claw.

Canonical frame: the handle along +x with the head at the +x end, the striking face towards +z and the
claw towards -z (the head's axis along z), the flat cheeks of the head facing +-y. The origin is at
the butt (the end of the handle) on the handle's axis.

Dimension ranges from common claw hammers (7-28 oz; the 16 oz curved-claw nail hammer is the typical
household one): overall length 28-40 cm (a 16 oz hammer is about 33 cm / 13 in; nail hammers
13-18 in), head 11-14.5 cm from face to claw tip, faces 2.4-3.3 cm across (about 1-1 1/8 in),
cheeks 2-2.8 cm wide, a claw slot (V) about 3.5 cm long, 3/8 in (9.5 mm) wide at the tips narrowing to
about 1/16 in, and handles 3-3.8 cm by 2.2-2.9 cm at the grip, narrowing towards the head.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from manifold3d import CrossSection

from dexfg_framework.objects.generator import GeneratedObject, Param, Region, ShapeGenerator, box_region
from dexfg_framework.objects.shapes import extrude_polygon, loft_x, revolve_profile, rounded_box, to_trimesh

_CLAW_SECTIONS = 12   # sections along the claw's arc
_SEG = 48             # segments of the handle's elliptical sections


class HammerGenerator(ShapeGenerator):
    name = "hammer"
    version = 1
    description = "claw hammer: oval handle, head with a round striking face (+z) and a curved split claw (-z)"
    params = {
        "length": Param(0.28, 0.40, 0.33),              # butt to the top of the head, m
        "head_height": Param(0.026, 0.036, 0.031),      # the head's extent along the handle (x)
        "cheek_width": Param(0.020, 0.028, 0.024),      # the head's width (y)
        "eye_length": Param(0.034, 0.046, 0.040),       # the eye block's extent along z
        "neck_length": Param(0.026, 0.042, 0.033),      # from the eye block to the face
        "face_diameter": Param(0.024, 0.033, 0.028),
        "claw_length": Param(0.045, 0.068, 0.056),      # along the claw's arc
        "claw_curve": Param(0.35, 1.05, 0.75),          # the arc's sweep, rad (low: a straighter rip claw)
        "slot_share": Param(0.55, 0.80, 0.68),          # slot length / claw length
        "slot_width": Param(0.007, 0.011, 0.0095),      # slot width at the claw's tips
        "grip_width": Param(0.030, 0.038, 0.034),       # handle extent along z at the grip
        "grip_thickness": Param(0.022, 0.029, 0.025),   # handle extent along y at the grip
        "neck_taper": Param(0.68, 0.88, 0.78),          # handle size under the head / at the grip
        "butt_flare": Param(1.00, 1.12, 1.06),          # handle size at the butt / at the grip
    }
    keypoint_names = ("butt_center", "grip_top", "handle_neck", "face_center", "head_top", "claw_tip")
    region_names = ("handle", "grip", "head", "face", "claw")

    def build(self, p):
        # parts made and joined in this order, the head held in a variable: the mesh's vertex and face
        # order (and so every seeded surface sample, and the shipped shape models) depends on it, since
        # manifold flattens a union only into operands nothing else refers to
        handle, stations = _handle(p)
        block, neck = _eye_block(p), _face_neck(p)
        claw = _claw(p)
        head = block + neck + (claw.solid - claw.slot)
        mesh = to_trimesh(handle + head)
        return GeneratedObject(mesh, _keypoints(p, stations, claw), _regions(p, claw))


def _head_axis_x(p) -> float:
    """The head's axis (along z) on the handle's axis."""
    return p["length"] - p["head_height"] / 2


def _face_z(p) -> float:
    """The striking face's height above the handle's axis."""
    return p["eye_length"] / 2 + p["neck_length"]


def _neck_size(p) -> tuple[float, float]:
    """The handle's (width along z, thickness along y) where it enters the head."""
    wn, tn = p["grip_width"] * p["neck_taper"], p["grip_thickness"] * p["neck_taper"]
    return min(wn, p["eye_length"] - 0.006), min(tn, p["cheek_width"] - 0.004)


def _handle(p):
    """A loft of elliptical sections from the butt into the head. Returns (solid, stations): the
    (x, thickness y, width z) sections from the grip to the head."""
    Lt, wg, tg, fl = p["length"], p["grip_width"], p["grip_thickness"], p["butt_flare"]
    wn, tn = _neck_size(p)
    Lh = Lt - p["head_height"]             # handle length below the head
    rr = 0.005                             # rounding of the butt's edges
    rows = []                              # (x, thickness y, width z), butt first
    for phi in np.linspace(0.0, math.pi / 2, 7):
        d = 2 * rr * (1 - math.sin(phi))
        rows.append((rr * (1 - math.cos(phi)), fl * tg - d, fl * wg - d))
    stations = [(0.12 * Lh, tg, wg), (0.35 * Lh, tg, wg),
                (0.70 * Lh, (tg + tn) / 2 + 0.1 * (tg - tn), (wg + wn) / 2 + 0.1 * (wg - wn)),
                (Lh, tn, wn), (Lt - 0.002, tn, wn)]
    rows += stations
    solid = loft_x(CrossSection.circle(0.5, _SEG), [r[0] for r in rows], [r[1] for r in rows],
                   [r[2] for r in rows])
    return solid, stations


def _eye_block(p):
    hh, cw = p["head_height"], p["cheek_width"]
    return rounded_box((hh, cw, p["eye_length"]), min(0.004, 0.2 * cw), (_head_axis_x(p), 0, 0))


def _face_neck(p):
    """The revolved neck and round striking face on the +z side of the eye block."""
    hh, cw, el, rf, z_face = p["head_height"], p["cheek_width"], p["eye_length"], p["face_diameter"] / 2, _face_z(p)
    rn = min(0.5 * cw, 0.5 * hh) - 0.0005
    zn0 = el / 2 - 0.003
    z_bell = z_face - 0.35 * p["neck_length"]
    ch = 0.0015
    prof = [(0.0, zn0), (rn, zn0), (rn * 0.92, zn0 + 0.4 * (z_bell - zn0)), (rf * 0.9, z_bell),
            (rf, z_bell + 0.004), (rf, z_face - ch), (rf - ch, z_face), (0.0, z_face)]
    return revolve_profile(prof, segments=64).translate([_head_axis_x(p), 0, 0])


@dataclass
class _Claw:
    """The claw: its solid and the V slot that splits it, the tip's centre (3,), the prongs' y and the
    arc's lowest x."""

    solid: object
    slot: object
    tip: np.ndarray
    prong_y: float
    x_low: float


def _claw(p) -> _Claw:
    """A prism bent along a circular arc on the -z side, thinning towards the tip, and its V slot."""
    hh, cw, el, Lt = p["head_height"], p["cheek_width"], p["eye_length"], p["length"]
    Lc, th = p["claw_length"], p["claw_curve"]
    Rc = Lc / th
    z0 = -el / 2 + 0.003                   # the claw starts inside the eye block
    cx = _head_axis_x(p) - Rc              # the arc's centre of curvature (x, z0)
    t_root, t_tip = 0.85 * hh, 0.22 * hh
    w_root, w_tip = cw, 0.85 * cw

    def bend(v: np.ndarray) -> np.ndarray:
        """A unit-square prism (section in x, y; length 0..1 along z) bent along the claw's arc."""
        f = v[:, 2]
        a = f * th
        thick = t_root + (t_tip - t_root) * f ** 0.8
        width = w_root + (w_tip - w_root) * f
        r = Rc + v[:, 0] * thick               # radial position: thickness across the arc
        # (radial, -y, along the arc) keeps the orientation right-handed
        return np.stack([cx + r * np.cos(a), -v[:, 1] * width, z0 - r * np.sin(a)], axis=1)

    claw = (CrossSection.square([1.0, 1.0], center=True).extrude(1.0, n_divisions=_CLAW_SECTIONS - 1)
            .warp_batch(bend))
    # the V slot between the two prongs: a prism along x, its outline in the (z, y) plane
    tip_c = np.array([cx + Rc * math.cos(th), 0.0, z0 - Rc * math.sin(th)])
    z_tip = tip_c[2]
    z_slot = z_tip + p["slot_share"] * (z0 - z_tip)
    s_tip, s_root = p["slot_width"] / 2, 0.0008
    z_beyond = z_tip - 0.03
    # extrude_polygon(axis='x') maps the polygon's (px, py) to (z = -px, y = py)
    slot_poly = [(-z_slot, -s_root), (-z_tip, -s_tip), (-z_beyond, -s_tip),
                 (-z_beyond, s_tip), (-z_tip, s_tip), (-z_slot, s_root)]
    if _signed_area(slot_poly) < 0:
        slot_poly = slot_poly[::-1]
    x_lo = cx - 0.02
    slot = extrude_polygon(slot_poly, Lt + 0.01 - x_lo, axis="x", center_offset=(Lt + 0.01 + x_lo) / 2)
    return _Claw(claw, slot, tip_c, (s_tip + w_tip / 2) / 2, cx + Rc * math.cos(th) - t_tip)


def _keypoints(p, stations, claw: _Claw) -> dict[str, np.ndarray]:
    x_hb, (wn, _) = p["length"] - p["head_height"], _neck_size(p)
    x_grip, _, w_grip = stations[1]
    x_neck = (x_hb + stations[2][0]) / 2
    w_at_neck = np.interp(x_neck, [stations[2][0], x_hb], [stations[2][2], wn])
    return {
        "butt_center": np.array([0.0, 0.0, 0.0]),
        "grip_top": np.array([x_grip, 0.0, w_grip / 2]),
        "handle_neck": np.array([x_neck, 0.0, w_at_neck / 2]),
        "face_center": np.array([_head_axis_x(p), 0.0, _face_z(p)]),
        "head_top": np.array([p["length"], 0.0, 0.0]),
        "claw_tip": claw.tip + np.array([0.0, claw.prong_y, 0.0]),
    }


def _regions(p, claw: _Claw) -> dict[str, Region]:
    Lt, cw, el, rf = p["length"], p["cheek_width"], p["eye_length"], p["face_diameter"] / 2
    x_hb = Lt - p["head_height"]           # the head's bottom (towards the butt) = the handle's length
    xa, z_face = _head_axis_x(p), _face_z(p)
    m = 0.003
    w_max, t_max = p["butt_flare"] * p["grip_width"], p["butt_flare"] * p["grip_thickness"]
    x_claw_lo = min(claw.x_low, x_hb) - 0.01
    z_claw_lo = claw.tip[2] - 0.012
    return {
        "handle": Region("handle", (box_region((x_hb / 2, 0, 0), (x_hb / 2 + m, t_max / 2 + m, w_max / 2 + m)),)),
        "grip": Region("grip", (box_region((x_hb / 6, 0, 0), (x_hb / 6 + m, t_max / 2 + m, w_max / 2 + m)),)),
        "head": Region("head", (box_region(((x_claw_lo + Lt + m) / 2, 0, (z_claw_lo + z_face + m) / 2),
                                           ((Lt + m - x_claw_lo) / 2, max(cw, 2 * rf) / 2 + m,
                                            (z_face + m - z_claw_lo) / 2)),)),
        "face": Region("face", (box_region((xa, 0, z_face - 0.005), (rf + m, rf + m, 0.005 + m)),)),
        "claw": Region("claw", (box_region(((x_claw_lo + Lt + m) / 2, 0, (z_claw_lo - el / 2) / 2),
                                           ((Lt + m - x_claw_lo) / 2, cw / 2 + m, (-el / 2 - z_claw_lo) / 2)),)),
    }


def _signed_area(poly) -> float:
    a = np.asarray(poly)
    return 0.5 * float(np.sum(a[:, 0] * np.roll(a[:, 1], -1) - np.roll(a[:, 0], -1) * a[:, 1]))
