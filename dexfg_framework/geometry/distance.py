"""Closest distances between point sets, differentiated through the closest pair only."""
from __future__ import annotations

import torch
from torch import Tensor


def set_distance(a: Tensor, b: Tensor) -> Tensor:
    """(B, S, R) the smallest distance between each set of ``a`` (B, S, Ka, 3) and each set of ``b``
    (B, R, Kb, 3).

    The same value and gradient as ``cdist(a, b)`` reshaped to (B, S, Ka, R, Kb) and ``amin`` over
    (2, 4), but the closest pair is found without autograd and only its distance is differentiated:
    the backward of ``amin`` over the full matrix (an equality mask and a sum over all S Ka R Kb
    entries) cost several times the forward in the optimiser's step. At an exact tie the gradient goes
    to one of the tied pairs (``amin`` splits it among them).
    """
    B, S, Ka, _ = a.shape
    R, Kb = b.shape[1], b.shape[2]
    with torch.no_grad():
        d = torch.cdist(a.reshape(B, S * Ka, 3), b.reshape(B, R * Kb, 3)).reshape(B, S, Ka, R, Kb)
        d_b, i_b = d.min(dim=4)  # (B, S, Ka, R): closest point of each b set to each a point
        i_a = d_b.argmin(dim=2)  # (B, S, R): the a point of the closest pair
        i_b = i_b.gather(2, i_a[:, :, None]).squeeze(2)  # (B, S, R): its b point
    pa = a.gather(2, i_a[..., None].expand(-1, -1, -1, 3))  # (B, S, R, 3)
    pb = b.gather(2, i_b.transpose(1, 2)[..., None].expand(-1, -1, -1, 3)).transpose(1, 2)  # (B, S, R, 3)
    return (pa - pb).norm(dim=-1)
