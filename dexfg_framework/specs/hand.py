"""File models of a hand description folder: ``hand.yaml`` and ``anchors.yaml``.

These check what a file can check on its own (types, canonical names, ranges).
Checks that need the parsed URDF (links and joints exist, anchors sit on the
right segment) run in :mod:`dexfg_framework.hands.description`.
"""
from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, field_validator, model_validator

from dexfg_framework import canonical
from dexfg_framework.specs.load import StrictModel

Vec3 = tuple[float, float, float]
Segment = Literal[canonical.SEGMENTS]  # type: ignore[valid-type]
CanonicalJoint = Literal[canonical.JOINTS]  # type: ignore[valid-type]
AnchorName = Literal[canonical.ANCHOR_NAMES]  # type: ignore[valid-type]
Finger = canonical.Finger
NAME_PATTERN = r"^[a-z][a-z0-9_]*$"


def _finite(v: Vec3) -> Vec3:
    if not all(math.isfinite(x) for x in v):
        raise ValueError("values must be finite numbers")
    return v


class FrameSpec(StrictModel):
    """A frame rigidly attached to a link: ``T_link_frame`` from xyz (metres) and rpy (radians, URDF order)."""

    link: str
    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)

    _check_xyz = field_validator("xyz", "rpy")(_finite)


class PointSpec(StrictModel):
    """A point fixed in a link frame, metres."""

    link: str
    xyz: Vec3

    _check_xyz = field_validator("xyz")(_finite)


class AnchorSpec(StrictModel):
    """One canonical anchor placed on a link of this hand."""

    name: AnchorName
    link: str
    xyz: Vec3

    _check_xyz = field_validator("xyz")(_finite)


class AnchorFile(StrictModel):
    """``anchors.yaml``: the canonical anchors this hand has, each on one link."""

    schema_version: Literal[1]
    anchors: list[AnchorSpec] = Field(min_length=1)

    @model_validator(mode="after")
    def _unique(self) -> AnchorFile:
        seen: set[str] = set()
        for i, a in enumerate(self.anchors):
            if a.name in seen:
                raise ValueError(f"anchors[{i}].name: anchor {a.name!r} is placed twice")
            seen.add(a.name)
        return self


class JointMapEntry(StrictModel):
    """How a robot joint follows a canonical joint: ``q_robot = scale * q_canonical + offset``."""

    canonical: CanonicalJoint
    scale: float = 1.0
    offset: float = 0.0

    @field_validator("scale")
    @classmethod
    def _nonzero(cls, v: float) -> float:
        if v == 0.0 or not math.isfinite(v):
            raise ValueError("scale must be a finite non-zero number (use the sign to flip direction)")
        return v


class CouplingSpec(StrictModel):
    """A follower joint driven by a leader: ``q_follower = multiplier * q_leader + offset``.

    Use this for couplings the description file does not state as ``<mimic>``
    (URDF mimic tags are read as couplings automatically).
    """

    follower: str
    leader: str
    multiplier: float = 1.0
    offset: float = 0.0


class FingerRules(StrictModel):
    """Finger-drop rules for mapping a demonstration onto this hand.

    ``drop``: canonical fingers this hand does not have; their demo contacts are dropped.
    ``stand_in``: a finger of this hand that plays one of several demo fingers, the one
    the demonstration used more (a gripper's right finger: ``index: [index, middle]``).
    """

    drop: list[Finger] = []
    stand_in: dict[Finger, list[Finger]] = {}

    @model_validator(mode="after")
    def _consistent(self) -> FingerRules:
        for finger, plays in self.stand_in.items():
            if finger in self.drop:
                raise ValueError(f"stand_in.{finger}: finger {finger!r} is also in drop")
            if not plays:
                raise ValueError(f"stand_in.{finger}: list at least one demo finger")
        return self


class KeypointSpec(StrictModel):
    """Fingertip and DIP (thumb: IP) points of one finger, for fingertip retargeting."""

    tip: PointSpec
    dip: PointSpec


class MujocoActuation(StrictModel):
    """How the hand is driven in MuJoCo: position servos on the actuated joints."""

    kp: float = Field(2.0, gt=0, description="position gain, N*m/rad (N/m for prismatic)")
    kv: float = Field(0.05, ge=0, description="velocity gain")
    force_limit: float = Field(2.0, gt=0, description="actuator force limit, N*m (N)")
    joint_damping: float = Field(0.05, ge=0)
    armature: float = Field(0.001, ge=0, description="added to light links so the sim stays stable")
    friction: tuple[float, float, float] = (1.0, 0.005, 0.0001)


class HandSpec(StrictModel):
    """``hand.yaml``: everything DexFG needs to know about one hand."""

    schema_version: Literal[1]
    name: str = Field(pattern=NAME_PATTERN)
    description: str = ""
    side: Literal["right", "left"] = "right"
    urdf: str = Field(description="description file relative to the folder: .urdf or .xacro")
    xacro_args: dict[str, str] = {}
    root: str | None = Field(None, description="the hand's first link: links above it (an arm, a wrist, a world "
                                               "link) and their joints are left out everywhere")
    locked_joints: dict[str, float] = Field({}, description="joints held at a value (radians; metres if "
                                                          "prismatic): fixed, not in DoF/DoA, records or scenes")
    palm_frame: FrameSpec
    segments: dict[str, Segment] = Field(min_length=1, description="link name -> canonical segment")
    anchors: str = "anchors.yaml"
    joint_map: dict[str, JointMapEntry] = {}
    couplings: list[CouplingSpec] = []
    keypoints: dict[Finger, KeypointSpec] = {}
    fingers: FingerRules = FingerRules()
    object_scale: float = Field(1.0, gt=0, description="objects are scaled by this for this hand")
    mujoco: MujocoActuation = MujocoActuation()
    poses: dict[str, dict[str, float]] = Field(
        {}, description="named poses over actuated joints (open, closed, ...); unnamed joints use defaults")
    self_collision_exclude: list[tuple[str, str]] = []
    surface_points: int = Field(2048, ge=64, le=100_000, description="points sampled on the hand surface")
    source: str = ""

    @field_validator("urdf")
    @classmethod
    def _suffix(cls, v: str) -> str:
        if not (v.endswith(".urdf") or v.endswith(".xacro")):
            raise ValueError("description file must end in .urdf or .xacro (MJCF is not supported yet)")
        return v
