"""A hand description folder, loaded and cross-checked against its URDF.

A folder holds ``hand.yaml`` (:class:`~dexfg_framework.specs.hand.HandSpec`),
``anchors.yaml`` and the URDF/xacro it names. :func:`load_hand_folder` returns a
:class:`HandDescription` or raises one :class:`SpecError` listing every problem,
each naming both files where both are involved.
"""
from __future__ import annotations

import difflib
import hashlib
from dataclasses import dataclass
from pathlib import Path

from dexfg_framework import canonical
from dexfg_framework.errors import SpecError
from dexfg_framework.hands.urdf import UrdfModel, parse_urdf, reduce_urdf, resolve_description, with_mimic_tags
from dexfg_framework.specs.hand import AnchorFile, HandSpec
from dexfg_framework.specs.load import load_spec, read_yaml, yaml_line

HAND_FILE = "hand.yaml"


@dataclass(frozen=True)
class Coupling:
    """``q[follower] = multiplier * q[leader] + offset`` (leader is an actuated joint after resolution)."""

    follower: str
    leader: str
    multiplier: float
    offset: float


@dataclass(frozen=True)
class HandDescription:
    """A validated hand: spec, anchors, parsed URDF and the resolved joint couplings."""

    spec: HandSpec
    folder: Path
    anchors: AnchorFile
    urdf: UrdfModel
    couplings: tuple[Coupling, ...]  # every follower, resolved to an actuated leader
    actuated: tuple[str, ...]  # actuated joint names, in URDF order
    source: str = ""  # plugin that provided it

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def dof(self) -> int:
        return len(self.urdf.movable_joints)

    @property
    def doa(self) -> int:
        return len(self.actuated)

    @property
    def fingers(self) -> list[str]:
        have = {canonical.segment_finger(s) for s in self.spec.segments.values()} - {"palm"}
        return [f for f in canonical.FINGERS if f in have]

    def coupled_urdf_xml(self) -> str:
        """URDF XML with every coupling (URDF mimic and hand.yaml couplings) as ``<mimic>`` tags."""
        return with_mimic_tags(self.urdf.xml, [(c.follower, c.leader, c.multiplier, c.offset)
                                               for c in self.couplings])

    def spec_hash(self) -> str:
        """SHA-256 over hand.yaml, anchors.yaml and the resolved URDF: identifies this exact hand,
        wherever its folder is (the folder's path, which xacro writes into the URDF, is left out:
        weights and datasets made in one checkout match the same hand in another)."""
        h = hashlib.sha256()
        h.update((self.folder / HAND_FILE).read_bytes())
        h.update((self.folder / self.spec.anchors).read_bytes())
        h.update(self.urdf.xml.replace(str(self.folder.resolve()), "<hand folder>")
                 .replace(str(self.folder), "<hand folder>").encode())
        return h.hexdigest()


def load_hand_folder(folder: Path | str, source: str = "") -> HandDescription:
    """Load and validate a hand folder. Raises SpecError listing every problem found."""
    desc, problems = check_hand_folder(folder, source)
    if problems or desc is None:
        raise SpecError(f"{folder}: {len(problems)} problem(s):\n" + "\n".join(f"  {p}" for p in problems))
    return desc


def check_hand_folder(folder: Path | str, source: str = "") -> tuple[HandDescription | None, list[str]]:
    """Validate a hand folder, collecting every problem rather than stopping at the first.

    Returns:
        (description or None, problems); the description is None when any problem was found.
    """
    folder = Path(folder)
    hand_path = folder / HAND_FILE
    if not folder.is_dir():
        return None, [f"{folder}: not a folder (a hand is a folder holding {HAND_FILE})"]
    if not hand_path.is_file():
        return None, [f"{folder}: no {HAND_FILE} in this folder"]
    problems: list[str] = []

    def attempt(fn, *args):
        try:
            return fn(*args)
        except SpecError as e:
            problems.append(str(e))
            return None

    spec = attempt(load_spec, hand_path, HandSpec)
    anchors_path = folder / (spec.anchors if spec else "anchors.yaml")
    anchors = attempt(load_spec, anchors_path, AnchorFile)
    if spec is None:
        return None, problems
    desc_path = folder / spec.urdf
    xml = attempt(resolve_description, desc_path, spec.xacro_args)
    if xml is not None and (spec.root is not None or spec.locked_joints):
        _, text = read_yaml(hand_path)
        where = {"root": _at(hand_path, text, ("root",)),
                 **{f"locked:{j}": _at(hand_path, text, ("locked_joints", j)) for j in spec.locked_joints}}
        xml = attempt(reduce_urdf, xml, spec.root, dict(spec.locked_joints), where)
    urdf = attempt(parse_urdf, xml, desc_path, desc_path.parent) if xml is not None else None
    if urdf is None or anchors is None:
        return None, problems
    _, hand_text = read_yaml(hand_path)
    _, anchor_text = read_yaml(anchors_path)
    problems += _cross_check(spec, anchors, urdf, hand_path, hand_text, anchors_path, anchor_text)
    couplings, actuated, more = _resolve_couplings(spec, urdf, hand_path, hand_text)
    problems += more
    if problems:
        return None, problems
    return HandDescription(spec, folder, anchors, urdf, tuple(couplings), tuple(actuated), source), []


def _at(path: Path, text: str, loc: tuple) -> str:
    line = yaml_line(text, loc)
    return f"{path}: line {line}" if line else f"{path}:"


def _cross_check(spec: HandSpec, anchors: AnchorFile, urdf: UrdfModel, hand_path: Path, hand_text: str,
                 anchors_path: Path, anchor_text: str) -> list[str]:
    problems: list[str] = []
    links = set(urdf.links)
    src = urdf.source.name

    def link_problem(path, text, loc, link):
        close = difflib.get_close_matches(link, urdf.links, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        return f"{_at(path, text, loc)} {'.'.join(map(str, loc))}: link {link!r} is not in {src}{hint}"

    for link in spec.segments:
        if link not in links:
            problems.append(link_problem(hand_path, hand_text, ("segments", link), link))
        elif not urdf.collisions.get(link):
            problems.append(f"{_at(hand_path, hand_text, ('segments', link))} segments.{link}: link has no "
                            f"<collision> geometry in {src}, so it cannot touch anything")
    if spec.palm_frame.link not in links:
        problems.append(link_problem(hand_path, hand_text, ("palm_frame", "link"), spec.palm_frame.link))
    else:
        # the palm frame must be rigid with the root, so a wrist pose fixes the whole base
        link = spec.palm_frame.link
        while link != urdf.root:
            j = urdf.joint_above(link)
            if j.type != "fixed":
                problems.append(f"{_at(hand_path, hand_text, ('palm_frame', 'link'))} palm_frame.link: "
                                f"{spec.palm_frame.link!r} moves with joint {j.name!r}; the palm frame must be "
                                f"on the root link {urdf.root!r} or fixed to it (an arm or wrist in front of the "
                                f"hand: `root: {spec.palm_frame.link}` leaves it out, `locked_joints: "
                                f"{{{j.name}: 0.0}}` holds a joint)")
                break
            link = j.parent
    for finger, kp in spec.keypoints.items():
        for which in ("tip", "dip"):
            link = getattr(kp, which).link
            if link not in links:
                problems.append(link_problem(hand_path, hand_text, ("keypoints", finger, which, "link"), link))
    for i, a in enumerate(anchors.anchors):
        if a.link not in links:
            problems.append(link_problem(anchors_path, anchor_text, ("anchors", i, "link"), a.link))
            continue
        want = canonical.ANCHORS[a.name]
        got = spec.segments.get(a.link)
        if got != want:
            problems.append(f"{_at(anchors_path, anchor_text, ('anchors', i, 'link'))} anchors[{i}]: anchor "
                            f"{a.name!r} belongs on segment {want!r} but link {a.link!r} is mapped to "
                            f"{got!r} in {hand_path.name}")
    joints = urdf.joints
    for jname in spec.joint_map:
        if jname not in joints:
            problems.append(f"{_at(hand_path, hand_text, ('joint_map', jname))} joint_map.{jname}: joint "
                            f"{jname!r} is not in {src}")
        elif joints[jname].type == "fixed":
            problems.append(f"{_at(hand_path, hand_text, ('joint_map', jname))} joint_map.{jname}: joint "
                            f"{jname!r} is fixed in {src}")
    for i, pair in enumerate(spec.self_collision_exclude):
        for link in pair:
            if link not in links:
                problems.append(link_problem(hand_path, hand_text, ("self_collision_exclude", i), link))
    present = set()
    for seg in spec.segments.values():
        present.add(canonical.segment_finger(seg))
    for i, f in enumerate(spec.fingers.drop):
        if f in present:
            problems.append(f"{_at(hand_path, hand_text, ('fingers', 'drop', i))} fingers.drop[{i}]: finger "
                            f"{f!r} is dropped but links are mapped to its segments")
    covered = present | set(spec.fingers.drop)
    for plays in spec.fingers.stand_in.values():
        covered |= set(plays)
    missing = [f for f in canonical.FINGERS if f not in covered]
    if missing:
        problems.append(f"{_at(hand_path, hand_text, ('fingers',))} fingers: fingers {missing} have no links, "
                        "so list them under fingers.drop (or name a stand_in)")
    for f in spec.fingers.stand_in:
        if f not in present:
            problems.append(f"{_at(hand_path, hand_text, ('fingers', 'stand_in', f))} fingers.stand_in.{f}: "
                            f"this hand has no {f!r} links to stand in")
    return problems


def _resolve_couplings(spec: HandSpec, urdf: UrdfModel, hand_path: Path, hand_text: str):
    """Merge URDF mimic tags and hand.yaml couplings; resolve chains so each leader is actuated."""
    problems: list[str] = []
    raw: dict[str, tuple[str, float, float]] = {}
    for j in urdf.movable_joints:
        if j.mimic is not None:
            raw[j.name] = j.mimic
    for i, c in enumerate(spec.couplings):
        loc = ("couplings", i)
        for role in ("follower", "leader"):
            name = getattr(c, role)
            if name not in urdf.joints or urdf.joints[name].type == "fixed":
                problems.append(f"{_at(hand_path, hand_text, loc + (role,))} couplings[{i}].{role}: "
                                f"{name!r} is not a movable joint of {urdf.source.name}")
        if c.follower == c.leader:
            problems.append(f"{_at(hand_path, hand_text, loc)} couplings[{i}]: joint couples to itself")
        raw[c.follower] = (c.leader, c.multiplier, c.offset)
    if problems:
        return [], [], problems
    resolved: list[Coupling] = []
    for follower in raw:
        leader, mult, off = raw[follower]
        seen = {follower}
        while leader in raw:  # a mimic of a mimic: compose q = m2*(m1*q0 + o1) + o2
            if leader in seen:
                problems.append(f"{hand_path}: couplings form a loop through {sorted(seen)}")
                break
            seen.add(leader)
            l2, m2, o2 = raw[leader]
            leader, mult, off = l2, mult * m2, mult * o2 + off
        resolved.append(Coupling(follower, leader, mult, off))
    actuated = [j.name for j in urdf.movable_joints if j.name not in raw]
    return resolved, actuated, problems
