"""Functional grasp synthesis end to end, for any registered hand (the paper's Alg. 1).

For each object instance of a category: the demonstration's contact maps (extracted on the
template instance, diffused to the others through the category's shape model), the hand mapping
from the demonstrating hand (the init), batched optimisation of every loss, and MuJoCo
refinement. :func:`synthesize` writes the grasps to a dataset folder and resumes an interrupted
run; the CLI (``dexfg synth``) is a thin layer over it.
"""
from __future__ import annotations

import hashlib
import math
import json
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Literal, TYPE_CHECKING

import torch

from dexfg_framework import __version__
from dexfg_framework.atomic import atomic_path
from dexfg_framework.contact.demo import load_demo
from dexfg_framework.contact.extract import ContactParams, check_sides, extract_contact
from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.contact.render import render_grasp_views
from dexfg_framework.errors import DexfgError
from dexfg_framework.synth.executors import SynthTask, check_executor, run_tasks
from dexfg_framework.geometry.transforms import matrix_to_quaternion
from dexfg_framework.objects.mesh import ObjectMesh
from dexfg_framework.optim.losses import LossWeights, grasp_losses
from dexfg_framework.optim.optimize import OptimConfig
from dexfg_framework.optim.target import make_target
from dexfg_framework.planners.base import PlanProblem
from dexfg_framework.registry import get_registry
from dexfg_framework.retarget.mapping import (MappingConfig, direct_joint_angles, finger_assignment,
                                              finger_contact_counts, map_grasp)
from dexfg_framework.shape.correspond import Correspondence, diffuse_contact
from dexfg_framework.sim.refine import RefineConfig, RefineResult, refine_grasp
from dexfg_framework.synth.dataset import GraspDataset, WriterLock, check_output_folder

if TYPE_CHECKING:
    from dexfg_framework.contact.extract import ContactMaps
    from dexfg_framework.objects.category import Category
    from dexfg_framework.registry.manager import Registry

Init = Literal["mapping", "mean", "direct", "fingertip"]


@dataclass(frozen=True)
class SynthConfig:
    planner: str = "dexfg"  # a registered planner (dexfg, dexpilot, graspit, contactgrasp, or a plugin's)
    grasps: int = 1  # grasps kept per object (the best ones of the planner's ranking)
    init: Init = "mapping"  # the paper's mapping, or an ablation init
    refine: bool = True
    seed: int = 0
    optim: OptimConfig = field(default_factory=OptimConfig)
    mapping: MappingConfig = field(default_factory=MappingConfig)
    refinement: RefineConfig = field(default_factory=RefineConfig)
    #: the category's demonstration the grasps are made from (its file name); None: the first
    demo: str | None = None
    #: which object samples within the contact distance are the demonstration's contact points O^c
    #: (its segment and anchor regions): "facing" (those the hand lies in front of) or "both"
    contact_sides: str = "both"

    def as_dict(self) -> dict:
        return asdict(self)

    def hash(self) -> str:
        """The settings' identity (a dataset's ``config_hash``). A setting added later is left out
        while it has the value that reproduces the earlier behaviour, so datasets made before it
        was added still resume."""
        d = self.as_dict()
        for path, neutral in HASH_NEUTRAL.items():
            *parents, leaf = path
            node = d
            for key in parents:
                node = node[key]
            if node.get(leaf) == neutral:
                del node[leaf]
        return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]


#: Settings added after datasets were made with this config, and the value that behaves as before.
HASH_NEUTRAL: dict[tuple[str, ...], object] = {
    ("optim", "weights", "coverage"): 0.0, ("optim", "weights", "surface_coverage"): 0.0,
    ("optim", "weights", "coverage_margin"): 0.3, ("optim", "weights", "spill"): 0.0,
    ("optim", "weights", "spill_distance"): 0.5, ("refinement", "close_deg"): 0.0,
    ("refinement", "close_prismatic"): 0.01, ("refinement", "close_contact_steps"): 300,
    ("refinement", "penetration_tolerance"): 0.0, ("refinement", "reopen_untouched"): False,
    ("mapping", "free_finger_weight"): 1.0, ("demo",): None, ("contact_sides",): "both"}


def pose_record(W: torch.Tensor) -> dict:
    """A (1, 4, 4) palm pose as a record's ``wrist`` field (rounded, wxyz quaternion)."""
    W = W.detach().double()
    return {"position": [round(float(x), 6) for x in W[0, :3, 3]],
            "quaternion_wxyz": [round(float(x), 6) for x in matrix_to_quaternion(W[0, :3, :3])],
            "frame": "palm frame of the hand in the object frame (object scaled by scale)"}


def joint_records(model, q: torch.Tensor) -> tuple[dict, dict]:
    """(1, Ja) joints as a record's ``q`` (actuated) and ``q_full`` (every movable joint) fields."""
    q = q.detach().double()
    full = model.full_joint_angles(q)[0]
    return ({n: round(float(v), 6) for n, v in zip(model.actuated_joint_names, q[0])},
            {n: round(float(v), 6) for n, v in zip(model.joint_names, full)})


def refined_record(model, rr: RefineResult, wrist: torch.Tensor | None = None) -> dict:
    """A MuJoCo refinement as a record's ``refined`` field (``wrist``: its palm pose carried into
    another frame; default the refinement's own)."""
    aq, fq = joint_records(model, rr.q)
    out = {"q": aq, "q_full": fq, "wrist": pose_record(rr.wrist if wrist is None else wrist),
           "penetration_before_mm": round(rr.penetration_before * 1000, 3),
           "penetration_after_mm": round(rr.penetration_after * 1000, 3), "contacts": rr.contacts}
    if rr.command is not None:  # the closing step's servo command (else the optimised joints hold it)
        out["command"] = joint_records(model, rr.command)[0]
    return out


class Synthesizer:
    """Everything loaded once for one (hand, category) pair."""

    def __init__(self, hand: str, category: str, config: SynthConfig = SynthConfig(),
                 registry: Registry | None = None,
                 device: str | torch.device = "cpu"):
        self.device = resolve_device(device)
        self.registry = registry or get_registry()
        self.cfg = config
        self.model = self.registry.hand_model(hand)
        self.category = self.registry.category(category)
        self.demo = load_demo(self.category.demo_path(config.demo), self.registry, category=self.category)
        #: the demonstrating HandModel, its (1, Jh) joints and (1, 4, 4) palm pose (object frame)
        self.human, self.demo_q, self.demo_wrist = self.demo.by_hand()
        self.maps = extract_contact(self.demo.object, self.demo.hand, ContactParams(sides=config.contact_sides))
        self.finger_contact = finger_contact_counts(self.maps)  # demo contact points per human finger
        self.finger_map = finger_assignment(self.model, self.finger_contact)
        self._corr = None
        self._planner = None
        self._initial: dict = {}  # init -> the initial grasp (object-independent)
        self.scale = float(self.model.spec.object_scale)

    @property
    def correspondence(self):
        if self._corr is None:
            self._corr = Correspondence.for_category(self.category)
        return self._corr

    def contact_for(self, obj: ObjectMesh):
        """The demonstration's contact maps on ``obj`` (diffused unless it is the demo's own)."""
        if obj.name == self.demo.object.name:
            return self.maps

        return diffuse_contact(self.maps, self.demo.object, obj, self.correspondence)

    def target_for(self, obj: ObjectMesh, maps: ContactMaps | None = None):
        """The GraspTarget of ``obj`` for this hand: the demo's contact on it (``maps``, default
        :meth:`contact_for`), relabelled by the finger map, object scaled by the hand's factor."""
        return make_target(self.contact_for(obj) if maps is None else maps, obj, self.finger_map, self.scale)

    def initial_grasp(self, init: Init | None = None) -> tuple[torch.Tensor, dict]:
        """(1, Ja) initial joints by ``init`` and the mapping's figures. It depends on the hand and
        the demonstration only, not on the object, so it is computed once per Synthesizer."""
        init = init or self.cfg.init
        if init not in self._initial:
            self._initial[init] = self._compute_initial_grasp(init)
        q, info = self._initial[init]
        return q.clone(), dict(info)

    def _compute_initial_grasp(self, init: Init) -> tuple[torch.Tensor, dict]:
        m, human = self.model, self.human
        info: dict = {"init": init}
        if init == "mean":
            q = (torch.as_tensor(m.lower, dtype=torch.float64) + torch.as_tensor(m.upper, dtype=torch.float64))[None] / 2
        elif init == "direct":
            q = m.from_canonical(direct_joint_angles(human.to_canonical(self.demo_q), self.finger_map), torch.float64)
        else:
            cfg = self.cfg.mapping if init == "mapping" else replace(self.cfg.mapping, a2=0.0)
            res = map_grasp(human, self.demo_q, m, self.finger_map, cfg,
                            finger_contact=self.finger_contact)
            q = res.q
            info.update({"cost_start": round(res.cost_start, 5), "cost": round(res.cost, 5),
                         "task_term": round(res.task_term, 5), "joint_term": round(res.joint_term, 5),
                         "evaluations": res.evaluations, "status": res.status})
        return q, info

    def planner(self):
        if self._planner is None:
            self._planner = self.registry.planner(self.cfg.planner)(self.cfg)
        return self._planner

    def synthesize_one(self, instance, render: str | Path | None = None) -> dict:
        """The first (best) grasp record for an instance (index or name) of the category."""
        return self.synthesize_object(instance, render=render)[0]

    def record_keys(self, name: str) -> list[str]:
        """Dataset keys of an instance's records: its name, or ``name#k`` for several grasps."""
        return [name] if self.cfg.grasps == 1 else [f"{name}#{k}" for k in range(self.cfg.grasps)]

    def synthesize_object(self, instance, render: str | Path | None = None) -> list[dict]:
        """``config.grasps`` grasp records for an instance (index, name, or an :class:`ObjectMesh`
        from a file, see :func:`~dexfg_framework.objects.mesh.mesh_instance`), best first
        (``render``: PNG of the best)."""
        return self.synthesize_objects([instance], [render])[0]

    def synthesize_objects(self, instances: list, renders: list | None = None) -> list[list[dict]]:
        """:meth:`synthesize_object` for several objects, their grasps optimised as one batch where
        the planner can (DexFG's: every object's seeds in one batch, each towards its own object;
        the same records as one object at a time, up to float rounding); other planners plan them
        one by one. Returns each object's records, in order."""
        renders = renders or [None] * len(instances)
        prepared = [self._prepare(i) for i in instances]
        t0 = time.perf_counter()
        problems = [p["problem"] for p in prepared]
        planner = self.planner()
        planned = planner.plan_many(problems, self.cfg.grasps, self.cfg.seed)
        t_opt = (time.perf_counter() - t0) / len(problems)
        return [self._records(p, g, t_opt, r) for p, g, r in zip(prepared, planned, renders)]

    def _prepare(self, instance) -> dict:
        """An object's contact, initial grasp, target and planning problem (and their times)."""
        t0 = time.perf_counter()
        obj = instance if isinstance(instance, ObjectMesh) else self.category.instance(instance)
        maps = self.contact_for(obj)
        if not maps.object_in_contact.any():
            raise DexfgError(f"{obj.source.get('source', obj.name)}: the demonstration's contact finds no counterpart "
                             f"on it through the {self.category.name} shape model (is it a {self.category.name}? "
                             f"is it placed in the category frame? see `dexfg categories align`); no grasp written")
        t_contact = time.perf_counter()
        q0, map_info = self.initial_grasp()
        t_map = time.perf_counter()
        target = self.target_for(obj, maps)
        on = self.device if self.planner().follows_device else torch.device("cpu")
        W0 = self.demo_wrist.clone().double()
        W0[:, :3, 3] *= self.scale
        if maps is not self.maps:  # carry the palm with the contact: shift by the contact centroid's move
            c_src = self.maps.object_points[self.maps.object_in_contact].mean(0)
            c_dst = maps.object_points[maps.object_in_contact].mean(0)
            W0[0, :3, 3] += torch.as_tensor((c_dst - c_src) * self.scale)
        target = target.to(on)
        problem = PlanProblem(self.model, target, q0.double().to(on), W0.to(on), self.human,
                              self.demo_q.double(), self.finger_map, self.scale, self.cfg)
        return {"obj": obj, "q0": q0, "map_info": map_info, "target": target, "W0": W0, "problem": problem,
                "contact": t_contact - t0, "mapping": t_map - t_contact, "setup": time.perf_counter() - t_map}

    def _records(self, prep: dict, planned: list, t_opt: float, render: str | Path | None) -> list[dict]:
        """The records of one object's planned grasps: refined in MuJoCo, losses, timing."""
        obj, q0, target, W0 = prep["obj"], prep["q0"], prep["target"], prep["W0"]
        base = {"hand": self.model.name, "hand_spec_hash": self.model.description.spec_hash(),
                "category": self.category.name, "instance": obj.name, "instance_index": obj.index,
                "scale": self.scale, "demo": self.demo.path.name, "finger_map": self.finger_map,
                "planner": self.cfg.planner, "mapping": prep["map_info"], "demo_wrist": pose_record(W0)}
        if obj.index < 0:  # a mesh file: the dataset keeps a copy (evaluated from it) and the code it was given
            base["object"] = {"mesh": object_file(obj.name), **obj.source,
                              "shape_code": [float(x) for x in self.correspondence.code(obj)],
                              "shape_scale": round(self.correspondence.scale_of(obj), 6)}
        records = []
        t_refine = 0.0
        for k, (key, g) in enumerate(zip(self.record_keys(obj.name), planned)):
            record, rr = self._record(key, k, g, base, target, q0, W0)
            if rr is not None:
                t_refine += rr.seconds
            if render and k == 0:
                q_final, W_final = (rr.q, rr.wrist) if rr is not None else (g.q, g.wrist)
                hand = PosedHand.from_model(self.model, q_final.double().cpu(), W_final.double().cpu())
                render_grasp_views(target.obj, hand, render, title=f"{self.model.name} ({self.cfg.planner}) on "
                                   f"{obj.name} ({'refined' if self.cfg.refine else 'optimised'})")
            records.append(record)
        n = max(len(records), 1)
        total = prep["contact"] + prep["mapping"] + prep["setup"] + t_opt + t_refine
        timing = {"contact": round(prep["contact"], 3), "mapping": round(prep["mapping"], 3),
                  "optimization": round(t_opt, 3), "refinement": round(t_refine, 3),
                  "total": round(total, 3), "grasps": len(records),
                  "per_grasp": round(total / n, 3), "planning_per_grasp": round(t_opt / n, 3)}
        for r in records:
            r["timing"] = timing
        return records

    def _record(self, key: str, k: int, g, base: dict, target, q0, W0):
        """One planned grasp's record (and its MuJoCo refinement, None when refinement is off)."""
        q_opt, W_opt = g.q.double(), g.wrist.double()
        with torch.no_grad():
            terms = grasp_losses(self.model, q_opt.float(), W_opt.float(), target, q0.float(),
                                 W0.float(), self.cfg.optim.weights)
        info = dict(g.info)
        record = {"key": key, **base, "grasp_index": k, "planner_score": round(g.score, 6),
                  "losses": {n: round(float(v[0]), 6) for n, v in terms.items()}}
        for field_name in ("convergence_step", "loss_start", "loss_curve"):
            if field_name in info:
                record[field_name] = info.pop(field_name)
        if "seed_index" in info:
            record["best_seed"] = info.pop("seed_index")
        record["planner_info"] = info
        aq, fq = joint_records(self.model, q_opt)
        record["optimized"] = {"q": aq, "q_full": fq, "wrist": pose_record(W_opt)}
        rr = None
        if self.cfg.refine:
            rr = refine_grasp(self.model, target.obj, q_opt.cpu(), W_opt.cpu(), self.cfg.refinement)
            record["refined"] = refined_record(self.model, rr)
        else:
            record["refined"] = None
        return record, rr


#: a worker's Synthesizers, kept across its tasks: (hand, category, config hash, device) -> Synthesizer
_SYNTHESIZERS: dict = {}


def run_task(task: SynthTask) -> list[dict]:
    """A task's records (in a worker, or in this process)."""
    torch.set_num_threads(max(1, task.threads))
    key = (task.hand, task.category, task.config.hash(), task.device)
    if key not in _SYNTHESIZERS:
        if len(_SYNTHESIZERS) >= 2:
            _SYNTHESIZERS.pop(next(iter(_SYNTHESIZERS)))
        _SYNTHESIZERS[key] = Synthesizer(task.hand, task.category, task.config, device=task.device)
    return _task_records(_SYNTHESIZERS[key], task)


def _task_records(syn: Synthesizer, task: SynthTask) -> list[dict]:
    objects = task.objects()
    per_object = syn.synthesize_objects([item for item, _ in objects], [render for _, render in objects])
    return [r for records in per_object for r in records]


def object_file(name: str) -> str:
    """Where a dataset keeps the mesh of an object given as a file (relative to the dataset folder)."""
    return f"objects/{name}.ply"


def resolve_device(device: str | torch.device) -> torch.device:
    """``cpu``, ``cuda`` or ``cuda:N`` as a torch device; a clear error when it is not there."""
    try:
        dev = torch.device(device)
    except (RuntimeError, TypeError):
        raise DexfgError(f"--device {device!r}: not a torch device (use cpu, cuda or cuda:N)") from None
    if dev.type == "cuda":
        if not torch.cuda.is_available():
            raise DexfgError(f"--device {device}: no CUDA device here (torch {torch.__version__}, "
                             f"CUDA {'not built in' if torch.version.cuda is None else torch.version.cuda})")
        if dev.index is not None and dev.index >= torch.cuda.device_count():
            raise DexfgError(f"--device {device}: only {torch.cuda.device_count()} CUDA device(s)")
    elif dev.type != "cpu":
        raise DexfgError(f"--device {device}: DexFG runs on cpu or cuda")
    return dev


def synthesize(hand: str, category: str, out: str | Path, instances: list | None = None,
               config: SynthConfig = SynthConfig(), render: bool = False, registry: Registry | None = None,
               progress: Callable[[int, int, str], None] | None = None, lock=None,
               device: str | torch.device = "cpu", meshes: list[ObjectMesh] | None = None,
               executor: str = "serial", workers: int | None = None, address: str | None = None,
               threads: int | None = None, batch_objects: int = 1):
    """Synthesise grasps for ``instances`` (default: every instance, or none when ``meshes`` are
    given) and ``meshes`` (objects from files, :func:`~dexfg_framework.objects.mesh.mesh_instance`:
    each copied into the dataset's ``objects/``) into the dataset ``out``. ``config`` is used as
    given: a category's own loss weights come in through ``config_with(category_weights=
    optim.losses.category_weights(cat, "dexfg", hand))``, as ``dexfg synth`` makes it.

    ``out`` is checked and its writer lock taken before any setup work (a second writer, a file, an
    uncreatable path or another run's dataset is refused at once; ``lock``: a
    :class:`~dexfg_framework.synth.dataset.WriterLock` of ``out`` the caller already holds); a folder
    this call created is removed again if setup fails. Resumes: instances already in the dataset are
    skipped. ``device``: where the optimisation runs (records agree across devices up to float
    rounding; the mapping and MuJoCo refinement stay on the CPU). ``executor`` (``serial``, ``local``
    or ``ray``), ``workers``, ``address`` and ``threads`` (torch threads per worker): where the objects
    are synthesised (:mod:`~dexfg_framework.synth.executors`; this process writes every record).
    ``batch_objects``: objects whose grasps are optimised as one batch (one task each; the same
    records as one object at a time, up to float rounding). Returns the GraspDataset (its lock released)."""
    check_executor(executor, workers, address)
    check_output_folder(out, {"category": category, "config_hash": config.hash()})
    lock = lock if lock is not None and lock.held else WriterLock(out).acquire()
    try:
        syn = Synthesizer(hand, category, config, registry, device)
        cat = syn.category
        meshes = list(meshes or [])
        if instances is None:
            idx = [] if meshes else list(range(cat.n_instances))
        else:
            idx = [cat.index_of(i) for i in instances]
        items: list = [(i, cat.instance_name(i)) for i in idx] + [(m, m.name) for m in meshes]
        names = [n for _, n in items]
        manifest = {"framework_version": __version__, "hand": syn.model.name,
                    "hand_spec_hash": syn.model.description.spec_hash(), "category": cat.name,
                    "config_hash": config.hash(), "config": config.as_dict(), "seed": config.seed,
                    "instances": names, "demo": str(syn.demo.path.name)}
        if meshes:
            manifest["meshes"] = [{"name": m.name, **m.source} for m in meshes]
        ds = GraspDataset.create_or_resume(out, manifest, {"hand": hand, "category": category, **config.as_dict()},
                                           lock=lock)
    except BaseException:
        lock.abandon()
        raise
    with ds:
        todo = [(i, n) for i, n in items if not all(key in ds for key in syn.record_keys(n))]
        each = threads or (1 if executor != "serial" else torch.get_num_threads())
        def picture(name):
            return str(Path(out) / "renders" / f"{name}.png") if render else None

        n = max(1, batch_objects)
        groups = [todo[k:k + n] for k in range(0, len(todo), n)]
        tasks = [SynthTask(hand, cat.name, config, str(syn.device), g[0][0], g[0][1], picture(g[0][1]), each,
                           tuple((i, name, picture(name)) for i, name in g[1:])) for g in groups]
        for item, name in todo:
            if isinstance(item, ObjectMesh):  # the copy first: a record never names a mesh that is not there
                with atomic_path(Path(out) / object_file(name), ".ply") as tmp:
                    item.mesh.export(tmp)
        if progress and tasks:
            progress(0, len(tasks), tasks[0].name)

        def here(t: SynthTask) -> list[dict]:  # serial: this process's Synthesizer, already built
            return _task_records(syn, t)

        for k, (t, records) in enumerate(run_tasks(here if executor == "serial" else run_task, tasks, executor,
                                                   workers, address), 1):
            for record in records:
                if record["key"] not in ds:  # a run killed between an object's records: add the missing ones
                    ds.append(record)
            if progress:
                progress(k, len(tasks), t.name)
    return ds


def instance_list(category: Category, instances: list[str] | None, objects: int | None,
                  split: str | None = None) -> list[int] | None:
    """Instances from ``--instances`` names/indices or the first ``--objects`` N, of the category's
    ``split`` (``train``: its training instances and the generator's extra ones, ``test``: the
    held-out ones; None: every instance but the extra ones, which are named or taken by ``train``)."""
    pool = {"train": category.train_indices + category.extra_indices,
            "test": category.test_indices}.get(split or "", list(range(category.n_instances)))
    if split not in (None, "train", "test"):
        raise DexfgError(f"--split {split!r}: choose train or test")
    if instances:
        idx = [category.index_of(i) for i in instances]
        outside = [category.instance_name(i) for i in idx if i not in pool]
        if outside:
            raise DexfgError(f"--instances {' '.join(outside)}: not in the {split} split of {category.name!r}")
        return idx
    if objects is not None:
        if objects < 1:
            raise DexfgError(f"--objects {objects}: give at least 1")
        return pool[:objects]
    return None if split is None else list(pool)


#: The paper's loss terms (its ablation table) -> the loss weights that make them up.
LOSS_GROUPS = {
    "L_C": ("object_map", "hand_map", "lambda1", "lambda2"),
    "L_A": ("anchor",),
    "L_G": ("lambda3", "lambda4", "lambda5"),
    "L_IP": ("lambda6", "hand_in_object"),
    "L_SP": ("lambda7",),
}


def config_with(base: SynthConfig = SynthConfig(), steps: int | None = None, seeds: int | None = None,
                init: str | None = None, refine: bool | None = None, seed: int | None = None,
                off: tuple[str, ...] = (), planner: str | None = None, grasps: int | None = None,
                refine_mode: str | None = None, weights: dict[str, float] | None = None,
                close_deg: float | None = None, free_finger_weight: float | None = None,
                category_weights: dict[str, float] | None = None, demo: str | None = None,
                contact_sides: str | None = None, refine_tolerance_mm: float | None = None,
                reopen_untouched: bool | None = None) -> SynthConfig:
    """A SynthConfig with CLI-style overrides (``category_weights``: a category's own loss weights,
    :func:`~dexfg_framework.optim.losses.category_weights`, applied first; ``off``: loss weights, or the paper's terms L_C, L_A,
    L_G, L_IP, L_SP, set to 0; ``weights``: loss weights by name, e.g. ``{"coverage": 30}``;
    ``close_deg``: the refinement's closing step, degrees, 0 for none; ``free_finger_weight``: the
    mapping's weight for the fingers that do not touch the object in the demonstration; ``demo``: the
    category's demonstration to use, by file name, None for the first, e.g. a category's choice for
    the hand, :meth:`~dexfg_framework.objects.category.Category.demo_for`; ``contact_sides``: which
    samples are the demonstration's contact points, :class:`SynthConfig`); ``refine_tolerance_mm``: the
    hand-object penetration the refinement leaves, millimetres, 0 for none; ``reopen_untouched``: the
    closing step's untouched fingers reopened, :class:`~dexfg_framework.sim.refine.RefineConfig`)."""
    off = tuple(w for name in off for w in LOSS_GROUPS.get(name, (name,)))
    optim = base.optim
    for flag, value, least in (("--steps", steps, 0), ("--seeds", seeds, 1), ("--seed", seed, 0)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < least):
            raise DexfgError(f"{flag} {value!r}: give a whole number >= {least}")
    if category_weights:
        optim = replace(optim, weights=replace(optim.weights, **category_weights))
    if steps is not None:
        optim = replace(optim, steps=steps)
    if seeds is not None:
        optim = replace(optim, seeds=seeds)
    if off:
        bad = [n for n in off if n not in LossWeights.__dataclass_fields__]
        if bad:
            raise DexfgError(f"--off {', '.join(bad)}: not a loss term or weight (have "
                             f"{', '.join(LOSS_GROUPS)}, {', '.join(LossWeights.__dataclass_fields__)})")
        optim = replace(optim, weights=optim.weights.without(*off))
    for name, weight in (weights or {}).items():
        if name not in LossWeights.__dataclass_fields__:
            raise DexfgError(f"--weight {name}={weight}: not a loss weight (have "
                             f"{', '.join(LossWeights.__dataclass_fields__)})")
        if isinstance(weight, bool) or not isinstance(weight, (int, float)) or not math.isfinite(weight) or weight < 0:
            raise DexfgError(f"--weight {name}={weight!r}: give a finite number >= 0")
        optim = replace(optim, weights=replace(optim.weights, **{name: float(weight)}))
    kw: dict[str, Any] = {"optim": optim}
    if init is not None:
        if init not in ("mapping", "mean", "direct", "fingertip"):
            raise DexfgError(f"--init {init!r}: choose mapping, mean, direct or fingertip")
        kw["init"] = init
    if refine is not None:
        kw["refine"] = refine
    if seed is not None:
        kw["seed"] = seed
    if planner is not None:
        kw["planner"] = planner
    if refine_mode is not None:
        if refine_mode not in ("reset", "approach"):
            raise DexfgError(f"--refine-mode {refine_mode!r}: choose reset or approach")
        kw["refinement"] = replace(base.refinement, mode=refine_mode)
    if close_deg is not None:
        if not (0 <= close_deg <= 90):
            raise DexfgError(f"--close-deg {close_deg}: give 0 (no closing step) to 90 degrees")
        kw["refinement"] = replace(kw.get("refinement", base.refinement), close_deg=float(close_deg))
    if refine_tolerance_mm is not None:
        t = refine_tolerance_mm
        if isinstance(t, bool) or not math.isfinite(t) or not (0 <= t <= 20):
            raise DexfgError(f"--refine-tolerance {t}: give 0 (every penetration pushed out) to 20 mm")
        kw["refinement"] = replace(kw.get("refinement", base.refinement),
                                   penetration_tolerance=float(t) / 1000)
    if reopen_untouched is not None:
        kw["refinement"] = replace(kw.get("refinement", base.refinement), reopen_untouched=bool(reopen_untouched))
    if free_finger_weight is not None:
        if not (0 <= free_finger_weight <= 1):
            raise DexfgError(f"--free-finger-weight {free_finger_weight}: give 0 to 1 (1: every finger alike)")
        kw["mapping"] = replace(base.mapping, free_finger_weight=float(free_finger_weight))
    if demo is not None:
        if not isinstance(demo, str) or not demo.strip():
            raise DexfgError(f"--demo {demo!r}: give a demonstration's file name")
        kw["demo"] = demo
    if contact_sides is not None:
        kw["contact_sides"] = check_sides(contact_sides, "--contact-sides")
    if grasps is not None:
        if grasps < 1:
            raise DexfgError(f"--grasps {grasps}: give at least 1")
        kw["grasps"] = grasps
    return replace(base, **kw)
