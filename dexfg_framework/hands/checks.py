"""``dexfg hands check``: every problem of a hand folder, including those that need its geometry."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from dexfg_framework.errors import SpecError
from dexfg_framework.hands.description import check_hand_folder
from dexfg_framework.hands.geometry import link_signed_distance_np
from dexfg_framework.hands.model import HandModel
from dexfg_framework.specs.load import read_yaml, yaml_line

#: How far an anchor may lie from its link's collision surface, metres.
ANCHOR_SURFACE_TOLERANCE = 0.003


def check_hand(folder: Path | str) -> list[str]:
    """All problems of a hand folder (empty when it is valid)."""
    desc, problems = check_hand_folder(folder)
    if desc is None:
        return problems
    try:
        model = HandModel(desc)
    except SpecError as e:
        return [str(e)]
    except Exception as e:  # a reader we rely on failed on this file: report it, do not crash
        return [f"{desc.folder}: could not build the hand model: {type(e).__name__}: {e}"]
    anchors_path = desc.folder / desc.spec.anchors
    _, text = read_yaml(anchors_path)
    for i, a in enumerate(desc.anchors.anchors):
        d = float(link_signed_distance_np(model.shapes, a.link, np.array([a.xyz]))[0])
        if abs(d) > ANCHOR_SURFACE_TOLERANCE:
            side = "outside" if d > 0 else "inside"
            problems.append(f"{anchors_path}: line {yaml_line(text, ('anchors', i, 'xyz'))} anchors[{i}].xyz: anchor "
                            f"{a.name!r} is {abs(d) * 1000:.1f} mm {side} the surface of link {a.link!r} "
                            f"(allowed {ANCHOR_SURFACE_TOLERANCE * 1000:.0f} mm) (got {list(a.xyz)})")
    return problems
