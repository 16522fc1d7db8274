"""A demonstrator hand in one pose: the geometry contact extraction needs, from a HandModel or a mesh."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch
import trimesh

from dexfg_framework import canonical
from dexfg_framework.errors import SpecError
from dexfg_framework.geometry.sdf import mesh_signed_distance
from dexfg_framework.hands.render import hand_triangles

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel


@dataclass
class PosedHand:
    """Hand surface samples with segment labels, anchors and a signed distance, in the object frame.

    Attributes:
        points, normals: (P, 3) surface samples; segment: (P,) canonical segment index (-1: none).
        anchors: (A, 3); anchor_names: their canonical names.
    """

    points: np.ndarray
    normals: np.ndarray
    segment: np.ndarray
    anchors: np.ndarray
    anchor_names: list[str]
    signed_distance: Callable[[np.ndarray], np.ndarray]
    label: str = ""
    triangles: np.ndarray | None = None  # (F, 3, 3) for pictures
    triangle_segment: np.ndarray | None = None

    @classmethod
    def from_model(cls, model: HandModel, q: torch.Tensor, wrist) -> PosedHand:
        """A HandModel in configuration ``q`` (1, Ja) with palm-frame pose ``wrist``, float64."""
        q = q.double()
        with torch.no_grad():
            T = model.forward_kinematics(q, wrist)
            pts, nrm = model.surface_points(T)
            anchors = model.anchors(T)[0].numpy()

        def sdf(x: np.ndarray) -> np.ndarray:
            with torch.no_grad():
                return model.signed_distance(T, torch.as_tensor(x, dtype=torch.float64)[None])[0].numpy()


        tris, _, tri_seg = hand_triangles(model, q, wrist)
        return cls(pts[0].numpy(), nrm[0].numpy(), model.surface.segment.copy(), anchors, list(model.anchor_names),
                   sdf, model.name, tris, tri_seg)

    @classmethod
    def from_mesh_file(cls, path: Path | str, n_points: int = 3000, seed: int = 0) -> PosedHand:
        """A captured hand mesh (``.npz``: vertices, faces, vertex_segment, anchors), e.g. from MANO."""
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as z:
                data = {k: z[k] for k in z.files}
        except (OSError, ValueError) as e:
            raise SpecError(f"{path}: cannot read hand mesh (.npz without pickles expected): {e}") from None
        for key, shape in (("vertices", "(V, 3)"), ("faces", "(F, 3)"), ("vertex_segment", "(V,)"),
                           ("anchors", "(41, 3)")):
            if key not in data:
                raise SpecError(f"{path}: field {key!r} {shape} is missing (has {sorted(data)})")
        V, F, seg, anc = (data[k] for k in ("vertices", "faces", "vertex_segment", "anchors"))
        if V.ndim != 2 or V.shape[1] != 3 or not np.isfinite(V).all():
            raise SpecError(f"{path}: vertices must be finite (V, 3), got shape {V.shape}")
        if seg.shape != (len(V),) or seg.min() < -1 or seg.max() >= len(canonical.SEGMENTS):
            raise SpecError(f"{path}: vertex_segment must be (V,) = ({len(V)},) indices in -1..16, got shape "
                            f"{seg.shape}, range {seg.min()}..{seg.max()}")
        if anc.shape != (len(canonical.ANCHOR_NAMES), 3):
            raise SpecError(f"{path}: anchors must be (41, 3) in canonical order (NaN rows for missing), got "
                            f"{anc.shape}")

        mesh = trimesh.Trimesh(V, F, process=False)
        rng = np.random.default_rng(seed)
        fi = rng.choice(len(F), size=n_points, p=mesh.area_faces / mesh.area)
        uv = rng.random((n_points, 2))
        flip = uv.sum(1) > 1
        uv[flip] = 1 - uv[flip]
        w = np.stack([1 - uv.sum(1), uv[:, 0], uv[:, 1]], 1)
        tri = mesh.triangles[fi]
        pts = (w[:, :, None] * tri).sum(1)
        corner = F[fi, w.argmax(1)]  # the segment of the nearest corner
        have = np.isfinite(anc).all(1)
        names = [n for n, h in zip(canonical.ANCHOR_NAMES, have) if h]
        tri_seg = seg[F].max(1)

        def sdf(x):
            return mesh_signed_distance(x, V, F)

        return cls(pts, mesh.face_normals[fi], seg[corner], anc[have], names, sdf, path.stem, mesh.triangles, tri_seg)

