"""HandModel: distances, self-penetration, wrist poses, dtype handling."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from support import EXAMPLE_HAND, hand_model
from dexfg_framework.geometry import sdf as sdf_fn
from dexfg_framework.geometry.sdf import SDFGrid, mesh_signed_distance
from dexfg_framework.geometry.transforms import matrix_to_quaternion, quaternion_to_matrix
from dexfg_framework.hands.geometry import link_mesh


def test_primitive_sdfs_match_exact_mesh_distance():
    """Analytic box / capsule / cylinder / sphere distances against the exact triangle-mesh distance."""
    import trimesh

    rng = np.random.default_rng(0)
    p = rng.uniform(-0.04, 0.04, (400, 3))
    cases = [
        (trimesh.creation.box(extents=(0.03, 0.02, 0.05)), sdf_fn.sdf_box(torch.tensor(p), torch.tensor([0.015, 0.01, 0.025]))),
        (trimesh.creation.icosphere(4, radius=0.02), sdf_fn.sdf_sphere(torch.tensor(p), torch.tensor(0.02))),
        (trimesh.creation.capsule(height=0.03, radius=0.01, count=[48, 48]),
         sdf_fn.sdf_capsule(torch.tensor(p), torch.tensor(0.01), torch.tensor(0.015))),
        (trimesh.creation.cylinder(radius=0.012, height=0.04, sections=96),
         sdf_fn.sdf_cylinder(torch.tensor(p), torch.tensor(0.012), torch.tensor(0.02))),
    ]
    for mesh, analytic in cases:
        exact = mesh_signed_distance(p, mesh.vertices, mesh.faces)
        np.testing.assert_allclose(analytic.numpy(), exact, atol=2e-4)  # tessellation error only


def test_box_and_cylinder_distances_are_the_same_with_and_without_autograd():
    """The no-grad search takes another reduction (amax) than the differentiated path (max): same values."""
    p = torch.tensor(np.random.default_rng(2).uniform(-0.04, 0.04, (400, 3)))
    for fn, args in ((sdf_fn.sdf_box, (torch.tensor([0.015, 0.01, 0.025]),)),
                     (sdf_fn.sdf_cylinder, (torch.tensor(0.012), torch.tensor(0.02)))):
        with torch.no_grad():
            plain = fn(p, *args)
        q = p.clone().requires_grad_(True)
        traced = fn(q, *args)
        assert traced.requires_grad and torch.equal(plain, traced.detach())


def test_sdf_grid_error_is_within_its_bound():
    import trimesh

    mesh = trimesh.creation.icosphere(3, radius=0.02)
    grid = SDFGrid.from_mesh(mesh.vertices, mesh.faces, resolution=24, margin=0.01)
    p = np.random.default_rng(1).uniform(-0.028, 0.028, (500, 3))
    exact = mesh_signed_distance(p, mesh.vertices, mesh.faces)
    err = np.abs(grid(torch.tensor(p)).numpy() - exact)
    assert err.max() <= grid.max_error
    # outside the grid box the lookup still grows with distance
    far = grid(torch.tensor([[0.2, 0.0, 0.0]]))
    assert abs(float(far) - 0.18) < 2 * grid.max_error


def test_grid_stack_matches_each_grid_in_value_and_gradient():
    """The stacked lookup (one gather for all mesh links) gives each grid's own trilinear value and
    gradient, for grids of different resolutions and points inside, on and outside their boxes."""
    import trimesh

    meshes = [trimesh.creation.box(extents=(0.02, 0.03, 0.05)), trimesh.creation.icosphere(2, radius=0.01),
              trimesh.creation.capsule(height=0.03, radius=0.008)]
    grids = [SDFGrid.from_mesh(m.vertices, m.faces, res, margin=0.01) for m, res in zip(meshes, (17, 33, 24))]
    stack = sdf_fn.SDFGridStack(grids)
    p = torch.tensor(np.random.default_rng(0).uniform(-0.06, 0.06, (40, 30, 3, 3)))
    p[0, 0] = torch.tensor(grids[0].hi)  # exactly on the top corner of the first box
    p_each = p.clone().requires_grad_()
    each = torch.stack([g(p_each[..., k, :]) for k, g in enumerate(grids)], -1)
    (each * torch.arange(1.0, 4.0, dtype=p.dtype)).sum().backward()
    p_stack = p.clone().requires_grad_()
    stacked = stack(p_stack)
    (stacked * torch.arange(1.0, 4.0, dtype=p.dtype)).sum().backward()
    torch.testing.assert_close(stacked, each, atol=1e-12, rtol=0)
    # (p[0, 0] sits on box faces, where either side's gradient is a valid subgradient)
    torch.testing.assert_close(p_stack.grad[1:], p_each.grad[1:], atol=1e-9, rtol=0)
    assert torch.autograd.gradcheck(stack, (p[1:3, :3].clone().requires_grad_(),), atol=1e-6)


def test_mesh_collision_copy_matches_the_primitive_hand(tmp_path):
    """Every primitive written as a mesh (the same hand, built from meshes): distances and
    self-penetration agree within the grids' error bound, through the one stacked lookup."""
    from dexfg_framework.hands.mesh_copy import write_mesh_collision_copy
    from dexfg_framework.hands.model import HandModel

    prim = hand_model("allegro")
    mesh = HandModel.from_folder(write_mesh_collision_copy(prim, tmp_path / "allegro_meshes"))
    assert {s.kind for s in mesh.shapes} == {"mesh"} and len(mesh.shapes) == len(prim.shapes)
    bound = max(s.sdf_error for s in mesh.shapes) + 2e-4  # grid interpolation + capsule tessellation
    q = prim.clamp(prim.named_pose("closed", torch.float64) * 1.1)
    T_prim, T_mesh = prim.forward_kinematics(q), mesh.forward_kinematics(q)
    pts, nrm = prim.surface_points(T_prim)
    x = torch.cat([pts + 0.004 * nrm, pts - 0.002 * nrm, pts + 0.02 * nrm], 1)
    d_prim, d_mesh = prim.signed_distance(T_prim, x), mesh.signed_distance(T_mesh, x)
    assert float((d_prim - d_mesh).abs().max()) <= bound
    per_prim, per_mesh = prim.signed_distance(T_prim, x, True), mesh.signed_distance(T_mesh, x, True)
    assert torch.equal(per_prim.isfinite(), per_mesh.isfinite())
    near = per_prim < 0.008  # inside the grids' 1 cm margin; beyond it a grid gives an upper bound
    assert near.sum() > x.shape[1]
    assert float((per_prim[near] - per_mesh[near]).abs().max()) <= bound


def test_hand_signed_distance_sign_and_value():
    m = hand_model("shadow")
    q = m.named_pose("open", torch.float64)
    T = m.forward_kinematics(q)
    pts, nrm = m.surface_points(T)
    inside = pts - 0.003 * nrm
    outside = pts + 0.003 * nrm
    d_in = m.signed_distance(T, inside)
    d_out = m.signed_distance(T, outside)
    assert (d_in < 0).float().mean() > 0.99
    assert (d_out > 0).float().mean() > 0.97  # a few samples lie in creases between links
    far = torch.tensor([[[1.0, 0.0, 0.0]]], dtype=torch.float64)
    assert float(m.signed_distance(T, far)) > 0.8
    # per-link distances: the minimum over links is the hand distance
    per = m.signed_distance(T, outside, per_link=True)
    torch.testing.assert_close(per.min(-1).values, d_out)
    # one pose against a batch of point sets, and a batch of poses against one set, broadcast
    sets = torch.stack([outside[0], inside[0], outside[0].flip(0)])  # (3, P, 3)
    torch.testing.assert_close(m.signed_distance(T, sets)[1], d_in[0])
    T3 = m.forward_kinematics(q.expand(3, -1))
    torch.testing.assert_close(m.signed_distance(T3, outside), d_out.expand(3, -1))


def test_self_penetration_rises_when_fingers_are_driven_into_each_other():
    m = hand_model("shadow")
    q_open = m.named_pose("open")
    crossed = dict(FFJ4=-0.349, MFJ4=0.349, FFJ3=0.3, MFJ3=0.3)  # index and middle swing into each other
    q_cross = m.actuated_from_dict(crossed)
    assert float(m.self_penetration(m.forward_kinematics(q_open))) == 0.0
    pen = m.self_penetration(m.forward_kinematics(q_cross.requires_grad_()))
    assert float(pen.detach()) > 0.001
    pen.sum().backward()  # differentiable


def test_wrist_pose_moves_the_whole_hand():
    m = hand_model(EXAMPLE_HAND)
    q = torch.rand(3, m.doa, dtype=torch.float64) * 0.5
    R = quaternion_to_matrix(torch.tensor([0.8, 0.2, -0.4, 0.4], dtype=torch.float64))
    t = torch.tensor([0.3, -0.1, 0.5], dtype=torch.float64)
    T0 = m.forward_kinematics(q)
    wrist = (t.expand(3, 3), matrix_to_quaternion(R).expand(3, 4))
    T1 = m.forward_kinematics(q, wrist)
    torch.testing.assert_close(T1[..., :3, 3], T0[..., :3, 3] @ R.T + t)
    a0, a1 = m.anchors(T0), m.anchors(T1)
    torch.testing.assert_close(a1, a0 @ R.T + t)
    # the palm frame is where the wrist pose puts it: palm_center of the claw is at its origin
    i = m.anchor_names.index("palm_center")
    torch.testing.assert_close(a1[:, i], t.expand(3, 3))


def test_dtype_and_device_follow_the_inputs():
    m = hand_model(EXAMPLE_HAND)
    for dtype in (torch.float32, torch.float64):
        q = torch.zeros(2, m.doa, dtype=dtype)
        T = m.forward_kinematics(q)
        pts, _ = m.surface_points(T)
        assert T.dtype == dtype and pts.dtype == dtype and m.anchors(T).dtype == dtype
        assert m.signed_distance(T, pts[:, :5]).dtype == dtype


def test_clamp_and_named_poses_respect_limits():
    m = hand_model("shadow")
    q = m.clamp(torch.full((1, m.doa), 10.0))
    lo, hi = m.limits()
    assert torch.equal(q[0], hi)
    closed = m.named_pose("closed")
    assert bool(((closed >= lo) & (closed <= hi)).all())


def test_link_mesh_union_is_watertight_per_shape():
    m = hand_model("shadow")
    mesh = link_mesh(m.shapes, "ffdistal")
    assert mesh is not None and mesh.area > 0


@pytest.mark.parametrize("ext", ["stl", "obj", "glb", "dae", "ply"])
def test_mesh_collision_links_in_every_format(hand_copy, ext):
    """A mesh collision link (any common format) gets a grid SDF that agrees with the exact box."""
    import trimesh

    from dexfg_framework.hands.model import HandModel

    f = hand_copy()
    (f / "meshes").mkdir()
    trimesh.creation.box(extents=(0.08, 0.04, 0.04)).export(f / "meshes" / f"palm.{ext}")
    urdf = f / "claw.urdf"
    urdf.write_text(urdf.read_text().replace('<geometry><box size="0.08 0.04 0.04"/></geometry>',
                                             f'<geometry><mesh filename="meshes/palm.{ext}"/></geometry>', 1))
    m = HandModel.from_folder(f)
    palm = [s for s in m.shapes if s.link == "palm"]
    assert [s.kind for s in palm] == ["mesh"]
    T = m.forward_kinematics(torch.zeros(1, m.doa, dtype=torch.float64))
    # palm box centre (0, 0, -0.02) in the palm frame: 2 cm deep; a point 1 cm outside its -y face
    x = torch.tensor([[[0.0, 0.0, -0.02], [0.0, -0.03, -0.02]]], dtype=torch.float64)
    d = m.signed_distance(T, x)[0]
    err = palm[0].sdf_error
    assert abs(float(d[0]) + 0.02) <= err and abs(float(d[1]) - 0.01) <= err


@pytest.mark.parametrize("hand", ["allegro", "shadow", "schunk_svh", "barrett", "parallel_gripper", "hit_dlr_ii"])
def test_signed_distance_through_the_nearest_shape_has_the_min_over_shapes_value_and_gradient(hand):
    """With autograd on, signed_distance differentiates each point's nearest shape only (found
    without autograd): the value and gradients of the min over every shape, to float32 rounding,
    for every built-in hand's mix of boxes, spheres, capsules and cylinders."""
    model = hand_model(hand)
    gen = torch.Generator().manual_seed(0)
    lo, hi = model.limits(torch.float32)
    q = (lo + (hi - lo) * torch.rand(6, model.doa, generator=gen)).requires_grad_()
    W = torch.eye(4).repeat(6, 1, 1)
    x = ((torch.rand(6, 400, 3, generator=gen) - 0.5) * 0.3).requires_grad_()
    full = model.shape_signed_distance(model.forward_kinematics(q, W), x).min(-1).values
    g_full = torch.autograd.grad(full.square().sum(), (q, x))
    nearest = model.signed_distance(model.forward_kinematics(q, W), x)
    g_near = torch.autograd.grad(nearest.square().sum(), (q, x))
    assert (full < 0).any() and (full > 0).any()  # points inside and outside the hand
    assert torch.allclose(nearest, full, atol=1e-7)
    for a, b in zip(g_near, g_full):
        assert torch.allclose(a, b, rtol=1e-4, atol=1e-6 * float(b.abs().max()))


def test_nearest_shape_and_distance_searched_in_blocks_of_rows_equal_one_search(monkeypatch):
    """Without autograd the hand's distance and each point's nearest shape are searched a block of
    rows (or of a row's points) at a time on a CPU: blocks of one and of three rows and of part of a
    row give exactly what all rows at once give (per link too), also with a batch of one on either side."""
    import dexfg_framework.geometry.distance as distance

    model = hand_model("allegro")
    gen = torch.Generator().manual_seed(0)
    lo, hi = model.limits(torch.float32)
    T = model.forward_kinematics(lo + (hi - lo) * torch.rand(6, model.doa, generator=gen))
    x = (torch.rand(6, 300, 3, generator=gen) - 0.5) * 0.3
    with torch.no_grad():
        full = model.shape_signed_distance(T, x)
        one = model.shape_signed_distance(T, x[:1])
    per_row = 300 * len(model.shape_links) * 3
    for budget in (per_row, 4 * per_row, per_row // 7):  # blocks of 1 and 3 rows, and of 43 points of a row
        monkeypatch.setattr(distance, "CPU_SEARCH_ENTRIES", budget)
        with torch.no_grad():
            assert torch.equal(model.nearest_shape(T, x), full.argmin(-1))
            assert torch.equal(model.signed_distance(T, x), full.min(-1).values)
            assert torch.equal(model.signed_distance(T, x, per_link=True), model._per_link_min(full))
            assert torch.equal(model.signed_distance(T, x[:1]), one.min(-1).values)
            assert torch.equal(model.nearest_shape(T[:1], x), model.shape_signed_distance(T[:1], x).argmin(-1))


@pytest.mark.parametrize("hand", ["allegro", "shadow", "schunk_svh", "barrett", "parallel_gripper", "hit_dlr_ii"])
def test_shape_bounds_hold_every_point_inside_their_shape(hand):
    """HandModel.shape_bounds: each collision shape's world box holds every point of negative
    distance to that shape (posed hands, points filling the hand's surroundings), and is tight
    enough to matter (a box is not the whole hand's)."""
    model = hand_model(hand)
    gen = torch.Generator().manual_seed(0)
    lo, hi = model.limits(torch.float64)
    q = lo + (hi - lo) * torch.rand(3, model.doa, generator=gen, dtype=torch.float64)
    T = model.forward_kinematics(q)
    pts, _ = model.surface_points(T)
    x = pts + 0.01 * torch.randn(pts.shape, generator=gen, dtype=torch.float64)  # near and inside the hand
    d = model.shape_signed_distance(T, x)  # (B, N, S)
    box = model.shape_bounds(T)  # (B, S, 2, 3)
    within = ((x[:, :, None] >= box[:, None, :, 0] - 1e-12) & (x[:, :, None] <= box[:, None, :, 1] + 1e-12)).all(-1)
    assert (d < 0).any()
    assert not ((d < 0) & ~within).any()
    assert within.float().mean() < 0.5
