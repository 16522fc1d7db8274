"""The paper's simulation protocol in MuJoCo: success rate (SR) and object displacement (OD).

SR, the paper's stricter criterion: the object stands free on a table under gravity, the grasp is
reset around it, every flexion joint is driven a further +10 degrees towards the palm, the hand
lifts the object 10 cm and then shakes it, along and about each axis in turn. The grasp succeeds
only if the object stays held throughout: after the squeeze its position in the palm frame never
drifts more than ``max_drift`` and its orientation more than ``max_tilt``, and it ends up lifted.
The table supports only the object (no arm, no motion planning, as the paper's free-floating hand).

OD (Jiang et al. 2021): the hand fixed at the grasp, the object free under gravity (no table), the
displacement of the object's centre of mass after ``od_seconds``.

Every number is a field of :class:`SimProtocol` and recorded in each report.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from dexfg_framework.geometry.transforms import rotation_angle
from dexfg_framework.sim.refine import closing_direction, joint_steps, palm_pose, reset_hand, set_palm
from dexfg_framework.sim.scene import build_scene

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh


@dataclass(frozen=True)
class SimProtocol:
    friction: float = 1.0  # sliding friction, hand, object and table (MuJoCo's default, the hand specs' value)
    object_density: float = 1000.0  # kg/m^3 (plastic-like); mass = density x the mesh's volume, unless:
    object_mass_kg: float | None = None  # the object's mass (its category's real mass, see EvalConfig.masses)
    timestep: float = 0.002  # s
    settle_s: float = 0.1  # grasp reset, servos at the grasp
    squeeze_deg: float = 10.0  # extra flexion towards the palm
    squeeze_prismatic: float = 0.005  # m, the same for prismatic (gripper) joints
    squeeze_s: float = 0.3
    lift_height: float = 0.10  # m
    lift_s: float = 0.5
    hold_s: float = 0.25
    shake_amplitude: float = 0.02  # m, along each axis
    shake_angle_deg: float = 15.0  # about each axis
    shake_hz: float = 2.0
    shake_cycles: int = 1
    max_drift: float = 0.04  # m, object in the palm frame, from the end of the squeeze (beyond: slipping out)
    max_tilt_deg: float = 45.0
    min_lift: float = 0.05  # m above its start at the end
    od_seconds: float = 1.0

    def as_dict(self) -> dict:
        return asdict(self)


def squeeze_targets(model: HandModel, q: np.ndarray, cfg: SimProtocol) -> np.ndarray:
    """(Ja,) joints each flexion joint driven further towards the palm (towards ``closed``), clamped."""
    step = joint_steps(model, math.radians(cfg.squeeze_deg), cfg.squeeze_prismatic)
    return np.clip(q + closing_direction(model) * step, model.lower, model.upper)


def _object_pose(d, idx) -> tuple[np.ndarray, np.ndarray]:
    return d.xpos[idx.object_body].copy(), d.xmat[idx.object_body].reshape(3, 3).copy()


def _reset(m, idx, model, q: torch.Tensor, wrist: torch.Tensor, q_command: torch.Tensor | None):
    """MjData with the hand placed at (1, Ja) ``q`` and palm pose (1, 4, 4) ``wrist``, its weld target
    there and its servos at ``q_command`` (default ``q``). Returns (data, command, palm) as numpy."""
    import mujoco  # lazy: MuJoCo, only when simulating

    qa = q.detach().double()[0].numpy()
    qc = qa if q_command is None else q_command.detach().double()[0].numpy()
    W = wrist.detach().double()[0].numpy()
    d = mujoco.MjData(m)
    reset_hand(m, d, idx, model, qa, W, qc)
    return d, qc, W


def _rot(axis: int, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R = np.eye(3)
    R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
    return R


def simulate_success(model: HandModel, obj: ObjectMesh, q: torch.Tensor, wrist: torch.Tensor,
                     cfg: SimProtocol = SimProtocol(),
                     q_command: torch.Tensor | None = None, watch: Watch | None = None) -> dict:
    """Run the SR protocol on grasp (1, Ja) ``q`` at palm pose (1, 4, 4) ``wrist`` (object frame).

    ``q_command``: the servo targets that hold the grasp (a refined grasp's optimised joints, which the
    fingers were driven towards and stopped short of on the object); default ``q``. The squeeze adds
    +10 degrees to it.

    Returns ``success`` (bool), ``failed_phase`` (None, "squeeze", "lift", "shake_tx", ...),
    ``max_drift_cm``, ``max_tilt_deg`` and ``lifted_cm``.

    ``watch(moment, m, d)``, when given, sees the scene (MuJoCo model and data) at each moment:
    "start", "settled", the end of "squeeze" and of every carry phase, "lost in PHASE" where the hold
    fails, and "after" (half a second later, the palm still) -- for pictures of a run; it must not
    change ``d``.
    """
    table_z = float(obj.mesh.bounds[0, 2]) - 1e-4
    m, idx = build(model, obj, cfg, table_z)
    d, qc, W = _reset(m, idx, model, q, wrist, q_command)
    run = _ProtocolRun(m, d, idx, model, cfg, watch)
    z0 = _object_pose(d, idx)[0][2]
    run.look("start")
    run.settle_and_squeeze(qc)
    if not run.held():
        return run.lost("squeeze")
    run.look("squeeze")
    for phase, seconds, pose_at in _carry_phases(W, cfg):
        if not run.move(phase, seconds, pose_at):
            return run.lost(phase)
        run.look(phase)
    run.out["lifted_cm"] = 100 * float(_object_pose(d, idx)[0][2] - z0)
    if run.out["lifted_cm"] < 100 * cfg.min_lift:
        return run.lost("lift")
    run.out["success"] = True
    return run.out


#: ``watch(moment, mujoco_model, mujoco_data)`` of :func:`simulate_success`
Watch = Callable[[str, Any, Any], None]


class _ProtocolRun:
    """One SR run in progress: the scene, the object's pose in the palm frame after the squeeze (the
    reference that ``held`` compares with) and the report being filled."""

    def __init__(self, m, d, idx, model: HandModel, cfg: SimProtocol, watch: Watch | None = None):
        self.m, self.d, self.idx, self.model, self.cfg, self.watch = m, d, idx, model, cfg, watch
        self.out: dict[str, Any] = {"success": False, "failed_phase": None, "max_drift_cm": 0.0,
                                    "max_tilt_deg": 0.0, "lifted_cm": 0.0}
        self.ref_p, self.ref_R = np.zeros(3), np.eye(3)

    def steps(self, seconds: float) -> int:
        return max(int(round(seconds / self.cfg.timestep)), 1)

    def look(self, moment: str) -> None:
        if self.watch is not None:
            self.watch(moment, self.m, self.d)

    def lost(self, phase: str) -> dict:
        """The report of a run that lost the object in ``phase`` (watched then, and half a second on)."""
        import mujoco  # lazy: MuJoCo, only when simulating

        self.out["failed_phase"] = phase
        if self.watch is not None:
            self.look(f"lost in {phase}")
            for _ in range(self.steps(0.5)):
                mujoco.mj_step(self.m, self.d)
            self.look("after")
        return self.out

    def settle_and_squeeze(self, qc: np.ndarray) -> None:
        """Let the reset grasp settle with servos at ``qc``, ramp them to the squeeze targets, then record
        the object's pose in the palm frame as the reference."""
        import mujoco  # lazy: MuJoCo, only when simulating

        m, d = self.m, self.d
        for _ in range(self.steps(self.cfg.settle_s)):
            mujoco.mj_step(m, d)
        self.look("settled")
        q_sq = squeeze_targets(self.model, qc, self.cfg)
        n = self.steps(self.cfg.squeeze_s)
        for k in range(n):
            d.ctrl[:] = qc + (q_sq - qc) * min(1.0, 2.0 * (k + 1) / n)  # ramp in the first half, then hold
            mujoco.mj_step(m, d)
        P = palm_pose(m, d, self.idx, self.model)
        p_obj, R_obj = _object_pose(d, self.idx)
        self.ref_p = P[:3, :3].T @ (p_obj - P[:3, 3])
        self.ref_R = P[:3, :3].T @ R_obj

    def held(self) -> bool:
        """Whether the object is still within ``max_drift`` / ``max_tilt`` of its reference pose in the
        palm frame; updates the report's maxima."""
        P = palm_pose(self.m, self.d, self.idx, self.model)
        p, R = _object_pose(self.d, self.idx)
        drift = float(np.linalg.norm(P[:3, :3].T @ (p - P[:3, 3]) - self.ref_p))
        Rr = self.ref_R.T @ (P[:3, :3].T @ R)
        tilt = math.degrees(float(rotation_angle(torch.eye(3, dtype=torch.float64), torch.as_tensor(Rr), eps=0.0)))
        self.out["max_drift_cm"] = max(self.out["max_drift_cm"], 100 * drift)
        self.out["max_tilt_deg"] = max(self.out["max_tilt_deg"], tilt)
        return drift <= self.cfg.max_drift and tilt <= self.cfg.max_tilt_deg

    def move(self, phase: str, seconds: float, pose_at: Callable[[float], np.ndarray]) -> bool:
        """Drive the palm along ``pose_at(a)``, a in (0, 1], checking the hold every 10 steps; False as soon
        as the object is lost."""
        import mujoco  # lazy: MuJoCo, only when simulating

        n = self.steps(seconds)
        for k in range(n):
            set_palm(self.m, self.d, self.idx, self.model, pose_at((k + 1) / n))
            mujoco.mj_step(self.m, self.d)
            if k % 10 == 9 and not self.held():
                return False
        return True


#: The SR protocol's phases in the order they run: the names ``failed_phase`` takes.
PHASES = ("squeeze", "lift", "hold", *(f"shake_t{a}" for a in "xyz"), *(f"shake_r{a}" for a in "xyz"))


def _carry_phases(W: np.ndarray, cfg: SimProtocol) -> list[tuple[str, float, Callable[[float], np.ndarray]]]:
    """The protocol after the squeeze, as (phase, seconds, palm pose (4, 4) at progress a): lift, hold,
    shake along x, y, z, then about x, y, z (about the lifted palm's origin)."""
    W_lift = W.copy()
    W_lift[2, 3] += cfg.lift_height

    def lift(a: float) -> np.ndarray:
        Wk = W.copy()
        Wk[2, 3] += cfg.lift_height * (0.5 - 0.5 * math.cos(math.pi * a))
        return Wk

    def shake_t(axis: int) -> Callable[[float], np.ndarray]:
        def pose_at(a: float) -> np.ndarray:
            Wk = W_lift.copy()
            Wk[axis, 3] += cfg.shake_amplitude * math.sin(2 * math.pi * cfg.shake_cycles * a)
            return Wk
        return pose_at

    def shake_r(axis: int) -> Callable[[float], np.ndarray]:
        def pose_at(a: float) -> np.ndarray:
            R = _rot(axis, math.radians(cfg.shake_angle_deg) * math.sin(2 * math.pi * cfg.shake_cycles * a))
            Wk = W_lift.copy()
            Wk[:3, :3] = R @ W_lift[:3, :3]
            return Wk  # the translation stays the lifted palm's origin
        return pose_at

    period = cfg.shake_cycles / cfg.shake_hz
    return ([("lift", cfg.lift_s, lift), ("hold", cfg.hold_s, lambda a: W_lift)]
            + [(f"shake_t{name}", period, shake_t(axis)) for axis, name in enumerate("xyz")]
            + [(f"shake_r{name}", period, shake_r(axis)) for axis, name in enumerate("xyz")])


def object_displacement(model: HandModel, obj: ObjectMesh, q: torch.Tensor, wrist: torch.Tensor,
                        cfg: SimProtocol = SimProtocol(),
                        q_command: torch.Tensor | None = None) -> float:
    """Displacement (cm) of the object's centre of mass after ``od_seconds`` under gravity, the hand
    fixed at the grasp (servos holding ``q_command``, default ``q``)."""
    import mujoco  # lazy: MuJoCo, only when simulating

    m, idx = build(model, obj, cfg, None)
    d, *_ = _reset(m, idx, model, q, wrist, q_command)
    c0 = d.xipos[idx.object_body].copy()
    for _ in range(max(int(round(cfg.od_seconds / cfg.timestep)), 1)):
        mujoco.mj_step(m, d)
    return 100.0 * float(np.linalg.norm(d.xipos[idx.object_body] - c0))


def object_mass(obj: ObjectMesh, cfg: SimProtocol) -> float:
    """The object's mass in the protocols, kg: ``object_mass_kg``, else solid at ``object_density``."""
    return cfg.object_mass_kg if cfg.object_mass_kg is not None else cfg.object_density * abs(float(obj.mesh.volume))


def build(model: HandModel, obj: ObjectMesh, cfg: SimProtocol, table_z: float | None):
    mass = object_mass(obj, cfg)
    return build_scene(model, obj, object_free=True, gravity=True, timestep=cfg.timestep, friction=cfg.friction,
                       object_mass=mass, table_z=table_z)
