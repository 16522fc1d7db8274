"""Keys: flat pin-tumbler house / car keys with a bow, a shoulder, a bitted blade and milled grooves.

Canonical frame: the key lies flat, thickness along z; the blade points +x, the bow (head) is at -x;
the origin is on the shoulder (the stop where the bow meets the blade) at the blade's mid width
(y) and mid thickness (z). The bitting (the cut teeth) is on the +y edge, the straight back of the
blade on -y.

Dimension ranges, from published key bitting specifications and common blanks:

* Kwikset KW1: shoulder to first cut 0.247" (6.3 mm), cut spacing 0.150" (3.81 mm), uncut
  blade 0.335" (8.5 mm), root of the deepest cut (no. 6) 0.214" (5.4 mm): up to ~3 mm deep;
  5 or 6 cuts.
* Schlage SC1/SC4: shoulder to first cut 0.231" (5.9 mm), spacing 0.156" (3.96 mm), depth 0
  at 0.335" (8.5 mm) to depth 9 at 0.200" (5.1 mm): up to 3.4 mm deep; 5 or 6 cuts.
  (Locksmith forum post citing the manufacturer specs, lockpicking101.com.)
* Blanks are about 2.0-2.3 mm thick (nickel-silver / brass); car and European cylinder keys up
  to ~2.8 mm, with longer blades (up to 35 mm shoulder to tip) and larger bows.
* Bows of house keys are ~20-30 mm across and 19-28 mm long, with a 3.5-5.5 mm ring hole; the
  shapes range from round / oval (superellipse exponent 2) to rounded rectangles (exponent 4-5).
* Cutters have a 90-100 degree included angle with a 0.5-1.0 mm flat at the root.
"""
from __future__ import annotations

import math

import numpy as np
from manifold3d import CrossSection

from dexfg_framework.objects.generator import GeneratedObject, Param, Region, ShapeGenerator, box_region
from dexfg_framework.objects.shapes import box, cylinder, round_offset, to_trimesh

_MAX_CUTS = 6
_BOW_NODES = 72  # vertices on the bow's superellipse outline


def _superellipse(cx: float, cy: float, a: float, b: float, n: float, nodes: int = _BOW_NODES) -> np.ndarray:
    """Counter-clockwise outline |x/a|^n + |y/b|^n = 1; vertex 0 at +x, vertex nodes/2 at -x."""
    t = np.linspace(0.0, 2 * math.pi, nodes, endpoint=False)
    c, s = np.cos(t), np.sin(t)
    x = a * np.sign(c) * np.abs(c) ** (2.0 / n)
    y = b * np.sign(s) * np.abs(s) ** (2.0 / n)
    return np.stack([cx + x, cy + y], axis=1)


class KeyGenerator(ShapeGenerator):
    name = "key"
    version = 1
    description = "flat pin-tumbler key: superellipse bow with a ring hole, shoulder, bitted blade with grooves"
    params = {
        "thickness": Param(0.0019, 0.0028, 0.0021),      # blank thickness, m
        "tip_clearance": Param(0.0045, 0.0085, 0.0055),  # last cut centre to the tip (blade length follows)
        "blade_width": Param(0.0075, 0.0090, 0.0085),    # uncut blade height (y)
        "n_cuts": Param(5.0, 6.99, 5.0),                 # floor() -> 5 or 6 pin positions
        "first_cut": Param(0.0056, 0.0066, 0.0062),      # shoulder to the first cut centre
        "cut_spacing": Param(0.0037, 0.0041, 0.0039),
        "max_depth": Param(0.0024, 0.0034, 0.0029),      # depth of the deepest possible cut
        "cut_flat": Param(0.0005, 0.0010, 0.0008),       # flat at the cut root
        "cut_angle": Param(math.radians(90), math.radians(100), math.radians(95)),  # included V angle
        **{f"cut{i}": Param(0.0, 1.0, t) for i, t in enumerate((0.3, 0.7, 0.45, 0.9, 0.2, 0.6))},
        "tip_length": Param(0.0030, 0.0055, 0.0040),     # length of the tapered tip (on the cut edge)
        "tip_height": Param(0.40, 0.60, 0.50),           # height of the blunt tip end / blade width
        "shoulder_height": Param(0.0012, 0.0030, 0.0020),  # stop step above the bitting edge
        "neck_length": Param(0.0020, 0.0050, 0.0035),    # shoulder to where the bow widens
        "bow_length": Param(0.019, 0.028, 0.023),        # bow extent along x
        "bow_width": Param(0.020, 0.031, 0.025),         # bow extent along y
        "bow_exponent": Param(2.0, 4.5, 3.0),            # superellipse: 2 oval .. 4.5 rounded rectangle
        "bow_offset": Param(-0.0015, 0.0025, 0.0008),    # bow centre y (the bow sits a little above the blade)
        "hole_radius": Param(0.00175, 0.00275, 0.0022),
        "hole_margin": Param(0.0020, 0.0032, 0.0025),    # bow end to the hole
        "groove_y": Param(-0.30, -0.05, -0.18),          # +z face groove centre / blade width
        "groove2_y": Param(-0.38, -0.10, -0.30),         # -z face groove centre / blade width
        "groove_width": Param(0.0008, 0.0016, 0.0012),
        "groove_depth": Param(0.20, 0.32, 0.26),         # / thickness
    }
    keypoint_names = ("blade_tip", "shoulder_top", "bow_end", "hole_edge", "bow_top_face_center")
    region_names = ("bow", "blade")

    def build(self, p):
        t, w = p["thickness"], p["blade_width"]
        top, bot = w / 2, -w / 2
        n_cuts = min(_MAX_CUTS, int(math.floor(p["n_cuts"])))
        spacing = p["cut_spacing"]
        L = p["first_cut"] + (n_cuts - 1) * spacing + p["tip_clearance"]  # shoulder to tip
        cot = 1.0 / math.tan(p["cut_angle"] / 2)       # rise per run of a cutter wall
        flat = p["cut_flat"]
        tip_len, tip_top = p["tip_length"], bot + p["tip_height"] * w
        tip_slope = (top - tip_top) / tip_len
        xs = [p["first_cut"] + i * spacing for i in range(n_cuts)]
        roots = [top - p["max_depth"] * (0.1 + 0.9 * p[f"cut{i}"]) for i in range(n_cuts)]

        def edge_y(x: np.ndarray) -> np.ndarray:  # the bitting edge: min over the V cuts and the tip taper
            y = np.full_like(x, top)
            for xc, r in zip(xs, roots):
                y = np.minimum(y, r + np.maximum(np.abs(x - xc) - flat / 2, 0.0) * cot)
            return np.minimum(y, tip_top + (L - x) * tip_slope)

        # the bitting edge, sampled with every root corner included
        xe = np.concatenate([np.linspace(0.0, L, 600), [xc + s * flat / 2 for xc in xs for s in (-1, 1)]])
        xe = np.unique(np.clip(xe, 0.0, L))
        ye = edge_y(xe)
        chamfer = min(0.0006, 0.3 * (tip_top - bot))
        overlap = 0.001
        blade_pts = [(-overlap, bot), (L - chamfer, bot), (L, bot + chamfer)]
        blade_pts += [(x, y) for x, y in zip(xe[::-1], ye[::-1])]
        blade_pts += [(-overlap, top)]
        blade = CrossSection([np.asarray(blade_pts)]).simplify(1e-7)

        # bow + neck, with fillets where the neck meets the bow (closing only fills concave corners)
        neck, a, b = p["neck_length"], p["bow_length"] / 2, p["bow_width"] / 2
        cx, cy = -neck - a, p["bow_offset"]
        sh = p["shoulder_height"]
        neck_top = top + sh
        neck_bot = bot - 0.4 * sh
        head = CrossSection([_superellipse(cx, cy, a, b, p["bow_exponent"])])
        neck_cs = CrossSection([np.array([(cx, neck_bot), (0.0, neck_bot), (0.0, neck_top), (cx, neck_top)])])
        fillet = 0.0015
        head = round_offset(round_offset(head + neck_cs, fillet, 32), -fillet, 32)
        # the closing leaves the neck's far corners (x = 0) square: clip anything past the shoulder
        head = head ^ CrossSection.square([0.2, 0.2]).translate([-0.2, -0.1])
        outline = (head + blade).simplify(1e-7)
        solid = outline.extrude(t).translate([0, 0, -t / 2])

        # ring hole near the bow end, clear of the bow centre
        hr = p["hole_radius"]
        hx = cx - a + p["hole_margin"] + hr
        hy = cy
        solid = solid - cylinder(hr, 2 * t, (hx, hy, 0.0))
        # milled grooves along the blade, one on each face
        gw, gd = p["groove_width"], p["groove_depth"] * t
        for frac, side in ((p["groove_y"], 1), (p["groove2_y"], -1)):
            solid = solid - box((L + 0.002, gw, 2 * gd), (L / 2 + 0.0005, frac * w, side * t / 2))
        mesh = to_trimesh(solid)

        tip_mid = (bot + chamfer + tip_top) / 2
        keypoints = {
            "blade_tip": np.array([L, tip_mid, 0.0]),
            "shoulder_top": np.array([0.0, top, 0.0]),
            "bow_end": np.array([cx - a, cy, 0.0]),
            "hole_edge": np.array([hx - hr, hy, 0.0]),
            # the face centre between the hole and the shoulder
            "bow_top_face_center": np.array([(hx + hr - neck) / 2, cy, t / 2]),
        }
        m = 0.0015
        regions = {
            "bow": Region("bow", (box_region(((cx - a - neck) / 2, cy, 0),
                                             ((a * 2 + neck) / 2 + m, max(b, neck_top - cy, cy - neck_bot) + m,
                                              t / 2 + m)),)),
            "blade": Region("blade", (box_region((L / 2, 0, 0), (L / 2 + m, w / 2 + m, t / 2 + m)),)),
        }
        return GeneratedObject(mesh, keypoints, regions)
