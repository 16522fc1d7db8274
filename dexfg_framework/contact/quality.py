"""Wrench-space grasp quality: friction-cone contact wrenches and the Ferrari-Canny metric.

Units: metres inside; torques are divided by a torque length so force and torque rows
are both dimensionless (unit-norm edge forces).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import torch
from scipy.spatial import ConvexHull, QhullError

from dexfg_framework.errors import DexfgError

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.mesh import ObjectMesh


@dataclass(frozen=True)
class QualitySettings:
    """How a posed hand's eps-quality is measured (the evaluation's EvalConfig carries the same)."""

    mu: float = 0.5  # friction of the cones
    cone_edges: int = 8
    contact_distance: float = 0.002  # m: object samples this close to the hand are contacts
    cluster: float = 0.01  # m: contacts merged on this grid
    points: int = 8192  # object surface samples
    # DexGraspNet's Q1 as the DexGraspNet-family evaluation configs set it: one contact per hand link
    # (its nearest object sample) within q1_contact, friction 1, 8 edges, torque weight 10 per metre
    q1_mu: float = 1.0
    q1_lambda_torque: float = 10.0
    q1_contact: float = 0.005


def _np(x) -> np.ndarray:
    """A float64 numpy array from an array-like or a torch tensor."""
    if hasattr(x, "detach"):
        x = x.detach().cpu().numpy()
    return np.asarray(x, dtype=np.float64)


def _tangents(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(K, 3) unit normals -> two (K, 3) unit tangents, (t1, t2, n) right-handed."""
    helper = np.eye(3)[np.argmin(np.abs(n), axis=1)]  # the axis least aligned with n
    t1 = np.cross(n, helper)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    return t1, np.cross(n, t1)


def contact_wrenches(points, normals, centre, mu: float = 0.5, n_edges: int = 8,
                     torque_length: float | None = None) -> np.ndarray:
    """Primitive wrenches of point contacts with linearised Coulomb friction cones.

    Each cone is replaced by ``n_edges`` unit edge forces
    ``f = (n + mu (cos a t1 + sin a t2)) / |...|``, ``a = 2 pi k / n_edges``; the wrench of an
    edge is ``[f, (p - centre) x f / torque_length]``.

    Args:
        points: (K, 3) contact positions, metres.
        normals: (K, 3) inward normals (the direction the finger pushes the object); normalised here.
        centre: (3,) torque reference (e.g. the object's centre of mass).
        mu: friction coefficient (0: frictionless, all edges equal the normal).
        n_edges: edges per friction cone.
        torque_length: metres; default the largest ``|p - centre|`` over the contacts.

    Returns:
        (K * n_edges, 6) wrenches, contact-major (the edges of contact k are rows
        ``k * n_edges ... (k + 1) * n_edges - 1``).
    """
    p = _np(points).reshape(-1, 3)
    n = _np(normals).reshape(-1, 3)
    c = _np(centre).reshape(3)
    if len(p) != len(n):
        raise DexfgError(f"contact_wrenches: {len(p)} points but {len(n)} normals")
    if n_edges < 1 or mu < 0:
        raise DexfgError(f"contact_wrenches: need n_edges >= 1 and mu >= 0, got n_edges={n_edges}, mu={mu}")
    if len(p) == 0:
        return np.zeros((0, 6))
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    if not (norm > 0).all():
        raise DexfgError("contact_wrenches: a contact normal has zero length")
    n = n / norm
    r = p - c
    if torque_length is None:
        torque_length = float(np.linalg.norm(r, axis=1).max())
    if not torque_length > 0:
        raise DexfgError(f"contact_wrenches: torque_length must be > 0, got {torque_length} "
                         "(every contact at the centre?)")
    t1, t2 = _tangents(n)
    a = 2 * np.pi * np.arange(n_edges) / n_edges
    f = n[:, None] + mu * (np.cos(a)[None, :, None] * t1[:, None] + np.sin(a)[None, :, None] * t2[:, None])
    f /= np.linalg.norm(f, axis=-1, keepdims=True)  # (K, E, 3)
    tau = np.cross(r[:, None], f) / torque_length
    return np.concatenate([f, tau], -1).reshape(-1, 6)


def epsilon_quality(wrenches) -> float:
    """Ferrari-Canny (L1) quality: radius of the largest origin-centred ball in the wrenches' hull.

    Args:
        wrenches: (M, d) points (d = 6 for wrenches; any d >= 2 works).

    Returns:
        The in-radius about the origin, ``min over facets of -offset`` (qhull's unit-normal facet
        equations ``normal . x + offset <= 0`` inside); 0.0 when the origin is not strictly
        inside, when there are fewer than d + 1 points, or when the hull is flat (no joggling).
    """
    return _hull_in_radius(wrenches)[0]


def _convex_hull(points: np.ndarray) -> ConvexHull | None:
    """qhull's hull of (M, d) points, None where they span no volume. A near-degenerate set (a thin
    knife's torques) can stop qhull's default options with a "wide merge" topology error where the
    hull is fine: retried allowing it (Q12; the same in-radius as a joggled hull to 1e-11 on such a
    grasp, which used to be reported as 0); a flat set fails again."""
    try:
        return ConvexHull(points)
    except QhullError:
        try:
            return ConvexHull(points, qhull_options="Qt Qx Q12")
        except QhullError:
            return None


def _hull_in_radius(wrenches) -> tuple[float, ConvexHull | None]:
    """:func:`epsilon_quality` and the hull it measured (None where there is none), so that a
    caller needing the hull's facets too (the L-infinity search) does not build it again."""
    w = _np(wrenches)
    if w.ndim != 2 or w.shape[1] < 2:
        raise DexfgError(f"epsilon_quality: wrenches must be (M, d) with d >= 2, got shape {w.shape}")
    if not np.isfinite(w).all():
        raise DexfgError("epsilon_quality: wrenches contain NaN or infinity")
    w = np.unique(w, axis=0)  # repeated edges (mu = 0) add nothing
    if len(w) < w.shape[1] + 1:
        return 0.0, None
    hull = _convex_hull(w)
    if hull is None:  # flat or otherwise degenerate: no volume, no ball
        return 0.0, None
    eps = float(-hull.equations[:, -1].max())
    tol = 1e-12 * float(np.abs(w).max())
    return (eps if eps > tol else 0.0), hull


def grasp_epsilon(object_points, object_normals, hand_distance, centre, contact_distance: float = 0.002,
                  cluster: float = 0.01, mu: float = 0.5, n_edges: int = 8,
                  torque_length: float | None = None) -> tuple[float, int]:
    """Epsilon quality of a grasp from object surface samples near the hand.

    Contacts are the samples within ``contact_distance`` of the hand, merged on a voxel grid of
    edge ``cluster`` (anchored at the origin): one contact per occupied cell, at the mean position
    with the re-normalised mean normal. The cone normal is the inward normal (-outward).

    Args:
        object_points: (N, 3) object surface samples, metres.
        object_normals: (N, 3) their outward unit normals.
        hand_distance: (N,) the hand's signed distance at the samples (negative inside the hand).
        centre: (3,) torque reference.
        contact_distance: samples with ``hand_distance <= contact_distance`` are in contact, metres.
        cluster: voxel edge of the contact merging, metres.
        mu, n_edges: friction cone (see :func:`contact_wrenches`).
        torque_length: metres; default half the diagonal of ``object_points``' bounding box.

    Returns:
        (eps, number of contacts after merging); (0.0, 0) when nothing touches.
    """
    p = _np(object_points).reshape(-1, 3)
    n = _np(object_normals).reshape(-1, 3)
    d = _np(hand_distance).reshape(-1)
    if not (len(p) == len(n) == len(d)):
        raise DexfgError(f"grasp_epsilon: {len(p)} points, {len(n)} normals and {len(d)} distances must match")
    if not cluster > 0:
        raise DexfgError(f"grasp_epsilon: cluster must be > 0, got {cluster}")
    if torque_length is None and len(p):
        torque_length = 0.5 * float(np.linalg.norm(p.max(0) - p.min(0)))
    cp, cn = contact_clusters(p, n, d, contact_distance, cluster)
    if len(cp) == 0:
        return 0.0, 0
    w = contact_wrenches(cp, -cn, centre, mu=mu, n_edges=n_edges, torque_length=torque_length)
    return epsilon_quality(w), len(cp)


def contact_clusters(p: np.ndarray, n: np.ndarray, d: np.ndarray, contact_distance: float,
                     cluster: float) -> tuple[np.ndarray, np.ndarray]:
    """(C, 3) contact positions and (C, 3) outward unit normals: the samples with ``d <=
    contact_distance`` merged on a grid of edge ``cluster`` (mean position, re-normalised mean normal;
    a cell whose normals cancel is dropped)."""
    touch = d <= contact_distance
    if not touch.any():
        return np.zeros((0, 3)), np.zeros((0, 3))
    pt, nt = p[touch], n[touch]
    _, inv = np.unique(np.floor(pt / cluster).astype(np.int64), axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    k = int(inv.max()) + 1
    count = np.bincount(inv, minlength=k)[:, None].astype(np.float64)
    cp, cn = np.zeros((k, 3)), np.zeros((k, 3))
    np.add.at(cp, inv, pt)
    np.add.at(cn, inv, nt)
    cp /= count
    length = np.linalg.norm(cn, axis=1)
    keep = length > 1e-9  # opposite normals in one cell cancel: no usable direction
    return cp[keep], cn[keep] / length[keep, None]


# ---------------------------------------------------------------------------------- published variants
def unit_normal_force_wrenches(points, inward_normals, centre, mu: float, n_edges: int,
                               torque_scale: float) -> np.ndarray:
    """(K, E, 6) cone-edge wrenches with a unit *normal* force component, as GraspIt! and
    DexGraspNet build them: ``f = n + mu (cos a t1 + sin a t2)`` (not normalised; |f| = sqrt(1 + mu^2)),
    torque ``torque_scale * (p - centre) x f``."""
    p = _np(points).reshape(-1, 3)
    n = _np(inward_normals).reshape(-1, 3)
    if len(p) == 0:
        return np.zeros((0, n_edges, 6))
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    t1, t2 = _tangents(n)
    a = 2 * np.pi * np.arange(n_edges) / n_edges
    f = n[:, None] + mu * (np.cos(a)[None, :, None] * t1[:, None] + np.sin(a)[None, :, None] * t2[:, None])
    tau = torque_scale * np.cross((p - _np(centre).reshape(3))[:, None], f)
    return np.concatenate([f, tau], -1)


def epsilon_l1(wrenches: np.ndarray) -> float:
    """GraspIt!'s L1 Ferrari-Canny quality of (K, E, 6) contact wrenches (the contacts' normal
    forces summing to at most 1): the in-radius of the hull of every edge wrench."""
    return epsilon_quality(wrenches.reshape(-1, wrenches.shape[-1])) if len(wrenches) else 0.0


def epsilon_linf(wrenches: np.ndarray, directions: int = 2000, refine: int = 8, seed: int = 0) -> float:
    """GraspIt!'s L-infinity Ferrari-Canny quality of (K, E, 6) contact wrenches (each contact's
    normal force at most 1): the in-radius of the Minkowski sum P of the contacts' sets
    conv({0} U edges), i.e. ``min over unit u of h(u) = sum_k max(0, max_e u . w_ke)``. The minimum
    is searched from random directions and the L1 hull's facet normals, the best ``refine`` polished
    by :func:`_polish_linf` (a local search, so the value is an upper bound: exact on the tests'
    hand-computed cases, to 1e-9 against the explicit Minkowski sum); 0 when the L1 quality is 0
    (the origin is inside one set iff inside the other). On random contacts around a sphere (many
    local minima) fewer than 8 starts were up to 3 % high."""
    return graspit_epsilons(wrenches, directions, refine, seed)[1]


def graspit_epsilons(wrenches: np.ndarray, directions: int = 2000, refine: int = 8,
                     seed: int = 0) -> tuple[float, float]:
    """(:func:`epsilon_l1`, :func:`epsilon_linf`) of (K, E, 6) contact wrenches, the L1 hull built once."""
    return _graspit_epsilons(wrenches, directions, refine, seed)[:2]


def _support(wrenches: np.ndarray, u: np.ndarray) -> float:
    """h(u) = sum_k max(0, max_e u . w_ke): the support function of the Minkowski sum at ``u``."""
    return float(np.maximum((wrenches @ u).max(1), 0.0).sum())


def _polish_linf(wrenches: np.ndarray, starts: np.ndarray, iterations: int = 50) -> float:
    """The lowest local minimum of h(u) / |u| reached from the (n, d) unit directions ``starts``,
    by linear programs (one constraint matrix for all of them).

    Minimising h over the plane ``u0 . u = 1`` (an LP: minimise sum t_k, t_k >= u . w_ke, t_k >= 0)
    gives, by LP duality, the distance along the ray u0 to the boundary of P, and at its optimum u*
    the normal of the facet the ray meets; h(u* / |u*|) = h(u*) / |u*| <= h(u0), so stepping to that
    normal never goes up, and a direction that is its own facet's normal (the facet's nearest point
    to the origin lies on it) is a fixed point. A few steps; each a HiGHS LP of K + d variables.
    Replaces an SLSQP epigraph solve that cost seconds per start on grasps with ~100 contacts."""
    from scipy.optimize import linprog  # lazy: only this variant needs it

    K, E, d = wrenches.shape
    A = np.zeros((K * E, d + K))
    A[:, :d] = wrenches.reshape(-1, d)
    A[np.arange(K * E), d + np.repeat(np.arange(K), E)] = -1.0  # u . w_ke - t_k <= 0
    cost = np.r_[np.zeros(d), np.ones(K)]
    bounds = [(None, None)] * d + [(0.0, None)] * K
    lowest = math.inf
    for u in starts:
        best = _support(wrenches, u)
        for _ in range(iterations):
            r = linprog(cost, A_ub=A, b_ub=np.zeros(K * E), A_eq=np.r_[u, np.zeros(K)][None], b_eq=[1.0],
                        bounds=bounds, method="highs")
            if r.status != 0:
                break
            step = r.x[:d] / float(np.linalg.norm(r.x[:d]))
            value = _support(wrenches, step)
            if value >= best * (1 - 1e-12):
                break
            u, best = step, value
        lowest = min(lowest, best)
    return lowest


def _graspit_epsilons(wrenches: np.ndarray, directions: int = 2000, refine: int = 8,
                      seed: int = 0) -> tuple[float, float, ConvexHull | None]:
    """:func:`graspit_epsilons` and the L1 hull (None where the wrenches span none)."""
    if len(wrenches) == 0:
        return 0.0, 0.0, None
    l1, hull = _hull_in_radius(wrenches.reshape(-1, wrenches.shape[-1]))
    if l1 == 0.0 or hull is None:
        return 0.0, 0.0, hull
    K, E, d = wrenches.shape
    rng = np.random.default_rng(seed)
    # starts: random directions and every facet normal of the L1 hull (a grasp with 100 contacts
    # has ~300k: scored in blocks, so memory stays bounded; the 2000 nearest facets alone were up
    # to 7 % high on the quick benchmark's knife grasps)
    cands = np.concatenate([rng.normal(size=(directions, d)), hull.equations[:, :d]])
    cands /= np.linalg.norm(cands, axis=1, keepdims=True)
    # one matrix product per block for every (edge, direction) pair: (K E, n) -> per contact max over edges
    flat = wrenches.reshape(-1, d)
    block = max(1, 2 ** 24 // (K * E))
    scores = np.concatenate([np.maximum((flat @ cands[i:i + block].T).reshape(K, E, -1).max(1), 0.0).sum(0)
                             for i in range(0, len(cands), block)])
    best = min(float(scores.min()), _polish_linf(wrenches, cands[np.argsort(scores)[:refine]]))
    return l1, max(best, 0.0), hull


def q1_dexgraspnet(points, inward_normals, origin, mu: float = 1.0, n_edges: int = 8,
                   lambda_torque: float = 10.0) -> float:
    """DexGraspNet's Q1 (its ``cal_q1``): unit-normal-force cone edges, torque
    ``lambda_torque * (p - origin) x f`` (no division by a length), the zero wrench added to the
    hull, Q1 = min(1, the smallest distance from the origin to a facet plane); 0 when the hull is
    flat."""
    w = unit_normal_force_wrenches(points, inward_normals, origin, mu, n_edges, lambda_torque).reshape(-1, 6)
    if len(w) == 0:
        return 0.0
    w = np.concatenate([w, np.zeros((1, 6))])
    hull = _convex_hull(w)
    if hull is None:
        return 0.0
    return float(min(1.0, np.abs(hull.equations[:, -1]).min()))


def max_radius(vertices, centre) -> float:
    """GraspIt!'s torque length: the object's largest distance from its centre of mass, metres."""
    return float(np.linalg.norm(_np(vertices) - _np(centre).reshape(3), axis=1).max())


@torch.no_grad()
def grasp_quality(model: HandModel, q: torch.Tensor, wrist: torch.Tensor, obj: ObjectMesh,
                  settings: QualitySettings = QualitySettings(), published: bool = True) -> dict:
    """eps-quality of grasp (1, Ja) ``q`` at (1, 4, 4) ``wrist`` on ``obj`` and its number of contacts;
    with ``published`` also GraspIt!'s L1 and L-infinity variants and DexGraspNet's Q1 (most of the
    cost: a planner ranking by ``eps_quality`` alone leaves them out)."""
    P, N = obj.sample_surface(settings.points, seed=7)
    T = model.forward_kinematics(q.double(), wrist.double())
    per_link = model.signed_distance(T, torch.as_tensor(P, dtype=torch.float64, device=T.device)[None],
                                     per_link=True)[0].cpu().numpy()  # (N, L)
    d = per_link.min(1)
    com = np.asarray(obj.mesh.center_mass)
    if not published:
        eps, n = grasp_epsilon(P, N, d, com, settings.contact_distance, settings.cluster, settings.mu,
                               settings.cone_edges)
        return {"eps_quality": float(eps), "eps_contacts": int(n)}
    cp, cn = contact_clusters(P, N, d, settings.contact_distance, settings.cluster)
    radius = max_radius(obj.mesh.vertices, com)
    w = unit_normal_force_wrenches(cp, -cn, com, settings.mu, settings.cone_edges, 1.0 / radius)
    out: dict = {"eps_contacts": int(len(cp))}
    out["eps_graspit_l1"], out["eps_graspit_linf"], hull = _graspit_epsilons(w)
    # DexFG's own eps (grasp_epsilon: unit edges, torque over half the samples' diagonal) is a
    # per-axis scaling D of these wrenches, so its hull is D times this one: read off its facets
    torque_length = 0.5 * float(np.linalg.norm(P.max(0) - P.min(0)))
    unit = 1.0 / np.sqrt(1.0 + settings.mu ** 2)
    D = np.r_[[unit] * 3, [unit * radius / torque_length] * 3]
    out["eps_quality"] = _scaled_in_radius(hull, D) if hull is not None else 0.0
    nearest = per_link.argmin(0)  # (L,) each link's nearest object sample
    touch = per_link[nearest, np.arange(per_link.shape[1])] < settings.q1_contact
    out["q1_dexgraspnet"] = q1_dexgraspnet(P[nearest[touch]], -N[nearest[touch]], com, settings.q1_mu,
                                           settings.cone_edges, settings.q1_lambda_torque)
    return out


def _scaled_in_radius(hull: ConvexHull, D: np.ndarray) -> float:
    """:func:`epsilon_quality` of the hull's points scaled per axis by (d,) ``D`` > 0, from its facets:
    the facet ``n . x + b <= 0`` becomes ``(n / D) . x' + b <= 0``, at distance ``-b / |n / D|``."""
    eqs = hull.equations
    eps = float((-eqs[:, -1] / np.linalg.norm(eqs[:, :-1] / D, axis=1)).min())
    tol = 1e-12 * float(np.abs(hull.points * D).max())
    return eps if eps > tol else 0.0
