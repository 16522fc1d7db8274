"""Automatic category frame (``shape/canonicalise.py``, ``dexfg categories align``): a held-out
instance in a random pose and unit is brought back into the category frame by the shape model.
The full protocol (10 random poses on mug, pen, knife and hammer) is ``benchmarks/bench_canonicalise.py``."""
from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from support import run_dexfg
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.canonicalise import (UNITS, canonicalise, category_size_range, file_unit,
                                                rotation_deg)
from dexfg_framework.shape.correspond import shape_scale
from dexfg_framework.shape.model import ShapeModel


def posed(mesh, k: int, unit: float):
    """``mesh`` turned by random rotation ``k``, moved, and written in a unit of ``unit`` metres;
    returns (mesh, R, the file -> category transform that undoes it)."""
    R = Rotation.random(random_state=k).as_matrix()
    t = np.random.default_rng(k).uniform(-0.2, 0.2, 3)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R / unit, t / unit
    m = mesh.copy()
    m.apply_transform(T)
    return m, R, np.linalg.inv(T)


# one pose per category in CI (mm and m between them, ~30 s each); the other two, and
# benchmarks/bench_canonicalise.py's 10 poses x 4 categories, outside it
@pytest.mark.parametrize("category, k, unit", [
    ("mug", 0, "mm"), ("hammer", 3, "m"),
    pytest.param("mug", 1, "m", marks=pytest.mark.slow), pytest.param("hammer", 2, "mm", marks=pytest.mark.slow)])
def test_a_held_out_instance_in_a_random_pose_and_unit_comes_back(category, k, unit):
    torch.set_num_threads(1)
    cat = get_registry(load_entrypoints=False).category(category)
    model = ShapeModel.load(cat.weights_path("shape_model"))
    obj = cat.instance(cat.test_indices[0])
    scale = UNITS[unit]
    mesh, R, undo = posed(obj.mesh, k, scale)
    found = canonicalise(mesh, model, cat.instance(0).mesh, category_size_range(cat))
    assert found.unit == unit
    assert rotation_deg(found.best.rotation, R.T) < 5.0
    assert found.best.scale == pytest.approx(scale)  # the object's own size: only the unit is found
    back = mesh.vertices @ found.best.matrix()[:3, :3].T + found.best.matrix()[:3, 3]
    assert np.abs(back - obj.mesh.vertices).max() < 0.1 * obj.diagonal  # a handle may slide a little along itself
    assert found.runner_up is None or found.runner_up.residual >= found.best.residual


def test_units_are_found_from_the_category_size_range():
    assert file_unit(0.15, (0.05, 0.5))[:2] == ("m", 1.0)
    assert file_unit(150.0, (0.05, 0.5))[:2] == ("mm", 0.001)
    assert file_unit(15.0, (0.05, 0.5))[:2] == ("cm", 0.01)
    assert file_unit(6.0, (0.05, 0.5))[:2] == ("in", 0.0254)  # 15 cm: nearer the middle than 6 cm
    name, _, in_range = file_unit(1e5, (0.05, 0.5))
    assert name == "mm" and not in_range  # nothing fits: the nearest, and said so
    assert file_unit(0.6, (0.05, 0.5))[2] is False


def test_categories_align_writes_the_placed_mesh_and_a_picture(tmp_path):
    cat = get_registry(load_entrypoints=False).category("mug")
    obj = cat.instance(cat.test_indices[1])
    mesh, _, _ = posed(obj.mesh, 5, UNITS["cm"])
    path = tmp_path / "scan_cm.stl"
    mesh.export(path)
    out, png = tmp_path / "aligned.ply", tmp_path / "aligned.png"
    r = run_dexfg(["categories", "align", str(path), "--category", "mug", "--out", str(out), "--render", str(png),
                   "--json", "--threads", "1"])
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout)
    assert res["unit"] == "cm" and res["placement"]["residual_mm"] < 2.0 and "runner_up" in res
    import trimesh

    placed = trimesh.load(out, force="mesh")
    assert np.allclose(placed.bounds, obj.mesh.bounds, atol=0.05 * obj.diagonal)
    assert png.is_file() and png.stat().st_size > 10_000
    bad = run_dexfg(["categories", "align", str(path), "--category", "mug", "--out", str(tmp_path / "x.txt")])
    assert bad.returncode == 2 and "x.txt" in bad.stderr and not (tmp_path / "x.txt").exists()


@pytest.mark.slow
@pytest.mark.parametrize("category", ["mug", "pen", "knife", "hammer"])
def test_nine_of_ten_random_poses_come_back(category):
    """The issue's protocol (also ``benchmarks/bench_canonicalise.py``, which prints the figures)."""
    torch.set_num_threads(1)
    cat = get_registry(load_entrypoints=False).category(category)
    model = ShapeModel.load(cat.weights_path("shape_model"))
    obj = cat.instance(cat.test_indices[0])
    units = list(UNITS.values())
    good = 0
    for k in range(10):
        mesh, R, _ = posed(obj.mesh, k, units[k % 4])
        found = canonicalise(mesh, model, cat.instance(0).mesh, category_size_range(cat))
        good += rotation_deg(found.best.rotation, R.T) < 5.0 and found.best.scale == pytest.approx(units[k % 4])
    assert good >= 9


def small_hammer():
    """A held-out hammer at 0.55 of its size (about the category origin): smaller than every
    training instance, as a mini hammer is. Returns (category, ObjectMesh as a file object)."""
    from dexfg_framework.objects.mesh import ObjectMesh

    cat = get_registry(load_entrypoints=False).category("hammer")
    obj = cat.instance(cat.test_indices[0])
    return cat, ObjectMesh("small_hammer", obj.mesh.copy().apply_scale(0.55), "hammer", -1)


def test_shape_scale_brings_a_diagonal_to_the_nearer_end_of_the_range():
    assert shape_scale(0.3, (0.2, 0.4)) == 1.0 and shape_scale(0.3, None) == 1.0
    assert shape_scale(0.1, (0.2, 0.4)) == pytest.approx(2.0) and shape_scale(0.8, (0.2, 0.4)) == pytest.approx(0.5)


def test_an_object_smaller_than_the_category_is_placed_along_it_at_its_own_size():
    """Fitted as a whole hammer (scaled into the shape space), not as the head end of a long one;
    placed at its own size, the unit still found."""
    torch.set_num_threads(1)
    cat, small = small_hammer()
    model = ShapeModel.load(cat.weights_path("shape_model"))
    lo, hi = category_size_range(cat)
    assert small.diagonal < lo
    mesh, R, _ = posed(small.mesh, 4, UNITS["mm"])
    found = canonicalise(mesh, model, cat.instance(0).mesh, (lo, hi))
    assert found.unit == "mm" and found.best.scale == pytest.approx(UNITS["mm"])
    assert rotation_deg(found.best.rotation, R.T) < 10.0  # (5.8: a roll about the handle; in range: under 5)
    assert found.shape_scale > 1.3  # taken up into the shape space (the fit, not the size range, says how far)
    back = mesh.vertices @ found.best.matrix()[:3, :3].T + found.best.matrix()[:3, 3]
    assert np.abs(back.min(0) - small.mesh.bounds[0]).max() < 0.1 * small.diagonal  # the handle's end at the origin


def test_contact_carries_onto_an_object_smaller_than_the_category():
    """The demonstration's handle contact lands on the small hammer's handle (through the shape
    space); unscaled it misses the object almost entirely."""
    from dexfg_framework.shape.correspond import Correspondence, diffuse_contact
    from dexfg_framework.synth.pipeline import Synthesizer

    torch.set_num_threads(1)
    cat, small = small_hammer()
    syn = Synthesizer("shadow", "hammer", registry=get_registry(load_entrypoints=False))
    maps = diffuse_contact(syn.maps, syn.demo.object, small, Correspondence.for_category(cat))
    assert maps.object_in_contact.sum() >= 0.5 * syn.maps.object_in_contact.sum()
    x = maps.object_points[maps.object_in_contact][:, 0]
    length = small.mesh.bounds[1, 0] - small.mesh.bounds[0, 0]
    assert np.median(x) < 0.4 * length  # on the handle, near its end, as demonstrated
