"""Kitchen knives, from paring knives to chef's knives: a tapered blade, an optional bolster, a handle.

Canonical frame: the long axis along +x with the blade tip at +x, the cutting edge towards -z and the
spine towards +z, the flat sides of the blade facing +-y. The origin is where the blade meets the
handle (the front face of the bolster, or of the handle when there is none), at half the blade's
height at the heel, on the blade's mid-plane (y = 0).

Dimension ranges from common Western kitchen knives: blades 7.5-10 cm (3-4 in paring knives) to
20-25 cm (8-10 in chef's knives, the most common 20 cm; retailers' and knife makers' guides), blade
height at the heel about 0.17-0.27 of the blade length (a 20 cm chef's knife is 4-5 cm tall, a paring
knife about 2 cm), spine 1.5-3 mm thick, bolsters 0.8-1.6 cm long, handles 8.5-14 cm long,
1.8-3 cm tall and 1.4-2.3 cm thick (longer, taller handles on the longer knives).
"""
from __future__ import annotations

import numpy as np
from manifold3d import CrossSection, Manifold

from dexfg_framework.objects.generator import GeneratedObject, Param, Region, ShapeGenerator, box_region
from dexfg_framework.objects.shapes import box, extrude_polygon, hull, loft_x, round_offset, to_trimesh

_EDGE_THICKNESS = 0.0004   # the blade's thickness at the cutting edge (a blunt 0.4 mm, to stay a solid)
_DISC = 1e-4               # depth of the thin cross-section slabs hulled into the bolster
_N_CURVE = 24              # outline samples along the belly and along the dropping spine


def _rounded_section(x: float, thick: float, height: float, zc: float, corner: float) -> Manifold:
    """A thin slab at ``x`` whose y-z cross-section is a rounded rectangle (thick along y, height along z)."""
    r = min(corner, 0.49 * thick, 0.49 * height)
    cs = round_offset(CrossSection.square([thick - 2 * r, height - 2 * r], center=True), r, 32)
    # extrude along local z, then turn local (x, y, z) into world (y, z, x)
    m = cs.extrude(_DISC).translate([0, 0, -_DISC / 2])
    m = m.transform(np.array([[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]))
    return m.translate([x, 0.0, zc])


def _unit_rounded_rect(corner: float) -> CrossSection:
    """A 1 x 1 square centred at the origin with corners rounded by ``corner`` (< 0.5)."""
    return round_offset(CrossSection.square([1 - 2 * corner, 1 - 2 * corner], center=True), corner, 32)


class KnifeGenerator(ShapeGenerator):
    name = "knife"
    version = 1
    description = "kitchen knife (paring to chef's): tapered blade with a curved belly, optional bolster, handle"
    params = {
        "blade_length": Param(0.075, 0.250, 0.200),      # heel to tip, m (paring 7.5-10 cm, chef's 20-25 cm)
        "height_ratio": Param(0.17, 0.27, 0.225),         # blade height at the heel / blade length
        "blade_thickness": Param(0.0015, 0.0030, 0.0022),  # spine thickness at the heel
        "edge_flat": Param(0.20, 0.55, 0.40),             # share of the length where the edge is straight
        "belly": Param(1.5, 2.6, 2.0),                     # exponent of the edge's rise to the tip
        "tip_height": Param(0.25, 0.62, 0.38),            # tip height above the edge line / blade height
        "spine_flat": Param(0.35, 0.70, 0.50),            # share of the length where the spine is straight
        "spine_drop": Param(1.2, 2.0, 1.5),                # exponent of the spine's drop to the tip
        "bolster": Param(0.0, 1.0, 0.8),                   # > 0.5: a bolster between blade and handle
        "bolster_length": Param(0.008, 0.016, 0.012),
        "handle_extra": Param(-0.010, 0.012, 0.0),         # added to the handle length that grows with the blade
        "handle_height": Param(0.022, 0.030, 0.026),       # of a 25 cm knife; x0.82 for a 7.5 cm one
        "handle_thickness": Param(0.016, 0.023, 0.0195),   # of a 25 cm knife; x0.85 for a 7.5 cm one
        "butt_swell": Param(0.95, 1.15, 1.06),             # handle height near the butt / at the middle
        "handle_drop": Param(0.0, 0.004, 0.0015),          # how far the butt sits below the handle's front
    }
    keypoint_names = ("blade_tip", "heel", "spine_base", "edge_mid", "handle_end", "handle_top_mid")
    region_names = ("blade", "handle", "spine")

    def build(self, p):
        L, t = p["blade_length"], p["blade_thickness"]
        H = float(np.clip(L * p["height_ratio"], 0.016, 0.056))
        s = (L - 0.075) / 0.175                        # 0 for a paring knife, 1 for a 25 cm chef's knife
        z_heel, z_spine = -H / 2, H / 2
        z_tip = z_heel + p["tip_height"] * H
        xf, xs = p["edge_flat"] * L, p["spine_flat"] * L

        def edge_z(x):
            u = np.clip((x - xf) / (L - xf), 0.0, 1.0)
            return z_heel + (z_tip - z_heel) * u ** p["belly"]

        def spine_z(x):
            v = np.clip((x - xs) / (L - xs), 0.0, 1.0)
            return z_spine - (z_spine - z_tip) * v ** p["spine_drop"]

        # ---- blade: a convex outline (convex edge below, concave spine above), wedge-ground by a hull
        xe = np.concatenate([[0.0], np.linspace(xf, L, _N_CURVE + 1)])
        xsp = np.concatenate([np.linspace(L, xs, _N_CURVE + 1)[1:], [0.0]])
        outline = [(x, edge_z(x)) for x in xe] + [(x, spine_z(x)) for x in xsp]
        slab = extrude_polygon(outline, _EDGE_THICKNESS, axis="y")
        band = 0.15 * H
        x2 = xs - 0.002
        band2 = min(0.1 * H, 0.4 * (z_spine - edge_z(x2)))
        spine_heel = box((0.002, t, band), (0.001, 0, z_spine - band / 2))
        spine_far = box((0.002, 0.45 * t, band2), (x2 - 0.001, 0, z_spine - band2 / 2))
        blade = hull(slab, spine_heel, spine_far)

        # ---- bolster and handle
        has_bolster = p["bolster"] > 0.5
        bl = p["bolster_length"] if has_bolster else 0.0
        hl = 0.080 + 0.20 * L + p["handle_extra"]
        hh = p["handle_height"] * (0.82 + 0.18 * s)
        ht = p["handle_thickness"] * (0.85 + 0.15 * s)
        zc = max(0.0, z_spine - hh / 2 - 0.0015)        # handle top a little below the spine line
        x_front = -bl
        # handle: a loft of rounded-rectangle sections from the butt (rounded edges) to the front
        front = x_front + (0.002 if has_bolster else 0.0005)
        stations = [(0.0, 0.92, 0.90), (0.12, 0.90, 0.88), (0.5, 1.0, 1.0), (0.88, 1.02, p["butt_swell"]),
                    (1.0, 0.97, 0.96 * p["butt_swell"])]
        rr = min(0.005, 0.3 * ht)                       # rounding of the butt's edges
        x_end = x_front - hl
        rows = []                                       # (x, thickness, height, z centre), butt first
        for phi in np.linspace(0.0, np.pi / 2, 7):
            d = 2 * rr * (1 - np.sin(phi))
            rows.append((x_end + rr * (1 - np.cos(phi)), ht * 0.97 - d, hh * 0.96 * p["butt_swell"] - d))
        for u, ft, fh in stations[::-1][1:]:
            rows.append((front - u * (front - x_end), ht * ft, hh * fh))
        xs = np.array([r[0] for r in rows])
        zcs = zc - p["handle_drop"] * ((front - xs) / (front - x_end)) ** 2
        handle = loft_x(_unit_rounded_rect(0.4), xs, [r[1] for r in rows], [r[2] for r in rows], zcs)
        corner = 0.42 * ht
        # a tang inside the handle fuses the blade with it
        tang_len = 0.6 * hl
        tang = box((tang_len + 0.002, t, min(0.5 * hh, 0.8 * H)), (x_front - tang_len / 2 + 0.001, 0, zc))
        solid = blade + handle + tang
        if has_bolster:
            b_back = _rounded_section(x_front, 0.95 * ht, 0.95 * hh, zc, corner)
            b_front = _rounded_section(0.0005, 0.72 * ht, 1.08 * hh, zc - 0.04 * hh, 0.6 * corner)
            solid = solid + hull(b_back, b_front)
        mesh = to_trimesh(solid)

        i_mid = len(rows) - 3                           # the station at u = 0.5
        x_mid, h_mid, z_mid = xs[i_mid], rows[i_mid][2], zcs[i_mid]
        keypoints = {
            "blade_tip": np.array([L, 0.0, z_tip]),
            "heel": np.array([0.003, 0.0, z_heel]),
            "spine_base": np.array([min(0.012, 0.12 * L), 0.0, z_spine]),
            "edge_mid": np.array([0.5 * L, 0.0, float(edge_z(0.5 * L))]),
            "handle_end": np.array([x_end, 0.0, zcs[0]]),
            "handle_top_mid": np.array([x_mid, 0.0, z_mid + h_mid / 2]),
        }
        m = 0.003
        h_lo = min(zc - hh * p["butt_swell"] / 2 - p["handle_drop"], z_heel) - m
        h_hi = max(zc + hh * p["butt_swell"] / 2, z_spine) + m
        xb = x_front - hl - m
        spine_len = max(0.025, 0.3 * L)
        regions = {
            "blade": Region("blade", (box_region((L / 2 + 0.001, 0, 0), (L / 2 + 0.001 + m, t / 2 + m, H / 2 + m)),)),
            "handle": Region("handle", (box_region(((xb + 0.0005) / 2, 0, (h_lo + h_hi) / 2),
                                                   ((0.0005 - xb) / 2, ht / 2 + m, (h_hi - h_lo) / 2)),)),
            "spine": Region("spine", (box_region(((spine_len - 0.012) / 2, 0, z_spine - 0.0015),
                                                 ((spine_len + 0.012) / 2, ht / 2 + m, 0.0045)),)),
        }
        return GeneratedObject(mesh, keypoints, regions)
