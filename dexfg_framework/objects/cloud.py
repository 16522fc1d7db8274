"""Point-cloud files: read a user's cloud with checks, write a scan with its ground truth.

Read: PLY (ASCII or binary, any vertex properties; faces ignored), ``.npy`` ((N, 3) numbers, never
unpickled) and ``.xyz`` / ``.txt`` (three numbers per line). Every problem is a :class:`SpecError`
naming the file and what is wrong: no or too few points, NaN or infinite coordinates, an extent that
looks like millimetres, not a cloud at all.

Write: binary PLY (float32 x y z), with the scan's metadata (frame, camera pose, intrinsics, the
object it shows) as one ``comment dexfg {json}`` header line, so the file stays readable by any PLY
reader and still carries its ground truth.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dexfg_framework.atomic import atomic_path
from dexfg_framework.errors import SpecError

#: Fewer points than this cannot constrain a shape fit.
MIN_POINTS = 50
#: An object cloud wider than this (m) is almost certainly in millimetres (or not one object).
MAX_EXTENT = 1.0
CLOUD_SUFFIXES = (".ply", ".npy", ".xyz", ".txt")
_META_PREFIX = "comment dexfg "


@dataclass
class CloudFile:
    """A point cloud read from ``path``: ``points`` (N, 3) float64 metres, ``meta`` what its writer
    recorded (empty for clouds from elsewhere)."""

    path: Path
    points: np.ndarray
    meta: dict[str, Any] = field(default_factory=dict)


def write_cloud(path: str | Path, points: np.ndarray, meta: dict[str, Any] | None = None) -> Path:
    """Write (N, 3) ``points`` as binary little-endian PLY, ``meta`` (JSON-able) in the header; atomic."""
    pts = np.ascontiguousarray(points, dtype="<f4")
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"write_cloud: points must be (N, 3), got {pts.shape}")
    header = ["ply", "format binary_little_endian 1.0"]
    if meta:
        header.append(_META_PREFIX + json.dumps(meta, separators=(",", ":")))
    header += [f"element vertex {len(pts)}", "property float x", "property float y", "property float z",
               "end_header"]
    with atomic_path(path) as tmp:
        tmp.write_bytes(("\n".join(header) + "\n").encode() + pts.tobytes())
    return Path(path)


def read_cloud(path: str | Path, min_points: int = MIN_POINTS) -> CloudFile:
    """Read and check an object's point cloud (metres). Raises SpecError naming the file."""
    path = Path(path)
    if not path.is_file():
        raise SpecError(f"{path}: point cloud file not found")
    suffix = path.suffix.lower()
    if suffix not in CLOUD_SUFFIXES:
        raise SpecError(f"{path}: unsupported point cloud format {path.suffix!r} (use {', '.join(CLOUD_SUFFIXES)})")
    meta: dict[str, Any] = {}
    if suffix == ".ply":
        points, meta = _read_ply(path)
    elif suffix == ".npy":
        try:
            points = np.load(path, allow_pickle=False)
        except (ValueError, OSError) as e:
            raise SpecError(f"{path}: not a numeric .npy array ({e})") from None
    else:
        try:
            points = np.loadtxt(path, dtype=np.float64, ndmin=2, comments="#")
        except ValueError as e:
            raise SpecError(f"{path}: not three numbers per line ({e})") from None
    return CloudFile(path, check_points(points, str(path), min_points), meta)


def check_points(points: np.ndarray, where: str, min_points: int = MIN_POINTS) -> np.ndarray:
    """(N, 3) finite float64 metres, or a SpecError saying what is wrong with ``points``."""
    pts = np.asarray(points)
    if pts.dtype.kind not in "fiu" or pts.ndim != 2 or pts.shape[1] < 3:
        raise SpecError(f"{where}: expected (N, 3) coordinates, got an array of shape {pts.shape} ({pts.dtype})")
    pts = pts[:, :3].astype(np.float64)
    bad = ~np.isfinite(pts).all(axis=1)
    if bad.any():
        raise SpecError(f"{where}: {int(bad.sum())} of {len(pts)} points have NaN or infinite coordinates "
                        f"(first at index {int(np.flatnonzero(bad)[0])}); remove them first")
    if len(pts) < min_points:
        raise SpecError(f"{where}: {len(pts)} points; at least {min_points} are needed to fit a shape")
    extent = float(np.max(pts.max(axis=0) - pts.min(axis=0)))
    if extent > MAX_EXTENT:
        hint = " (it looks like millimetres: scale it by 0.001)" if 10 < extent < 2000 else ""
        raise SpecError(f"{where}: the cloud is {extent:.4g} units across, more than an object's "
                        f"{MAX_EXTENT} m{hint}; clouds are in metres and hold one object")
    if extent < 1e-3:
        raise SpecError(f"{where}: the cloud is only {extent:.3g} m across; clouds are in metres and hold one object")
    return pts


_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
              "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
              "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def _read_ply(path: Path) -> tuple[np.ndarray, dict[str, Any]]:
    """The vertex x, y, z of a PLY file and its ``comment dexfg`` metadata."""
    data = path.read_bytes()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise SpecError(f"{path}: not a PLY file (no 'ply' ... 'end_header' header)")
    body_start = data.index(b"\n", end) + 1
    try:
        header = data[:end].decode("ascii").splitlines()
    except UnicodeDecodeError:
        raise SpecError(f"{path}: PLY header is not ASCII text") from None
    fmt, meta = None, {}
    elements: list[tuple[str, int, list[tuple[str, str]]]] = []  # (name, count, [(property, dtype)])
    for line_no, line in enumerate(header, 1):
        words = line.split()
        if not words:
            continue
        if words[0] == "format" and len(words) >= 2:
            fmt = words[1]
        elif line.startswith(_META_PREFIX):
            try:
                meta = json.loads(line[len(_META_PREFIX):])
            except json.JSONDecodeError as e:
                raise SpecError(f"{path}: header line {line_no}: damaged dexfg metadata ({e})") from None
        elif words[0] == "element" and len(words) == 3 and words[2].isdigit():
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            if words[1] == "list":
                elements[-1][2].append((words[-1], "list"))
            elif len(words) == 3 and words[1] in _PLY_TYPES:
                elements[-1][2].append((words[2], _PLY_TYPES[words[1]]))
            else:
                raise SpecError(f"{path}: header line {line_no}: unknown property {line!r}")
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise SpecError(f"{path}: unknown PLY format {fmt!r}")
    if not elements or elements[0][0] != "vertex":
        raise SpecError(f"{path}: the first PLY element must be 'vertex' (got {[e[0] for e in elements]})")
    _, count, props = elements[0]
    names = [n for n, _ in props]
    if not {"x", "y", "z"} <= set(names) or any(t == "list" for _, t in props):
        raise SpecError(f"{path}: PLY vertices need x, y and z number properties (got {names})")
    if fmt == "ascii":
        rows = data[body_start:].decode("ascii", errors="replace").split("\n")[:count]
        try:
            table = np.array([[float(v) for v in r.split()[:len(props)]] for r in rows], dtype=np.float64)
        except ValueError as e:
            raise SpecError(f"{path}: damaged ASCII PLY vertex data ({e})") from None
        if table.shape != (count, len(props)):
            raise SpecError(f"{path}: PLY says {count} vertices but holds fewer complete lines")
        cols = [table[:, names.index(a)] for a in "xyz"]
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        dtype = np.dtype([(n, order + t) for n, t in props])
        if len(data) - body_start < dtype.itemsize * count:
            raise SpecError(f"{path}: truncated PLY: {count} vertices need {dtype.itemsize * count} bytes, "
                            f"the file holds {len(data) - body_start}")
        types = dict(props)
        offsets = dict(zip(names, np.cumsum([0] + [np.dtype(t).itemsize for _, t in props])))
        # each coordinate read in place: a strided view of the vertex records at its field's offset
        cols = [np.ndarray((count,), dtype=order + types[a], buffer=data, strides=(dtype.itemsize,),
                           offset=body_start + int(offsets[a])).astype(np.float64) for a in "xyz"]
    return np.stack(cols, axis=1), meta


def camera_pose_of(cloud: CloudFile) -> np.ndarray | None:
    """(4, 4) camera -> object pose recorded in a scan's file, or None."""
    pose = cloud.meta.get("camera_pose")
    if pose is None:
        return None
    T = np.asarray(pose, dtype=np.float64)
    if T.shape != (4, 4) or not np.isfinite(T).all() or not math.isclose(float(T[3, 3]), 1.0):
        raise SpecError(f"{cloud.path}: dexfg metadata camera_pose is not a 4 x 4 pose")
    return T


def camera_frame_points(cloud: CloudFile) -> tuple[np.ndarray, np.ndarray]:
    """(N, 3) the cloud's points in its camera frame (camera at the origin looking along +z) and the
    (4, 4) pose camera frame -> the cloud's own frame (identity for a camera-frame cloud; a
    world-frame cloud needs its ``camera_pose`` metadata)."""
    camera = camera_pose_of(cloud)
    if cloud.meta.get("frame") != "world":
        return cloud.points, np.eye(4)
    if camera is None:
        raise SpecError(f"{cloud.path}: a world-frame cloud needs its camera pose (dexfg metadata camera_pose)")
    return (cloud.points - camera[:3, 3]) @ camera[:3, :3], camera
