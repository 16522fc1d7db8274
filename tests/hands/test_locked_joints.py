"""A URDF with an arm and a wrist in front of the hand (``root`` and ``locked_joints`` in
hand.yaml): used as it is, it gives the hand alone's DoF, DoA, kinematics and MuJoCo joints."""
from __future__ import annotations

import re
import shutil

import pytest
import torch

from support import EXAMPLE_HAND, run_dexfg
from dexfg_framework.errors import SpecError
from dexfg_framework.hands.description import load_hand_folder
from dexfg_framework.hands.model import HandModel

# world -> (fixed) forearm -> WRJ2 -> wrist -> WRJ1 -> palm: as dex-urdf's Shadow hand
ARM = """
  <link name="world"/>
  <link name="forearm">
    <inertial><mass value="1.0"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision>
  </link>
  <link name="wrist">
    <inertial><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.03 0.03 0.03"/></geometry></collision>
  </link>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="forearm"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.1 0.2 0.3"/></joint>
  <joint name="WRJ2" type="revolute"><parent link="forearm"/><child link="wrist"/><origin xyz="0 0 0.01"/>
    <axis xyz="0 1 0"/><limit lower="-0.5" upper="0.2" effort="10" velocity="2"/></joint>
  <joint name="WRJ1" type="revolute"><parent link="wrist"/><child link="palm"/><origin xyz="0 0 0.034" rpy="0 0 0.2"/>
    <axis xyz="1 0 0"/><limit lower="-0.7" upper="0.5" effort="10" velocity="2"/></joint>
</robot>"""


def _with_arm(tmp_path, yaml_extra: str):
    folder = tmp_path / "claw_on_arm"
    shutil.copytree(EXAMPLE_HAND, folder)
    urdf = folder / "claw.urdf"
    urdf.write_text(urdf.read_text().replace("</robot>", ARM))
    hand = folder / "hand.yaml"
    hand.write_text(hand.read_text().replace("name: example_claw", "name: claw_on_arm") + yaml_extra)
    return folder


def _mjcf_joints(model: HandModel) -> list[str]:
    from dexfg_framework.sim.scene import hand_mjcf

    return re.findall(r'<joint name="h_([^"]+)"', "".join(hand_mjcf(model)))


@pytest.mark.parametrize("extra", ["root: palm\n",
                                   "root: forearm\nlocked_joints: {WRJ2: -0.3, WRJ1: 0.4}\n"])
def test_an_arm_and_wrist_in_front_of_the_hand_leave_the_hand_as_it_is(tmp_path, extra):
    plain = HandModel.from_folder(EXAMPLE_HAND)
    model = HandModel.from_folder(_with_arm(tmp_path, extra))
    assert (model.dof, model.doa) == (plain.dof, plain.doa)
    assert model.joint_names == plain.joint_names and model.actuated_joint_names == plain.actuated_joint_names
    assert "world" not in model.link_names and ("forearm" in model.link_names) == extra.startswith("root: forearm")
    q = torch.tensor([[0.3, 0.5]])
    wrist = torch.tensor([[0.01, -0.02, 0.3, 0.9, 0.1, 0.3, 0.2]])
    wrist[:, 3:] /= wrist[:, 3:].norm()
    T, T0 = model.forward_kinematics(q, wrist), plain.forward_kinematics(q, wrist)
    for i, link in enumerate(plain.link_names):  # the palm frame is where it was: every hand link too
        assert torch.allclose(T[0, model.link_names.index(link)], T0[0, i], atol=1e-6), link
    assert _mjcf_joints(model) == _mjcf_joints(plain)  # the scene's joints: the hand's, no wrist
    assert torch.allclose(model.keypoints(T), plain.keypoints(T0), atol=1e-6)


def test_without_root_or_locks_the_wrist_is_refused_saying_what_to_write(tmp_path):
    with pytest.raises(SpecError, match=r"moves with joint 'WRJ1'.*`root: palm` leaves it out, "
                                        r"`locked_joints: \{WRJ1: 0.0\}` holds a joint"):
        load_hand_folder(_with_arm(tmp_path, ""))


@pytest.mark.parametrize("extra, message", [
    ("root: palmm\n", "root: link 'palmm' is not in the URDF; did you mean 'palm'?"),
    ("root: forearm\nlocked_joints: {WRJ3: 0.0}\n", "locked_joints.WRJ3: no joint 'WRJ3' in the hand's part of the URDF"),
    ("root: forearm\nlocked_joints: {WRJ2: 0.0, WRJ1: 2.0}\n", "locked_joints.WRJ1: 2.0 is outside the joint's limits [-0.7, 0.5]"),
    ("locked_joints: {world_joint: 0.0}\n", "locked_joints.world_joint: a fixed joint; only a movable one can be locked"),
])
def test_bad_roots_and_locks_are_refused_with_file_and_line(tmp_path, extra, message):
    folder = _with_arm(tmp_path, extra)
    with pytest.raises(SpecError, match=re.escape(message)) as e:
        load_hand_folder(folder)
    assert "hand.yaml: line " in str(e.value)
    r = run_dexfg(["hands", "check", str(folder)])
    assert r.returncode != 0 and message in r.stderr + r.stdout and "Traceback" not in r.stderr
