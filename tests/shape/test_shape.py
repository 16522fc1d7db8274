"""The category shape model: a tiny training run, its files, correspondence and contact diffusion."""
from __future__ import annotations

import json
import os
from dataclasses import replace

import numpy as np
import pytest
import torch
from support import ROOT, run_dexfg

from dexfg_framework.errors import DexfgError
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.model import ShapeModel, ShapeModelConfig
from dexfg_framework.shape.samples import SampleConfig, sdf_samples
from dexfg_framework.shape.train import TrainConfig, train_shape_model

BLOCKS = ROOT / "plugins" / "dexfg-example-category" / "src" / "dexfg_example_category" / "blocks"
TINY = TrainConfig(steps=300, instances_per_step=2, points_per_instance=1024, checkpoint_every=50, lr=3e-3,
                   model=ShapeModelConfig(latent_dim=8, warp_hidden=32, warp_steps=2, template_hidden=64,
                                          template_layers=3, fourier_bands=1),
                   samples=SampleConfig(n_points=6000))


@pytest.fixture(scope="module")
def blocks():
    os.environ["DEXFG_CATEGORY_PATH"] = str(BLOCKS)
    try:
        yield get_registry(load_entrypoints=False).category("example_blocks")
    finally:
        os.environ.pop("DEXFG_CATEGORY_PATH", None)


@pytest.fixture(scope="module")
def tiny(blocks, tmp_path_factory):
    out = tmp_path_factory.mktemp("shape") / "blocks.safetensors"
    model = train_shape_model(blocks, out, TINY)
    return model, out


def test_tiny_training_lowers_the_loss(tiny):
    model, out = tiny
    hist = np.array(model.info["history"])
    assert out.is_file() and not out.with_name(out.name + ".ckpt").exists()
    assert hist[-1, 2] < 0.5 * hist[0, 2], hist[:, 2]


def test_trained_sdf_is_negative_inside_and_positive_outside(tiny, blocks):
    model, _ = tiny
    obj = blocks.instance(0)
    pts, sdf = sdf_samples(obj, model.scale, SampleConfig(n_points=4000), seed=5)
    with torch.no_grad():
        pred = model.sdf_normalised(torch.as_tensor(pts), model.codes[0].expand(len(pts), -1)).numpy()
    inside, outside = sdf < -0.02, sdf > 0.02
    assert inside.sum() > 50 and outside.sum() > 50
    assert (pred[inside] < 0).mean() > 0.9
    assert (pred[outside] > 0).mean() > 0.9


def test_the_template_instance_is_barely_warped(tiny, blocks):
    model, _ = tiny
    assert model.instances[0] == blocks.instance(0).name
    pts, _ = blocks.instance(0).sample_surface(1000, 3)
    with torch.no_grad():
        u = model.to_template(torch.as_tensor(pts, dtype=torch.float32), model.codes[0]).numpy()
    drift = np.linalg.norm(u * model.scale - pts, axis=1)
    assert np.median(drift) < 0.002, np.median(drift)  # metres


def test_weights_round_trip(tiny):
    model, out = tiny
    again = ShapeModel.load(out)
    assert again.cfg == model.cfg and again.scale == model.scale and again.instances == model.instances
    x = torch.rand(50, 3) - 0.5
    with torch.no_grad():
        assert torch.equal(model.sdf_normalised(x, model.codes[1].expand(50, -1)),
                           again.sdf_normalised(x, again.codes[1].expand(50, -1)))
    assert again.info["steps"] == TINY.steps and again.info["train_seconds"] > 0


def test_bad_weight_files_are_refused_clearly(tiny, tmp_path):
    model, out = tiny
    with pytest.raises(DexfgError, match="not found"):
        ShapeModel.load(tmp_path / "missing.safetensors")
    junk = tmp_path / "junk.safetensors"
    junk.write_bytes(b"\x00\x01 not safetensors")
    with pytest.raises(DexfgError, match="not a readable safetensors"):
        ShapeModel.load(junk)
    from safetensors.torch import save_file

    other = tmp_path / "other.safetensors"
    save_file({"codes": torch.zeros(2, 8)}, str(other), metadata={"format": "something-else"})
    with pytest.raises(DexfgError, match="format"):
        ShapeModel.load(other)
    cut = tmp_path / "cut.safetensors"
    cut.write_bytes(out.read_bytes()[: len(out.read_bytes()) // 2])
    with pytest.raises(DexfgError, match=str(cut.name)):
        ShapeModel.load(cut)


def test_interrupted_training_resumes_to_the_same_weights(blocks, tmp_path, tiny):
    model, _ = tiny
    cfg = replace(TINY, steps=100)
    out = tmp_path / "resumed.safetensors"

    class Stop(Exception):
        pass

    def stop_at_60(step, terms):
        if step == 60:
            raise Stop

    with pytest.raises(Stop):
        train_shape_model(blocks, out, cfg, progress=stop_at_60)
    ckpt = out.with_name(out.name + ".ckpt")
    assert ckpt.is_file() and not out.exists()  # checkpoint at 50, no half-written final file
    resumed = train_shape_model(blocks, out, cfg)
    straight = train_shape_model(blocks, tmp_path / "straight.safetensors", cfg)
    for (k, a), b in zip(resumed.state_dict().items(), straight.state_dict().values()):
        assert torch.allclose(a, b, atol=1e-6), k


def test_correspondence_maps_the_template_onto_itself_and_diffuses_contact(tiny, blocks):
    from dexfg_framework.contact.extract import ContactMaps
    from dexfg_framework.shape.correspond import Correspondence, diffuse_contact

    model, _ = tiny
    corr = Correspondence(model, n_candidates=5000, infer_steps=50)
    src, dst = blocks.instance(0), blocks.instance(1)
    k = np.stack([src.keypoints[n] for n in ("top_center", "base_center")])
    same = corr.map_points(src, k, src, refine_steps=0)
    assert np.linalg.norm(same - k, axis=1).max() < 0.004
    moved = corr.map_points(src, k, dst, refine_steps=5)
    assert moved[0, 2] > moved[1, 2] + 0.01  # the top stays above the base
    # a contact map on the top of the source block lands on the top of the target block
    pts, nrm = src.sample_surface(800, 1)
    top = pts[:, 2] > pts[:, 2].max() - 1e-4
    maps = ContactMaps(pts, nrm, np.where(top, 0.0, 0.05), top.astype(float), top, np.where(top, 0, -1),
                       np.where(top, 34, -1), np.where(top, 0.01, np.inf), np.zeros((1, 3)), np.zeros(1, int),
                       np.zeros(1), np.zeros(1), np.zeros(1, bool), ["palm_center"], np.zeros((1, 3)),
                       object_faces_hand=~top | (pts[:, 0] > 0))  # the top's -x half: not facing
    out = diffuse_contact(maps, src, dst, corr, n_points=600, seed=2)
    assert len(out.object_points) == 600 and out.object_in_contact.any()
    # the facing flags travel with the labels: the in-contact samples that do not face the hand are
    # those that took them from the top's -x half
    inside = out.object_in_contact
    assert 0.2 < (~out.object_faces_hand[inside]).mean() < 0.8
    assert out.object_faces_hand[~inside].all()
    on_top = out.object_points[:, 2] > out.object_points[:, 2].max() - 0.003
    assert (on_top[out.object_in_contact]).mean() > 0.9
    assert (out.object_segment[out.object_in_contact] == 0).all()
    assert (out.object_contact[~out.object_in_contact] == 0).all()


def test_inferred_codes_are_cached_by_mesh_and_model_not_by_name(tiny, blocks, tmp_path, monkeypatch):
    from dexfg_framework.objects.mesh import ObjectMesh, object_from_file
    import dexfg_framework.shape.correspond as correspond

    monkeypatch.setenv("DEXFG_CACHE", str(tmp_path / "cache"))
    calls = []
    real = correspond.infer_code_for_mesh
    monkeypatch.setattr(correspond, "infer_code_for_mesh", lambda *a, **k: calls.append(1) or real(*a, **k))
    model, _ = tiny
    other = blocks.instance(1)
    path = tmp_path / f"{blocks.instance_name(0)}.ply"  # a file named like the template instance...
    other.mesh.export(path)  # ...holding another block
    scan = object_from_file(path, blocks.name)
    code = correspond.Correspondence(model, infer_steps=20, template=blocks.instance(0)).code(scan)
    assert calls == [1]  # inferred: a file is never given a training code by its name
    assert not torch.equal(code, model.codes[model.instances.index(blocks.instance_name(0))])
    # the same mesh under another name and category, with the template as another package exported
    # it (float32 coordinates): read from the cache
    renamed = ObjectMesh("my_scan", scan.mesh.copy(), "another_category")
    t = blocks.instance(0).mesh.copy()
    t.vertices = t.vertices.astype(np.float32).astype(np.float64)
    exported = ObjectMesh("template_copy", t, "another_category")
    again = correspond.Correspondence(model, infer_steps=20, template=exported).code(renamed)
    assert calls == [1] and torch.equal(again, code)


def test_train_and_eval_commands(tmp_path, blocks, tiny):
    _, weights = tiny
    env = dict(os.environ, DEXFG_CATEGORY_PATH=str(BLOCKS))
    r = run_dexfg(["correspond", "eval", "--category", "example_blocks", "--weights", str(weights), "--json"],
                  env=env)
    assert r.returncode == 0, r.stderr
    import json

    res = json.loads(r.stdout)
    assert {"pck_0.01", "pck_0.02", "n_keypoints", "baseline"} <= set(res)
    assert res["n_keypoints"] == 5 and 0.0 <= res["pck_0.02"] <= 1.0
    r = run_dexfg(["correspond", "eval", "--category", "example_blocks"], env=env)
    assert r.returncode == 2 and "train one with `dexfg train shape" in r.stderr and "Traceback" not in r.stderr
    existing = tmp_path / "w.safetensors"
    existing.write_bytes(b"x")
    r = run_dexfg(["train", "shape", "--category", "example_blocks", "--out", str(existing)], env=env)
    assert r.returncode == 2 and "--force" in r.stderr


def test_category_training_settings_are_merged_and_checked(blocks):
    from dexfg_framework.shape.train import config_from_dict, train_config_for

    spec = blocks.spec
    try:
        object.__setattr__(spec, "shape_training", {"w_warp": 1, "warp_prior": "identity",
                                                    "samples": {"far_sigma": 0.02}})
        cfg = train_config_for(blocks, steps=40, w_warp=None)
        assert (cfg.w_warp, cfg.warp_prior, cfg.steps, cfg.samples.far_sigma) == (1.0, "identity", 40, 0.02)
        assert train_config_for(blocks, w_warp=0.3).w_warp == 0.3  # the command line wins
        object.__setattr__(spec, "shape_training", {"w_wrap": 1.0})
        with pytest.raises(DexfgError, match=r"category\.yaml: shape_training\.w_wrap: unknown setting"):
            train_config_for(blocks)
    finally:
        object.__setattr__(spec, "shape_training", {})
    with pytest.raises(DexfgError, match=r"warp_prior: 'boxes' is not one of"):
        config_from_dict({"warp_prior": "boxes"})
    with pytest.raises(DexfgError, match=r"samples\.near_sigma: expected float, got 'small'"):
        config_from_dict({"samples": {"near_sigma": "small"}})
    with pytest.raises(DexfgError, match=r"steps: expected int, got 1\.5"):
        config_from_dict({"steps": 1.5})


def test_the_warp_prior_is_recorded_and_used_again_for_new_codes(blocks, tmp_path):
    from dexfg_framework.shape.infer import infer_code_for_mesh, trained_prior

    cfg = replace(TINY, steps=20, warp_prior="identity", w_warp=0.7)
    model = train_shape_model(blocks, tmp_path / "identity.safetensors", cfg)
    again = ShapeModel.load(tmp_path / "identity.safetensors")
    assert trained_prior(again) == (0.7, "identity")
    # the identity prior pulls an inferred code's warp towards no motion harder than no prior does
    obj = blocks.instance(1)
    pts, _ = obj.sample_surface(500, 3)
    x = torch.as_tensor(pts / model.scale, dtype=torch.float32)

    def warp_motion(m):
        c = infer_code_for_mesh(m, obj, steps=60)
        with torch.no_grad():
            return (m.warp(x, c.expand(len(x), -1)) - x).norm(dim=-1).mean().item()

    strong = ShapeModel.load(tmp_path / "identity.safetensors")
    strong.info["train_config"]["w_warp"] = 50.0
    assert warp_motion(strong) < warp_motion(again)


def test_train_command_refuses_bad_settings_clearly(blocks, tmp_path):
    env = dict(os.environ, DEXFG_CATEGORY_PATH=str(BLOCKS))
    for flag, said in ((["--set", "w_pair"], "expected NAME=VALUE"),
                       (["--set", "samples.bogus=1"], "--set.samples.bogus: unknown setting"),
                       (["--set", "lr=fast"], "--set.lr: expected float, got 'fast'")):
        r = run_dexfg(["train", "shape", "--category", "example_blocks", "--out", str(tmp_path / "x.safetensors"),
                       *flag], env=env)
        assert r.returncode == 2 and said in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "x.safetensors").exists()


def test_shipped_shape_models_were_made_with_their_category_settings():
    """Each built-in category's weights record the training settings its category.yaml declares."""
    from dataclasses import asdict

    from dexfg_framework.shape.train import train_config_for

    reg = get_registry(load_entrypoints=False)
    checked = 0
    for name, cat in reg.categories().items():
        path = cat.weights_path("shape_model")
        if path is None or cat.source != "builtin":
            continue
        made = ShapeModel.load(path).info
        recorded, expected = made["train_config"], asdict(train_config_for(cat))
        for key, value in expected.items():
            if key == "checkpoint_every":
                continue
            value = json.loads(json.dumps(value))  # as recorded: tuples become lists
            got = recorded.get(key, value) if key != "warp_prior" else recorded.get(key, "box")
            assert got == value, f"{name}: weights made with {key}={got!r}, category.yaml says {value!r}"
        assert made["command"].startswith("dexfg train shape --category " + name), made["command"]
        checked += 1
    assert checked >= 10


# ---------------------------------------------------------------------- registration warp prior
SMALL_REGISTRATION = {"n_points": 600, "steps": 80, "controls": 64}


def test_registration_follows_a_part_that_box_alignment_misses():
    """A long-clipped pen registered onto the template pen: the clip's free end lands on the
    template's clip end (to 6 mm; box alignment leaves it over 10 mm off), with no fold in the field.

    The clip end's error depends on the surface sample: 1.9-5.0 mm over seeds 0-5 with manifold3d
    3.5.5's tessellation of the pens, 2.4-5.0 mm with 4.0.0's; the bound leaves room for both."""
    from dexfg_framework.shape.register import register

    pen = get_registry(load_entrypoints=False).category("pen")
    tmpl, other = pen.instance(0), pen.instance(19)
    field = register(other, tmpl)
    x = torch.as_tensor(np.stack([other.keypoints[k] for k in ("clip_top", "tip", "cap_end_center")]),
                        dtype=torch.float32)
    want = np.stack([tmpl.keypoints[k] for k in ("clip_top", "tip", "cap_end_center")])
    with torch.no_grad():
        got, boxed = field(x).numpy(), field.box(x).numpy()
    err, box_err = np.linalg.norm(got - want, axis=1), np.linalg.norm(boxed - want, axis=1)
    assert err[0] < 0.006 and box_err[0] > 0.01, (err, box_err)
    assert err[1:].max() < 0.002, err
    assert field.chamfer < 0.0015, field.chamfer
    # no fold: the field's Jacobian keeps a positive determinant over the surface
    pts, _ = other.sample_surface(500, 4)
    p = torch.as_tensor(pts, dtype=torch.float64)
    jac = torch.func.vmap(torch.func.jacrev(lambda q: field(q[None])[0]))(p)
    assert torch.linalg.det(jac).min() > 0.05
    assert field(p).dtype == torch.float64  # dtype (and device) follow the input


def test_registration_of_a_shape_onto_itself_is_close_to_identity_and_cached(blocks):
    from dexfg_framework.shape.register import RegistrationConfig, registration_to

    obj = blocks.instance(1)
    cfg = RegistrationConfig(**SMALL_REGISTRATION)
    field = registration_to(obj, obj, cfg)
    pts, _ = obj.sample_surface(400, 9)
    x = torch.as_tensor(pts, dtype=torch.float32)
    with torch.no_grad():
        moved = np.linalg.norm(field(x).numpy() - pts, axis=1)
    # 600 samples lie about 4 mm apart on this 10 cm block: the fit may slide points a little along flat faces
    assert np.median(moved) < 0.02 * obj.diagonal, np.median(moved)
    again = registration_to(obj, obj, cfg)  # read back from DEXFG_CACHE/registrations
    assert np.array_equal(again.weights, field.weights)


def test_training_with_the_registration_prior_records_it_and_reuses_it_for_new_codes(blocks, tmp_path):
    from dexfg_framework.shape.infer import infer_code_for_mesh, trained_config
    from dexfg_framework.shape.register import RegistrationConfig
    from dexfg_framework.shape.train import config_from_dict, instance_prior

    cfg = config_from_dict({"steps": 20, "warp_prior": "registration", "w_warp": 0.5,
                            "registration": {**SMALL_REGISTRATION, "widths": [0.3, 0.1]}})
    assert cfg.registration == RegistrationConfig(**SMALL_REGISTRATION, widths=(0.3, 0.1))
    cfg = replace(TINY, steps=20, warp_prior=cfg.warp_prior, w_warp=cfg.w_warp, registration=cfg.registration)
    model = train_shape_model(blocks, tmp_path / "reg.safetensors", cfg)
    again = ShapeModel.load(tmp_path / "reg.safetensors")
    made = trained_config(again)
    assert (made.warp_prior, made.w_warp, made.registration) == ("registration", 0.5, cfg.registration)
    # an inferred code's warp is pulled towards the registration, harder with a heavier prior
    tmpl, obj = blocks.instance(0), blocks.instance(1)
    pts, _ = obj.sample_surface(500, 3)
    x = pts / model.scale
    target = instance_prior(obj, x, model.scale, "registration", tmpl, cfg.registration, cfg.seed)

    def distance_to_prior(m):
        c = infer_code_for_mesh(m, obj, steps=60, template=tmpl)
        with torch.no_grad():
            u = m.warp(torch.as_tensor(x, dtype=torch.float32), c.expand(len(x), -1)).numpy()
        return np.linalg.norm(u - target, axis=1).mean()

    strong = ShapeModel.load(tmp_path / "reg.safetensors")
    strong.info["train_config"]["w_warp"] = 50.0
    assert distance_to_prior(strong) < distance_to_prior(again)
    with pytest.raises(DexfgError, match=r"registration\.widths: expected a list of numbers, got 'wide'"):
        config_from_dict({"registration": {"widths": "wide"}})
