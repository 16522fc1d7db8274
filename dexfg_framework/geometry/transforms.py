"""Rigid transforms. Quaternions are ``wxyz`` (as in MuJoCo and pytorch-kinematics)."""
from __future__ import annotations

import torch
from torch import Tensor


def quaternion_to_matrix(q: Tensor) -> Tensor:
    """(..., 4) wxyz quaternion (normalised here) -> (..., 3, 3) rotation."""
    q = q / q.norm(dim=-1, keepdim=True).clamp_min(1e-12)
    w, x, y, z = q.unbind(-1)
    return torch.stack([
        1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
    ], dim=-1).reshape(*q.shape[:-1], 3, 3)


def matrix_to_quaternion(R: Tensor) -> Tensor:
    """(..., 3, 3) rotation -> (..., 4) wxyz quaternion with w >= 0."""
    m = R
    t = m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2]
    cands = torch.stack([
        torch.stack([1 + t, m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]], -1),
        torch.stack([m[..., 2, 1] - m[..., 1, 2], 1 + m[..., 0, 0] - m[..., 1, 1] - m[..., 2, 2],
                     m[..., 0, 1] + m[..., 1, 0], m[..., 0, 2] + m[..., 2, 0]], -1),
        torch.stack([m[..., 0, 2] - m[..., 2, 0], m[..., 0, 1] + m[..., 1, 0],
                     1 - m[..., 0, 0] + m[..., 1, 1] - m[..., 2, 2], m[..., 1, 2] + m[..., 2, 1]], -1),
        torch.stack([m[..., 1, 0] - m[..., 0, 1], m[..., 0, 2] + m[..., 2, 0], m[..., 1, 2] + m[..., 2, 1],
                     1 - m[..., 0, 0] - m[..., 1, 1] + m[..., 2, 2]], -1),
    ], dim=-2)  # (..., 4, 4): each row is 4*q*q_k for the k-th largest-component choice
    diag = torch.stack([1 + t, 1 + m[..., 0, 0] - m[..., 1, 1] - m[..., 2, 2],
                        1 - m[..., 0, 0] + m[..., 1, 1] - m[..., 2, 2], 1 - m[..., 0, 0] - m[..., 1, 1] + m[..., 2, 2]], -1)
    best = diag.argmax(dim=-1)
    q = torch.gather(cands, -2, best[..., None, None].expand(*best.shape, 1, 4)).squeeze(-2)
    q = q / q.norm(dim=-1, keepdim=True)
    return torch.where(q[..., :1] < 0, -q, q)


def pose_to_matrix(position: Tensor, quaternion_wxyz: Tensor) -> Tensor:
    """(B, 3) position and (B, 4) wxyz quaternion -> (B, 4, 4) homogeneous transform."""
    B = position.shape[:-1]
    T = torch.zeros(*B, 4, 4, dtype=position.dtype, device=position.device)
    T[..., :3, :3] = quaternion_to_matrix(quaternion_wxyz)
    T[..., :3, 3] = position
    T[..., 3, 3] = 1.0
    return T


def as_transform(wrist, batch: int, dtype: torch.dtype, device: torch.device) -> Tensor:
    """Normalise a wrist pose to (B, 4, 4).

    Accepts ``None`` (identity), a (B, 4, 4) or (4, 4) matrix, a (B, 7) or (7,) tensor
    ``[x, y, z, qw, qx, qy, qz]``, or a ``(position, quaternion_wxyz)`` pair.
    """
    if wrist is None:
        return torch.eye(4, dtype=dtype, device=device).expand(batch, 4, 4)
    if isinstance(wrist, (tuple, list)):
        pos, quat = (torch.as_tensor(w, dtype=dtype, device=device) for w in wrist)
        return pose_to_matrix(pos, quat).expand(batch, 4, 4) if pos.dim() == 1 else pose_to_matrix(pos, quat)
    wrist = torch.as_tensor(wrist, dtype=dtype, device=device)
    if wrist.shape[-2:] == (4, 4):
        return wrist.expand(batch, 4, 4) if wrist.dim() == 2 else wrist
    if wrist.shape[-1] == 7:
        T = pose_to_matrix(wrist[..., :3], wrist[..., 3:])
        return T.expand(batch, 4, 4) if T.dim() == 2 else T
    raise ValueError(f"wrist: expected (B, 4, 4), (B, 7) or (position, quaternion), got shape {tuple(wrist.shape)}")


def rotation_angle(R1: Tensor, R2: Tensor, eps: float = 1e-6) -> Tensor:
    """(..., 3, 3) x 2 -> (...) angle of R1^T R2, radians (0 .. pi): the quaternion distance
    2 arccos |<q1, q2>|, computed with atan2 so its gradient stays finite at and near zero
    (``eps``: the smoothing of that gradient; 0 for the exact angle)."""
    Rr = R1.transpose(-1, -2) @ R2
    c = (Rr.diagonal(dim1=-2, dim2=-1).sum(-1) - 1.0) / 2.0
    v = torch.stack([Rr[..., 2, 1] - Rr[..., 1, 2], Rr[..., 0, 2] - Rr[..., 2, 0], Rr[..., 1, 0] - Rr[..., 0, 1]],
                    -1) / 2.0
    return torch.atan2(torch.sqrt(v.pow(2).sum(-1) + eps ** 2), c)


def axis_angle_to_matrix(r: torch.Tensor) -> torch.Tensor:
    """(B, 3) axis-angle -> (B, 3, 3), smooth at 0."""
    theta2 = (r * r).sum(-1, keepdim=True)
    theta = torch.sqrt(theta2 + 1e-12)
    K = torch.zeros(r.shape[0], 3, 3, dtype=r.dtype, device=r.device)
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -r[:, 2], r[:, 1], -r[:, 0]
    K = K - K.transpose(1, 2)
    s = (torch.sin(theta) / theta)[..., None]
    c = ((1 - torch.cos(theta)) / (theta2 + 1e-12))[..., None]
    return torch.eye(3, dtype=r.dtype, device=r.device) + s * K + c * K @ K


def rotation_6d_to_matrix(r6: Tensor) -> Tensor:
    """(..., 6) the first two columns of a rotation, unnormalised -> (..., 3, 3) by Gram-Schmidt
    (Zhou et al. 2019's continuous rotation representation)."""
    a, b = r6[..., :3], r6[..., 3:]
    x = a / a.norm(dim=-1, keepdim=True).clamp_min(1e-8)
    b = b - (x * b).sum(-1, keepdim=True) * x
    y = b / b.norm(dim=-1, keepdim=True).clamp_min(1e-8)
    z = torch.cross(x, y, dim=-1)
    return torch.stack([x, y, z], -1)


def matrix_to_rotation_6d(R: Tensor) -> Tensor:
    """(..., 3, 3) -> (..., 6) its first two columns."""
    return torch.cat([R[..., :, 0], R[..., :, 1]], -1)
