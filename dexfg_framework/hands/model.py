"""HandModel: one differentiable model for every hand description.

Batched forward kinematics (pytorch-kinematics) from actuated joints, with the
couplings and mimic joints that pytorch-kinematics ignores applied here; world
link poses given a wrist (palm-frame) pose; surface points with normals and
segment labels; anchors; keypoints; signed distance of query points to the hand;
a self-penetration term. Device and dtype follow the inputs.
"""
from __future__ import annotations

import copy
import logging
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import Tensor

from dexfg_framework import canonical
from dexfg_framework.errors import DexfgError
from dexfg_framework.geometry import sdf as sdf_fn
from dexfg_framework.geometry.distance import even_blocks, rows_per_chunk
from dexfg_framework.geometry.transforms import as_transform
from dexfg_framework.hands.description import HandDescription, load_hand_folder
from dexfg_framework.hands.geometry import CollisionShape, build_shapes, sample_surface
from dexfg_framework.hands.urdf import kinematic_xml, make_transform

log = logging.getLogger(__name__)

#: Surface points per link kept for the self-penetration term.
_SELF_POINTS_PER_LINK = 24


@dataclass(frozen=True)
class SurfaceSamples:
    """Hand surface samples in link frames (numpy masters of the tensors)."""

    points: np.ndarray  # (P, 3)
    normals: np.ndarray  # (P, 3)
    link_index: np.ndarray  # (P,) into HandModel.link_names
    segment: np.ndarray  # (P,) canonical segment index, -1 for links mapped to none


def _primitive_sdf(kind: str, p: Tensor, params: Tensor) -> Tensor:
    """(...) signed distance of (..., 3) shape-frame points to a box, sphere, capsule or cylinder
    whose parameters (..., k) broadcast against them (box: half sizes; sphere: radius; capsule and
    cylinder: radius, half length)."""
    if kind == "box":
        return sdf_fn.sdf_box(p, params)
    if kind == "sphere":
        return sdf_fn.sdf_sphere(p, params[..., 0])
    if kind == "capsule":
        return sdf_fn.sdf_capsule(p, params[..., 0], params[..., 1])
    if kind == "cylinder":
        return sdf_fn.sdf_cylinder(p, params[..., 0], params[..., 1])
    raise ValueError(f"not a primitive shape kind: {kind!r}")


def _local_box(shape: CollisionShape) -> np.ndarray:
    """(2, 3) [lo, hi] in the shape's frame holding every point of negative signed distance to it
    (a mesh's: its bounds grown by its grid's interpolation error)."""
    p = np.asarray(shape.params, dtype=np.float64)
    if shape.kind == "box":
        half = p
    elif shape.kind == "sphere":
        half = np.full(3, p[0])
    elif shape.kind == "capsule":
        half = np.array([p[0], p[0], p[1] + p[0]])
    elif shape.kind == "cylinder":
        half = np.array([p[0], p[0], p[1]])
    else:
        b = np.asarray(shape.mesh.bounds, dtype=np.float64)
        return np.stack([b[0] - shape.sdf_error, b[1] + shape.sdf_error])
    return np.stack([-half, half])


class HandModel:
    """A differentiable hand built from a :class:`HandDescription`.

    Args:
        description: a loaded hand folder (see :func:`HandModel.from_folder`).
        seed: seed of the surface sampling (the samples are part of the model).
        surface_points: override ``hand.yaml``'s number of surface samples.
    """

    def __init__(self, description: HandDescription, seed: int = 0, surface_points: int | None = None):
        import pytorch_kinematics as pk  # lazy: its import pulls in much of torch's stack

        self.description = description
        self.spec = description.spec
        self.name = description.name
        #: identifies what the model computes (the hand's files, its surface sampling): key for caches
        self.cache_key = f"{description.spec_hash()[:16]}:{seed}:{surface_points}"
        urdf = description.urdf
        self._xml, self.ignored_urdf_tags = kinematic_xml(description.coupled_urdf_xml())
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            chain = pk.build_chain_from_urdf(self._xml)
        self._chain_master = chain
        self._chains: dict = {}
        self.joint_names: list[str] = list(chain.get_joint_parameter_names())
        self.actuated_joint_names: list[str] = list(description.actuated)
        self.link_names: list[str] = list(urdf.links)
        self._frame_index = np.array([chain.frame_to_idx[n] for n in self.link_names])
        self._link_index = {n: i for i, n in enumerate(self.link_names)}

        J, Ja = len(self.joint_names), len(self.actuated_joint_names)
        jidx = {n: i for i, n in enumerate(self.joint_names)}
        aidx = {n: i for i, n in enumerate(self.actuated_joint_names)}
        M, b = np.zeros((J, Ja)), np.zeros(J)
        for n in self.actuated_joint_names:
            M[jidx[n], aidx[n]] = 1.0
        for c in description.couplings:
            M[jidx[c.follower], aidx[c.leader]] = c.multiplier
            b[jidx[c.follower]] = c.offset
        self._M, self._b = M, b
        self.lower = np.array([urdf.joints[n].lower for n in self.actuated_joint_names])
        self.upper = np.array([urdf.joints[n].upper for n in self.actuated_joint_names])
        self.full_lower = np.array([urdf.joints[n].lower for n in self.joint_names])
        self.full_upper = np.array([urdf.joints[n].upper for n in self.joint_names])

        # palm frame: T_root_palm through fixed joints, then the spec's offset
        pf = self.spec.palm_frame
        T = make_transform(pf.xyz, pf.rpy)
        link = pf.link
        while link != urdf.root:
            j = urdf.joint_above(link)
            T = j.T_parent_child @ T
            link = j.parent
        self.T_root_palm = T

        seg_of_link = np.array([canonical.SEGMENT_INDEX.get(self.spec.segments.get(n, ""), -1)
                                for n in self.link_names])
        self.link_segment = seg_of_link
        self.shapes: list[CollisionShape] = build_shapes(urdf)
        n_surf = surface_points or self.spec.surface_points
        pts, nrm, li = self._drop_buried_samples(*sample_surface(self.shapes, self.link_names, n_surf, seed=seed))
        if len(pts) < 0.97 * n_surf:  # make up for the buried samples with one denser pass
            denser = int(np.ceil(n_surf * n_surf / max(len(pts), 1)))
            pts, nrm, li = self._drop_buried_samples(*sample_surface(self.shapes, self.link_names, denser, seed=seed))
        self.surface = SurfaceSamples(pts, nrm, li, seg_of_link[li])
        rng = np.random.default_rng(seed + 1)
        self_pts = []
        for l_i in np.unique(li):
            members = np.flatnonzero(li == l_i)
            self_pts.append(rng.choice(members, size=min(len(members), _SELF_POINTS_PER_LINK), replace=False))
        self._self_point_index = np.sort(np.concatenate(self_pts))

        # anchors in canonical order, only those this hand has
        by_name = {a.name: a for a in description.anchors.anchors}
        self.anchor_names = [a for a in canonical.ANCHOR_NAMES if a in by_name]
        self._anchor_link = np.array([self._link_index[by_name[a].link] for a in self.anchor_names])
        self._anchor_xyz = np.array([by_name[a].xyz for a in self.anchor_names], dtype=np.float64)
        kp_names, kp_link, kp_xyz = [], [], []
        for f in canonical.FINGERS:
            if f in self.spec.keypoints:
                for which in ("tip", "dip"):
                    p = getattr(self.spec.keypoints[f], which)
                    kp_names.append(f"{f}_{which}")
                    kp_link.append(self._link_index[p.link])
                    kp_xyz.append(p.xyz)
        self.keypoint_names = kp_names
        self._kp_link = np.array(kp_link, dtype=np.int64)
        self._kp_xyz = np.array(kp_xyz, dtype=np.float64).reshape(-1, 3)
        self._build_shape_tables()
        self._cache: dict = {}

    def _drop_buried_samples(self, pts, nrm, li, depth: float = 5e-4):
        """Drop samples buried in another link at the rest pose (where capsules overlap at joints).

        A sample inside another link's geometry can never touch an object; keeping it would
        bias hand-side contact maps. Rest pose: every actuated joint at 0, clamped to its limits.
        """
        q = np.clip(np.zeros(self.doa), self.lower, self.upper)
        th = torch.as_tensor(self._M @ q + self._b)[None]
        with torch.no_grad():
            T = self._chain(torch.float64, torch.device("cpu")).forward_kinematics_tensor(th)[:, 0].numpy()
        T_link = T[self._frame_index]  # (L, 4, 4), root frame
        world = np.einsum("pij,pj->pi", T_link[li, :3, :3], pts) + T_link[li, :3, 3]
        buried = np.zeros(len(pts), dtype=bool)
        for s in self.shapes:
            k = self._link_index[s.link]
            cand = ~buried & (li != k)
            if not cand.any():
                continue
            T_ws = T_link[k] @ s.T_link_shape
            local = (world[cand] - T_ws[:3, 3]) @ T_ws[:3, :3]
            buried[np.flatnonzero(cand)[s.signed_distance_np(local) < -depth]] = True
        return pts[~buried], nrm[~buried], li[~buried]

    # ------------------------------------------------------------------ construction helpers
    @classmethod
    def from_folder(cls, folder: str | Path, **kw) -> HandModel:
        return cls(load_hand_folder(folder), **kw)

    def _build_shape_tables(self) -> None:
        kinds: dict[str, list[int]] = {}
        for i, s in enumerate(self.shapes):
            kinds.setdefault(s.kind, []).append(i)
        self._shape_order = [i for k in ("box", "sphere", "capsule", "cylinder", "mesh") for i in kinds.get(k, [])]
        self._kind_slices = {}
        start = 0
        for k in ("box", "sphere", "capsule", "cylinder", "mesh"):
            n = len(kinds.get(k, []))
            self._kind_slices[k] = (start, start + n)
            start += n
        ordered = [self.shapes[i] for i in self._shape_order]
        self._shape_link = np.array([self._link_index[s.link] for s in ordered], dtype=np.int64)
        self._shape_T = np.stack([s.T_link_shape for s in ordered]) if ordered else np.zeros((0, 4, 4))
        self._shape_params = [s.params for s in ordered]
        self._shape_box = np.array([_local_box(s) for s in ordered]).reshape(-1, 2, 3)
        self._mesh_grids = sdf_fn.SDFGridStack([s.grid for s in ordered if s.kind == "mesh" and s.grid is not None])
        self._self_mask = self._self_collision_mask(len(ordered))

    def _self_collision_mask(self, n_shapes: int) -> np.ndarray:
        """(S_points, shapes) True where a self-collision point may be penalised against a shape."""
        allowed = self.link_collision_allowed()
        point_link = self.surface.link_index[self._self_point_index]
        return allowed[point_link][:, self._shape_link[:n_shapes]]

    def link_collision_allowed(self) -> np.ndarray:
        """(L, L) bool: may links i and j collide (self-collision, and contacts in simulation)?

        Links joined by fixed joints form one rigid body (a link without geometry joins its
        parent's); a body never collides with itself or with the bodies it is jointed to
        (they overlap at the joint by design); hand.yaml's ``self_collision_exclude`` pairs neither.
        """
        urdf = self.description.urdf
        group = list(range(len(self.link_names)))

        def find(i):
            while group[i] != i:
                i = group[i]
            return i
        has_geometry = {s.link for s in self.shapes}
        for j in urdf.joints.values():
            # a link without geometry (a knuckle, a virtual spread link) joins its parent's body
            if j.type == "fixed" or j.child not in has_geometry:
                group[find(self._link_index[j.child])] = find(self._link_index[j.parent])
        body = np.array([find(i) for i in range(len(self.link_names))])
        allowed = body[:, None] != body[None, :]
        for j in urdf.joints.values():
            a, b = body[self._link_index[j.parent]], body[self._link_index[j.child]]
            allowed[np.ix_(body == a, body == b)] = False
            allowed[np.ix_(body == b, body == a)] = False
        for la, lb in self.spec.self_collision_exclude:
            a, b = self._link_index[la], self._link_index[lb]
            allowed[a, b] = allowed[b, a] = False
        return allowed

    def _t(self, dtype: torch.dtype, device: torch.device) -> dict[str, Tensor]:
        key = (dtype, str(device))
        if key not in self._cache:
            def T(x, dt=dtype):
                return torch.as_tensor(np.asarray(x), dtype=dt, device=device)
            c = {
                "M": T(self._M), "b": T(self._b), "lower": T(self.lower), "upper": T(self.upper),
                "T_palm_root": T(np.linalg.inv(self.T_root_palm)),
                "frame_index": T(self._frame_index, torch.long),
                "anchor_link": T(self._anchor_link, torch.long), "anchor_xyz": T(self._anchor_xyz),
                "kp_link": T(self._kp_link, torch.long), "kp_xyz": T(self._kp_xyz),
                "shape_link": T(self._shape_link, torch.long), "shape_T": T(self._shape_T),
                "shape_box": T(self._shape_box),
                "self_idx": T(self._self_point_index, torch.long), "self_mask": T(self._self_mask, torch.bool),
            }
            for kind, (s, e) in self._kind_slices.items():
                if e > s and kind != "mesh":
                    c[f"params_{kind}"] = T(np.stack(self._shape_params[s:e]))
            # block matrices that turn all link poses into all world samples in one matmul:
            # (B, 3, 4L) @ (4L, P) for points (homogeneous), (B, 3, 3L) @ (3L, P) for normals
            L, P, li = len(self.link_names), len(self.surface.points), self.surface.link_index
            pts_block, nrm_block = np.zeros((L, 4, P)), np.zeros((L, 3, P))
            pts_block[li, :3, np.arange(P)] = self.surface.points
            pts_block[li, 3, np.arange(P)] = 1.0
            nrm_block[li, :, np.arange(P)] = self.surface.normals
            c["pts_block"], c["nrm_block"] = T(pts_block.reshape(4 * L, P)), T(nrm_block.reshape(3 * L, P))
            self._cache[key] = c
        return self._cache[key]

    def _chain(self, dtype: torch.dtype, device: torch.device):
        key = (dtype, str(device))
        if key not in self._chains:
            # Chain.to() converts in place: give each (dtype, device) its own copy
            self._chains[key] = copy.deepcopy(self._chain_master).to(dtype=dtype, device=device)
        return self._chains[key]

    # ------------------------------------------------------------------ properties
    @property
    def dof(self) -> int:
        """Number of movable joints."""
        return len(self.joint_names)

    @property
    def doa(self) -> int:
        """Number of actuated (independent) joints."""
        return len(self.actuated_joint_names)

    @property
    def fingers(self) -> list[str]:
        return self.description.fingers

    def limits(self, dtype=torch.float32, device="cpu") -> tuple[Tensor, Tensor]:
        """(Ja,) lower and upper limits of the actuated joints."""
        c = self._t(dtype, torch.device(device))
        return c["lower"], c["upper"]

    # ------------------------------------------------------------------ kinematics
    def _check_q(self, q: Tensor) -> Tensor:
        if q.dim() != 2 or q.shape[1] != self.doa:
            raise DexfgError(f"{self.name}: q must have shape (B, {self.doa}) for the actuated joints "
                             f"{self.actuated_joint_names}, got {tuple(q.shape)}")
        if not torch.isfinite(q).all():
            bad = (~torch.isfinite(q)).nonzero()[0].tolist()
            raise DexfgError(f"{self.name}: q[{bad[0]}, {bad[1]}] (joint {self.actuated_joint_names[bad[1]]!r}) "
                             f"is {q[bad[0], bad[1]].item()}: joint angles must be finite")
        return q

    def full_joint_angles(self, q: Tensor) -> Tensor:
        """(B, Ja) actuated -> (B, J) all movable joints (couplings and mimics applied)."""
        c = self._t(q.dtype, q.device)
        return q @ c["M"].T + c["b"]

    def clamp(self, q: Tensor) -> Tensor:
        """Clamp (B, Ja) actuated joint angles to the limits."""
        c = self._t(q.dtype, q.device)
        return torch.maximum(torch.minimum(q, c["upper"]), c["lower"])

    def actuated_from_dict(self, values: dict[str, float], dtype=torch.float32, device="cpu") -> Tensor:
        """(1, Ja) actuated joints from ``{joint: value}``; joints not named are 0 clamped to limits."""
        unknown = [k for k in values if k not in self.actuated_joint_names]
        if unknown:
            raise DexfgError(f"{self.name}: {unknown} are not actuated joints (actuated: "
                             f"{self.actuated_joint_names})")
        q = torch.tensor([[values.get(n, 0.0) for n in self.actuated_joint_names]], dtype=dtype, device=device)
        return self.clamp(q)

    def from_canonical(self, canonical_angles: dict[str, float], dtype=torch.float32, device="cpu") -> Tensor:
        """(1, Ja) actuated joints from canonical joint angles through the joint map (clamped).

        ``q_robot = scale * q_canonical + offset``; actuated joints with no canonical joint, or
        whose canonical joint is not given, are 0 clamped into their limits.
        """
        unknown = [k for k in canonical_angles if k not in canonical.JOINT_INDEX]
        if unknown:
            raise DexfgError(f"{unknown} are not canonical joints (see dexfg_framework.canonical.JOINTS)")
        values = {}
        for joint, entry in self.spec.joint_map.items():
            if joint in self.actuated_joint_names and entry.canonical in canonical_angles:
                values[joint] = entry.scale * canonical_angles[entry.canonical] + entry.offset
        return self.actuated_from_dict(values, dtype, device)

    def to_canonical(self, q: Tensor) -> dict[str, float]:
        """Canonical joint angles of the first configuration of (B, Ja) ``q`` (joints the hand maps)."""
        full = self.full_joint_angles(q)[0]
        return {e.canonical: float((full[self.joint_names.index(j)] - e.offset) / e.scale)
                for j, e in self.spec.joint_map.items()}

    def forward_kinematics(self, q: Tensor, wrist=None) -> Tensor:
        """World poses of every link.

        Args:
            q: (B, Ja) actuated joint angles, radians (metres for prismatic joints).
            wrist: pose of the hand's palm frame in the world: None (identity), (B, 4, 4),
                (B, 7) ``[x, y, z, qw, qx, qy, qz]`` or ``(position, quaternion_wxyz)``.

        Returns:
            (B, L, 4, 4) ``T_world_link`` in :attr:`link_names` order.
        """
        q = self._check_q(q)
        c = self._t(q.dtype, q.device)
        th = self.full_joint_angles(q)
        T_root_frames = self._chain(q.dtype, q.device).forward_kinematics_tensor(th)  # (F, B, 4, 4)
        T_root_link = T_root_frames.transpose(0, 1)[:, c["frame_index"]]  # (B, L, 4, 4)
        T_world_palm = as_transform(wrist, q.shape[0], q.dtype, q.device)
        T_world_root = T_world_palm @ c["T_palm_root"]
        return T_world_root[:, None] @ T_root_link

    def surface_points(self, T_world_link: Tensor) -> tuple[Tensor, Tensor]:
        """Hand surface samples in the world.

        Returns:
            points (B, P, 3) and unit normals (B, P, 3); labels in :attr:`surface`.
        """
        c = self._t(T_world_link.dtype, T_world_link.device)
        B, L = T_world_link.shape[:2]
        T34 = T_world_link[:, :, :3, :].permute(0, 2, 1, 3)  # (B, 3, L, 4)
        pts = T34.reshape(B, 3, 4 * L) @ c["pts_block"]  # (B, 3, P)
        nrm = T34[..., :3].reshape(B, 3, 3 * L) @ c["nrm_block"]
        # contiguous: torch's point-wise kernels (norm over the last axis above all) are many times
        # slower on the transposed layout, and every caller reduces over the last axis
        return pts.transpose(1, 2).contiguous(), nrm.transpose(1, 2).contiguous()

    def _points_on_links(self, T_world_link: Tensor, link: Tensor, xyz: Tensor) -> Tensor:
        T = T_world_link[:, link]  # (B, K, 4, 4)
        return (T[..., :3, :3] @ xyz[..., None])[..., 0] + T[..., :3, 3]

    def anchors(self, T_world_link: Tensor) -> Tensor:
        """(B, A, 3) anchor positions, in :attr:`anchor_names` order (canonical order, present ones)."""
        c = self._t(T_world_link.dtype, T_world_link.device)
        return self._points_on_links(T_world_link, c["anchor_link"], c["anchor_xyz"])

    def keypoints(self, T_world_link: Tensor) -> Tensor:
        """(B, K, 3) fingertip and DIP keypoints, in :attr:`keypoint_names` order."""
        c = self._t(T_world_link.dtype, T_world_link.device)
        return self._points_on_links(T_world_link, c["kp_link"], c["kp_xyz"])

    # ------------------------------------------------------------------ distances
    def shape_signed_distance(self, T_world_link: Tensor, x: Tensor) -> Tensor:
        """Signed distance of query points to every collision shape.

        Args:
            T_world_link: (B, L, 4, 4); x: (B, N, 3) world points.

        Returns:
            (B, N, S) signed distances, metres, negative inside; shapes in the order of
            :attr:`shape_links`.
        """
        c = self._t(x.dtype, x.device)
        T_world_shape = self._shape_poses(T_world_link)  # (B, S, 4, 4)
        R = T_world_shape[..., :3, :3]
        t = T_world_shape[..., :3, 3]
        # local coordinates of every point in every shape frame, R^T (x - t), as x R - t R: one
        # (B, N, 3) x (B, 3, 3S) product instead of a (B, N, S, 3) difference and a batched 3x3 product
        S = R.shape[1]
        R_cols = R.permute(0, 2, 1, 3).reshape(R.shape[0], 3, 3 * S)  # [b, j, 3s + i] = R[b, s, j, i]
        xR = x @ R_cols  # (B, N, 3S); a batch of 1 on either side broadcasts
        local = xR.reshape(*xR.shape[:2], S, 3) - (t[:, :, None, :] @ R)[:, None, :, 0]  # (B, N, S, 3)
        out = []
        for kind, (s, e) in self._kind_slices.items():
            if e == s:
                continue
            p = local[:, :, s:e]
            out.append(self._mesh_grids(p) if kind == "mesh" else _primitive_sdf(kind, p, c[f"params_{kind}"]))
        return torch.cat(out, -1)

    def _shape_poses(self, T_world_link: Tensor) -> Tensor:
        """(B, L, 4, 4) link poses -> (B, S, 4, 4) world poses of the collision shapes."""
        c = self._t(T_world_link.dtype, T_world_link.device)
        return T_world_link[:, c["shape_link"]] @ c["shape_T"]

    def shape_bounds(self, T_world_link: Tensor) -> Tensor:
        """(B, S, 2, 3) world axis-aligned boxes [lo, hi], one per collision shape (in
        :meth:`shape_signed_distance`'s order), each holding every point of negative distance to its
        shape: a point outside all of them is outside the hand."""
        c = self._t(T_world_link.dtype, T_world_link.device)
        T = self._shape_poses(T_world_link)
        box = c["shape_box"]  # (S, 2, 3) in each shape's frame
        centre = (T[..., :3, :3] @ box.mean(1)[..., None])[..., 0] + T[..., :3, 3]
        half = (T[..., :3, :3].abs() @ ((box[:, 1] - box[:, 0]) / 2)[..., None])[..., 0]
        return torch.stack([centre - half, centre + half], -2)

    @property
    def shape_segments(self) -> np.ndarray:
        """(S,) canonical segment index of each collision shape's link (-1: none), in the order of
        :meth:`shape_signed_distance`'s last axis."""
        return self.link_segment[self._shape_link]

    @property
    def shape_links(self) -> list[str]:
        """Link of each shape, in the order of :meth:`shape_signed_distance`'s last axis."""
        return [self.link_names[i] for i in self._shape_link]

    def signed_distance(self, T_world_link: Tensor, x: Tensor, per_link: bool = False) -> Tensor:
        """Signed distance of (B, N, 3) world points to the hand: (B, N), or (B, N, L) with ``per_link``.

        Links without collision geometry get ``+inf`` in the per-link form.
        """
        needs_grad = torch.is_grad_enabled() and (T_world_link.requires_grad or x.requires_grad)
        if needs_grad and not per_link and self._kind_slices["mesh"][1] == self._kind_slices["mesh"][0]:
            return self._nearest_shape_distance(T_world_link, x)
        reduce = self._per_link_min if per_link else (lambda d: d.min(-1).values)
        if needs_grad:
            return reduce(self.shape_signed_distance(T_world_link, x))
        return self._rows_in_blocks(lambda T, p: reduce(self.shape_signed_distance(T, p)), T_world_link, x)

    def _per_link_min(self, d: Tensor) -> Tensor:
        """(B, N, S) distances to every shape -> (B, N, L) to every link (+inf: no geometry)."""
        c = self._t(d.dtype, d.device)
        out = torch.full((*d.shape[:2], len(self.link_names)), float("inf"), dtype=d.dtype, device=d.device)
        idx = c["shape_link"].expand(*d.shape[:2], -1)
        return out.scatter_reduce(2, idx, d, reduce="amin", include_self=True)

    def nearest_shape(self, T_world_link: Tensor, x: Tensor) -> Tensor:
        """(B, N) index of the shape nearest each of the (B, N, 3) world points (signed distance;
        :meth:`shape_signed_distance`'s order), without autograd, a cache-sized block of rows at a
        time on a CPU (2-3x faster than all B rows' (B, N, S, 3) temporaries at once)."""
        return self._rows_in_blocks(lambda T, p: self.shape_signed_distance(T, p).argmin(-1), T_world_link, x)

    def _rows_in_blocks(self, fn, T_world_link: Tensor, x: Tensor) -> Tensor:
        """``fn(T, x)`` -> (b, n, ...) over blocks of rows and, where one row is larger, of its points
        (each block's (b, n, S, 3) local coordinates fit the cache on a CPU; one block on a GPU),
        without autograd; a batch of 1 on either side broadcasts."""
        B, N = max(T_world_link.shape[0], x.shape[0]), x.shape[1]
        per_point = len(self._shape_link) * 3
        rows = rows_per_chunk(x.device, N * per_point)
        points = N if rows > 1 else rows_per_chunk(x.device, per_point)
        if B == 0 or (rows >= B and points >= N):
            with torch.no_grad():
                return fn(T_world_link, x)
        rows, points = even_blocks(B, rows), even_blocks(N, points)

        def part(v: Tensor, s: int) -> Tensor:
            return v if v.shape[0] == 1 else v[s:s + rows]

        with torch.no_grad():
            return torch.cat([torch.cat([fn(part(T_world_link, s), part(x, s)[:, k:k + points])
                                         for k in range(0, N, points)], 1) for s in range(0, B, rows)])

    def _nearest_shape_distance(self, T_world_link: Tensor, x: Tensor) -> Tensor:
        """(B, N) the hand's signed distance at (B, N, 3) points, differentiated through each point's
        nearest shape only: the same value and gradient as ``shape_signed_distance(...).min(-1)``
        (at an exact tie the gradient goes to one of the tied shapes, as ``min``'s), but the shape is
        found without autograd, so the backward pass is over (B, N) distances, not (B, N, S), where
        it was most of the optimiser's step. Primitive shapes only (a mesh grid is per shape)."""
        nearest = self.nearest_shape(T_world_link.detach(), x.detach())  # (B, N)
        c = self._t(x.dtype, x.device)
        T_world_shape = self._shape_poses(T_world_link)
        B, N = nearest.shape  # a batch of 1 on either side broadcasts, as in shape_signed_distance
        T = torch.gather(T_world_shape.expand(B, -1, -1, -1), 1, nearest[..., None, None].expand(-1, -1, 4, 4))
        R, t = T[..., :3, :3], T[..., :3, 3]  # (B, N, 3, 3), (B, N, 3): each point's nearest shape
        local = ((x.expand(B, -1, -1) - t)[..., None, :] @ R)[..., 0, :].reshape(B * N, 3)  # R^T (x - t)
        near = nearest.reshape(B * N)
        out = local.new_zeros(B * N)
        for kind, (s, e) in self._kind_slices.items():
            if e == s:
                continue
            # each kind's distance at the points whose nearest shape is of that kind only
            on = ((near >= s) & (near < e)).nonzero().squeeze(1)
            if len(on):
                params = c[f"params_{kind}"][near[on] - s]  # (n, k): each point's own shape's
                out = out.index_put((on,), _primitive_sdf(kind, local[on], params))
        return out.reshape(B, N)

    def self_penetration(self, T_world_link: Tensor) -> Tensor:
        """(B,) sum of penetration depths of each link's sampled points into other, non-adjacent links.

        The paper's L_SP before its weight: sum_i sum_{j != i} max(-SDF(P^{M_i} | M_j), 0).
        """
        c = self._t(T_world_link.dtype, T_world_link.device)
        pts, _ = self.surface_points(T_world_link)
        p = pts[:, c["self_idx"]]
        d = self.shape_signed_distance(T_world_link, p)  # (B, S, shapes)
        pen = torch.relu(-d) * c["self_mask"]
        return pen.sum((1, 2))

    # ------------------------------------------------------------------ poses
    def named_pose(self, name: str, dtype=torch.float32, device="cpu") -> Tensor:
        """(1, Ja) a named pose: ``open``, ``closed`` or one defined in hand.yaml's ``poses``.

        Defaults when hand.yaml does not define them: ``open`` is every actuated joint at 0
        (clamped into its limits); ``closed`` drives every joint mapped to a canonical
        ``*_flex`` joint 70 % of the way to its flexion limit.
        """
        if name in self.spec.poses:
            return self.actuated_from_dict(dict(self.spec.poses[name]), dtype, device)
        if name == "open":
            return self.actuated_from_dict({}, dtype, device)
        if name == "closed":
            values = {}
            for j, entry in self.spec.joint_map.items():
                if j in self.actuated_joint_names and entry.canonical.endswith("_flex"):
                    k = self.actuated_joint_names.index(j)
                    limit = self.upper[k] if entry.scale > 0 else self.lower[k]
                    values[j] = 0.7 * limit + 0.3 * float(np.clip(0.0, self.lower[k], self.upper[k]))
            return self.actuated_from_dict(values, dtype, device)
        raise DexfgError(f"{self.name}: no pose {name!r} (have open, closed"
                         f"{''.join(', ' + p for p in self.spec.poses if p not in ('open', 'closed'))})")
