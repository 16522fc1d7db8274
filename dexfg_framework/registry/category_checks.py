"""``dexfg categories check``: every problem of a category folder, building every instance,
loading its demonstrations (against the registry's hands) and checking its training settings."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from dexfg_framework.contact.demo import load_demo
from dexfg_framework.errors import DexfgError
from dexfg_framework.objects.category import CATEGORY_FILE, CategoryExtension, check_category_folder, extended
from dexfg_framework.optim.losses import category_weights
from dexfg_framework.registry.manager import Registry
from dexfg_framework.shape.train import train_config_for
from dexfg_framework.shape.model import category_shape_model
from dexfg_framework.specs.category import volume_size_problem
from dexfg_framework.specs.load import dotted, read_yaml, yaml_line

#: Keypoints must lie this close to the surface, metres.
KEYPOINT_TOLERANCE = 0.001


def check_category(folder: Path | str, reg: Registry) -> list[str]:
    """All problems of a category folder (empty when valid): the spec, each instance, each demo."""
    cat, problems = check_category_folder(folder, reg.generators())
    if cat is None:
        return problems
    indices = [*range(cat.n_instances), *cat.extra_indices] if not isinstance(cat, CategoryExtension) else None
    demos = None
    if isinstance(cat, CategoryExtension):  # checked as part of the category it extends
        try:
            base = reg.category(cat.spec.extends)
        except DexfgError as e:
            path = Path(folder) / "category.yaml"
            return [f"{path}: line {yaml_line(read_yaml(path)[1], ('extends',))} extends: {e}"]
        n_added, n_demos = len(cat.spec.meshes), len(cat.spec.demos)
        cat, problems = extended(base, cat)
        if problems:
            return problems
        indices = list(range(cat.n_instances - n_added, cat.n_instances))
        demos = cat.demo_paths()[len(cat.demo_paths()) - n_demos:]
    assert indices is not None
    if not isinstance(cat, CategoryExtension):
        try:
            category_weights(cat)
        except DexfgError as e:
            problems.append(str(e))
    for i in indices:
        try:
            obj = cat.instance(i)
        except (DexfgError, ValueError) as e:
            problems.append(f"{folder}: instance {i}: {e}")
            continue
        if not obj.mesh.is_watertight:
            problems.append(f"{folder}: instance {obj.name}: mesh is not watertight")
        problems += _region_problems(cat, i, obj, folder)
        names = cat.spec.keypoints
        if not cat.n_instances - len(cat.added) <= i < cat.n_instances:  # the category's own: every keypoint
            missing = [k for k in names if k not in obj.keypoints]
            if missing:
                problems.append(f"{folder}: instance {obj.name}: keypoints {missing} missing")
                continue
        else:  # an added mesh: the keypoints it gives (without them it is left out of PCK only)
            names = [k for k in names if k in obj.keypoints]
        if not names:
            continue
        kp = np.array([obj.keypoints[k] for k in names])
        d = obj.signed_distance_exact(kp)
        for k, dd in zip(names, d):
            if not np.isfinite(dd) or abs(dd) > KEYPOINT_TOLERANCE:
                problems.append(f"{_mesh_field(cat, i, ('keypoints', k)) or folder}: instance {obj.name}: keypoint "
                                f"{k!r} {[round(float(x), 4) for x in obj.keypoints[k]]} is {abs(dd) * 1000:.1f} mm off the "
                                f"surface (within {KEYPOINT_TOLERANCE * 1000:g} mm expected)")
    for d in cat.demo_paths() if demos is None else demos:
        try:
            load_demo(d, reg, category=cat)  # the folder need not be installed
        except DexfgError as e:
            problems.append(str(e))
    if cat.weights_path("shape_model") is not None:
        try:
            category_shape_model(cat)
        except DexfgError as e:
            problems.append(str(e))
    if cat.spec.shape_training:
        try:
            train_config_for(cat)
        except DexfgError as e:
            problems.append(str(e))
    return problems


def _mesh_field(cat, i: int, loc: tuple) -> str:
    """``<category.yaml>: line N meshes[k].<loc>`` for instance ``i`` when it is a mesh instance
    given in a category.yaml (the category's own or an ``extends:`` package's); "" for a
    generated one."""
    if i < (cat.spec.generator.count if cat.spec.generator else 0):
        return ""
    folder, _, k = cat.mesh_source(i)
    path = folder / CATEGORY_FILE
    full = ("meshes", k, *loc)
    line = yaml_line(read_yaml(path)[1], full)
    return f"{path}: {f'line {line} ' if line else ''}{dotted(full)}"


def _region_problems(cat, i: int, obj, folder) -> list[str]:
    """Region volumes without a positive size (a generator's, or a mesh instance's)."""
    out = []
    for name, region in obj.regions.items():
        for j, v in enumerate(region.volumes):
            problem = volume_size_problem(v.kind, v.b, v.radius)
            if problem:
                out.append(f"{_mesh_field(cat, i, ('regions', name, j)) or folder}: instance {obj.name}: region "
                           f"{name!r} volume {j}: {problem}")
    return out
