from dexfg_framework import canonical


def test_counts_match_the_paper():
    assert canonical.FINGERS == ("thumb", "index", "middle", "ring", "little")
    assert len(canonical.SEGMENTS) == 17
    assert len(canonical.ANCHORS) == 41
    assert len(canonical.JOINTS) == 22
    assert len(canonical.KEYPOINTS) == 10


def test_anchor_groups():
    names = canonical.ANCHOR_NAMES
    assert sum(n.endswith("_tip") for n in names) == 5
    assert sum(n.endswith("_pad") for n in names) == 15
    assert sum(n.endswith(("_radial", "_dorsal")) for n in names) == 14
    assert sum(n.startswith("palm_") for n in names) == 7
    # side and back anchors sit on the middle and distal phalanges of the four fingers only
    for n in names:
        if n.endswith(("_radial", "_dorsal")):
            assert not n.startswith("thumb") and ("_middle_" in n or "_distal_" in n)


def test_every_anchor_is_on_a_segment_and_every_segment_has_a_colour():
    assert set(canonical.ANCHORS.values()) <= set(canonical.SEGMENTS)
    assert set(canonical.SEGMENT_COLORS) == set(canonical.SEGMENTS)
    for seg in canonical.SEGMENTS:
        assert canonical.segment_finger(seg) in (*canonical.FINGERS, "palm")
