"""The registry: finds plugins through the ``dexfg`` entry points and loads what they provide.

A plugin that fails to import, whose hook raises, or that returns an invalid
hand is reported by name in :attr:`Registry.problems`; the others still load.
Environment:

* ``DEXFG_DISABLE_PLUGINS=a,b``: do not load these plugins (entry-point names).
* ``DEXFG_HAND_PATH`` / ``DEXFG_CATEGORY_PATH``: extra hand / category folders (or folders
  of them), ``os.pathsep`` separated; a data-only hand or category needs no Python code.
"""
from __future__ import annotations

import importlib.metadata
import os
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

import pluggy

from dexfg_framework.errors import DexfgError, DuplicateNameError, SpecError, unknown_name
from dexfg_framework.registry import hookspecs
from dexfg_framework.registry.builtin import category_folders, hand_folders

ENTRY_POINT_GROUP = "dexfg"


@dataclass
class Registry:
    """Typed facade over the pluggy plugin manager."""

    pm: pluggy.PluginManager
    problems: list[str] = field(default_factory=list)
    _cache: dict = field(default_factory=dict)

    def register(self, plugin: ModuleType | object, name: str) -> None:
        """Register a plugin object (module or class instance with hookimpls) under ``name``."""
        self.pm.register(plugin, name=name)
        self._cache.clear()

    @property
    def plugin_names(self) -> list[str]:
        return sorted(n for n, _ in self.pm.list_name_plugin())

    def _collect(self, hook_name: str) -> list[tuple[str, object]]:
        """Call one hook plugin by plugin; a failing plugin is recorded, the rest go on."""
        out = []
        for impl in getattr(self.pm.hook, hook_name).get_hookimpls():
            try:
                result = impl.function()
            except Exception as e:
                self.problems.append(f"plugin {impl.plugin_name!r}: {hook_name} raised "
                                     f"{type(e).__name__}: {e}")
                continue
            if result is None:
                continue
            if not isinstance(result, (list, tuple)):
                self.problems.append(f"plugin {impl.plugin_name!r}: {hook_name} must return a list, "
                                     f"got {type(result).__name__}")
                continue
            out += [(impl.plugin_name, r) for r in result]
        return out

    def _folder_entries(self, kind: str, hook_name: str, env_var: str, find) -> list[tuple[str, object]]:
        """(plugin, folder) of every folder a hook or ``env_var`` provides (an empty path is a problem)."""
        entries = self._collect(hook_name)
        for path in os.environ.get(env_var, "").split(os.pathsep):
            if path:
                found = find(Path(path))
                problem = f"{env_var}: {path} holds no {kind} folder"
                if not found and problem not in self.problems:
                    self.problems.append(problem)
                entries += [(env_var, f) for f in found]
        return entries

    def _load_folders(self, kind: str, hook_name: str, env_var: str, find, load) -> dict:
        """Load every folder a hook (or ``env_var``) provides; bad ones become problems, duplicates errors."""
        entries = self._folder_entries(kind, hook_name, env_var, find)
        loaded: dict = {}
        for plugin, folder in entries:
            try:
                item = load(Path(str(folder)), plugin)
            except SpecError as e:
                self.problems.append(f"plugin {plugin!r}: invalid {kind}: {e}")
                continue
            if item.name in loaded:
                other = loaded[item.name]
                raise DuplicateNameError(
                    f"{kind} {item.name!r} is provided by both plugin {other.source!r} ({other.folder}) and plugin "
                    f"{plugin!r} ({item.folder}); uninstall or disable one (DEXFG_DISABLE_PLUGINS={plugin})")
            loaded[item.name] = item
        return dict(sorted(loaded.items()))

    def _lookup(self, kind: str, name: str, items: dict):
        if name not in items:
            err = unknown_name(kind, name, items)
            if self.problems:  # it may be in a plugin that failed to load
                raise DexfgError(f"{err}\nPlugins with problems:\n" + "\n".join(f"  {p}" for p in self.problems))
            raise err
        return items[name]

    def hands(self) -> dict:
        """name -> :class:`~dexfg_framework.hands.description.HandDescription`, sorted by name."""
        if "hands" not in self._cache:
            from dexfg_framework.hands.description import load_hand_folder  # lazy: plugin parts load on demand

            self._cache["hands"] = self._load_folders(
                "hand", "dexfg_register_hands", "DEXFG_HAND_PATH", hand_folders,
                lambda folder, plugin: load_hand_folder(folder, source=plugin))
        return self._cache["hands"]

    def _hand_folders(self) -> dict[str, tuple[str, Path]]:
        """name -> (plugin, folder) of every hand, from each hand.yaml's ``name`` alone (fast: no
        URDF, no checks); a folder whose name cannot be read is loaded in full to report why."""
        if "hand_folders" not in self._cache:
            import yaml  # lazy: only when names are read from hand.yaml

            from dexfg_framework.specs.load import parse_yaml  # lazy: as yaml

            entries = self._folder_entries("hand", "dexfg_register_hands", "DEXFG_HAND_PATH", hand_folders)
            found: dict[str, tuple[str, Path]] = {}
            for plugin, folder in entries:
                folder = Path(str(folder))
                try:
                    name = parse_yaml((folder / "hand.yaml").read_text()).get("name")
                except (OSError, yaml.YAMLError, AttributeError):
                    name = None
                if not isinstance(name, str) or not name:
                    self.hands()  # loads every folder: the unreadable one becomes a problem
                    return {n: (d.source, d.folder) for n, d in self._cache["hands"].items()}
                if name in found and found[name][1] != folder:
                    raise DuplicateNameError(
                        f"hand {name!r} is provided by both plugin {found[name][0]!r} ({found[name][1]}) and plugin "
                        f"{plugin!r} ({folder}); uninstall or disable one (DEXFG_DISABLE_PLUGINS={plugin})")
                found[name] = (plugin, folder)
            self._cache["hand_folders"] = found
        return self._cache["hand_folders"]

    def hand(self, name: str):
        """The hand ``name``, loaded and checked on first use (the other hands are not loaded); an
        unknown name lists what is installed and suggests the close match."""
        if "hands" in self._cache:
            return self._lookup("hand", name, self._cache["hands"])
        one = self._cache.setdefault("hand_by_name", {})
        if name not in one:
            folders = self._hand_folders()
            if name not in folders:
                return self._lookup("hand", name, self.hands())  # the full load names what failed
            from dexfg_framework.hands.description import load_hand_folder

            plugin, folder = folders[name]
            try:
                one[name] = load_hand_folder(folder, source=plugin)
            except SpecError as e:
                self.problems.append(f"plugin {plugin!r}: invalid hand: {e}")
                return self._lookup("hand", name, {n: None for n in folders if n != name})
        return one[name]

    def hand_model(self, name: str):
        """The :class:`~dexfg_framework.hands.model.HandModel` of hand ``name`` (built once per registry)."""
        models = self._cache.setdefault("hand_models", {})
        if name not in models:
            from dexfg_framework.hands.model import HandModel  # lazy: plugin parts load on demand

            models[name] = HandModel(self.hand(name))
        return models[name]

    def _load_classes(self, kind: str, hook_name: str, base: type) -> dict[str, type]:
        """name -> class from a hook that returns classes: non-subclasses of ``base`` (or ones without a
        ``name``) become problems, two different classes under one name an error."""
        found: dict[str, type] = {}
        for plugin, cls in self._collect(hook_name):
            name = getattr(cls, "name", "") if isinstance(cls, type) and issubclass(cls, base) else ""
            if not (isinstance(name, str) and name):
                self.problems.append(f"plugin {plugin!r}: {hook_name} returned {cls!r}, "
                                     f"not a {base.__name__} subclass with a name")
                continue
            if name in found and found[name] is not cls:
                raise DuplicateNameError(f"{kind} {name!r} is provided twice ({found[name].__module__} "
                                         f"and {cls.__module__}); uninstall or disable one")
            found[name] = cls  # type: ignore[assignment]  # checked: a subclass of base
        return found

    def generators(self) -> dict[str, type]:
        """name -> procedural shape generator class."""
        if "generators" not in self._cache:
            from dexfg_framework.objects.generator import ShapeGenerator  # lazy: plugin parts load on demand

            self._cache["generators"] = self._load_classes("shape generator", "dexfg_register_shape_generators",
                                                           ShapeGenerator)
        return self._cache["generators"]

    def planners(self) -> dict[str, type]:
        """name -> grasp planner class (DexFG's own and the baselines, plus any plugin's), sorted by name."""
        if "planners" not in self._cache:
            from dexfg_framework.planners.base import Planner  # lazy: plugin parts load on demand

            self._cache["planners"] = dict(sorted(self._load_classes("planner", "dexfg_register_planners",
                                                                     Planner).items()))
        return self._cache["planners"]

    def planner(self, name: str) -> type:
        """The planner class ``name``; an unknown name lists the installed ones."""
        return self._lookup("planner", name, self.planners())

    def categories(self) -> dict:
        """name -> :class:`~dexfg_framework.objects.category.Category`, sorted by name."""
        if "categories" not in self._cache:
            from dexfg_framework.objects.category import load_category_folder  # lazy: plugin parts load on demand

            gens = self.generators()
            loaded = self._load_folders(
                "category", "dexfg_register_object_categories", "DEXFG_CATEGORY_PATH", category_folders,
                lambda folder, plugin: load_category_folder(folder, gens, source=plugin))
            self._cache["categories"] = self._with_extensions(loaded)
        return self._cache["categories"]

    def _with_extensions(self, loaded: dict) -> dict:
        """The categories, each with the instances of the ``extends:`` packages that name it added
        (a package naming no installed category, or clashing with it, becomes a problem)."""
        from dexfg_framework.objects.category import CategoryExtension, extend_category  # lazy: as categories()

        cats = {n: c for n, c in loaded.items() if not isinstance(c, CategoryExtension)}
        for ext in (c for c in loaded.values() if isinstance(c, CategoryExtension)):
            base = cats.get(ext.spec.extends)
            if base is None:
                err = unknown_name("category", ext.spec.extends, cats)
                self.problems.append(f"plugin {ext.source!r}: {ext.folder / 'category.yaml'}: extends: {err}")
                continue
            for p in extend_category(base, ext):
                self.problems.append(f"plugin {ext.source!r}: {p}")
        return cats

    def category(self, name: str):
        """The category ``name``; an unknown name suggests the close match."""
        return self._lookup("category", name, self.categories())


def get_registry(load_entrypoints: bool = True) -> Registry:
    """Build a registry. With ``load_entrypoints`` False only the built-in plugin is loaded."""
    pm = pluggy.PluginManager("dexfg")
    pm.add_hookspecs(hookspecs)
    reg = Registry(pm)
    disabled = {n.strip() for n in os.environ.get("DEXFG_DISABLE_PLUGINS", "").split(",") if n.strip()}
    for n in disabled:
        pm.set_blocked(n)
    if not load_entrypoints:
        from dexfg_framework.registry import builtin  # lazy: plugin parts load on demand

        reg.register(builtin, "builtin")
        return reg
    seen = set()
    for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        if ep.name in disabled or ep.name in seen:
            continue
        seen.add(ep.name)
        dist = getattr(ep.dist, "name", "?")
        try:
            plugin = ep.load()
        except Exception as e:
            reg.problems.append(f"plugin {ep.name!r} (distribution {dist}): failed to import {ep.value}: "
                                f"{type(e).__name__}: {e}")
            continue
        try:
            pm.register(plugin, name=ep.name)
        except Exception as e:
            reg.problems.append(f"plugin {ep.name!r} (distribution {dist}): cannot register: "
                                f"{type(e).__name__}: {e}")
    while True:  # a plugin implementing a hook that does not exist is dropped, the rest go on
        try:
            pm.check_pending()
            break
        except pluggy.PluginValidationError as e:
            name = pm.get_name(e.plugin)
            reg.problems.append(f"plugin {name!r}: {e}")
            pm.unregister(e.plugin)
    return reg
