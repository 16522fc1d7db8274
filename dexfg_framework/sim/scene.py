"""MuJoCo scenes built from any HandModel and object (the paper's step 6 and its evaluation).

The MJCF is written from DexFG's own parsed description, not through MuJoCo's URDF importer
(which drops fixed tip links and knows nothing of couplings): one body per URDF link, the
link's collision shapes as geoms (boxes, spheres, capsules, cylinders; meshes inline), joints
with their limits, damping and armature, couplings and mimics as joint equality constraints,
position servos on the actuated joints (hand.yaml ``mujoco``), and contact excludes for every
link pair the hand model does not let collide (jointed neighbours, fixed-joint groups,
``self_collision_exclude``). The hand's root is welded to a mocap body that carries the palm
pose. The object is a set of convex pieces from a convex decomposition (V-HACD via trimesh,
cached on disk), static or free.
"""
from __future__ import annotations

import copy
import hashlib
from collections import OrderedDict
from dataclasses import dataclass
from typing import TYPE_CHECKING
from xml.sax.saxutils import quoteattr

import numpy as np
import trimesh

from dexfg_framework.cache import cached_arrays, content_key

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh

HAND_DENSITY = 1000.0  # kg/m^3, for inertia from the geoms
OBJECT_MASS = 0.2  # kg, spread over the pieces by volume
#: scenes compiled in this process, by everything their XML is made of (a protocol compiles the
#: same scene for every grasp of an object: 50 ms of a 0.5 s SR test); most recent last
_SCENES: OrderedDict = OrderedDict()
_SCENES_KEPT = 8


def _fmt(v) -> str:
    return " ".join(f"{float(x):.6g}" for x in np.ravel(v))


def _quat_wxyz(R: np.ndarray) -> np.ndarray:
    import mujoco  # lazy: MuJoCo, only when simulating

    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=np.float64).reshape(-1))
    return q


def _solid(v: np.ndarray, min_thickness: float = 2e-5) -> bool:
    """Whether points (V, 3) span a solid: MuJoCo refuses flat (coplanar) hull pieces."""
    c = np.asarray(v, np.float64) - np.mean(v, axis=0)
    sv = np.linalg.svd(c, compute_uv=False)
    return len(sv) == 3 and sv[2] / np.sqrt(len(v)) > min_thickness and sv[2] > 1e-4 * sv[0]


def convex_pieces(mesh, max_hulls: int = 64, resolution: int = 400_000) -> list[tuple[np.ndarray, np.ndarray]]:
    """(vertices, faces) of convex pieces approximating ``mesh`` (V-HACD), cached by mesh content."""
    def build():
        try:
            parts = mesh.convex_decomposition(maxConvexHulls=max_hulls, resolution=resolution)
        except Exception:  # no V-HACD binding: fall back to the convex hull (said in the record)
            parts = [mesh.convex_hull]
        parts = parts if isinstance(parts, list) else [parts]
        out = []
        for p in parts:
            v = np.asarray(p["vertices"] if isinstance(p, dict) else p.vertices, dtype=np.float64)
            f = np.asarray(p["faces"] if isinstance(p, dict) else p.faces, dtype=np.int64)
            if len(v) >= 4 and len(f) >= 4 and _solid(v):
                out.append((v, f))
        return {"n": np.array(len(out)), **{f"v{i}": v for i, (v, _) in enumerate(out)},
                **{f"f{i}": f for i, (_, f) in enumerate(out)}}

    z = cached_arrays("convex", content_key([mesh], f"{max_hulls},{resolution},v1"), build)
    return [(z[f"v{i}"], z[f"f{i}"]) for i in range(int(z["n"])) if _solid(z[f"v{i}"])]


@dataclass(frozen=True)
class SceneIndex:
    """Where the hand and object live in a compiled MjModel."""

    hand_joint_qpos: np.ndarray  # (J,) qpos address of each movable joint, model.joint_names order
    actuator_joint: tuple[str, ...]  # actuated joint of each actuator
    mocap_id: int
    object_body: int
    object_qpos: int | None  # qpos address of the object's free joint (None: static)
    root_body: int
    hand_geoms: np.ndarray  # geom ids of the hand
    object_geoms: np.ndarray


def hand_mjcf(model: HandModel, prefix: str = "h_") -> tuple[str, str, str, str]:
    """MJCF pieces of a hand: (assets, worldbody, equality, actuator + contact) strings."""
    desc = model.description
    urdf = desc.urdf
    spec = model.spec.mujoco
    children: dict[str, list] = {}
    for j in urdf.joints.values():
        children.setdefault(j.parent, []).append(j)
    shapes_by_link: dict[str, list] = {}
    for s in model.shapes:
        shapes_by_link.setdefault(s.link, []).append(s)
    assets = []
    lower = dict(zip(model.actuated_joint_names, model.lower))
    upper = dict(zip(model.actuated_joint_names, model.upper))

    def geoms(link: str) -> str:
        out = []
        for k, s in enumerate(shapes_by_link.get(link, [])):
            pos, quat = s.T_link_shape[:3, 3], _quat_wxyz(s.T_link_shape[:3, :3])
            name = f"{prefix}{link}_g{k}"
            common = f'name={quoteattr(name)} pos="{_fmt(pos)}" quat="{_fmt(quat)}" class="hand"'
            if s.kind == "box":
                out.append(f'<geom type="box" size="{_fmt(s.params[:3])}" {common}/>')
            elif s.kind == "sphere":
                out.append(f'<geom type="sphere" size="{_fmt(s.params[:1])}" {common}/>')
            elif s.kind in ("capsule", "cylinder"):
                out.append(f'<geom type="{s.kind}" size="{_fmt(s.params[:2])}" {common}/>')
            else:
                mesh_name = f"{name}_mesh"
                m = s.mesh.convex_hull
                assets.append(f'<mesh name={quoteattr(mesh_name)} vertex="{_fmt(m.vertices)}" face="{_fmt(m.faces)}"/>')
                out.append(f'<geom type="mesh" mesh={quoteattr(mesh_name)} {common}/>')
        return "".join(out)

    def body(link: str, joint=None) -> str:
        attrs = f'name={quoteattr(prefix + link)} gravcomp="1"'
        inner = geoms(link)
        if joint is not None:
            T = joint.T_parent_child
            attrs += f' pos="{_fmt(T[:3, 3])}" quat="{_fmt(_quat_wxyz(T[:3, :3]))}"'
            if joint.type in ("revolute", "continuous", "prismatic"):
                kind = "slide" if joint.type == "prismatic" else "hinge"
                rng = ""
                if joint.type != "continuous":
                    rng = f' range="{joint.lower:.6g} {joint.upper:.6g}" limited="true"'
                inner = (f'<joint name={quoteattr(prefix + joint.name)} type="{kind}" axis="{_fmt(joint.axis)}"'
                         f'{rng} damping="{spec.joint_damping:.6g}" armature="{spec.armature:.6g}"/>') + inner
        if not shapes_by_link.get(link):
            # a link without geometry still needs mass for MuJoCo; a tiny sphere of inertia
            inner += '<inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>'
        for j in children.get(link, []):
            inner += body(j.child, j)
        return f"<body {attrs}>{inner}</body>"

    T_root_palm = model.T_root_palm
    worldbody = (f'<body name="{prefix}mocap" mocap="true"/>'
                 f'<body name="{prefix}root_frame" gravcomp="1"><freejoint name="{prefix}free"/>'
                 f'{body(urdf.root)}</body>')
    del T_root_palm
    eq = [f'<weld body1="{prefix}mocap" body2="{prefix}root_frame" solref="0.01 1"/>']
    for c in desc.couplings:
        eq.append(f'<joint joint1={quoteattr(prefix + c.follower)} joint2={quoteattr(prefix + c.leader)} '
                  f'polycoef="{c.offset:.6g} {c.multiplier:.6g} 0 0 0" solref="0.005 1"/>')
    act = []
    for name in model.actuated_joint_names:
        act.append(f'<position name={quoteattr(prefix + name + "_act")} joint={quoteattr(prefix + name)} '
                   f'kp="{spec.kp:.6g}" kv="{spec.kv:.6g}" ctrlrange="{lower[name]:.6g} {upper[name]:.6g}" '
                   f'forcerange="{-spec.force_limit:.6g} {spec.force_limit:.6g}"/>')
    allowed = model.link_collision_allowed()
    with_geom = [i for i, link in enumerate(model.link_names) if shapes_by_link.get(link)]
    excl = []
    for a in with_geom:
        for b in with_geom:
            if a < b and not allowed[a, b]:
                excl.append(f'<exclude body1={quoteattr(prefix + model.link_names[a])} '
                            f'body2={quoteattr(prefix + model.link_names[b])}/>')
    return "".join(assets), worldbody, "".join(eq), (f"<actuator>{''.join(act)}</actuator>"
                                                      f"<contact>{''.join(excl)}</contact>")


def build_scene(model: HandModel, obj: ObjectMesh, object_free: bool = False, gravity: bool = False, timestep: float = 0.002,
                friction: float | None = None, object_mass: float = OBJECT_MASS, table_z: float | None = None):
    """Compile a MuJoCo scene of ``model`` (HandModel) and ``obj`` (ObjectMesh). Returns (MjModel, SceneIndex).

    ``table_z``: a table plane at this height that supports the object only (the hand passes
    through it: grasps are evaluated without the arm and its motion planning). The hand's bodies
    are gravity-compensated (an arm would hold them); the object is not.
    """
    hand = hand_mjcf(model)
    fr = model.spec.mujoco.friction if friction is None else (friction, 0.005, 0.0001)
    mesh = hashlib.sha256(np.ascontiguousarray(obj.mesh.vertices, dtype=np.float64).tobytes()
                          + np.ascontiguousarray(obj.mesh.faces, dtype=np.int64).tobytes()).hexdigest()
    key = hashlib.sha256(repr((hand, mesh, object_free, gravity, timestep, tuple(fr), object_mass, table_z,
                               model.joint_names, model.actuated_joint_names, HAND_DENSITY)).encode()).hexdigest()
    if key in _SCENES:
        _SCENES.move_to_end(key)
    else:
        _SCENES[key] = _compile_scene(model, obj, hand, fr, object_free, gravity, timestep, object_mass, table_z)
        while len(_SCENES) > _SCENES_KEPT:
            _SCENES.popitem(last=False)
    m, idx = _SCENES[key]
    return copy.copy(m), idx  # a copy: a caller may change its model (the index is read-only)


def _compile_scene(model: HandModel, obj: ObjectMesh, hand: tuple, fr, object_free: bool, gravity: bool,
                   timestep: float, object_mass: float, table_z: float | None):
    """:func:`build_scene`'s work: the scene's XML compiled, and its index."""
    import mujoco  # lazy: MuJoCo, only when simulating

    assets, hand_body, equality, tail = hand
    pieces = convex_pieces(obj.mesh)
    vols = []
    for v, f in pieces:
        vols.append(abs(trimesh.Trimesh(v, f, process=False).volume) or 1e-9)
    density = object_mass / max(sum(vols), 1e-12)
    obj_assets, obj_geoms = [], []
    for k, (v, f) in enumerate(pieces):
        obj_assets.append(f'<mesh name="obj_piece{k}" vertex="{_fmt(v)}" face="{_fmt(f)}"/>')
        obj_geoms.append(f'<geom name="obj_g{k}" type="mesh" mesh="obj_piece{k}" class="object" density="{density:.6g}"/>')
    joint = '<freejoint name="obj_free"/>' if object_free else ""
    # contact bits: hand 1, object 3, table 2 -> hand-object and object-table collide, hand-table do not
    table = "" if table_z is None else (f'<geom name="table" type="plane" size="1 1 0.01" pos="0 0 {table_z:.6g}" '
                                        f'contype="2" conaffinity="2" friction="{_fmt(fr)}"/>')
    xml = f"""<mujoco model="dexfg_scene">
  <compiler angle="radian" autolimits="true" boundmass="0.0001" boundinertia="1e-9"/>
  <option timestep="{timestep}" gravity="0 0 {-9.81 if gravity else 0.0}" cone="elliptic" impratio="10"
          integrator="implicitfast"/>
  <default>
    <default class="hand"><geom density="{HAND_DENSITY}" friction="{_fmt(fr)}" condim="4" solref="0.004 1"
      solimp="0.95 0.99 0.001" margin="0.0005"/></default>
    <default class="object"><geom friction="{_fmt(fr)}" condim="4" solref="0.004 1" solimp="0.95 0.99 0.001"
      contype="3" conaffinity="3"/></default>
  </default>
  <asset>{assets}{''.join(obj_assets)}</asset>
  <worldbody>{table}{hand_body}<body name="object">{joint}{''.join(obj_geoms)}</body></worldbody>
  <equality>{equality}</equality>
  {tail}
</mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    jq = np.array([m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "h_" + n)] for n in model.joint_names])
    obj_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "object")
    obj_q = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "obj_free")] if object_free else None
    root = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "h_root_frame")
    mocap = m.body_mocapid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "h_mocap")]
    geom_body = m.geom_bodyid
    obj_geoms_ids = np.flatnonzero(geom_body == obj_body)
    hand_geoms_ids = np.array([g for g in range(m.ngeom) if geom_body[g] not in (obj_body, 0)])
    for a in (jq, hand_geoms_ids, obj_geoms_ids):
        a.setflags(write=False)  # the index is shared by every copy of the kept scene
    return m, SceneIndex(jq, tuple(model.actuated_joint_names), int(mocap), int(obj_body), obj_q, int(root),
                         hand_geoms_ids, obj_geoms_ids)
