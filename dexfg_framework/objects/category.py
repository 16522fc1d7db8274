"""An object category folder, loaded and cross-checked, and its instances.

A folder holds ``category.yaml`` (:class:`~dexfg_framework.specs.category.CategorySpec`),
its demonstrations (``demos/*.yaml``), mesh files if any, and trained weights once made.
"""
from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from dexfg_framework.errors import SpecError, unknown_name
from dexfg_framework.objects.generator import Region, ShapeGenerator, Volume
from dexfg_framework.objects.mesh import ObjectMesh, load_mesh_file
from dexfg_framework.specs.category import CategorySpec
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
    _instances: dict = field(default_factory=dict, repr=False)

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def n_instances(self) -> int:
        return (self.spec.generator.count if self.spec.generator else 0) + len(self.spec.meshes)

    @property
    def test_indices(self) -> list[int]:
        if self.spec.split.test:
            return sorted(self.spec.split.test)
        n = self.n_instances
        k = min(DEFAULT_TEST_COUNT, max(0, n - 1))
        return list(range(n - k, n))

    @property
    def train_indices(self) -> list[int]:
        test = set(self.test_indices)
        return [i for i in range(self.n_instances) if i not in test]

    def instance_name(self, index: int) -> str:
        n_gen = self.spec.generator.count if self.spec.generator else 0
        if index < n_gen:
            return f"{self.name}_{index:03d}"
        return self.spec.meshes[index - n_gen].name

    @property
    def instance_names(self) -> list[str]:
        return [self.instance_name(i) for i in range(self.n_instances)]

    def demo_paths(self) -> list[Path]:
        return [self.folder / d for d in self.spec.demos]

    def weights_path(self, kind: str) -> Path | None:
        rel = self.spec.weights.get(kind)
        return self.folder / rel if rel else None

    def index_of(self, instance: int | str) -> int:
        """An instance index from an index or a name (``mug_003`` or ``3``)."""
        if isinstance(instance, int) or (isinstance(instance, str) and instance.isdigit()):
            i = int(instance)
            if not 0 <= i < self.n_instances:
                raise SpecError(f"category {self.name!r}: instance {i} out of range (0..{self.n_instances - 1})")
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

    def _build(self, i: int) -> ObjectMesh:
        g = self.spec.generator
        n_gen = g.count if g else 0
        if g is not None and self.generator is not None and i < n_gen:
            obj = self.generator.generate(i, g.seed, g.overrides)
            return ObjectMesh(self.instance_name(i), obj.mesh, self.name, i,
                              {k: np.asarray(v, dtype=float) for k, v in obj.keypoints.items()},
                              obj.regions, obj.params)
        m = self.spec.meshes[i - n_gen]
        where = f"{self.folder / CATEGORY_FILE} meshes[{i - n_gen}].file"
        mesh, warnings = load_mesh_file(self.folder / m.file, m.scale, where)
        regions = {name: Region(name, tuple(Volume(v.kind, tuple(v.a), tuple(v.b), v.radius,
                                                   (v.rpy[0], v.rpy[1], v.rpy[2])) for v in vols))
                   for name, vols in m.regions.items()}
        return ObjectMesh(m.name, mesh, self.name, i, {k: np.asarray(v, dtype=float) for k, v in m.keypoints.items()},
                          regions, {}, warnings)


def check_category_folder(folder: Path | str, generators: dict[str, type], source: str = ""):
    """Validate a category folder. Returns (Category or None, problems)."""
    folder = Path(folder)
    path = folder / CATEGORY_FILE
    if not folder.is_dir():
        return None, [f"{folder}: not a folder (a category is a folder holding {CATEGORY_FILE})"]
    if not path.is_file():
        return None, [f"{folder}: no {CATEGORY_FILE} in this folder"]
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


def load_category_folder(folder: Path | str, generators: dict[str, type], source: str = "") -> Category:
    cat, problems = check_category_folder(folder, generators, source)
    if problems:
        raise SpecError(f"{folder}: {len(problems)} problem(s):\n" + "\n".join(f"  {p}" for p in problems))
    return cat
