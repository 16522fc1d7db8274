"""A category shape model: a Deep Implicit Template (Zheng et al. 2021, after DeepSDF).

The signed distance of instance ``c`` at a point ``x`` is a template SDF evaluated at warped
coordinates, ``SDF(x | c) = T(W(x, c))``. The warp is an LSTM unrolled for a few steps, each
step moving the point by a scaled translation conditioned on the latent code, so that
``W(., c)`` is a smooth deformation from instance space to template space. Because every
instance is expressed through the same template, a point of one instance and the point of
another instance that warps to the same template location correspond: that is the dense
correspondence used for contact diffusion.

Coordinates inside the model are normalised: ``x_n = x / scale`` with one ``scale`` per
category (metres), so that sizes stay meaningful across instances (the latent code carries
them) and the network sees points in about ``[-1, 1]^3``.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import torch
from torch import Tensor, nn

from dexfg_framework.tensorfile import read_tensors, save_module
from dexfg_framework.errors import DexfgError

FORMAT = "dexfg-shape-model"
FORMAT_VERSION = 1


@dataclass(frozen=True)
class ShapeModelConfig:
    latent_dim: int = 32
    warp_hidden: int = 64
    warp_steps: int = 4
    template_hidden: int = 128
    template_layers: int = 4
    fourier_bands: int = 3  # template input: xyz plus sin/cos at 2^k * pi, k < bands
    clamp: float = 0.1  # |SDF| truncation, normalised units (DeepSDF's delta)


class Template(nn.Module):
    """The category template T: R^3 -> R, an MLP with softplus activations (geometric init)."""

    def __init__(self, cfg: ShapeModelConfig):
        super().__init__()
        self.bands = cfg.fourier_bands
        d_in = 3 + 6 * cfg.fourier_bands
        dims = [d_in] + [cfg.template_hidden] * cfg.template_layers + [1]
        self.layers = nn.ModuleList(nn.Linear(a, b) for a, b in zip(dims[:-1], dims[1:]))
        self.act = nn.Softplus(beta=100)
        # geometric initialisation (Atzmon & Lipman, SAL): the untrained network is close to the
        # SDF of a sphere of radius 0.5, so training starts from a valid signed distance
        with torch.no_grad():
            for i, layer in enumerate(self.layers):
                assert isinstance(layer, nn.Linear)
                if i == len(self.layers) - 1:
                    nn.init.normal_(layer.weight, mean=math.sqrt(math.pi) / math.sqrt(dims[i]), std=1e-4)
                    nn.init.constant_(layer.bias, -0.5)
                else:
                    nn.init.normal_(layer.weight, 0.0, math.sqrt(2) / math.sqrt(layer.out_features))
                    nn.init.zeros_(layer.bias)
                    if i == 0 and self.bands:
                        layer.weight[:, 3:] = 0.0  # Fourier features start silent

    def encode(self, u: Tensor) -> Tensor:
        if not self.bands:
            return u
        freqs = math.pi * 2.0 ** torch.arange(self.bands, dtype=u.dtype, device=u.device)
        a = u[..., None] * freqs  # (..., 3, bands)
        return torch.cat([u, torch.sin(a).flatten(-2), torch.cos(a).flatten(-2)], -1)

    def forward(self, u: Tensor) -> Tensor:
        """(..., 3) template-space points -> (...,) signed distance."""
        h = self.encode(u)
        for layer in self.layers[:-1]:
            h = self.act(layer(h))
        return self.layers[-1](h)[..., 0]


class Warp(nn.Module):
    """The warp W(x, c): an LSTM cell unrolled ``warp_steps`` times; step k moves
    ``x_{k+1} = (1 + s_k) * x_k + t_k`` (per-axis scale s_k, translation t_k, both read from the
    hidden state), so that a single step can already stretch an instance's box onto the template's."""

    def __init__(self, cfg: ShapeModelConfig):
        super().__init__()
        self.steps = cfg.warp_steps
        self.cell = nn.LSTMCell(3 + cfg.latent_dim, cfg.warp_hidden)
        self.out = nn.Linear(cfg.warp_hidden, 6)
        nn.init.zeros_(self.out.weight)  # the untrained warp is the identity
        nn.init.zeros_(self.out.bias)

    def forward(self, x: Tensor, c: Tensor, all_steps: bool = False) -> Tensor | list[Tensor]:
        """(N, 3) points and (N, latent) codes -> (N, 3) template-space points (or every step's)."""
        h = x.new_zeros(x.shape[0], self.cell.hidden_size)
        s = h.clone()
        steps = []
        for _ in range(self.steps):
            h, s = self.cell(torch.cat([x, c], -1), (h, s))
            o = self.out(h)
            x = x * (1.0 + o[:, :3]) + o[:, 3:]
            steps.append(x)
        return steps if all_steps else x


class ShapeModel(nn.Module):
    """Template + warp + one latent code per training instance (an auto-decoder).

    ``scale`` (metres) normalises coordinates; ``instances`` names the training codes.
    """

    def __init__(self, cfg: ShapeModelConfig, n_codes: int, scale: float, instances: list[str] | None = None,
                 info: dict | None = None):
        super().__init__()
        self.cfg = cfg
        self.template = Template(cfg)
        self.warp = Warp(cfg)
        self.codes = nn.Parameter(torch.randn(n_codes, cfg.latent_dim) * 0.01)
        self.scale = float(scale)
        self.instances = list(instances or [f"code_{i}" for i in range(n_codes)])
        self.info = dict(info or {})

    # ------------------------------------------------------------------ evaluation
    def code(self, instance: int | str | Tensor) -> Tensor:
        """(latent,) the code of a training instance (by row or name), or a given code."""
        if isinstance(instance, Tensor):
            return instance
        if isinstance(instance, str):
            if instance not in self.instances:
                raise DexfgError(f"shape model has no code for {instance!r} (it was trained on "
                                 f"{', '.join(self.instances)}); infer one with infer_code()")
            instance = self.instances.index(instance)
        return self.codes[instance]

    def to_template(self, x: Tensor, code: Tensor) -> Tensor:
        """(N, 3) instance points, metres -> (N, 3) template-space points (normalised units)."""
        return self.warp(x / self.scale, code.expand(x.shape[0], -1))

    def sdf_normalised(self, x_n: Tensor, codes: Tensor) -> Tensor:
        """(N, 3) normalised points, (N, latent) codes -> (N,) normalised signed distance."""
        return self.template(self.warp(x_n, codes))

    def sdf(self, x: Tensor, code: Tensor) -> Tensor:
        """(N, 3) points in metres, (latent,) code -> (N,) signed distance in metres."""
        return self.sdf_normalised(x / self.scale, code.expand(x.shape[0], -1)) * self.scale

    # ------------------------------------------------------------------ files
    def save(self, path: str | Path, extra: dict | None = None) -> Path:
        """Write the weights and their metadata to a safetensors file, atomically."""
        meta = {"format": FORMAT, "format_version": str(FORMAT_VERSION), "config": json.dumps(asdict(self.cfg)),
                "scale": repr(self.scale), "instances": json.dumps(self.instances),
                "info": json.dumps({**self.info, **(extra or {})})}
        return save_module(path, self, meta)

    @classmethod
    def load(cls, path: str | Path, device="cpu") -> ShapeModel:
        """Read a file written by :meth:`save` (safetensors: no code is unpickled)."""
        path = Path(path)
        if not path.is_file():
            raise DexfgError(f"shape model file {path} not found (train one with `dexfg train shape`)")
        meta, tensors = read_tensors(path, "shape model", device)
        if meta.get("format") != FORMAT:
            raise DexfgError(f"{path}: metadata 'format' is {meta.get('format')!r}, expected {FORMAT!r}")
        if meta.get("format_version") != str(FORMAT_VERSION):
            raise DexfgError(f"{path}: format_version {meta.get('format_version')!r} is not supported "
                             f"(this DexFG reads {FORMAT_VERSION})")
        try:
            cfg = ShapeModelConfig(**json.loads(meta["config"]))
            scale = float(meta["scale"])
            instances = json.loads(meta["instances"])
            info = json.loads(meta.get("info", "{}"))
        except (KeyError, TypeError, ValueError) as e:
            raise DexfgError(f"{path}: damaged metadata ({type(e).__name__}: {e})") from None
        if "codes" not in tensors:
            raise DexfgError(f"{path}: tensor 'codes' missing")
        model = cls(cfg, tensors["codes"].shape[0], scale, instances, info)
        try:
            model.load_state_dict(tensors)
        except RuntimeError as e:
            first = str(e).strip().splitlines()
            raise DexfgError(f"{path}: weights do not match the config ({first[0] if first else e})") from None
        return model.to(device)


def training_indices(category) -> list[int]:
    """The instances a category's shape model is trained on, in code order: its own training
    instances (not those an ``extends:`` package adds: they reuse the model), the template
    (instance 0, code row 0) first."""
    own = category.n_instances - len(category.added)
    idx = [i for i in category.train_indices if i < own]
    if 0 in idx:
        idx = [0] + [i for i in idx if i != 0]
    return idx


def own_training_instances(category) -> list[str]:
    """The names of :func:`training_indices`."""
    return [category.instance_name(i) for i in training_indices(category)]


def category_shape_model(category, device="cpu") -> ShapeModel:
    """The shape model named by ``category``'s category.yaml (``weights.shape_model``), checked to be
    that category's: trained for it (by name) on its own training instances; else a clear error
    naming both (weights copied from another category, or made before the instances changed)."""
    path = category.weights_path("shape_model")
    if path is None:
        raise DexfgError(f"category {category.name!r} has no shape model (category.yaml weights.shape_model); "
                         f"train one with `dexfg train shape --category {category.name}`")
    model = ShapeModel.load(path, device)
    made_for = model.info.get("category")
    if made_for is not None and made_for != category.name:
        raise DexfgError(f"{path}: a shape model trained for category {made_for!r}, not {category.name!r} "
                         f"(category.yaml weights.shape_model); train one with "
                         f"`dexfg train shape --category {category.name}`")
    expected = own_training_instances(category)
    if model.instances != expected:
        extra = sorted(set(model.instances) - set(expected))
        missing = sorted(set(expected) - set(model.instances))
        raise DexfgError(f"{path}: trained on {len(model.instances)} instances of {made_for or category.name!r}, "
                         f"but the category's training instances are {len(expected)}"
                         + (f"; not in the category's: {_few(extra)}" if extra else "")
                         + (f"; not in the model's: {_few(missing)}" if missing else "")
                         + ("; the same names in another order" if not extra and not missing else "")
                         + f"; retrain with `dexfg train shape --category {category.name}`")
    return model


def _few(names: list[str]) -> str:
    return ", ".join(names[:4]) + (f" and {len(names) - 4} more" if len(names) > 4 else "")
