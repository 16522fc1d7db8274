"""Functional grasp synthesis end to end, for any registered hand (the paper's Alg. 1).

For each object instance of a category: the demonstration's contact maps (extracted on the
template instance, diffused to the others through the category's shape model), the hand mapping
from the demonstrating hand (the init), batched optimisation of every loss, and MuJoCo
refinement. :func:`synthesize` writes the grasps to a dataset folder and resumes an interrupted
run; the CLI (``dexfg synth``) is a thin layer over it.
"""
from __future__ import annotations

import hashlib
import json
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Callable, Literal

import torch

from dexfg_framework.errors import DexfgError
from dexfg_framework.retarget.mapping import MappingConfig, finger_assignment, finger_contact_counts, map_grasp
from dexfg_framework.sim.refine import RefineConfig
from dexfg_framework.synth.losses import LossWeights
from dexfg_framework.synth.optimize import OptimConfig, optimize_grasp
from dexfg_framework.synth.target import make_target

Init = Literal["mapping", "mean", "direct", "fingertip"]


@dataclass(frozen=True)
class SynthConfig:
    init: Init = "mapping"  # the paper's mapping, or an ablation init
    refine: bool = True
    seed: int = 0
    optim: OptimConfig = field(default_factory=OptimConfig)
    mapping: MappingConfig = field(default_factory=MappingConfig)
    refinement: RefineConfig = field(default_factory=RefineConfig)

    def as_dict(self) -> dict:
        return asdict(self)

    def hash(self) -> str:
        return hashlib.sha256(json.dumps(self.as_dict(), sort_keys=True).encode()).hexdigest()[:16]


def _pose(W: torch.Tensor) -> dict:
    from dexfg_framework.geometry.transforms import matrix_to_quaternion

    W = W.detach().double()
    return {"position": [round(float(x), 6) for x in W[0, :3, 3]],
            "quaternion_wxyz": [round(float(x), 6) for x in matrix_to_quaternion(W[0, :3, :3])],
            "frame": "palm frame of the hand in the object frame (object scaled by scale)"}


def _joints(model, q: torch.Tensor) -> tuple[dict, dict]:
    q = q.detach().double()
    full = model.full_joint_angles(q)[0]
    return ({n: round(float(v), 6) for n, v in zip(model.actuated_joint_names, q[0])},
            {n: round(float(v), 6) for n, v in zip(model.joint_names, full)})


class Synthesizer:
    """Everything loaded once for one (hand, category) pair."""

    def __init__(self, hand: str, category: str, config: SynthConfig = SynthConfig(), registry=None):
        from dexfg_framework.contact.demo import load_demo
        from dexfg_framework.contact.extract import extract_contact
        from dexfg_framework.hands.model import HandModel
        from dexfg_framework.registry import get_registry

        self.registry = registry or get_registry()
        self.cfg = config
        self.model = HandModel.from_name(hand, self.registry)
        self.category = self.registry.category(category)
        paths = self.category.demo_paths()
        if not paths:
            raise DexfgError(f"category {category!r} has no demonstration (category.yaml demos: [])")
        self.demo = load_demo(paths[0], self.registry, category=self.category)
        if self.demo.hand_model is None:
            raise DexfgError(f"{paths[0]}: synthesis needs a demonstration by a registered hand (its joints)")
        self.maps = extract_contact(self.demo.object, self.demo.hand)
        self.finger_map = finger_assignment(self.model, finger_contact_counts(self.maps))
        self._corr = None
        self.scale = float(self.model.spec.object_scale)

    @property
    def correspondence(self):
        if self._corr is None:
            from dexfg_framework.shape.correspond import Correspondence

            self._corr = Correspondence.for_category(self.category)
        return self._corr

    def contact_for(self, obj):
        """The demonstration's contact maps on ``obj`` (diffused unless it is the demo's own)."""
        if obj.name == self.demo.object.name:
            return self.maps
        from dexfg_framework.shape.correspond import diffuse_contact

        return diffuse_contact(self.maps, self.demo.object, obj, self.correspondence)

    def initial_grasp(self, init: Init | None = None) -> tuple[torch.Tensor, dict]:
        """(1, Ja) initial joints by ``init`` and the mapping's figures."""
        init = init or self.cfg.init
        m, human = self.model, self.demo.hand_model
        info: dict = {"init": init}
        if init == "mean":
            q = (torch.as_tensor(m.lower, dtype=torch.float64) + torch.as_tensor(m.upper, dtype=torch.float64))[None] / 2
        elif init == "direct":
            from dexfg_framework.retarget.mapping import _start_angles

            q = m.from_canonical(_start_angles(human.to_canonical(self.demo.q), self.finger_map), torch.float64)
        else:
            cfg = self.cfg.mapping if init == "mapping" else replace(self.cfg.mapping, a2=0.0)
            res = map_grasp(human, self.demo.q, m, self.finger_map, cfg)
            q = res.q
            info.update({"cost_start": round(res.cost_start, 5), "cost": round(res.cost, 5),
                         "task_term": round(res.task_term, 5), "joint_term": round(res.joint_term, 5),
                         "evaluations": res.evaluations, "status": res.status})
        return q, info

    def synthesize_one(self, instance, render: str | Path | None = None) -> dict:
        """One grasp record for an instance (index or name) of the category."""
        t0 = time.perf_counter()
        obj = self.category.instance(instance)
        maps = self.contact_for(obj)
        t_contact = time.perf_counter()
        q0, map_info = self.initial_grasp()
        t_map = time.perf_counter()
        target = make_target(maps, obj, self.finger_map, self.scale)
        W0 = self.demo.wrist.clone().double()
        W0[:, :3, 3] *= self.scale
        if maps is not self.maps:  # carry the palm with the contact: shift by the contact centroid's move
            c_src = self.maps.object_points[self.maps.object_in_contact].mean(0)
            c_dst = maps.object_points[maps.object_in_contact].mean(0) if maps.object_in_contact.any() else c_src
            W0[0, :3, 3] += torch.as_tensor((c_dst - c_src) * self.scale)
        res = optimize_grasp(self.model, target, q0.float(), W0.float(), self.cfg.optim, seed=self.cfg.seed)
        t_opt = time.perf_counter()
        q_opt, W_opt = res.q.double(), res.wrist.double()
        record = {"key": obj.name, "hand": self.model.name, "hand_spec_hash": self.model.description.spec_hash(),
                  "category": self.category.name, "instance": obj.name, "instance_index": obj.index,
                  "scale": self.scale, "demo": self.demo.path.name, "finger_map": self.finger_map,
                  "mapping": map_info, "losses": {k: round(v, 6) for k, v in res.terms.items()},
                  "best_seed": res.best_seed, "convergence_step": res.convergence_step(),
                  "loss_start": round(float(res.history[0].min()), 6),
                  "loss_curve": [round(float(v), 4) for v in res.history.min(1)]}
        aq, fq = _joints(self.model, q_opt)
        record["optimized"] = {"q": aq, "q_full": fq, "wrist": _pose(W_opt)}
        q_final, W_final = q_opt, W_opt
        if self.cfg.refine:
            from dexfg_framework.sim.refine import refine_grasp

            rr = refine_grasp(self.model, target.obj, q_opt, W_opt, self.cfg.refinement)
            aq, fq = _joints(self.model, rr.q)
            record["refined"] = {"q": aq, "q_full": fq, "wrist": _pose(rr.wrist),
                                 "penetration_before_mm": round(rr.penetration_before * 1000, 3),
                                 "penetration_after_mm": round(rr.penetration_after * 1000, 3),
                                 "contacts": rr.contacts}
            q_final, W_final = rr.q, rr.wrist
        else:
            record["refined"] = None
        t_end = time.perf_counter()
        record["timing"] = {"contact": round(t_contact - t0, 3), "mapping": round(t_map - t_contact, 3),
                            "optimization": round(t_opt - t_map, 3), "refinement": round(t_end - t_opt, 3),
                            "total": round(t_end - t0, 3)}
        if render:
            from dexfg_framework.contact.posed_hand import PosedHand
            from dexfg_framework.contact.render import render_grasp_views

            hand = PosedHand.from_model(self.model, q_final.double(), W_final.double())
            render_grasp_views(target.obj, hand, render, title=f"{self.model.name} on {obj.name} "
                               f"({'refined' if self.cfg.refine else 'optimised'})")
        return record


def synthesize(hand: str, category: str, out: str | Path, instances: list | None = None,
               config: SynthConfig = SynthConfig(), render: bool = False, registry=None,
               progress: Callable[[int, int, str], None] | None = None):
    """Synthesise grasps for ``instances`` (default: every instance) into the dataset ``out``.

    Resumes: instances already in the dataset are skipped. Returns the GraspDataset.
    """
    from dexfg_framework import __version__
    from dexfg_framework.synth.dataset import GraspDataset

    syn = Synthesizer(hand, category, config, registry)
    cat = syn.category
    idx = list(range(cat.n_instances)) if instances is None else [cat.index_of(i) for i in instances]
    names = [cat.instance_name(i) for i in idx]
    manifest = {"framework_version": __version__, "hand": syn.model.name,
                "hand_spec_hash": syn.model.description.spec_hash(), "category": cat.name,
                "config_hash": config.hash(), "config": config.as_dict(), "seed": config.seed,
                "instances": names, "demo": str(syn.demo.path.name)}
    ds = GraspDataset.create_or_resume(out, manifest, {"hand": hand, "category": category, **config.as_dict()})
    todo = [(i, n) for i, n in zip(idx, names) if n not in ds]
    for k, (i, name) in enumerate(todo):
        if progress:
            progress(k, len(todo), name)
        png = Path(out) / "renders" / f"{name}.png" if render else None
        record = syn.synthesize_one(i, render=png)
        ds.append(record)
    if progress:
        progress(len(todo), len(todo), "")
    return ds


def instance_list(category, instances: list[str] | None, objects: int | None) -> list[int] | None:
    """Instances from ``--instances`` names/indices or the first ``--objects`` N."""
    if instances:
        return [category.index_of(i) for i in instances]
    if objects is not None:
        if objects < 1:
            raise DexfgError(f"--objects {objects}: give at least 1")
        return list(range(min(objects, category.n_instances)))
    return None


def config_with(base: SynthConfig = SynthConfig(), steps: int | None = None, seeds: int | None = None,
                init: str | None = None, refine: bool | None = None, seed: int | None = None,
                off: tuple[str, ...] = ()) -> SynthConfig:
    """A SynthConfig with CLI-style overrides (``off``: loss weights set to 0)."""
    optim = base.optim
    if steps is not None:
        optim = replace(optim, steps=steps)
    if seeds is not None:
        optim = replace(optim, seeds=seeds)
    if off:
        bad = [n for n in off if n not in LossWeights.__dataclass_fields__]
        if bad:
            raise DexfgError(f"--off {', '.join(bad)}: not a loss weight (have "
                             f"{', '.join(LossWeights.__dataclass_fields__)})")
        optim = replace(optim, weights=optim.weights.without(*off))
    kw = {"optim": optim}
    if init is not None:
        if init not in ("mapping", "mean", "direct", "fingertip"):
            raise DexfgError(f"--init {init!r}: choose mapping, mean, direct or fingertip")
        kw["init"] = init
    if refine is not None:
        kw["refine"] = refine
    if seed is not None:
        kw["seed"] = seed
    return replace(base, **kw)
