"""Procedural shape generators: parameters -> a watertight mesh with exact keypoints and regions.

A generator is a subclass of :class:`ShapeGenerator`. It declares its parameters
(ranges of real products, metres and radians), builds a solid from them with the
helpers in :mod:`dexfg_framework.objects.shapes`, and returns a
:class:`GeneratedObject`: the mesh in the category's canonical frame, named
keypoints known exactly from the parameters (for PCK) and named functional regions
(volumes, for demonstrations and functionality metrics).

Instance 0 of a category is the *template*: every parameter at its ``template``
value (by default the middle of its range). Other instances draw every parameter
uniformly from its range with ``numpy.random.default_rng(seed + index)``.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
import trimesh

from dexfg_framework.hands.urdf import rpy_to_matrix


@dataclass(frozen=True)
class Param:
    """A uniform range ``[low, high]``; ``template`` defaults to the midpoint."""

    low: float
    high: float
    template: float | None = None

    def mid(self) -> float:
        return (self.low + self.high) / 2 if self.template is None else self.template


@dataclass(frozen=True)
class Volume:
    """A primitive volume in the object frame: ``box`` (center, half, rpy), ``sphere`` (center, radius)
    or ``capsule`` (p0, p1, radius)."""

    kind: str
    a: tuple[float, ...]
    b: tuple[float, ...] = ()
    radius: float = 0.0
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def contains(self, p: np.ndarray) -> np.ndarray:
        """(N, 3) points -> (N,) bool."""
        if self.kind == "sphere":
            return np.linalg.norm(p - np.asarray(self.a), axis=1) <= self.radius
        if self.kind == "capsule":
            p0, p1 = np.asarray(self.a), np.asarray(self.b)
            d = p1 - p0
            t = np.clip(((p - p0) @ d) / max(float(d @ d), 1e-18), 0, 1)
            return np.linalg.norm(p - (p0 + t[:, None] * d), axis=1) <= self.radius
        if self.kind == "box":
            R = rpy_to_matrix(self.rpy)
            local = (p - np.asarray(self.a)) @ R
            return np.all(np.abs(local) <= np.asarray(self.b), axis=1)
        raise ValueError(self.kind)

    def to_dict(self) -> dict:
        d = {"kind": self.kind, "a": list(self.a), "b": list(self.b), "radius": self.radius, "rpy": list(self.rpy)}
        return {k: v for k, v in d.items() if v not in ([], 0.0, [0.0, 0.0, 0.0])}


def box_region(center, half, rpy=(0.0, 0.0, 0.0)) -> Volume:
    r, p, y = map(float, rpy)
    return Volume("box", tuple(map(float, center)), tuple(map(float, half)), rpy=(r, p, y))


def sphere_region(center, radius) -> Volume:
    return Volume("sphere", tuple(map(float, center)), radius=float(radius))


def capsule_region(p0, p1, radius) -> Volume:
    return Volume("capsule", tuple(map(float, p0)), tuple(map(float, p1)), radius=float(radius))


@dataclass(frozen=True)
class Region:
    """A named functional region: the union of a few volumes."""

    name: str
    volumes: tuple[Volume, ...]

    def contains(self, p: np.ndarray) -> np.ndarray:
        out = np.zeros(len(p), dtype=bool)
        for v in self.volumes:
            out |= v.contains(p)
        return out


@dataclass
class GeneratedObject:
    """What a generator returns: the mesh (canonical frame, metres) with exact keypoints and regions."""

    mesh: trimesh.Trimesh
    keypoints: dict[str, np.ndarray]
    regions: dict[str, Region]
    params: dict[str, float] = field(default_factory=dict)


def mirror_y(obj: GeneratedObject) -> GeneratedObject:
    """Mirror an object in the xz plane (y -> -y): mesh (winding kept outward), keypoints and regions."""
    mesh = obj.mesh.copy()
    mesh.vertices[:, 1] *= -1
    mesh.faces = mesh.faces[:, ::-1]

    def flip(v: Volume) -> Volume:
        a = (v.a[0], -v.a[1], v.a[2]) if v.a else v.a
        b = v.b if v.kind == "box" else ((v.b[0], -v.b[1], v.b[2]) if v.b else v.b)
        return Volume(v.kind, a, b, v.radius, (-v.rpy[0], v.rpy[1], -v.rpy[2]))

    return GeneratedObject(mesh, {k: np.asarray(p, float) * (1, -1, 1) for k, p in obj.keypoints.items()},
                           {k: Region(r.name, tuple(flip(v) for v in r.volumes)) for k, r in obj.regions.items()},
                           dict(obj.params))


class ShapeGenerator:
    """Base class of procedural generators.

    Subclasses set ``name``, ``version`` (bump when the shapes change), ``params`` and
    ``keypoint_names`` / ``region_names``, and implement :meth:`build`.
    """

    name: ClassVar[str]
    version: ClassVar[int] = 1
    params: ClassVar[Mapping[str, Param]]
    keypoint_names: ClassVar[tuple[str, ...]]
    region_names: ClassVar[tuple[str, ...]]
    description: ClassVar[str] = ""

    def template_params(self) -> dict[str, float]:
        return {k: p.mid() for k, p in self.params.items()}

    def sample_params(self, rng: np.random.Generator) -> dict[str, float]:
        return {k: float(rng.uniform(p.low, p.high)) for k, p in self.params.items()}

    def instance_params(self, index: int, seed: int) -> dict[str, float]:
        """Parameters of instance ``index``: the template for 0, else a seeded draw."""
        if index == 0:
            return self.template_params()
        return self.sample_params(np.random.default_rng([seed, index]))

    def build(self, p: Mapping[str, float]) -> GeneratedObject:
        raise NotImplementedError

    def generate(self, index: int, seed: int, overrides: Mapping[str, float] | None = None) -> GeneratedObject:
        p = self.instance_params(index, seed)
        p.update(overrides or {})
        obj = self.build(p)
        obj.params = dict(p)
        missing = set(self.keypoint_names) - set(obj.keypoints)
        if missing:
            raise ValueError(f"generator {self.name!r} did not produce keypoints {sorted(missing)}")
        missing = set(self.region_names) - set(obj.regions)
        if missing:
            raise ValueError(f"generator {self.name!r} did not produce regions {sorted(missing)}")
        return obj
