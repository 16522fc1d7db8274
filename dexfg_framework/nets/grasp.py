"""A grasp as the networks see it: one vector per grasp, for any hand.

    g = [q_n (Ja), t / 0.1 m (3), r6 (6)]

``q_n`` are the actuated joints mapped to [-1, 1] across their limits, ``t`` the palm-frame origin in
the object frame in decimetres (so every part of ``g`` is of order one) and ``r6`` the first two
columns of the palm-frame rotation (continuous, unlike quaternions or Euler angles). The hand is
rebuilt from ``g`` through :class:`~dexfg_framework.hands.model.HandModel` (couplings and mimics
applied), differentiably, so losses on hand points reach the network.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import torch
from torch import Tensor

from dexfg_framework.geometry.transforms import matrix_to_rotation_6d, rotation_6d_to_matrix

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel

TRANSLATION_UNIT = 0.1  # m per unit of g's translation part


class GraspCoder:
    """Grasp (q, palm pose) <-> vector ``g`` for one hand."""

    def __init__(self, model: HandModel):
        self.model = model
        self.doa = model.doa

    @property
    def size(self) -> int:
        return self.doa + 9

    def _limits(self, like: Tensor) -> tuple[Tensor, Tensor]:
        lo, hi = self.model.limits(like.dtype, like.device)
        return lo, (hi - lo).clamp_min(1e-6)

    def encode(self, q: Tensor, wrist: Tensor) -> Tensor:
        """(B, Ja) joints and (B, 4, 4) palm poses -> (B, Ja + 9)."""
        lo, span = self._limits(q)
        qn = 2 * (q - lo) / span - 1
        return torch.cat([qn, wrist[:, :3, 3] / TRANSLATION_UNIT, matrix_to_rotation_6d(wrist[:, :3, :3])], -1)

    def joints(self, g: Tensor) -> Tensor:
        """(B, Ja) joint angles of ``g`` (clamped into the limits: a network may step past them)."""
        lo, span = self._limits(g)
        return lo + span * (g[:, :self.doa].clamp(-1, 1) + 1) / 2

    def wrist(self, g: Tensor) -> Tensor:
        """(B, 4, 4) palm poses of ``g``."""
        W = torch.zeros(g.shape[0], 4, 4, dtype=g.dtype, device=g.device)
        W[:, :3, :3] = rotation_6d_to_matrix(g[:, self.doa + 3:self.doa + 9])
        W[:, :3, 3] = g[:, self.doa:self.doa + 3] * TRANSLATION_UNIT
        W[:, 3, 3] = 1.0
        return W

    def decode(self, g: Tensor) -> tuple[Tensor, Tensor]:
        """(B, Ja + 9) -> (B, Ja) joints and (B, 4, 4) palm poses."""
        return self.joints(g), self.wrist(g)

    def normalise(self, g: Tensor) -> Tensor:
        """``g`` with joints clamped and its rotation part made orthonormal (a valid grasp)."""
        q, W = self.decode(g)
        return self.encode(q, W)
