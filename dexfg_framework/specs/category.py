"""File models of an object category folder: ``category.yaml``.

A category's instances come from a procedural generator (name, seed, count) or from
mesh files; either way every instance has named keypoints (for PCK) and named
functional regions. Instance 0 is the template that carries the demonstrations.
"""
from __future__ import annotations

import math
import re
from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from dexfg_framework.specs.hand import NAME_PATTERN, Vec3
from dexfg_framework.specs.load import StrictModel


def _unit(v: Vec3) -> Vec3:
    n = math.sqrt(sum(x * x for x in v))
    if not math.isfinite(n) or n < 1e-9:
        raise ValueError("must be a non-zero direction")
    return (v[0] / n, v[1] / n, v[2] / n)


class CanonicalFrame(StrictModel):
    """How the category's meshes are placed: ``up`` and ``functional`` directions and where the origin is."""

    origin: str = Field(description="in words, e.g. 'centre of the base'")
    up: Vec3 = (0.0, 0.0, 1.0)
    functional: Vec3 = (1.0, 0.0, 0.0)

    _units = field_validator("up", "functional")(_unit)


class GeneratorRef(StrictModel):
    """Instances from a registered procedural generator: instance i from ``seed`` (0 is the template)."""

    name: str
    seed: int = 0
    count: int = Field(20, ge=2, le=10_000)
    extra: int = Field(0, ge=0, le=10_000, description="more generated instances for grasp datasets (names go on "
                       "from count: mug_020, ...): training split, never held out, not in the shape model's "
                       "training set (their codes are inferred)")
    overrides: dict[str, float] = {}


class VolumeSpec(StrictModel):
    """A functional region's volume: ``box`` (centre ``a``, half sizes ``b``, ``rpy``), ``sphere``
    (centre ``a``, ``radius``) or ``capsule`` (from ``a`` to ``b``, ``radius``); metres."""

    kind: Literal["box", "sphere", "capsule"]
    a: Vec3 = Field(description="box/sphere centre or capsule start")
    b: Vec3 = Field((0.0, 0.0, 0.0), description="box half sizes or capsule end")
    radius: float = 0.0
    rpy: Vec3 = (0.0, 0.0, 0.0)

    @model_validator(mode="after")
    def _positive_size(self) -> VolumeSpec:
        problem = volume_size_problem(self.kind, self.b, self.radius)
        if problem:
            raise ValueError(problem)
        return self


def volume_size_problem(kind: str, b, radius: float) -> str | None:
    """Why a region volume has no positive size (box: half sizes ``b``; sphere, capsule:
    ``radius``), or None."""
    if kind == "box" and not min(b) > 0:
        return f"a box region needs half sizes b > 0 (got b = {list(b)})"
    if kind in ("sphere", "capsule") and not radius > 0:
        return f"a {kind} region needs radius > 0 (got radius = {radius})"
    return None


class MeshInstanceSpec(StrictModel):
    """An instance from a mesh file (OBJ, STL, PLY, GLB, OFF), metres, in the canonical frame."""

    name: str = Field(pattern=NAME_PATTERN)
    file: str
    scale: float = Field(1.0, gt=0, description="multiply the file's coordinates by this (0.001 for mm)")
    keypoints: dict[str, Vec3] = {}
    regions: dict[str, list[VolumeSpec]] = {}


class SplitSpec(StrictModel):
    """Which instances are held out for testing (by index); the template (0) never is."""

    test: list[int] = Field(default_factory=list)

    @field_validator("test")
    @classmethod
    def _no_template(cls, v: list[int]) -> list[int]:
        if 0 in v:
            raise ValueError("instance 0 is the template and cannot be a test instance")
        if len(set(v)) != len(v):
            raise ValueError("test instances are listed twice")
        return v


class MassSpec(StrictModel):
    """A real object's mass for the simulated success and displacement protocols."""

    kg: float = Field(gt=0, le=50, description="the mass of a typical real object of the category, kg")
    source: str = Field(min_length=1, description="where the figure comes from (a dataset's table, a product's spec)")


class SynthesisSpec(StrictModel):
    """Loss weights this category's grasps are optimised with by default, over the paper's (a
    category whose demonstration needs something the paper's weights lose, e.g. a tripod gesture),
    and per hand over those (a hand whose kinematics needs what another hand's loses); ``dexfg synth
    --weight`` overrides them and ``--paper-weights`` leaves them out. ``demos``: a hand whose grasps
    are made from another of the category's demonstrations than the first (``dexfg synth --demo``
    overrides it)."""

    weights: dict[str, float] = Field({}, description="loss weight name -> value (LossWeights' names), every hand")
    hands: dict[str, dict[str, float]] = Field(
        {}, description="hand name -> {loss weight name -> value}, over `weights` for that hand only")
    demos: dict[str, str] = Field(
        {}, description="hand name -> the demonstration (one of the category's `demos`) that hand's grasps are "
                        "made from, instead of the first")
    why: str = Field(min_length=1, description="what they fix and how they were chosen (the measurement)")

    @staticmethod
    def _not_finite(weights: dict[str, float]) -> dict[str, float]:
        return {k: v for k, v in weights.items() if not (math.isfinite(v) and v >= 0)}

    @field_validator("weights")
    @classmethod
    def _finite(cls, weights: dict[str, float]) -> dict[str, float]:
        if bad := cls._not_finite(weights):
            raise ValueError(f"weights {bad}: give finite numbers >= 0")
        return weights

    @field_validator("hands")
    @classmethod
    def _hands_finite(cls, hands: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
        for hand, weights in hands.items():
            if not re.fullmatch(NAME_PATTERN, hand):
                raise ValueError(f"hand name {hand!r} does not match {NAME_PATTERN}")
            bad = cls._not_finite(weights)
            if bad or not weights:
                raise ValueError(f"{hand}: weights {bad or weights}: give finite numbers >= 0, at least one")
        return hands

    @field_validator("demos")
    @classmethod
    def _demo_hands(cls, demos: dict[str, str]) -> dict[str, str]:
        for hand in demos:
            if not re.fullmatch(NAME_PATTERN, hand):
                raise ValueError(f"hand name {hand!r} does not match {NAME_PATTERN}")
        return demos

    @model_validator(mode="after")
    def _some(self) -> "SynthesisSpec":
        if not self.weights and not self.hands and not self.demos:
            raise ValueError("give `weights`, `hands`, `demos` or some of them")
        return self


class CategorySpec(StrictModel):
    """``category.yaml``."""

    schema_version: Literal[1]
    name: str = Field(pattern=NAME_PATTERN)
    description: str = ""
    canonical_frame: CanonicalFrame
    symmetry_axis: Vec3 | None = Field(None, description="rotational symmetry axis for augmentation, if any")
    generator: GeneratorRef | None = None
    meshes: list[MeshInstanceSpec] = []
    split: SplitSpec = SplitSpec()
    keypoints: list[str] = Field(min_length=5, description="keypoint names every instance has")
    regions: list[str] = Field(min_length=1, description="functional region names every instance has")
    demos: list[str] = Field([], description="demonstration files relative to the folder")
    weights: dict[str, str | None] = Field({}, description="trained model files by kind, e.g. shape_model")
    shape_training: dict[str, Any] = Field({}, description="TrainConfig settings of this category's shape model "
                                                           "(e.g. w_warp, warp_prior), over the defaults")
    mass: MassSpec | None = Field(None, description="every instance weighs this in the simulated protocols, "
                                                   "whatever its size; without it, solid at the protocol's density")
    synthesis: SynthesisSpec | None = Field(None, description="the category's loss weights over the paper's")
    source: str = ""

    @model_validator(mode="after")
    def _instances(self) -> CategorySpec:
        if self.generator is None and not self.meshes:
            raise ValueError("give a generator or at least one mesh instance")
        n = (self.generator.count if self.generator else 0) + len(self.meshes)
        bad = [i for i in self.split.test if i >= n]
        if bad:
            raise ValueError(f"split.test: instances {bad} do not exist (the category has {n})")
        for i, m in enumerate(self.meshes):
            missing = set(self.keypoints) - set(m.keypoints)
            if missing:
                raise ValueError(f"meshes[{i}] ({m.name}): keypoints {sorted(missing)} are missing")
        for hand, demo in (self.synthesis.demos if self.synthesis else {}).items():
            if demo not in self.demos:
                raise ValueError(f"synthesis.demos.{hand}: {demo!r} is not one of the category's demos {self.demos}")
        return self


class CategoryExtensionSpec(StrictModel):
    """``category.yaml`` of a package that extends an installed category (``extends: mug``): it adds
    mesh instances (and optionally demonstrations) to it, reusing its shape model, template,
    keypoint and region names. Keypoints and regions of the added meshes are optional (a mesh
    without them is left out of PCK only)."""

    schema_version: Literal[1]
    extends: str = Field(pattern=NAME_PATTERN, description="the category these instances join")
    name: str = Field(pattern=NAME_PATTERN, description="this package's name (for messages and provenance)")
    description: str = ""
    meshes: list[MeshInstanceSpec] = Field(min_length=1)
    demos: list[str] = Field([], description="more demonstrations (relative to this folder), after the category's")
    source: str = ""
