"""DexFG: hand-agnostic functional dexterous grasp synthesis."""
from __future__ import annotations

__version__ = "0.1.0"

import os  # noqa: E402

# OpenMP threads that sleep when idle instead of spinning, unless the user chose otherwise. It must be
# set before torch loads libgomp, so import dexfg_framework before torch. Measured on the 2-core CI
# machine (docs/benchmarks.md): one optimisation alone 5.1 s instead of 6.8 s per object, and two
# processes side by side 6.7 s each instead of 100 s (spinning threads starve each other).
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from dexfg_framework.errors import DexfgError, PluginError, SpecError  # noqa: E402
#: Decorator for plugin hook implementations: ``@dexfg_framework.hookimpl``.
from dexfg_framework.plugin import hookimpl  # noqa: E402

__all__ = ["hookimpl", "__version__", "DexfgError", "SpecError", "PluginError", "HandModel", "get_registry"]


def __getattr__(name: str):
    # heavy imports (torch, pytorch-kinematics) only when asked for, so `dexfg --help` stays fast
    if name == "HandModel":
        from dexfg_framework.hands.model import HandModel

        return HandModel
    if name == "get_registry":
        from dexfg_framework.registry import get_registry

        return get_registry
    raise AttributeError(name)
