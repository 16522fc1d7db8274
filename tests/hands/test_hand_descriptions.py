"""Lint and kinematics checks run on every built-in hand folder (and the example plugin's hand)."""
from __future__ import annotations

import io
import re

import numpy as np
import pytest
import torch
import yourdfpy

from support import BUILTIN_HANDS, EXAMPLE_HAND, EXPECTED_DOF_DOA, HAND_DIR, hand_model
from dexfg_framework import canonical
from dexfg_framework.hands.checks import check_hand
from dexfg_framework.hands.geometry import link_signed_distance_np

ALL = BUILTIN_HANDS + ["example"]


def _model(name):
    return hand_model(EXAMPLE_HAND if name == "example" else name)


def test_all_seven_builtin_hands_are_present():
    folders = sorted(p.name for p in HAND_DIR.iterdir() if (p / "hand.yaml").is_file())
    assert folders == BUILTIN_HANDS


@pytest.mark.parametrize("name", BUILTIN_HANDS)
def test_folder_layout(name):
    folder = HAND_DIR / name
    for f in ("README.md", "LICENSE", "hand.yaml", "anchors.yaml"):
        assert (folder / f).is_file(), f"{folder}/{f} missing"
    readme = (folder / "README.md").read_text()
    # a "## Source" section that lists where each part came from (at least one "- " item)
    section = re.search(r"^## Source[^\n]*\n+((?:- .*\n(?:  .*\n)*)+)", readme, re.M)
    assert section, f"{folder}/README.md: no '## Source' section listing the sources"
    assert len((folder / "LICENSE").read_text().strip()) > 200, f"{folder}/LICENSE is not a licence text"


@pytest.mark.parametrize("name", ALL)
def test_check_passes(name):
    assert check_hand(EXAMPLE_HAND if name == "example" else HAND_DIR / name) == []


@pytest.mark.parametrize("name", BUILTIN_HANDS)
def test_dof_and_doa_as_in_the_paper(name):
    m = _model(name)
    assert (m.dof, m.doa) == EXPECTED_DOF_DOA[name]


def test_human_hand_is_the_full_canonical_hand():
    m = _model("human")
    assert m.anchor_names == list(canonical.ANCHOR_NAMES)
    assert set(m.spec.segments.values()) == set(canonical.SEGMENTS)
    assert {e.canonical for e in m.spec.joint_map.values()} == set(canonical.JOINTS)
    assert m.keypoint_names == list(canonical.KEYPOINTS)


def _random_q(m, n, seed):
    rng = np.random.default_rng(seed)
    return torch.tensor(rng.uniform(m.lower, m.upper, (n, m.doa)), dtype=torch.float64)


@pytest.mark.parametrize("name", ALL)
def test_fk_matches_yourdfpy_with_couplings(name):
    """pytorch-kinematics + our coupling map agree with yourdfpy (which applies <mimic> itself)."""
    m = _model(name)
    u = yourdfpy.URDF.load(io.StringIO(m.description.coupled_urdf_xml()), build_scene_graph=True,
                           load_meshes=False, build_collision_scene_graph=False,
                           mesh_dir=str(m.description.folder))
    assert sorted(u.actuated_joint_names) == sorted(m.actuated_joint_names)
    q = _random_q(m, 6, seed=1)
    T = m.forward_kinematics(q, torch.tensor(m.T_root_palm)).numpy()  # root frame = world
    worst = 0.0
    for b in range(len(q)):
        u.update_cfg({n: float(v) for n, v in zip(m.actuated_joint_names, q[b])})
        for i, link in enumerate(m.link_names):
            ref = u.get_transform(link, u.base_link)
            worst = max(worst, np.abs(ref[:3, 3] - T[b, i, :3, 3]).max())
            assert np.allclose(ref[:3, :3], T[b, i, :3, :3], atol=1e-6), link
    assert worst < 1e-6, worst


@pytest.mark.parametrize("name", ALL)
def test_couplings_are_applied(name):
    m = _model(name)
    q = _random_q(m, 3, seed=2)
    full = m.full_joint_angles(q)
    for c in m.description.couplings:
        lead = q[:, m.actuated_joint_names.index(c.leader)]
        torch.testing.assert_close(full[:, m.joint_names.index(c.follower)], c.multiplier * lead + c.offset)
    for i, n in enumerate(m.actuated_joint_names):
        torch.testing.assert_close(full[:, m.joint_names.index(n)], q[:, i])


@pytest.mark.parametrize("name", ALL)
def test_anchors_lie_on_their_link_surface(name):
    m = _model(name)
    for a in m.description.anchors.anchors:
        d = link_signed_distance_np(m.shapes, a.link, np.array([a.xyz]))[0]
        assert abs(d) < 0.003, (a.name, a.link, d)
        assert m.spec.segments[a.link] == canonical.ANCHORS[a.name]


@pytest.mark.parametrize("name", ALL)
def test_anchor_gradients_match_finite_differences(name):
    m = _model(name)
    q0 = _random_q(m, 2, seed=3) * 0.8 + 0.1 * torch.tensor(m.lower + m.upper)  # away from the limits
    wrist = torch.tensor([[0.1, -0.2, 0.3, 0.9, 0.1, -0.3, 0.2]] * 2, dtype=torch.float64)

    def f(q):
        return m.anchors(m.forward_kinematics(q, wrist))

    assert torch.autograd.gradcheck(f, (q0.requires_grad_(),), eps=1e-6, atol=1e-6, rtol=1e-4)


@pytest.mark.parametrize("name", ALL)
def test_open_pose_is_free_of_self_penetration(name):
    m = _model(name)
    assert float(m.self_penetration(m.forward_kinematics(m.named_pose("open")))) == 0.0


@pytest.mark.parametrize("name", ALL)
def test_surface_samples_lie_on_the_surface_with_unit_normals(name):
    m = _model(name)
    s = m.surface
    assert len(s.points) >= 0.9 * m.spec.surface_points
    np.testing.assert_allclose(np.linalg.norm(s.normals, axis=1), 1.0, atol=1e-6)
    for li in np.unique(s.link_index)[:6]:
        sel = s.link_index == li
        d = link_signed_distance_np(m.shapes, m.link_names[li], s.points[sel])
        assert np.abs(d).max() < 5e-4, m.link_names[li]
    # every mapped segment gets samples, labelled with its segment index
    segs = {canonical.SEGMENT_INDEX[v] for v in m.spec.segments.values()}
    assert segs <= set(s.segment.tolist())


@pytest.mark.parametrize("name", ALL)
def test_closed_pose_flexes_fingertips_towards_the_palm_side(name):
    """Closing moves every fingertip keypoint towards +z of the palm frame or towards the palm centre."""
    m = _model(name)
    kp_open = m.keypoints(m.forward_kinematics(m.named_pose("open", torch.float64)))
    kp_closed = m.keypoints(m.forward_kinematics(m.named_pose("closed", torch.float64)))
    tips = [i for i, n in enumerate(m.keypoint_names) if n.endswith("_tip")]
    moved_in = (kp_closed[0, tips].norm(dim=-1) < kp_open[0, tips].norm(dim=-1)) | \
               (kp_closed[0, tips, 2] > kp_open[0, tips, 2] + 1e-3)
    assert bool(moved_in.all()), [m.keypoint_names[i] for i, ok in zip(tips, moved_in) if not ok]


def test_spec_hash_names_the_hand_not_where_its_folder_is(hand_copy):
    """Weights and datasets record the hand's spec hash; a checkout elsewhere (xacro writes the
    folder's path into the URDF) must give the same hash, an edited hand another."""
    from dexfg_framework.hands.description import load_hand_folder

    a, b = hand_copy("allegro"), hand_copy("allegro")
    assert a != b
    assert load_hand_folder(a).spec_hash() == load_hand_folder(b).spec_hash() == load_hand_folder(
        HAND_DIR / "allegro").spec_hash()
    text = (b / "hand.yaml").read_text()
    (b / "hand.yaml").write_text(text + "\n# edited\n")
    assert load_hand_folder(b).spec_hash() != load_hand_folder(a).spec_hash()
