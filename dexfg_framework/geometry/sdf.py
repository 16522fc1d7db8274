"""Signed distances: exact for primitives, exact (chunked) for triangle meshes, and grids.

Sign convention: negative inside, positive outside, metres.
"""
from __future__ import annotations

import numpy as np
import torch
from torch import Tensor


def sdf_box(p: Tensor, half: Tensor) -> Tensor:
    """(..., 3) points in the box frame, (..., 3) half sizes -> (...) signed distance."""
    q = p.abs() - half
    outside = q.clamp_min(0).norm(dim=-1)
    # the same value either way: amax is the faster reduction, max's backward the cheaper one
    inside = (q.max(dim=-1).values if q.requires_grad else q.amax(dim=-1)).clamp_max(0)
    return outside + inside


def sdf_sphere(p: Tensor, radius: Tensor) -> Tensor:
    """(..., 3) points in the sphere frame -> (...) signed distance."""
    return p.norm(dim=-1) - radius


def sdf_capsule(p: Tensor, radius: Tensor, half_length: Tensor) -> Tensor:
    """Capsule along z: the segment z in [-half_length, half_length] swept by ``radius`` (tensors)."""
    z = torch.maximum(torch.minimum(p[..., 2], half_length), -half_length)
    d = p - torch.stack([torch.zeros_like(z), torch.zeros_like(z), z], dim=-1)
    return d.norm(dim=-1) - radius


def sdf_cylinder(p: Tensor, radius: Tensor, half_length: Tensor) -> Tensor:
    """Cylinder along z, centred, total length ``2 * half_length``."""
    dr = p[..., :2].norm(dim=-1) - radius
    dz = p[..., 2].abs() - half_length
    d = torch.stack([dr, dz], dim=-1)
    return d.clamp_min(0).norm(dim=-1) + (d.max(dim=-1).values if d.requires_grad else d.amax(dim=-1)).clamp_max(0)


# ---------------------------------------------------------------- triangle meshes

def mesh_signed_distance(points, vertices, faces) -> np.ndarray:
    """Exact distance of query points to a triangle mesh, signed by the winding number.

    libigl does the work (an AABB tree and a hierarchical exact winding number, about 0.1 s
    for 30k points on a 1k-face mesh here); the winding-number sign stays right for meshes
    with small holes. (libigl's *fast* winding number mode also perturbs the distance by up
    to ~1 %, so it is not used.)

    Args:
        points: (N, 3) query points; vertices: (V, 3); faces: (F, 3) integer.

    Returns:
        (N,) float64 numpy array, metres, negative inside.
    """
    import igl  # lazy: libigl, only for exact distances

    P = np.ascontiguousarray(np.asarray(points, dtype=np.float64).reshape(-1, 3))
    V = np.ascontiguousarray(np.asarray(vertices, dtype=np.float64))
    F = np.ascontiguousarray(np.asarray(faces, dtype=np.int64))
    if len(P) == 0:
        return np.zeros(0)
    d, *_ = igl.signed_distance(P, V, F, sign_type=igl.SIGNED_DISTANCE_TYPE_WINDING_NUMBER)
    return d


# ---------------------------------------------------------------- grids

class SDFGrid:
    """A signed distance sampled on a regular grid, looked up by trilinear interpolation.

    Inside the grid box the error is at most the interpolation error of one cell
    (bounded by ``cell * sqrt(3) / 2`` for a true distance field); outside, the
    value at the nearest box point plus the distance to the box (an upper bound
    that is exact far away).

    Args:
        values: (R, R, R) signed distances at ``lo + i * cell`` (index order x, y, z).
        lo: (3,) grid origin; cell: (3,) spacing, metres.
    """

    def __init__(self, values: np.ndarray, lo: np.ndarray, cell: np.ndarray):
        self.values = np.asarray(values, dtype=np.float64)
        self.lo = np.asarray(lo, dtype=np.float64)
        self.cell = np.asarray(cell, dtype=np.float64)
        self.shape = self.values.shape
        self._cache: dict = {}

    @property
    def hi(self) -> np.ndarray:
        return self.lo + self.cell * (np.array(self.shape) - 1)

    @property
    def max_error(self) -> float:
        """Bound on the interpolation error inside the box, metres."""
        return float(np.linalg.norm(self.cell) / 2)

    @classmethod
    def from_mesh(cls, vertices, faces, resolution: int = 32, margin: float = 0.01) -> SDFGrid:
        """Sample the exact mesh SDF on a ``resolution^3`` grid over the mesh bounds plus ``margin``."""
        v = np.asarray(vertices, dtype=np.float64)
        lo, hi = v.min(0) - margin, v.max(0) + margin
        cell = (hi - lo) / (resolution - 1)
        axes = [lo[i] + cell[i] * np.arange(resolution) for i in range(3)]
        grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
        vals = mesh_signed_distance(grid, v, faces).reshape(resolution, resolution, resolution)
        return cls(vals, lo, cell)

    def _tensors(self, dtype, device):
        key = (dtype, device)
        if key not in self._cache:
            self._cache[key] = (
                torch.as_tensor(self.values, dtype=dtype, device=device),
                torch.as_tensor(self.lo, dtype=dtype, device=device),
                torch.as_tensor(self.cell, dtype=dtype, device=device),
            )
        return self._cache[key]

    def __call__(self, p: Tensor) -> Tensor:
        """(..., 3) points in the grid's frame -> (...) signed distance (differentiable)."""
        vals, lo, cell = self._tensors(p.dtype, p.device)
        p = p.contiguous()  # a transposed layout makes every step below (the norm most) many times slower
        R = torch.tensor(self.shape, device=p.device)
        u = (p - lo) / cell
        uc = torch.maximum(torch.minimum(u, (R - 1).to(p.dtype)), torch.zeros_like(u))
        outside = ((u - uc) * cell).norm(dim=-1)
        i0 = torch.minimum(uc.floor().long(), R - 2)
        f = uc - i0.to(p.dtype)
        # the eight cell corners in one gather from the flat values, corner-major (8, M) so that the
        # interpolation below broadcasts over the leading axis (fast) rather than a short last one
        strides = torch.tensor([self.shape[1] * self.shape[2], self.shape[2], 1], device=p.device)
        corner = torch.tensor([[dx, dy, dz] for dx in (0, 1) for dy in (0, 1) for dz in (0, 1)],
                              device=p.device) @ strides  # (8,), x-major as the grid's order
        base = (i0.reshape(-1, 3) * strides).sum(-1)  # (M,)
        v = vals.reshape(-1)[corner[:, None] + base[None]]  # (8, M)
        fx, fy, fz = f.reshape(-1, 3).T
        vx = v[:4] + fx * (v[4:] - v[:4])  # (4, M): x interpolated, (dy, dz) corners left
        vy = vx[:2] + fy * (vx[2:] - vx[:2])
        out = (vy[0] + fz * (vy[1] - vy[0])).reshape(p.shape[:-1])
        return out + outside


class SDFGridStack:
    """K signed-distance grids of any resolutions looked up together: one gather for all of them.

    The values of every grid are flattened into one tensor; a query point of grid k reads its
    eight cell corners at that grid's offset, so K grids cost one interpolation of a (..., K)
    batch instead of K Python-level calls. Values equal :class:`SDFGrid`'s lookups.

    Args:
        grids: the K grids, in the order of the query's grid axis.
    """

    def __init__(self, grids: list[SDFGrid]):
        self.grids = list(grids)
        shapes = np.array([g.shape for g in self.grids], dtype=np.int64).reshape(-1, 3)
        sizes = shapes.prod(1)
        self._offset = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
        self._strides = np.stack([shapes[:, 1] * shapes[:, 2], shapes[:, 2], np.ones(len(shapes), np.int64)], 1)
        corners = np.array([[dx, dy, dz] for dx in (0, 1) for dy in (0, 1) for dz in (0, 1)], dtype=np.int64)
        self._corner_offset = corners @ self._strides.T  # (8, K)
        self._shapes = shapes
        self._cache: dict = {}

    def __len__(self) -> int:
        return len(self.grids)

    def _tensors(self, dtype, device):
        key = (dtype, str(device))
        if key not in self._cache:
            flat = np.concatenate([g.values.reshape(-1) for g in self.grids]) if self.grids else np.zeros(0)
            def T(x, dt=dtype):
                return torch.as_tensor(np.asarray(x), dtype=dt, device=device)
            self._cache[key] = {
                "values": T(flat), "lo": T([g.lo for g in self.grids]).reshape(-1, 3),
                "cell": T([g.cell for g in self.grids]).reshape(-1, 3),
                "zero": T(np.zeros((len(self.grids), 3))), "top": T(self._shapes - 1),
                "offset": T(self._offset, torch.long),
                "strides": T(self._strides, torch.long), "corners": T(self._corner_offset.T, torch.long),
            }
        return self._cache[key]

    def __call__(self, p: Tensor) -> Tensor:
        """(..., K, 3) points, each in its grid's frame -> (..., K) signed distances (differentiable)."""
        return _StackLookup.apply(p, self._tensors(p.dtype, p.device))

    def at(self, p: Tensor, which: Tensor) -> Tensor:
        """(B, N, 3) points, row b in grid ``which[b]``'s frame ((B,) long) -> (B, N) signed distances
        (differentiable): one lookup for rows of different grids (a batch over several objects)."""
        c = self._tensors(p.dtype, p.device)
        B, N = p.shape[:2]
        per_point = {k: (v[which][:, None].expand(B, N, *v.shape[1:]).reshape(B * N, 1, *v.shape[1:])
                         if k != "values" else v) for k, v in c.items()}
        per_point["per_point"] = True
        return _StackLookup.apply(p.reshape(B * N, 1, 3), per_point).reshape(B, N)


#: Point-grid pairs looked up per chunk: small enough that the temporaries stay in cache.
_LOOKUP_CHUNK = 1 << 18


class _StackLookup(torch.autograd.Function):
    """Trilinear lookup in an :class:`SDFGridStack` with its gradient computed in the same pass.

    Autograd through the eight-corner gather would keep several (..., K, 8) tensors per call;
    the analytic gradient keeps one (..., K, 3).
    """

    @staticmethod
    def forward(ctx, p: Tensor, c: dict) -> Tensor:
        want_grad = ctx.needs_input_grad[0]
        flat = p.reshape(-1, *p.shape[-2:])  # (M, K, 3)
        step = max(1, _LOOKUP_CHUNK // max(1, p.shape[-2]))
        if c.get("per_point"):  # each point its own grid's parameters (SDFGridStack.at): chunk them too
            parts = [_stack_lookup(flat[i:i + step], {k: (v if k in ("values", "per_point") else v[i:i + step])
                                                      for k, v in c.items()}, want_grad)
                     for i in range(0, len(flat), step)]
        else:
            parts = [_stack_lookup(flat[i:i + step], c, want_grad) for i in range(0, len(flat), step)]
        value = torch.cat([v for v, _ in parts]).reshape(p.shape[:-1])
        if want_grad:
            ctx.save_for_backward(torch.cat([g for _, g in parts if g is not None]).reshape(p.shape))
        return value

    @staticmethod
    def backward(ctx, g: Tensor):
        (grad,) = ctx.saved_tensors
        return g[..., None] * grad, None


def _stack_lookup(p: Tensor, c: dict, want_grad: bool) -> tuple[Tensor, Tensor | None]:
    """One chunk of :class:`_StackLookup`: (..., K, 3) points -> (..., K) values, (..., K, 3) gradients."""
    u = (p - c["lo"]) / c["cell"]
    uc = torch.clamp(u, min=c["zero"], max=c["top"])
    off = (u - uc) * c["cell"]  # (..., K, 3) from the grid box to the point, 0 inside
    outside = off.norm(dim=-1)
    i0 = torch.minimum(uc.floor(), c["top"] - 1)  # lower cell corner (float); the top face uses the last cell
    f = uc - i0  # (..., K, 3) position inside the cell
    base = c["offset"] + (i0.long() * c["strides"]).sum(-1)  # (..., K)
    v = c["values"][base[..., None] + c["corners"]].unflatten(-1, (2, 2, 2))  # (..., K, x, y, z)
    fx, fy, fz = f[..., 0], f[..., 1, None], f[..., 2, None, None]
    vz = torch.lerp(v[..., 0], v[..., 1], fz)  # (..., K, x, y)
    vy = torch.lerp(vz[..., 0], vz[..., 1], fy)  # (..., K, x)
    value = torch.lerp(vy[..., 0], vy[..., 1], fx)
    grad = None
    if want_grad:
        dvz = v[..., 1] - v[..., 0]  # (..., K, x, y)
        dvz_y = torch.lerp(dvz[..., 0], dvz[..., 1], fy)  # (..., K, x)
        dz = torch.lerp(dvz_y[..., 0], dvz_y[..., 1], fx)
        dy = torch.lerp(vz[..., 0, 1] - vz[..., 0, 0], vz[..., 1, 1] - vz[..., 1, 0], fx)
        dx = vy[..., 1] - vy[..., 0]
        grad = torch.stack([dx, dy, dz], -1) / c["cell"]
        # clamped axes carry no interpolation gradient, only the distance to the box's
        grad = torch.where(off == 0, grad, off / outside.clamp_min(1e-12)[..., None])
    return value + outside, grad
