"""Object categories: built-in procedural instances, mesh files, the category registry and files."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
import trimesh

from support import DEXFG, REFERENCE, ROOT, requires_reference, run_dexfg
from dexfg_framework.errors import SpecError
from dexfg_framework.objects.category import check_category_folder
from dexfg_framework.objects.mesh import load_mesh_file
from dexfg_framework.registry import get_registry

CATEGORIES = ["camera", "flashlight", "hammer", "key", "knife", "mug", "pen", "phone", "scissors", "spray_bottle"]
EXAMPLE_CATEGORY = ROOT / "plugins" / "dexfg-example-category"
BLOCKS = EXAMPLE_CATEGORY / "src" / "dexfg_example_category" / "blocks"


@pytest.fixture(scope="module")
def registry():
    return get_registry(load_entrypoints=False)


def test_the_ten_simulation_categories_are_built_in(registry):
    assert sorted(registry.categories()) == CATEGORIES
    for name in CATEGORIES:
        cat = registry.category(name)
        assert cat.n_instances >= 16 and len(cat.test_indices) >= 4 and 0 not in cat.test_indices
        assert len(cat.spec.keypoints) >= 5
        assert cat.source == "builtin"


@pytest.mark.parametrize("name", CATEGORIES)
def test_every_instance_is_watertight_plausible_and_its_keypoints_lie_on_it(registry, name):
    cat = registry.category(name)
    extents = []
    for i in [*range(cat.n_instances), *cat.extra_indices]:  # the dataset-only extra ones too
        obj = cat.instance(i)
        m = obj.mesh
        assert m.is_watertight and m.body_count == 1, obj.name
        assert m.volume > 0
        assert 0.0015 < m.extents.min() and 0.03 < m.extents.max() < 0.45, (obj.name, m.extents)  # keys are 2 mm
        kp = np.array([obj.keypoints[k] for k in cat.spec.keypoints])
        d = obj.signed_distance_exact(kp)
        assert np.abs(d).max() < 1e-3, (obj.name, dict(zip(cat.spec.keypoints, d)))
        pts, _ = obj.sample_surface(2000, 0)
        for region, mask in obj.region_masks(pts).items():
            assert mask.any(), (obj.name, region)
        extents.append(m.extents)
    # shapes vary across the category: the bounding boxes are not all alike
    assert np.std(np.array(extents), axis=0).max() > 0.002


def test_extra_instances_are_generated_for_datasets_but_neither_held_out_nor_in_the_shape_model(registry):
    from dexfg_framework.shape.model import category_shape_model, training_indices
    from dexfg_framework.synth.pipeline import instance_list

    cat = registry.category("mug")
    n, extra = cat.n_instances, cat.extra_indices
    assert n == 20 and extra == list(range(20, 40))
    assert [cat.instance_name(i) for i in extra[:2]] == ["mug_020", "mug_021"]
    assert cat.index_of("mug_025") == 25 and cat.index_of(25) == 25 and cat.instance_names[25] == "mug_025"
    g = cat.spec.generator
    made = cat.generator.generate(25, g.seed, g.overrides).mesh
    assert np.array_equal(cat.instance(25).mesh.vertices, made.vertices)  # the generator's own instance 25
    assert not set(extra) & set(cat.train_indices + cat.test_indices)
    assert not set(extra) & set(training_indices(cat))
    assert "mug_025" not in category_shape_model(cat).instances
    assert instance_list(cat, None, None, "train") == cat.train_indices + extra  # a dataset's training split
    assert not set(extra) & set(instance_list(cat, None, None, "test"))
    assert instance_list(cat, None, 100) == list(range(n))  # no split: the category's own only
    with pytest.raises(SpecError, match="out of range"):
        cat.index_of(40)


def test_instances_are_deterministic(registry):
    a = registry.category("mug").instance(5).mesh
    b = get_registry(load_entrypoints=False).category("mug").instance(5).mesh
    np.testing.assert_array_equal(a.vertices, b.vertices)


def test_grid_sdf_agrees_with_the_exact_distance(registry, tmp_path, monkeypatch):
    monkeypatch.setenv("DEXFG_CACHE", str(tmp_path))
    import torch

    obj = registry.category("knife").instance(3)
    p = obj.mesh.bounds[0] + np.random.default_rng(0).random((400, 3)) * obj.mesh.extents
    grid = obj.sdf_grid(64)
    err = np.abs(grid(torch.as_tensor(p)).numpy() - obj.signed_distance_exact(p))
    assert err.max() <= grid.max_error
    assert list((tmp_path / "sdf").glob("*.npz"))  # cached on disk, no pickle


def test_mesh_files_in_millimetres_or_absurd_sizes_are_refused(tmp_path):
    box = trimesh.creation.box(extents=(60, 40, 30))  # millimetres
    box.export(tmp_path / "box_mm.stl")
    with pytest.raises(SpecError, match=r"box_mm.stl: the mesh is 60 m across .* looks like millimetres: set scale: 0.001"):
        load_mesh_file(tmp_path / "box_mm.stl")
    mesh, warnings = load_mesh_file(tmp_path / "box_mm.stl", scale=0.001)
    assert np.allclose(mesh.extents, (0.06, 0.04, 0.03)) and warnings == []
    trimesh.creation.box(extents=(1e-3, 1e-3, 1e-3)).export(tmp_path / "tiny.obj")
    with pytest.raises(SpecError, match="too small for a graspable object"):
        load_mesh_file(tmp_path / "tiny.obj")
    (tmp_path / "broken.ply").write_bytes(b"ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n")
    with pytest.raises(SpecError, match="broken.ply: cannot read mesh|broken.ply: the file holds no triangles"):
        load_mesh_file(tmp_path / "broken.ply")
    (tmp_path / "x.fbx").write_text("nope")
    with pytest.raises(SpecError, match="unsupported mesh format '.fbx'"):
        load_mesh_file(tmp_path / "x.fbx")
    with pytest.raises(SpecError, match="not found"):
        load_mesh_file(tmp_path / "missing.obj")


def test_holes_are_filled_or_reported_and_huge_meshes_simplified(tmp_path):
    box = trimesh.creation.box(extents=(0.05, 0.05, 0.05))
    holed = trimesh.Trimesh(box.vertices, box.faces[2:])  # two triangles missing: one square hole
    holed.export(tmp_path / "holed.stl")
    mesh, warnings = load_mesh_file(tmp_path / "holed.stl")
    assert mesh.is_watertight and "holes filled" in warnings[0]
    big = trimesh.creation.icosphere(7, radius=0.05)  # 327k faces
    big.export(tmp_path / "big.ply")
    mesh, warnings = load_mesh_file(tmp_path / "big.ply")
    assert len(mesh.faces) <= 60_000 and "simplified" in warnings[0]


def _seam_split_cube(folder) -> None:
    """A textured 4 cm cube as scanners write them: each side its own patch of the texture atlas,
    so corners are split into vertices that differ only in their UVs; its texture image is missing."""
    sides = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float) * 0.04
    lines = ["mtllib cube.mtl", "usemtl skin"]
    for k, side in enumerate(sides):
        lines += ["v %f %f %f" % tuple(corners[i]) for i in side]
        lines += [f"vt {(k + u) / 6:f} {v:f}" for u, v in ((0, 0), (1, 0), (1, 1), (0, 1))]
    for k in range(6):
        a, b, c, d = (4 * k + j for j in (1, 2, 3, 4))
        lines += [f"f {a}/{a} {b}/{b} {c}/{c}", f"f {a}/{a} {c}/{c} {d}/{d}"]
    (folder / "cube.obj").write_text("\n".join(lines) + "\n")
    (folder / "cube.mtl").write_text("newmtl skin\nmap_Kd texture_map.jpg\n")


def test_a_seam_split_scan_is_merged_watertight_without_texture_noise(tmp_path, capfd):
    _seam_split_cube(tmp_path)
    raw = trimesh.load(tmp_path / "cube.obj", force="mesh", process=True)
    assert not raw.is_watertight  # what trimesh alone makes of it
    capfd.readouterr()
    mesh, warnings = load_mesh_file(tmp_path / "cube.obj")
    assert mesh.is_watertight and len(mesh.vertices) == 8
    assert "16 vertices merged across seams" in warnings[0] and "now watertight" in warnings[0]
    assert abs(mesh.volume - 0.04 ** 3) < 1e-9
    assert "texture_map.jpg" not in capfd.readouterr().err


def test_a_nan_vertex_is_named(tmp_path):
    box = trimesh.creation.box(extents=(0.05, 0.05, 0.05))
    v = box.vertices.copy()
    v[5] = np.nan
    (tmp_path / "nan.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in v)
                                      + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in box.faces))
    with pytest.raises(SpecError, match=r"nan.obj: vertex \d+ is \[nan, nan, nan\]"):
        load_mesh_file(tmp_path / "nan.obj")


@requires_reference()
@pytest.mark.reference
def test_real_scans_from_the_reference_folder_load():
    mug, _ = load_mesh_file(REFERENCE / "objects" / "mug" / "ocrtoc_mug.ply")
    assert 0.05 < mug.extents.max() < 0.2
    pyb, warnings = load_mesh_file(REFERENCE / "objects" / "mug" / "pybullet_mug.obj")
    assert warnings  # not watertight on purpose: repaired or reported


def test_category_folder_problems_name_file_and_field(tmp_path):
    import shutil

    folder = tmp_path / "mug"
    shutil.copytree(ROOT / "object_categories" / "mug", folder)
    text = (folder / "category.yaml").read_text()
    text = text.replace("generator: {name: mug,", "generator: {name: mugg,")
    (folder / "category.yaml").write_text(text)
    reg = get_registry(load_entrypoints=False)
    _, problems = check_category_folder(folder, reg.generators())
    assert any("generator.name: no shape generator 'mugg' is registered" in p and "did you mean 'mug'?" in p
               for p in problems), problems
    text = text.replace("generator: {name: mugg,", "generator: {name: mug,").replace("rim_front,", "rim_frnt,")
    text = text.replace("demos: [", "demos: [demos/missing.demo.yaml, ")
    (folder / "category.yaml").write_text(text)
    _, problems = check_category_folder(folder, reg.generators())
    msg = "\n".join(problems)
    assert "keypoints[1]: generator 'mug' has no keypoint 'rim_frnt'" in msg
    assert "demos[0]: 'demos/missing.demo.yaml' not found" in msg
    (folder / "category.yaml").write_text(text.replace("schema_version: 1", "schema_version: 1\ncolour: red"))
    _, problems = check_category_folder(folder, reg.generators())
    assert "colour: Extra inputs are not permitted (got 'red')" in problems[0]


def test_cli_categories_list_show_check(tmp_path):
    r = run_dexfg(["categories", "list", "--json"])
    assert r.returncode == 0, r.stderr
    rows = {row["name"]: row for row in __import__("json").loads(r.stdout)}
    assert sorted(rows) == CATEGORIES
    for row in rows.values():
        assert {"name", "instances", "test_instances", "keypoints", "demos", "source"} <= set(row)
        assert row["instances"] >= 16 and row["test_instances"] >= 4 and len(row["keypoints"]) >= 5
    png = tmp_path / "key.png"
    r = run_dexfg(["categories", "show", "key", "--instance", "3", "--render", str(png)])
    assert r.returncode == 0 and png.read_bytes()[:4] == b"\x89PNG"
    bad = run_dexfg(["categories", "show", "muggs"])
    assert bad.returncode == 2 and "Did you mean 'mug'?" in bad.stderr and "Traceback" not in bad.stderr
    ok = run_dexfg(["categories", "check", str(BLOCKS)])
    assert ok.returncode == 0, ok.stderr
    missing = run_dexfg(["categories", "check", str(tmp_path)])
    assert missing.returncode == 1 and "no category.yaml" in missing.stderr


def test_pip_installed_example_category_is_discovered(tmp_path):
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation",
                    "--disable-pip-version-check", "--target", str(target), str(EXAMPLE_CATEGORY)],
                   check=True, capture_output=True, cwd=tmp_path)
    env = dict(os.environ, PYTHONPATH=f"{target}{os.pathsep}{ROOT}")
    out = subprocess.run(DEXFG + ["categories", "list", "--json"], env=env, capture_output=True, text=True,
                         check=True)
    rows = {r["name"]: r for r in __import__("json").loads(out.stdout)}
    assert rows["example_blocks"]["source"] == "example_category"
    assert rows["example_blocks"]["instances"] == 3


def test_category_check_reports_bad_shape_training(tmp_path):
    import shutil

    folder = tmp_path / "blocks"
    shutil.copytree(BLOCKS, folder)
    spec = folder / "category.yaml"
    spec.write_text(spec.read_text() + "shape_training: {w_warp: 1.0, warp_prior: sideways}\n")
    r = run_dexfg(["categories", "check", str(folder)])
    assert r.returncode == 1 and "shape_training.warp_prior: 'sideways' is not one of box, identity, registration" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


def _blocks_copy(tmp_path):
    import shutil

    folder = tmp_path / "blocks"
    shutil.copytree(BLOCKS, folder)
    return folder, folder / "category.yaml"


def _line_of(text: str, needle: str, after: int = 0) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if i > after and needle in line)


def _check_fails(folder, spec, text: str) -> str:
    """`categories check` of ``folder`` with ``text`` as its category.yaml: it must fail (exit 1,
    no traceback); returns what it printed on stderr."""
    spec.write_text(text)
    r = run_dexfg(["categories", "check", str(folder)])
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
    return r.stderr


def test_category_check_refuses_each_validation_gap_with_file_line_and_value(tmp_path):
    folder, spec = _blocks_copy(tmp_path)
    text = spec.read_text()
    # a key given twice: both lines
    err = _check_fails(folder, spec, text + "name: other_blocks\n")
    assert f"key 'name' is given twice, on line {_line_of(text, 'name: example_blocks')} and line " \
           f"{len(text.splitlines()) + 1}" in err, err
    # a region of negative size: the field and its value
    bad = text.replace("b: [0.022, 0.017, 0.004]", "b: [0.022, -0.017, 0.004]", 1)
    err = _check_fails(folder, spec, bad)
    assert f"line {_line_of(bad, '- kind: box')} meshes[0].regions.top[0]" in err, err
    assert "half sizes b > 0 (got b = [0.022, -0.017, 0.004])" in err
    # a keypoint off the surface: its line and value
    bad = text.replace("top_center: [0.0, 0.0, 0.03]", "top_center: [0.0, 0.0, 0.05]", 1)
    err = _check_fails(folder, spec, bad)
    assert f"line {_line_of(bad, 'top_center: [0.0, 0.0, 0.05]')} meshes[0].keypoints.top_center" in err, err
    assert "keypoint 'top_center' [0.0, 0.0, 0.05] is 20.0 mm off the surface" in err


def test_shape_weights_of_another_category_or_instance_set_are_refused(tmp_path):
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.objects.category import Category
    from dexfg_framework.shape.model import category_shape_model

    folder, spec = _blocks_copy(tmp_path)
    mug_weights = get_registry(load_entrypoints=False).category("mug").weights_path("shape_model")
    spec.write_text(spec.read_text() + f"weights: {{shape_model: {mug_weights}}}\n")
    r = run_dexfg(["categories", "check", str(folder)])
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert f"{mug_weights}: a shape model trained for category 'mug', not 'example_blocks'" in r.stderr, r.stderr
    # the right category, but trained before its instances changed (the split moved)
    mug = get_registry(load_entrypoints=False).category("mug")
    moved = Category(mug.spec.model_copy(update={"split": type(mug.spec.split)(test=[1, 2, 3, 4])}), mug.folder,
                     mug.generator, mug.source)
    with pytest.raises(DexfgError, match=r"trained on 16 instances of 'mug', but the category's training instances "
                                         r"are 16; not in the category's: mug_001.*not in the model's: mug_016"):
        category_shape_model(moved)
