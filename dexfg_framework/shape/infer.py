"""Latent codes for shapes the category shape model has not seen, and the training settings a
model file records (which code inference reuses: its warp prior and that prior's weight).

The network stays fixed; only the code is optimised, with the losses of training
(:mod:`dexfg_framework.shape.train`) restricted to one shape.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import torch

from dexfg_framework.errors import DexfgError
from dexfg_framework.shape.model import ShapeModel
from dexfg_framework.shape.samples import SampleConfig, sdf_samples
from dexfg_framework.shape.train import TrainConfig, clamp, config_from_dict, instance_prior

if TYPE_CHECKING:
    from dexfg_framework.objects.mesh import ObjectMesh


def infer_code(model: ShapeModel, points_n: torch.Tensor, sdf_n: torch.Tensor, steps: int = 400,
               batch: int = 4096, lr: float = 5e-3, w_code: float = 1e-3, seed: int = 0,
               prior_n: torch.Tensor | None = None, w_warp: float = TrainConfig.w_warp) -> torch.Tensor:
    """A latent code for a new shape from (N, 3) normalised samples and their (N,) normalised SDF.

    The network stays fixed; the code starts at the mean of the training codes. ``prior_n``
    (N, 3): where the warp prior of training sends each sample (:func:`instance_prior`), pulled
    towards with weight ``w_warp`` as in training, so an unseen shape is warped the way training
    shapes were; without it there is no warp prior.
    """
    gen = torch.Generator().manual_seed(seed)
    code = model.codes.detach().mean(0).clone().requires_grad_()
    opt = torch.optim.Adam([code], lr=lr)
    delta = model.cfg.clamp
    for p in model.parameters():
        p.requires_grad_(False)
    try:
        with torch.enable_grad():  # callers may be under no_grad (an evaluation building its targets)
            for _ in range(steps):
                idx = torch.randint(0, points_n.shape[0], (min(batch, points_n.shape[0]),), generator=gen)
                x = points_n[idx]
                c = code.expand(x.shape[0], -1)
                u = model.warp(x, c)
                pred = model.template(u)
                loss = (clamp(pred, delta) - clamp(sdf_n[idx], delta)).abs().mean() + w_code * code.pow(2).sum()
                if prior_n is not None:
                    near = sdf_n[idx].abs() < delta
                    loss = loss + w_warp * (u[near] - prior_n[idx][near]).pow(2).sum(-1).mean()
                opt.zero_grad()
                loss.backward()
                opt.step()
    finally:
        for p in model.parameters():
            p.requires_grad_(True)
    return code.detach()


def trained_prior(model: ShapeModel) -> tuple[float, str]:
    """(w_warp, warp_prior) the model was trained with (recorded in its file), else the defaults."""
    tc = trained_config(model)
    return tc.w_warp, tc.warp_prior


def trained_config(model: ShapeModel) -> TrainConfig:
    """The TrainConfig recorded in the model's file (fields it lacks take the defaults; a record
    this version cannot read gives the defaults)."""
    tc = dict(model.info.get("train_config") or {})
    known = {f for f in TrainConfig.__dataclass_fields__}
    try:
        return config_from_dict({k: v for k, v in tc.items() if k in known}, "shape model file: train_config")
    except DexfgError:
        return TrainConfig()


def infer_code_for_mesh(model: ShapeModel, obj: ObjectMesh, steps: int = 400, seed: int = 0, template=None) -> torch.Tensor:
    """A latent code for an ObjectMesh (in the category's canonical frame) not seen in training.

    ``template``: the category's template instance (an ObjectMesh), needed by the box and
    registration priors (without it those are left out). The warp prior, its weight and its
    registration settings are the ones the model was trained with.
    """
    cfg = SampleConfig(n_points=20_000)
    pts, sdf = sdf_samples(obj, model.scale, cfg, seed=seed)
    tc = trained_config(model)
    target = None
    if tc.warp_prior == "identity" or template is not None:
        target = torch.as_tensor(instance_prior(obj, pts, model.scale, tc.warp_prior, template, tc.registration,
                                                tc.seed))
    return infer_code(model, torch.as_tensor(pts), torch.as_tensor(sdf), steps=steps, seed=seed,
                      prior_n=target, w_warp=tc.w_warp)
