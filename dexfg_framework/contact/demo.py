"""Demonstrations: load a ``*.demo.yaml`` into an object and a posed demonstrator hand; save one."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch
import yaml

from dexfg_framework.atomic import atomic_write
from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.errors import DexfgError, SpecError
from dexfg_framework.geometry.transforms import as_transform
from dexfg_framework.objects.mesh import ObjectMesh, load_mesh_file
from dexfg_framework.specs.demo import DemoSpec
from dexfg_framework.specs.load import load_spec, read_yaml, yaml_line

if TYPE_CHECKING:  # types only: the registry is wired in above this layer
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.objects.category import Category
    from dexfg_framework.registry.manager import Registry


@dataclass
class Demo:
    """A loaded demonstration: the object instance and the demonstrator hand, posed, in the object frame."""

    spec: DemoSpec
    path: Path
    category: Category
    object: ObjectMesh
    hand: PosedHand
    hand_model: HandModel | None = None  # when the demo uses a registered hand
    q: torch.Tensor | None = None  # (1, Ja) of hand_model
    wrist: torch.Tensor | None = None  # (1, 4, 4) palm frame in the object frame

    def by_hand(self) -> tuple[HandModel, torch.Tensor, torch.Tensor]:
        """The demonstrating HandModel, its (1, Ja) joints and (1, 4, 4) palm pose; an error for a
        demonstration given as a hand mesh (it has no joints)."""
        if self.hand_model is None or self.q is None or self.wrist is None:
            raise DexfgError(f"{self.path}: this needs a demonstration by a registered hand (its joints), "
                             "not a hand mesh")
        return self.hand_model, self.q, self.wrist


def demo_joint_values(model: HandModel, spec: DemoSpec, path: Path, text: str | None = None) -> torch.Tensor:
    """The demonstrator hand's (1, Ja) joints from the demo's canonical angles; out-of-limit is an error."""
    problems = []
    for name, value in spec.joints.items():
        for joint, entry in model.spec.joint_map.items():
            if entry.canonical != name or joint not in model.actuated_joint_names:
                continue
            k = model.actuated_joint_names.index(joint)
            v = entry.scale * value + entry.offset
            lo, hi = model.lower[k], model.upper[k]
            if not lo - 1e-6 <= v <= hi + 1e-6:
                line = yaml_line(text, ("joints", name)) if text else None
                problems.append(f"{path}: {f'line {line} ' if line else ''}joints.{name}: {value:.4g} rad is outside "
                                f"hand {model.name!r}'s limits [{(lo - entry.offset) / entry.scale:.4g}, "
                                f"{(hi - entry.offset) / entry.scale:.4g}] (joint {joint!r})")
    if problems:
        raise SpecError("\n".join(problems))
    return model.from_canonical(dict(spec.joints), torch.float64)


def load_demo(path: Path | str, registry: Registry, category: Category | None = None) -> Demo:
    """Load and validate a demonstration file against the registry's categories and hands.

    ``category`` (a Category) overrides the registry lookup of the demo's category, e.g. to check
    a folder that is not installed.
    """
    path = Path(path)
    spec = load_spec(path, DemoSpec)
    _, text = read_yaml(path)
    reg = registry
    if category is None:
        category = reg.category(spec.category)
    elif category.name != spec.category:
        raise SpecError(f"{path}: line {yaml_line(text, ('category',))} category: {spec.category!r} does not "
                        f"match the category {category.name!r} it is in")
    if spec.mesh is not None:
        mesh, warnings = load_mesh_file(path.parent / spec.mesh, spec.mesh_scale, f"{path} mesh")
        obj = ObjectMesh(Path(spec.mesh).stem, mesh, category.name, -1, warnings=warnings)
    else:
        try:
            obj = category.instance(spec.instance)
        except (SpecError, DexfgError) as e:
            raise SpecError(f"{path}: line {yaml_line(text, ('instance',))} instance: {e}") from None
    if spec.hand_mesh is not None:
        return Demo(spec, path, category, obj, PosedHand.from_mesh_file(path.parent / spec.hand_mesh))
    model = reg.hand_model(spec.hand)
    q = demo_joint_values(model, spec, path, text)
    w = spec.wrist
    if w is None:
        raise SpecError(f"{path}: wrist: a demonstration by hand {spec.hand!r} needs its wrist pose")
    wrist = torch.as_tensor(np.r_[w.position, w.quaternion_wxyz], dtype=torch.float64)[None]

    T = as_transform(wrist, 1, torch.float64, torch.device("cpu"))
    return Demo(spec, path, category, obj, PosedHand.from_model(model, q, T), model, q, T)


def save_demo(spec: DemoSpec, path: Path | str) -> Path:
    """Write a demonstration YAML atomically."""
    path = Path(path)
    data = spec.model_dump(exclude_none=True)
    if spec.wrist is not None:
        data["wrist"] = {"position": [round(x, 6) for x in spec.wrist.position],
                         "quaternion_wxyz": [round(x, 6) for x in spec.wrist.quaternion_wxyz]}
    data["joints"] = {k: round(v, 5) for k, v in spec.joints.items()}
    return atomic_write(path, yaml.safe_dump(data, sort_keys=False, width=110))
