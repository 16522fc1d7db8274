"""MuJoCo scenes of the built-in hands and categories compile and step with no MuJoCo warning
(mujoco_menagerie's bar): every hand on the mug, and the Allegro hand on every category."""
from __future__ import annotations

from dataclasses import replace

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


def test_a_scene_is_compiled_once_per_inputs_and_handed_out_as_a_copy():
    """build_scene keeps the scenes it compiled (a protocol asks for one per grasp of an object):
    the same inputs give the same model, as a copy (changing one leaves the next as compiled),
    and any changed input (here the object's mass or a moved mesh) compiles anew."""
    import dexfg_framework.sim.scene as scene

    model = REGISTRY.hand_model("allegro")
    obj = REGISTRY.category("mug").template.scaled(model.spec.object_scale)
    scene._SCENES.clear()
    m1, idx1 = build_scene(model, obj, object_free=True, gravity=True, object_mass=0.3)
    fresh = m1.body_mass.copy()
    m1.body_mass[:] = 0.0
    m2, idx2 = build_scene(model, obj, object_free=True, gravity=True, object_mass=0.3)
    assert len(scene._SCENES) == 1 and m2 is not m1 and idx2 is idx1
    assert np.array_equal(m2.body_mass, fresh)
    heavy, _ = build_scene(model, obj, object_free=True, gravity=True, object_mass=0.6)
    assert len(scene._SCENES) == 2
    assert heavy.body_mass[idx1.object_body] == pytest.approx(2 * fresh[idx1.object_body], rel=1e-5)
    moved = obj.mesh.copy()
    moved.apply_translation([0.01, 0.0, 0.0])
    shifted, _ = build_scene(model, replace(obj, mesh=moved), object_free=True, gravity=True, object_mass=0.3)
    assert len(scene._SCENES) == 3 and not np.array_equal(shifted.geom_pos, m2.geom_pos)
