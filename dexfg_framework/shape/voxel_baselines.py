"""The paper's shape-completion baselines: 3-D CNN voxel completers after Varley et al. 2017
("Shape completion enabled robotic grasping", 32^3 here as in the paper's table) and Lundell et
al. 2019 ("Robust grasp planning over uncertain shape completions", 40^3, Monte-Carlo dropout).

Both take the grid of voxels the partial view occupies and predict the occupancy of every voxel
of the same grid, with no category prior: one network for all categories, trained on partial
views of the training instances (the paper: 5 views per training object) with a voxel-wise
binary cross-entropy.

The grid lives in the camera frame (+z away from the camera), as both papers voxelise the view:
a cube whose side is ``grid_scale`` times the largest extent of the cloud (2nd-98th percentile
per axis, so flying pixels do not stretch it), centred on the cloud across the image and starting
``front`` of its side in front of the nearest observed point, so most of the cube lies behind
what was seen. Ground-truth grids are binvox-style, as the papers made theirs: every voxel the
surface passes through, and the inside filled.

Network (both): three 4^3 convolutions of stride 2 (ReLU), two fully connected hidden layers
(ReLU; dropout after each for Lundell's), a fully connected output layer with one logit per voxel,
as the papers' encoder-dense-output shape. Widths are smaller than the papers' (their 64 filters
and 5000-unit dense layers, trained on tens of thousands of views on a GPU) so that training on
800 views takes minutes on two CPU cores: the settings are :data:`BASELINES`. Lundell's network
is used as that paper does: dropout stays on at inference and the completion is the mean of
``mc_samples`` passes, thresholded at 0.5 (their spread is the shape uncertainty, kept in
:attr:`VoxelCompletion.std`). Neither paper's post-processing (merging the observed points back
into the mesh, smoothing) is applied: the completion is marching cubes of the predicted grid.
"""
from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
import trimesh
from scipy.ndimage import binary_fill_holes
from torch import nn

from dexfg_framework.errors import DexfgError
from dexfg_framework.objects.scan import scan_view
from dexfg_framework.tensorfile import read_tensors, save_module

FORMAT = "dexfg-voxel-completer"
FORMAT_VERSION = 1


@dataclass(frozen=True)
class VoxelNetConfig:
    """One voxel completer: grid, network widths and how it is sampled."""

    name: str
    resolution: int
    channels: tuple[int, int, int] = (16, 32, 64)
    hidden: tuple[int, ...] = (1024, 1024)
    dropout: float = 0.0
    mc_samples: int = 1
    grid_scale: float = 1.5
    front: float = 0.15

    def __post_init__(self) -> None:
        if self.resolution % 8 or self.resolution < 8:
            raise DexfgError(f"voxel completer {self.name!r}: resolution must be a multiple of 8 (got {self.resolution})")
        if not 0.0 <= self.dropout < 1.0 or self.mc_samples < 1:
            raise DexfgError(f"voxel completer {self.name!r}: dropout must be in [0, 1) and mc_samples >= 1")


BASELINES: dict[str, VoxelNetConfig] = {
    "varley2017": VoxelNetConfig("varley2017", 32),
    "lundell2019": VoxelNetConfig("lundell2019", 40, hidden=(512, 512), dropout=0.5, mc_samples=10),
}


@dataclass(frozen=True)
class GridFrame:
    """A cubic voxel grid in the camera frame: voxel (i, j, k) spans ``origin + [i, i+1) * cell`` etc."""

    origin: np.ndarray
    cell: float
    resolution: int

    def centres(self) -> np.ndarray:
        """(R^3, 3) voxel centres, index order (i, j, k)."""
        a = (np.arange(self.resolution) + 0.5) * self.cell
        g = np.stack(np.meshgrid(a, a, a, indexing="ij"), -1).reshape(-1, 3)
        return g + self.origin


def grid_frame(points: np.ndarray, resolution: int, grid_scale: float = 1.5, front: float = 0.15) -> GridFrame:
    """The grid for a camera-frame cloud ``points`` (N, 3) (see the module docstring)."""
    lo, hi = np.percentile(points, [2.0, 98.0], axis=0)
    side = grid_scale * float((hi - lo).max())
    if not np.isfinite(side) or side <= 0:
        raise DexfgError(f"a cloud of {len(points)} points has no extent to place a voxel grid on")
    centre = (lo + hi) / 2
    origin = np.array([centre[0] - side / 2, centre[1] - side / 2, lo[2] - front * side])
    return GridFrame(origin, side / resolution, resolution)


def voxelise_points(points: np.ndarray, frame: GridFrame) -> np.ndarray:
    """(R, R, R) float32: 1 where a point of ``points`` (N, 3) falls (points outside the grid are dropped)."""
    r = frame.resolution
    idx = np.floor((np.asarray(points) - frame.origin) / frame.cell).astype(np.int64)
    idx = idx[((idx >= 0) & (idx < r)).all(axis=1)]
    occ = np.zeros((r, r, r), np.float32)
    occ[idx[:, 0], idx[:, 1], idx[:, 2]] = 1.0
    return occ


def voxelise_mesh(mesh: trimesh.Trimesh, frame: GridFrame, samples_per_cell: float = 16.0) -> np.ndarray:
    """(R, R, R) bool: binvox-style occupancy of ``mesh`` (in the grid's frame): the voxels its
    surface passes through (found by dense seeded surface samples, ``samples_per_cell`` per cell
    face area), and the voxels they enclose."""
    r = frame.resolution
    n = int(np.ceil(samples_per_cell * mesh.area / frame.cell ** 2))
    points, _ = trimesh.sample.sample_surface(mesh, max(n, 1000), seed=0)
    idx = np.floor((np.vstack([points, mesh.vertices]) - frame.origin) / frame.cell).astype(np.int64) + 1
    idx = np.clip(idx, 0, r + 1)  # surface beyond the grid lands on the padding ring: still encloses what is inside
    shell = np.zeros((r + 2,) * 3, bool)
    shell[idx[:, 0], idx[:, 1], idx[:, 2]] = True
    return binary_fill_holes(shell)[1:-1, 1:-1, 1:-1]


def voxel_mesh(occupancy: np.ndarray, frame: GridFrame, level: float = 0.5) -> trimesh.Trimesh | None:
    """Marching cubes of an (R, R, R) occupancy probability at ``level``, in the grid's frame
    (closed: the grid is padded with empty voxels); None when no voxel reaches ``level``."""
    from skimage.measure import marching_cubes  # lazy: scikit-image, only when a mesh is extracted

    if float(occupancy.max()) <= level:
        return None
    padded = np.pad(occupancy.astype(np.float32), 1)
    verts, faces, _, _ = marching_cubes(padded, level=level)
    verts = frame.origin + (verts - 0.5) * frame.cell  # padded index i is voxel i - 1, centred at +0.5
    mesh = trimesh.Trimesh(verts, faces[:, ::-1], process=True)  # outward normals
    if mesh.volume < 0:
        mesh.invert()
    return mesh


class VoxelCompletionNet(nn.Module):
    """Occupied voxels of a partial view -> occupancy logits of the whole grid.

    Input (B, R, R, R) float in {0, 1}; output (B, R, R, R) logits.
    """

    def __init__(self, cfg: VoxelNetConfig) -> None:
        super().__init__()
        self.cfg = cfg
        c1, c2, c3 = cfg.channels
        self.encoder = nn.Sequential(nn.Conv3d(1, c1, 4, 2, 1), nn.ReLU(), nn.Conv3d(c1, c2, 4, 2, 1), nn.ReLU(),
                                     nn.Conv3d(c2, c3, 4, 2, 1), nn.ReLU())
        width = c3 * (cfg.resolution // 8) ** 3
        layers: list[nn.Module] = []
        for h in cfg.hidden:
            layers += [nn.Linear(width, h), nn.ReLU()]
            if cfg.dropout:
                layers.append(nn.Dropout(cfg.dropout))
            width = h
        self.out = nn.Linear(width, cfg.resolution ** 3)
        self.dense = nn.Sequential(*layers)

    def forward(self, occupancy: torch.Tensor) -> torch.Tensor:
        r = self.cfg.resolution
        x = self.encoder(occupancy.unsqueeze(1)).flatten(1)
        return self.out(self.dense(x)).view(-1, r, r, r)


@dataclass
class VoxelViews:
    """Training examples: ``inputs`` and ``targets`` (N, R, R, R) bool, with where each came from."""

    resolution: int
    inputs: np.ndarray
    targets: np.ndarray
    sources: list[str] = field(default_factory=list)


def view_example(mesh: trimesh.Trimesh, scan, cfg: VoxelNetConfig) -> tuple[GridFrame, np.ndarray, np.ndarray]:
    """(frame, input occupancy, target occupancy) of one partial scan of ``mesh`` (object frame)."""
    points = scan.in_camera_frame()
    frame = grid_frame(points, cfg.resolution, cfg.grid_scale, cfg.front)
    truth = mesh.copy()
    truth.apply_transform(np.linalg.inv(scan.camera_pose))
    return frame, voxelise_points(points, frame) > 0, voxelise_mesh(truth, frame)


def training_views(categories, configs: list[VoxelNetConfig], views: int = 5, seed: int = 1,
                   progress=None) -> dict[str, VoxelViews]:
    """Partial views of every training instance of ``categories`` (views 0..views-1 of the view
    sphere under ``seed``, default sensor noise), voxelised for each of ``configs``: {name: views}."""
    inputs: dict[str, list[np.ndarray]] = {c.name: [] for c in configs}
    targets: dict[str, list[np.ndarray]] = {c.name: [] for c in configs}
    sources: list[str] = []
    for cat in categories:
        for index in cat.train_indices:
            obj = cat.instance(index)
            for view in range(views):
                scan = scan_view(obj.mesh, view, seed)
                for c in configs:
                    _, x, y = view_example(obj.mesh, scan, c)
                    inputs[c.name].append(x)
                    targets[c.name].append(y)
                sources.append(f"{obj.name}/view{view}")
            if progress:
                progress(obj.name)
    return {c.name: VoxelViews(c.resolution, np.stack(inputs[c.name]), np.stack(targets[c.name]), list(sources))
            for c in configs}


@dataclass
class TrainedVoxelNet:
    net: VoxelCompletionNet
    info: dict


def train_voxel_net(cfg: VoxelNetConfig, data: VoxelViews, steps: int = 1500, batch: int = 32, lr: float = 1e-3,
                    seed: int = 0, progress=None) -> TrainedVoxelNet:
    """Train one completer on ``data`` with Adam on the voxel-wise binary cross-entropy; seeded
    (weights and batches). Returns the network (eval mode) and its training record."""
    if data.resolution != cfg.resolution:
        raise DexfgError(f"{cfg.name}: training views are {data.resolution}^3, the network is {cfg.resolution}^3")
    n = len(data.inputs)
    if n == 0:
        raise DexfgError(f"{cfg.name}: no training views")
    torch.manual_seed(seed)
    net = VoxelCompletionNet(cfg)
    with torch.no_grad():  # start from the mean occupancy: the dense output layer learns faster from there
        p = float(np.clip(data.targets.mean(), 1e-3, 1 - 1e-3))
        net.out.bias.fill_(float(np.log(p / (1 - p))))
    opt = torch.optim.Adam(net.parameters(), lr=lr)
    x_all = torch.as_tensor(data.inputs, dtype=torch.float32)
    y_all = torch.as_tensor(data.targets, dtype=torch.float32)
    gen = torch.Generator().manual_seed(seed)
    order = torch.randperm(n, generator=gen)
    history, losses, start, pos = [], [], time.perf_counter(), 0
    net.train()
    for step in range(steps):
        if pos + batch > n:
            order, pos = torch.randperm(n, generator=gen), 0
        idx = order[pos:pos + batch]
        pos += batch
        loss = nn.functional.binary_cross_entropy_with_logits(net(x_all[idx]), y_all[idx])
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
        if (step + 1) % 50 == 0 or step + 1 == steps:
            history.append({"step": step + 1, "loss": round(float(np.mean(losses)), 5)})
            losses = []
            if progress:
                progress(step + 1, history[-1]["loss"])
    net.eval()
    info = {"steps": steps, "batch": batch, "lr": lr, "seed": seed, "views": n, "history": history,
            "seconds": round(time.perf_counter() - start, 1), "threads": torch.get_num_threads()}
    return TrainedVoxelNet(net, info)


def save_voxel_net(path: str | Path, trained: TrainedVoxelNet, extra: dict | None = None) -> Path:
    """Write a completer (safetensors, with its config and training record) atomically."""
    meta = {"format": FORMAT, "format_version": str(FORMAT_VERSION), "config": json.dumps(asdict(trained.net.cfg)),
            "info": json.dumps({**trained.info, **(extra or {})})}
    return save_module(path, trained.net, meta)


def load_voxel_net(path: str | Path) -> TrainedVoxelNet:
    """Read a file written by :func:`save_voxel_net` (nothing is unpickled)."""
    path = Path(path)
    if not path.is_file():
        raise DexfgError(f"{path}: voxel completer file not found")
    meta, tensors = read_tensors(path, "voxel completer")
    if meta.get("format") != FORMAT or meta.get("format_version") != str(FORMAT_VERSION):
        raise DexfgError(f"{path}: metadata format {meta.get('format')!r} version {meta.get('format_version')!r} "
                         f"is not a {FORMAT!r} version {FORMAT_VERSION} file")
    try:
        raw = json.loads(meta["config"])
        cfg = VoxelNetConfig(**{**raw, "channels": tuple(raw["channels"]), "hidden": tuple(raw["hidden"])})
        info = json.loads(meta.get("info", "{}"))
        net = VoxelCompletionNet(cfg)
        net.load_state_dict(tensors)
    except (KeyError, TypeError, ValueError, RuntimeError) as e:
        raise DexfgError(f"{path}: damaged voxel completer ({type(e).__name__}: {e})") from None
    net.eval()
    return TrainedVoxelNet(net, info)


@dataclass
class VoxelCompletion:
    """A voxel completion in the cloud's camera frame: the mesh (None when the grid came out
    empty), the occupancy probability and its spread over the MC-dropout passes (R, R, R), the grid."""

    mesh: trimesh.Trimesh | None
    probability: np.ndarray
    std: np.ndarray
    frame: GridFrame
    seconds: float


def complete_voxels(net: VoxelCompletionNet, points: np.ndarray, seed: int = 0,
                    mc_samples: int | None = None) -> VoxelCompletion:
    """Complete a camera-frame cloud ``points`` (N, 3) with ``net``: one pass, or the mean of the
    configuration's ``mc_samples`` passes with dropout on (seeded by ``seed``)."""
    cfg = net.cfg
    t0 = time.perf_counter()
    frame = grid_frame(points, cfg.resolution, cfg.grid_scale, cfg.front)
    x = torch.as_tensor(voxelise_points(points, frame))[None]
    samples = mc_samples or cfg.mc_samples
    was_training = net.training
    net.eval()
    if cfg.dropout and samples > 1:
        for m in net.modules():
            if isinstance(m, nn.Dropout):
                m.train()
    with torch.no_grad(), torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        p = torch.stack([torch.sigmoid(net(x))[0] for _ in range(samples)]).numpy()
    net.train(was_training)
    prob = p.mean(axis=0)
    mesh = voxel_mesh(prob, frame)
    return VoxelCompletion(mesh, prob, p.std(axis=0), frame, time.perf_counter() - t0)
