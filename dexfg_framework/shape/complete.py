"""Shape completion from a single-view cloud: the category shape model fitted in pose and code.

The paper's Object Reconstruction. The observed points ``P`` (camera frame: the camera at the
origin looking along +z) are explained by an instance of the category, ``SDF(. | c)`` of the
trained shape model with the network fixed, placed in the camera frame by a similarity
``x_cam = s R x + T``. After an ICP initialisation against the category template (point-to-plane,
from several rotations; the results ranked by how the template so placed would look to the
camera), code ``c`` and state ``[s, R, T]`` are optimised with Adam on

    L_OSE = w_sdf L_sdf + w_normal L_normal + w_pc L_pc

* ``L_sdf``: mean |SDF| at the observed points (they lie on the surface);
* ``L_pc``: chamfer distance between the observed points and the points the current shape shows
  the camera, found by sphere tracing the implicit surface along camera rays over (and around) the
  observed region, the last step kept differentiable so the rendered points move with code and pose;
* ``L_normal``: 1 - cosine between the rendered surface normals and the observed normals (PCA of
  each observed point's neighbours, turned towards the camera) at the nearest observed point;

all in the shape model's normalised units. Where this departs from the paper (weights 5, 1, 10 on
squared chamfer distances), and why, measured on the built-in categories: the chamfer terms are
plain distances (squared ones in normalised units are ~1e-4 and left the shape free to grow past
the cloud), only the observed-to-rendered direction is truncated (a flying pixel may be far from
any surface; a rendered point far from every observation is surface the camera would have seen),
``w_normal`` is 0.2 (at 1 the noisy normals of the cloud's edges pulled the shape to grow), a
free-space term pushes the shape off rays where the camera saw nothing (the cloud holds one
segmented object), and weak priors keep the code within the training codes' spread and the scale
near 1. The result is meshed by marching cubes (scikit-image) on a grid over the model's normalised
cube and placed in the observation's frame: a watertight mesh.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import torch
import trimesh
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from dexfg_framework.errors import DexfgError
from dexfg_framework.geometry.transforms import axis_angle_to_matrix, rotation_angle
from dexfg_framework.shape.model import ShapeModel


@dataclass(frozen=True)
class CompletionConfig:
    iterations: int = 300  # the paper's
    w_sdf: float = 5.0
    w_normal: float = 0.2
    w_pc: float = 10.0
    w_code: float = 5e-3  # mean square of the code in units of the training codes' spread per dimension
    w_scale: float = 1e-2  # (log s)^2: the code already carries size
    lr_code: float = 1e-3  # the training codes spread ~0.04 per dimension
    lr_rotation: float = 2e-3  # rad
    lr_translation: float = 5e-4  # m
    lr_scale: float = 2e-3
    pc_truncation: float = 0.1  # normalised units (1-4 cm): observed-to-rendered distances are cut off here
    rays: int = 40  # rendered rays per side of the observed region
    ray_padding: float = 0.5  # the rays reach this much of the region's size beyond it on every side
    trace_steps: int = 24  # sphere-tracing steps of a full trace
    retrace_every: int = 4  # a full trace every this many iterations ...
    warm_steps: int = 3  # ... and in between this many steps from the last hits
    normal_batch: int = 256  # rendered points whose normal is compared per iteration
    free_depth: float = 0.02  # normalised units: how far behind a hit on a free ray the shape is pushed out
    hit_tolerance: float = 0.005  # normalised units: |SDF| below this ends a trace on the surface
    observed_batch: int = 1024  # observed points per step (all when fewer)
    normal_neighbours: int = 32  # a wide neighbourhood: depth noise makes small ones' normals noisy
    icp_starts: int = 48  # rotations tried by the ICP initialisation
    icp_points: int = 1500  # observed points the ICP fits (a seeded subset of larger clouds)
    icp_iterations: int = 25
    icp_keep: float = 0.9  # fraction of the closest pairs each ICP step fits (trims outliers)
    hypotheses: int = 3  # ICP results given a short fit each; the best one is optimised in full
    hypothesis_iterations: int = 40
    grid: int = 64  # the coarse lattice over the normalised cube that finds the shape before meshing
    mesh_cells: int = 256  # cubic cells along the longest side of the lattice the mesh is made on
    seed: int = 0


@dataclass
class Completion:
    """A completed shape. ``mesh`` in the observation's (camera) frame, metres; ``code`` (latent,);
    ``pose`` (4, 4) the similarity canonical -> camera (scale in its rotation part) and ``scale`` s;
    ``history`` the loss per iteration; ``seconds`` per stage."""

    mesh: trimesh.Trimesh
    code: torch.Tensor
    pose: np.ndarray
    scale: float
    history: list[float] = field(default_factory=list)
    seconds: dict[str, float] = field(default_factory=dict)
    icp_score: float = 0.0  # the chosen ICP start's view score (m^2; see icp_hypotheses)


def estimate_normals(points: np.ndarray, k: int = 16) -> np.ndarray:
    """(N, 3) unit normals of a camera-frame cloud: the smallest principal axis of each point's ``k``
    neighbours, turned towards the camera at the origin."""
    k = min(k, len(points))
    _, idx = cKDTree(points).query(points, k)
    nb = points[idx] - points[idx].mean(1, keepdims=True)
    _, vecs = np.linalg.eigh(np.einsum("nki,nkj->nij", nb, nb))
    n = vecs[:, :, 0]
    n[np.einsum("ij,ij->i", n, -points) < 0] *= -1
    return n


def _start_rotations(n: int, seed: int) -> np.ndarray:
    """(n, 3, 3): the 24 rotations of the cube, then seeded uniform rotations."""
    cube = [R for R in Rotation.create_group("O").as_matrix()]
    extra = max(0, n - len(cube))
    if extra:
        cube += list(Rotation.random(extra, random_state=seed).as_matrix())
    return np.stack(cube[:n])


def icp_hypotheses(observed: np.ndarray, template: trimesh.Trimesh, cfg: CompletionConfig
                   ) -> list[tuple[float, np.ndarray]]:
    """Rigid ICP of the (N, 3) observed cloud into the template mesh (canonical frame, metres) from
    ``icp_starts`` rotations, each start centred on the template.

    Matching a partial cloud into a full template cannot tell the sides the camera does not see,
    so the results are ranked by how the template, placed so, would look to the camera: the
    truncated chamfer distance between its ray-cast view and the observed points. Returns (view
    score, (4, 4) template -> camera pose) for the best ``hypotheses`` distinct results, best first."""
    samples, faces = trimesh.sample.sample_surface(template, 4000, seed=cfg.seed)
    sample_normals = template.face_normals[faces]
    tree = cKDTree(samples)
    obs_tree = cKDTree(observed)
    dirs = _view_rays(observed, cfg.rays, cfg.ray_padding)
    if len(observed) > cfg.icp_points:  # an even subset is as good for the fit, and much cheaper
        observed = observed[np.random.default_rng(cfg.seed).choice(len(observed), cfg.icp_points, replace=False)]
    c_obs, c_tpl = observed.mean(0), samples.mean(0)
    results = []
    for R0 in _start_rotations(cfg.icp_starts, cfg.seed):
        R, t = R0, c_tpl - R0 @ c_obs  # observed -> template
        for _ in range(cfg.icp_iterations):
            moved = observed @ R.T + t
            d, j = tree.query(moved)
            keep = d <= np.quantile(d, cfg.icp_keep)
            R, t = _point_to_plane_step(moved[keep], samples[j[keep]], sample_normals[j[keep]], R, t)
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R.T, -R.T @ t  # template -> camera
        placed = template.copy()
        placed.apply_transform(T)
        seen, _, _ = placed.ray.intersects_location(np.zeros_like(dirs), dirs, multiple_hits=False)
        cut = 0.15 * float(np.linalg.norm(template.extents))
        if len(seen) == 0:
            continue
        score = (np.minimum(obs_tree.query(seen)[0], cut) ** 2).mean() + \
            (np.minimum(cKDTree(seen).query(observed)[0], cut) ** 2).mean()
        results.append((float(score), T))
    results.sort(key=lambda r: r[0])
    distinct: list[tuple[float, np.ndarray]] = []
    for score, T in results:
        if all(float(rotation_angle(torch.as_tensor(T[:3, :3]), torch.as_tensor(U[:3, :3]), eps=0.0))
               > math.radians(20) for _, U in distinct):
            distinct.append((score, T))
        if len(distinct) == cfg.hypotheses:
            break
    if not distinct:
        raise DexfgError("shape completion: no ICP start placed the template in the camera's view")
    return distinct


def _view_rays(points: np.ndarray, n: int, pad: float) -> np.ndarray:
    """(n*n, 3) unit camera rays over the image region of a camera-frame cloud, widened by ``pad``
    times its size on every side (so a shape reaching beyond what was seen is seen to)."""
    uv = points[:, :2] / points[:, 2:3]
    lo, hi = uv.min(0), uv.max(0)
    width = pad * float((hi - lo).max())
    gu, gv = np.meshgrid(np.linspace(lo[0] - width, hi[0] + width, n),
                         np.linspace(lo[1] - width, hi[1] + width, n), indexing="ij")
    d = np.stack([gu.ravel(), gv.ravel(), np.ones(n * n)], 1)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def _point_to_plane_step(moved: np.ndarray, target: np.ndarray, normals: np.ndarray, R: np.ndarray,
                         t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One Gauss-Newton step of point-to-plane ICP: the small rotation w and shift v minimising
    sum(((moved + w x moved + v - target) . n)^2), composed onto (R, t). Point-to-plane converges
    in a few steps where point-to-point crawls (along a handle, a cylinder's axis)."""
    A = np.concatenate([np.cross(moved, normals), normals], axis=1)  # (K, 6)
    b = np.einsum("ij,ij->i", target - moved, normals)
    x, *_ = np.linalg.lstsq(A.T @ A + 1e-9 * np.eye(6), A.T @ b, rcond=None)
    dR = Rotation.from_rotvec(x[:3]).as_matrix()
    return dR @ R, dR @ t + x[3:]


class _PlacedShape(torch.nn.Module):
    """The shape model's instance ``code`` placed in the camera frame by ``s R x + T``; everything in
    normalised units (camera coordinates divided by the model's scale)."""

    def __init__(self, model: ShapeModel, code: torch.Tensor, pose: np.ndarray):
        super().__init__()
        dtype, dev = code.dtype, code.device
        self.model = model
        self.code = torch.nn.Parameter(code.clone())
        self.R0 = torch.as_tensor(pose[:3, :3], dtype=dtype, device=dev)
        self.rotation = torch.nn.Parameter(torch.zeros(3, dtype=dtype, device=dev))
        self.translation = torch.nn.Parameter(torch.as_tensor(pose[:3, 3] / model.scale, dtype=dtype, device=dev))
        self.log_scale = torch.nn.Parameter(torch.zeros((), dtype=dtype, device=dev))

    def rotation_matrix(self) -> torch.Tensor:
        return self.R0 @ axis_angle_to_matrix(self.rotation[None])[0]

    def to_canonical(self, y: torch.Tensor) -> torch.Tensor:
        """(N, 3) normalised camera-frame points -> (N, 3) normalised canonical points."""
        return ((y - self.translation) @ self.rotation_matrix()) / self.log_scale.exp()

    def sdf(self, y: torch.Tensor) -> torch.Tensor:
        """(N, 3) normalised camera-frame points -> (N,) normalised signed distance (camera units)."""
        x = self.to_canonical(y)
        return self.model.template(self.model.warp(x, self.code.expand(len(x), -1))) * self.log_scale.exp()

    def pose_matrix(self) -> np.ndarray:
        """(4, 4) canonical metres -> camera metres (the scale in the rotation block)."""
        T = np.eye(4)
        with torch.no_grad():
            T[:3, :3] = (self.rotation_matrix() * self.log_scale.exp()).cpu().double().numpy()
            T[:3, 3] = (self.translation * self.model.scale).cpu().double().numpy()
        return T


def render_points(shape: _PlacedShape, dirs: torch.Tensor, steps: int, tolerance: float,
                  start: torch.Tensor | None = None, margin: float = 0.05, only_hits: bool = False
                  ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Sphere-trace (R, 3) unit rays from the camera (normalised units) through the ball the shape
    model is defined in (radius ``s`` around the placed origin).

    ``start`` (R,): where each ray hit last time (inf: it missed), to start ``margin`` before it (a
    warm start: code and pose move little between steps); with ``only_hits`` only those rays are
    traced (the others count as misses until the next full trace). Returns (H, 3) surface points of
    the rays that hit, differentiable in code and pose (the last step taken with gradients), (H,)
    which rays they are, and (R,) the new ``start``."""
    with torch.no_grad():
        centre, radius = shape.translation, shape.log_scale.exp()
        along = dirs @ centre  # ray-ball intersection: t = along -+ sqrt(along^2 - |c|^2 + r^2)
        disc = along ** 2 - centre @ centre + radius ** 2
        root = disc.clamp_min(0).sqrt()
        t, far = along - root, along + root
        traced = disc > 0  # rays that pass through the ball
        if start is not None:
            known = torch.isfinite(start)
            t = torch.maximum(t, torch.where(known, start - margin, t))
            if only_hits:
                traced &= known
        active = torch.nonzero(traced)[:, 0]
        d = torch.full_like(t, float("inf"))
        for _ in range(steps):
            if len(active) == 0:
                break
            step = shape.sdf(t[active, None] * dirs[active])
            d[active] = step
            t[active] = t[active] + step
            # a ray stops on the surface or once it leaves the ball; only the others march on
            active = active[(step.abs() >= tolerance) & (t[active] < far[active])]
        hit = (d.abs() < tolerance) & (t < far)
        new_start = torch.where(hit, t, torch.full_like(t, float("inf")))
    index = torch.nonzero(hit)[:, 0]
    x = t[index, None] * dirs[index]
    return x + shape.sdf(x)[:, None] * dirs[index], index, new_start


def _normals(shape: _PlacedShape, x: torch.Tensor, h: float = 1e-2) -> torch.Tensor:
    """(H, 3) unit surface normals at (H, 3) points by forward differences (differentiable without
    second derivatives of the network)."""
    eye = torch.eye(3, dtype=x.dtype, device=x.device) * h
    pts = torch.cat([x[:, None], x[:, None] + eye], 1).reshape(-1, 3)
    d = shape.sdf(pts).reshape(len(x), 4)
    g = d[:, 1:] - d[:, :1]
    return g / g.norm(dim=1, keepdim=True).clamp_min(1e-9)


class _Objective:
    """L_OSE for one observed cloud (normalised camera-frame units)."""

    def __init__(self, observed_n: torch.Tensor, normals: torch.Tensor, codes: torch.Tensor, cfg: CompletionConfig):
        self.obs, self.normals, self.cfg = observed_n, normals, cfg
        self.code_mean, self.code_std = codes.mean(0), codes.std(0).clamp_min(1e-4)
        self.gen = torch.Generator().manual_seed(cfg.seed)
        self.dirs = torch.as_tensor(_view_rays(observed_n.cpu().double().numpy(), cfg.rays, cfg.ray_padding), dtype=observed_n.dtype,
                                    device=observed_n.device)
        # the rays on which the camera saw nothing: no observed point within 1.5 ray spacings
        obs_dirs = observed_n / observed_n.norm(dim=1, keepdim=True)
        spacing = float((self.dirs[1] - self.dirs[0]).norm())
        gap = torch.cdist(self.dirs, obs_dirs).min(1).values
        self.free = gap > 1.5 * spacing
        self.shape: _PlacedShape | None = None
        self.start: torch.Tensor | None = None
        self.step = 0

    def __call__(self, shape: _PlacedShape) -> tuple[torch.Tensor, dict[str, float]]:
        cfg = self.cfg
        n = len(self.obs)
        pick = torch.randperm(n, generator=self.gen)[:cfg.observed_batch] if n > cfg.observed_batch else None
        obs = self.obs if pick is None else self.obs[pick]
        l_sdf = shape.sdf(obs).abs().mean()
        if shape is not self.shape:  # another hypothesis: no warm start from the last one
            self.shape, self.start, self.step = shape, None, 0
        # every few steps a full trace; in between, the rays that hit last time, from where they hit
        full = self.step % cfg.retrace_every == 0
        rendered, ray, start = render_points(shape, self.dirs, cfg.trace_steps if full else cfg.warm_steps,
                                           cfg.hit_tolerance, self.start, margin=0.05 if full else 0.0,
                                           only_hits=not full)
        self.start = start if full or self.start is None else torch.where(torch.isfinite(start), start, self.start)
        self.step += 1
        # free space: a ray on which the camera saw nothing must not enter the shape (the cloud holds
        # one segmented object); the point just behind its hit is pushed back out
        free = self.free[ray]
        if free.any():
            inside = rendered[free].detach() + cfg.free_depth * self.dirs[ray[free]]
            l_free = torch.relu(-shape.sdf(inside)).mean()
        else:
            l_free = torch.zeros((), dtype=obs.dtype)
        if len(rendered) == 0:  # the shape left the view: only the surface term can bring it back
            l_pc = l_normal = torch.zeros((), dtype=obs.dtype)
        else:
            dist = torch.cdist(obs, rendered)
            to_rec, _ = dist.min(1)
            to_obs, nearest = dist.min(0)
            # only the observed side is truncated: a flying pixel may be far from any surface, but a
            # rendered point far from every observation is surface the camera would have seen
            l_pc = torch.clamp(to_rec, max=cfg.pc_truncation).mean() + to_obs.mean()
            n_obs = (self.normals if pick is None else self.normals[pick])[nearest]
            near = torch.nonzero(to_obs < cfg.pc_truncation)[:, 0]
            if len(near) > cfg.normal_batch:
                near = near[torch.randperm(len(near), generator=self.gen)[:cfg.normal_batch]]
            cos = (_normals(shape, rendered[near]) * n_obs[near]).sum(1)
            l_normal = (1 - cos).mean() if len(near) else torch.zeros((), dtype=obs.dtype)
        z = (shape.code - self.code_mean) / self.code_std  # the code in units of the training codes' spread
        prior = cfg.w_code * z.pow(2).mean() + cfg.w_scale * shape.log_scale ** 2
        loss = cfg.w_sdf * l_sdf + cfg.w_normal * l_normal + cfg.w_pc * (l_pc + l_free) + prior
        return loss, {"sdf": float(l_sdf.detach()), "normal": float(l_normal.detach()),
                      "pc": float(l_pc.detach()), "free": float(l_free.detach()), "rendered": float(len(rendered))}


def _fit(shape: _PlacedShape, objective: Callable[[_PlacedShape], tuple[torch.Tensor, dict[str, float]]],
         iterations: int, cfg: CompletionConfig) -> list[float]:
    """Adam on ``objective(shape)`` (the loss and its terms) over code, rotation, translation and
    scale: the pose-and-code fit shape completion and canonicalisation share."""
    opt = torch.optim.Adam([{"params": [shape.code], "lr": cfg.lr_code},
                            {"params": [shape.rotation], "lr": cfg.lr_rotation},
                            {"params": [shape.translation], "lr": cfg.lr_translation / shape.model.scale},
                            {"params": [shape.log_scale], "lr": cfg.lr_scale}])
    # a cosine decay: Adam's steps are about the learning rate whatever the gradient, so without it
    # the noise of the observed normals keeps the pose wandering to the end
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=max(iterations, 1), eta_min=0.0)
    history = []
    for _ in range(iterations):
        loss, _ = objective(shape)
        opt.zero_grad()
        loss.backward()
        opt.step()
        schedule.step()
        history.append(float(loss.detach()))
    return history


def complete_shape(points: np.ndarray, model: ShapeModel, template: trimesh.Trimesh,
                   cfg: CompletionConfig = CompletionConfig()) -> Completion:
    """Complete the shape of a (N, 3) camera-frame cloud (metres; camera at the origin looking along
    +z) with a category's ``model``; ``template``: the category template's mesh in its canonical
    frame (metres), for the ICP initialisation."""
    if len(points) < 10:
        raise DexfgError(f"shape completion needs at least 10 points (got {len(points)})")
    if np.median(points[:, 2]) <= 0:
        raise DexfgError("the cloud is not in front of the camera (median z <= 0): give it in the camera "
                         "frame (camera at the origin looking along +z), or with its camera pose")
    seconds: dict[str, float] = {}
    start = time.perf_counter()
    torch.manual_seed(cfg.seed)
    model = model.eval()
    for p in model.parameters():
        p.requires_grad_(False)
    dtype = model.codes.dtype
    scale = model.scale
    hypotheses = icp_hypotheses(points, template, cfg)
    seconds["icp"] = time.perf_counter() - start
    device = model.codes.device  # the fit runs where the model is (CPU or CUDA)
    observed = torch.as_tensor(points / scale, dtype=dtype, device=device)
    normals = torch.as_tensor(estimate_normals(points, cfg.normal_neighbours), dtype=dtype, device=device)
    objective = _Objective(observed, normals, model.codes.detach(), cfg)
    mean_code = model.codes.detach().mean(0)
    best = None
    short = min(cfg.hypothesis_iterations, cfg.iterations)
    for score, pose in hypotheses:  # a short fit each; the lowest loss goes on
        shape = _PlacedShape(model, mean_code, pose)
        history = _fit(shape, objective, short, cfg)
        loss = history[-1] if history else score  # no fit asked for: the best ICP start stands
        if best is None or loss < best[0]:
            best = (loss, shape, history, score)
    assert best is not None
    _, shape, history, score = best
    history = history + _fit(shape, objective, cfg.iterations - short, cfg)
    seconds["optimisation"] = time.perf_counter() - start - seconds["icp"]
    t_mesh = time.perf_counter()
    mesh = canonical_mesh(model, shape.code.detach(), cfg.grid, cfg.mesh_cells)
    pose = shape.pose_matrix()
    mesh.apply_transform(pose)
    seconds["mesh"] = time.perf_counter() - t_mesh
    seconds["total"] = time.perf_counter() - start
    return Completion(mesh, shape.code.detach().clone(), pose, float(shape.log_scale.detach().exp()), history, seconds,
                      score)


def canonical_mesh(model: ShapeModel, code: torch.Tensor, grid: int = 64, fine_cells: int = 256,
                   max_points: int = 400_000) -> trimesh.Trimesh:
    """The zero level set of ``SDF(. | code)`` in the canonical frame (metres): the largest watertight
    piece of a marching-cubes mesh.

    A ``grid``^3 pass over the model's normalised cube finds where the shape is; the mesh comes from a
    second lattice of cubic cells over that box only, ``fine_cells`` along its longest side (fewer
    when that would exceed ``max_points`` samples), so a knife's 2 mm blade is not lost between the
    5 mm cells a lattice over the whole cube would have."""
    from skimage.measure import marching_cubes  # lazy: scikit-image, only when a mesh is extracted

    g = np.linspace(-1.0, 1.0, grid)
    coarse = _sdf_lattice(model, code, (g, g, g))
    step = g[1] - g[0]
    near = np.argwhere(coarse < 1.5 * step)  # cells the surface may pass through
    if len(near) == 0 or coarse.min() >= 0:
        raise DexfgError("the fitted shape has no inside (its signed distance is positive everywhere)")
    lo = np.maximum(g[near.min(0)] - 2 * step, -1.0)
    hi = np.minimum(g[near.max(0)] + 2 * step, 1.0)
    cell = max(float((hi - lo).max()) / fine_cells, float(np.prod(hi - lo) / max_points) ** (1 / 3))
    axes = tuple(np.arange(lo[i], hi[i] + cell / 2, cell) for i in range(3))
    vol = np.pad(_sdf_lattice(model, code, axes), 1, constant_values=1.0)  # closed: a watertight surface
    verts, faces, _, _ = marching_cubes(vol, level=0.0, spacing=(cell, cell, cell))
    verts = (verts - cell + lo) * model.scale
    mesh = trimesh.Trimesh(verts, faces, process=True)
    parts = mesh.split(only_watertight=True)
    if len(parts):
        mesh = max(parts, key=lambda m: abs(m.volume))
    if mesh.volume < 0:  # faces wound inwards: turn them out
        mesh.invert()
    return mesh


def _sdf_lattice(model: ShapeModel, code: torch.Tensor, axes: tuple[np.ndarray, ...], chunk: int | None = None
                 ) -> np.ndarray:
    """The normalised SDF on the lattice ``axes`` (three 1-D arrays of normalised coordinates),
    ``chunk`` points at a time (default: 4096 on a CPU, where the warp's LSTM is twice as fast on
    cache-sized batches as on 65536-point ones, the same values; 65536 on a GPU)."""
    if chunk is None:
        chunk = 4096 if code.device.type == "cpu" else 65536
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    values = []
    with torch.no_grad():
        for i in range(0, len(pts), chunk):
            x = torch.as_tensor(pts[i:i + chunk], dtype=code.dtype, device=code.device)
            values.append(model.sdf_normalised(x, code.expand(len(x), -1)).cpu().double().numpy())
    return np.concatenate(values).reshape(tuple(len(a) for a in axes))
