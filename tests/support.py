"""What the tests share besides fixtures: repository paths, the built-in hands, cached hand models.

Test modules import it as ``support`` (``tests/`` is on pytest's ``pythonpath``)."""
from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HAND_DIR = ROOT / "hand_descriptions"
EXAMPLE_PLUGIN = ROOT / "plugins" / "dexfg-example-hand"
EXAMPLE_HAND = EXAMPLE_PLUGIN / "src" / "dexfg_example_hand" / "description"
REFERENCE = ROOT.parent / "shared" / "reference"
BUILTIN_HANDS = ["allegro", "barrett", "hit_dlr_ii", "human", "parallel_gripper", "schunk_svh", "shadow"]
#: (DoF, DoA) per built-in hand, as in the DexFG paper (Schunk SVH: the real hand's 20 joints)
EXPECTED_DOF_DOA = {
    "shadow": (22, 22), "hit_dlr_ii": (20, 15), "schunk_svh": (20, 9), "allegro": (16, 16),
    "barrett": (8, 7), "parallel_gripper": (2, 1), "human": (22, 22),
}

_models: dict = {}


def hand_model(name_or_folder):
    """A cached HandModel for a built-in hand name or a folder path."""
    from dexfg_framework.hands.model import HandModel

    key = str(name_or_folder)
    if key not in _models:
        folder = name_or_folder if isinstance(name_or_folder, Path) else HAND_DIR / name_or_folder
        _models[key] = HandModel.from_folder(folder)
    return _models[key]


def requires_reference():
    return pytest.mark.skipif(not REFERENCE.is_dir(),
                              reason=f"reference data not found at {REFERENCE} (only in the project's workspace)")
