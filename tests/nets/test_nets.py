"""DexFG-Net: the grasp vector, the refinement features, the CVAE sampler and RefineNet (tiny
models on a toy dataset from ``dexfg synth``), their weights files, ``dexfg train``, ``dexfg nets
list`` and ``dexfg plan`` (its output read by ``dexfg dataset show`` and ``dexfg eval``)."""
from __future__ import annotations

import json
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from support import hand_model, run_dexfg
from dexfg_framework.errors import DexfgError
from dexfg_framework.nets.data import AugmentConfig, augment, hand_depth, load_training_set
from dexfg_framework.nets.features import RefineFeatures
from dexfg_framework.nets.grasp import GraspCoder
from dexfg_framework.nets.networks import RefineConfig, SamplerConfig
from dexfg_framework.nets.train import (RefineTrainConfig, RefineTrainer, SamplerTrainConfig, SamplerTrainer,
                                        perturb, refine_steps, train_network)
from dexfg_framework.nets.weights import load_net
from dexfg_framework.objects.cloud import write_cloud
from dexfg_framework.synth.pipeline import config_with, synthesize

TINY_SAMPLER = SamplerConfig(pointnet=(32, 64), grasp_feature=32, hidden=(64,), latent=4)
TINY_REFINE = RefineConfig(hidden=(64,), iterations=2)


def tiny_sampler_config(**kw) -> SamplerTrainConfig:
    return replace(SamplerTrainConfig(steps=60, objects_per_step=2, grasps_per_object=4, points=256, kl_warmup=0,
                                      lr=3e-3, net=TINY_SAMPLER, checkpoint_every=1000), **kw)


def tiny_refine_config(**kw) -> RefineTrainConfig:
    return replace(RefineTrainConfig(steps=40, objects_per_step=2, grasps_per_object=4, lr=3e-3, net=TINY_REFINE,
                                     checkpoint_every=1000), **kw)


@pytest.fixture(scope="module")
def toy_dataset(tmp_path_factory) -> Path:
    """Allegro on mugs 0 and 1: 4 short-optimised grasps each, no MuJoCo refinement."""
    out = tmp_path_factory.mktemp("toy") / "allegro_mug"
    synthesize("allegro", "mug", out, instances=[0, 1], config=config_with(steps=30, seeds=4, grasps=4, refine=False))
    return out


@pytest.fixture(scope="module")
def toy(toy_dataset):
    return load_training_set("allegro", [toy_dataset], object_samples=512)


@pytest.fixture(scope="module")
def tiny_nets(toy, tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("nets")
    return {"sampler": train_network("sampler", toy, folder / "sampler.safetensors", tiny_sampler_config(steps=20)),
            "refine": train_network("refine", toy, folder / "refine.safetensors", tiny_refine_config(steps=10))}


@pytest.mark.parametrize("hand", ["allegro", "schunk_svh", "parallel_gripper", "barrett"])
def test_grasp_vectors_round_trip_and_stay_valid(hand):
    model = hand_model(hand)
    coder = GraspCoder(model)
    lo, hi = model.limits(torch.float64)
    gen = torch.Generator().manual_seed(0)
    q = lo + (hi - lo) * torch.rand((5, model.doa), generator=gen, dtype=torch.float64)
    from dexfg_framework.geometry.transforms import axis_angle_to_matrix

    W = torch.eye(4, dtype=torch.float64).repeat(5, 1, 1)
    W[:, :3, :3] = axis_angle_to_matrix(torch.randn((5, 3), generator=gen, dtype=torch.float64))
    W[:, :3, 3] = 0.1 * torch.randn((5, 3), generator=gen, dtype=torch.float64)
    g = coder.encode(q, W)
    assert g.shape == (5, model.doa + 9)
    q2, W2 = coder.decode(g)
    assert torch.allclose(q2, q, atol=1e-9) and torch.allclose(W2, W, atol=1e-9)
    # any vector decodes to a valid grasp: joints in their limits, a proper rotation
    q3, W3 = coder.decode(torch.randn((7, coder.size), generator=gen, dtype=torch.float64) * 3)
    assert ((q3 >= lo - 1e-12) & (q3 <= hi + 1e-12)).all()
    R = W3[:, :3, :3]
    assert torch.allclose(R.transpose(1, 2) @ R, torch.eye(3, dtype=torch.float64).expand(7, 3, 3), atol=1e-9)
    assert torch.allclose(torch.linalg.det(R), torch.ones(7, dtype=torch.float64))


def test_refine_features_have_one_layout_for_every_hand(toy):
    """Hands with different segments and anchors (a gripper has 3 segments and 7 anchors) give
    features of the same size; missing parts are zero; the vectors point at the contact regions."""
    target = toy.objects[0].target
    from dexfg_framework.synth.pipeline import Synthesizer

    for hand in ["allegro", "parallel_gripper"]:
        syn = Synthesizer(hand, "mug")
        tgt = syn.target_for(syn.category.instance(0))
        f = RefineFeatures(syn.model, tgt)
        q = syn.model.named_pose("open").repeat(3, 1)
        W = syn.demo_wrist.float().repeat(3, 1, 1)
        out = f(q, W)
        assert out.shape == (3, RefineFeatures.size)
        assert torch.isfinite(out).all()
    # moving the hand by 1 cm along a segment's association vector shortens it
    model = toy.model
    feats = RefineFeatures(model, target)
    q, W = toy.objects[0].q[:1], toy.objects[0].wrist[:1]
    seg = feats(q, W)[0, :5 * 17].reshape(17, 5) * 5.0
    row = int(torch.argmax(seg[:, 3] * seg[:, 4]))  # the present segment farthest from its region
    assert seg[row, 4] == 1.0 and seg[row, 3] > 0.2
    W2 = W.clone()
    W2[0, :3, 3] += seg[row, :3] / seg[row, :3].norm() * min(0.01, float(seg[row, 3]) / 200)
    seg2 = feats(q, W2)[0, :5 * 17].reshape(17, 5) * 5.0
    assert seg2[row, 3] < seg[row, 3]


def test_augmentation_keeps_grasps_out_of_the_object(toy):
    obj = toy.objects[0]
    model = toy.model
    gen = torch.Generator().manual_seed(0)
    big = AugmentConfig(joints=0.3, translation=0.02, rotation=0.3, max_extra_penetration=0.001)
    q, W = augment(model, obj, obj.q, obj.wrist, gen, big)
    before = hand_depth(model, obj.target, obj.q, obj.wrist)
    after = hand_depth(model, obj.target, q, W)
    assert (after <= before + 0.001 + 1e-6).all()
    changed = (q - obj.q).abs().sum(1) > 0
    assert changed.any() and not changed.all()  # some copies kept, the ones that went in replaced
    # a symmetry axis rotates grasps about it
    sym = replace(obj, symmetry_axis=np.array([0.0, 0.0, 1.0]))
    q2, W2 = augment(model, sym, obj.q, obj.wrist, torch.Generator().manual_seed(1),
                     AugmentConfig(joints=0, translation=0, rotation=0, symmetry_shift=0, max_extra_penetration=1.0))
    assert torch.allclose(W2[:, 2, 3], obj.wrist[:, 2, 3], atol=1e-6)  # heights kept
    assert not torch.allclose(W2[:, :2, 3], obj.wrist[:, :2, 3], atol=1e-4)
    assert torch.allclose(W2[:, :2, 3].norm(dim=1), obj.wrist[:, :2, 3].norm(dim=1), atol=1e-5)


def test_cvae_losses_fall_and_samples_differ(toy):
    trainer = SamplerTrainer(toy, tiny_sampler_config())
    history = [trainer.step(s) for s in range(trainer.cfg.steps)]

    def mean(name, rows):
        return float(np.mean([r[name] for r in rows]))

    first, last = history[:5], history[-5:]
    assert mean("vertex", last) < 0.3 * mean("vertex", first)
    assert mean("joints", last) < 0.7 * mean("joints", first)
    assert mean("total", last) < 0.3 * mean("total", first)
    peak = max(r["kl"] for r in history)
    assert mean("kl", last) < peak  # the KL term is being held down, not left to grow
    from dexfg_framework.nets.features import object_input

    net = trainer.net.eval()
    obj = toy.objects[0]
    points = object_input(obj.target, 256)[None]
    g = net.sample(points, torch.tensor([0]), 8, torch.Generator().manual_seed(0))
    q, _ = trainer.coder.decode(g)
    d = torch.cdist(q, q)
    assert (d + torch.eye(8) * 1e3).min() > 1e-3  # eight different grasps
    # deterministic under the seed
    again = net.sample(points, torch.tensor([0]), 8, torch.Generator().manual_seed(0))
    assert torch.equal(g, again)


def test_refinenet_reduces_penetration_of_perturbed_grasps(toy):
    from dexfg_framework.evaluate.penetration import hand_object_penetration

    trainer = RefineTrainer(toy, tiny_refine_config(steps=60, perturb_translation=0.012))
    for s in range(trainer.cfg.steps):
        trainer.step(s)
    net = trainer.net.eval()
    model, coder = toy.model, trainer.coder
    gen = torch.Generator().manual_seed(123)
    before, after = [], []
    for obj in toy.objects:  # perturbed, and the palm pushed 1.2 cm towards the object's centre
        q, W = perturb(model, obj.q, obj.wrist, gen, 0.15, 0.004, 0.1)
        towards = torch.as_tensor(obj.target.obj.mesh.bounds.mean(0), dtype=W.dtype) - W[:, :3, 3]
        W[:, :3, 3] += 0.012 * towards / towards.norm(dim=1, keepdim=True)
        with torch.no_grad():
            g = refine_steps(net, coder, trainer.features(obj), coder.encode(q, W),
                             torch.full((len(q),), obj.category_index), 3)[-1]
            q2, W2 = coder.decode(g)
        for i in range(len(q)):  # the evaluation's penetration: voxels inside both hand and object
            before.append(hand_object_penetration(model, q[i:i + 1].double(), W[i:i + 1].double(), obj.target.obj,
                                                  0.002)["volume_cm3"])
            after.append(hand_object_penetration(model, q2[i:i + 1].double(), W2[i:i + 1].double(), obj.target.obj,
                                                 0.002)["volume_cm3"])
    assert np.mean(before) > 10.0  # the perturbed hands are in the object
    assert np.mean(after) < 0.6 * np.mean(before)


def test_training_resumes_to_the_same_weights(toy, tmp_path):
    cfg = tiny_sampler_config(steps=8, checkpoint_every=4)
    whole = train_network("sampler", toy, tmp_path / "whole.safetensors", cfg)

    class Killed(Exception):
        pass

    def kill(step, terms):
        if step == 6:
            raise Killed

    out = tmp_path / "resumed.safetensors"
    with pytest.raises(Killed):
        train_network("sampler", toy, out, cfg, progress=kill)
    assert (tmp_path / "resumed.safetensors.ckpt").is_file() and not out.exists()
    train_network("sampler", toy, out, cfg)
    assert not (tmp_path / "resumed.safetensors.ckpt").exists()
    a = load_net(whole, "sampler", toy.model).net.state_dict()
    b = load_net(out, "sampler", toy.model).net.state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)
    info = load_net(out, "sampler", toy.model).info
    assert info["data"]["categories"]["mug"]["instances"] == ["mug_000", "mug_001"]
    assert info["train_config"]["steps"] == 8 and info["seed"] == 0


def test_training_refuses_test_instances_and_other_hands(toy_dataset, tmp_path):
    import shutil

    bad = tmp_path / "with_test"
    shutil.copytree(toy_dataset, bad)
    shard = next((bad / "shards").glob("*.jsonl"))
    rec = json.loads(shard.read_text().splitlines()[0])
    rec.update(key="mug_016", instance="mug_016", instance_index=16)
    with shard.open("a") as f:
        f.write(json.dumps(rec) + "\n")
    with pytest.raises(DexfgError, match=r"test instances \['mug_016'\]"):
        load_training_set("allegro", [bad])
    with pytest.raises(DexfgError, match="field 'hand' is 'allegro'"):
        load_training_set("shadow", [toy_dataset])
    r = run_dexfg(["train", "sampler", "--hand", "allegro", "--dataset", str(bad), "--out", str(tmp_path / "s.safetensors")])
    assert r.returncode == 2 and "mug_016" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "s.safetensors").exists()


def test_weights_files_are_checked(tiny_nets, tmp_path):
    allegro = hand_model("allegro")
    net = load_net(tiny_nets["sampler"], "sampler", allegro, "mug")
    assert net.categories == ["mug"] and net.hand == "allegro"
    with pytest.raises(DexfgError, match="not 'schunk_svh'"):
        load_net(tiny_nets["sampler"], "sampler", hand_model("schunk_svh"))
    with pytest.raises(DexfgError, match="not on category 'knife'"):
        load_net(tiny_nets["sampler"], "sampler", allegro, "knife")
    with pytest.raises(DexfgError, match="a sampler network, not a refine network"):
        load_net(tiny_nets["sampler"], "refine", allegro)
    cut = tmp_path / "cut.safetensors"
    cut.write_bytes(tiny_nets["sampler"].read_bytes()[:-200])
    with pytest.raises(DexfgError, match=f"{cut}: .*truncated"):
        load_net(cut, "sampler", allegro)


def test_nets_list_shows_installed_weights_and_provenance(tiny_nets, tmp_path):
    import shutil

    folder = tmp_path / "nets" / "allegro"
    folder.mkdir(parents=True)
    shutil.copy(tiny_nets["sampler"], folder / "sampler.safetensors")
    (folder / "broken.safetensors").write_bytes(b"not weights")
    r = run_dexfg(["nets", "list", "--json"], env={"DEXFG_NETS": str(tmp_path / "nets")})
    assert r.returncode == 0, r.stderr
    rows = {x["path"]: x for x in json.loads(r.stdout)}
    mine = rows[str(folder / "sampler.safetensors")]
    assert mine["kind"] == "sampler" and mine["categories"] == ["mug"] and mine["where"] == str(tmp_path / "nets")
    assert mine["steps"] == 20 and mine["grasps"] == 8
    assert "not a readable safetensors file" in rows[str(folder / "broken.safetensors")]["problem"]
    # the weights shipped with the built-in hands are listed after the user's, with their provenance
    shipped = [x for x in rows.values() if x["where"] == "hand allegro"]
    assert {x["kind"] for x in shipped} == {"sampler", "refine"}
    assert all(len(x["categories"]) == 10 and x["command"].startswith("dexfg train") for x in shipped)


@pytest.fixture(scope="module")
def mug_scan(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("cloud") / "mug1.ply"
    r = run_dexfg(["scan", "--category", "mug", "--instance", "1", "--view", "2", "--out", str(path)])
    assert r.returncode == 0, r.stderr
    return path


def test_plan_writes_a_dataset_that_eval_reads(tiny_nets, mug_scan, tmp_path):
    out = tmp_path / "plan"
    r = run_dexfg(["plan", "--points", str(mug_scan), "--category", "mug", "--hand", "allegro", "--grasps", "2",
                   "--out", str(out), "--sampler", str(tiny_nets["sampler"]), "--refiner", str(tiny_nets["refine"]),
                   "--iterations", "20", "--json"])
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert len(summary["grasps"]) == 2 and summary["ground_truth"] == "mug_001"
    for key in ("completion_seconds", "sampling_seconds", "iou"):
        assert isinstance(summary[key], float)
    assert (out / "completion.ply").is_file() and len(list((out / "objects").glob("*.ply"))) == 1
    show = run_dexfg(["dataset", "show", str(out), "--json"])
    assert show.returncode == 0 and json.loads(show.stdout)["records"] == 2
    ev = run_dexfg(["eval", str(out), "--json", "--workers", "1"])
    assert ev.returncode == 0, ev.stderr
    res = [json.loads(x) for x in (out / "evaluation.jsonl").read_text().splitlines()]
    assert {x["instance"] for x in res} == {"mug_001"} and all(isinstance(x["success"], bool) for x in res)
    assert all(x["time_planning_s"] < 5 for x in res)
    # the same grasps on the completion itself when the cloud names no ground truth
    bare = tmp_path / "bare.npy"
    np.save(bare, np.asarray(__import__("dexfg_framework.objects.cloud", fromlist=["read_cloud"]).read_cloud(mug_scan).points))
    out2 = tmp_path / "plan_bare"
    r = run_dexfg(["plan", "--points", str(bare), "--category", "mug", "--hand", "allegro", "--grasps", "1",
                   "--out", str(out2), "--sampler", str(tiny_nets["sampler"]), "--refiner", str(tiny_nets["refine"]),
                   "--iterations", "5", "--json"])
    assert r.returncode == 0, r.stderr
    assert "iou" not in json.loads(r.stdout)
    ev = run_dexfg(["eval", str(out2), "--json", "--workers", "1", "--no-sim"])
    assert ev.returncode == 0, ev.stderr
    res = json.loads((out2 / "evaluation.jsonl").read_text().splitlines()[0])
    assert res["instance"].startswith("completion-")
    # evaluated in one run with another dataset, each record is scored on its own folder's mesh
    out3 = tmp_path / "plan_bare_again"
    shutil.copytree(out2, out3, ignore=shutil.ignore_patterns("evaluation.jsonl", "*.lock"))
    ev = run_dexfg(["eval", str(out3), str(out), "--json", "--workers", "1", "--no-sim"])
    assert ev.returncode == 0, ev.stderr
    again = json.loads((out3 / "evaluation.jsonl").read_text().splitlines()[0])
    for k in ("penetration_depth_cm", "eps_quality", "precision", "recall"):
        assert again[k] == res[k], k


def _cloud(tmp_path, name, points):
    path = tmp_path / name
    if name.endswith(".ply"):
        write_cloud(path, points)
    else:
        np.savetxt(path, points)
    return path


@pytest.mark.parametrize("case", ["empty", "three", "nan", "millimetres", "other_hand", "other_category",
                                  "truncated"])
def test_plan_refuses_bad_input_with_a_clear_message(case, tiny_nets, mug_scan, tmp_path):
    from dexfg_framework.objects.cloud import read_cloud

    pts = read_cloud(mug_scan).points
    points, hand, category, sampler = str(mug_scan), "allegro", "mug", str(tiny_nets["sampler"])
    expect = {"empty": "expected (N, 3)", "three": "3 points; at least 50", "nan": "NaN or infinite",
              "millimetres": "millimetres", "other_hand": "not 'schunk_svh'", "other_category": "not on category 'knife'",
              "truncated": "truncated"}[case]
    if case == "empty":
        points = str(_cloud(tmp_path, "empty.xyz", np.zeros((0, 3))))
    elif case == "three":
        points = str(_cloud(tmp_path, "three.xyz", pts[:3]))
    elif case == "nan":
        bad = pts.copy()
        bad[7, 1] = np.nan
        points = str(_cloud(tmp_path, "nan.xyz", bad))
    elif case == "millimetres":
        points = str(_cloud(tmp_path, "mm.ply", pts * 1000))
    elif case == "other_hand":
        hand = "schunk_svh"
    elif case == "other_category":
        category = "knife"
    else:
        cut = tmp_path / "cut.safetensors"
        cut.write_bytes(Path(sampler).read_bytes()[:1000])
        sampler = str(cut)
    out = tmp_path / "plan"
    r = run_dexfg(["plan", "--points", points, "--category", category, "--hand", hand, "--out", str(out),
                   "--sampler", sampler, "--refiner", str(tiny_nets["refine"]), "--iterations", "5"])
    assert r.returncode == 2
    assert expect in r.stderr and "Traceback" not in r.stderr
    named = {"empty": points, "three": points, "nan": points, "millimetres": points, "truncated": sampler}
    assert named.get(case, sampler) in r.stderr
    assert not out.exists()  # nothing written


@pytest.mark.cuda
@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device")
def test_sampling_and_refinement_on_cuda_match_the_cpu(tiny_nets):
    from dexfg_framework.nets.plan import NetPlanner, PlanConfig

    cfg = PlanConfig(grasps=3, sim_refine=False)
    out = {}
    for device in ("cpu", "cuda"):
        planner = NetPlanner("allegro", "mug", sampler=str(tiny_nets["sampler"]), refiner=str(tiny_nets["refine"]),
                             device=device)
        grasps, _, _ = planner.plan_object(planner.category.instance(1), None, cfg)
        out[device] = torch.cat([g.q for g in grasps])
    assert torch.allclose(out["cpu"], out["cuda"].cpu(), atol=1e-3)


@pytest.mark.parametrize("hand", ["allegro", "schunk_svh"])
def test_shipped_weights_cover_every_category_and_never_saw_a_test_instance(hand, registry, tmp_path, monkeypatch):
    from dexfg_framework.nets.weights import find_net

    monkeypatch.setenv("DEXFG_NETS", str(tmp_path))  # no user weights in the way
    model = hand_model(hand)
    for kind in ("sampler", "refine"):
        path = find_net(registry, kind, hand, "mug")
        assert path.parent == registry.hand(hand).folder / "nets"
        net = load_net(path, kind, model)
        assert sorted(net.categories) == sorted(registry.categories())
        for name, seen in net.info["data"]["categories"].items():
            cat = registry.category(name)
            test = {cat.instance_name(i) for i in cat.test_indices}
            assert seen["instances"] and not set(seen["instances"]) & test
        assert net.info["seed"] == 0 and net.info["command"].startswith(f"dexfg train {kind} --hand {hand}")


def test_planned_grasps_are_ranked_by_the_evaluators_precision_and_recall(tiny_nets):
    """The planner's ranking counts touched and demonstrated samples as `dexfg eval` does (one
    definition, evaluate/metrics.py: demonstration_touches): the precision and recall it ranks by
    are the evaluator's for the same grasp on the same target (up to float32 against float64)."""
    from dexfg_framework.evaluate.metrics import GraspEvaluator
    from dexfg_framework.registry import get_registry
    from dexfg_framework.nets.plan import NetPlanner, PlanConfig

    reg = get_registry(load_entrypoints=False)
    planner = NetPlanner("allegro", "mug", registry=reg, sampler=str(tiny_nets["sampler"]),
                         refiner=str(tiny_nets["refine"]))
    obj = planner.category.instance(16)
    grasps, target, _ = planner.plan_object(obj, None, PlanConfig(grasps=4, candidates=1, sim_refine=False))
    ev = GraspEvaluator("allegro", "mug", registry=reg)
    for g in grasps:
        p, r = ev.precision_recall(ev.target(obj.name), g.q.double(), g.wrist.double())
        assert (g.precision, g.recall) == pytest.approx((p, r), abs=2e-3)
