"""MuJoCo refinement of an optimised grasp (the paper's step 6): the grasp resolved in simulation.

The object is static and the servos hold the optimised joints. Two ways in (``RefineConfig.mode``):

* ``reset`` (default): the hand is placed at the optimised grasp and the simulator's contact
  resolution pushes every link out of the object and out of the other links, against the servos,
  by the least motion; the grasp keeps its topology (fingers through a handle stay through it).
* ``approach``: the hand starts backed off along the palm normal with its fingers opened part way,
  moves in to the optimised palm pose and closes to the optimised joints (the servos cannot push
  through the object). Closer to a real execution, but fingers that must thread through an opening
  get stopped on its rim.

``penetration_tolerance`` > 0 (metres; 0 by default) resolves only what lies deeper than it: the
object's collision pieces get a negative contact margin, so a link within the tolerance of the
object's inside is left where the optimisation put it and only deeper penetrations (the pokes) are
pushed out; the closing step stops a finger at its first touch, as without a tolerance. The paper's
own refined grasps keep 0.94 cm of penetration on average (its Table VI); this keeps a chosen,
smaller amount, and the contact the optimisation made along with it. Hand-hand contacts keep their margins (self-penetration
is resolved as before), and ``penetration_before`` / ``penetration_after`` are read with the scene's
own margins either way.

Then (``close_deg`` > 0: 30 by default; 0, ``dexfg synth --close-deg 0``, is the paper's
refinement) the fingers are closed onto the object: each flexion servo's command moves towards the
``closed`` pose, up to ``close_deg`` degrees (``close_prismatic`` metres for a prismatic joint), and
stops as soon as a link it moves touches the object, so a finger left just short of its contact
region reaches it. With ``reopen_untouched`` a servo that never stopped (its links touched nothing
through the whole closing motion, or it reached its joint limit first) goes back to its command: that
finger was not short of a contact, and closing it into free space only moves it off the optimised
grasp (the pen's thumb tip, curled 30 degrees past the pen).

The joints and palm pose it settles at are the refined grasp; the servo command that holds it is the
optimised joints, or, after the closing step, the commands where each servo stopped (both kept in the
record).
"""
from __future__ import annotations

import time
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework.errors import DexfgError
from dexfg_framework.sim.scene import build_scene

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh


@dataclass(frozen=True)
class RefineConfig:
    mode: str = "reset"  # "reset" or "approach" (see the module docstring)
    backoff: float = 0.03  # m along -palm normal at the start
    open_fraction: float = 0.5  # start joints: this far from the target towards the open pose
    approach_steps: int = 250
    close_steps: int = 250
    settle_steps: int = 150
    timestep: float = 0.002
    close_deg: float = 30.0  # the closing step's largest motion per flexion joint, degrees (0: no closing)
    close_prismatic: float = 0.01  # m, for prismatic joints
    close_contact_steps: int = 300
    penetration_tolerance: float = 0.0  # m: hand-object penetration up to this is left (0: all pushed out)
    reopen_untouched: bool = False  # closing servos whose links touched nothing go back to their command


@dataclass
class RefineResult:
    q: torch.Tensor  # (1, Ja) refined actuated joints
    wrist: torch.Tensor  # (1, 4, 4) refined palm pose in the object frame
    penetration_before: float  # m, deepest hand-object contact penetration at the optimised grasp
    penetration_after: float
    contacts: int  # hand-object contacts at the end
    seconds: float
    command: torch.Tensor | None = None  # (1, Ja) the servo command after the closing step (None: no closing)


def _object_contacts(d, idx):
    """The hand-object contacts of ``d``, as (contact, the hand's geom id)."""
    obj = set(idx.object_geoms.tolist())
    for i in range(d.ncon):
        c = d.contact[i]
        if (c.geom1 in obj) != (c.geom2 in obj):
            yield c, (c.geom2 if c.geom1 in obj else c.geom1)


def _penetration(m, d, idx) -> tuple[float, int]:
    """Deepest hand-object penetration (m) and the number of hand-object contacts."""
    deepest, n = 0.0, 0
    for c, _ in _object_contacts(d, idx):
        n += 1
        deepest = max(deepest, -float(c.dist))
    return deepest, n


def joint_steps(model: HandModel, angle: float, distance: float) -> np.ndarray:
    """(Ja,) ``angle`` (radians) for each revolute actuated joint, ``distance`` (m) for a prismatic one."""
    return np.array([distance if model.description.urdf.joints[n].type == "prismatic" else angle
                     for n in model.actuated_joint_names])


def _root_pose(model, W_palm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position and wxyz quaternion of the hand's root body for palm pose (4, 4) ``W_palm``."""
    import mujoco  # lazy: MuJoCo, only when simulating

    T_root = W_palm @ np.linalg.inv(model.T_root_palm)
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(T_root[:3, :3]).reshape(-1))
    return T_root[:3, 3], q


def set_palm(m, d, idx, model, W_palm: np.ndarray) -> None:
    """Move the mocap body (the hand's weld target) to palm pose ``W_palm``."""
    d.mocap_pos[idx.mocap_id], d.mocap_quat[idx.mocap_id] = _root_pose(model, W_palm)


def _place_hand(m, d, idx, model, q: np.ndarray, W_palm: np.ndarray) -> None:
    """Put the hand kinematically at actuated joints (Ja,) ``q`` and palm pose ``W_palm``."""
    import mujoco  # lazy: MuJoCo, only when simulating

    d.qpos[idx.hand_joint_qpos] = model.full_joint_angles(torch.as_tensor(q)[None])[0].numpy()
    root_q = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "h_free")]
    d.qpos[root_q:root_q + 3], d.qpos[root_q + 3:root_q + 7] = _root_pose(model, W_palm)


def reset_hand(m, d, idx, model: HandModel, q: np.ndarray, W_palm: np.ndarray, ctrl: np.ndarray) -> None:
    """Reset ``d`` with the hand at actuated joints (Ja,) ``q`` and palm pose (4, 4) ``W_palm``, its weld
    target there and its servos commanded to ``ctrl``; kinematics computed."""
    import mujoco  # lazy: MuJoCo, only when simulating

    mujoco.mj_resetData(m, d)
    _place_hand(m, d, idx, model, q, W_palm)
    set_palm(m, d, idx, model, W_palm)
    d.ctrl[:] = ctrl
    mujoco.mj_forward(m, d)


def closing_direction(model: HandModel) -> np.ndarray:
    """(Ja,) +1 / -1 the way each flexion joint closes (towards the ``closed`` pose), 0 for joints that
    do not close (spread, rotation: joints mapped to a canonical joint that is not ``*_flex``)."""
    q_open = model.named_pose("open", torch.float64)[0].numpy()
    q_closed = model.named_pose("closed", torch.float64)[0].numpy()
    out = np.zeros(len(model.actuated_joint_names))
    for k, name in enumerate(model.actuated_joint_names):
        entry = model.spec.joint_map.get(name)
        if entry is None or entry.canonical.endswith("_flex"):
            out[k] = np.sign(q_closed[k] - q_open[k])
    return out


def _subtree_bodies(m, body: int) -> set[int]:
    """Ids of ``body`` and every body below it in the MjModel ``m``."""
    out = set()
    for b in range(m.nbody):
        p = b
        while p > 0:
            if p == body:
                out.add(b)
                break
            p = int(m.body_parentid[p])
    return out


@contextmanager
def _margins_in_force(m, d, margins: np.ndarray | None):
    """Within it, ``d``'s contacts are those of contact margins ``margins`` (ngeom,) (a tolerant
    refinement's scene has lowered the object's); None or the margins in force: nothing changes.
    After it the margins in force are back, and ``d.contact`` stays as read until the next
    ``mj_step`` / ``mj_forward`` recomputes it (every caller steps or stops next, so a second
    collision pass here would be thrown away)."""
    import mujoco  # lazy: MuJoCo, only when simulating

    if margins is None or np.array_equal(m.geom_margin, margins):
        yield
        return
    kept = m.geom_margin.copy()
    m.geom_margin[:] = margins
    mujoco.mj_collision(m, d)
    try:
        yield
    finally:
        m.geom_margin[:] = kept


def _touching_bodies(m, d, idx, margins: np.ndarray | None) -> set[int]:
    """Ids of the hand bodies in contact with the object, read with contact margins ``margins``."""
    with _margins_in_force(m, d, margins):
        return {int(m.geom_bodyid[g]) for _, g in _object_contacts(d, idx)}


def close_to_contact(m, d, idx, model: HandModel, command: np.ndarray, cfg: RefineConfig,
                     margins: np.ndarray | None = None) -> np.ndarray:
    """The closing step: each flexion servo's (Ja,) ``command`` moved towards ``closed`` by up to
    ``cfg.close_deg`` (``close_prismatic``) over ``close_contact_steps`` steps, each stopped once a link
    it moves touches the object (read with contact margins ``margins``, default those in force);
    returns the commands where they stopped (with ``cfg.reopen_untouched``, those never stopped back
    at ``command``)."""
    import mujoco  # lazy: MuJoCo, only when simulating

    step = joint_steps(model, np.radians(cfg.close_deg), cfg.close_prismatic) / cfg.close_contact_steps
    direction = closing_direction(model)
    moved = [_subtree_bodies(m, int(m.jnt_bodyid[m.actuator_trnid[a, 0]])) for a in range(m.nu)]
    stopped = direction == 0
    target = command.astype(np.float64).copy()
    for _ in range(cfg.close_contact_steps):
        touching = _touching_bodies(m, d, idx, margins)
        stopped |= np.array([bool(touching & moved[a]) for a in range(m.nu)])
        target = np.where(stopped, target, np.clip(target + direction * step, model.lower, model.upper))
        d.ctrl[:] = target
        mujoco.mj_step(m, d)
    if cfg.reopen_untouched:  # the settling steps after it carry the fingers back
        target = np.where(stopped, target, command)
        d.ctrl[:] = target
    return target


def palm_pose(m, d, idx, model) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = d.xmat[idx.root_body].reshape(3, 3)
    T[:3, 3] = d.xpos[idx.root_body]
    return T @ model.T_root_palm


def refine_grasp(model: HandModel, obj: ObjectMesh, q: torch.Tensor, wrist: torch.Tensor, cfg: RefineConfig = RefineConfig()) -> RefineResult:
    """Attempt the grasp (1, Ja) ``q`` at palm pose (1, 4, 4) ``wrist`` on the static ``obj``."""
    import mujoco  # lazy: MuJoCo, only when simulating

    if not cfg.penetration_tolerance >= 0:
        raise DexfgError(f"penetration tolerance {cfg.penetration_tolerance}: give 0 or more metres")
    t0 = time.perf_counter()
    m, idx = build_scene(model, obj, object_free=False, gravity=False, timestep=cfg.timestep)
    margins = m.geom_margin.copy()
    if cfg.penetration_tolerance > 0:
        # a pair's margin is the sum of its geoms': only contacts deeper than the tolerance are made
        m.geom_margin[idx.object_geoms] = -cfg.penetration_tolerance - float(margins[idx.hand_geoms].max())
    d = mujoco.MjData(m)
    q_t = q.detach().double()
    W = wrist.detach().double()[0].numpy()

    # the optimised grasp placed as it is: its penetration, and the reset mode's start
    reset_hand(m, d, idx, model, q_t[0].numpy(), W, q_t[0].numpy())
    pen_before, _ = _full_margin_penetration(m, d, idx, margins)

    if cfg.mode == "reset":
        for _ in range(cfg.close_steps + cfg.settle_steps):
            mujoco.mj_step(m, d)
        return _closed(m, d, idx, model, q_t[0].numpy(), cfg, pen_before, t0, margins)
    if cfg.mode != "approach":
        raise DexfgError(f"refinement mode {cfg.mode!r}: choose reset or approach")
    # start: backed off along the palm normal, fingers part open
    q_open = model.clamp(model.named_pose("open", torch.float64))[0].numpy()
    q_start = q_t[0].numpy() + cfg.open_fraction * (q_open - q_t[0].numpy())
    W_start = W.copy()
    W_start[:3, 3] -= cfg.backoff * W[:3, 2]
    reset_hand(m, d, idx, model, q_start, W_start, q_start)
    for k in range(cfg.approach_steps):  # move in
        a = (k + 1) / cfg.approach_steps
        Wk = W_start.copy()
        Wk[:3, 3] = (1 - a) * W_start[:3, 3] + a * W[:3, 3]
        set_palm(m, d, idx, model, Wk)
        mujoco.mj_step(m, d)
    for k in range(cfg.close_steps):  # close
        a = (k + 1) / cfg.close_steps
        d.ctrl[:] = (1 - a) * q_start + a * q_t[0].numpy()
        mujoco.mj_step(m, d)
    for _ in range(cfg.settle_steps):
        mujoco.mj_step(m, d)
    return _closed(m, d, idx, model, q_t[0].numpy(), cfg, pen_before, t0, margins)


def _closed(m, d, idx, model, command: np.ndarray, cfg: RefineConfig, pen_before: float, t0: float,
            margins: np.ndarray) -> RefineResult:
    """The refinement's result, after the closing step when ``cfg.close_deg`` asks for one."""
    import mujoco  # lazy: MuJoCo, only when simulating

    if cfg.close_deg <= 0:
        return _result(m, d, idx, model, pen_before, t0, margins)
    stopped = close_to_contact(m, d, idx, model, command, cfg, margins)
    for _ in range(cfg.settle_steps):
        mujoco.mj_step(m, d)
    out = _result(m, d, idx, model, pen_before, t0, margins)
    out.command = torch.as_tensor(stopped, dtype=torch.float64)[None]
    return out


def _full_margin_penetration(m, d, idx, margins: np.ndarray) -> tuple[float, int]:
    """:func:`_penetration` of ``d``'s state read with the scene's own contact margins ``margins``."""
    with _margins_in_force(m, d, margins):
        return _penetration(m, d, idx)


def _result(m, d, idx, model, pen_before: float, t0: float, margins: np.ndarray) -> RefineResult:
    pen_after, contacts = _full_margin_penetration(m, d, idx, margins)
    act_q = np.array([d.qpos[idx.hand_joint_qpos[model.joint_names.index(n)]] for n in model.actuated_joint_names])
    q_ref = model.clamp(torch.as_tensor(act_q)[None])
    W_ref = torch.as_tensor(palm_pose(m, d, idx, model))[None]
    return RefineResult(q_ref, W_ref, pen_before, pen_after, contacts, time.perf_counter() - t0)
