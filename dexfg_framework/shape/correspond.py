"""Dense correspondence through the category template, and contact diffusion.

A point ``x`` of instance ``i`` maps to template space as ``u = W(x, c_i)``; going back to an
instance ``j`` means finding the point of ``j``'s surface whose warp lands nearest ``u`` (dense
surface samples, then a few steps of local refinement on the surface). Contact diffusion
(the paper's step 4) carries every per-point field of a demonstration's contact maps (contact
value, knuckle-level segment label, anchor label and distance) from the template instance to
another instance this way.

Size: the model's codes carry size, so it cannot represent an object much smaller or larger than
every training instance (a mini hammer half the template's length fits as the head end of a long
one, and the demonstration's handle contact finds no counterpart). Such an object (a mesh from a
file whose diagonal is outside the training instances' range) is taken into the shape space by the
uniform scale about the category origin that brings its diagonal to the range's nearer end, for
the correspondence only: the points it returns are on the object at its own size.
"""
from __future__ import annotations

import hashlib
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
import torch
from scipy.spatial import cKDTree
import trimesh

from dexfg_framework.cache import cached_arrays, content_key
from dexfg_framework.shape.infer import infer_code_for_mesh, trained_config
from dexfg_framework.shape.model import ShapeModel, category_shape_model

if TYPE_CHECKING:
    from dexfg_framework.contact.extract import ContactMaps
    from dexfg_framework.objects.category import Category
    from dexfg_framework.objects.mesh import ObjectMesh


def category_size_range(category: Category) -> tuple[float, float]:
    """(smallest, largest) bounding-box diagonal of a category's training instances, metres."""
    d = [category.instance(i).diagonal for i in category.train_indices] or [category.instance(0).diagonal]
    return min(d), max(d)


def shape_scale(diagonal: float, size_range: tuple[float, float] | None) -> float:
    """The factor that brings an object of bounding-box ``diagonal`` (metres) into a shape model's
    ``size_range`` of diagonals: 1 inside it, else (nearer end) / diagonal."""
    if size_range is None:
        return 1.0
    lo, hi = size_range
    return float(min(max(diagonal, lo), hi) / diagonal)


class Correspondence:
    """Correspondence between instances of one category through a trained :class:`ShapeModel`.

    Codes of training instances come from the model; any other instance (a test instance, a
    mesh from a file already in the category frame) gets one inferred once and kept, on the object
    scaled into the shape space: by its own ``shape_scale`` (found when it was placed), else by
    :func:`shape_scale` into ``size_range`` (the training instances' diagonals; None: never scaled).
    """

    def __init__(self, model: ShapeModel, n_candidates: int = 30_000, infer_steps: int = 400, seed: int = 0,
                 template=None, size_range: tuple[float, float] | None = None):
        self.model = model.eval()
        # the template instance (an ObjectMesh): box and registration warp priors lay new shapes onto it
        self.template = template
        self.n_candidates = n_candidates
        self.infer_steps = infer_steps
        self.seed = seed
        self.size_range = size_range
        self._codes: dict[str, torch.Tensor] = {}
        self._scales: dict[str, float] = {}  # object name -> its shape scale (inferred codes only)
        self._surface: dict[str, tuple[np.ndarray, np.ndarray, cKDTree]] = {}

    @classmethod
    def for_category(cls, category: Category, **kw) -> Correspondence:
        model = category_shape_model(category)
        kw.setdefault("template", category.instance(0))
        kw.setdefault("size_range", category_size_range(category))
        return cls(model, **kw)

    def remember_code(self, name: str, code: torch.Tensor) -> None:
        """Use ``code`` for the object called ``name`` (a shape whose code is already known, such as a
        completion's) instead of inferring one."""
        self._codes[name] = code.detach()
        self._scales.pop(name, None)
        self._surface.pop(name, None)

    def code(self, obj: ObjectMesh) -> torch.Tensor:
        """(latent,) the code of an ObjectMesh: its training code, or one inferred from its SDF."""
        if obj.name in self._codes:
            return self._codes[obj.name]
        if obj.index >= 0 and obj.name in self.model.instances:  # a registered training instance, not a file of that name
            c = self.model.codes[self.model.instances.index(obj.name)].detach()
        else:
            self._scales[obj.name] = (shape_scale(obj.diagonal, self.size_range) if obj.shape_scale is None
                                      else obj.shape_scale)
            c = self._inferred_code(obj.scaled(self._scales[obj.name]))
        self._codes[obj.name] = c
        return c

    def scale_of(self, obj: ObjectMesh) -> float:
        """The factor ``obj``'s points are multiplied by before the warp (:func:`shape_scale`; 1 for
        training instances and given codes)."""
        self.code(obj)
        return self._scales.get(obj.name, 1.0)

    def _inferred_code(self, obj) -> torch.Tensor:
        """Infer ``obj``'s code (deterministic under the seed), memoised on disk (DEXFG_CACHE/codes)
        by the mesh's content and the model (its weights and training settings), the steps and the
        seed: not by the object's name or category, so the same mesh under another category that
        shares the model (an ``extends:`` package) is not inferred again. The template instance is
        the model's own (instance 0 of the category it was trained on), so it is not in the key."""

        h = hashlib.sha256()
        for t in self.model.state_dict().values():
            h.update(t.detach().cpu().contiguous().numpy().tobytes())
        # the warp prior's settings are read from the file's metadata, not its tensors
        key = content_key([obj.mesh], f"{self.infer_steps},{self.seed},{self.template is not None},"
                                      f"{trained_config(self.model)},v3", h)

        def build():
            code = infer_code_for_mesh(self.model, obj, steps=self.infer_steps, seed=self.seed, template=self.template)
            return {"code": code.detach().numpy()}

        return torch.as_tensor(cached_arrays("codes", key, build)["code"])

    def to_template(self, obj: ObjectMesh, points: np.ndarray) -> np.ndarray:
        """(N, 3) surface points of ``obj`` (metres) -> (N, 3) template-space points (normalised units)."""
        code = self.code(obj)
        x = torch.as_tensor(np.asarray(points) * self.scale_of(obj), dtype=torch.float32)
        with torch.no_grad():
            return self.model.to_template(x, code).numpy()

    def _candidates(self, obj):
        if obj.name not in self._surface:
            pts, _ = obj.sample_surface(self.n_candidates, seed=self.seed + 101)
            u = self.to_template(obj, pts)
            self._surface[obj.name] = (pts, u, cKDTree(u))
        return self._surface[obj.name]

    def from_template(self, obj: ObjectMesh, u: np.ndarray, refine_steps: int = 30) -> np.ndarray:
        """(N, 3) template-space points -> (N, 3) points on ``obj``'s surface that warp onto them."""
        pts, _, tree = self._candidates(obj)
        _, nn = tree.query(np.asarray(u))
        x = pts[nn]
        if refine_steps:
            x = self._refine(obj, x, np.asarray(u), refine_steps)
        return x

    def _refine(self, obj, x: np.ndarray, u: np.ndarray, steps: int) -> np.ndarray:
        """Move ``x`` along ``obj``'s surface to bring W(x) closer to ``u`` (projected gradient)."""
        code = self.code(obj)
        k = self.scale_of(obj)
        target = torch.as_tensor(u, dtype=torch.float32)
        xt = torch.as_tensor(x, dtype=torch.float32)
        step = 0.002  # metres per iteration at most
        best = xt.clone()

        def warped(p):
            return self.model.to_template(p * k, code)

        with torch.no_grad():
            best_err = (warped(xt) - target).norm(dim=-1)
        for _ in range(steps):
            xt = xt.detach().requires_grad_()
            err = (warped(xt) - target).norm(dim=-1)
            (g,) = torch.autograd.grad(err.sum(), xt)
            with torch.no_grad():
                better = err < best_err
                best[better], best_err[better] = xt[better], err[better]
                n = g.norm(dim=-1, keepdim=True).clamp_min(1e-9)
                move = g / n * torch.minimum(err[:, None] * self.model.scale / k, torch.full_like(n, step))
                moved = (xt - move).numpy()
            xt = torch.as_tensor(trimesh.proximity.closest_point(obj.mesh, moved)[0], dtype=torch.float32)
        with torch.no_grad():
            err = (warped(xt) - target).norm(dim=-1)
            better = err < best_err
            best[better] = xt[better]
        return best.numpy().astype(np.float64)

    def map_points(self, src: ObjectMesh, points: np.ndarray, dst: ObjectMesh, refine_steps: int = 30) -> np.ndarray:
        """(N, 3) points of instance ``src`` -> (N, 3) corresponding points on instance ``dst``."""
        return self.from_template(dst, self.to_template(src, points), refine_steps)

    def nearest_source(self, src: ObjectMesh, src_points: np.ndarray, dst: ObjectMesh, dst_points: np.ndarray) -> np.ndarray:
        """(M,) for each of ``dst_points`` the index of the corresponding one of ``src_points``."""
        u_src = self.to_template(src, src_points)
        u_dst = self.to_template(dst, dst_points)
        return cKDTree(u_src).query(u_dst)[1]


def diffuse_contact(maps: ContactMaps, src: ObjectMesh, dst: ObjectMesh, corr: Correspondence, n_points: int | None = None, seed: int = 0):
    """Carry ContactMaps made on ``src`` over to instance ``dst`` of the same category.

    ``dst`` is sampled like the source (``n_points`` surface points, default the source's
    count); each sample takes the contact value, distance, segment and anchor labels of the
    source point that corresponds to it through the template. Hand-side fields are kept as
    they are (they describe the demonstrating hand, not the object).
    """
    n = n_points or len(maps.object_points)
    pts, nrm = dst.sample_surface(n, seed)
    idx = corr.nearest_source(src, maps.object_points, dst, pts)
    return replace(maps, object_points=pts, object_normals=nrm, object_distance=maps.object_distance[idx],
                   object_contact=maps.object_contact[idx], object_in_contact=maps.object_in_contact[idx],
                   object_segment=maps.object_segment[idx], object_anchor=maps.object_anchor[idx],
                   object_anchor_distance=maps.object_anchor_distance[idx],
                   object_faces_hand=None if maps.object_faces_hand is None else maps.object_faces_hand[idx])
