"""Synthesis and evaluation on a user's own mesh files (``dexfg synth --mesh``): written as a normal
dataset with a copy of the mesh, evaluated unchanged, resumed without duplicates, bad files refused."""
from __future__ import annotations

import json

import numpy as np
import pytest

from support import run_dexfg
from dexfg_framework.objects.mesh import load_mesh_file
from dexfg_framework.registry import get_registry

TINY = ["--hand", "parallel_gripper", "--category", "mug", "--steps", "4", "--seeds", "2", "--no-refine",
        "--threads", "1"]


@pytest.fixture(scope="module")
def mug_file(tmp_path_factory):
    """A held-out mug as a user's file: no keypoints, no regions, not a registered instance."""
    cat = get_registry(load_entrypoints=False).category("mug")
    path = tmp_path_factory.mktemp("meshes") / "my_mug.ply"
    cat.instance(cat.test_indices[-1]).mesh.export(path)
    return path


def _records(folder):
    return [json.loads(x) for x in (folder / "shards" / "shard-00000.jsonl").read_text().splitlines()]


def test_synth_on_a_mesh_file_writes_a_dataset_that_eval_reads(mug_file, tmp_path):
    out = tmp_path / "ds"
    r = run_dexfg(["synth", *TINY, "--mesh", str(mug_file), "--out", str(out)])
    assert r.returncode == 0, r.stderr
    (rec,) = _records(out)
    assert rec["instance"].startswith("my_mug-") and rec["instance_index"] == -1
    obj = rec["object"]
    assert obj["source"] == str(mug_file.resolve()) and len(obj["sha256"]) == 64 and len(obj["shape_code"]) > 0
    # no placement given: found automatically; the file is already in the mug frame, so it stays
    assert obj["placement"] == "auto" and obj["unit"] == "m" and "placed in the mug frame automatically" in r.stderr
    assert obj["shape_scale"] == 1.0  # a mug of the category's size: matched as it is
    copy, _ = load_mesh_file(out / obj["mesh"])  # the dataset holds the mesh it was made on
    assert np.allclose(copy.bounds, load_mesh_file(mug_file)[0].bounds, atol=0.004)
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["instances"] == [rec["instance"]] and manifest["meshes"][0]["sha256"] == obj["sha256"]
    ev = run_dexfg(["eval", str(out), "--json", "--workers", "1", "--no-sim"])
    assert ev.returncode == 0, ev.stderr
    res = json.loads((out / "evaluation.jsonl").read_text().splitlines()[0])
    assert res["instance"] == rec["instance"] and res["recall"] is not None
    # again into the same folder, with a registered instance beside it: the mesh is not done twice
    r = run_dexfg(["synth", *TINY, "--mesh", str(mug_file), "--instances", "0", "--out", str(out)])
    assert r.returncode == 0, r.stderr
    assert sorted(x["instance"] for x in _records(out)) == sorted([rec["instance"], "mug_000"])
    # the same file placed otherwise is another object
    r = run_dexfg(["synth", *TINY, "--mesh", str(mug_file), "--mesh-rpy", "0", "0", "0.5", "--out", str(out)])
    assert r.returncode == 0, r.stderr
    assert len({x["instance"] for x in _records(out)}) == 3


def test_bad_mesh_files_are_refused_before_anything_is_written(mug_file, tmp_path):
    missing = run_dexfg(["synth", *TINY, "--mesh", str(tmp_path / "nope.ply"), "--out", str(tmp_path / "a")])
    assert missing.returncode == 2 and "nope.ply" in missing.stderr and "not found" in missing.stderr
    assert "Traceback" not in missing.stderr and not (tmp_path / "a").exists()
    mm = tmp_path / "mug_mm.ply"
    load_mesh_file(mug_file)[0].apply_scale(1000.0).export(mm)
    # placed as given (scale 1): a mug 170 m across is refused, naming the file and the likely unit
    r = run_dexfg(["synth", *TINY, "--mesh", str(mm), "--mesh-scale", "1", "--out", str(tmp_path / "b")])
    assert r.returncode == 2 and "mug_mm.ply" in r.stderr and "millimetres" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "b").exists()
    # placed automatically: the unit is found
    r = run_dexfg(["synth", *TINY, "--mesh", str(mm), "--out", str(tmp_path / "c")])
    assert r.returncode == 0, r.stderr
    assert "unit mm" in r.stderr and _records(tmp_path / "c")[0]["object"]["unit"] == "mm"


def test_correspond_map_carries_the_keypoints_onto_a_mesh_file(mug_file):
    cat = get_registry(load_entrypoints=False).category("mug")
    truth = cat.instance(cat.test_indices[-1])
    r = run_dexfg(["correspond", "map", "--category", "mug", "--mesh", str(mug_file), "--json", "--threads", "1"])
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout)
    assert res["object"].startswith("my_mug-") and set(res["keypoints"]) == set(truth.keypoints)
    err = [np.linalg.norm(np.array(p) - truth.keypoints[k]) for k, p in res["keypoints"].items()]
    assert np.median(err) < 0.02 * truth.diagonal  # PCK@0.02 for most of them


def _extension(folder, mug_file, name="scan_mug", extends="mug"):
    """An ``extends:`` package: one scanned mug (no keypoints, no regions) added to the mug category."""
    import shutil

    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(mug_file, folder / "scan.ply")
    (folder / "category.yaml").write_text(f"schema_version: 1\nextends: {extends}\nname: my_mugs\n"
                                          f"meshes:\n  - name: {name}\n    file: scan.ply\n")
    return folder


def test_an_extends_package_adds_an_instance_that_synth_and_eval_accept(mug_file, tmp_path):
    import os

    pkg = _extension(tmp_path / "my_mugs", mug_file)
    env = dict(os.environ, DEXFG_CATEGORY_PATH=str(pkg))
    check = run_dexfg(["categories", "check", str(pkg)], env=env)
    assert check.returncode == 0, check.stdout + check.stderr
    show = json.loads(run_dexfg(["categories", "show", "mug", "--json"], env=env).stdout)
    assert show["instances"] == 21 and show["added_instances"][0]["name"] == "scan_mug"
    assert show["test_instances"] == 4  # the category's own held-out instances, not the added one
    out = tmp_path / "ds"
    r = run_dexfg(["synth", *TINY, "--instances", "scan_mug", "--out", str(out)], env=env)
    assert r.returncode == 0, r.stderr
    (rec,) = _records(out)
    assert rec["instance"] == "scan_mug" and rec["instance_index"] == 20
    ev = run_dexfg(["eval", str(out), "--json", "--workers", "1", "--no-sim"], env=env)
    assert ev.returncode == 0, ev.stderr
    # without the package installed the category is as shipped
    assert json.loads(run_dexfg(["categories", "show", "mug", "--json"]).stdout)["instances"] == 20


def test_bad_extends_packages_are_reported_by_file_and_line(mug_file, tmp_path):
    import os

    clash = _extension(tmp_path / "clash", mug_file, name="mug_003")
    r = run_dexfg(["categories", "check", str(clash)])
    assert r.returncode != 0 and "line 5 meshes[0].name: 'mug_003' is already an instance of 'mug'" in r.stdout + r.stderr
    typo = _extension(tmp_path / "typo", mug_file, extends="mugg")
    r = run_dexfg(["categories", "check", str(typo)])
    assert r.returncode != 0 and "line 2 extends: no category 'mugg'" in r.stderr and "Did you mean 'mug'" in r.stderr
    env = dict(os.environ, DEXFG_CATEGORY_PATH=str(typo))
    r = run_dexfg(["categories", "show", "mug", "--json"], env=env)  # the rest still works, the problem is said
    assert r.returncode == 0 and "mugg" in r.stderr and json.loads(r.stdout)["instances"] == 20


def test_an_object_the_contact_finds_nothing_on_is_refused_clearly(mug_file, tmp_path, monkeypatch):
    """A mesh the demonstration's contact does not reach (outside the category's shapes, or badly
    placed) is named, and gets no record, rather than a grasp of empty air."""
    from dataclasses import replace

    from dexfg_framework.synth.pipeline import Synthesizer

    real = Synthesizer.contact_for

    def nothing_in_contact(self, obj):
        maps = real(self, obj)
        return replace(maps, object_in_contact=np.zeros_like(maps.object_in_contact))

    monkeypatch.setattr(Synthesizer, "contact_for", nothing_in_contact)
    out = tmp_path / "ds"
    r = run_dexfg(["synth", *TINY, "--mesh", str(mug_file), "--mesh-scale", "1", "--out", str(out)])
    assert r.returncode != 0 and "Traceback" not in r.stderr
    assert str(mug_file.resolve()) in r.stderr and "finds no counterpart" in r.stderr
    assert not (out / "shards").exists() or not any(p.read_text() for p in (out / "shards").glob("*.jsonl"))
