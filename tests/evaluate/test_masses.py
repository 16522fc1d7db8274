"""Real object masses in the simulated protocols (issue 19.2): each category's category.yaml gives a
sourced mass; the SR and OD protocols use it (``dexfg eval --masses solid``: density x volume, as before)."""
from __future__ import annotations

import pytest
import torch
import trimesh

from support import run_dexfg
from dexfg_framework.evaluate.metrics import EvalConfig, GraspEvaluator
from dexfg_framework.evaluate.protocol import PHASES, SimProtocol, build, simulate_success
from dexfg_framework.objects.mesh import ObjectMesh
from dexfg_framework.registry import get_registry


@pytest.fixture(scope="module")
def gripper():
    return get_registry(load_entrypoints=False).hand_model("parallel_gripper")


def test_every_built_in_category_gives_a_sourced_mass():
    reg = get_registry(load_entrypoints=False)
    for name, cat in reg.categories().items():
        assert cat.spec.mass is not None and 0.005 <= cat.spec.mass.kg <= 2.0, name
        assert len(cat.spec.mass.source) > 10, name


def test_the_protocol_uses_the_given_mass_and_a_heavy_object_slips(gripper):
    m = trimesh.creation.box((0.03, 0.04, 0.08))
    m.apply_translation((0, 0, 0.04))
    box = ObjectMesh("box", m)
    sim, idx = build(gripper, box, SimProtocol(object_mass_kg=0.25), None)
    assert sim.body_subtreemass[idx.object_body] == pytest.approx(0.25, rel=1e-3)
    solid, idx = build(gripper, box, SimProtocol(), None)
    assert solid.body_subtreemass[idx.object_body] == pytest.approx(1000.0 * 0.03 * 0.04 * 0.08, rel=1e-2)
    W = torch.eye(4, dtype=torch.float64)[None].clone()
    W[0, :3, :3] = torch.tensor([[1.0, 0, 0], [0, -1.0, 0], [0, 0, -1.0]], dtype=torch.float64)
    W[0, 2, 3] = 0.115
    q, q_cmd = torch.tensor([[0.015]], dtype=torch.float64), torch.tensor([[0.005]], dtype=torch.float64)
    held_moments, lost_moments = [], []
    light = simulate_success(gripper, box, q, W, SimProtocol(object_mass_kg=0.1), q_command=q_cmd,
                             watch=lambda moment, m, d: held_moments.append((moment, float(d.time))))
    assert light["success"]
    heavy = simulate_success(gripper, box, q, W, SimProtocol(object_mass_kg=20.0), q_command=q_cmd,
                             watch=lambda moment, m, d: lost_moments.append((moment, float(d.time))))
    assert not heavy["success"] and heavy["failed_phase"] is not None
    # the watch sees every moment of the protocol, in order, and where a run loses the object
    assert [m for m, _ in held_moments] == ["start", "settled", *PHASES]
    assert PHASES[:3] == ("squeeze", "lift", "hold") and len(PHASES) == 9
    assert [t for _, t in held_moments] == sorted(t for _, t in held_moments)
    assert [m for m, _ in lost_moments][-2:] == [f"lost in {heavy['failed_phase']}", "after"]
    assert lost_moments[-1][1] == pytest.approx(lost_moments[-2][1] + 0.5, abs=0.01)


def test_the_evaluator_takes_the_category_mass_unless_solid_is_asked_for():
    ev = GraspEvaluator("allegro", "mug", registry=get_registry(load_entrypoints=False))
    obj = ev.syn.category.instance(16).scaled(1.25)
    assert ev.protocol_for(obj).object_mass_kg == 0.118
    solid = GraspEvaluator("allegro", "mug", EvalConfig(masses="solid"), registry=get_registry(load_entrypoints=False))
    assert solid.protocol_for(obj).object_mass_kg is None
    assert EvalConfig().hash() != EvalConfig(masses="solid").hash()  # cached results are kept apart


def test_a_bad_mass_is_refused_with_its_file_and_field(tmp_path):
    from support import ROOT
    import shutil

    folder = tmp_path / "mug"
    shutil.copytree(ROOT / "object_categories" / "mug", folder)
    path = folder / "category.yaml"
    text = path.read_text()
    path.write_text(text.replace("mass: {kg: 0.118,", "mass: {kg: -0.1,"))
    r = run_dexfg(["categories", "check", str(folder)])
    assert r.returncode != 0 and "mass.kg" in r.stderr and "category.yaml" in r.stderr and "Traceback" not in r.stderr
