"""An object category folder, loaded and cross-checked, and its instances.

A folder holds ``category.yaml`` (:class:`~dexfg_framework.specs.category.CategorySpec`),
its demonstrations (``demos/*.yaml``), mesh files if any, and trained weights once made.
"""
from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from dexfg_framework.errors import SpecError, UnknownNameError, unknown_name
from dexfg_framework.objects.generator import Region, ShapeGenerator, Volume
from dexfg_framework.objects.mesh import ObjectMesh, load_mesh_file
from dexfg_framework.specs.category import CategoryExtensionSpec, CategorySpec, MeshInstanceSpec
from dexfg_framework.specs.load import load_spec, read_yaml, yaml_line

CATEGORY_FILE = "category.yaml"
#: Held-out test instances when category.yaml does not say: the last this many.
DEFAULT_TEST_COUNT = 4


@dataclass
class Category:
    """A validated category with lazily built instances."""

    spec: CategorySpec
    folder: Path
    generator: ShapeGenerator | None
    source: str = ""
    #: instances added by ``extends:`` packages: (package folder, mesh spec, package name), after the category's own
    added: list[tuple[Path, MeshInstanceSpec, str]] = field(default_factory=list)
    #: demonstrations added by ``extends:`` packages
    added_demos: list[Path] = field(default_factory=list)
    _instances: dict = field(default_factory=dict, repr=False)

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def n_instances(self) -> int:
        """The category's own instances (generated, then mesh files) and those ``extends:`` packages
        add: the instances of its splits and its shape model; not its :attr:`extra_indices`."""
        return (self.spec.generator.count if self.spec.generator else 0) + len(self.spec.meshes) + len(self.added)

    @property
    def extra_indices(self) -> list[int]:
        """The generator's ``extra`` instances, indexed after every other: for grasp datasets only
        (a training instance of a dataset, never held out, not in the shape model)."""
        extra = self.spec.generator.extra if self.spec.generator else 0
        return list(range(self.n_instances, self.n_instances + extra))

    @property
    def test_indices(self) -> list[int]:
        if self.spec.split.test:
            return sorted(self.spec.split.test)
        n = self.n_instances - len(self.added)  # added instances are never held out by default
        k = min(DEFAULT_TEST_COUNT, max(0, n - 1))
        return list(range(n - k, n))

    @property
    def train_indices(self) -> list[int]:
        test = set(self.test_indices)
        return [i for i in range(self.n_instances) if i not in test]

    def _generator_index(self, index: int) -> int | None:
        """The generator's instance number of ``index`` (an extra one's goes on from ``count``), or None."""
        n_gen = self.spec.generator.count if self.spec.generator else 0
        if index < n_gen:
            return index
        if index >= self.n_instances:
            return n_gen + index - self.n_instances
        return None

    def instance_name(self, index: int) -> str:
        n_gen = self.spec.generator.count if self.spec.generator else 0
        k = self._generator_index(index)
        if k is not None:
            return f"{self.name}_{k:03d}"
        if index < n_gen + len(self.spec.meshes):
            return self.spec.meshes[index - n_gen].name
        return self.added[index - n_gen - len(self.spec.meshes)][1].name

    @property
    def instance_names(self) -> list[str]:
        """The names of every instance, the :attr:`extra_indices` last."""
        return [self.instance_name(i) for i in range(self.n_instances)] + [self.instance_name(i) for i in self.extra_indices]

    def demo_paths(self) -> list[Path]:
        return [self.folder / d for d in self.spec.demos] + list(self.added_demos)

    def demo_path(self, name: str | None = None) -> Path:
        """The demonstration called ``name`` (its file name, e.g. ``wrap.demo.yaml``, or the part before
        the first dot, ``wrap``); None: the first, the category's own. Where two have the name (a
        package that extends the category may add its own ``use.demo.yaml``), the first in
        :meth:`demo_paths` order: the category's own before the added ones, as a record made from
        the first names it."""
        paths = self.demo_paths()
        if not paths:
            raise SpecError(f"category {self.name!r} has no demonstration (category.yaml demos: [])")
        if name is None:
            return paths[0]
        hits = [p for p in paths if name in (p.name, p.name.split(".")[0])]
        if not hits:
            names = [p.name for p in paths]
            close = difflib.get_close_matches(name, names + [n.split(".")[0] for n in names], n=1, cutoff=0.5)
            raise UnknownNameError(f"category {self.name!r} has no demonstration {name!r} (its demos: "
                                   f"{', '.join(names)})" + (f". Did you mean {close[0]!r}?" if close else ""))
        return hits[0]

    def demo_for(self, hand: str, name: str | None = None) -> str | None:
        """The demonstration ``hand``'s grasps are made from, as a config's ``demo``: ``name`` (see
        :meth:`demo_path`) when given, else the category's choice for the hand (category.yaml's
        ``synthesis.demos``); its file name, or None for the first (the category's own)."""
        if not name:
            name = (self.spec.synthesis.demos if self.spec.synthesis else {}).get(hand)
            if name is None:
                return None
            name = Path(name).name
        path = self.demo_path(name)
        return None if path == self.demo_path() else path.name

    def weights_path(self, kind: str) -> Path | None:
        rel = self.spec.weights.get(kind)
        return self.folder / rel if rel else None

    def index_of(self, instance: int | str) -> int:
        """An instance index from an index or a name (``mug_003`` or ``3``)."""
        if isinstance(instance, int) or (isinstance(instance, str) and instance.isdigit()):
            i = int(instance)
            n = self.n_instances + len(self.extra_indices)
            if not 0 <= i < n:
                raise SpecError(f"category {self.name!r}: instance {i} out of range (0..{n - 1})")
            return i
        names = self.instance_names
        if instance not in names:
            raise unknown_name(f"instance of {self.name!r}", instance, names[:6] + ["..."] if len(names) > 6 else names)
        return names.index(instance)

    def instance(self, instance: int | str = 0) -> ObjectMesh:
        """Build (or return the cached) instance ``instance`` (index or name)."""
        i = self.index_of(instance)
        if i not in self._instances:
            self._instances[i] = self._build(i)
        return self._instances[i]

    @property
    def template(self) -> ObjectMesh:
        return self.instance(0)

    def mesh_source(self, i: int) -> tuple[Path, MeshInstanceSpec, int]:
        """Where mesh instance ``i`` is given: the folder whose category.yaml lists it (the
        category's own, or an ``extends:`` package's), its spec and its index in that file's
        ``meshes``. A generated instance has none (ValueError)."""
        n_gen = self.spec.generator.count if self.spec.generator else 0
        if self._generator_index(i) is not None:
            raise ValueError(f"instance {i} of {self.name!r} is generated, not a mesh instance")
        if i < n_gen + len(self.spec.meshes):
            return self.folder, self.spec.meshes[i - n_gen], i - n_gen
        folder, m, _ = self.added[i - n_gen - len(self.spec.meshes)]
        return folder, m, [a[1] for a in self.added if a[0] == folder].index(m)

    def _build(self, i: int) -> ObjectMesh:
        g = self.spec.generator
        k = self._generator_index(i)
        if g is not None and self.generator is not None and k is not None:
            obj = self.generator.generate(k, g.seed, g.overrides)
            return ObjectMesh(self.instance_name(i), obj.mesh, self.name, i,
                              {k: np.asarray(v, dtype=float) for k, v in obj.keypoints.items()},
                              obj.regions, obj.params)
        folder, m, k = self.mesh_source(i)
        where = f"{folder / CATEGORY_FILE} meshes[{k}].file"
        mesh, warnings = load_mesh_file(folder / m.file, m.scale, where)
        regions = {name: Region(name, tuple(Volume(v.kind, tuple(v.a), tuple(v.b), v.radius,
                                                   (v.rpy[0], v.rpy[1], v.rpy[2])) for v in vols))
                   for name, vols in m.regions.items()}
        return ObjectMesh(m.name, mesh, self.name, i, {k: np.asarray(v, dtype=float) for k, v in m.keypoints.items()},
                          regions, {}, warnings)


@dataclass
class CategoryExtension:
    """A validated ``extends:`` package: mesh instances (and demonstrations) for another category."""

    spec: CategoryExtensionSpec
    folder: Path
    source: str = ""

    @property
    def name(self) -> str:
        return f"{self.spec.name} (extends {self.spec.extends})"


def extend_category(base: Category, ext: CategoryExtension) -> list[str]:
    """Add ``ext``'s instances and demonstrations to ``base`` (in place); returns the problems (then
    nothing is added): a name the category already has, a keypoint or region it does not know."""
    path = ext.folder / CATEGORY_FILE
    _, text = read_yaml(path)
    problems = []
    taken = set(base.instance_names)
    for k, m in enumerate(ext.spec.meshes):
        line = yaml_line(text, ("meshes", k, "name"))
        if m.name in taken:
            problems.append(f"{path}: line {line} meshes[{k}].name: {m.name!r} is already an instance of "
                            f"{base.name!r}; choose another name")
        taken.add(m.name)
        for field_name, have in (("keypoints", base.spec.keypoints), ("regions", base.spec.regions)):
            for key in getattr(m, field_name):
                if key not in have:
                    problems.append(f"{path}: line {yaml_line(text, ('meshes', k, field_name, key))} "
                                    f"meshes[{k}].{field_name}.{key}: {base.name!r} has no such "
                                    f"{field_name[:-1]} (it has {', '.join(have)})")
    if not problems:
        base.added += [(ext.folder, m, ext.name) for m in ext.spec.meshes]
        base.added_demos += [ext.folder / d for d in ext.spec.demos]
        base._instances.clear()
    return problems


def extended(base: Category, ext: CategoryExtension) -> tuple[Category, list[str]]:
    """A copy of ``base`` with ``ext`` added last (the registry's category is left as it is; were
    ``ext`` installed already, its entries there are replaced)."""
    here = ext.folder.resolve()
    added = [a for a in base.added if a[0].resolve() != here]
    demos = [d for d in base.added_demos if d.parent.resolve() != here and here not in d.resolve().parents]
    copy = Category(base.spec, base.folder, base.generator, base.source, added, demos)
    return copy, extend_category(copy, ext)


def _check_extension_folder(folder: Path, source: str):
    path = folder / CATEGORY_FILE
    try:
        spec = load_spec(path, CategoryExtensionSpec)
    except SpecError as e:
        return None, [str(e)]
    _, text = read_yaml(path)
    problems = []
    for k, m in enumerate(spec.meshes):
        if not (folder / m.file).is_file():
            problems.append(f"{path}: line {yaml_line(text, ('meshes', k, 'file'))} meshes[{k}].file: "
                            f"{m.file!r} not found in {folder}")
    for k, d in enumerate(spec.demos):
        if not (folder / d).is_file():
            problems.append(f"{path}: line {yaml_line(text, ('demos', k))} demos[{k}]: {d!r} not found in {folder}")
    return (None if problems else CategoryExtension(spec, folder, source)), problems


def check_category_folder(folder: Path | str, generators: dict[str, type], source: str = ""):
    """Validate a category folder. Returns (Category, or CategoryExtension for an ``extends:``
    package, or None; problems)."""
    folder = Path(folder)
    path = folder / CATEGORY_FILE
    if not folder.is_dir():
        return None, [f"{folder}: not a folder (a category is a folder holding {CATEGORY_FILE})"]
    if not path.is_file():
        return None, [f"{folder}: no {CATEGORY_FILE} in this folder"]
    try:
        raw, _ = read_yaml(path)
    except SpecError as e:
        return None, [str(e)]
    if isinstance(raw, dict) and "extends" in raw:
        return _check_extension_folder(folder, source)
    try:
        spec = load_spec(path, CategorySpec)
    except SpecError as e:
        return None, [str(e)]
    _, text = read_yaml(path)
    problems: list[str] = []

    def at(*loc) -> str:
        line = yaml_line(text, loc)
        return f"{path}: line {line}" if line else f"{path}:"

    gen = None
    if spec.generator is not None:
        cls = generators.get(spec.generator.name)
        if cls is None:
            close = difflib.get_close_matches(spec.generator.name, list(generators), n=1)
            problems.append(f"{at('generator', 'name')} generator.name: no shape generator "
                            f"{spec.generator.name!r} is registered (have {', '.join(sorted(generators))})"
                            + (f"; did you mean {close[0]!r}?" if close else ""))
        else:
            gen = cls()
            for field_name, have, what in (("keypoints", gen.keypoint_names, "keypoint"),
                                           ("regions", gen.region_names, "region")):
                for k, name in enumerate(getattr(spec, field_name)):
                    if name not in have:
                        problems.append(f"{at(field_name, k)} {field_name}[{k}]: generator {gen.name!r} has no "
                                        f"{what} {name!r} (it has {', '.join(have)})")
            for override in spec.generator.overrides:
                if override not in gen.params:
                    problems.append(f"{at('generator', 'overrides', override)} generator.overrides.{override}: "
                                    f"generator {gen.name!r} has no parameter {override!r}")
    for k, m in enumerate(spec.meshes):
        if not (folder / m.file).is_file():
            problems.append(f"{at('meshes', k, 'file')} meshes[{k}].file: {m.file!r} not found in {folder}")
    for k, d in enumerate(spec.demos):
        if not (folder / d).is_file():
            problems.append(f"{at('demos', k)} demos[{k}]: {d!r} not found in {folder}")
    for kind, rel in spec.weights.items():
        if rel and not (folder / rel).is_file():
            problems.append(f"{at('weights', kind)} weights.{kind}: {rel!r} not found in {folder}")
    if problems:
        return None, problems
    return Category(spec, folder, gen, source), []


def load_category_folder(folder: Path | str, generators: dict[str, type], source: str = ""
                         ) -> Category | CategoryExtension:
    cat, problems = check_category_folder(folder, generators, source)
    if problems:
        raise SpecError(f"{folder}: {len(problems)} problem(s):\n" + "\n".join(f"  {p}" for p in problems))
    return cat
