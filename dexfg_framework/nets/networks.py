"""DexFG-Net's two grasp networks (the paper's Variational Grasp Sampler and Iterative Grasp
RefineNet) as plain torch modules; sizes come from a config so a weights file rebuilds them.

* :class:`GraspCVAE`: PointNet object feature F_O (points with their demonstrated contact value)
  and an MLP feature F_M of the grasp g feed the encoder (mu, log sigma^2 of z); the decoder maps
  [F_O, z] to g. At inference z ~ N(0, I) and the encoder is not used.
* :class:`RefineNet`: an MLP from the refinement features (see :mod:`dexfg_framework.nets.features`)
  and g to a residual Delta g, applied K times; its last layer starts at zero, so an untrained
  RefineNet returns its input.

Both condition on the category (a one-hot over the categories they were trained on).
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor, nn


@dataclass(frozen=True)
class SamplerConfig:
    point_features: int = 4  # xyz (dm) and the demonstrated contact value
    pointnet: tuple[int, ...] = (64, 128, 256)
    grasp_feature: int = 128
    hidden: tuple[int, ...] = (512, 256)
    latent: int = 16


@dataclass(frozen=True)
class RefineConfig:
    hidden: tuple[int, ...] = (512, 256)
    iterations: int = 3  # K, the residual steps at inference
    residual_scale: float = 0.1  # Delta g is this times the last layer's output


def mlp(sizes: list[int], last_activation: bool = False) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2 or last_activation:
            layers.append(nn.LeakyReLU(0.1))
    return nn.Sequential(*layers)


class PointNet(nn.Module):
    """Shared point-wise MLP and max pooling: (B, N, C) -> (B, F)."""

    def __init__(self, channels: int, sizes: tuple[int, ...]):
        super().__init__()
        self.point_mlp = mlp([channels, *sizes], last_activation=False)

    def forward(self, points: Tensor) -> Tensor:
        return self.point_mlp(points).amax(1)


class GraspCVAE(nn.Module):
    """The Variational Grasp Sampler for one hand (grasp vectors of ``grasp_size``)."""

    def __init__(self, grasp_size: int, categories: int, cfg: SamplerConfig = SamplerConfig()):
        super().__init__()
        self.cfg = cfg
        self.grasp_size = grasp_size
        self.categories = categories
        obj = cfg.pointnet[-1] + categories
        self.pointnet = PointNet(cfg.point_features, cfg.pointnet)
        self.grasp_mlp = mlp([grasp_size, cfg.grasp_feature, cfg.grasp_feature], last_activation=True)
        self.encoder = mlp([obj + cfg.grasp_feature, *cfg.hidden, 2 * cfg.latent])
        self.decoder = mlp([obj + cfg.latent, *cfg.hidden, grasp_size])

    def object_feature(self, points: Tensor, category: Tensor) -> Tensor:
        """(B, N, 4) points and (B,) category indices -> (B, F_O)."""
        onehot = nn.functional.one_hot(category, self.categories).to(points.dtype)
        return torch.cat([self.pointnet(points), onehot], -1)

    def encode(self, feature: Tensor, g: Tensor) -> tuple[Tensor, Tensor]:
        """(B, F_O), (B, G) -> mu, log variance, (B, latent) each."""
        out = self.encoder(torch.cat([feature, self.grasp_mlp(g)], -1))
        mu, logvar = out.chunk(2, -1)
        return mu, logvar.clamp(-10, 10)

    def decode(self, feature: Tensor, z: Tensor) -> Tensor:
        """(B, F_O), (B, latent) -> (B, G) grasp vectors (joint part in (-1, 1))."""
        g = self.decoder(torch.cat([feature, z], -1))
        doa = self.grasp_size - 9
        return torch.cat([torch.tanh(g[:, :doa]), g[:, doa:]], -1)

    def forward(self, points: Tensor, category: Tensor, g: Tensor, generator: torch.Generator | None = None):
        """Training pass: reconstruction of ``g``, mu and log variance."""
        feature = self.object_feature(points, category)
        mu, logvar = self.encode(feature, g)
        eps = torch.randn(mu.shape, generator=generator, dtype=mu.dtype, device="cpu").to(mu.device)
        z = mu + eps * (0.5 * logvar).exp()
        return self.decode(feature, z), mu, logvar

    @torch.no_grad()
    def sample(self, points: Tensor, category: Tensor, n: int, generator: torch.Generator | None = None,
               temperature: float = 1.0) -> Tensor:
        """(1, N, 4) points, (1,) category -> (n, G) grasps from z ~ N(0, temperature^2 I)."""
        feature = self.object_feature(points, category).expand(n, -1)
        z = torch.randn((n, self.cfg.latent), generator=generator, dtype=points.dtype).to(points.device)
        return self.decode(feature, z * temperature)


class RefineNet(nn.Module):
    """Residual grasp refinement from contact features: g <- g + Delta g(features, g)."""

    def __init__(self, grasp_size: int, feature_size: int, categories: int, cfg: RefineConfig = RefineConfig()):
        super().__init__()
        self.cfg = cfg
        self.grasp_size = grasp_size
        self.feature_size = feature_size
        self.categories = categories
        self.net = mlp([feature_size + grasp_size + categories, *cfg.hidden, grasp_size])
        last = self.net[-1]
        assert isinstance(last, nn.Linear)
        nn.init.zeros_(last.weight)
        nn.init.zeros_(last.bias)

    def forward(self, features: Tensor, g: Tensor, category: Tensor) -> Tensor:
        """(B, F), (B, G), (B,) -> (B, G) the refined grasp vectors (one residual step)."""
        onehot = nn.functional.one_hot(category, self.categories).to(g.dtype)
        return g + self.cfg.residual_scale * self.net(torch.cat([features, g, onehot], -1))
