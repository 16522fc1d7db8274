"""Grasp synthesis: the paper's loss terms, a short optimisation, refinement, datasets and resume."""
from __future__ import annotations

import json
import signal
import subprocess
import time

import numpy as np
import pytest
import torch

from support import DEXFG, ROOT, hand_model, run_dexfg
from dexfg_framework.optim.losses import LossWeights, grasp_losses
from dexfg_framework.optim.target import GraspTarget


class _Box:
    """A 4 cm cube at the origin as an SDF (exact)."""

    def __call__(self, p):
        q = p.abs() - 0.02
        return q.clamp_min(0).norm(dim=-1) + q.amax(-1).clamp_max(0)


def _posed(model, q=None):
    q = model.named_pose("open", torch.float64) if q is None else q
    W = torch.eye(4, dtype=torch.float64)[None].clone()
    W[0, :3, 3] = torch.tensor([0.0, 0.0, 0.1])
    with torch.no_grad():
        T = model.forward_kinematics(q, W)
        pts, _ = model.surface_points(T)
    return q, W, T, pts[0]


def _target(points, contact, regions=None, anchors=None):
    return GraspTarget(None, torch.as_tensor(points, dtype=torch.float32), torch.as_tensor(contact, dtype=torch.float32),
                       regions or {}, anchors or {}, {}, _Box())


def test_each_term_is_zero_when_satisfied_and_positive_when_violated():
    from dexfg_framework import canonical

    model = hand_model("shadow")
    q, W, T, pts = _posed(model)
    seg = canonical.SEGMENT_INDEX["index_distal"]
    on_segment = pts[torch.as_tensor(model.surface.segment == seg)][:20]
    far = on_segment + torch.tensor([0.0, 0.0, 0.2], dtype=torch.float64)
    anchor = model.anchors(T)[0, model.anchor_names.index("index_distal_pad")]
    w = LossWeights()
    # attraction: the segment's region on the segment -> 0; 20 cm away -> about 20 cm * ...
    near = grasp_losses(model, q, W, _target(far, np.zeros(20), {seg: on_segment.float()}), q, W, w)
    away = grasp_losses(model, q, W, _target(far, np.zeros(20), {seg: far.float()}), q, W, w)
    assert float(near["attraction"]) < 0.05 and float(away["attraction"]) > 15.0
    # anchors: below d2 = 1 cm inactive, beyond it the distance in cm
    a_ok = grasp_losses(model, q, W, _target(far, np.zeros(20), anchors={"index_distal_pad": anchor[None].float()}), q, W, w)
    a_far = grasp_losses(model, q, W, _target(far, np.zeros(20),
                                              anchors={"index_distal_pad": (anchor + 0.05)[None].float()}), q, W, w)
    assert float(a_ok["anchor"]) == 0.0 and float(a_far["anchor"]) > 5.0
    # gesture: zero at the init, positive away from it
    q2 = q + 0.1
    g = grasp_losses(model, q2, W, _target(far, np.zeros(20)), q, W, w)
    assert float(near["gesture_joints"]) == 0.0 and float(g["gesture_joints"]) > 0.5
    # interpenetration: object samples inside the hand count, outside ones do not
    inside = grasp_losses(model, q, W, _target(on_segment - 0.003 * torch.tensor([0, 0, 1.0]), np.zeros(20)), q, W, w)
    assert float(near["interpenetration"]) == 0.0
    assert float(inside["interpenetration"]) > 0.0
    # the object map: demo contact 1 where the hand is 20 cm away -> |0 - 1|
    om = grasp_losses(model, q, W, _target(far, np.ones(20)), q, W, w)
    assert float(om["object_map"]) > 0.9 and float(near["object_map"]) < 1e-6
    # hand samples inside the object: the box around the palm
    W_in = W.clone()
    W_in[0, :3, 3] = 0.0
    hin = grasp_losses(model, q, W_in, _target(far, np.zeros(20)), q, W_in, w)
    assert float(hin["hand_in_object"]) > 0 and float(near["hand_in_object"]) == 0.0
    # self-penetration: the open hand is clean
    assert float(near["self_penetration"]) == 0.0


def test_gradients_match_finite_differences():
    from dexfg_framework import canonical

    model = hand_model("shadow")
    q, W, T, pts = _posed(model)
    seg = canonical.SEGMENT_INDEX["index_distal"]
    region = (pts[torch.as_tensor(model.surface.segment == seg)][:20] + torch.tensor([0.01, 0.02, 0.0])).float()
    tgt = _target(region, np.full(20, 0.5), {seg: region},
                  {"index_distal_pad": (region[:1] + 0.02)})
    q = (q + 0.05).requires_grad_()
    loss = grasp_losses(model, q, W, tgt, q.detach(), W, LossWeights())["total"].sum()
    (g,) = torch.autograd.grad(loss, q)
    k = model.actuated_joint_names.index(next(n for n in model.actuated_joint_names if "FFJ3" in n))
    eps = 1e-5
    qp, qm = q.detach().clone(), q.detach().clone()
    qp[0, k] += eps
    qm[0, k] -= eps
    f = lambda x: float(grasp_losses(model, x, W, tgt, q.detach(), W, LossWeights())["total"].sum())  # noqa: E731
    fd = (f(qp) - f(qm)) / (2 * eps)
    assert abs(fd - float(g[0, k])) < 1e-3 * max(1.0, abs(fd)), (fd, float(g[0, k]))
    assert torch.isfinite(g).all()


@pytest.fixture(scope="module")
def mug_synth():
    from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with

    cfg = config_with(SynthConfig(), steps=40, seeds=3, refine=False)
    return Synthesizer("shadow", "mug", cfg)


def test_short_optimisation_lowers_loss_and_penetration_on_the_mug(mug_synth):
    rec = mug_synth.synthesize_one(0)
    assert rec["losses"]["total"] < rec["loss_start"]
    # the record's loss curve ends at its final loss, and its convergence step is the first step
    # from which the curve stays within 1 % of that value (recomputed here, independently)
    curve = np.asarray(rec["loss_curve"])
    assert len(curve) == 41 and abs(curve[-1] - rec["losses"]["total"]) <= 1e-3 * abs(rec["losses"]["total"])
    within = np.abs(curve - curve[-1]) <= 0.01 * abs(curve[-1])
    expected = next(k for k in range(len(curve)) if within[k:].all())
    assert rec["convergence_step"] == expected
    # against the mapping init, placed as is
    from dexfg_framework.optim.target import make_target

    q0, _ = mug_synth.initial_grasp()
    tgt = make_target(mug_synth.maps, mug_synth.demo.object, mug_synth.finger_map)
    W0 = mug_synth.demo.wrist.float()
    start = grasp_losses(mug_synth.model, q0.float(), W0, tgt, q0.float(), W0, LossWeights())
    assert rec["losses"]["interpenetration"] + rec["losses"]["hand_in_object"] <= \
        float(start["interpenetration"] + start["hand_in_object"]) + 1e-6


def test_the_surface_coverage_term_enters_the_total_with_its_weight(mug_synth):
    from dexfg_framework.optim.target import make_target

    q0, _ = mug_synth.initial_grasp()
    tgt = make_target(mug_synth.maps, mug_synth.demo.object, mug_synth.finger_map)
    W0 = mug_synth.demo.wrist.float()
    W = W0.clone()
    W[0, :3, 3] += 0.02  # 2 cm off the demonstrated wrist: regions out of reach
    off = grasp_losses(mug_synth.model, q0.float(), W, tgt, q0.float(), W0, LossWeights())
    on = grasp_losses(mug_synth.model, q0.float(), W, tgt, q0.float(), W0, LossWeights(surface_coverage=7.0))
    assert off["surface_coverage"].item() == 0.0 and on["surface_coverage"].item() > 0.1
    torch.testing.assert_close(on["total"] - off["total"], 7.0 * on["surface_coverage"])


def test_refinement_removes_penetration(mug_synth):
    from dexfg_framework.sim.refine import refine_grasp
    from dexfg_framework.optim.target import make_target

    q0, _ = mug_synth.initial_grasp()
    tgt = make_target(mug_synth.maps, mug_synth.demo.object, mug_synth.finger_map)
    W = mug_synth.demo.wrist.clone()
    W[0, :3, 3] += torch.as_tensor(-0.01 * W[0, :3, 2].numpy())  # pushed 1 cm into the mug
    res = refine_grasp(mug_synth.model, tgt.obj, q0, W)
    assert res.penetration_after < max(0.002, 0.5 * res.penetration_before)
    lo, hi = np.asarray(mug_synth.model.lower), np.asarray(mug_synth.model.upper)
    assert np.all(res.q[0].numpy() >= lo - 1e-6) and np.all(res.q[0].numpy() <= hi + 1e-6)


def test_a_tolerant_refinement_leaves_shallow_penetration_and_pushes_out_deeper(mug_synth):
    from dataclasses import replace

    from dexfg_framework.errors import DexfgError
    from dexfg_framework.optim.target import make_target
    from dexfg_framework.sim.refine import RefineConfig, refine_grasp
    from dexfg_framework.synth.pipeline import config_with

    q0, _ = mug_synth.initial_grasp()
    tgt = make_target(mug_synth.maps, mug_synth.demo.object, mug_synth.finger_map)
    W = mug_synth.demo.wrist.clone()
    W[0, :3, 3] += torch.as_tensor(-0.01 * W[0, :3, 2].numpy())  # pushed 1 cm into the mug
    no_close = replace(RefineConfig(), close_deg=0.0)
    full = refine_grasp(mug_synth.model, tgt.obj, q0, W, no_close)
    kept = refine_grasp(mug_synth.model, tgt.obj, q0, W, replace(no_close, penetration_tolerance=0.004))
    # the same start, read with the scene's own margins either way
    assert kept.penetration_before == pytest.approx(full.penetration_before)
    assert full.penetration_before > 0.006
    # deeper than the tolerance is pushed out, what lies within it is left: more penetration than the
    # full refinement leaves, less than at the start, and the grasp moved less
    assert full.penetration_after < kept.penetration_after < full.penetration_before
    assert kept.penetration_after < 0.004 + 0.0015
    moved_full = float((full.wrist[0, :3, 3] - W[0, :3, 3]).norm()) + float((full.q - q0.double()).abs().sum())
    moved_kept = float((kept.wrist[0, :3, 3] - W[0, :3, 3]).norm()) + float((kept.q - q0.double()).abs().sum())
    assert moved_kept < moved_full
    with pytest.raises(DexfgError, match="--refine-tolerance -1"):
        config_with(refine_tolerance_mm=-1)
    assert config_with(refine_tolerance_mm=3).refinement.penetration_tolerance == pytest.approx(0.003)


def test_the_closing_step_closes_flexion_servos_only_and_stops_them_at_contact(mug_synth):
    from dataclasses import replace

    from dexfg_framework.evaluate.metrics import final_grasp
    from dexfg_framework.optim.target import make_target
    from dexfg_framework.sim.refine import RefineConfig, closing_direction, refine_grasp
    from dexfg_framework.synth.pipeline import refined_record

    model = mug_synth.model
    q0, _ = mug_synth.initial_grasp()
    tgt = make_target(mug_synth.maps, mug_synth.demo.object, mug_synth.finger_map)
    W = mug_synth.demo.wrist.clone()
    W[0, :3, 3] += torch.as_tensor(0.01 * W[0, :3, 2].numpy())  # backed 1 cm off the mug
    plain = refine_grasp(model, tgt.obj, q0, W, replace(RefineConfig(), close_deg=0.0))
    closed = refine_grasp(model, tgt.obj, q0, W)  # the default, 30 degrees
    assert plain.command is None and closed.command is not None
    moved = (closed.command - q0.double())[0].numpy()
    direction = closing_direction(model)
    assert np.all(moved[direction == 0] == 0)  # spread and rotation joints untouched
    assert np.all(moved * direction >= -1e-9) and np.all(np.abs(moved) <= np.radians(30) + 1e-6)
    at_limit = np.isclose(closed.command[0].numpy(), np.where(direction > 0, model.upper, model.lower))
    # without a contact to stop them, every closing servo would travel its 30 degrees or reach its limit
    assert np.any((np.abs(moved) < np.radians(30) - 1e-3) & ~at_limit & (direction != 0))
    # the record keeps the command, and the SR protocol's servo targets are read from it
    rec = {"optimized": {"q": dict(zip(model.actuated_joint_names, q0[0].tolist())),
                         "wrist": {"position": [0, 0, 0], "quaternion_wxyz": [1, 0, 0, 0]}},
           "refined": refined_record(model, closed)}
    q, _, q_cmd, which = final_grasp(model, rec)
    assert which == "refined" and torch.allclose(q_cmd, closed.command, atol=1e-6)
    assert not torch.allclose(q_cmd, q0.double(), atol=1e-6)


def test_reopen_untouched_sends_back_only_the_servos_whose_fingers_touched_nothing(mug_synth):
    """With ``reopen_untouched`` the closing step is the same until its end; then a servo that never
    stopped (its 30 degrees or its joint limit reached without a touch) goes back to its command and
    one stopped at a contact keeps the command it stopped at; off, the config hash is unchanged."""
    from dataclasses import replace

    from dexfg_framework.optim.target import make_target
    from dexfg_framework.sim.refine import RefineConfig, closing_direction, refine_grasp
    from dexfg_framework.synth.pipeline import SynthConfig, config_with

    model = mug_synth.model
    q0, _ = mug_synth.initial_grasp()
    tgt = make_target(mug_synth.maps, mug_synth.demo.object, mug_synth.finger_map)
    W = mug_synth.demo.wrist.clone()
    W[0, :3, 3] += torch.as_tensor(0.01 * W[0, :3, 2].numpy())  # backed 1 cm off the mug
    closed = refine_grasp(model, tgt.obj, q0, W)
    reopened = refine_grasp(model, tgt.obj, q0, W, replace(RefineConfig(), reopen_untouched=True))
    c, r, q = closed.command[0].numpy(), reopened.command[0].numpy(), q0.double()[0].numpy()
    direction = closing_direction(model)
    at_limit = np.isclose(c, np.where(direction > 0, model.upper, model.lower))
    untouched = (direction != 0) & (np.isclose(np.abs(c - q), np.radians(30), atol=1e-6) | at_limit)
    assert untouched.any() and ((direction != 0) & ~untouched).any()
    assert np.allclose(r[untouched], q[untouched]) and np.allclose(r[~untouched], c[~untouched])
    # the fingers went back (those the closing step moved, not held at a joint limit from the start)
    free = untouched & ~np.isclose(np.clip(q, model.lower, model.upper), c)
    assert np.abs(reopened.q[0].numpy() - q)[free].sum() < 0.5 * np.abs(closed.q[0].numpy() - q)[free].sum()
    assert config_with(reopen_untouched=False).hash() == SynthConfig().hash()
    assert config_with(reopen_untouched=True).refinement.reopen_untouched


def _records(folder):
    out = {}
    for shard in sorted((folder / "shards").glob("*.jsonl")):
        for line in shard.read_text().splitlines():
            r = json.loads(line)
            r.pop("timing")
            out.setdefault(r["key"], []).append(r)
    return out


def test_killed_run_resumes_to_exactly_the_uninterrupted_records(tmp_path):
    args = ["synth", "--hand", "parallel_gripper", "--category", "mug", "--instances", "0", "1", "2",
            "--steps", "8", "--seeds", "2", "--no-refine", "--threads", "1"]
    killed, straight = tmp_path / "killed", tmp_path / "straight"
    p = subprocess.Popen(DEXFG + args + ["--out", str(killed)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    shard = killed / "shards" / "shard-00000.jsonl"
    deadline = time.time() + 240
    while time.time() < deadline and p.poll() is None:
        if shard.is_file() and shard.read_text().count("\n") >= 1:
            break
        time.sleep(0.05)
    assert p.poll() is None, "the run ended before it could be killed"
    p.send_signal(signal.SIGKILL)
    p.wait()
    with open(shard, "a") as f:  # as if the kill had cut a record in half
        f.write('{"key": "mug_00')
    r = run_dexfg(args + ["--out", str(killed)])
    assert r.returncode == 0, r.stderr
    r = run_dexfg(args + ["--out", str(straight)])
    assert r.returncode == 0, r.stderr
    a, b = _records(killed), _records(straight)
    assert sorted(a) == sorted(b) == ["mug_000", "mug_001", "mug_002"]
    assert all(len(v) == 1 for v in a.values())
    assert a == b
    r = run_dexfg(["dataset", "show", str(killed), "--json"])
    s = json.loads(r.stdout)
    assert s["records"] == 3 and s["hand"] == "parallel_gripper" and s["category"] == "mug"
    # a different configuration into the same folder is refused, not mixed in
    r = run_dexfg([a for a in args if a != "--no-refine"] + ["--out", str(killed)])
    assert r.returncode == 2 and "config_hash" in r.stderr and "Traceback" not in r.stderr


def test_bad_synth_arguments_fail_clearly(tmp_path):
    r = run_dexfg(["synth", "--hand", "shadw", "--category", "mug", "--out", str(tmp_path / "x")])
    assert r.returncode == 2 and "shadow" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "x").exists()
    r = run_dexfg(["synth", "--hand", "shadow", "--category", "mug", "--off", "lambda9", "--out", str(tmp_path / "y")])
    assert r.returncode == 2 and "lambda9" in r.stderr
    r = run_dexfg(["synth", "--hand", "shadow", "--category", "mug", "--refine-tolerance", "-1", "--out", str(tmp_path / "z")])
    assert r.returncode == 2 and "--refine-tolerance -1" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "z").exists()


HANDS = ["shadow", "schunk_svh", "hit_dlr_ii", "allegro", "barrett", "parallel_gripper", "human"]
REFERENCE_HANDS = ["allegro_dexurdf", "barrett_dexurdf", "panda_dexurdf"]


def _hand_path_registry(monkeypatch, path):
    from dexfg_framework.registry import get_registry

    monkeypatch.setenv("DEXFG_HAND_PATH", str(path))
    return get_registry(load_entrypoints=False)


@pytest.mark.parametrize("hand", HANDS + ["example_claw"] + REFERENCE_HANDS)
def test_synthesis_runs_unchanged_for_every_hand(hand, monkeypatch):
    """Mapping, optimisation and MuJoCo refinement for built-in, third-party and real-URDF hands."""
    from support import EXAMPLE_HAND, REFERENCE
    from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with

    if hand == "example_claw":
        reg = _hand_path_registry(monkeypatch, EXAMPLE_HAND.parent)
    elif hand in REFERENCE_HANDS:
        if not (REFERENCE / "hands").is_dir():
            pytest.skip("../shared/reference is absent")
        reg = _hand_path_registry(monkeypatch, ROOT / "examples" / "reference_hands")
    else:
        reg = None
    syn = Synthesizer(hand, "mug", config_with(SynthConfig(), steps=3, seeds=2), registry=reg)
    rec = syn.synthesize_one(0)
    model = syn.model
    assert set(rec["refined"]["q"]) == set(model.actuated_joint_names)
    assert set(rec["optimized"]["q_full"]) == set(model.joint_names)
    assert np.isfinite(rec["losses"]["total"]) and rec["refined"]["penetration_after_mm"] >= 0
    dropped = model.spec.fingers.drop
    assert not set(dropped) & set(rec["finger_map"])


def test_repulsion_is_flat_at_the_demonstrated_separation_and_penalises_coming_closer():
    from dexfg_framework import canonical

    model = hand_model("shadow")
    q, W, T, pts = _posed(model)
    si, sm = canonical.SEGMENT_INDEX["index_distal"], canonical.SEGMENT_INDEX["middle_distal"]
    seg = torch.as_tensor(model.surface.segment)
    reg_i, reg_m = pts[seg == si][:30].float(), pts[seg == sm][:30].float()
    d0 = float(torch.cdist(pts[seg == si], reg_m.double()).min()) * 100  # cm, index to the middle's region
    d0m = float(torch.cdist(pts[seg == sm], reg_i.double()).min()) * 100
    assert d0 < 2.5  # neighbouring fingers: within d1 of each other's regions

    def repulsion(target, w, q):
        q = q.clone().requires_grad_(True)
        r = grasp_losses(model, q, W, target, q.detach(), W, w)["repulsion"]
        (g,) = torch.autograd.grad(r.sum(), q)
        return float(r.detach()), float(g.abs().max())

    target = _target(reg_i, np.zeros(30), {si: reg_i, sm: reg_m})
    target.demo_separation = {(si, sm): d0, (sm, si): d0m}
    at_demo, grad = repulsion(target, LossWeights(), q)
    assert at_demo == pytest.approx(d0 + d0m, abs=1e-3) and grad == 0.0  # the demo is a minimum: no push
    # without the demo floor (truncation at d1 only) the same configuration is pushed apart
    _, grad_d1 = repulsion(target, LossWeights(demo_floor=0.0), q)
    assert grad_d1 > 0.0
    # the middle finger's region moved 5 mm towards the index: closer than demonstrated -> penalised
    toward = (reg_i.mean(0) - reg_m.mean(0))
    closer = _target(reg_i, np.zeros(30), {si: reg_i, sm: reg_m + 0.005 * toward / toward.norm()})
    closer.demo_separation = target.demo_separation
    r_closer, _ = repulsion(closer, LossWeights(), q)
    assert r_closer < at_demo - 0.1  # less repulsion credit, a higher total loss (-lambda2 * repulsion)


def test_a_setting_added_later_keeps_the_config_hash_of_datasets_made_before_it():
    import hashlib
    import json
    from dataclasses import replace

    from dexfg_framework.synth.pipeline import HASH_NEUTRAL, config_with

    def set_path(node, path, value):
        if len(path) == 1:
            return replace(node, **{path[0]: value})
        return replace(node, **{path[0]: set_path(getattr(node, path[0]), path[1:], value)})

    cfg = config_with(grasps=5)
    before = cfg  # every later setting at the value that behaves as before it existed
    for path, neutral in HASH_NEUTRAL.items():
        before = set_path(before, path, neutral)
    # today's defaults (free-finger weight 0.2, closing step 30 degrees) are new settings: a new hash
    assert cfg.hash() != before.hash()
    old = before.as_dict()
    for *parents, leaf in HASH_NEUTRAL:  # the settings as they were written before these existed
        node = old
        for key in parents:
            node = node[key]
        del node[leaf]
    assert before.hash() == hashlib.sha256(json.dumps(old, sort_keys=True).encode()).hexdigest()[:16]
    other = replace(cfg, optim=replace(cfg.optim, weights=replace(cfg.optim.weights, coverage=7.0)))
    assert other.hash() != before.hash()
    assert config_with(cfg, contact_sides="facing").hash() != cfg.hash()
    # the evaluator's settings alike: evaluations cached before contact_sides existed stay valid
    from dexfg_framework.evaluate.metrics import EVAL_HASH_NEUTRAL, EvalConfig

    ev = EvalConfig().as_dict()
    for key in EVAL_HASH_NEUTRAL:
        del ev[key]
    assert EvalConfig().hash() == hashlib.sha256(json.dumps(ev, sort_keys=True).encode()).hexdigest()[:16]
    assert EvalConfig(contact_sides="facing").hash() != EvalConfig().hash()
    from dexfg_framework.errors import DexfgError

    with pytest.raises(DexfgError, match="--contact-sides .front.: give one of facing, both"):
        config_with(contact_sides="front")


def test_a_weight_given_on_the_command_line_is_the_one_the_dataset_records(tmp_path):
    out = tmp_path / "ds"
    r = run_dexfg(["synth", "--hand", "parallel_gripper", "--category", "mug", "--instances", "0", "--steps", "2",
                   "--seeds", "1", "--no-refine", "--threads", "1", "--weight", "coverage=30", "lambda3=2.5",
                   "--out", str(out)])
    assert r.returncode == 0, r.stderr
    weights = json.loads((out / "manifest.json").read_text())["config"]["optim"]["weights"]
    assert weights["coverage"] == 30.0 and weights["lambda3"] == 2.5


def test_a_categorys_own_weights_come_first_then_off_then_the_command_line():
    from dexfg_framework.synth.pipeline import config_with

    paper = config_with().optim.weights
    own = config_with(category_weights={"lambda3": 20.0}).optim.weights
    assert own.lambda3 == 20.0 and paper.lambda3 == LossWeights().lambda3
    assert config_with(category_weights={"lambda3": 20.0}, weights={"lambda3": 7.0}).optim.weights.lambda3 == 7.0
    assert config_with(category_weights={"lambda3": 20.0}, off=("L_G",)).optim.weights.lambda3 == 0.0
    assert config_with(category_weights={"lambda3": 20.0}).hash() != config_with().hash()


def test_a_category_weight_that_is_not_a_loss_weight_names_its_file_and_field(tmp_path):
    from types import SimpleNamespace

    import yaml
    from pydantic import ValidationError

    from dexfg_framework.errors import DexfgError
    from dexfg_framework.specs.category import CategorySpec
    from dexfg_framework.optim.losses import category_weights

    raw = yaml.safe_load((ROOT / "object_categories" / "pen" / "category.yaml").read_text())
    assert raw["synthesis"]["weights"] == {"lambda3": 20}  # the pen's tripod (docs/evaluation/failures.md)
    raw["synthesis"]["weights"] = {"lamda3": 20}
    cat = SimpleNamespace(spec=CategorySpec.model_validate(raw), folder=tmp_path)
    with pytest.raises(DexfgError, match=r"category.yaml: synthesis.weights: lamda3 is not a loss weight"):
        category_weights(cat)
    raw["synthesis"]["weights"] = {"lambda3": -1}
    with pytest.raises(ValidationError, match="give finite numbers >= 0"):
        CategorySpec.model_validate(raw)


def test_a_hands_own_category_weights_go_over_the_categorys_for_that_hand_only(tmp_path):
    from types import SimpleNamespace

    from pydantic import ValidationError

    from dexfg_framework.errors import DexfgError
    from dexfg_framework.optim.losses import category_weights
    from dexfg_framework.specs.category import SynthesisSpec

    spec = SynthesisSpec(weights={"lambda3": 20}, hands={"schunk_svh": {"anchor": 5, "lambda3": 10}}, why="t")
    cat = SimpleNamespace(spec=SimpleNamespace(synthesis=spec), folder=tmp_path)
    assert category_weights(cat, "dexfg", "schunk_svh") == {"lambda3": 10, "anchor": 5}
    assert category_weights(cat, "dexfg", "allegro") == {"lambda3": 20}
    assert category_weights(cat, "dexpilot", "schunk_svh") == {}
    only_hands = SynthesisSpec(hands={"schunk_svh": {"anchor": 5}}, why="t")
    assert category_weights(SimpleNamespace(spec=SimpleNamespace(synthesis=only_hands), folder=tmp_path),
                            "dexfg", "allegro") == {}
    # a bad name under any hand is refused whichever hand is asked for
    bad = SynthesisSpec(hands={"schunk_svh": {"ancor": 5}}, why="t")
    with pytest.raises(DexfgError, match=r"synthesis.hands.schunk_svh: ancor is not a loss weight"):
        category_weights(SimpleNamespace(spec=SimpleNamespace(synthesis=bad), folder=tmp_path), "dexfg", "allegro")
    for kwargs, message in (({"hands": {"svh": {"anchor": -1}}}, "give finite numbers >= 0"),
                            ({"hands": {"svh": {}}}, "at least one"), ({"hands": {"Bad-Name": {"anchor": 5}}},
                                                                      "does not match"), ({}, "give `weights`")):
        with pytest.raises(ValidationError, match=message):
            SynthesisSpec(why="t", **kwargs)


def test_dexfg_synth_uses_the_categorys_weights_unless_told_the_papers(tmp_path):
    base = ["synth", "--hand", "parallel_gripper", "--category", "pen", "--instances", "0", "--steps", "1",
            "--seeds", "1", "--no-refine", "--threads", "1"]
    for flags, lambda3 in (([], 20.0), (["--paper-weights"], LossWeights().lambda3),
                           (["--weight", "lambda3=9"], 9.0)):
        out = tmp_path / f"ds{len(flags)}"
        r = run_dexfg([*base, *flags, "--out", str(out)])
        assert r.returncode == 0, r.stderr
        assert json.loads((out / "manifest.json").read_text())["config"]["optim"]["weights"]["lambda3"] == lambda3
    # a dataset made with the category's weights does not resume under the paper's
    r = run_dexfg([*base, "--paper-weights", "--out", str(tmp_path / "ds0")])
    assert r.returncode == 2 and "config_hash" in r.stderr


def test_dexfg_synth_takes_a_hands_own_category_weights_for_that_hand_only(tmp_path):
    import yaml

    raw = yaml.safe_load((ROOT / "object_categories" / "camera" / "category.yaml").read_text())
    assert raw["synthesis"]["hands"] == {"schunk_svh": {"anchor": 5}}  # docs/evaluation/failures.md
    for hand, anchor in (("schunk_svh", 5.0), ("parallel_gripper", LossWeights().anchor)):
        out = tmp_path / hand
        r = run_dexfg(["synth", "--hand", hand, "--category", "camera", "--instances", "0", "--steps", "1",
                       "--seeds", "1", "--no-refine", "--threads", "1", "--out", str(out)])
        assert r.returncode == 0, r.stderr
        assert json.loads((out / "manifest.json").read_text())["config"]["optim"]["weights"]["anchor"] == anchor


def test_a_baseline_planner_does_not_take_the_categorys_weights(tmp_path):
    out = tmp_path / "dexpilot"
    r = run_dexfg(["synth", "--hand", "allegro", "--category", "pen", "--instances", "0", "--planner", "dexpilot",
                   "--no-refine", "--threads", "1", "--out", str(out)])
    assert r.returncode == 0, r.stderr
    assert json.loads((out / "manifest.json").read_text())["config"]["optim"]["weights"]["lambda3"] == \
        LossWeights().lambda3


def test_a_hand_can_take_another_of_the_categorys_demonstrations(tmp_path):
    import yaml
    from pydantic import ValidationError

    from dexfg_framework.errors import DexfgError, UnknownNameError
    from dexfg_framework.registry import get_registry
    from dexfg_framework.specs.category import CategorySpec
    from dexfg_framework.synth.pipeline import SynthConfig, config_with

    mug = get_registry(load_entrypoints=False).category("mug")
    assert mug.demo_path() == mug.folder / "demos" / "use.demo.yaml"  # the first: the category's own
    assert mug.demo_path("wrap") == mug.demo_path("wrap.demo.yaml") == mug.folder / "demos" / "wrap.demo.yaml"
    with pytest.raises(UnknownNameError, match=r"category 'mug' has no demonstration 'wrapp' \(its demos: use.demo.yaml, "
                                               r"wrap.demo.yaml\). Did you mean 'wrap'\?"):
        mug.demo_path("wrapp")
    # a package that extends the category with its own use.demo.yaml: the name finds the category's own first
    from dataclasses import replace as replace_fields

    extended = replace_fields(mug, added_demos=[tmp_path / "use.demo.yaml"])
    assert extended.demo_path("use") == extended.demo_path() == mug.folder / "demos" / "use.demo.yaml"
    # the SVH's own (docs/evaluation/failures.md); every other hand the first, which the config leaves out
    assert mug.demo_for("schunk_svh") == "wrap.demo.yaml" and mug.demo_for("allegro") is None
    # a choice that is not one of the category's demos names the field and the value
    raw = yaml.safe_load((mug.folder / "category.yaml").read_text())
    raw["synthesis"]["demos"] = {"schunk_svh": "demos/warp.demo.yaml"}
    with pytest.raises(ValidationError, match=r"synthesis.demos.schunk_svh: 'demos/warp.demo.yaml' is not one of"):
        CategorySpec.model_validate(raw)
    # no demo: the hash of the datasets made before the setting existed; a demo: another dataset
    assert SynthConfig(demo=None).hash() == SynthConfig().hash() != config_with(demo="wrap.demo.yaml").hash()
    with pytest.raises(DexfgError, match="give a demonstration's file name"):
        config_with(demo=" ")


def test_dexfg_synth_makes_a_hands_grasps_from_its_demonstration_and_eval_scores_them_against_it(tmp_path):
    from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator, evaluate_records, recorded_grasp
    from dexfg_framework.synth.dataset import GraspDataset

    base = ["synth", "--category", "mug", "--instances", "0", "--steps", "1", "--seeds", "1", "--no-refine",
            "--threads", "1"]
    made = {}
    for name, flags, demo in (("svh", ["--hand", "schunk_svh"], "wrap.demo.yaml"),
                              ("svh_use", ["--hand", "schunk_svh", "--demo", "use"], "use.demo.yaml"),
                              ("gripper", ["--hand", "parallel_gripper"], "use.demo.yaml")):
        out = tmp_path / name
        r = run_dexfg([*base, *flags, "--out", str(out)])
        assert r.returncode == 0, r.stderr
        manifest = json.loads((out / "manifest.json").read_text())
        assert manifest["demo"] == demo and manifest["config"]["demo"] == (None if demo == "use.demo.yaml" else demo)
        made[name] = next(iter(GraspDataset.open(out).records()))
        assert made[name]["demo"] == demo
    r = run_dexfg([*base, "--hand", "schunk_svh", "--demo", "nosuch", "--out", str(tmp_path / "bad")])
    assert r.returncode == 2 and "category 'mug' has no demonstration 'nosuch'" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "bad").exists()
    # the evaluation scores each record against the demonstration it was made from
    rec = made["svh"]
    wrap, use = (GraspEvaluator("schunk_svh", "mug", demo=d) for d in ("wrap.demo.yaml", None))
    assert wrap.syn.demo.path.name == "wrap.demo.yaml" and use.syn.demo.path.name == "use.demo.yaml"
    q, W = recorded_grasp(wrap.model, rec, "optimized")
    target_wrap, target_use = wrap.target(rec["instance"]), use.target(rec["instance"])
    assert not torch.equal(target_wrap.object_contact, target_use.object_contact)
    [scored] = evaluate_records([rec], EvalConfig(simulate=False), workers=1)
    assert (scored["precision"], scored["recall"]) == pytest.approx(wrap.precision_recall(target_wrap, q, W))
    assert (scored["precision"], scored["recall"]) != pytest.approx(use.precision_recall(target_use, q, W))
