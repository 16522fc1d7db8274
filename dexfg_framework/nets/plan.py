"""DexFG-Net planning: a single-view point cloud in, ranked functional grasps out.

    cloud -> shape completion (code c, pose [s, R, T])                      shape.complete
          -> the completed object in the category frame at its size, with the demonstration's
             contact diffused to it through c (no code inference: c is known)
          -> N sampled grasps (CVAE, z ~ N(0, I)) -> K RefineNet steps
          -> ranked by functionality (contact F1 against the diffused demonstration), deep
             penetrations last

Grasps are in the framework's object frame (the object scaled by the hand's object scale, as
``dexfg synth`` writes them). When the cloud names its ground truth (``dexfg scan`` metadata), the
grasps are also carried into that instance's frame through the estimated pose, so ``dexfg eval``
scores them on the real object.
"""
from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch
from torch import Tensor

from dexfg_framework import __version__
from dexfg_framework.atomic import atomic_path
from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.contact.render import render_grasp_views
from dexfg_framework.evaluate.metrics import demonstration_touches, functionality, grasp_touches
from dexfg_framework.nets.data import hand_depth
from dexfg_framework.nets.features import RefineFeatures, object_input
from dexfg_framework.nets.grasp import GraspCoder
from dexfg_framework.nets.train import refine_steps
from dexfg_framework.nets.weights import NetFile, find_net, load_net
from dexfg_framework.objects.cloud import CloudFile, camera_frame_points, camera_pose_of
from dexfg_framework.objects.mesh import ObjectMesh
from dexfg_framework.shape.complete import Completion, CompletionConfig, complete_shape
from dexfg_framework.shape.correspond import diffuse_contact
from dexfg_framework.shape.evaluate import completion_metrics
from dexfg_framework.shape.model import category_shape_model
from dexfg_framework.sim.refine import RefineConfig as SimRefineConfig, RefineResult, refine_grasp
from dexfg_framework.synth.dataset import GraspDataset
from dexfg_framework.synth.pipeline import Synthesizer, joint_records, pose_record, refined_record

if TYPE_CHECKING:
    import trimesh

    from dexfg_framework.optim.target import GraspTarget
    from dexfg_framework.registry.manager import Registry


@dataclass(frozen=True)
class PlanConfig:
    grasps: int = 10  # grasps returned
    candidates: int = 4  # sampled per returned grasp, then refined and ranked
    iterations: int | None = None  # RefineNet steps (None: the network's own K)
    points: int = 1024  # object points the sampler sees
    temperature: float = 1.0  # of z ~ N(0, t^2 I)
    contact_distance: float = 0.005  # m: what counts as touching, for the ranking
    max_depth: float = 0.01  # m: grasps deeper in the object than this rank after all others
    sim_refine: bool = True  # then the grasp attempted in MuJoCo on the (completed) object, as synthesis's step 6
    seed: int = 0


@dataclass
class PlannedGrasp:
    q: Tensor  # (1, Ja)
    wrist: Tensor  # (1, 4, 4) palm frame in the object frame (object scaled by the hand's scale)
    score: float  # contact F1 against the diffused demonstration
    precision: float
    recall: float
    depth: float  # m, deepest hand sample inside the object
    sampled_q: Tensor  # the sampler's grasp before refinement
    sampled_wrist: Tensor
    sim: RefineResult | None = None  # the MuJoCo refinement (the servo command stays q)


class NetPlanner:
    """The sampler and RefineNet of one hand, with the demonstration of one category."""

    def __init__(self, hand: str, category: str, registry: Registry | None = None,
                 sampler: str | None = None, refiner: str | None = None, device: str | torch.device = "cpu"):
        self.syn = Synthesizer(hand, category, registry=registry)
        self.model = self.syn.model
        self.device = torch.device(device)
        reg = self.syn.registry
        self.sampler: NetFile = load_net(sampler or find_net(reg, "sampler", hand, category), "sampler",
                                         self.model, category, self.device)
        self.refiner: NetFile = load_net(refiner or find_net(reg, "refine", hand, category), "refine",
                                         self.model, category, self.device)
        self.coder = GraspCoder(self.model)
        self.category = self.syn.category

    def completed_object(self, completion: Completion, canonical: trimesh.Trimesh) -> tuple[ObjectMesh, object]:
        """The completed object in the category frame at its estimated size, and the demonstration's
        contact maps on it (diffused through the completion's own code)."""
        digest = hashlib.sha256(np.ascontiguousarray(canonical.vertices).tobytes()).hexdigest()[:12]
        name = f"completion-{digest}"
        unit = ObjectMesh(name, canonical, self.category.name)
        corr = self.syn.correspondence
        corr.remember_code(name, completion.code.cpu())
        maps = diffuse_contact(self.syn.maps, self.syn.demo.object, unit, corr)
        s = completion.scale
        obj = unit.scaled(s)
        return obj, replace(maps, object_points=maps.object_points * s)

    def plan_object(self, obj: ObjectMesh, maps=None, cfg: PlanConfig = PlanConfig()
                    ) -> tuple[list[PlannedGrasp], GraspTarget, dict]:
        """``cfg.grasps`` ranked grasps of ``obj`` (category frame, metres; ``maps``: the
        demonstration's contact on it, default diffused), its target and the seconds per stage."""
        seconds: dict[str, float] = {}
        t0 = time.perf_counter()
        target = self.syn.target_for(obj, maps).to(self.device)
        features = RefineFeatures(self.model, target)
        seconds["target"] = time.perf_counter() - t0
        grasps, sampling = self.plan_target(target, features, cfg)
        seconds["sampling"] = sampling
        if cfg.sim_refine:
            t1 = time.perf_counter()
            for g in grasps:
                g.sim = refine_grasp(self.model, target.obj, g.q.double(), g.wrist.double(), SimRefineConfig())
            seconds["sim_refine"] = time.perf_counter() - t1
        return grasps, target, seconds

    @torch.no_grad()
    def plan_target(self, target: GraspTarget, features: RefineFeatures, cfg: PlanConfig) -> tuple[list[PlannedGrasp], float]:
        """Sample, refine and rank on a prepared target; returns the grasps and the seconds spent
        sampling and refining (the paper's timing)."""
        t0 = time.perf_counter()
        gen = torch.Generator().manual_seed(cfg.seed)
        n = cfg.grasps * max(cfg.candidates, 1)
        cat = self.sampler.category_index(self.category.name)
        points = object_input(target, cfg.points, seed=cfg.seed)[None].to(self.device)
        sampler, refiner = self.sampler.net, self.refiner.net
        g0 = sampler.sample(points, torch.tensor([cat], device=self.device), n, gen, cfg.temperature)  # type: ignore[operator]
        k = cfg.iterations if cfg.iterations is not None else refiner.cfg.iterations  # type: ignore[union-attr]
        rcat = torch.full((n,), self.refiner.category_index(self.category.name), device=self.device)
        g = refine_steps(refiner, self.coder, features, g0, rcat, k)[-1] if k else g0  # type: ignore[arg-type]
        q, W = self.coder.decode(g)
        sampling = time.perf_counter() - t0
        T = self.model.forward_kinematics(q, W)
        touched = grasp_touches(self.model, T, target, cfg.contact_distance)  # as the evaluator counts it
        depth = hand_depth(self.model, target, q, W).cpu().numpy()
        demo = demonstration_touches(target, cfg.contact_distance)
        q0, W0 = self.coder.decode(g0)
        rows = []
        for i in range(n):
            p, r = functionality(touched[i], demo)
            f1 = 2 * p * r / (p + r) if p + r > 0 else 0.0
            rows.append(PlannedGrasp(q[i:i + 1].cpu(), W[i:i + 1].cpu(), f1, p, r, float(depth[i]),
                                     q0[i:i + 1].cpu(), W0[i:i + 1].cpu()))
        rows.sort(key=lambda x: (x.depth > cfg.max_depth, -x.score))
        return rows[:cfg.grasps], sampling


def similarity_to_rigid(pose: np.ndarray, scale: float) -> np.ndarray:
    """(4, 4) a similarity [sR | T] -> the rigid [R | T]."""
    out = np.eye(4)
    out[:3, :3] = pose[:3, :3] / scale
    out[:3, 3] = pose[:3, 3]
    return out


def carry_grasp(W: Tensor, rigid: np.ndarray, hand_scale: float) -> Tensor:
    """(1, 4, 4) palm pose in a frame scaled by the hand's object scale -> the same grasp in another
    frame that a ``rigid`` map x' = R x + t relates at real size (its translation scales too)."""
    M = torch.as_tensor(rigid, dtype=W.dtype).clone()
    M[:3, 3] *= hand_scale
    return M[None] @ W


def ground_truth_of(cloud: CloudFile, category) -> tuple[str, int, np.ndarray] | None:
    """(instance name, index, camera -> instance-frame pose) when the cloud's metadata names an
    instance of ``category`` and its camera pose (a ``dexfg scan`` file), else None."""
    name, camera = cloud.meta.get("instance"), camera_pose_of(cloud)
    if cloud.meta.get("category") != category.name or not isinstance(name, str) or camera is None \
            or name not in category.instance_names:
        return None
    return name, category.index_of(name), camera


@dataclass
class CloudPlan:
    """Everything :func:`plan_cloud` computed before writing."""

    completion: Completion | None  # None: planned on a known mesh
    to_cloud: np.ndarray  # (4, 4) camera frame -> the cloud's frame
    obj: ObjectMesh  # the completed object (category frame, its size)
    target: GraspTarget
    grasps: list[PlannedGrasp]
    seconds: dict[str, float]


def complete_cloud(cloud: CloudFile, category, config: dict) -> tuple[Completion, np.ndarray]:
    """The shape completion of ``cloud`` (``config``: seed, iterations) and the (4, 4) pose camera
    frame -> the cloud's frame."""
    points, to_cloud = camera_frame_points(cloud)
    shape_model = category_shape_model(category)
    ccfg = CompletionConfig(seed=config.get("seed", 0), **({"iterations": config["iterations"]}
                                                            if config.get("iterations") is not None else {}))
    return complete_shape(points, shape_model, category.instance(0).mesh, ccfg), to_cloud


def plan_on_cloud(planner: NetPlanner, cloud: CloudFile, config: dict,
                  completed: tuple[Completion, np.ndarray] | None = None) -> CloudPlan:
    """Complete ``cloud`` with the category's shape model (or take ``completed``, from
    :func:`complete_cloud`, to plan several hands on one completion) and plan grasps on it."""
    completion, to_cloud = completed or complete_cloud(cloud, planner.category, config)
    canonical = completion.mesh.copy().apply_transform(np.linalg.inv(completion.pose))
    obj, maps = planner.completed_object(completion, canonical)
    pcfg = PlanConfig(grasps=config["grasps"], seed=config["seed"], sim_refine=config.get("sim_refine", True),
                      **({"candidates": config["candidates"]} if config.get("candidates") else {}),
                      **({"iterations": config["refine_steps"]} if config.get("refine_steps") is not None else {}))
    grasps, target, seconds = planner.plan_object(obj, maps, pcfg)
    return CloudPlan(completion, to_cloud, obj, target, grasps, seconds)


def _record(planner: NetPlanner, plan: CloudPlan, k: int, g: PlannedGrasp, truth, to_truth, mesh_rel: str) -> dict:
    """The dataset record of the k-th grasp (in the ground truth's frame when there is one)."""
    model, syn = planner.model, planner.syn

    def placed(W: Tensor) -> Tensor:
        return carry_grasp(W.double(), to_truth, syn.scale) if to_truth is not None else W.double()

    W0 = syn.demo_wrist.clone().double()
    W0[:, :3, 3] *= syn.scale
    aq, fq = joint_records(model, g.q)
    sq, sfq = joint_records(model, g.sampled_q)
    name = truth[0] if truth else plan.obj.name
    c = plan.completion
    if c is None:
        obj_info: dict = {"source": "instance", "evaluated_on": name}
    else:
        obj_info = {"mesh": mesh_rel, "source": "completion", "shape_code": [round(float(x), 6) for x in c.code],
                    "scale": c.scale, "evaluated_on": name,
                    "pose_in_cloud": (plan.to_cloud @ similarity_to_rigid(c.pose, c.scale)).round(6).tolist()}
    return {"key": f"{name}#{k}", "hand": model.name, "hand_spec_hash": model.description.spec_hash(),
            "category": planner.category.name, "instance": name, "instance_index": truth[1] if truth else -1,
            "scale": syn.scale, "demo": syn.demo.path.name, "finger_map": syn.finger_map, "planner": "dexfg-net",
            "grasp_index": k, "planner_score": round(g.score, 6),
            "planner_info": {"precision": round(g.precision, 4), "recall": round(g.recall, 4),
                             "depth_mm": round(g.depth * 1000, 3)},
            "demo_wrist": pose_record(placed(W0)),
            "optimized": {"q": aq, "q_full": fq, "wrist": pose_record(placed(g.wrist))},
            "refined": None if g.sim is None else refined_record(model, g.sim, placed(g.sim.wrist)),
            "sampled": {"q": sq, "q_full": sfq, "wrist": pose_record(placed(g.sampled_wrist))},
            "object": obj_info,
            "timing": {"completion": round(c.seconds["total"], 3) if c else 0.0,
                       "target": round(plan.seconds["target"], 3), "sampling": round(plan.seconds["sampling"], 4),
                       "sim_refine": round(plan.seconds.get("sim_refine", 0.0), 3),
                       "grasps": len(plan.grasps),
                       "per_grasp": round(plan.seconds["sampling"] / max(len(plan.grasps), 1), 5)}}


def _manifest(planner: NetPlanner, config: dict, instance: str, **extra) -> dict:
    """The manifest of a planned dataset: hand, category, settings (hashed) and the networks used."""
    model = planner.model
    return {"framework_version": __version__, "hand": model.name, "hand_spec_hash": model.description.spec_hash(),
            "category": planner.category.name,
            "config_hash": hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()[:16],
            "config": config, "seed": config["seed"], "instances": [instance], **extra,
            "sampler": str(planner.sampler.path), "refiner": str(planner.refiner.path)}


def plan_instance(planner: NetPlanner, instance, out, config: dict) -> dict:
    """Plan on a category instance's own mesh (the paper's Table VI setting: complete meshes) and
    write the grasps as a dataset in ``out`` (new, or resumed with the same settings)."""
    cat, model = planner.category, planner.model
    obj = cat.instance(instance)
    pcfg = PlanConfig(grasps=config["grasps"], seed=config["seed"], sim_refine=config.get("sim_refine", True),
                      **({"iterations": config["refine_steps"]} if config.get("refine_steps") is not None else {}))
    grasps, target, seconds = planner.plan_object(obj, None, pcfg)
    plan = CloudPlan(None, np.eye(4), obj, target, grasps, seconds)
    manifest = _manifest(planner, config, obj.name)
    with GraspDataset.create_or_resume(out, manifest, {"hand": model.name, "category": cat.name, **config}) as ds:
        for k, g in enumerate(grasps):
            rec = _record(planner, plan, k, g, (obj.name, obj.index, np.eye(4)), None, "")
            if rec["key"] not in ds:
                ds.append(rec)
    return {"sampling_seconds": seconds["sampling"], "grasps": [{"score": g.score} for g in grasps]}


def plan_cloud(planner: NetPlanner, cloud: CloudFile, out, lock, config: dict, render: bool = False,
               completed: tuple[Completion, np.ndarray] | None = None) -> dict:
    """Complete ``cloud`` (or take ``completed``), plan grasps on the completion and write them as a
    dataset in ``out`` (``lock``: its held WriterLock, abandoned if planning fails: nothing is left
    written); returns the summary ``dexfg plan --json`` prints."""
    out = Path(out)
    cat, model = planner.category, planner.model
    try:
        plan = plan_on_cloud(planner, cloud, config, completed)
    except BaseException:
        lock.abandon()
        raise
    c = plan.completion
    assert c is not None
    truth = ground_truth_of(cloud, cat)
    summary: dict = {"out": str(out), "hand": model.name, "category": cat.name, "points": len(cloud.points),
                     "completion_seconds": round(c.seconds["total"], 3),
                     "target_seconds": round(plan.seconds["target"], 3),
                     "sampling_seconds": round(plan.seconds["sampling"], 4),
                     "sim_refine_seconds": round(plan.seconds.get("sim_refine", 0.0), 3), "scale": round(c.scale, 5)}
    to_truth = None
    if truth is not None:
        placed = c.mesh.copy().apply_transform(truth[2])  # the completion in the instance's frame
        summary.update({k: round(v, 5) for k, v in completion_metrics(placed, cat.instance(truth[0]).mesh).items()})
        summary["ground_truth"] = truth[0]
        to_truth = truth[2] @ similarity_to_rigid(c.pose, c.scale)
    mesh_rel = f"objects/{plan.obj.name}.ply"
    manifest = _manifest(planner, config, truth[0] if truth else plan.obj.name, cloud=str(cloud.path))
    with GraspDataset.create_or_resume(out, manifest, {"hand": model.name, "category": cat.name, **config},
                                       lock=lock) as ds:
        (out / "objects").mkdir(exist_ok=True)
        with atomic_path(out / mesh_rel, ".ply") as tmp:
            plan.obj.mesh.export(tmp)
        with atomic_path(out / "completion.ply", ".ply") as tmp:
            c.mesh.copy().apply_transform(plan.to_cloud).export(tmp)
        rows = []
        for k, g in enumerate(plan.grasps):
            rec = _record(planner, plan, k, g, truth, to_truth, mesh_rel)
            if rec["key"] not in ds:
                ds.append(rec)
            rows.append({"key": rec["key"], "score": rec["planner_score"], **rec["planner_info"]})
    if render and plan.grasps:
        hand = PosedHand.from_model(model, plan.grasps[0].q.double(), plan.grasps[0].wrist.double())
        render_grasp_views(plan.target.obj, hand, out / "renders" / "best.png",
                           title=f"{model.name} (DexFG-Net) on the completed {cat.name}")
    summary["grasps"] = rows
    return summary
