"""Every metric of the paper's evaluation for one grasp, and a dataset evaluated in parallel.

Per grasp (the refined grasp when the record has one, else the optimised one): SR and OD in MuJoCo
(:mod:`~dexfg_framework.evaluate.protocol`), eps-quality (:mod:`~dexfg_framework.contact.quality`),
hand rotation distance 2 arccos |<p, q>| to the demonstration's palm orientation, penetration and
self-penetration depth and volume (:mod:`~dexfg_framework.evaluate.penetration`), and functionality
precision / recall: the object samples the grasp touches (hand within ``contact_distance``; with
``contact_sides`` "facing", only the samples the hand lies in front of) against those the
demonstration touches, counted the same way and diffused to this instance (contact of fingers the
hand does not have left out).
"""
from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch

from dexfg_framework.contact import quality
from dexfg_framework.contact.author import pose_to_wrist
from dexfg_framework.contact.extract import check_sides, contact_value, faces_hand
from dexfg_framework.errors import DexfgError
from dexfg_framework.evaluate.penetration import hand_object_penetration, self_penetration
from dexfg_framework.evaluate.protocol import SimProtocol, object_displacement, object_mass, simulate_success
from dexfg_framework.geometry.transforms import matrix_to_quaternion, quaternion_to_matrix, rotation_angle
from dexfg_framework.objects.mesh import object_from_file
from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh
    from dexfg_framework.registry.manager import Registry


@dataclass(frozen=True)
class EvalConfig:
    protocol: SimProtocol = field(default_factory=SimProtocol)
    mu: float = quality.QualitySettings.mu  # friction of the eps-quality cones
    cone_edges: int = quality.QualitySettings.cone_edges
    eps_contact_distance: float = quality.QualitySettings.contact_distance  # m: samples this close are contacts
    eps_cluster: float = quality.QualitySettings.cluster  # m: contacts merged on this grid
    eps_points: int = quality.QualitySettings.points  # object surface samples for eps-quality
    q1_mu: float = quality.QualitySettings.q1_mu  # DexGraspNet's Q1 (quality.q1_dexgraspnet)
    q1_lambda_torque: float = quality.QualitySettings.q1_lambda_torque
    q1_contact: float = quality.QualitySettings.q1_contact
    contact_distance: float = 0.005  # m: functionality contact (the demonstration's, ContactParams)
    # which samples within it count, for the robot and the demonstration alike: "facing" (those the
    # hand lies in front of, not the far face of a part thinner than the distance) or "both"
    contact_sides: str = "both"
    voxel: float = 0.0025  # m: the paper's 0.25 cm voxels
    simulate: bool = True
    # object masses in the SR and OD protocols: "category" (its category.yaml's real mass, whatever
    # the instance's size or the hand's object scale; solid at the protocol's density where a
    # category gives none) or "solid" (density x volume for every object, as before category masses)
    masses: str = "category"

    def as_dict(self) -> dict:
        return asdict(self)

    def hash(self) -> str:
        """The settings' identity (cached evaluations are kept by it); a setting added later is left
        out where it has the value that behaves as before, so earlier evaluations stay valid."""
        d = self.as_dict()
        for key, neutral in EVAL_HASH_NEUTRAL.items():
            if d.get(key) == neutral:
                d.pop(key)
        return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]

    def quality_settings(self) -> quality.QualitySettings:
        return quality.QualitySettings(self.mu, self.cone_edges, self.eps_contact_distance, self.eps_cluster,
                                       self.eps_points, self.q1_mu, self.q1_lambda_torque, self.q1_contact)


#: EvalConfig settings added after evaluations were cached, and the value that behaves as before
EVAL_HASH_NEUTRAL: dict[str, object] = {"contact_sides": "both"}


def hand_rotation_distance(q1, q2) -> float:
    """2 arccos |<q1, q2>| of two wxyz quaternions, radians (0 .. pi)."""
    R1, R2 = (quaternion_to_matrix(torch.as_tensor(q, dtype=torch.float64)) for q in (q1, q2))
    return float(rotation_angle(R1, R2, eps=0.0))


def functionality(touched: np.ndarray, demo: np.ndarray) -> tuple[float, float]:
    """Precision and recall of the (N,) bool samples a grasp touches against the demonstration's.

    Precision is 0 when the grasp touches nothing; recall is 1 when the demonstration touches nothing.
    """
    touched, demo = np.asarray(touched, bool), np.asarray(demo, bool)
    both = float((touched & demo).sum())
    precision = both / touched.sum() if touched.any() else 0.0
    recall = both / demo.sum() if demo.any() else 1.0
    return float(precision), float(recall)


def soft_functionality(grasp_map: np.ndarray, demo_map: np.ndarray) -> tuple[float, float]:
    """Precision and recall of two (N,) contact maps in [0, 1] (the paper's Omega_O, no threshold) as
    fuzzy sets: sum min(grasp, demo) over the grasp's sum and over the demonstration's. A reading of
    the paper's "similarity of contact maps" that needs no contact distance (``bench_recall.py``
    reports it beside the thresholded one; the evaluator's is :func:`functionality`)."""
    g, d = np.asarray(grasp_map, float), np.asarray(demo_map, float)
    both = float(np.minimum(g, d).sum())
    return (both / g.sum() if g.sum() > 0 else 0.0), (both / d.sum() if d.sum() > 0 else 1.0)


def demonstration_touches(target, contact_distance: float) -> np.ndarray:
    """(N,) bool: the object samples of ``target`` (a GraspTarget) the demonstration touches, for
    functionality precision and recall: its diffused contact map at least the map's value at
    ``contact_distance`` (metres; :func:`~dexfg_framework.contact.extract.contact_value`), i.e. the
    samples the human hand came within that distance of, and where the target counts only the
    samples facing the hand (ContactParams.sides "facing"), those the hand lay in front of. The
    grasp's touched samples are counted the same way (:func:`grasp_touches`). The one definition:
    the evaluator and DexFG-Net's ranking both use it."""
    c = target.object_contact.detach().cpu().numpy()
    touched = c >= float(contact_value(np.array(contact_distance))) - 1e-6
    if target.object_facing is not None:
        touched &= target.object_facing.cpu().numpy()
    return touched


def grasp_touches(model: HandModel, T_world_link: torch.Tensor, target, contact_distance: float) -> np.ndarray:
    """(B, N) bool: the object samples of ``target`` the B posed hands (``T_world_link``, the
    (B, L, 4, 4) link poses of :meth:`HandModel.forward_kinematics`) touch: within
    ``contact_distance`` of the hand and, where the target counts only samples facing the hand, with
    the hand in front of them (:func:`~dexfg_framework.contact.extract.faces_hand`), as
    :func:`demonstration_touches` counts the demonstration's."""
    x = target.object_points.to(T_world_link)[None].expand(T_world_link.shape[0], -1, -1)
    d = model.signed_distance(T_world_link, x)
    touched = d <= contact_distance
    if target.object_facing is not None:
        n = target.object_normals.to(T_world_link)[None]
        touched &= faces_hand(lambda p: model.signed_distance(T_world_link, p), x, n, d, contact_distance)
    return touched.cpu().numpy()


def grasp_quality(model: HandModel, q: torch.Tensor, wrist: torch.Tensor, obj: ObjectMesh,
                  cfg: EvalConfig = EvalConfig()) -> dict:
    """eps-quality of grasp (1, Ja) ``q`` at (1, 4, 4) ``wrist`` on ``obj`` and its number of contacts."""
    return quality.grasp_quality(model, q, wrist, obj, cfg.quality_settings())


def recorded_grasp(model: HandModel, record: dict, which: str) -> tuple[torch.Tensor, torch.Tensor]:
    """(1, Ja) joints and (1, 4, 4) palm pose of a record's ``which`` grasp ("optimized" or "refined")."""
    g = record[which]
    return model.actuated_from_dict(g["q"], torch.float64), pose_to_wrist(g["wrist"]["position"],
                                                                           g["wrist"]["quaternion_wxyz"])


def final_grasp(model: HandModel, record: dict) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, str]:
    """A record's final grasp: (1, Ja) joints, (1, 4, 4) palm pose, (1, Ja) the servo command that
    holds it (a refined grasp's closing-step command when it has one, else its optimised joints), and
    which grasp it is."""
    which = "refined" if record.get("refined") else "optimized"
    q, W = recorded_grasp(model, record, which)
    command = (record.get("refined") or {}).get("command")
    q_cmd = model.actuated_from_dict(command, torch.float64) if command else recorded_grasp(model, record, "optimized")[0]
    return q, W, q_cmd, which


class GraspEvaluator:
    """Evaluates the records of one (hand, category): loads the hand, the demo and diffusion once."""

    def __init__(self, hand: str, category: str, cfg: EvalConfig = EvalConfig(), registry: Registry | None = None,
                 demo: str | None = None):
        """``demo``: the category's demonstration the records were made from (a record's ``demo``, its
        file name; None or empty: the first), whose contact functionality is scored against."""
        self.cfg = cfg
        check_sides(self.cfg.contact_sides, "EvalConfig.contact_sides")
        self.syn = Synthesizer(hand, category, SynthConfig(demo=demo or None, contact_sides=self.cfg.contact_sides),
                               registry=registry)
        self.model = self.syn.model
        self._targets: dict[str, object] = {}

    def target(self, instance: str):
        if instance not in self._targets:
            self._targets[instance] = self.syn.target_for(self.syn.category.instance(instance))
        return self._targets[instance]

    def target_of(self, record: dict):
        """The target a record is scored on: its registered instance, or the object mesh the record
        names (a completion written by ``dexfg plan``: its mesh file in the dataset folder and its
        shape code, through which the demonstration's contact is diffused to it)."""
        name = record["instance"]
        if name in self.syn.category.instance_names:
            return self.target(name)
        spec = record.get("object") or {}
        folder = record.get("_folder")
        if not spec.get("mesh") or folder is None:
            raise DexfgError(f"record {record['key']!r}: instance {name!r} is not in category "
                             f"{self.syn.category.name!r} and the record names no object mesh")
        path = (Path(folder) / spec["mesh"]).resolve()
        key = str(path)  # two datasets may name their objects alike: each is its own file
        if key not in self._targets:
            obj = object_from_file(path, self.syn.category.name, name=key)
            if spec.get("shape_code") is not None:
                self.syn.correspondence.remember_code(key, torch.tensor(spec["shape_code"], dtype=torch.float32))
            self._targets[key] = self.syn.target_for(obj)
        return self._targets[key]

    def protocol_for(self, obj) -> SimProtocol:
        """The SR / OD protocol settings for ``obj``: its category's real mass (the same for every
        instance and every hand's object scale) unless ``masses`` is "solid" or none is given."""
        mass = self.syn.category.spec.mass
        if self.cfg.masses == "solid" or mass is None:
            return self.cfg.protocol
        return replace(self.cfg.protocol, object_mass_kg=mass.kg)

    @torch.no_grad()
    def precision_recall(self, target, q: torch.Tensor, W: torch.Tensor,
                         contact_distance: float | None = None) -> tuple[float, float]:
        """Functionality precision and recall of the (1, Ja) / (1, 4, 4) grasp on ``target``: the
        object samples the hand is within ``contact_distance`` (default the config's) of, against
        those the demonstration touches (its diffused contact map at least the map's value there)."""
        model = self.model
        dist = self.cfg.contact_distance if contact_distance is None else contact_distance
        T = model.forward_kinematics(q.double(), W.double())
        return functionality(grasp_touches(model, T, target, dist)[0], demonstration_touches(target, dist))

    @torch.no_grad()
    def evaluate(self, record: dict) -> dict:
        """Every metric of one grasp record (see the module docstring)."""
        t0 = time.perf_counter()
        cfg, model = self.cfg, self.model
        target = self.target_of(record)
        obj = target.obj
        q, W, q_cmd, which = final_grasp(model, record)
        out = {"key": record["key"], "hand": record["hand"], "category": record["category"],
               "instance": record["instance"], "planner": record.get("planner", "dexfg"), "grasp": which}
        out.update(grasp_quality(model, q, W, obj, cfg))
        demo_q = record.get("demo_wrist", {}).get("quaternion_wxyz")

        qw = matrix_to_quaternion(W[0, :3, :3]).numpy()
        out["hand_rotation_distance"] = hand_rotation_distance(qw, demo_q) if demo_q else None
        pen = hand_object_penetration(model, q, W, obj, cfg.voxel)
        out["penetration_depth_cm"], out["penetration_volume_cm3"] = pen["depth_cm"], pen["volume_cm3"]
        sp = self_penetration(model, q, W, cfg.voxel)
        out["self_penetration_depth_cm"], out["self_penetration_volume_cm3"] = sp["depth_cm"], sp["volume_cm3"]
        out["precision"], out["recall"] = self.precision_recall(target, q, W)
        if cfg.simulate:
            protocol = self.protocol_for(obj)
            out["object_mass_kg"] = round(object_mass(obj, protocol), 4)
            sr = simulate_success(model, obj, q, W, protocol, q_cmd)
            out["success"] = bool(sr["success"])
            out["failed_phase"] = sr["failed_phase"]
            out["max_drift_cm"] = round(sr["max_drift_cm"], 3)
            out["object_displacement_cm"] = object_displacement(model, obj, q, W, protocol, q_cmd)
        tm = record.get("timing") or {}
        if "sampling" in tm:  # DexFG-Net: sampler and RefineNet (the paper leaves completion out)
            out["time_planning_s"] = tm["sampling"] / max(tm["grasps"], 1)
        elif "grasps" in tm:  # the paper's time per grasp: sampling (mapping + planner) and refinement
            out["time_planning_s"] = (tm["mapping"] + tm["optimization"] + tm["refinement"]) / max(tm["grasps"], 1)
        out["time_grasp_s"] = tm.get("per_grasp")
        out["eval_seconds"] = round(time.perf_counter() - t0, 3)
        return {k: (round(v, 6) if isinstance(v, float) else v) for k, v in out.items()}


#: evaluators kept by a worker process across records: (hand, category, settings hash) -> evaluator
_WORKER: dict = {}


def _evaluate_in_worker(args):
    hand, category, cfg, record, threads = args
    torch.set_num_threads(threads)
    demo = record.get("demo") or None
    # an evaluator is built for its settings (simulate or not, ...) and the records' demonstration
    key = (hand, category, demo, cfg.hash())
    if key not in _WORKER:
        if len(_WORKER) >= 4:  # keep memory bounded; records come sorted by hand and category
            _WORKER.pop(next(iter(_WORKER)))
        _WORKER[key] = GraspEvaluator(hand, category, cfg, demo=demo)
    tag = {k: v for k, v in record.items() if k.startswith("_")}  # the caller's bookkeeping, passed back
    return {**_WORKER[key].evaluate(record), **tag}


def evaluate_records(records: list[dict], cfg: EvalConfig = EvalConfig(), workers: int | None = None,
                     done=None, threads: int = 1):
    """Evaluate grasp records (any hands and categories) in ``workers`` processes of ``threads``
    torch threads each; yields results in completion order. ``done(result)`` is called for each
    as it arrives."""
    workers = workers or max(1, min(os.cpu_count() or 1, len(records)))
    jobs = sorted(records, key=lambda r: (r["hand"], r["category"], str(r.get("demo")), r["key"]))
    args = [(r["hand"], r["category"], cfg, r, threads) for r in jobs]
    if workers == 1:
        for a in args:
            res = _evaluate_in_worker(a)
            if done:
                done(res)
            yield res
        return
    import multiprocessing as mp  # lazy: only for worker pools

    ctx = mp.get_context("spawn")  # torch and MuJoCo are not fork-safe
    with ctx.Pool(workers) as pool:
        for res in pool.imap_unordered(_evaluate_in_worker, args, chunksize=1):
            if done:
                done(res)
            yield res
