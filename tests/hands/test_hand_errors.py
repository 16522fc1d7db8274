"""Bad hand folders and bad inputs give messages naming the file, field (line) and value."""
from __future__ import annotations

import pytest
import torch
import trimesh

from support import hand_model, run_dexfg, EXAMPLE_HAND
from dexfg_framework.errors import DexfgError, SpecError
from dexfg_framework.hands.checks import check_hand
from dexfg_framework.hands.description import load_hand_folder


def _edit(path, old, new):
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, 1))


def _problems(folder):
    return "\n".join(check_hand(folder))


def test_anchor_on_unknown_link(hand_copy):
    f = hand_copy()
    _edit(f / "anchors.yaml", "link: index_link2, xyz: [0.00636", "link: index_lnk2, xyz: [0.00636")
    msg = _problems(f)
    assert "anchors.yaml: line 5 anchors.1.link: link 'index_lnk2' is not in claw.urdf" in msg
    assert "did you mean 'index_link2'?" in msg


def test_misspelled_anchor_name_and_extra_field(hand_copy):
    f = hand_copy()
    _edit(f / "anchors.yaml", "name: index_tip,", "name: index_tpi,")
    _edit(f / "hand.yaml", "source:", "colour: red\nsource:")
    msg = _problems(f)
    assert "anchors.yaml: 1 problem(s) in AnchorFile:" in msg
    assert "line 5 anchors[1].name: Input should be" in msg and "(got 'index_tpi')" in msg
    assert "hand.yaml: 1 problem(s) in HandSpec:" in msg
    assert "colour: Extra inputs are not permitted (got 'red')" in msg


def test_anchor_on_the_wrong_segment(hand_copy):
    f = hand_copy()
    _edit(f / "anchors.yaml", "name: index_tip, link: index_link2", "name: index_tip, link: index_link1")
    assert "anchor 'index_tip' belongs on segment 'index_distal' but link 'index_link1' is mapped to " \
           "'index_proximal'" in _problems(f)


def test_anchor_off_the_surface(hand_copy):
    f = hand_copy()
    _edit(f / "anchors.yaml", "xyz: [0.009, 0.0, 0.01]}", "xyz: [0.03, 0.0, 0.01]}")
    msg = _problems(f)
    assert "anchors[5].xyz: anchor 'index_distal_pad' is 21.0 mm outside the surface of link 'index_link2'" in msg


def test_malformed_urdf(hand_copy):
    f = hand_copy()
    _edit(f / "claw.urdf", "</robot>", "</robt>")
    msg = _problems(f)
    assert "claw.urdf: not valid XML" in msg and "line" in msg


def test_bad_joint_and_link_references(hand_copy):
    f = hand_copy()
    _edit(f / "hand.yaml", "thumb_flex: {canonical: thumb_mcp_flex}", "thumb_flx: {canonical: thumb_mcp_flex}")
    _edit(f / "hand.yaml", "  thumb_link1: thumb_middle", "  thumb_lnk1: thumb_middle")
    _edit(f / "hand.yaml", "palm_frame: {link: palm,", "palm_frame: {link: thumb_link2,")
    msg = _problems(f)
    assert "hand.yaml: line 15 joint_map.thumb_flx: joint 'thumb_flx' is not in claw.urdf" in msg
    assert "segments.thumb_lnk1: link 'thumb_lnk1' is not in claw.urdf" in msg
    assert "palm_frame.link: 'thumb_link2' moves with joint 'thumb_tip_flex'" in msg


def test_inconsistent_finger_rules(hand_copy):
    f = hand_copy()
    _edit(f / "hand.yaml", "drop: [ring, little]", "drop: [ring, little, index]")
    _edit(f / "hand.yaml", "  stand_in: {index: [index, middle]}\n", "")
    msg = _problems(f)
    assert "fingers.drop[2]: finger 'index' is dropped but links are mapped to its segments" in msg
    assert "fingers ['middle'] have no links, so list them under fingers.drop" in msg


def test_missing_mesh_and_millimetre_mesh(hand_copy):
    f = hand_copy()
    _edit(f / "claw.urdf", '<geometry><box size="0.08 0.04 0.04"/></geometry>',
          '<geometry><mesh filename="meshes/palm.stl"/></geometry>')
    assert "claw.urdf: line 7 link 'palm' <collision>: mesh file 'meshes/palm.stl' not found" in _problems(f)
    (f / "meshes").mkdir()
    trimesh.creation.box(extents=(80, 40, 40)).export(f / "meshes" / "palm.stl")  # millimetres
    msg = _problems(f)
    assert "palm.stl is 80 units across" in msg and "looks like millimetres" in msg


def test_mimic_of_unknown_joint_and_bad_limit(hand_copy):
    f = hand_copy()
    _edit(f / "claw.urdf", '<mimic joint="thumb_flex"', '<mimic joint="thumb_flexx"')
    assert "joint 'thumb_tip_flex': mimic joint 'thumb_flexx' is not a movable joint" in _problems(f)
    f2 = hand_copy()
    _edit(f2 / "claw.urdf", 'lower="-0.3" upper="1.2"', 'lower="1.5" upper="1.2"')
    assert "limit lower 1.5 is above upper 1.2" in _problems(f2)


def test_bad_yaml_and_missing_files(hand_copy, tmp_path):
    f = hand_copy()
    (f / "anchors.yaml").write_text("schema_version: 1\nanchors: [ {name: thumb_tip\n")
    assert "anchors.yaml: not valid YAML" in _problems(f)
    assert "no hand.yaml in this folder" in _problems(tmp_path)
    with pytest.raises(SpecError, match="not valid YAML"):
        load_hand_folder(f)


def test_nan_joints_are_refused_naming_the_joint():
    m = hand_model(EXAMPLE_HAND)
    q = torch.zeros(2, m.doa)
    q[1, 1] = float("nan")
    with pytest.raises(DexfgError, match=r"q\[1, 1\] \(joint 'index_flex'\) is nan: joint angles must be finite"):
        m.forward_kinematics(q)
    with pytest.raises(DexfgError, match=r"q must have shape \(B, 2\)"):
        m.forward_kinematics(torch.zeros(3))


def test_cli_check_lists_problems_without_traceback(hand_copy):
    f = hand_copy()
    _edit(f / "anchors.yaml", "link: index_link2, xyz: [0.00636", "link: index_lnk2, xyz: [0.00636")
    _edit(f / "hand.yaml", "  thumb_link1: thumb_middle", "  thumb_lnk1: thumb_middle")
    r = run_dexfg(["hands", "check", str(f)])
    assert r.returncode == 1
    assert "Traceback" not in r.stderr
    assert "index_lnk2" in r.stderr and "thumb_lnk1" in r.stderr
    ok = run_dexfg(["hands", "check", str(EXAMPLE_HAND)])
    assert ok.returncode == 0 and ok.stdout.strip().endswith(": ok")


def test_a_key_given_twice_is_refused_with_both_lines(hand_copy):
    f = hand_copy()
    text = (f / "hand.yaml").read_text()
    lines = text.splitlines()
    name_line = next(i for i, line in enumerate(lines) if line.startswith("name:")) + 1
    (f / "hand.yaml").write_text(text + "name: another_name\n")
    msg = _problems(f)
    assert (f"hand.yaml: key 'name' is given twice, on line {name_line} and line {len(lines) + 1}" in msg), msg


def test_upstream_urdf_tags_for_other_tools_make_no_noise(hand_copy, capfd):
    """ROS transmissions, Gazebo and ros2_control blocks are kept out of the kinematics reader
    (which printed an "Unknown tag" line for each) and summarised once by `hands show`."""
    import torch

    from dexfg_framework.hands.model import HandModel

    f = hand_copy()
    extra = ('<transmission name="t" type="SimpleTransmission"><type>SimpleTransmission</type>'
             '<joint name="index_flex"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>'
             '<actuator name="m"><hardwareInterface>EffortJointInterface</hardwareInterface></actuator></transmission>'
             '<gazebo reference="palm"><material>Gazebo/Grey</material></gazebo>'
             '<ros2_control name="x" type="system"><hardware><plugin>p</plugin></hardware></ros2_control></robot>')
    urdf = f / "claw.urdf"
    urdf.write_text(urdf.read_text().replace("</robot>", extra))
    capfd.readouterr()
    plain = HandModel.from_folder(EXAMPLE_HAND)
    m = HandModel.from_folder(f)
    T = m.forward_kinematics(torch.zeros(1, m.doa))
    out = capfd.readouterr()
    assert "Unknown" not in out.err + out.out, out.err
    assert m.ignored_urdf_tags == {"transmission": 1, "gazebo": 1, "ros2_control": 1}
    assert torch.allclose(T, plain.forward_kinematics(torch.zeros(1, plain.doa)))
