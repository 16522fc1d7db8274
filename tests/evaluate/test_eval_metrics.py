"""Grasp evaluation metrics: Ferrari-Canny epsilon quality and penetration depth / volume."""
from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.optimize import minimize

from support import hand_model
from dexfg_framework.evaluate.penetration import (hand_object_penetration, overlap_volume, self_penetration,
                                                  voxel_centres)
from dexfg_framework.contact.quality import contact_wrenches, epsilon_quality, grasp_epsilon
from dexfg_framework.geometry.sdf import sdf_box
from dexfg_framework.registry import get_registry

H = 0.01  # half edge of the 2 cm test cube, metres
FACES = np.array([[H, 0, 0], [-H, 0, 0], [0, H, 0], [0, -H, 0], [0, 0, H], [0, 0, -H]])
#: twelve contacts, two per face, off the face centres (a generic force-closure set with friction)
_OFF = np.array([[0, 4, 4], [0, -4, -4], [4, 0, 4], [-4, 0, -4], [4, 4, 0], [-4, -4, 0]]) * 1e-3
TWO_PER_FACE = np.concatenate([FACES + _OFF, FACES - _OFF])


def _inward(points):
    """Inward normals of contacts on the faces of the cube [-H, H]^3."""
    return -np.where(np.abs(points) >= H - 1e-12, np.sign(points), 0.0)


def _support_minimum(w, starts=60, seed=0):
    """min over unit u of max_i u . w_i, by SLSQP on the epigraph form from random starts on the sphere."""
    d = w.shape[1]
    cons = [{"type": "eq", "fun": lambda x: x[:d] @ x[:d] - 1.0, "jac": lambda x: np.r_[2 * x[:d], 0.0]},
            {"type": "ineq", "fun": lambda x: x[d] - w @ x[:d], "jac": lambda x: np.c_[-w, np.ones(len(w))]}]
    rng = np.random.default_rng(seed)
    best = np.inf
    for _ in range(starts):
        u = rng.normal(size=d)
        u /= np.linalg.norm(u)
        r = minimize(lambda x: x[d], np.r_[u, (w @ u).max()], jac=lambda x: np.r_[np.zeros(d), 1.0],
                     constraints=cons, method="SLSQP", options={"ftol": 1e-12, "maxiter": 500})
        u = r.x[:d] / np.linalg.norm(r.x[:d])
        best = min(best, float((w @ u).max()))
    return best


# ---------------------------------------------------------------- epsilon quality

def test_wrenches_have_unit_edge_forces_inside_the_cone():
    w = contact_wrenches(FACES, _inward(FACES), np.zeros(3), mu=0.5, n_edges=8)
    assert w.shape == (48, 6)
    f = w[:, :3].reshape(6, 8, 3)
    np.testing.assert_allclose(np.linalg.norm(f, axis=-1), 1.0, atol=1e-12)
    cos = (f * _inward(FACES)[:, None]).sum(-1)
    np.testing.assert_allclose(cos, 1 / np.sqrt(1 + 0.25), atol=1e-12)  # every edge on the cone of half-angle atan(mu)
    # default torque length: the largest |p - centre| (here H): torque rows are (p x f) / H
    np.testing.assert_allclose(w[:8, 3:], np.cross(FACES[0], f[0]) / H, atol=1e-12)


def test_two_opposing_contacts_cannot_resist_torque_about_their_line():
    w = contact_wrenches(FACES[:2], _inward(FACES[:2]), np.zeros(3), mu=0.5)
    assert epsilon_quality(w) == 0.0


def test_frictionless_face_centres_give_the_octahedron_inradius():
    w = contact_wrenches(FACES, _inward(FACES), np.zeros(3), mu=0.0)
    assert epsilon_quality(w[:, :3]) == pytest.approx(1 / np.sqrt(3), abs=1e-9)
    assert epsilon_quality(w[:3, :3]) == 0.0  # fewer than d + 1 points


def test_epsilon_matches_the_support_function_minimum_in_6d():
    w = contact_wrenches(TWO_PER_FACE, _inward(TWO_PER_FACE), np.zeros(3), mu=0.5)
    eps = epsilon_quality(w)
    assert eps > 0
    assert eps == pytest.approx(_support_minimum(w), abs=1e-3)
    # one contact per face, off-centre, with mu = 0.3: the origin is outside the hull -> 0
    off = FACES + np.array([[0, 3, -2], [0, -4, 1], [2, 0, 5], [-1, 0, -3], [4, -2, 0], [-3, 1, 0]]) * 1e-3
    w_out = contact_wrenches(off, _inward(off), np.zeros(3), mu=0.3)
    assert _support_minimum(w_out, starts=30) < 0 and epsilon_quality(w_out) == 0.0


def test_more_friction_gives_a_larger_epsilon():
    lo = epsilon_quality(contact_wrenches(TWO_PER_FACE, _inward(TWO_PER_FACE), np.zeros(3), mu=0.3))
    hi = epsilon_quality(contact_wrenches(TWO_PER_FACE, _inward(TWO_PER_FACE), np.zeros(3), mu=0.8))
    assert 0 < lo < hi


def _cube_samples(n=3000, seed=0):
    rng = np.random.default_rng(seed)
    face = rng.integers(0, 6, n)
    p = rng.uniform(-H, H, (n, 3))
    axis, sign = face // 2, np.where(face % 2 == 0, 1.0, -1.0)
    p[np.arange(n), axis] = sign * H
    normals = np.zeros((n, 3))
    normals[np.arange(n), axis] = sign
    return p, normals


def test_grasp_epsilon_from_surface_samples():
    p, n = _cube_samples()
    far = np.full(len(p), 0.05)
    assert grasp_epsilon(p, n, far, np.zeros(3)) == (0.0, 0)
    # the hand touches a 3 mm patch around every face centre
    on_patch = (np.abs(p) < 0.003).sum(1) == 2
    eps, k = grasp_epsilon(p, n, np.where(on_patch, 0.0, 0.05), np.zeros(3))
    assert eps > 0 and 6 <= k <= 24  # a patch straddles at most 4 cells of the 1 cm grid
    # the +x patch alone pushes only towards -x: no force closure
    one = on_patch & (p[:, 0] == H)
    eps1, k1 = grasp_epsilon(p, n, np.where(one, 0.0, 0.05), np.zeros(3))
    assert eps1 == 0.0 and 1 <= k1 <= 4


# ---------------------------------------------------------------- penetration

def _box_sdf(lo, hi):
    c, half = (np.add(lo, hi)) / 2, torch.tensor((np.subtract(hi, lo)) / 2, dtype=torch.float64)
    return lambda x: sdf_box(torch.as_tensor(x - c, dtype=torch.float64), half).numpy()


def test_voxel_centres_cover_the_box_exactly():
    c = voxel_centres([0, 0, 0], [0.03, 0.02, 0.02], 0.0025)
    assert c.shape == (12 * 8 * 8, 3)
    np.testing.assert_allclose(c.min(0), [0.00125] * 3, atol=1e-15)
    np.testing.assert_allclose(c.max(0), [0.03 - 0.00125, 0.02 - 0.00125, 0.02 - 0.00125], atol=1e-15)


def test_overlap_volume_of_two_boxes():
    a = _box_sdf([0, 0, 0], [0.02, 0.02, 0.02])
    b = _box_sdf([0.01, 0, 0], [0.03, 0.02, 0.02])
    v = overlap_volume(a, b, [0, 0, 0], [0.03, 0.02, 0.02], voxel=0.0025)
    assert v == pytest.approx(0.01 * 0.02 * 0.02, rel=1e-9)  # 4 cm^3
    assert overlap_volume(a, b, [0, 0, 0], [0.03, 0.02, 0.02], voxel=0.0025, chunk=100) == v
    far = _box_sdf([0.05, 0, 0], [0.07, 0.02, 0.02])
    assert overlap_volume(a, far, [0, 0, 0], [0.07, 0.02, 0.02], voxel=0.0025) == 0.0


def test_hand_object_penetration_of_the_gripper():
    model = hand_model("parallel_gripper")
    obj = get_registry(load_entrypoints=False).category("mug").instance(0)
    q = model.named_pose("open", torch.float64)
    W = torch.eye(4, dtype=torch.float64)[None].clone()
    W[0, :3, 3] = torch.tensor([0.0, 0.0, 0.5])
    away = hand_object_penetration(model, q, W, obj)
    assert away == {"depth_cm": 0.0, "volume_cm3": 0.0}
    W[0, :3, 3] = torch.as_tensor(obj.mesh.bounds.mean(0))  # palm frame at the object's centre
    inside = hand_object_penetration(model, q, W, obj)
    assert inside["depth_cm"] > 0 and inside["volume_cm3"] > 0


def test_self_penetration_of_the_shadow_hand():
    model = hand_model("shadow")
    W = torch.eye(4, dtype=torch.float64)[None]
    clean = self_penetration(model, model.named_pose("open", torch.float64), W)
    assert clean["depth_cm"] < 0.05 and clean["volume_cm3"] == 0.0
    # thumb opposed and curled into a flexed index finger: thumb and index phalanges overlap
    q = model.actuated_from_dict(dict(THJ5=0.5, THJ4=1.22, THJ2=0.3, THJ1=0.8, FFJ3=1.4, FFJ2=1.0), torch.float64)
    assert float(model.self_penetration(model.forward_kinematics(q, W))) > 0
    hit = self_penetration(model, q, W)
    assert hit["depth_cm"] > 0 and hit["volume_cm3"] > 0
    # jointed neighbours overlap at their joints by design: a straight finger counts nothing,
    # so the flexed-finger pose's volume is the thumb-index overlap alone
    flexed = self_penetration(model, model.actuated_from_dict(dict(FFJ3=1.4, FFJ2=1.0), torch.float64), W)
    assert flexed == {"depth_cm": 0.0, "volume_cm3": 0.0}


def test_penetration_volumes_culled_by_the_shape_boxes_equal_the_full_voxel_count():
    """The volume counts ask the hand's SDF only about voxels in some collision shape's box, and the
    self-penetration's per-link query only about voxels inside the hand: the same counts as every
    voxel of the box asked (Shadow thumb curled into the index, and Allegro closed on a mug)."""
    import dexfg_framework.evaluate.penetration as pen

    def full_self_volume(model, q, W, voxel=0.0025):
        T, pts = pen._posed(model, q, W)
        allowed = model.link_collision_allowed()
        count = 0
        for x in pen._voxel_chunks(pts.numpy().min(0), pts.numpy().max(0), voxel, pen._HAND_CHUNK):
            inside = pen._hand_sdf(model, T, per_link=True)(x) < 0
            count += int((inside & ((inside.astype(np.float64) @ allowed) > 0)).any(1).sum())
        return 1e6 * count * voxel ** 3

    shadow = hand_model("shadow")
    W = torch.eye(4, dtype=torch.float64)[None]
    q = shadow.actuated_from_dict(dict(THJ5=0.5, THJ4=1.22, THJ2=0.3, THJ1=0.8, FFJ3=1.4, FFJ2=1.0), torch.float64)
    got = self_penetration(shadow, q, W)["volume_cm3"]
    assert got > 0 and got == full_self_volume(shadow, q, W)

    allegro = hand_model("allegro")
    obj = get_registry(load_entrypoints=False).category("mug").instance(0)
    q = allegro.named_pose("closed", torch.float64)
    W = torch.eye(4, dtype=torch.float64)[None].clone()
    W[0, :3, 3] = torch.as_tensor(obj.mesh.bounds.mean(0)) + torch.tensor([0.0, 0.0, 0.03], dtype=torch.float64)
    T, p = pen._posed(allegro, q, W)
    lo, hi = np.maximum(obj.mesh.bounds[0], p.numpy().min(0)), np.minimum(obj.mesh.bounds[1], p.numpy().max(0))
    culled = overlap_volume(pen._hand_sdf(allegro, T), obj.signed_distance_exact, lo, hi, 0.0025,
                            boxes_a=allegro.shape_bounds(T)[0].numpy())
    assert culled > 0 and culled == overlap_volume(pen._hand_sdf(allegro, T), obj.signed_distance_exact, lo, hi, 0.0025)
    assert hand_object_penetration(allegro, q, W, obj)["volume_cm3"] == pytest.approx(1e6 * culled, rel=1e-12)


# ---------------------------------------------------------------- published eps variants

def test_graspit_l1_and_linf_of_frictionless_face_contacts_by_hand():
    """Unit normal forces on the six faces of a cube (forces only): L1's set is the octahedron
    conv(+-e_i), in-radius 1/sqrt(3); L-infinity's the Minkowski sum of the segments [0, +-e_i],
    the cube [-1, 1]^3, in-radius 1; two contacts per face double the cube, not the octahedron."""
    from dexfg_framework.contact.quality import epsilon_l1, epsilon_linf, unit_normal_force_wrenches

    w = unit_normal_force_wrenches(FACES, _inward(FACES), np.zeros(3), mu=0.0, n_edges=1, torque_scale=1.0)[..., :3]
    assert epsilon_l1(w) == pytest.approx(1 / np.sqrt(3), abs=1e-9)
    assert epsilon_linf(w) == pytest.approx(1.0, abs=1e-6)
    w2 = unit_normal_force_wrenches(TWO_PER_FACE, _inward(TWO_PER_FACE), np.zeros(3), 0.0, 1, 1.0)[..., :3]
    assert epsilon_l1(w2) == pytest.approx(1 / np.sqrt(3), abs=1e-9)
    assert epsilon_linf(w2) == pytest.approx(2.0, abs=1e-6)
    assert epsilon_linf(w[:3]) == 0.0  # three faces: no closure


def test_graspit_linf_matches_the_explicit_minkowski_sum_with_friction():
    """Forces only, mu = 0.4, 3 edges per cone: the Minkowski sum of the six sets conv({0} U edges)
    built point by point (4^6 sums) and its hull's in-radius, against the support-function search."""
    import itertools

    from scipy.spatial import ConvexHull

    from dexfg_framework.contact.quality import epsilon_linf, unit_normal_force_wrenches

    w = unit_normal_force_wrenches(FACES, _inward(FACES), np.zeros(3), mu=0.4, n_edges=3, torque_scale=1.0)[..., :3]
    sets = [np.concatenate([np.zeros((1, 3)), wk]) for wk in w]
    sums = np.array([np.sum(c, axis=0) for c in itertools.product(*sets)])
    explicit = float(-ConvexHull(sums).equations[:, -1].max())
    assert epsilon_linf(w) == pytest.approx(explicit, abs=1e-4)


def test_both_graspit_variants_from_one_hull_equal_each_alone():
    """graspit_epsilons (the L1 hull built once, the evaluation's path) gives what epsilon_l1 and
    epsilon_linf give alone, and no start polished beyond the default finds a lower minimum here."""
    from dexfg_framework.contact.quality import epsilon_l1, epsilon_linf, graspit_epsilons, unit_normal_force_wrenches

    rng = np.random.default_rng(3)
    p = rng.normal(size=(14, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    w = unit_normal_force_wrenches(0.03 * p, -p, np.zeros(3), mu=0.5, n_edges=8, torque_scale=1 / 0.03)
    l1, linf = graspit_epsilons(w)
    assert l1 == epsilon_l1(w) > 0
    assert linf == epsilon_linf(w)
    assert linf == pytest.approx(epsilon_linf(w, refine=32), abs=1e-6)
    assert linf > l1  # each contact's force bounded alone: the larger set


def test_a_near_degenerate_wrench_set_that_stops_qhull_still_gets_its_in_radius():
    """The contacts of a GraspIt!-style grasp on the quick benchmark's thin knife (86 contacts,
    stored in data/): qhull's default options stop with a "wide merge" topology error on their
    wrenches, which used to be reported as eps 0 (no force closure). The in-radius is the joggled
    hull's (qhull's QJ, computed here), and L-infinity is above L1 as always."""
    from pathlib import Path

    from scipy.spatial import ConvexHull

    from dexfg_framework.contact.quality import graspit_epsilons, unit_normal_force_wrenches

    z = np.load(Path(__file__).parent / "data" / "thin_knife_contacts.npz")
    w = unit_normal_force_wrenches(z["points"], z["inward_normals"], z["centre"], 0.5, 8, 1.0 / float(z["radius"]))
    joggled = float(-ConvexHull(np.unique(w.reshape(-1, 6), axis=0), qhull_options="QJ").equations[:, -1].max())
    l1, linf = graspit_epsilons(w)
    assert joggled > 0.05
    assert l1 == pytest.approx(joggled, rel=1e-6)
    assert linf > l1


def test_own_eps_read_off_the_graspit_hull_equals_its_own_hull():
    """DexFG's own eps is computed from GraspIt!'s L1 hull scaled per axis (the evaluation builds one
    hull, not two): the same value as the hull of the scaled wrenches, and as grasp_epsilon."""
    from dexfg_framework.contact.quality import (_hull_in_radius, _scaled_in_radius, contact_wrenches,
                                                 epsilon_quality, unit_normal_force_wrenches)

    rng = np.random.default_rng(5)
    p = rng.normal(size=(9, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    centre, mu, radius, length = np.array([0.002, -0.001, 0.0]), 0.5, 0.04, 0.03
    w = unit_normal_force_wrenches(0.03 * p, -p, centre, mu, 8, 1 / radius).reshape(-1, 6)
    _, hull = _hull_in_radius(w)
    D = np.r_[[1 / np.sqrt(1 + mu ** 2)] * 3, [radius / (np.sqrt(1 + mu ** 2) * length)] * 3]
    own = epsilon_quality(contact_wrenches(0.03 * p, -p, centre, mu, 8, torque_length=length))
    assert own > 0
    assert _scaled_in_radius(hull, D) == pytest.approx(own, rel=1e-9)
    assert _scaled_in_radius(hull, D) == pytest.approx(epsilon_quality(w * D), rel=1e-9)


def test_unit_normal_force_edges_and_graspit_torque_length():
    from dexfg_framework.contact.quality import max_radius, unit_normal_force_wrenches

    w = unit_normal_force_wrenches(FACES, _inward(FACES), np.zeros(3), mu=0.5, n_edges=8, torque_scale=1 / H)
    f = w[..., :3]
    np.testing.assert_allclose((f * _inward(FACES)[:, None]).sum(-1), 1.0, atol=1e-12)  # unit normal component
    np.testing.assert_allclose(np.linalg.norm(f, axis=-1), np.sqrt(1 + 0.25), atol=1e-12)
    np.testing.assert_allclose(w[0, :, 3:], np.cross(FACES[0], f[0]) / H, atol=1e-12)
    corners = np.array([[x, y, z] for x in (-H, H) for y in (-H, H) for z in (-H, H)])
    assert max_radius(corners, np.zeros(3)) == pytest.approx(H * np.sqrt(3))


def test_dexgraspnet_q1_is_the_capped_in_radius_with_the_zero_wrench():
    from dexfg_framework.contact.quality import q1_dexgraspnet, unit_normal_force_wrenches

    q1 = q1_dexgraspnet(TWO_PER_FACE, _inward(TWO_PER_FACE), np.zeros(3), mu=0.5, n_edges=8, lambda_torque=10.0)
    w = unit_normal_force_wrenches(TWO_PER_FACE, _inward(TWO_PER_FACE), np.zeros(3), 0.5, 8, 10.0).reshape(-1, 6)
    assert 0 < q1 == pytest.approx(min(1.0, epsilon_quality(w)), abs=1e-9)  # 0 inside adds nothing
    assert q1_dexgraspnet(FACES[:2], _inward(FACES[:2]), np.zeros(3)) == 0.0  # no closure: 0 on the hull
    # torque weight 10 (metres, unscaled): a 2 cm cube's torques are small, so more weight, larger Q1
    assert q1_dexgraspnet(TWO_PER_FACE, _inward(TWO_PER_FACE), np.zeros(3), 0.5, 8, 100.0) > q1


# ---------------------------------------------------------------- functionality: which samples count

def test_a_robot_finger_touches_the_face_it_is_on_not_the_face_behind_a_thin_wall():
    """Object samples set around a real hand's surface, as the two faces of a 2.5 mm wall in front of
    it: the near face 2 mm out (normal towards the hand), the far face 4.5 mm out (normal away). Both
    are within the 5 mm contact distance; with the target's ``object_facing`` (sides "facing") the
    far face does not count as touched, without it (sides "both") it does."""
    from dexfg_framework.evaluate.metrics import demonstration_touches, grasp_touches
    from dexfg_framework.optim.target import GraspTarget

    model = hand_model("allegro")
    q = model.named_pose("open", torch.float64)
    W = torch.eye(4, dtype=torch.float64)[None]
    with torch.no_grad():
        T = model.forward_kinematics(q, W)
        x, n = (t[0] for t in model.surface_points(T))
        # hand samples on the shapes the distance is measured to, with free space in front of them
        # (not between two fingers)
        sd = model.signed_distance(T, torch.stack([x, x + 0.0045 * n, x + 0.012 * n]))
        free = (sd[0].abs() < 2e-4) & ((sd[1] - 0.0045).abs() < 2e-4) & (sd[2] > 0.011)
        x, n = x[free][::5], n[free][::5]
        near, far = x + 0.002 * n, x + 0.0045 * n
    assert len(x) > 30, len(x)
    points = torch.cat([near, far]).float()
    normals = torch.cat([-n, n]).float()
    is_near = np.r_[np.ones(len(x), bool), np.zeros(len(x), bool)]

    def target(facing):
        return GraspTarget(None, points, torch.ones(len(points)), {}, {}, {}, lambda p: p[..., 0],
                           object_facing=torch.ones(len(points), dtype=torch.bool) if facing else None,
                           object_normals=normals)

    with torch.no_grad():
        both = grasp_touches(model, T, target(False), 0.005)[0]
        facing = grasp_touches(model, T, target(True), 0.005)[0]
    assert both.all()
    np.testing.assert_array_equal(facing, is_near)
    # the demonstration's side: its map at the distance, and where it counts facing samples, only those
    t = target(True)
    t.object_facing[len(x):] = False
    np.testing.assert_array_equal(demonstration_touches(t, 0.005), is_near)
    assert demonstration_touches(target(False), 0.005).all()
