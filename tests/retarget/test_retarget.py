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
