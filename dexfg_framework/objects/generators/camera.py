"""Cameras: compact and mirrorless bodies with a lens, a front grip, a shutter button and a mode dial.

Canonical frame: origin at the centre of the body's base, +z up; the lens points +y (away from a
photographer standing at -y); the shutter button is on the top near the +x end, above the hand grip,
which bulges from the front (+y) face at the +x end, under the photographer's right hand, as on a
real camera. The lens axis is offset towards -x (away from the grip). (The body is built with the
lens at -y and mirrored in y at the end.)

Dimension ranges (width x height x depth, manufacturers' specifications):

* compacts: Sony RX100 101.6 x 58.1 x 41.0 mm (body ~36 mm deep plus the retracted lens, no
  grip), Canon G7 X 105.5 x 60.9 x 41.4 mm;
* rangefinder-style mirrorless: Sony a6400 120.0 x 66.9 x 59.7 mm (grip included), a7C
  124.0 x 71.1 x 59.7 mm;
* SLR-style mirrorless with a central viewfinder hump: Fujifilm X-T30 118.4 x 82.8 x 46.8 mm,
  Sony a7 IV 131.3 x 96.4 x 79.8 mm.

So the main box is 98-132 mm wide, 56-76 mm tall and 28-42 mm deep; grips add 2-22 mm at the
front, humps 0-18 mm on top. Lenses: compacts' retracted barrels 40-50 mm across protruding
8-12 mm; kit zooms / pancakes 55-68 mm across (Sony E 16-50 mm: 64.7 mm x 29.9 mm) protruding
20-45 mm. Shutter buttons are 7-11 mm across; mode dials 16-26 mm across, 3-7 mm tall.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dexfg_framework.objects.generator import (GeneratedObject, mirror_y, Param, Region, ShapeGenerator, box_region,
                                               capsule_region, sphere_region)
from dexfg_framework.objects.shapes import box, cylinder, extrude_polygon, hull, place, revolve_profile, rounded_box, \
    to_trimesh


class CameraGenerator(ShapeGenerator):
    name = "camera"
    version = 1
    description = "compact / mirrorless camera: rounded body, front grip at +x, lens along -y, shutter and dial on top"
    params = {
        "width": Param(0.098, 0.132, 0.116),          # body (x), m
        "height": Param(0.056, 0.076, 0.064),         # body (z), without the hump
        "depth": Param(0.028, 0.042, 0.035),          # body (y), without grip or lens
        "corner_radius": Param(0.003, 0.009, 0.005),
        "grip_depth": Param(0.002, 0.022, 0.012),     # grip bulge beyond the front face
        "grip_width": Param(0.020, 0.034, 0.027),
        "grip_height": Param(0.75, 0.98, 0.90),       # / body height
        "lens_radius": Param(0.30, 0.47, 0.42),       # / body height
        "lens_length": Param(0.008, 0.045, 0.028),    # protrusion from the front face
        "lens_offset": Param(0.00, 0.22, 0.12),       # lens axis towards -x, / body width
        "lens_step": Param(0.88, 1.0, 0.95),          # front barrel radius / rear barrel radius
        "hump_height": Param(-0.008, 0.018, 0.0),     # viewfinder hump over the lens (<= 3 mm: none)
        "hump_width": Param(0.32, 0.45, 0.38),        # / body width, at its base
        "shutter_radius": Param(0.0035, 0.0055, 0.0045),
        "shutter_height": Param(0.0015, 0.0035, 0.0025),
        "shutter_inset": Param(0.55, 0.85, 0.7),      # shutter x inside the grip / grip width
        "dial_radius": Param(0.008, 0.013, 0.0105),
        "dial_height": Param(0.003, 0.007, 0.0045),
        "screen_inset": Param(0.004, 0.010, 0.006),   # rear screen margin
    }
    keypoint_names = ("shutter_top", "lens_front_center", "grip_front", "base_center", "top_left_corner")
    region_names = ("shutter", "grip", "body", "lens", "top")

    def build(self, p):
        lay = _Layout.of(p)
        # parts made and joined in this order: the mesh's vertex and face order (and so every seeded
        # surface sample, and the shipped shape models) depends on it
        solid = rounded_box((lay.W, lay.D, lay.H), lay.cr, (0, 0, lay.H / 2))
        grip, grip_front = _grip(p, lay)
        solid = solid + grip
        solid = solid + _lens(p, lay)
        if lay.has_hump:
            solid = solid + _hump(p, lay)
        solid = solid + box((0.019, 0.018, 0.0025), (lay.lx, 0.0, lay.shoe_z + 0.00125 - 0.0008))  # hot shoe
        collar, button = _shutter(p, lay)
        solid = solid + collar + button
        solid = solid + _mode_dial(p, lay)
        solid = solid + _screen(p, lay)
        mesh = to_trimesh(solid)
        # built lens-at--y (grip then on the viewer's right): mirror to a real, right-handed camera
        return mirror_y(GeneratedObject(mesh, _keypoints(p, lay, grip_front), _regions(p, lay)))


@dataclass(frozen=True)
class _Layout:
    """Sizes and positions the parts share (metres; built with the lens towards -y)."""

    W: float         # body width (x)
    H: float         # body height (z), without the hump
    D: float         # body depth (y)
    cr: float        # corner radius
    front: float     # the front face's y
    lx: float        # lens axis x
    lz: float        # lens axis z
    has_hump: bool   # a viewfinder hump (SLR-style)
    shoe_z: float    # the hot shoe's base
    sx: float        # shutter axis x
    sy: float        # shutter axis y
    collar_h: float  # shutter collar height above the top

    @classmethod
    def of(cls, p) -> _Layout:
        W, H, D = p["width"], p["height"], p["depth"]
        has_hump = p["hump_height"] > 0.003
        return cls(W, H, D, p["corner_radius"], -D / 2, -p["lens_offset"] * W, H / 2, has_hump,
                   H + p["hump_height"] if has_hump else H, W / 2 - p["shutter_inset"] * p["grip_width"],
                   -D / 2 + 0.35 * min(D, 0.5 * D + 0.01), 0.0012)


def _grip(p, lay: _Layout):
    """A tall bulge on the front at +x, from the base up: the hull of a wide plate on the front face and
    a narrower, rounder bar at the grip's front, offset towards +x. Returns (solid, grip_front point)."""
    W, H, cr, front = lay.W, lay.H, lay.cr, lay.front
    gw, gd, gh = p["grip_width"], p["grip_depth"], p["grip_height"] * H
    g_in = cr + 0.002                                 # reaches into the body
    gx = W / 2 - gw / 2 - 0.0005
    base_d = g_in + 0.3 * gd
    base_r = min(0.45 * base_d, 0.3 * gw, 0.004)
    plate = rounded_box((gw, base_d, gh), base_r, (gx, front + g_in - base_d / 2, gh / 2))
    fw, fh = 0.72 * gw, gh - 0.004
    f_r = min(0.45 * fw, 0.006, 0.45 * gh)
    fd = max(2 * f_r + 0.0004, 0.5 * gd)
    fx = W / 2 - 0.0005 - fw / 2
    bar = rounded_box((fw, fd, fh), f_r, (fx, front - gd + fd / 2, fh / 2))
    return hull(plate, bar), np.array([fx, front - gd, fh / 2])


def _lens_recess(p) -> float:
    """How far the front glass sits inside the lens's front rim."""
    return min(0.0025, 0.4 * p["lens_length"])


def _lens(p, lay: _Layout):
    """A revolved barrel along -y: mount ring, rear barrel, front barrel, recessed front glass."""
    H, ll = lay.H, p["lens_length"]
    r = p["lens_radius"] * H
    r_front = r * p["lens_step"]
    r_mount = min(r * 1.04, H / 2 - 0.0008)
    glass_r = r_front * 0.72
    recess = _lens_recess(p)
    bezel = 0.15 * ll
    z0 = -lay.cr - 0.001                              # start inside the body
    prof = [(0.0, z0), (r_mount, z0), (r_mount, min(0.003, 0.25 * ll)), (r, min(0.003, 0.25 * ll)),
            (r, 0.55 * ll), (r_front, 0.55 * ll), (r_front, ll - bezel), (r_front * 0.97, ll),
            (glass_r, ll), (glass_r * 0.98, ll - recess), (0.0, ll - recess)]
    return place(revolve_profile(prof), (lay.lx, lay.front, lay.lz), (math.pi / 2, 0, 0))


def _hump(p, lay: _Layout):
    """The viewfinder hump of SLR-style bodies, over the lens axis."""
    W, lx, hh = lay.W, lay.lx, p["hump_height"]
    hw = p["hump_width"] * W
    hw = min(hw, 2 * (W / 2 - lay.cr - 0.003 - abs(lx)))
    pts = [(lx - hw / 2, lay.H - lay.cr - 0.001), (lx + hw / 2, lay.H - lay.cr - 0.001),
           (lx + hw * 0.32, lay.H + hh), (lx - hw * 0.32, lay.H + hh)]
    return extrude_polygon(pts, lay.D * 0.85, axis="y", center_offset=0.0, round_radius=0.002)


def _shutter(p, lay: _Layout):
    """The shutter button on its collar, above the grip: (collar, button)."""
    sr, shh, cr, top_z = p["shutter_radius"], p["shutter_height"], lay.cr, lay.H  # flat top
    collar = cylinder(sr + 0.002, lay.collar_h + cr, (lay.sx, lay.sy, top_z + lay.collar_h / 2 - cr / 2))
    button = cylinder(sr, shh + lay.collar_h, (lay.sx, lay.sy, top_z + (shh + lay.collar_h) / 2), segments=48)
    return collar, button


def _mode_dial(p, lay: _Layout):
    """The mode dial beside the shutter towards the back, knurled: shallow notches around the rim."""
    dr, dh, cr, top_z = p["dial_radius"], p["dial_height"], lay.cr, lay.H
    dx = lay.sx - p["shutter_radius"] - 0.004 - dr
    if lay.has_hump:
        dx = max(dx, lay.lx + 0.5 * p["hump_width"] * lay.W + dr + 0.002)
    dy = min(lay.D / 2 - cr - dr * 0.6, 0.006)
    dial = cylinder(dr, dh + cr, (dx, dy, top_z + dh / 2 - cr / 2), segments=64)
    for k in range(24):
        a = 2 * math.pi * k / 24
        notch = place(box((0.0012, 0.0012, dh * 0.8)), (dx + dr * math.cos(a), dy + dr * math.sin(a),
                                                         top_z + dh * 0.6), (0, 0, a + math.pi / 4))
        dial = dial - notch
    return dial


def _screen(p, lay: _Layout):
    """The rear screen: a slightly raised panel on the back."""
    W, H, D, cr, si = lay.W, lay.H, lay.D, lay.cr, p["screen_inset"]
    sw, sh_ = W * 0.62, H - 2 * si
    return rounded_box((sw, 0.0016 + cr, sh_), 0.0007, (-W / 2 + si + sw / 2, D / 2 - cr / 2 + 0.0003, H / 2))


def _keypoints(p, lay: _Layout, grip_front: np.ndarray) -> dict[str, np.ndarray]:
    cr = lay.cr
    c = np.array([-lay.W / 2 + cr, lay.front + cr, lay.H - cr])
    return {
        "shutter_top": np.array([lay.sx, lay.sy, lay.H + lay.collar_h + p["shutter_height"]]),
        "lens_front_center": np.array([lay.lx, lay.front - p["lens_length"] + _lens_recess(p), lay.lz]),
        "grip_front": grip_front,
        "base_center": np.array([0.0, 0.0, 0.0]),
        "top_left_corner": c + cr * np.array([-1.0, -1.0, 1.0]) / math.sqrt(3),
    }


def _regions(p, lay: _Layout) -> dict[str, Region]:
    W, H, D, front, lx, lz = lay.W, lay.H, lay.D, lay.front, lay.lx, lay.lz
    gw, gd, gh = p["grip_width"], p["grip_depth"], p["grip_height"] * H
    sr, shh, collar_h, ll = p["shutter_radius"], p["shutter_height"], lay.collar_h, p["lens_length"]
    m = 0.003
    top_h = max(p["hump_height"] if lay.has_hump else 0.0025, p["dial_height"], shh + collar_h)
    return {
        "shutter": Region("shutter", (sphere_region((lay.sx, lay.sy, H + (collar_h + shh) / 2), sr + 0.006),)),
        "grip": Region("grip", (box_region((W / 2 - gw / 2, front - gd / 2 + 0.002, gh / 2),
                                           (gw / 2 + m, gd / 2 + 0.002 + m, gh / 2 + m)),)),
        "body": Region("body", (box_region((0, 0, H / 2), (W / 2 + m, D / 2 + m, H / 2 + m)),)),
        "lens": Region("lens", (capsule_region((lx, front - 0.0005, lz), (lx, front - ll + 0.001, lz),
                                               p["lens_radius"] * H + m),)),
        "top": Region("top", (box_region((0, 0, H + top_h / 2 - 0.002),
                                         (W / 2 + m, D / 2 + m, top_h / 2 + 0.002 + m)),)),
    }
