"""Weights files: a module's tensors and string metadata in safetensors (nothing is unpickled),
written atomically. Shared by the shape model, the DexFG-Net networks and the voxel baselines,
which each add and check their own metadata."""
from __future__ import annotations

from pathlib import Path

import torch

from dexfg_framework.atomic import atomic_path
from dexfg_framework.errors import DexfgError


def save_module(path: str | Path, module: torch.nn.Module, meta: dict[str, str]) -> Path:
    """Write ``module``'s state dict (on the CPU) and ``meta`` to ``path`` atomically."""
    from safetensors.torch import save_file  # lazy: only when weights are written

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tensors = {k: v.detach().cpu().contiguous() for k, v in module.state_dict().items()}
    with atomic_path(path) as tmp:
        save_file(tensors, str(tmp), metadata=meta)
    return path


def read_tensors(path: Path, what: str, device: str = "cpu") -> tuple[dict[str, str], dict[str, torch.Tensor]]:
    """(metadata, tensors) of an existing safetensors file; a damaged or foreign file is a
    DexfgError naming it and ``what`` it should have been."""
    from safetensors import SafetensorError, safe_open  # lazy: only when weights are read
    from safetensors.torch import load_file  # lazy: only when weights are read

    try:
        with safe_open(str(path), framework="pt") as f:
            meta = f.metadata() or {}
        tensors = load_file(str(path), device=str(device))
    except (SafetensorError, OSError, ValueError) as e:
        raise DexfgError(f"{path}: not a readable safetensors {what} ({e})") from None
    return meta, tensors
