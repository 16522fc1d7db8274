"""The versions of the packages whose APIs and numbers DexFG depends on (for reports and bug reports)."""
from __future__ import annotations

import os
from importlib import metadata

#: Distributions named in benchmark output, ``dexfg --version`` and test-run headers.
KEY_PACKAGES = ("torch", "pytorch_kinematics", "mujoco", "manifold3d", "trimesh", "numpy", "scipy", "nlopt")


def package_versions(names: tuple[str, ...] = KEY_PACKAGES) -> dict[str, str]:
    """``{distribution name: installed version}``; ``"not installed"`` where one is missing."""
    out = {}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def versions_line(names: tuple[str, ...] = KEY_PACKAGES) -> str:
    """One line, e.g. ``torch 2.13.0+cpu, pytorch_kinematics 0.10.0, ...``."""
    return ", ".join(f"{k} {v}" for k, v in package_versions(names).items())


def environment_line() -> str:
    """The versions line plus torch's thread count: what every benchmark prints beside its figures."""
    import torch  # here, not at the top: `dexfg --version` prints the versions without importing torch

    return (f"{versions_line()}; {torch.get_num_threads()} torch threads; "
            f"OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY', 'unset')}")
