"""Grasp datasets in other projects' formats: export a DexFG dataset, import theirs.

Every format holds, per grasp, the hand's **root link** pose (the URDF's root, not DexFG's palm
frame: ``T_obj_root = T_obj_palm @ inv(T_root_palm)``) in the object's frame, with the object
being the exported mesh (``meshes/<instance>.obj``, the category frame, metres) multiplied by the
grasp's ``scale``, and the joint angles by URDF joint name or in the hand's joint order. The grasp
taken is a record's final one (refined in MuJoCo when it was).

- ``dexgraspnet`` (DexGraspNet v1): ``<instance>.npy``, an object array of dicts
  ``{"scale", "qpos": {"WRJTx", "WRJTy", "WRJTz": root position, "WRJRx", "WRJRy", "WRJRz": root
  rotation as static-axis x-y-z Euler angles (transforms3d ``sxyz``: R = Rz Ry Rx), <joint>: angle
  for every movable joint}, "dexfg_key"}``.
- ``bodex`` (BODex / DexGraspBench): ``<instance>/<k>.npy``, a dict ``{"obj_path", "obj_pose":
  [0, 0, 0, 1, 0, 0, 0] (xyz, quaternion wxyz), "obj_scale", "pregrasp_qpos", "grasp_qpos",
  "squeeze_qpos", "joint_names", "dexfg_key"}``; each qpos is root xyz, root quaternion **wxyz**
  (MuJoCo's order), then the movable joints in ``joint_names`` order. ``squeeze`` closes every
  joint by the SR protocol's squeeze (10 degrees, 5 mm) towards its upper limit, ``pregrasp``
  opens it by the same amount (BODex's squeeze = 1.5 grasp - 0.5 pregrasp).
- ``dexfg-authors`` (the DexFG paper's release layout): ``<category>/<intent>/<hand>/<instance>.npy``,
  a dict of stacked arrays ``{"obj_scale" (N,), "hand_quat" (N, 4) **xyzw**, "hand_tsl" (N, 3),
  "joint_angles" (N, J), "joint_names", "object", "dexfg_keys"}``; intent is the demonstration's
  name (``use`` for ``use.demo.yaml``).

Their files are pickled numpy objects; import reads them with :func:`read_npy`, which builds
nothing but arrays, numbers, strings, lists and dicts (no code a file names is run).
"""
from __future__ import annotations

import hashlib
import io
import json
import math
import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import trimesh
from scipy.spatial.transform import Rotation

from dexfg_framework import __version__
from dexfg_framework.atomic import atomic_path
from dexfg_framework.contact.author import pose_to_wrist
from dexfg_framework.errors import DexfgError
from dexfg_framework.objects.mesh import load_mesh_file
from dexfg_framework.registry import Registry, get_registry
from dexfg_framework.synth.dataset import GraspDataset, WriterLock, check_output_folder
from dexfg_framework.synth.pipeline import joint_records, object_file, pose_record

FORMATS = ("dexgraspnet", "bodex", "dexfg-authors")
#: the SR protocol's squeeze (evaluate.protocol's defaults): rad for revolute, m for prismatic joints
SQUEEZE_REVOLUTE, SQUEEZE_PRISMATIC = math.radians(10.0), 0.005
_IDENTITY_OBJ_POSE = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]


# ---------------------------------------------------------------------------------- safe .npy
class _ArraysOnly(pickle.Unpickler):
    """Unpickles what ``np.save`` writes for object arrays, and nothing that runs other code."""

    ALLOWED = {("numpy._core.multiarray", "_reconstruct"), ("numpy.core.multiarray", "_reconstruct"),
               ("numpy._core.multiarray", "scalar"), ("numpy.core.multiarray", "scalar"),
               ("numpy", "ndarray"), ("numpy", "dtype"), ("_codecs", "encode")}

    def find_class(self, module: str, name: str):
        if (module, name) in self.ALLOWED:
            return super().find_class(module, name)
        raise pickle.UnpicklingError(f"refers to {module}.{name}, which a grasp file has no need of")


def read_npy(path: Path):
    """The content of a ``.npy`` file (an object array's pickle unpickled by :class:`_ArraysOnly`);
    a 0-d object array comes back as its item. A clear error naming the file otherwise."""
    try:
        with open(path, "rb") as f:
            version = np.lib.format.read_magic(f)
            if version == (1, 0):
                shape, fortran, dtype = np.lib.format.read_array_header_1_0(f)
            else:
                shape, fortran, dtype = np.lib.format.read_array_header_2_0(f)
            if not dtype.hasobject:
                f.seek(0)
                return np.load(f, allow_pickle=False)
            data = _ArraysOnly(io.BytesIO(f.read())).load()
    except FileNotFoundError:
        raise DexfgError(f"{path}: file not found") from None
    except (OSError, ValueError, EOFError, pickle.UnpicklingError, TypeError, AttributeError) as e:
        raise DexfgError(f"{path}: not a readable .npy grasp file ({type(e).__name__}: {e})") from None
    if isinstance(data, np.ndarray) and data.shape == () and data.dtype.hasobject:
        return data.item()
    return data


# ---------------------------------------------------------------------------------- grasps
@dataclass
class Grasp:
    """One grasp in the common form the formats are written from and read into."""

    instance: str
    scale: float  # the object is its mesh times this
    T_obj_root: np.ndarray  # (4, 4) root link pose in the object frame
    q_full: dict[str, float]  # every movable joint by name
    key: str = ""


def root_pose(model, record_grasp: dict) -> np.ndarray:
    """(4, 4) root link pose of a record's grasp (its ``wrist`` is DexFG's palm frame)."""
    W = pose_to_wrist(record_grasp["wrist"]["position"], record_grasp["wrist"]["quaternion_wxyz"])[0].numpy()
    return W @ np.linalg.inv(model.T_root_palm)


def grasp_of(model, record: dict) -> Grasp:
    which = record["refined"] if record.get("refined") else record["optimized"]
    q = model.actuated_from_dict(which["q"], torch.float64)
    _, full = joint_records(model, q)
    return Grasp(record["instance"], float(record.get("scale", model.spec.object_scale)), root_pose(model, which),
                 full, record["key"])


def squeezed(model, q_full: dict[str, float], sign: float) -> list[float]:
    """Joints in ``model.joint_names`` order moved by the SR squeeze towards (``sign`` 1) or away
    from (-1) their upper limits, kept within the limits."""
    out = []
    for n, lo, hi in zip(model.joint_names, model.full_lower, model.full_upper):
        step = SQUEEZE_PRISMATIC if model.description.urdf.joints[n].type == "prismatic" else SQUEEZE_REVOLUTE
        out.append(float(np.clip(q_full[n] + sign * step, lo, hi)))
    return out


def _qpos7(T: np.ndarray, joints: list[float]) -> np.ndarray:
    xyzw = Rotation.from_matrix(T[:3, :3]).as_quat()
    return np.array([*T[:3, 3], xyzw[3], *xyzw[:3], *joints], dtype=np.float64)


def _save_npy(path: Path, obj) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path, ".npy") as tmp:
        np.save(tmp, obj, allow_pickle=True)


# ---------------------------------------------------------------------------------- export
def _instance_mesh(reg: Registry, ds: GraspDataset, record: dict):
    """A record's object mesh in the category frame, unscaled (the dataset's copy for a file object)."""
    spec = record.get("object") or {}
    if spec.get("mesh"):
        return load_mesh_file(ds.folder / spec["mesh"], check_size=False)[0]
    return reg.category(record["category"]).instance(record["instance"]).mesh


def export_dataset(folder: str | Path, fmt: str, out: str | Path, registry: Registry | None = None) -> dict:
    """Write the dataset ``folder`` (opened read-only) in format ``fmt`` into the new folder ``out``
    (files written atomically; the meshes go to ``out/meshes``). Returns counts."""
    if fmt not in FORMATS:
        raise DexfgError(f"--format {fmt!r}: one of {', '.join(FORMATS)}")
    out = Path(out)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise DexfgError(f"--out {out}: exists and is not an empty folder; export into a new one")
    reg = registry or get_registry()
    ds = GraspDataset.open(folder)
    records = list(ds.records())
    if not records:
        raise DexfgError(f"{folder}: no grasp records to export")
    model = reg.hand_model(ds.manifest["hand"])
    by_instance: dict[str, list[tuple[dict, Grasp]]] = {}
    for r in records:
        by_instance.setdefault(r["instance"], []).append((r, grasp_of(model, r)))
    out.mkdir(parents=True, exist_ok=True)
    for name, items in by_instance.items():
        with atomic_path(out / "meshes" / f"{name}.obj", ".obj") as tmp:
            tmp.parent.mkdir(parents=True, exist_ok=True)
            _instance_mesh(reg, ds, items[0][0]).export(tmp)
        WRITERS[fmt](model, ds.manifest, name, [g for _, g in items], out)
    return {"format": fmt, "out": str(out), "grasps": len(records), "objects": len(by_instance)}


def _write_dexgraspnet(model, manifest: dict, name: str, grasps: list[Grasp], out: Path) -> None:
    rows = []
    for g in grasps:
        rx, ry, rz = Rotation.from_matrix(g.T_obj_root[:3, :3]).as_euler("xyz")  # extrinsic x-y-z = sxyz
        qpos = {"WRJTx": float(g.T_obj_root[0, 3]), "WRJTy": float(g.T_obj_root[1, 3]),
                "WRJTz": float(g.T_obj_root[2, 3]), "WRJRx": float(rx), "WRJRy": float(ry), "WRJRz": float(rz),
                **g.q_full}
        rows.append({"scale": g.scale, "qpos": qpos, "dexfg_key": g.key})
    _save_npy(out / f"{name}.npy", np.array(rows, dtype=object))


def _write_bodex(model, manifest: dict, name: str, grasps: list[Grasp], out: Path) -> None:
    for k, g in enumerate(grasps):
        joints = [g.q_full[n] for n in model.joint_names]
        _save_npy(out / name / f"{k}.npy", {
            "obj_path": f"meshes/{name}.obj", "obj_pose": np.array(_IDENTITY_OBJ_POSE), "obj_scale": g.scale,
            "pregrasp_qpos": _qpos7(g.T_obj_root, squeezed(model, g.q_full, -1.0)),
            "grasp_qpos": _qpos7(g.T_obj_root, joints),
            "squeeze_qpos": _qpos7(g.T_obj_root, squeezed(model, g.q_full, 1.0)),
            "joint_names": list(model.joint_names), "dexfg_key": g.key})


def _write_authors(model, manifest: dict, name: str, grasps: list[Grasp], out: Path) -> None:
    intent = Path(str(manifest.get("demo", "use"))).name.split(".")[0]
    _save_npy(out / manifest["category"] / intent / model.name / f"{name}.npy", {
        "obj_scale": np.array([g.scale for g in grasps]),
        "hand_quat": np.array([Rotation.from_matrix(g.T_obj_root[:3, :3]).as_quat() for g in grasps]),  # xyzw
        "hand_tsl": np.array([g.T_obj_root[:3, 3] for g in grasps]),
        "joint_angles": np.array([[g.q_full[n] for n in model.joint_names] for g in grasps]),
        "joint_names": list(model.joint_names), "object": name, "dexfg_keys": [g.key for g in grasps]})


WRITERS = {"dexgraspnet": _write_dexgraspnet, "bodex": _write_bodex, "dexfg-authors": _write_authors}


# ---------------------------------------------------------------------------------- import
@dataclass
class ReadGrasp:
    """A grasp read from a file, with where it came from (for messages and provenance)."""

    grasp: Grasp
    file: Path
    index: int
    mesh: Path | None = None  # the object mesh the file names, when it names one


def _number(v, where: str) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise DexfgError(f"{where} is {v!r}, not a number") from None
    if not math.isfinite(x):
        raise DexfgError(f"{where} is {x}: must be finite")
    return x


def _joints_by_name(model, values: dict, where: str) -> dict[str, float]:
    unknown = [n for n in values if n not in model.joint_names]
    if unknown:
        raise DexfgError(f"{where}: joint {unknown[0]!r} is not a joint of hand {model.name!r} "
                         f"(its joints: {', '.join(model.joint_names[:6])}, ...)")
    missing = [n for n in model.actuated_joint_names if n not in values]
    if missing:
        raise DexfgError(f"{where}: joint {missing[0]!r} of hand {model.name!r} is missing")
    return {n: _number(v, f"{where}.{n}") for n, v in values.items()}


def _joints_in_order(model, values, names, where: str) -> dict[str, float]:
    names = list(model.joint_names) if names is None else [str(n) for n in names]
    values = np.asarray(values, dtype=object).reshape(-1)
    if len(values) != len(names):
        raise DexfgError(f"{where}: {len(values)} joint angles for {len(names)} joints "
                         f"({'the hand' if names == list(model.joint_names) else 'joint_names'})")
    return _joints_by_name(model, dict(zip(names, values)), where)


def _pose(xyz, R: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, xyz
    return T


def _files(src: Path, pattern: str) -> list[Path]:
    files = sorted(p for p in src.glob(pattern) if "meshes" not in p.relative_to(src).parts[:-1])
    if not files:
        raise DexfgError(f"{src}: no {pattern} files here")
    return files


def _read_dexgraspnet(model, src: Path, category: str) -> list[ReadGrasp]:
    out = []
    for f in _files(src, "*.npy"):
        rows = read_npy(f)
        if not isinstance(rows, np.ndarray) or rows.dtype != object or rows.ndim != 1:
            raise DexfgError(f"{f}: expected DexGraspNet's 1-d object array of grasp dicts, got "
                             f"{type(rows).__name__}")
        for k, row in enumerate(rows):
            where = f"{f} grasp {k}"
            if not isinstance(row, dict) or not isinstance(row.get("qpos"), dict):
                raise DexfgError(f"{where}: not a dict with a 'qpos' dict")
            qpos = dict(row["qpos"])
            try:
                t = [_number(qpos.pop(f"WRJT{a}"), f"{where} qpos.WRJT{a}") for a in "xyz"]
                r = [_number(qpos.pop(f"WRJR{a}"), f"{where} qpos.WRJR{a}") for a in "xyz"]
            except KeyError as e:
                raise DexfgError(f"{where}: qpos has no {e.args[0]!r} (the root pose)") from None
            T = _pose(t, Rotation.from_euler("xyz", r).as_matrix())
            scale = _number(row.get("scale", 1.0), f"{where} scale")
            out.append(ReadGrasp(Grasp(f.stem, scale, T, _joints_by_name(model, qpos, f"{where} qpos"),
                                       str(row.get("dexfg_key", ""))), f, k))
    return out


def _from_qpos(v, where: str) -> tuple[np.ndarray, np.ndarray]:
    v = np.asarray(v, dtype=object).reshape(-1)
    if len(v) < 7:
        raise DexfgError(f"{where}: {len(v)} values; a qpos is root xyz, quaternion wxyz, then the joints")
    x = [_number(a, f"{where}[{i}]") for i, a in enumerate(v[:7])]
    w, qx, qy, qz = x[3:7]
    if abs(math.sqrt(w * w + qx * qx + qy * qy + qz * qz) - 1) > 1e-3:
        raise DexfgError(f"{where}[3:7] = {x[3:7]}: not a unit quaternion (wxyz)")
    return _pose(x[:3], Rotation.from_quat([qx, qy, qz, w]).as_matrix()), v[7:]


def _read_bodex(model, src: Path, category: str) -> list[ReadGrasp]:
    out = []
    for f in _files(src, "**/*.npy"):
        d = read_npy(f)
        if not isinstance(d, dict) or "grasp_qpos" not in d:
            raise DexfgError(f"{f}: expected a BODex grasp dict with 'grasp_qpos'")
        pose = d.get("obj_pose", _IDENTITY_OBJ_POSE)
        if not np.allclose(np.asarray(pose, dtype=float).reshape(-1), _IDENTITY_OBJ_POSE, atol=1e-9):
            raise DexfgError(f"{f}: obj_pose {list(np.asarray(pose).reshape(-1))} is not the identity; only grasps "
                             "in the object's own frame are read")
        T, joints = _from_qpos(d["grasp_qpos"], f"{f} grasp_qpos")
        q = _joints_in_order(model, joints, d.get("joint_names"), f"{f} grasp_qpos")
        obj_path = d.get("obj_path")
        name = Path(str(obj_path)).stem if obj_path else f.parent.name
        mesh = (src / str(obj_path)) if obj_path else None
        out.append(ReadGrasp(Grasp(name, _number(d.get("obj_scale", 1.0), f"{f} obj_scale"), T, q,
                                   str(d.get("dexfg_key", ""))), f, 0, mesh))
    return out


def _read_authors(model, src: Path, category: str) -> list[ReadGrasp]:
    out = []
    files = [f for f in _files(src, "**/*.npy") if len(f.relative_to(src).parts) >= 4]
    files = [f for f in files if f.relative_to(src).parts[-4] == category and f.relative_to(src).parts[-2] == model.name]
    if not files:
        raise DexfgError(f"{src}: no {category}/<intent>/{model.name}/*.npy files here")
    for f in files:
        d = read_npy(f)
        need = ("obj_scale", "hand_quat", "hand_tsl", "joint_angles")
        if not isinstance(d, dict) or any(k not in d for k in need):
            raise DexfgError(f"{f}: expected a dict with {', '.join(need)}")
        quat, tsl = np.asarray(d["hand_quat"], dtype=float).reshape(-1, 4), np.asarray(d["hand_tsl"], dtype=float).reshape(-1, 3)
        angles = np.asarray(d["joint_angles"], dtype=float)
        angles = angles.reshape(len(quat), -1)
        scales = np.broadcast_to(np.asarray(d["obj_scale"], dtype=float).reshape(-1), (len(quat),))
        if not (len(tsl) == len(angles) == len(quat)):
            raise DexfgError(f"{f}: hand_quat, hand_tsl and joint_angles give {len(quat)}, {len(tsl)} and "
                             f"{len(angles)} grasps")
        for k in range(len(quat)):
            where = f"{f} grasp {k}"
            if not np.isfinite(quat[k]).all() or abs(np.linalg.norm(quat[k]) - 1) > 1e-3:
                raise DexfgError(f"{where}: hand_quat {quat[k].tolist()} is not a unit quaternion (xyzw)")
            T = _pose(tsl[k], Rotation.from_quat(quat[k]).as_matrix())
            q = _joints_in_order(model, angles[k], d.get("joint_names"), f"{where} joint_angles")
            keys = d.get("dexfg_keys") or []
            out.append(ReadGrasp(Grasp(str(d.get("object", f.stem)), _number(scales[k], f"{where} obj_scale"), T, q,
                                       str(keys[k]) if k < len(keys) else ""), f, k))
    return out


READERS = {"dexgraspnet": _read_dexgraspnet, "bodex": _read_bodex, "dexfg-authors": _read_authors}


def _mesh_of(src: Path, read: ReadGrasp, category) -> tuple[Path | None, trimesh.Trimesh]:
    """(the file, the unscaled mesh) of a grasp's object: the file its grasp names, else
    ``src/meshes/<name>.*``, else the registered instance of that name."""
    candidates = ([read.mesh] if read.mesh is not None else []) + \
                 [src / "meshes" / f"{read.grasp.instance}{ext}" for ext in (".obj", ".ply", ".stl", ".off", ".glb")]
    for c in candidates:
        if c.is_file():
            return c, load_mesh_file(c, check_size=False)[0]
    if read.grasp.instance in category.instance_names:
        return None, category.instance(read.grasp.instance).mesh
    raise DexfgError(f"{read.file}: object {read.grasp.instance!r} is not an instance of {category.name!r} and no "
                     f"mesh for it was found ({', '.join(str(c) for c in candidates[:2])}, ...)")


def import_dataset(src: str | Path, fmt: str, hand: str, category: str, out: str | Path,
                   registry: Registry | None = None) -> GraspDataset:
    """Read the grasps in ``src`` (format ``fmt``, for ``hand`` on ``category``) into the DexFG dataset
    ``out`` (created, or resumed: grasps already there are not added again). Every file is read and
    checked before anything is written. An object that is a registered instance at the hand's object
    scale is recorded as that instance; any other (another scale, or a mesh of the source's) gets a
    copy of its mesh at the grasp's scale in ``out/objects`` and is evaluated on it."""
    if fmt not in READERS:
        raise DexfgError(f"--format {fmt!r}: one of {', '.join(READERS)}")
    src = Path(src)
    if not src.is_dir():
        raise DexfgError(f"{src}: not a folder of {fmt} grasp files")
    config = {"import": fmt, "source": str(src.resolve())}
    config_hash = hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()[:16]
    check_output_folder(out, {"category": category, "config_hash": config_hash})
    reg = registry or get_registry()
    model, cat = reg.hand_model(hand), reg.category(category)
    reads = READERS[fmt](model, src, category)
    hand_scale = float(model.spec.object_scale)
    objects: dict[str, tuple[Path | None, trimesh.Trimesh, float]] = {}
    names = []
    for rg in reads:
        g = rg.grasp
        registered = g.instance in cat.instance_names and abs(g.scale - hand_scale) < 1e-9
        name = g.instance if abs(g.scale - hand_scale) < 1e-9 else f"{g.instance}@{g.scale:.6g}"
        if not registered and name not in objects:
            path, mesh = _mesh_of(src, rg, cat)
            objects[name] = (path, mesh, g.scale)
        names.append(name)
    demos = cat.demo_paths()
    manifest = {"framework_version": __version__, "hand": model.name, "hand_spec_hash": model.description.spec_hash(),
                "category": cat.name, "config_hash": config_hash, "config": config, "seed": 0,
                "instances": sorted(set(names)), "demo": demos[0].name if demos else "", "imported_from": config}
    lock = WriterLock(out).acquire()
    try:
        ds = GraspDataset.create_or_resume(out, manifest, config, lock=lock)
    except BaseException:
        lock.abandon()  # a folder this call created goes again
        raise
    with ds:
        counts: dict[str, int] = {}
        for rg, name in zip(reads, names):
            k = counts[name] = counts.get(name, -1) + 1
            key = f"{name}#{k}"
            if key in ds:
                continue
            if name in objects:
                path, mesh, scale = objects[name]
                target = Path(out) / object_file(name)
                if not target.is_file():  # the copy first: a record never names a mesh that is not there
                    with atomic_path(target, ".ply") as tmp:
                        tmp.parent.mkdir(parents=True, exist_ok=True)
                        mesh.copy().apply_scale(scale / hand_scale).export(tmp)
            ds.append(_record(model, cat, rg, name, k, fmt, hand_scale, objects.get(name)))
    return ds


def _record(model, cat, rg: ReadGrasp, name: str, k: int, fmt: str, hand_scale: float, obj) -> dict:
    q = model.actuated_from_dict(rg.grasp.q_full, torch.float64)
    aq, fq = joint_records(model, q)
    W = torch.as_tensor(rg.grasp.T_obj_root @ model.T_root_palm)[None]
    record = {"key": f"{name}#{k}", "hand": model.name, "hand_spec_hash": model.description.spec_hash(),
              "category": cat.name, "instance": name,
              "instance_index": cat.instance_names.index(name) if name in cat.instance_names else -1,
              "scale": hand_scale, "grasp_index": k, "planner": f"import:{fmt}",
              "imported": {"format": fmt, "file": str(rg.file), "index": rg.index, "scale": rg.grasp.scale,
                           "source_key": rg.grasp.key},
              "optimized": {"q": aq, "q_full": fq, "wrist": pose_record(W)}, "refined": None}
    if obj is not None:
        path = obj[0]
        record["object"] = {"mesh": object_file(name), "source": str(path) if path else f"{cat.name}:{rg.grasp.instance}",
                            "scale_to_copy": obj[2] / hand_scale}
    return record
