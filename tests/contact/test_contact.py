"""Contact extraction: the paper's equations on scenes whose answer is known, and on demonstrations."""
from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh

from dexfg_framework import canonical
from dexfg_framework.contact.extract import ContactMaps, ContactParams, contact_value, extract_contact
from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.objects.mesh import ObjectMesh

SEG = canonical.SEGMENT_INDEX


def test_contact_value_follows_the_paper_with_d_in_centimetres():
    d = np.array([-0.003, 0.0, 0.005, 0.01, 0.02, 0.1])
    v = contact_value(d)
    expected = 1 - 2 * (1 / (1 + np.exp(-2 * np.maximum(d * 100, 0))) - 0.5)
    np.testing.assert_allclose(v, expected)
    assert v[0] == v[1] == 1.0 and v[-1] < 1e-6  # truncated inside, ~0 far away
    assert np.all(np.diff(v[1:]) < 0)


def _two_finger_scene(tmp_path):
    """A 10 x 6 x 2 cm plate (top at z = 0) touched by two spheres: index distal at x = -3 cm and
    thumb distal at x = +3 cm; a captured-hand .npz as a MANO capture would come in."""
    plate = trimesh.creation.box(extents=(0.10, 0.06, 0.02))
    plate.apply_translation((0, 0, -0.01))
    parts, seg = [], []
    for x, s in ((-0.03, SEG["index_distal"]), (0.03, SEG["thumb_distal"])):
        ball = trimesh.creation.icosphere(4, radius=0.008)
        ball.apply_translation((x, 0, 0.008))  # resting on the top face
        parts.append(ball)
        seg.append(np.full(len(ball.vertices), s))
    hand = trimesh.util.concatenate(parts)
    anchors = np.full((41, 3), np.nan)
    anchors[canonical.ANCHOR_INDEX["index_tip"]] = (-0.03, 0, 0.0)
    anchors[canonical.ANCHOR_INDEX["thumb_tip"]] = (0.03, 0, 0.0)
    path = tmp_path / "capture.npz"
    np.savez(path, vertices=hand.vertices, faces=hand.faces, vertex_segment=np.concatenate(seg), anchors=anchors)
    return ObjectMesh("plate", plate), PosedHand.from_mesh_file(path)


def test_knuckle_and_anchor_labels_on_a_scene_built_by_hand(tmp_path):
    obj, hand = _two_finger_scene(tmp_path)
    maps = extract_contact(obj, hand, ContactParams(n_object_points=4000, seed=1))
    P, c = maps.object_points, maps.object_contact
    assert 0.0 <= c.min() and c.max() <= 1.0
    under_index = np.linalg.norm(P - [-0.03, 0, 0], axis=1) < 0.002
    far = np.linalg.norm(P[:, :2] - [0, 0.025], axis=1) < 0.005  # top face, away from both spheres
    assert under_index.any() and c[under_index].min() > 0.9
    assert c[far].max() < 0.15
    labelled = maps.object_in_contact
    assert set(np.unique(maps.object_segment[labelled])) == {SEG["index_distal"], SEG["thumb_distal"]}
    left = labelled & (P[:, 0] < 0)
    assert np.all(maps.object_segment[left] == SEG["index_distal"])
    assert np.all(maps.object_segment[labelled & (P[:, 0] > 0)] == SEG["thumb_distal"])
    assert maps.anchor_names == ["thumb_tip", "index_tip"]  # canonical order
    assert np.all(maps.object_anchor[left] == maps.anchor_names.index("index_tip"))
    assert np.all(maps.object_segment[~labelled] == -1)
    # hand side: the sphere bottoms touch (value ~1), their tops are 1.6 cm away
    bottom = hand.points[:, 2] < 0.0005
    top = hand.points[:, 2] > 0.0155
    assert maps.hand_contact[bottom].min() > 0.9 and maps.hand_contact[top].max() < 0.1
    assert maps.segment_counts().keys() == {"index_distal", "thumb_distal"}


def test_contact_maps_round_trip(tmp_path):
    obj, hand = _two_finger_scene(tmp_path)
    maps = extract_contact(obj, hand)
    back = ContactMaps.load(maps.save(tmp_path / "maps.npz"))
    np.testing.assert_array_equal(back.object_segment, maps.object_segment)
    assert back.anchor_names == maps.anchor_names and back.params == maps.params


def test_human_hand_model_contact_matches_its_own_geometry():
    """A human-hand demonstration: touching segments give contact ~1, the rest of the object ~0."""
    from support import hand_model
    from dexfg_framework.contact.author import pose_to_wrist

    human = hand_model("human")
    q = human.named_pose("open", torch.float64)
    # a plate under the open palm, 1 mm below its palmar surface (palm frame z points out of the palm)
    plate = trimesh.creation.box(extents=(0.3, 0.3, 0.02))
    plate.apply_translation((0, 0, -0.011))
    wrist = pose_to_wrist([0, 0, 0.0], [0, 1, 0, 0])  # palm frame z pointing down, at the plate top
    hand = PosedHand.from_model(human, q, wrist)
    maps = extract_contact(ObjectMesh("plate", plate), hand, ContactParams(n_object_points=4000))
    counts = maps.segment_counts()
    assert "palm" in counts and counts["palm"] == max(counts.values())
    assert maps.object_contact.max() > 0.95
    touching_palm = (maps.hand_segment == SEG["palm"]) & (np.abs(maps.hand_points[:, 2]) < 1e-6)
    np.testing.assert_allclose(maps.hand_contact[touching_palm], contact_value(np.array(0.001)), atol=1e-6)


@pytest.mark.parametrize("bad, message", [
    ({"vertex_segment": np.full(10, 40)}, "vertex_segment must be"),
    ({"anchors": np.zeros((5, 3))}, "anchors must be (41, 3)"),
])
def test_bad_hand_mesh_files_are_refused(tmp_path, bad, message):
    from dexfg_framework.errors import SpecError

    data = {"vertices": np.zeros((10, 3)), "faces": np.zeros((2, 3), int), "vertex_segment": np.zeros(10, int),
            "anchors": np.zeros((41, 3))}
    data.update(bad)
    np.savez(tmp_path / "h.npz", **data)
    with pytest.raises(SpecError, match=message.replace("(", r"\(").replace(")", r"\)")):
        PosedHand.from_mesh_file(tmp_path / "h.npz")
    np.savez(tmp_path / "g.npz", vertices=np.zeros((3, 3)))
    with pytest.raises(SpecError, match="field 'faces'"):
        PosedHand.from_mesh_file(tmp_path / "g.npz")


def _pinch_scene(tmp_path):
    """A 10 x 6 cm plate 3 mm thick (top z = 0, under the contact distance) pinched off-centre: the
    index distal sphere rests on the top face at x = -3 cm, the thumb distal sphere on the bottom
    face at x = +3 cm."""
    plate = trimesh.creation.box(extents=(0.10, 0.06, 0.003))
    plate.apply_translation((0, 0, -0.0015))
    parts, seg = [], []
    for x, z, s in ((-0.03, 0.008, SEG["index_distal"]), (0.03, -0.003 - 0.008, SEG["thumb_distal"])):
        ball = trimesh.creation.icosphere(4, radius=0.008)
        ball.apply_translation((x, 0, z))
        parts.append(ball)
        seg.append(np.full(len(ball.vertices), s))
    hand = trimesh.util.concatenate(parts)
    anchors = np.full((41, 3), np.nan)
    path = tmp_path / "pinch.npz"
    np.savez(path, vertices=hand.vertices, faces=hand.faces, vertex_segment=np.concatenate(seg), anchors=anchors)
    return ObjectMesh("thin_plate", plate), PosedHand.from_mesh_file(path)


def test_contact_on_a_thin_part_counts_the_face_the_finger_is_on_not_the_one_behind_it(tmp_path):
    """Through a 3 mm plate each finger comes within 5 mm of both faces: "both" counts the face
    behind it as touched too, "facing" only the face the finger rests on (and the thumb's face
    below, where the thumb is), so the index's region holds no sample of the bottom face."""
    obj, hand = _pinch_scene(tmp_path)
    params = dict(n_object_points=6000, seed=2)
    both = extract_contact(obj, hand, ContactParams(**params, sides="both"))
    facing = extract_contact(obj, hand, ContactParams(**params, sides="facing"))
    P = both.object_points
    top, bottom = P[:, 2] > -1e-4, P[:, 2] < -0.003 + 1e-4
    under_index, under_thumb = np.abs(P[:, 0] + 0.03) < 0.004, np.abs(P[:, 0] - 0.03) < 0.004
    # the contact map itself is the paper's equation either way
    np.testing.assert_allclose(both.object_contact, facing.object_contact, atol=1e-12)
    assert both.object_in_contact[bottom & under_index].sum() > 5 and both.object_in_contact[top & under_thumb].sum() > 5
    assert not facing.object_in_contact[bottom & under_index].any()
    assert not facing.object_in_contact[top & under_thumb].any()
    assert facing.object_in_contact[top & under_index].sum() == both.object_in_contact[top & under_index].sum()
    assert facing.object_in_contact[bottom & under_thumb].sum() == both.object_in_contact[bottom & under_thumb].sum()
    assert set(np.unique(facing.object_segment[bottom & facing.object_in_contact])) == {SEG["thumb_distal"]}
    assert set(np.unique(facing.object_segment[top & facing.object_in_contact])) == {SEG["index_distal"]}
    # maps saved before the flag existed load as "every sample faces the hand"
    path = facing.save(tmp_path / "maps.npz")
    np.testing.assert_array_equal(ContactMaps.load(path).object_faces_hand, facing.object_faces_hand)
    with np.load(path) as z:
        old = {k: z[k] for k in z.files if k != "object_faces_hand"}
    np.savez(tmp_path / "old.npz", **old)
    assert ContactMaps.load(tmp_path / "old.npz").object_faces_hand.all()
