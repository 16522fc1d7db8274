"""File model of a demonstration: a human grasp on one object, in the object's frame."""
from __future__ import annotations

import math

from pydantic import Field, field_validator, model_validator

from dexfg_framework.specs.hand import CanonicalJoint, Vec3
from dexfg_framework.specs.load import StrictModel

Quat = tuple[float, float, float, float]


class WristPose(StrictModel):
    """Pose of the demonstrator hand's palm frame in the object frame: metres and a ``wxyz`` quaternion."""

    position: Vec3
    quaternion_wxyz: Quat

    @field_validator("position", "quaternion_wxyz")
    @classmethod
    def _finite(cls, v):
        if not all(math.isfinite(x) for x in v):
            raise ValueError("values must be finite numbers")
        return v

    @field_validator("quaternion_wxyz")
    @classmethod
    def _unit(cls, v: Quat) -> Quat:
        n = math.sqrt(sum(x * x for x in v))
        if n < 1e-6:
            raise ValueError("quaternion must not be zero")
        return (v[0] / n, v[1] / n, v[2] / n, v[3] / n)


class DemoSpec(StrictModel):
    """A demonstration file (``*.demo.yaml``).

    The object is a category instance (``category`` + ``instance``) or a mesh file (``mesh``,
    with ``category`` naming what it is). The hand is either a registered demonstrator hand
    (``hand``, canonical ``joints``, ``wrist``) or a captured hand mesh (``hand_mesh``: an
    ``.npz`` with ``vertices`` (V, 3) in the object frame, ``faces`` (F, 3), ``vertex_segment``
    (V,) canonical segment indices, and ``anchors`` (41, 3) in canonical order, NaN rows for
    anchors it lacks), as a MANO capture from a real dataset would come in.
    """

    schema_version: int = Field(1, ge=1, le=1)
    category: str
    instance: int | str = 0
    mesh: str | None = None
    mesh_scale: float = Field(1.0, gt=0)
    hand: str = "human"
    joints: dict[CanonicalJoint, float] = {}
    wrist: WristPose | None = None
    hand_mesh: str | None = None
    intent: str = "use"
    description: str = ""
    targets: dict[str, str] = Field({}, description="segment or anchor -> region it touches (authoring record)")
    authoring: dict[str, float | int | str] = {}

    @field_validator("joints")
    @classmethod
    def _finite_joints(cls, v):
        bad = {k: x for k, x in v.items() if not math.isfinite(x)}
        if bad:
            raise ValueError(f"joint angles must be finite numbers (got {bad})")
        return v

    @model_validator(mode="after")
    def _one_hand(self) -> DemoSpec:
        if self.hand_mesh is None and self.wrist is None:
            raise ValueError("give the hand's wrist pose (with hand and joints) or a hand_mesh file")
        return self
