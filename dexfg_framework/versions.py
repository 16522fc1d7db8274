"""The versions of the packages whose APIs and numbers DexFG depends on (for reports and bug reports)."""
from __future__ import annotations

import hashlib
import os
from functools import lru_cache
from importlib import metadata
from pathlib import Path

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


def cpu_line() -> str:
    """The CPU model and clock as Linux reports them (``/proc/cpuinfo``), e.g. ``AMD EPYC at 2246 MHz``;
    figures from two machines (or two hosts of one VM) differ by this much, so it goes beside them."""
    try:
        with open("/proc/cpuinfo") as f:
            info = {k.strip(): v.strip() for k, v in (line.split(":", 1) for line in f if ":" in line)}
    except OSError:
        import platform  # lazy: only where /proc/cpuinfo is missing (not Linux)

        return platform.processor() or "unknown CPU"
    model = info.get("model name", "unknown CPU")
    try:
        return f"{model} at {float(info['cpu MHz']):.0f} MHz"
    except (KeyError, ValueError):
        return model


def environment_line() -> str:
    """The versions line plus the CPU and torch's thread count: what every benchmark prints beside its figures."""
    import torch  # here, not at the top: `dexfg --version` prints the versions without importing torch

    return (f"{versions_line()}; {cpu_line()}, {os.cpu_count()} cores; {torch.get_num_threads()} torch threads; "
            f"OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY', 'unset')}")


@lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """16 hex digits of a hash over this package's Python sources (path and bytes of each ``.py``
    file): it changes with any change to the code, where the package version does not. A dataset's
    manifest keeps the fingerprint of the code that made it, so a run resumed by other code says so."""
    root = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        h.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:16]
