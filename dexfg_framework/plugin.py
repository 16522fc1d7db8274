"""The pluggy markers of DexFG's plugin system (project name ``dexfg``): ``hookspec`` for the
extension points in :mod:`dexfg_framework.registry.hookspecs`, ``hookimpl`` for plugins
(re-exported as ``dexfg_framework.hookimpl``)."""
from __future__ import annotations

import pluggy

hookspec = pluggy.HookspecMarker("dexfg")
hookimpl = pluggy.HookimplMarker("dexfg")
