"""MuJoCo scenes of the built-in hands and categories compile and step with no MuJoCo warning
(mujoco_menagerie's bar): every hand on the mug, and the Allegro hand on every category."""
from __future__ import annotations

import mujoco
import numpy as np
import pytest

from support import BUILTIN_HANDS
from dexfg_framework.registry import get_registry
from dexfg_framework.sim.refine import reset_hand
from dexfg_framework.sim.scene import build_scene

REGISTRY = get_registry(load_entrypoints=False)
CATEGORIES = sorted(REGISTRY.categories())


def _step_and_collect(hand: str, category: str, steps: int = 150, bad_control: bool = False) -> list[str]:
    """Warnings MuJoCo raised while compiling and stepping the scene of ``hand`` held 10 cm above
    the template of ``category``, which falls onto the table under gravity."""
    reg = REGISTRY
    model = reg.hand_model(hand)
    obj = reg.category(category).template.scaled(model.spec.object_scale)
    messages: list[str] = []
    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(messages.append)
    try:
        m, idx = build_scene(model, obj, object_free=True, gravity=True, table_z=float(obj.mesh.bounds[0, 2]))
        d = mujoco.MjData(m)
        W = np.eye(4)
        W[2, 3] = float(obj.mesh.bounds[1, 2]) + 0.10
        q_open = model.clamp(model.named_pose("open").double())[0].numpy()
        reset_hand(m, d, idx, model, q_open, W, q_open)
        if bad_control:
            d.ctrl[0] = np.nan
        for _ in range(steps):
            mujoco.mj_step(m, d)
    finally:
        mujoco.set_mju_user_warning(previous)
    counted = [f"{mujoco.mjtWarning(i).name}: {d.warning[i].number} times"
               for i in range(mujoco.mjtWarning.mjNWARNING.value) if d.warning[i].number]
    return messages + counted


@pytest.mark.parametrize("hand", BUILTIN_HANDS)
def test_every_hand_steps_without_mujoco_warnings(hand):
    assert _step_and_collect(hand, "mug") == []


@pytest.mark.parametrize("category", CATEGORIES)
def test_every_category_steps_without_mujoco_warnings(category):
    assert _step_and_collect("allegro", category) == []


def test_the_check_sees_a_mujoco_warning():
    assert any("BADCTRL" in w for w in _step_and_collect("allegro", "mug", steps=5, bad_control=True))
