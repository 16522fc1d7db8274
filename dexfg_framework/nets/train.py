"""Training DexFG-Net's grasp networks on a :class:`~dexfg_framework.nets.data.TrainingSet`.

Sampler (the paper's L_VGS): 0.1 L_KL + 30 L_v + 0.5 L_q + w_synthesis (L_C + L_A + L_IP + L_SP),
with L_v the mean squared distance of the hand's surface samples (cm^2) between the decoded and
the training grasp, L_q the L1 joint error (rad), and the synthesis terms those of
:func:`~dexfg_framework.optim.losses.grasp_losses` on the decoded grasp against the object's
diffused demonstration contact (gesture terms off).

RefineNet (the paper's L_IGR): from training grasps perturbed beyond the augmentation noise, K
residual steps, each scored by L_D (the refined grasp's distance to its input: L1 joints, cm
translation, rotation angle) + w_synthesis (L_C + L_A + w_penetration L_IP + L_SP); the steps'
losses are averaged.

Each step draws ``objects_per_step`` objects and ``grasps_per_object`` grasps of each from a
generator seeded by (seed, step), so a resumed run makes exactly the batches an uninterrupted one
makes. Checkpoints (``OUT.ckpt``, ``torch.save`` of tensors only, read with ``weights_only=True``)
every ``checkpoint_every`` steps; the weights file is written atomically at the end and the
checkpoint removed.
"""
from __future__ import annotations

import hashlib
import json
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Callable

import torch
from torch import Tensor

from dexfg_framework.atomic import atomic_path
from dexfg_framework.errors import DexfgError
from dexfg_framework.geometry.transforms import rotation_angle
from dexfg_framework.nets.data import AugmentConfig, ObjectGrasps, TrainingSet, augment, perturb
from dexfg_framework.nets.features import RefineFeatures, object_input
from dexfg_framework.nets.grasp import GraspCoder
from dexfg_framework.nets.networks import GraspCVAE, RefineConfig, RefineNet, SamplerConfig
from dexfg_framework.nets.weights import save_net
from dexfg_framework.optim.losses import LossWeights, grasp_losses
from dexfg_framework.versions import package_versions

CM = 100.0
#: the synthesis terms the networks are trained with: L_C, L_A, L_IP, L_SP (no gesture term)
SYNTHESIS_WEIGHTS = LossWeights().without("lambda3", "lambda4", "lambda5")


@dataclass(frozen=True)
class SamplerTrainConfig:
    steps: int = 2000
    objects_per_step: int = 4
    grasps_per_object: int = 8
    points: int = 1024  # object points the PointNet sees
    lr: float = 1e-3
    w_kl: float = 0.1
    w_vertex: float = 30.0
    w_joints: float = 0.5
    w_synthesis: float = 0.1
    kl_warmup: int = 200  # steps over which the KL weight ramps up from 0
    seed: int = 0
    checkpoint_every: int = 250
    net: SamplerConfig = field(default_factory=SamplerConfig)
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    weights: LossWeights = SYNTHESIS_WEIGHTS


@dataclass(frozen=True)
class RefineTrainConfig:
    steps: int = 1500
    objects_per_step: int = 4
    grasps_per_object: int = 8
    lr: float = 1e-3
    w_distance: float = 1.0
    w_synthesis: float = 1.0
    # L_IP's weights (lambda6, hand_in_object) times this. Measured on a toy set (allegro, two mugs):
    # at 1 the contact terms keep a perturbed hand where it sank; at 3 a palm pushed 1.2 cm in comes
    # out (penetration volume 22.5 -> 8.4 cm^3) with its contact kept; at 10 grasps lose their grip
    # (sampled-and-refined mugs: SR 3/6 without RefineNet, 0/6 with it at 10)
    w_penetration: float = 3.0
    perturb_joints: float = 0.15  # rad
    perturb_translation: float = 0.01  # m
    perturb_rotation: float = 0.1  # rad
    seed: int = 0
    checkpoint_every: int = 250
    net: RefineConfig = field(default_factory=RefineConfig)
    weights: LossWeights = SYNTHESIS_WEIGHTS


def _batch(data: TrainingSet, gen: torch.Generator, objects: int, grasps: int) -> list[tuple[ObjectGrasps, Tensor]]:
    """(object, (grasps,) indices of its grasps) for ``objects`` objects drawn without replacement."""
    pick = torch.randperm(len(data.objects), generator=gen)[:objects]
    out = []
    for i in pick.tolist():
        o = data.objects[i]
        out.append((o, torch.randint(0, len(o.q), (grasps,), generator=gen)))
    return out


class _Trainer:
    """A network, its optimiser and schedule, and the step both kinds share: a seeded batch of
    objects, each one's terms (:meth:`object_terms`) backpropagated, their means returned."""

    net: torch.nn.Module

    def __init__(self, data: TrainingSet, cfg: SamplerTrainConfig | RefineTrainConfig, make_net):
        self.data, self.cfg = data, cfg
        self.coder = GraspCoder(data.model)
        torch.manual_seed(cfg.seed)
        self.net = make_net(self.coder.size)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=cfg.lr)
        self.sched = torch.optim.lr_scheduler.CosineAnnealingLR(self.opt, T_max=max(cfg.steps, 1), eta_min=cfg.lr * 0.05)

    def object_terms(self, obj: ObjectGrasps, idx: Tensor, gen: torch.Generator, step: int) -> dict[str, Tensor]:
        raise NotImplementedError

    def step(self, step: int) -> dict[str, float]:
        cfg = self.cfg
        gen = torch.Generator().manual_seed(cfg.seed * 1_000_003 + step)
        self.opt.zero_grad(set_to_none=True)
        sums: dict[str, float] = {}
        batch = _batch(self.data, gen, cfg.objects_per_step, cfg.grasps_per_object)
        for obj, idx in batch:
            terms = self.object_terms(obj, idx, gen, step)
            (terms["total"] / len(batch)).backward()
            for name, v in terms.items():
                sums[name] = sums.get(name, 0.0) + float(v.detach()) / len(batch)
        torch.nn.utils.clip_grad_norm_(self.net.parameters(), 10.0)
        self.opt.step()
        self.sched.step()
        return sums


class SamplerTrainer(_Trainer):
    """The CVAE and its terms."""

    cfg: SamplerTrainConfig
    net: GraspCVAE

    def __init__(self, data: TrainingSet, cfg: SamplerTrainConfig):
        super().__init__(data, cfg, lambda size: GraspCVAE(size, len(data.categories), cfg.net))

    def losses(self, obj: ObjectGrasps, q: Tensor, W: Tensor, points: Tensor, gen: torch.Generator,
               kl_weight: float) -> dict[str, Tensor]:
        """Every term for (k, Ja) / (k, 4, 4) grasps of ``obj`` seen with (N, 4) ``points``."""
        cfg, model, net = self.cfg, self.data.model, self.net
        k = q.shape[0]
        g = self.coder.encode(q, W)
        feature = net.object_feature(points[None], torch.tensor([obj.category_index])).expand(k, -1)
        mu, logvar = net.encode(feature, g)
        z = mu + torch.randn(mu.shape, generator=gen) * (0.5 * logvar).exp()
        q_hat, W_hat = self.coder.decode(net.decode(feature, z))
        with torch.no_grad():
            V, _ = model.surface_points(model.forward_kinematics(q, W))
        V_hat, _ = model.surface_points(model.forward_kinematics(q_hat, W_hat))
        out = {"kl": (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp()).sum(-1)).mean(),
               "vertex": ((V_hat - V) * CM).pow(2).sum(-1).mean(),
               "joints": (q_hat - q).abs().sum(-1).mean()}
        out["synthesis"] = grasp_losses(model, q_hat, W_hat, obj.target, q, W, cfg.weights)["total"].mean() \
            if cfg.w_synthesis else torch.zeros(())
        out["total"] = (kl_weight * cfg.w_kl * out["kl"] + cfg.w_vertex * out["vertex"] + cfg.w_joints * out["joints"]
                        + cfg.w_synthesis * out["synthesis"])
        return out

    def object_terms(self, obj: ObjectGrasps, idx: Tensor, gen: torch.Generator, step: int) -> dict[str, Tensor]:
        cfg = self.cfg
        kl_weight = min(1.0, (step + 1) / cfg.kl_warmup) if cfg.kl_warmup else 1.0
        q, W = augment(self.data.model, obj, obj.q[idx], obj.wrist[idx], gen, cfg.augment)
        points = object_input(obj.target, cfg.points, seed=int(torch.randint(0, 2 ** 31, (1,), generator=gen)))
        return self.losses(obj, q, W, points, gen, kl_weight)


def refine_steps(net: RefineNet, coder: GraspCoder, features: RefineFeatures, g: Tensor, category: Tensor,
                 iterations: int) -> list[Tensor]:
    """The K grasp vectors of ``iterations`` residual steps from (B, G) ``g`` (features recomputed at
    each step from the current grasp, without gradient through them)."""
    out = []
    for _ in range(iterations):
        q, W = coder.decode(g)
        with torch.no_grad():
            f = features(q, W)
        g = net(f, g, category)
        out.append(g)
    return out


def grasp_distance(coder: GraspCoder, g1: Tensor, g2: Tensor) -> Tensor:
    """(B,) L_D: L1 joints (rad) + translation (cm, L1) + rotation angle (rad) between grasp vectors."""
    q1, W1 = coder.decode(g1)
    q2, W2 = coder.decode(g2)
    return ((q1 - q2).abs().sum(-1) + ((W1[:, :3, 3] - W2[:, :3, 3]) * CM).abs().sum(-1)
            + rotation_angle(W1[:, :3, :3], W2[:, :3, :3]))


class RefineTrainer(_Trainer):
    """The RefineNet and its terms."""

    cfg: RefineTrainConfig
    net: RefineNet

    def __init__(self, data: TrainingSet, cfg: RefineTrainConfig):
        super().__init__(data, cfg, lambda size: RefineNet(size, RefineFeatures.size, len(data.categories), cfg.net))
        self._features: dict[str, RefineFeatures] = {}
        self.weights = replace(cfg.weights, lambda6=cfg.weights.lambda6 * cfg.w_penetration,
                               hand_in_object=cfg.weights.hand_in_object * cfg.w_penetration)

    def features(self, obj: ObjectGrasps) -> RefineFeatures:
        key = f"{obj.category}/{obj.instance}"
        if key not in self._features:
            self._features[key] = RefineFeatures(self.data.model, obj.target)
        return self._features[key]

    def losses(self, obj: ObjectGrasps, q: Tensor, W: Tensor) -> dict[str, Tensor]:
        """Every term for (k, Ja) / (k, 4, 4) (perturbed) grasps of ``obj``, averaged over the K steps."""
        cfg, model = self.cfg, self.data.model
        g0 = self.coder.encode(q, W)
        cat = torch.full((q.shape[0],), obj.category_index)
        steps = refine_steps(self.net, self.coder, self.features(obj), g0, cat, cfg.net.iterations)
        out = {"distance": torch.zeros(()), "synthesis": torch.zeros(())}
        for g in steps:
            qg, Wg = self.coder.decode(g)
            out["distance"] = out["distance"] + grasp_distance(self.coder, g, g0).mean() / len(steps)
            out["synthesis"] = out["synthesis"] + grasp_losses(model, qg, Wg, obj.target, q, W,
                                                               self.weights)["total"].mean() / len(steps)
        out["total"] = cfg.w_distance * out["distance"] + cfg.w_synthesis * out["synthesis"]
        return out

    def object_terms(self, obj: ObjectGrasps, idx: Tensor, gen: torch.Generator, step: int) -> dict[str, Tensor]:
        cfg = self.cfg
        q, W = perturb(self.data.model, obj.q[idx], obj.wrist[idx], gen, cfg.perturb_joints,
                       cfg.perturb_translation, cfg.perturb_rotation)
        return self.losses(obj, q, W)


def _config_key(kind: str, cfg, data: TrainingSet) -> str:
    text = json.dumps({"kind": kind, "config": asdict(cfg), "data": data.fingerprint(),
                       "categories": data.categories}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def train_network(kind: str, data: TrainingSet, out: str | Path, cfg: SamplerTrainConfig | RefineTrainConfig,
                  resume: bool = True, progress: Callable[[int, dict], None] | None = None,
                  command: str = "") -> Path:
    """Train the ``kind`` ('sampler' or 'refine') network on ``data`` and write it to ``out``."""
    out = Path(out)
    ckpt = out.with_name(out.name + ".ckpt")
    trainer: SamplerTrainer | RefineTrainer = (SamplerTrainer(data, cfg) if kind == "sampler"  # type: ignore[arg-type]
                                               else RefineTrainer(data, cfg))  # type: ignore[arg-type]
    key = _config_key(kind, cfg, data)
    start, elapsed, history = 0, 0.0, []
    if resume and ckpt.is_file():
        try:
            state = torch.load(ckpt, map_location="cpu", weights_only=True)
        except Exception as e:  # a damaged checkpoint: say so
            raise DexfgError(f"{ckpt}: cannot read the checkpoint ({type(e).__name__}: {e}); delete it "
                             "to start again") from None
        if state.get("config_hash") != key:
            raise DexfgError(f"{ckpt}: the checkpoint was made with another configuration or data "
                             f"({state.get('config_hash')} != {key}); delete it or use the same settings")
        trainer.net.load_state_dict(state["model"])
        trainer.opt.load_state_dict(state["optimizer"])
        trainer.sched.load_state_dict(state["scheduler"])
        start, elapsed, history = int(state["step"]), float(state["elapsed"]), list(state["history"])
    t0 = time.perf_counter()
    trainer.net.train()
    for step in range(start, cfg.steps):
        terms = trainer.step(step)
        if step % 10 == 0 or step == cfg.steps - 1:
            history.append([step] + [round(terms[k], 6) for k in sorted(terms)])
        done = step + 1
        if progress:
            progress(done, terms)
        if done % cfg.checkpoint_every == 0 and done < cfg.steps:
            with atomic_path(ckpt) as tmp:
                torch.save({"model": trainer.net.state_dict(), "optimizer": trainer.opt.state_dict(),
                            "scheduler": trainer.sched.state_dict(), "step": done,
                            "elapsed": elapsed + time.perf_counter() - t0, "history": history,
                            "config_hash": key}, tmp)
    wall = elapsed + time.perf_counter() - t0
    names = sorted(terms) if cfg.steps > start else []
    info = {"command": command, "seed": cfg.seed, "steps": cfg.steps, "train_seconds": round(wall, 1),
            "train_config": asdict(cfg), "data": data.describe(), "history_columns": ["step", *names],
            "history": history[::5], "final_loss": history[-1][1 + names.index("total")] if history and names else None,
            "versions": package_versions(), "threads": torch.get_num_threads(), "made": time.strftime("%Y-%m-%d %H:%M:%S")}
    trainer.net.eval()
    save_net(out, kind, trainer.net, data.model, data.categories, info)  # type: ignore[arg-type]
    if ckpt.is_file():
        ckpt.unlink()
    return out


def config_for(kind: str, steps: int | None = None, seed: int | None = None, **settings):
    """The training config of ``kind`` with overrides (``settings``: any field, nested ones as dicts)."""
    cfg: SamplerTrainConfig | RefineTrainConfig = SamplerTrainConfig() if kind == "sampler" else RefineTrainConfig()
    kw: dict = {}
    if steps is not None:
        kw["steps"] = steps
    if seed is not None:
        kw["seed"] = seed
    for name, value in settings.items():
        if name not in cfg.__dataclass_fields__:
            raise DexfgError(f"--set {name}: not a {kind} training setting (have {', '.join(cfg.__dataclass_fields__)})")
        current = getattr(cfg, name)
        if isinstance(value, dict) and hasattr(current, "__dataclass_fields__"):
            bad = [k for k in value if k not in current.__dataclass_fields__]
            if bad:
                raise DexfgError(f"--set {name}.{bad[0]}: not a setting of {name}")
            value = replace(current, **{k: tuple(v) if isinstance(v, list) else v for k, v in value.items()})
        kw[name] = value
    return replace(cfg, **kw)
