"""Read a URDF (or xacro) into plain structures: links, joints, collision geometry.

Parsing is done with lxml so every problem can name the file and line. The
kinematics themselves are computed by pytorch-kinematics from the same XML
(:mod:`dexfg_framework.hands.kinematics`); yourdfpy reads it independently in
the tests as a cross-check.
"""
from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree
from scipy.spatial.transform import Rotation

from dexfg_framework.errors import SpecError

_XACRO_DIR = Path(__file__).parent / "xacro"
_XML_DECLARATION = re.compile(r"^\s*<\?xml[^>]*\?>")


@dataclass(frozen=True)
class Geometry:
    """One collision element of a link.

    kind: ``box`` (params: full sizes x, y, z), ``sphere`` (radius), ``cylinder``
    (radius, length, along z), or ``mesh`` (params: scale x, y, z; ``mesh_path``).
    ``T_link_geom`` (4, 4) places it in the link frame.
    """

    kind: str
    params: tuple[float, ...]
    T_link_geom: np.ndarray
    mesh_path: Path | None = None
    line: int | None = None


@dataclass(frozen=True)
class JointInfo:
    name: str
    type: str
    parent: str
    child: str
    axis: tuple[float, float, float]
    T_parent_child: np.ndarray
    lower: float
    upper: float
    effort: float
    mimic: tuple[str, float, float] | None  # (leader, multiplier, offset)
    line: int | None


@dataclass
class UrdfModel:
    """What DexFG needs from a description file."""

    source: Path
    xml: str
    name: str
    links: list[str]
    joints: dict[str, JointInfo]
    root: str
    collisions: dict[str, list[Geometry]] = field(default_factory=dict)
    link_lines: dict[str, int] = field(default_factory=dict)

    @property
    def movable_joints(self) -> list[JointInfo]:
        return [j for j in self.joints.values() if j.type in ("revolute", "continuous", "prismatic")]

    def parent_joint(self, link: str) -> JointInfo | None:
        for j in self.joints.values():
            if j.child == link:
                return j
        return None

    def joint_above(self, link: str) -> JointInfo:
        """The joint whose child is ``link`` (which must not be the root)."""
        j = self.parent_joint(link)
        if j is None:
            raise SpecError(f"{self.source}: link {link!r} has no parent joint (the root is {self.root!r})")
        return j


def rpy_to_matrix(rpy: tuple[float, float, float]) -> np.ndarray:
    """URDF roll-pitch-yaw (fixed axes x, y, z) -> (3, 3) rotation: R = Rz(y) Ry(p) Rx(r)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def make_transform(xyz, rpy) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = rpy_to_matrix(tuple(rpy))
    T[:3, 3] = xyz
    return T


def resolve_description(path: Path, xacro_args: dict[str, str] | None = None) -> str:
    """Return the URDF XML of a ``.urdf`` or ``.xacro`` file (xacro expanded with ``xacro_args``).

    The argument ``dexfg_xacro_dir`` is always provided: it points at the framework's shared
    xacro macros (capsule links, finger chains) so any hand folder can include them.
    """
    path = Path(path)
    if not path.is_file():
        raise SpecError(f"{path}: description file not found")
    if path.suffix == ".xacro":
        import xacro  # lazy: xacro, only for .xacro files

        mappings = {"dexfg_xacro_dir": str(_XACRO_DIR)}
        mappings.update(xacro_args or {})
        try:
            doc = xacro.process_file(str(path), mappings=mappings)
        except Exception as e:  # xacro raises XacroException, ExpatError, NameError, ...
            raise SpecError(f"{path}: xacro failed: {type(e).__name__}: {e}") from None
        return doc.toprettyxml(indent="  ")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise SpecError(f"{path}: not UTF-8 text: {e}") from None
    # readers given a str (lxml via pytorch-kinematics) refuse an encoding declaration
    return _XML_DECLARATION.sub("", text, count=1)


def _floats(text: str | None, n: int, what: str, where: str) -> tuple[float, ...]:
    if text is None:
        raise SpecError(f"{where}: {what} is missing")
    count = "a number" if n == 1 else f"{n} numbers"
    try:
        vals = tuple(float(x) for x in text.split())
    except ValueError:
        raise SpecError(f"{where}: {what} must be {count} (got {text!r})") from None
    if len(vals) != n or not all(math.isfinite(v) for v in vals):
        finite = "a finite number" if n == 1 else f"{n} finite numbers"
        raise SpecError(f"{where}: {what} must be {finite} (got {text!r})")
    return vals


def _origin(el, where: str) -> np.ndarray:
    o = el.find("origin")
    if o is None:
        return np.eye(4)
    xyz = _floats(o.get("xyz", "0 0 0"), 3, "origin xyz", where)
    rpy = _floats(o.get("rpy", "0 0 0"), 3, "origin rpy", where)
    return make_transform(xyz, rpy)


def resolve_mesh_path(filename: str, base_dir: Path) -> Path:
    """Map a URDF mesh filename (relative, ``package://pkg/...`` or ``file://``) to a file under base_dir."""
    if filename.startswith("file://"):
        return Path(filename[len("file://"):])
    if filename.startswith("package://"):
        rest = filename[len("package://"):]
        parts = Path(rest).parts
        # try dropping the package name, then keep it, relative to the folder and its parents
        for candidate in (Path(*parts[1:]) if len(parts) > 1 else Path(rest), Path(rest)):
            for root in (base_dir, *base_dir.parents[:2]):
                if (root / candidate).is_file():
                    return root / candidate
        return base_dir / Path(*parts[1:])
    p = Path(filename)
    return p if p.is_absolute() else base_dir / p


def parse_urdf(xml: str, source: Path, base_dir: Path | None = None) -> UrdfModel:
    """Parse URDF XML into a :class:`UrdfModel`; every error names ``source`` and the line."""
    source = Path(source)
    base_dir = Path(base_dir) if base_dir is not None else source.parent
    try:
        root_el = etree.fromstring(xml.encode("utf-8"), parser=etree.XMLParser(remove_comments=True))
    except etree.XMLSyntaxError as e:
        raise SpecError(f"{source}: not valid XML: {e}") from None
    if root_el.tag != "robot":
        raise SpecError(f"{source}: root element must be <robot>, got <{root_el.tag}>")
    link_lines: dict[str, int] = {}  # name -> line, in file order
    collisions: dict[str, list[Geometry]] = {}
    for link_el in root_el.findall("link"):
        name = link_el.get("name")
        if not name:
            raise SpecError(f"{source}: line {link_el.sourceline} <link>: missing name")
        if name in link_lines:
            raise SpecError(f"{source}: line {link_el.sourceline} <link>: link {name!r} defined twice "
                            f"(first at line {link_lines[name]})")
        link_lines[name] = link_el.sourceline
        collisions[name] = [_parse_collision(col, f"{source}: line {col.sourceline} link {name!r} <collision>",
                                             base_dir) for col in link_el.findall("collision")]
    joints: dict[str, JointInfo] = {}
    children: set[str] = set()
    for j_el in root_el.findall("joint"):
        joint = _parse_joint(j_el, source, link_lines, joints, children)
        children.add(joint.child)
        joints[joint.name] = joint
    for j in joints.values():
        if j.mimic is not None and (j.mimic[0] not in joints or joints[j.mimic[0]].type == "fixed"):
            raise SpecError(f"{source}: line {j.line} joint {j.name!r}: mimic joint {j.mimic[0]!r} "
                            "is not a movable joint of this file")
    links = list(link_lines)
    roots = [link for link in links if link not in children]
    if len(roots) != 1:
        raise SpecError(f"{source}: expected one root link (a link that is no joint's child), found {roots}")
    _check_tree(links, joints, roots[0], source)
    return UrdfModel(source, xml, root_el.get("name", ""), links, joints, roots[0], collisions, link_lines)


def _parse_collision(col, where: str, base_dir: Path) -> Geometry:
    """One ``<collision>`` element -> a :class:`Geometry` (mesh files resolved and checked)."""
    g = col.find("geometry")
    if g is None or len(g) == 0:
        raise SpecError(f"{where}: has no <geometry>")
    shape = g[0]
    T = _origin(col, where)
    if shape.tag == "mesh":
        fn = shape.get("filename")
        if not fn:
            raise SpecError(f"{where}: mesh has no filename")
        scale = _floats(shape.get("scale", "1 1 1"), 3, "mesh scale", where)
        mesh_path = resolve_mesh_path(fn, base_dir)
        if not mesh_path.is_file():
            raise SpecError(f"{where}: mesh file {fn!r} not found (looked for {mesh_path})")
        return Geometry("mesh", scale, T, mesh_path, col.sourceline)
    if shape.tag == "box":
        params = _floats(shape.get("size"), 3, "box size", where)
    elif shape.tag == "sphere":
        params = _floats(shape.get("radius"), 1, "sphere radius", where)
    elif shape.tag == "cylinder":
        params = (*_floats(shape.get("radius"), 1, "cylinder radius", where),
                  *_floats(shape.get("length"), 1, "cylinder length", where))
    else:
        raise SpecError(f"{where}: unsupported geometry <{shape.tag}> (use box, sphere, cylinder or mesh)")
    if any(p <= 0 for p in params):
        raise SpecError(f"{where}: {shape.tag} dimensions must be positive (got {params})")
    return Geometry(shape.tag, params, T, None, col.sourceline)


def _parse_joint(j_el, source: Path, link_lines: dict[str, int], earlier: dict[str, JointInfo],
                 children: set[str]) -> JointInfo:
    """One ``<joint>`` element -> a :class:`JointInfo`; ``earlier`` and ``children``: the joints read so far
    and their child links (a name or a child seen twice is an error)."""
    name = j_el.get("name")
    jtype = j_el.get("type")
    where = f"{source}: line {j_el.sourceline} joint {name!r}"
    if not name:
        raise SpecError(f"{source}: line {j_el.sourceline} <joint>: missing name")
    if name in earlier:
        raise SpecError(f"{where}: joint defined twice")
    if jtype not in ("revolute", "continuous", "prismatic", "fixed"):
        raise SpecError(f"{where}: type must be revolute, continuous, prismatic or fixed (got {jtype!r})")
    parent_el, child_el = j_el.find("parent"), j_el.find("child")
    parent = parent_el.get("link") if parent_el is not None else None
    child = child_el.get("link") if child_el is not None else None
    for role, link in (("parent", parent), ("child", child)):
        if link is None or link not in link_lines:
            raise SpecError(f"{where}: {role} link {link!r} is not a <link> of this file")
    assert parent is not None and child is not None  # checked just above
    if child in children:
        raise SpecError(f"{where}: link {child!r} has two parent joints")
    axis = _joint_axis(j_el, where) if jtype != "fixed" else (1.0, 0.0, 0.0)
    lower, upper, effort = -math.pi, math.pi, 0.0
    lim = j_el.find("limit")
    if jtype in ("revolute", "prismatic"):
        if lim is None:
            raise SpecError(f"{where}: {jtype} joint needs a <limit lower=.. upper=..>")
        lower = _floats(lim.get("lower", "0"), 1, "limit lower", where)[0]
        upper = _floats(lim.get("upper", "0"), 1, "limit upper", where)[0]
        if lower > upper:
            raise SpecError(f"{where}: limit lower {lower} is above upper {upper}")
    if lim is not None and lim.get("effort") is not None:
        effort = _floats(lim.get("effort"), 1, "limit effort", where)[0]
    mimic = None
    m_el = j_el.find("mimic")
    if m_el is not None and jtype != "fixed":
        mult = _floats(m_el.get("multiplier", "1"), 1, "mimic multiplier", where)[0]
        off = _floats(m_el.get("offset", "0"), 1, "mimic offset", where)[0]
        mimic = (m_el.get("joint"), mult, off)
    return JointInfo(name, jtype, parent, child, axis, _origin(j_el, where), lower, upper, effort, mimic,
                     j_el.sourceline)


def _joint_axis(j_el, where: str) -> tuple[float, float, float]:
    """The unit ``<axis xyz>`` of a movable joint (URDF default: x)."""
    ax = j_el.find("axis")
    x, y, z = _floats(ax.get("xyz"), 3, "axis xyz", where) if ax is not None else (1.0, 0.0, 0.0)
    n = math.sqrt(x * x + y * y + z * z)
    if n < 1e-9:
        raise SpecError(f"{where}: axis must not be zero (got {(x, y, z)})")
    return x / n, y / n, z / n


def _check_tree(links: list[str], joints: dict[str, JointInfo], root: str, source: Path) -> None:
    kids: dict[str, list[str]] = {}
    for j in joints.values():
        kids.setdefault(j.parent, []).append(j.child)
    seen, stack = {root}, [root]
    while stack:
        for c in kids.get(stack.pop(), []):
            if c in seen:
                raise SpecError(f"{source}: the joints form a loop at link {c!r}")
            seen.add(c)
            stack.append(c)
    unreachable = [link for link in links if link not in seen]
    if unreachable:
        raise SpecError(f"{source}: links not connected to root {root!r}: {unreachable}")


def with_mimic_tags(xml: str, couplings: list[tuple[str, str, float, float]]) -> str:
    """Return ``xml`` with each (follower, leader, multiplier, offset) written as a ``<mimic>`` tag.

    Used so that independent readers (yourdfpy, MuJoCo) see the same couplings as DexFG.
    """
    if not couplings:
        return xml
    root_el = etree.fromstring(xml.encode("utf-8"))
    by_name = {j.get("name"): j for j in root_el.findall("joint")}
    for follower, leader, mult, off in couplings:
        j = by_name[follower]
        for old in j.findall("mimic"):
            j.remove(old)
        etree.SubElement(j, "mimic", joint=leader, multiplier=repr(float(mult)), offset=repr(float(off)))
    return etree.tostring(root_el, encoding="unicode")


#: what a kinematic reader needs of a URDF; everything else at the top level (transmission, gazebo,
#: ros2_control, ...) is for other tools
KINEMATIC_TAGS = ("link", "joint", "material")


def kinematic_xml(xml: str) -> tuple[str, dict[str, int]]:
    """``xml`` with only the links, joints and materials under ``<robot>`` (pytorch-kinematics prints
    an "Unknown tag" line for every ``<transmission>`` child it does not model), and what was left
    out: tag -> count."""
    root_el = etree.fromstring(xml.encode("utf-8"))
    dropped: dict[str, int] = {}
    for child in list(root_el):
        if not isinstance(child.tag, str):  # comments, processing instructions
            continue
        if child.tag not in KINEMATIC_TAGS:
            dropped[child.tag] = dropped.get(child.tag, 0) + 1
            root_el.remove(child)
    return (etree.tostring(root_el, encoding="unicode") if dropped else xml), dropped


def _vec(text: str | None, default: tuple[float, ...]) -> tuple[float, ...]:
    return tuple(float(v) for v in text.split()) if text else default


def reduce_urdf(xml: str, root: str | None, locked: dict[str, float], where: dict[str, str]) -> str:
    """The hand's part of a URDF: the links from ``root`` down (an arm, a wrist or a world link
    above it left out with their joints), each joint of ``locked`` made fixed at its value (its
    motion folded into its origin). ``where``: ``"root"`` / ``"locked:<joint>"`` -> the place to
    name in a message (hand.yaml and line). Returns ``xml`` itself when there is nothing to do."""
    if root is None and not locked:
        return xml
    doc = etree.fromstring(xml.encode("utf-8"))
    links = {el.get("name"): el for el in doc.findall("link")}
    joints = {el.get("name"): el for el in doc.findall("joint")}
    child_of: dict[str, list[str]] = {}
    for j in joints.values():
        if j.find("parent") is not None and j.find("child") is not None:
            child_of.setdefault(j.find("parent").get("link"), []).append(j.find("child").get("link"))
    if root is not None:
        if root not in links:
            close = difflib.get_close_matches(root, list(links), n=1)
            raise SpecError(f"{where['root']} root: link {root!r} is not in the URDF"
                            + (f"; did you mean {close[0]!r}?" if close else ""))
        keep, stack = {root}, [root]
        while stack:
            for c in child_of.get(stack.pop(), []):
                keep.add(c)
                stack.append(c)
        for name, el in links.items():
            if name not in keep:
                doc.remove(el)
        for name, el in list(joints.items()):
            if el.find("child") is None or el.find("child").get("link") not in keep or \
                    el.find("parent") is None or el.find("parent").get("link") not in keep:
                doc.remove(el)
                del joints[name]
    for name, value in locked.items():
        _lock_joint(joints, name, value, where[f"locked:{name}"])
    return etree.tostring(doc, encoding="unicode")


def _lock_joint(joints: dict, name: str, value: float, where: str) -> None:
    """Make joint ``name`` fixed at ``value`` (radians, metres for a prismatic joint)."""
    el = joints.get(name)
    movable = ("revolute", "continuous", "prismatic")
    if el is None:
        have = [n for n, j in joints.items() if j.get("type") in movable]
        close = difflib.get_close_matches(name, have, n=1)
        raise SpecError(f"{where} locked_joints.{name}: no joint {name!r} in the hand's part of the URDF"
                        + (f"; did you mean {close[0]!r}?" if close else f" (its joints: {', '.join(have[:8])})"))
    if el.get("type") not in movable:
        raise SpecError(f"{where} locked_joints.{name}: a {el.get('type')} joint; only a movable one can be locked")
    followers = [n for n, j in joints.items() if j.find("mimic") is not None and j.find("mimic").get("joint") == name]
    if followers:
        raise SpecError(f"{where} locked_joints.{name}: joint {followers[0]!r} mimics it; lock it too")
    lim = el.find("limit")
    if el.get("type") != "continuous" and lim is not None:
        lo, hi = float(lim.get("lower", "0")), float(lim.get("upper", "0"))
        if not lo - 1e-9 <= value <= hi + 1e-9:
            raise SpecError(f"{where} locked_joints.{name}: {value} is outside the joint's limits [{lo}, {hi}]")
    origin = el.find("origin")
    T = make_transform(_vec(origin.get("xyz") if origin is not None else None, (0.0, 0.0, 0.0)),
                       _vec(origin.get("rpy") if origin is not None else None, (0.0, 0.0, 0.0)))
    axis_el = el.find("axis")
    axis = np.asarray(_vec(axis_el.get("xyz") if axis_el is not None else None, (1.0, 0.0, 0.0)))
    axis = axis / np.linalg.norm(axis)
    M = np.eye(4)
    if el.get("type") == "prismatic":
        M[:3, 3] = axis * value
    else:
        M[:3, :3] = Rotation.from_rotvec(axis * value).as_matrix()
    T = T @ M
    for tag in ("origin", "axis", "limit", "mimic", "dynamics", "safety_controller", "calibration"):
        for old in el.findall(tag):
            el.remove(old)
    rpy = Rotation.from_matrix(T[:3, :3]).as_euler("xyz")  # URDF rpy: R = Rz(y) Ry(p) Rx(r)
    etree.SubElement(el, "origin", xyz=" ".join(repr(float(v)) for v in T[:3, 3]),
                     rpy=" ".join(repr(float(v)) for v in rpy))
    el.set("type", "fixed")
