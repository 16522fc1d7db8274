"""``dexfg categories check``: every problem of a category folder, building every instance,
loading its demonstrations (against the registry's hands) and checking its training settings."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from dexfg_framework.contact.demo import load_demo
from dexfg_framework.errors import DexfgError
from dexfg_framework.objects.category import check_category_folder
from dexfg_framework.registry.manager import Registry
from dexfg_framework.shape.train import train_config_for

#: Keypoints must lie this close to the surface, metres.
KEYPOINT_TOLERANCE = 0.001


def check_category(folder: Path | str, reg: Registry) -> list[str]:
    """All problems of a category folder (empty when valid): the spec, each instance, each demo."""
    cat, problems = check_category_folder(folder, reg.generators())
    if cat is None:
        return problems
    for i in range(cat.n_instances):
        try:
            obj = cat.instance(i)
        except (DexfgError, ValueError) as e:
            problems.append(f"{folder}: instance {i}: {e}")
            continue
        if not obj.mesh.is_watertight:
            problems.append(f"{folder}: instance {obj.name}: mesh is not watertight")
        missing = [k for k in cat.spec.keypoints if k not in obj.keypoints]
        if missing:
            problems.append(f"{folder}: instance {obj.name}: keypoints {missing} missing")
            continue
        kp = np.array([obj.keypoints[k] for k in cat.spec.keypoints])
        d = obj.signed_distance_exact(kp)
        for k, dd in zip(cat.spec.keypoints, d):
            if abs(dd) > KEYPOINT_TOLERANCE:
                problems.append(f"{folder}: instance {obj.name}: keypoint {k!r} is {abs(dd) * 1000:.1f} mm off "
                                f"the surface")
    for d in cat.demo_paths():
        try:
            load_demo(d, reg, category=cat)  # the folder need not be installed
        except DexfgError as e:
            problems.append(str(e))
    if cat.spec.shape_training:
        try:
            train_config_for(cat)
        except DexfgError as e:
            problems.append(str(e))
    return problems
