"""The evaluation suite: the SR protocol, HRD, functionality, planners, ``dexfg eval``."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
import torch
import trimesh

from dexfg_framework.cli.main import main
from dexfg_framework.evaluate.metrics import functionality, hand_rotation_distance
from dexfg_framework.evaluate.protocol import SimProtocol, object_displacement, simulate_success
from dexfg_framework.registry import get_registry
from dexfg_framework.objects.mesh import ObjectMesh


@pytest.fixture(scope="module")
def gripper():
    return get_registry(load_entrypoints=False).hand_model("parallel_gripper")


@pytest.fixture(scope="module")
def box():
    m = trimesh.creation.box((0.03, 0.04, 0.08))
    m.apply_translation((0, 0, 0.04))  # standing on z = 0
    return ObjectMesh("box", m)


def _top_grasp(height: float) -> torch.Tensor:
    """Gripper palm above the box looking down (+z approach = world -z), fingers across its 3 cm side."""
    W = torch.eye(4, dtype=torch.float64)[None].clone()
    W[0, :3, :3] = torch.tensor([[1.0, 0, 0], [0, -1.0, 0], [0, 0, -1.0]], dtype=torch.float64)
    W[0, 2, 3] = height
    return W


def test_sr_protocol_holds_a_firm_grasp_and_drops_an_empty_one(gripper, box):
    # fingers placed on the box's faces (1.5 cm each side), servos commanded 1 cm further in: a squeeze
    q_touch = torch.tensor([[0.015]], dtype=torch.float64)
    q_cmd = torch.tensor([[0.005]], dtype=torch.float64)
    W = _top_grasp(0.08 + 0.035)  # finger pads (4.5 cm long) reach 1 cm below the top
    held = simulate_success(gripper, box, q_touch, W, SimProtocol(), q_command=q_cmd)
    assert held["success"], held
    assert held["lifted_cm"] > 8.0
    empty = simulate_success(gripper, box, q_touch, _top_grasp(0.4), SimProtocol(), q_command=q_cmd)
    assert not empty["success"] and empty["failed_phase"] is not None
    # a grasp too open to touch the box: the fingers close on air and the box stays on the table
    wide = simulate_success(gripper, box, torch.tensor([[0.04]], dtype=torch.float64), W, SimProtocol())
    assert not wide["success"]


def test_object_displacement_small_when_held_large_when_dropped(gripper, box):
    q_touch = torch.tensor([[0.015]], dtype=torch.float64)
    q_cmd = torch.tensor([[0.005]], dtype=torch.float64)
    W = _top_grasp(0.115)
    assert object_displacement(gripper, box, q_touch, W, q_command=q_cmd) < 1.0
    assert object_displacement(gripper, box, q_touch, _top_grasp(0.4), q_command=q_cmd) > 100.0  # free fall, 1 s


def test_hand_rotation_distance_is_the_quaternion_angle():
    assert hand_rotation_distance([1, 0, 0, 0], [1, 0, 0, 0]) == pytest.approx(0.0)
    a = 0.7
    q = [math.cos(a / 2), 0, 0, math.sin(a / 2)]
    assert hand_rotation_distance([1, 0, 0, 0], q) == pytest.approx(a)
    assert hand_rotation_distance([1, 0, 0, 0], [-x for x in q]) == pytest.approx(a)  # q and -q: one rotation


def test_functionality_precision_recall_on_constructed_maps():
    demo = np.zeros(100, bool)
    demo[:20] = True
    touched = np.zeros(100, bool)
    touched[10:40] = True  # 10 of 30 touched samples are demo contact; 10 of the 20 demo samples touched
    p, r = functionality(touched, demo)
    assert p == pytest.approx(10 / 30) and r == pytest.approx(10 / 20)
    assert functionality(demo, demo) == (1.0, 1.0)
    assert functionality(np.zeros(100, bool), demo) == (0.0, 0.0)


def test_registry_lists_the_planners_and_refuses_an_unknown_one():
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.registry import get_registry

    reg = get_registry()
    assert {"dexfg", "dexpilot", "graspit", "contactgrasp"} <= set(reg.planners())
    with pytest.raises(DexfgError, match="no planner 'graspitt'.*Did you mean 'graspit'"):
        reg.planner("graspitt")


def test_a_planner_plugin_registers_and_a_broken_one_is_reported():
    from dexfg_framework import hookimpl
    from dexfg_framework.planners import DexPilotPlanner
    from dexfg_framework.registry import get_registry

    class MyPlanner(DexPilotPlanner):
        name = "my_planner"

    class Good:
        @hookimpl
        def dexfg_register_planners(self):
            return [MyPlanner]

    class Bad:
        @hookimpl
        def dexfg_register_planners(self):
            return ["not a class"]

    reg = get_registry()
    reg.register(Good(), "good_plugin")
    reg.register(Bad(), "bad_plugin")
    assert reg.planner("my_planner") is MyPlanner
    assert any("bad_plugin" in p and "not a Planner" in p for p in reg.problems)


def test_dexpilot_switches_to_pinch_when_thumb_and_index_are_close():
    from dexfg_framework.planners.dexpilot import dexpilot_retarget

    reg = get_registry(load_entrypoints=False)
    human, robot = reg.hand_model("human"), reg.hand_model("allegro")
    fmap = {"thumb": "thumb", "index": "index", "middle": "middle", "ring": "ring"}
    q_open = human.named_pose("open", torch.float64)
    _, info = dexpilot_retarget(human, q_open, robot, fmap)
    assert info["pinch_s1"] == 0
    # the pen demonstration's tripod: thumb and index tips within DexPilot's 3 cm
    from dexfg_framework.contact.demo import load_demo

    cat = reg.category("pen")
    demo = load_demo(cat.demo_paths()[0], reg, category=cat)
    kp = human.keypoints(human.forward_kinematics(demo.q.double()))[0]
    names = human.keypoint_names
    assert float((kp[names.index("thumb_tip")] - kp[names.index("index_tip")]).norm()) < 0.03
    best = (None, demo.q.double())
    q, info = dexpilot_retarget(human, best[1], robot, fmap)
    assert info["pinch_s1"] >= 1
    kp = robot.keypoints(robot.forward_kinematics(q))[0]
    gap = float((kp[robot.keypoint_names.index("thumb_tip")] - kp[robot.keypoint_names.index("index_tip")]).norm())
    assert gap < 0.03  # the robot pinches too
    assert q.shape == (1, robot.doa) and torch.all(q >= torch.as_tensor(robot.lower) - 1e-9)


def test_graspit_annealing_lowers_the_energy_and_autograsp_makes_contact():
    from dexfg_framework.planners.graspit import AnnealConfig, GraspItPlanner
    from dexfg_framework.synth.pipeline import Synthesizer, config_with

    syn = Synthesizer("allegro", "mug", config_with(planner="graspit", refine=False))
    obj = syn.category.instance(0)
    from dexfg_framework.planners.base import PlanProblem
    from dexfg_framework.optim.target import make_target

    target = make_target(syn.maps, obj, syn.finger_map, syn.scale)
    q0, _ = syn.initial_grasp()
    problem = PlanProblem(syn.model, target, q0, syn.demo.wrist, syn.demo.hand_model, syn.demo.q, syn.finger_map,
                          syn.scale, syn.cfg)

    class Short(GraspItPlanner):
        anneal = AnnealConfig(iterations=0)

    class Long(GraspItPlanner):
        anneal = AnnealConfig(iterations=300)

    class LongFloat64(GraspItPlanner):
        anneal = AnnealConfig(iterations=300, energy_dtype="float64")

    _, _, e0 = Short(syn.cfg).sample(problem, 6, seed=0)
    q, W, e1 = Long(syn.cfg).sample(problem, 6, seed=0)
    assert float(e1.mean()) < float(e0.mean())
    # float32 energies, float64 state: the chains accept what float64 energies accept (not exact:
    # a draw within the rounding of a decision sends a chain elsewhere; at least 5 of 6 here)
    q64, W64, e64 = LongFloat64(syn.cfg).sample(problem, 6, seed=0)
    same = (q == q64).all(1) & (W == W64).flatten(1).all(1)
    assert int(same.sum()) >= 5 and torch.allclose(e1[same], e64[same], rtol=1e-12)
    T = syn.model.forward_kinematics(q, W)
    pts, _ = syn.model.surface_points(T)
    d = target.sdf(pts)  # (C, P)
    assert bool((d.min(1).values < 2e-3).all())  # every auto-grasped sample touches the object


def test_dexfg_eval_cli_json_and_report(tmp_path, capsys):
    out = tmp_path / "ds"
    assert main(["synth", "--hand", "parallel_gripper", "--category", "mug", "--instances", "0", "--steps", "5",
                 "--seeds", "2", "--grasps", "2", "--out", str(out)]) == 0
    capsys.readouterr()
    report = tmp_path / "rep" / "report.md"
    assert main(["eval", str(out), "--json", "--workers", "1", "--report", str(report)]) == 0
    s = json.loads(capsys.readouterr().out)
    for key in ("success_rate", "eps_quality", "object_displacement", "hand_rotation_distance", "penetration_depth_cm",
                "penetration_volume_cm3", "self_penetration_depth_cm", "self_penetration_volume_cm3", "precision",
                "recall", "n_grasps"):
        assert key in s, key
    assert s["n_grasps"] == 2 and 0.0 <= s["success_rate"] <= 1.0
    assert report.is_file() and report.with_suffix(".csv").is_file()
    assert (report.parent / "success_by_category.png").is_file()
    lines = (out / "evaluation.jsonl").read_text().splitlines()
    assert len(lines) == 2
    # each grasp and each result names the code that made it, and the report says which
    from dexfg_framework.versions import code_fingerprint

    code = code_fingerprint()
    assert all(json.loads(line)["eval_code"] == code for line in lines)
    records = [json.loads(line) for f in sorted((out / "shards").glob("shard-*.jsonl"))
               for line in f.read_text().splitlines()]
    assert len(records) == 2 and all(r["code"] == code for r in records)
    text = report.read_text()
    # (the row's label names the short search: 2 seeds x 5 steps, not the default 5 x 200)
    assert f"| dexfg/parallel_gripper seeds=2 steps=5 | `{code}` | `{code}` |" in text and "Mixed code" not in text
    # evaluated again: every result comes from the cache, nothing is added
    assert main(["eval", str(out), "--json", "--workers", "1"]) == 0
    assert json.loads(capsys.readouterr().out) == {k: v for k, v in s.items()}
    assert len((out / "evaluation.jsonl").read_text().splitlines()) == 2
    # the same process asked for other settings gets them: an evaluator is kept per settings, not
    # only per hand and category (a --no-sim run after a simulated one must not simulate)
    assert main(["eval", str(out), "--json", "--workers", "1", "--no-sim"]) == 0
    no_sim = json.loads(capsys.readouterr().out)
    assert no_sim.get("success_rate") is None and no_sim["n_grasps"] == 2


def test_dexfg_eval_refuses_a_folder_that_is_not_a_dataset(tmp_path, capsys):
    assert main(["eval", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "not a DexFG dataset" in err and "Traceback" not in err


def test_facing_contact_leaves_the_far_face_of_the_keys_blade_out_of_the_ground_truth_and_the_regions():
    """The key's blade is 2-3 mm thick, so the demonstrating fingers come within 5 mm of both its
    faces: with ``contact_sides`` "facing" the evaluator's ground truth on the demonstrated key is a
    strict subset of the "both" one (about 40 % smaller), and the synthesis regions hold only its
    samples. (The demonstration's own instance: no shape code to fit; diffusion carries the flags
    as it carries the labels, ``shape/correspond.py``.)"""
    from scipy.spatial import cKDTree

    from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, demonstration_touches

    both = GraspEvaluator("allegro", "key", EvalConfig(simulate=False))
    facing = GraspEvaluator("allegro", "key", EvalConfig(simulate=False, contact_sides="facing"))
    name = both.syn.demo.object.name
    tb, tf = both.target(name), facing.target(name)
    assert tb.object_facing is None and tf.object_facing is not None
    torch.testing.assert_close(tb.object_points, tf.object_points)
    db, df = demonstration_touches(tb, 0.005), demonstration_touches(tf, 0.005)
    assert not (df & ~db).any()
    assert 0.4 * db.sum() < df.sum() < 0.8 * db.sum()
    touched = cKDTree(tf.object_points[df].numpy())
    for region in tf.segment_regions.values():
        assert touched.query(region.numpy())[0].max() < 1e-7
    assert any(cKDTree(tb.object_points[db & ~df].numpy()).query(r.numpy())[0].min() < 1e-7
               for r in tb.segment_regions.values())


def test_soft_functionality_of_contact_maps_by_hand():
    from dexfg_framework.evaluate.metrics import soft_functionality

    grasp = np.array([1.0, 0.5, 0.0, 0.2])
    demo = np.array([0.5, 0.5, 1.0, 0.0])
    # min: 0.5 + 0.5 + 0 + 0 = 1.0; grasp sum 1.7, demo sum 2.0
    assert soft_functionality(grasp, demo) == pytest.approx((1.0 / 1.7, 0.5))
    assert soft_functionality(demo, demo) == pytest.approx((1.0, 1.0))
    assert soft_functionality(np.zeros(4), demo) == (0.0, 0.0)
