"""Dataset converters (``dexfg dataset export / import``, ``synth/formats.py``): each format's frames
and quaternion order against hand-computed cases, a round trip that gives back the same grasps,
the imported dataset evaluated, and bad files refused without running what they name."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from support import run_dexfg
from dexfg_framework.contact.author import pose_to_wrist
from dexfg_framework.registry import get_registry
from dexfg_framework.synth.formats import FORMATS, read_npy

HAND = "allegro"


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("formats") / "ds"
    r = run_dexfg(["synth", "--hand", HAND, "--category", "mug", "--instances", "16", "17", "--grasps", "2",
                   "--steps", "4", "--seeds", "2", "--no-refine", "--threads", "1", "--out", str(out)])
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="module")
def model():
    return get_registry(load_entrypoints=False).hand_model(HAND)


def _records(folder):
    return {r["key"]: r for shard in sorted((folder / "shards").glob("*.jsonl"))
            for r in map(json.loads, shard.read_text().splitlines())}


def _root(model, grasp: dict) -> np.ndarray:
    """The root link's pose by forward kinematics (not by the converters' own algebra)."""
    q = model.actuated_from_dict(grasp["q"], torch.float64)
    W = pose_to_wrist(grasp["wrist"]["position"], grasp["wrist"]["quaternion_wxyz"])
    T = model.forward_kinematics(q, W)[0, model.link_names.index(model.description.urdf.root)]
    return T.numpy()


@pytest.mark.parametrize("fmt", FORMATS)
def test_export_then_import_gives_back_the_same_grasps_and_eval_reads_them(dataset, model, tmp_path, fmt):
    exported = tmp_path / "exported"
    r = run_dexfg(["dataset", "export", str(dataset), "--format", fmt, "--out", str(exported), "--json"])
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["grasps"] == 4
    assert sorted(p.name for p in (exported / "meshes").iterdir()) == ["mug_016.obj", "mug_017.obj"]
    back = tmp_path / "back"
    r = run_dexfg(["dataset", "import", str(exported), "--format", fmt, "--hand", HAND, "--category", "mug",
                   "--out", str(back)])
    assert r.returncode == 0, r.stderr
    before, after = _records(dataset), _records(back)
    assert sorted(before) == sorted(after)  # the same objects (registered instances) and grasp numbers
    for key, rec in before.items():
        new = after[key]
        assert new["instance"] == rec["instance"] and new["instance_index"] == rec["instance_index"]
        for joint, v in rec["optimized"]["q"].items():
            assert new["optimized"]["q"][joint] == pytest.approx(v, abs=2e-6)
        assert np.allclose(_root(model, new["optimized"]), _root(model, rec["optimized"]), atol=1e-5)
    # the same imported grasps once more: resumed, nothing added twice
    r = run_dexfg(["dataset", "import", str(exported), "--format", fmt, "--hand", HAND, "--category", "mug",
                   "--out", str(back)])
    assert r.returncode == 0 and len(_records(back)) == 4
    ev = run_dexfg(["eval", str(back), "--no-sim", "--workers", "1", "--json"])
    assert ev.returncode == 0, ev.stderr
    assert len((back / "evaluation.jsonl").read_text().splitlines()) == 4


def test_each_format_means_the_root_link_pose_in_its_documented_order(dataset, model, tmp_path):
    """Exported numbers against the root link's pose by forward kinematics, read back by hand:
    DexGraspNet's static x-y-z Euler angles, BODex's wxyz quaternion, the authors' xyzw one."""
    rec = _records(dataset)["mug_016#0"]
    T = _root(model, rec["optimized"])
    for fmt in FORMATS:
        assert run_dexfg(["dataset", "export", str(dataset), "--format", fmt, "--out", str(tmp_path / fmt)]).returncode == 0
    g = read_npy(tmp_path / "dexgraspnet" / "mug_016.npy")[0]
    q = g["qpos"]
    rx, ry, rz = q["WRJRx"], q["WRJRy"], q["WRJRz"]

    def R(axis, a):
        c, s = math.cos(a), math.sin(a)
        return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
                "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]

    assert np.allclose(R("z", rz) @ R("y", ry) @ R("x", rx), T[:3, :3], atol=1e-5)  # transforms3d sxyz
    assert np.allclose([q["WRJTx"], q["WRJTy"], q["WRJTz"]], T[:3, 3], atol=1e-6)
    assert g["scale"] == rec["scale"] and set(model.joint_names) <= set(q)
    b = read_npy(tmp_path / "bodex" / "mug_016" / "0.npy")
    w, x, y, z = b["grasp_qpos"][3:7]
    assert np.allclose(Rotation.from_quat([x, y, z, w]).as_matrix(), T[:3, :3], atol=1e-5)
    assert np.allclose(b["grasp_qpos"][:3], T[:3, 3], atol=1e-6) and b["joint_names"] == list(model.joint_names)
    assert np.all(b["squeeze_qpos"][7:] >= b["grasp_qpos"][7:] - 1e-12)
    assert np.all(b["pregrasp_qpos"][7:] <= b["grasp_qpos"][7:] + 1e-12)
    a = read_npy(tmp_path / "dexfg-authors" / "mug" / "use" / HAND / "mug_016.npy")
    i = a["dexfg_keys"].index("mug_016#0")
    assert np.allclose(Rotation.from_quat(a["hand_quat"][i]).as_matrix(), T[:3, :3], atol=1e-5)  # xyzw
    assert np.allclose(a["hand_tsl"][i], T[:3, 3], atol=1e-6)


def test_a_grasp_on_another_scale_or_object_is_evaluated_on_its_own_mesh_copy(dataset, model, tmp_path):
    exported = tmp_path / "bodex"
    assert run_dexfg(["dataset", "export", str(dataset), "--format", "bodex", "--out", str(exported)]).returncode == 0
    f = exported / "mug_016" / "0.npy"
    d = read_npy(f)
    d["obj_scale"] = 1.5 * d["obj_scale"]
    np.save(f, d, allow_pickle=True)
    back = tmp_path / "back"
    r = run_dexfg(["dataset", "import", str(exported), "--format", "bodex", "--hand", HAND, "--category", "mug",
                   "--out", str(back)])
    assert r.returncode == 0, r.stderr
    recs = _records(back)
    scaled = [r for r in recs.values() if r["instance"].startswith("mug_016@")]
    assert len(scaled) == 1 and scaled[0]["instance_index"] == -1
    copy = back / scaled[0]["object"]["mesh"]
    reg = get_registry(load_entrypoints=False)
    original = reg.category("mug").instance("mug_016").mesh
    import trimesh

    assert np.allclose(trimesh.load(copy, force="mesh").extents, 1.5 * original.extents, rtol=1e-4)
    ev = run_dexfg(["eval", str(back), "--no-sim", "--workers", "1"])
    assert ev.returncode == 0, ev.stderr


class _Boom:
    def __reduce__(self):
        return (print, ("this must never run",))


def test_bad_grasp_files_are_refused_without_running_them_and_nothing_is_written(model, tmp_path, capfd):
    src = tmp_path / "src"
    src.mkdir()
    np.save(src / "mug_016.npy", np.array([_Boom()], dtype=object), allow_pickle=True)
    out = tmp_path / "out"
    r = run_dexfg(["dataset", "import", str(src), "--format", "dexgraspnet", "--hand", HAND, "--category", "mug",
                   "--out", str(out)])
    assert r.returncode == 2 and "Traceback" not in r.stderr and "this must never run" not in capfd.readouterr().out
    assert "mug_016.npy: not a readable .npy grasp file" in r.stderr and "builtins.print" in r.stderr
    assert not out.exists()
    q = {n: 0.0 for n in model.joint_names} | {f"WRJT{a}": 0.0 for a in "xyz"} | {f"WRJR{a}": 0.0 for a in "xyz"}
    np.save(src / "mug_016.npy", np.array([{"scale": 1.0, "qpos": q | {"no_such_joint": 0.1}}], dtype=object),
            allow_pickle=True)
    r = run_dexfg(["dataset", "import", str(src), "--format", "dexgraspnet", "--hand", HAND, "--category", "mug",
                   "--out", str(out)])
    assert r.returncode == 2 and "grasp 0 qpos: joint 'no_such_joint' is not a joint of hand 'allegro'" in r.stderr
    del q["WRJRz"]
    np.save(src / "mug_016.npy", np.array([{"scale": 1.0, "qpos": q}], dtype=object), allow_pickle=True)
    r = run_dexfg(["dataset", "import", str(src), "--format", "dexgraspnet", "--hand", HAND, "--category", "mug",
                   "--out", str(out)])
    assert r.returncode == 2 and "qpos has no 'WRJRz' (the root pose)" in r.stderr
    (src / "mug_016.npy").unlink()
    np.save(src / "other_object.npy", np.array([{"scale": 1.0, "qpos": q | {"WRJRz": 0.0}}], dtype=object),
            allow_pickle=True)
    r = run_dexfg(["dataset", "import", str(src), "--format", "dexgraspnet", "--hand", HAND, "--category", "mug",
                   "--out", str(out)])
    assert r.returncode == 2 and "object 'other_object' is not an instance of 'mug' and no mesh" in r.stderr
    assert not out.exists()
