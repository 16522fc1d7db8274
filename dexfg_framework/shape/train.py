"""Training the category shape model (auto-decoder); codes for new shapes: :mod:`.infer`.

Loss per step, over a batch of training instances and SDF samples of each (normalised units):

    L = mean |clamp(T(W(x, c_i))) - clamp(sdf)|                      reconstruction (L1, DeepSDF)
      + w_surf  * mean_{sdf = 0} |T(W(x, c_i))|                      the surface samples, once more
      + w_warp  * mean |W(x, c_i) - B_i(x)|^2                        point-wise warp regulariser
      + w_pair  * mean relu(|dW(p, p')| / |p - p'| - 1 - eps)^2        point-pair (distortion) regulariser
      + w_code  * mean |c_i|^2                                       latent prior
      + w_ident * mean |W(x, c_0) - x|^2                             the template instance stays un-warped

(DIT: Zheng et al., "Deep Implicit Templates for 3D Shape Representation", CVPR 2021.) Two
changes to DIT: the point-wise regulariser pulls the warp towards ``B_i``, the map that lays
instance i's bounding box onto the template instance's (per-axis scale and offset), instead of
towards the identity, so the learned deformation is the part of the correspondence that box
alignment cannot explain (among minimal warps, the identity prior lets tall and short mugs slide
their rims along their walls); and the last term makes the learned template the category's
template instance (instance 0, on which the demonstrations are made), so contact carried
through template space starts undistorted.

``warp_prior`` chooses B_i: ``box`` (above), ``identity`` (DIT's own prior) or ``registration``
(a non-rigid registration of instance i onto the template instance, fitted before training by
:mod:`dexfg_framework.shape.register` without any labels: box alignment plus a smooth, fold-free
displacement field, so parts whose size varies on their own, such as a pen's clip or a scissors'
rings, are pulled towards their counterparts), and ``w_warp`` its weight; both are per-category
settings (``shape_training`` in category.yaml).

Checkpoints are written every ``checkpoint_every`` steps (atomically); a run started again with
the same configuration resumes from the last one. Batches are drawn from a generator seeded by
(seed, step), so a resumed run makes exactly the batches an uninterrupted run makes.
"""
from __future__ import annotations

import hashlib
import json
import time
from dataclasses import asdict, dataclass, field
from dataclasses import fields
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np
import torch

from dexfg_framework.atomic import atomic_path
from dexfg_framework.errors import DexfgError
from dexfg_framework.shape.model import ShapeModel, ShapeModelConfig, training_indices
from dexfg_framework.shape.register import RegistrationConfig, registration_to
from dexfg_framework.shape.samples import SampleConfig, category_scale, sdf_samples

if TYPE_CHECKING:
    from dexfg_framework.objects.category import Category
    from dexfg_framework.objects.mesh import ObjectMesh


@dataclass(frozen=True)
class TrainConfig:
    steps: int = 1500
    instances_per_step: int = 8
    points_per_instance: int = 1536
    lr: float = 1e-3
    lr_codes: float = 2e-3
    w_surface: float = 1.0
    w_warp: float = 0.05
    w_pair: float = 0.5
    pair_eps: float = 0.3
    pair_points: int = 256  # per instance and step
    w_code: float = 1e-3
    w_ident: float = 1.0
    warp_prior: str = "box"  # "box", "identity" or "registration": what the point-wise warp regulariser pulls towards
    checkpoint_every: int = 250
    seed: int = 0
    model: ShapeModelConfig = field(default_factory=ShapeModelConfig)
    samples: SampleConfig = field(default_factory=SampleConfig)
    registration: RegistrationConfig = field(default_factory=RegistrationConfig)  # for warp_prior registration


WARP_PRIORS = ("box", "identity", "registration")
NESTED = ("samples", "model", "registration")


def train_config_for(category: Category, **overrides) -> TrainConfig:
    """The category's training settings: TrainConfig defaults, then category.yaml's
    ``shape_training``, then ``overrides`` (values that are None are ignored).

    Unknown names and values of the wrong kind are refused naming category.yaml and the field.
    """
    where = f"{category.folder / 'category.yaml'}: shape_training"
    given = {k: v for k, v in overrides.items() if v is not None}
    config_from_dict(given, "command line: --set")  # a bad name or value is refused naming where it came from
    settings = {**dict(category.spec.shape_training)}
    for key, value in given.items():
        if isinstance(value, dict) and isinstance(settings.get(key), dict):
            value = {**settings[key], **value}  # nested settings (samples, model) merge
        settings[key] = value
    return config_from_dict(settings, where)


def config_from_dict(settings: dict, where: str = "shape_training") -> TrainConfig:
    """A TrainConfig from a flat mapping (``samples``, ``model``, ``registration`` may be nested mappings)."""
    def build(cls, values: dict, prefix: str):
        defaults = cls()
        known = sorted(f.name for f in fields(cls))
        kw = {}
        for key, value in values.items():
            if key not in known:
                raise DexfgError(f"{where}.{prefix}{key}: unknown setting (known: {', '.join(known)})")
            default = getattr(defaults, key)
            if key in NESTED:
                if not isinstance(value, dict):
                    raise DexfgError(f"{where}.{prefix}{key}: expected a mapping, got {value!r}")
                kw[key] = build(type(default), value, f"{prefix}{key}.")
                continue
            if isinstance(default, tuple):  # a list of numbers
                ok = (isinstance(value, (list, tuple)) and len(value) > 0
                      and all(isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v) for v in value))
                if ok:
                    value = tuple(float(v) for v in value)
            elif isinstance(default, str):
                ok = isinstance(value, str)
            elif isinstance(value, bool):
                ok = False
            elif isinstance(default, int):
                ok = isinstance(value, int)
            else:  # float: ints are taken too
                ok = isinstance(value, (int, float)) and bool(np.isfinite(value))
            if not ok:
                kind = "a list of numbers" if isinstance(default, tuple) else type(default).__name__
                raise DexfgError(f"{where}.{prefix}{key}: expected {kind}, got {value!r}")
            kw[key] = float(value) if isinstance(default, float) else value
        return cls(**kw)

    cfg = build(TrainConfig, settings, "")
    if cfg.warp_prior not in WARP_PRIORS:
        raise DexfgError(f"{where}.warp_prior: {cfg.warp_prior!r} is not one of {', '.join(WARP_PRIORS)}")
    if cfg.steps < 1 or cfg.instances_per_step < 1 or cfg.points_per_instance < 1:
        raise DexfgError(f"{where}: steps, instances_per_step and points_per_instance must be positive")
    return cfg


def _config_hash(cfg: TrainConfig, instances: list[str], scale: float) -> str:
    blob = json.dumps({"cfg": asdict(cfg), "instances": instances, "scale": scale}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def clamp(x: torch.Tensor, delta: float) -> torch.Tensor:
    return torch.clamp(x, -delta, delta)


def shape_losses(model: ShapeModel, x: torch.Tensor, sdf: torch.Tensor, rows: torch.Tensor, cfg: TrainConfig,
                 gen: torch.Generator, prior: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
    """The training loss terms for (I, P, 3) samples ``x`` with (I, P) ``sdf`` of code rows ``rows`` (I,).

    ``prior`` (I, P, 3): where the warp prior puts each sample in template space (normalised,
    see :func:`warp_prior_targets`); without it the prior is the identity.
    """
    I, P, _ = x.shape
    codes = model.codes[rows]  # (I, latent)
    c = codes[:, None].expand(I, P, -1).reshape(I * P, -1)
    u = model.warp(x.reshape(-1, 3), c)
    pred = model.template(u).reshape(I, P)
    delta = model.cfg.clamp
    terms = {"sdf": (clamp(pred, delta) - clamp(sdf, delta)).abs().mean()}
    on = sdf == 0  # samples exactly on the surface: the warped surface must lie on the template's
    terms["surface"] = pred[on].abs().mean() if on.any() else pred.new_zeros(())
    near = (sdf.abs() < delta).reshape(-1)
    prior = x if prior is None else prior
    disp = (u - prior.reshape(-1, 3)).pow(2).sum(-1)
    terms["warp"] = disp[near].mean() if near.any() else disp.mean()
    # point pairs: a near-surface point and a neighbour 1-3 % of the size away
    k = min(cfg.pair_points, P)
    p = x[:, :k].reshape(-1, 3)
    off = torch.randn(p.shape, generator=gen, dtype=p.dtype).to(p.device) * 0.02
    cp = codes[:, None].expand(I, k, -1).reshape(I * k, -1)
    du = model.warp(p + off, cp) - u.reshape(I, P, 3)[:, :k].reshape(-1, 3)
    stretch = du.norm(dim=-1) / off.norm(dim=-1).clamp_min(1e-6)
    terms["pair"] = torch.relu((stretch - 1.0).abs() - cfg.pair_eps).pow(2).mean()
    terms["code"] = codes.pow(2).sum(-1).mean()
    ident = rows == 0
    if ident.any():
        d0 = (u.reshape(I, P, 3)[ident] - x[ident]).pow(2).sum(-1)
        terms["ident"] = d0.mean()
    else:
        terms["ident"] = pred.new_zeros(())
    terms["total"] = (terms["sdf"] + cfg.w_surface * terms["surface"] + cfg.w_warp * terms["warp"] + cfg.w_pair * terms["pair"]
                      + cfg.w_code * terms["code"] + cfg.w_ident * terms["ident"])
    return terms


def box_align(x: torch.Tensor, box: torch.Tensor, template_box: torch.Tensor) -> torch.Tensor:
    """(I, P, 3) points of instances with (I, 2, 3) boxes -> the same points with each box laid onto (2, 3)."""
    lo, hi = box[:, None, 0], box[:, None, 1]
    t_lo, t_hi = template_box[0], template_box[1]
    return t_lo + (x - lo) * (t_hi - t_lo) / (hi - lo).clamp_min(1e-6)


def warp_prior_targets(objs: list, points_n: np.ndarray, scale: float, cfg: TrainConfig, template) -> np.ndarray:
    """(I, N, 3) where the warp prior ``cfg.warp_prior`` sends (I, N, 3) normalised samples of ``objs``.

    ``template``: the template instance (an ObjectMesh); box and registration priors lay each
    instance onto it. Registrations are fitted once and cached (DEXFG_CACHE/registrations).
    """
    if cfg.warp_prior == "identity":
        return points_n.copy()
    out = np.empty_like(points_n)
    for i, (obj, x) in enumerate(zip(objs, points_n)):
        out[i] = instance_prior(obj, x, scale, cfg.warp_prior, template, cfg.registration, cfg.seed)
    return out


def instance_prior(obj: ObjectMesh, x_n: np.ndarray, scale: float, warp_prior: str, template,
                   registration: RegistrationConfig = RegistrationConfig(), seed: int = 0) -> np.ndarray:
    """(N, 3) normalised points of ``obj`` -> (N, 3) their prior template-space positions."""
    if warp_prior == "identity":
        return np.array(x_n, copy=True)
    x = torch.as_tensor(np.asarray(x_n), dtype=torch.float32)
    if warp_prior == "box":
        box = torch.as_tensor(obj.mesh.bounds / scale, dtype=torch.float32)
        tbox = torch.as_tensor(template.mesh.bounds / scale, dtype=torch.float32)
        return box_align(x[None], box[None], tbox)[0].numpy()
    if warp_prior == "registration":
        if obj.name == template.name and np.array_equal(obj.mesh.vertices, template.mesh.vertices):
            return np.array(x_n, copy=True)  # the template instance onto itself
        field = registration_to(obj, template, registration, seed)
        with torch.no_grad():
            return (field(x * scale) / scale).numpy()
    raise DexfgError(f"warp prior {warp_prior!r} is not one of {', '.join(WARP_PRIORS)}")


def training_data(category: Category, cfg: TrainConfig) -> tuple[list, float, np.ndarray, np.ndarray]:
    """The training instances (template first), the category scale and (I, N, 3), (I, N) samples."""
    objs = [category.instance(i) for i in training_indices(category)]
    scale = category_scale(objs)
    pts, sdf = zip(*(sdf_samples(o, scale, cfg.samples, seed=cfg.seed) for o in objs))
    return objs, scale, np.stack(pts), np.stack(sdf)


def train_shape_model(category: Category, out: str | Path, cfg: TrainConfig = TrainConfig(), resume: bool = True,
                      progress: Callable[[int, dict], None] | None = None, command: str = "") -> ShapeModel:
    """Train ``category``'s shape model and write it to ``out`` (safetensors); returns the model.

    A checkpoint ``out + '.ckpt'`` is kept while training and removed when ``out`` is written.
    """
    out = Path(out)
    ckpt = out.with_name(out.name + ".ckpt")
    t_data = time.perf_counter()
    objs, scale, pts, sdf = training_data(category, cfg)
    if 0 not in category.train_indices:
        raise DexfgError(f"category {category.name!r}: the template instance 0 is in the test split; "
                         "it must be a training instance")
    names = [o.name for o in objs]
    key = _config_hash(cfg, names, scale)
    torch.manual_seed(cfg.seed)
    model = ShapeModel(cfg.model, len(objs), scale, names)
    net_params = list(model.template.parameters()) + list(model.warp.parameters())
    opt = torch.optim.Adam([{"params": net_params, "lr": cfg.lr}, {"params": [model.codes], "lr": cfg.lr_codes}])
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=cfg.steps, eta_min=cfg.lr * 0.05)
    start, elapsed, history = 0, 0.0, []
    if resume and ckpt.is_file():
        try:
            state = torch.load(ckpt, map_location="cpu", weights_only=True)
        except Exception as e:  # a damaged checkpoint: say so, start again
            raise DexfgError(f"{ckpt}: cannot read the checkpoint ({type(e).__name__}: {e}); delete it "
                             "to start again") from None
        if state.get("config_hash") != key:
            raise DexfgError(f"{ckpt}: the checkpoint was made with another configuration or data "
                             f"({state.get('config_hash')} != {key}); delete it or use the same settings")
        model.load_state_dict(state["model"])
        opt.load_state_dict(state["optimizer"])
        sched.load_state_dict(state["scheduler"])
        start, elapsed, history = int(state["step"]), float(state["elapsed"]), list(state["history"])
    X = torch.as_tensor(pts)
    S = torch.as_tensor(sdf)
    B = torch.as_tensor(warp_prior_targets(objs, pts, scale, cfg, objs[0]), dtype=torch.float32)
    I_all, N = S.shape
    t0 = time.perf_counter()
    terms = {}
    for step in range(start, cfg.steps):
        gen = torch.Generator().manual_seed(cfg.seed * 1_000_003 + step)
        k = min(cfg.instances_per_step, I_all)
        rows = torch.randperm(I_all, generator=gen)[:k]
        if step % 2 == 0 and not (rows == 0).any():
            rows[0] = 0  # the template instance is seen every other step
        cols = torch.randint(0, N, (k, cfg.points_per_instance), generator=gen)
        x = X[rows[:, None], cols]
        s = S[rows[:, None], cols]
        opt.zero_grad(set_to_none=True)
        terms = shape_losses(model, x, s, rows, cfg, gen, B[rows[:, None], cols])
        terms["total"].backward()
        opt.step()
        sched.step()
        if step % 10 == 0 or step == cfg.steps - 1:
            history.append([step, terms["total"].item(), terms["sdf"].item()])
        done = step + 1
        if progress:
            progress(done, {k: v.item() for k, v in terms.items()})
        if done % cfg.checkpoint_every == 0 and done < cfg.steps:
            _save_checkpoint(ckpt, model, opt, sched, done, elapsed + time.perf_counter() - t0, history, key)
    wall = elapsed + time.perf_counter() - t0
    info = {"category": category.name, "command": command, "seed": cfg.seed, "steps": cfg.steps,
            "train_seconds": round(wall, 1), "data_seconds": round(t0 - t_data, 1),
            "final_loss": round(history[-1][1], 6) if history else None,
            "final_sdf_l1": round(history[-1][2], 6) if history else None,
            "train_config": asdict(cfg), "torch": torch.__version__, "threads": torch.get_num_threads(),
            "made": time.strftime("%Y-%m-%d %H:%M:%S"), "history": history[::10]}
    model.info = info
    model.save(out)
    if ckpt.is_file():
        ckpt.unlink()
    return model


def _save_checkpoint(path: Path, model, opt, sched, step: int, elapsed: float, history, key: str) -> None:
    with atomic_path(path) as tmp:
        torch.save({"model": model.state_dict(), "optimizer": opt.state_dict(), "scheduler": sched.state_dict(),
                    "step": step, "elapsed": elapsed, "history": history, "config_hash": key}, tmp)
