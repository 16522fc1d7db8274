"""Human-to-robot grasp mapping (NLopt SLSQP on the paper's E = a1 S + a2 J)."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from support import hand_model
from dexfg_framework.retarget.mapping import MappingConfig, finger_assignment, map_grasp

ROBOTS = ["shadow", "schunk_svh", "hit_dlr_ii", "allegro", "barrett", "parallel_gripper"]


def _human_grasp():
    human = hand_model("human")
    lo, hi = (torch.as_tensor(x, dtype=torch.float64) for x in (human.lower, human.upper))
    q = lo + (hi - lo) * torch.linspace(0.2, 0.7, len(lo), dtype=torch.float64)  # a curled, asymmetric pose
    return human, q[None]


@pytest.mark.parametrize("name", ROBOTS)
def test_mapping_lowers_the_cost_and_returns_to_its_optimum_from_a_perturbed_start(name):
    """SLSQP beats the direct joint mapping it starts from by at least 3 % of the cost (measured:
    4-27 % on this grasp), and from a start perturbed by up to 12.5 % of each joint's range around
    its result it comes back to the same cost (measured: equal to 4 decimals for every hand)."""
    human, q_h = _human_grasp()
    robot = hand_model(name)
    fm = finger_assignment(robot, {"index": 5, "middle": 9})
    ref = map_grasp(human, q_h, robot, fm)
    assert ref.cost < 0.97 * ref.cost_start, (ref.cost, ref.cost_start)
    lo, hi = (torch.as_tensor(x, dtype=torch.float64) for x in (robot.lower, robot.upper))
    noise = torch.rand(ref.q.shape, generator=torch.Generator().manual_seed(0), dtype=torch.float64) - 0.5
    res = map_grasp(human, q_h, robot, fm, start=(ref.q + 0.25 * (hi - lo) * noise).clamp(lo, hi))
    assert abs(res.cost - ref.cost) < 0.01 * ref.cost, (res.cost, ref.cost)
    assert res.cost_start - res.cost >= 0.9 * (res.cost_start - ref.cost)
    q = res.q[0].numpy()
    assert np.all(q >= np.asarray(robot.lower) - 1e-9) and np.all(q <= np.asarray(robot.upper) + 1e-9)


def test_task_term_pulls_fingertips_towards_the_human_ones():
    """With the joint term off, SLSQP must bring the Shadow fingertips nearer the human ones."""
    human, q_h = _human_grasp()
    robot = hand_model("shadow")
    res = map_grasp(human, q_h, robot, cfg=MappingConfig(a2=0.0))
    assert res.task_term < 0.7 * res.cost_start
    with torch.no_grad():
        kh = human.keypoints(human.forward_kinematics(q_h))[0]
        kr = robot.keypoints(robot.forward_kinematics(res.q))[0]
    names = robot.keypoint_names
    err = [float((kr[i] - kh[human.keypoint_names.index(n)]).norm()) for i, n in enumerate(names)]
    assert np.mean(err) < 0.02  # metres


def test_finger_rules_drop_and_stand_in():
    allegro, barrett, gripper = hand_model("allegro"), hand_model("barrett"), hand_model("parallel_gripper")
    assert "little" not in finger_assignment(allegro)
    assert set(finger_assignment(barrett)) == {"thumb", "index", "middle"}
    assert finger_assignment(gripper, {"index": 3, "middle": 10})["index"] == "middle"
    assert finger_assignment(gripper, {"index": 10, "middle": 3})["index"] == "index"
    assert finger_assignment(gripper, {})["thumb"] == "thumb"


def test_free_finger_weight_scales_only_the_fingers_that_do_not_touch():
    """Weight 1 is the paper's cost whatever the contact; below 1, the costs of the fingers with no
    demo contact (here ring and little) shrink by that factor, those of the touching ones do not."""
    human, q_h = _human_grasp()
    robot = hand_model("shadow")
    contact = {"thumb": 40, "index": 30, "middle": 12}
    paper = map_grasp(human, q_h, robot, cfg=MappingConfig(free_finger_weight=1.0))
    same = map_grasp(human, q_h, robot, cfg=MappingConfig(free_finger_weight=1.0), finger_contact=contact)
    assert same.cost == pytest.approx(paper.cost, rel=1e-12)
    assert torch.equal(same.q, paper.q)
    free = MappingConfig(free_finger_weight=0.0, a1=1.0, a2=5.0)
    zero = map_grasp(human, q_h, robot, cfg=free, finger_contact=contact, start=paper.q)
    only = map_grasp(human, q_h, robot, cfg=MappingConfig(free_finger_weight=0.0),
                     finger_contact={**contact, "ring": 1, "little": 1}, start=paper.q)
    assert zero.cost_start < 0.95 * paper.cost, (zero.cost_start, paper.cost)  # free fingers left out
    assert only.cost_start == pytest.approx(paper.cost, rel=1e-9)  # every finger touches: the paper's
    free_joints = [j for j, e in robot.spec.joint_map.items() if e.canonical.split("_")[0] in ("ring", "little")]
    moved = [abs(float(zero.q[0, robot.actuated_joint_names.index(j)] - paper.q[0, robot.actuated_joint_names.index(j)]))
             for j in free_joints if j in robot.actuated_joint_names]
    assert max(moved) < 1e-6  # with weight 0 nothing pulls the free fingers: they stay where they start


def test_svh_pen_keeps_the_thumb_opposed_when_the_free_fingers_weigh_less():
    """The SVH couples its ring and little fingers' palm cupping to the thumb opposition, so the
    paper's cost (every finger alike) gives up the pen demo's opposed thumb (0.92 rad) for the
    curled ring and little fingers, which do not touch the pen; weighted 0.2, they no longer win."""
    from dexfg_framework.registry import get_registry
    from dexfg_framework.retarget.mapping import finger_contact_counts
    from dexfg_framework.contact.extract import extract_contact
    from dexfg_framework.contact.demo import load_demo

    registry = get_registry()
    category = registry.category("pen")
    demo = load_demo(category.demo_paths()[0], registry, category=category)
    human, q_h, _ = demo.by_hand()
    contact = finger_contact_counts(extract_contact(demo.object, demo.hand))
    robot = hand_model("schunk_svh")
    fm = finger_assignment(robot, contact)
    opposition = robot.actuated_joint_names.index("right_hand_Thumb_Opposition")
    paper = map_grasp(human, q_h, robot, fm, MappingConfig(free_finger_weight=1.0), finger_contact=contact)
    weighted = map_grasp(human, q_h, robot, fm, MappingConfig(), finger_contact=contact)  # the default, 0.2
    assert float(paper.q[0, opposition]) < 0.1
    assert float(weighted.q[0, opposition]) > 0.6
