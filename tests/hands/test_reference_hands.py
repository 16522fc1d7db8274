"""The real dex-urdf files under shared/reference load as DexFG hands, unchanged.

``examples/reference_hands/{allegro,barrett,panda}_dexurdf`` point their ``hand.yaml`` at the
read-only reference URDFs (no copy). These tests check each folder end to end: the hand check,
DoF / DoA and the panda's mimic, forward kinematics against yourdfpy reading the same file,
the mesh collision shapes' signed distance, the anchors, and discovery through DEXFG_HAND_PATH.
Skipped where the reference data is not present (it only exists in the project's workspace).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from support import REFERENCE, ROOT, hand_model

REFERENCE_HANDS = REFERENCE / "hands"
EXAMPLES = ROOT / "examples" / "reference_hands"
#: folder -> (reference URDF under REFERENCE_HANDS, DoF, DoA)
HANDS = {
    "allegro_dexurdf": ("allegro_hand/allegro_hand_right.urdf", 16, 16),
    "barrett_dexurdf": ("barrett_bh8_282/bhand_model.urdf", 8, 8),
    "panda_dexurdf": ("franka_panda_hand/panda_gripper_glb.urdf", 2, 1),
}
MESH_HANDS = ["allegro_dexurdf", "barrett_dexurdf"]

pytestmark = pytest.mark.skipif(
    not REFERENCE_HANDS.is_dir(),
    reason=f"reference hands not found at {REFERENCE_HANDS} (only in the project's workspace)")


def _folder(name: str) -> Path:
    return EXAMPLES / name


@pytest.mark.parametrize("name", list(HANDS))
def test_folder_points_at_the_reference_file(name):
    """hand.yaml names the reference URDF itself; the folder holds no URDF copy."""
    from dexfg_framework.hands.description import load_hand_folder

    folder = _folder(name)
    desc = load_hand_folder(folder)
    assert desc.name == name
    assert desc.urdf.source.resolve() == (REFERENCE_HANDS / HANDS[name][0]).resolve()
    assert not [p for p in folder.iterdir() if p.suffix in (".urdf", ".xacro")], "no URDF copies in the folder"
    for f in ("hand.yaml", "anchors.yaml", "README.md"):
        assert (folder / f).is_file()


@pytest.mark.parametrize("name", list(HANDS))
def test_check_hand_passes(name):
    from dexfg_framework.hands.checks import check_hand

    assert check_hand(_folder(name)) == []


@pytest.mark.parametrize("name", list(HANDS))
def test_dof_doa(name):
    _, dof, doa = HANDS[name]
    model = hand_model(_folder(name))
    assert (model.dof, model.doa) == (dof, doa)
    assert (model.description.dof, model.description.doa) == (dof, doa)


def test_panda_mimic_coupling_applied():
    model = hand_model(_folder("panda_dexurdf"))
    assert model.actuated_joint_names == ["panda_finger_joint1"]
    [c] = model.description.couplings
    assert (c.follower, c.leader, c.multiplier, c.offset) == ("panda_finger_joint2", "panda_finger_joint1", 1.0, 0.0)
    q = torch.tensor([[0.0], [0.013], [0.04]], dtype=torch.float64)
    full = model.full_joint_angles(q)
    lead, follow = model.joint_names.index("panda_finger_joint1"), model.joint_names.index("panda_finger_joint2")
    torch.testing.assert_close(full[:, follow], full[:, lead], rtol=0, atol=0)
    torch.testing.assert_close(full[:, lead], q[:, 0], rtol=0, atol=0)
    # the fingers open symmetrically: inner pad faces q either side of the centre plane
    T = model.forward_kinematics(q, torch.tensor(model.T_root_palm))
    left, right = model.link_names.index("panda_leftfinger"), model.link_names.index("panda_rightfinger")
    np.testing.assert_allclose(T[:, left, 1, 3].numpy(), q[:, 0].numpy(), atol=1e-12)
    np.testing.assert_allclose(T[:, right, 1, 3].numpy(), -q[:, 0].numpy(), atol=1e-12)


@pytest.mark.parametrize("name", list(HANDS))
def test_forward_kinematics_matches_yourdfpy(name):
    """HandModel FK against yourdfpy reading the reference file directly, float64, random in-limit configs."""
    import yourdfpy

    model = hand_model(_folder(name))
    robot = yourdfpy.URDF.load(str(REFERENCE_HANDS / HANDS[name][0]), load_meshes=False,
                               build_collision_scene_graph=False)
    assert sorted(robot.actuated_joint_names) == sorted(model.actuated_joint_names)
    rng = np.random.default_rng(0)
    qs = np.concatenate([rng.uniform(model.lower, model.upper, (6, model.doa)),
                         model.lower[None], model.upper[None]])
    T = model.forward_kinematics(torch.tensor(qs, dtype=torch.float64),
                                 torch.tensor(model.T_root_palm, dtype=torch.float64)).numpy()
    root = model.description.urdf.root
    worst = 0.0
    for b, q in enumerate(qs):
        robot.update_cfg(dict(zip(model.actuated_joint_names, q)))
        for li, link in enumerate(model.link_names):
            ref = robot.get_transform(link, root)
            worst = max(worst, float(np.abs(T[b, li, :3, 3] - ref[:3, 3]).max()))
            np.testing.assert_allclose(T[b, li, :3, :3], ref[:3, :3], atol=1e-6, err_msg=f"{link} rotation")
    assert worst < 1e-6, f"{name}: FK differs from yourdfpy by {worst:.3g} m"


@pytest.mark.parametrize("name", MESH_HANDS)
def test_mesh_shapes_signed_distance_sign(name):
    """Mesh collision shapes: negative 2 mm inside the surface, positive 2 mm outside."""
    import trimesh

    model = hand_model(_folder(name))
    meshes = [s for s in model.shapes if s.kind == "mesh"]
    assert meshes, f"{name}: expected at least one mesh collision shape"
    for s in meshes:
        pts, faces = trimesh.sample.sample_surface(s.mesh, 200, seed=0)
        n = s.mesh.face_normals[faces]
        inside = s.signed_distance_np(pts - 0.002 * n)
        outside = s.signed_distance_np(pts + 0.002 * n)
        assert (inside < 0).all(), f"{s.link}: {(inside >= 0).sum()} points 2 mm inside read as outside"
        assert (outside > 0).all(), f"{s.link}: {(outside <= 0).sum()} points 2 mm outside read as inside"
        # the sampled surface point is 2 mm away, so no distance can be larger (edges make some
        # smaller); 2 % slack: libigl's fast-winding-number mode returns distances ~1 % off
        assert np.abs(inside).max() <= 0.00204 and np.abs(outside).max() <= 0.00204
        assert np.median(outside) == pytest.approx(0.002, abs=1e-4)
    # the model's own (grid) distance, used in optimisation, agrees in sign beyond its error bound
    T = model.forward_kinematics(model.named_pose("open", dtype=torch.float64))
    for s in meshes:
        # column of this shape in shape_signed_distance (shapes are grouped by kind there)
        k = model._shape_order.index(next(i for i, t in enumerate(model.shapes) if t is s))
        pts, faces = trimesh.sample.sample_surface(s.mesh, 100, seed=1)
        n = s.mesh.face_normals[faces]
        step = s.sdf_error + 0.001
        T_ws = (T[0, model.link_names.index(s.link)] @ torch.tensor(s.T_link_shape)).numpy()
        for sign in (-1.0, 1.0):
            p = (pts + sign * step * n) @ T_ws[:3, :3].T + T_ws[:3, 3]
            d = model.shape_signed_distance(T, torch.tensor(p)[None])[0, :, k].numpy()
            assert (np.sign(d) == sign).all(), f"{s.link}: grid SDF sign wrong at {sign * step * 1000:+.1f} mm"


@pytest.mark.parametrize("name", list(HANDS))
def test_anchors_on_link_surfaces(name):
    from dexfg_framework.hands.geometry import link_signed_distance_np

    model = hand_model(_folder(name))
    anchors = model.description.anchors.anchors
    assert {"palm_center"} <= {a.name for a in anchors}
    for finger in model.fingers:
        assert f"{finger}_tip" in {a.name for a in anchors}
        assert f"{finger}_distal_pad" in {a.name for a in anchors}
        assert {f"{finger}_tip", f"{finger}_dip"} <= set(model.keypoint_names)
    for a in anchors:
        d = float(link_signed_distance_np(model.shapes, a.link, np.array([a.xyz]))[0])
        assert abs(d) <= 0.003, f"{name}: anchor {a.name} is {d * 1000:+.2f} mm from link {a.link}"


def test_registry_finds_them_through_dexfg_hand_path(monkeypatch):
    from dexfg_framework.registry import get_registry

    monkeypatch.setenv("DEXFG_HAND_PATH", str(EXAMPLES))
    reg = get_registry(load_entrypoints=False)
    hands = reg.hands()
    for name in HANDS:
        assert name in hands, f"{name} not found; registry problems: {reg.problems}"
        assert hands[name].source == "DEXFG_HAND_PATH"
        assert hands[name].folder.resolve() == _folder(name).resolve()
    assert not [p for p in reg.problems if "reference_hands" in p], reg.problems
