"""Closest distances between point sets, differentiated through the closest pair only."""
from __future__ import annotations

import torch
from torch import Tensor


#: entries of a pairwise distance matrix searched at a time on a CPU: small enough that the matrix
#: stays in cache (the optimiser's pair-term search over a (100, 480, 960) matrix ran 2x faster in
#: one-row blocks than whole)
CPU_SEARCH_ENTRIES = 1 << 19


def rows_per_chunk(device: torch.device, entries_per_row: int) -> int:
    """How many leading rows a nearest-element search takes at a time: a cache-sized block on a
    CPU (:data:`CPU_SEARCH_ENTRIES`), everything at once on a GPU."""
    if device.type != "cpu":
        return 1 << 62
    return max(1, CPU_SEARCH_ENTRIES // max(1, entries_per_row))


def even_blocks(n: int, size: int) -> int:
    """The block size that splits ``n`` items into as many blocks as ``size`` does, of even sizes."""
    return -(-n // -(-n // max(1, size))) if n > 0 else 1


def set_distance(a: Tensor, b: Tensor) -> Tensor:
    """(B, S, R) the smallest distance between each set of ``a`` (B, S, Ka, 3) and each set of ``b``
    (B, R, Kb, 3).

    The same value and gradient as ``cdist(a, b)`` reshaped to (B, S, Ka, R, Kb) and ``amin`` over
    (2, 4), but the closest pair is found without autograd and only its distance is differentiated:
    the backward of ``amin`` over the full matrix (an equality mask and a sum over all S Ka R Kb
    entries) cost several times the forward in the optimiser's step. At an exact tie the gradient goes
    to one of the tied pairs (``amin`` splits it among them). The search compares squared distances
    (``|a|^2 + |b|^2 - 2 a.b``, rounded otherwise than ``cdist``'s, so a near-tie within that
    rounding may pick the other pair), a cache-sized block of rows at a time.
    """
    B, S, Ka, _ = a.shape
    R, Kb = b.shape[1], b.shape[2]
    if B == 0 or S == 0 or R == 0:
        return a.new_zeros(B, S, R)
    with torch.no_grad():
        rows = even_blocks(B, rows_per_chunk(a.device, S * Ka * R * Kb))
        a_parts, b_parts = [], []
        for s in range(0, B, rows):
            n = min(rows, B - s)
            pa = a[s:s + rows].reshape(n, S * Ka, 3)
            pb = b[s:s + rows].reshape(n, R * Kb, 3)
            # |b|^2 - 2 a.b; its min over each b set (amin: values only, many times faster than min with
            # indices), |a|^2 (constant along b) added, the a point of each (S, R) pair, then its b point
            d2 = torch.baddbmm((pb * pb).sum(-1)[:, None], pa, pb.transpose(1, 2), alpha=-2).reshape(n, S, Ka, R, Kb)
            d_b = d2.amin(dim=4)
            j_a = (d_b + (pa * pa).sum(-1).reshape(n, S, Ka, 1)).argmin(dim=2)  # (b, S, R): the a point
            a_parts.append(j_a)
            row = d2.gather(2, j_a[:, :, None, :, None].expand(-1, -1, 1, -1, Kb))  # (b, S, 1, R, Kb)
            b_parts.append(row.argmin(dim=4).squeeze(2))  # (b, S, R): its b point
        i_a, i_b = torch.cat(a_parts), torch.cat(b_parts)
    pa = a.gather(2, i_a[..., None].expand(-1, -1, -1, 3))  # (B, S, R, 3)
    pb = b.gather(2, i_b.transpose(1, 2)[..., None].expand(-1, -1, -1, 3)).transpose(1, 2)  # (B, S, R, 3)
    return (pa - pb).norm(dim=-1)
