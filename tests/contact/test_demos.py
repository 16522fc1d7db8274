"""Demonstration files: loading, validation messages, authoring, the contact CLI."""
from __future__ import annotations

import json
import os
import re

import pytest
import torch
import yaml

from support import ROOT, run_dexfg
from dexfg_framework.contact.demo import load_demo
from dexfg_framework.errors import DexfgError, SpecError
from dexfg_framework.registry import get_registry

BLOCKS = ROOT / "plugins" / "dexfg-example-category" / "src" / "dexfg_example_category" / "blocks"
# the human palm flat on the top of block_tall (7 cm high): palm frame z pointing down
PALM_ON_TOP = {"schema_version": 1, "category": "example_blocks", "instance": "block_tall", "hand": "human",
               "description": "palm on the top", "wrist": {"position": [0.0, -0.03, 0.07],
                                                           "quaternion_wxyz": [0.0, 1.0, 0.0, 0.0]},
               "joints": {"index_mcp_flex": 0.2}}


@pytest.fixture
def blocks_registry(monkeypatch):
    monkeypatch.setenv("DEXFG_CATEGORY_PATH", str(BLOCKS))
    return get_registry(load_entrypoints=False)


def _write(tmp_path, data, name="d.demo.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return path


def test_demo_loads_and_poses_the_hand_in_the_object_frame(tmp_path, blocks_registry):
    demo = load_demo(_write(tmp_path, PALM_ON_TOP), blocks_registry)
    assert demo.object.name == "block_tall" and demo.hand_model.name == "human"
    i = demo.hand.anchor_names.index("palm_center")
    torch.testing.assert_close(torch.as_tensor(demo.hand.anchors[i]), torch.tensor([0.0, -0.03, 0.07],
                                                                                    dtype=torch.float64))
    q = demo.hand_model.to_canonical(demo.q)
    assert abs(q["index_mcp_flex"] - 0.2) < 1e-9 and q["middle_mcp_flex"] == 0.0


@pytest.mark.parametrize("change, message", [
    ({"joints": {"index_mcp_flex": 3.0}}, "joints.index_mcp_flex: 3 rad is outside hand 'human''s limits [-0.35, 1.57]"),
    ({"joints": {"index_mcp_flx": 0.1}}, "joints.index_mcp_flx.[key]: Input should be"),
    ({"category": "example_block"}, "no category 'example_block'. .* Did you mean 'example_blocks'"),
    ({"hand": "humann"}, "no hand 'humann'.* Did you mean 'human'"),
    ({"instance": 7}, "instance: category 'example_blocks': instance 7 out of range"),
    ({"wrist": {"position": [0, 0, 0], "quaternion_wxyz": [0, 0, 0, 0]}}, "quaternion must not be zero"),
    ({"wrist": {"position": [0, float("nan"), 0], "quaternion_wxyz": [1, 0, 0, 0]}}, "must be finite numbers"),
])
def test_bad_demo_files_name_the_field_and_value(tmp_path, blocks_registry, change, message):
    data = {**PALM_ON_TOP, **change}
    pattern = message if ".*" in message else re.escape(message)
    with pytest.raises((SpecError, DexfgError), match=pattern):
        load_demo(_write(tmp_path, data), blocks_registry)


def test_authoring_lowers_the_loss_and_brings_targets_to_their_regions(blocks_registry):
    from dexfg_framework.contact.author import AuthorConfig, author_grasp
    from dexfg_framework.contact.demo import demo_joint_values
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.specs.demo import DemoSpec

    spec = DemoSpec.model_validate({**PALM_ON_TOP, "wrist": {"position": [0.0, -0.03, 0.085],
                                                             "quaternion_wxyz": [0.0, 1.0, 0.0, 0.0]}})
    model = HandModel(blocks_registry.hand("human"))
    obj = blocks_registry.category("example_blocks").instance("block_tall")
    from dexfg_framework.contact.author import pose_to_wrist

    res = author_grasp(model, obj, {"palm_center": "top"},
                       demo_joint_values(model, spec, "x"), pose_to_wrist([0.0, -0.03, 0.085], [0, 1, 0, 0]),
                       AuthorConfig(steps=60, starts=2))
    assert res.history[-1] < 0.5 * res.history[0]
    assert res.target_distance["palm_center"] < 0.003
    assert res.max_penetration < 0.003
    assert res.object_in_hand < 0.003


def test_contact_and_author_commands(tmp_path):
    env = dict(os.environ, DEXFG_CATEGORY_PATH=str(BLOCKS))
    demo = _write(tmp_path, {**PALM_ON_TOP, "targets": {"palm_center": "top"}})
    png = tmp_path / "c.png"
    r = run_dexfg(["contact", "--demo", str(demo), "--out", str(png), "--json", "--save", str(tmp_path / "m.npz")],
                  env=env)
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["segment_counts"]["palm"] == max(summary["segment_counts"].values())
    assert png.read_bytes()[:4] == b"\x89PNG" and (tmp_path / "m.npz").is_file()
    out = tmp_path / "authored.demo.yaml"
    r = run_dexfg(["demo", "author", str(demo), "--out", str(out), "--steps", "15", "--starts", "2"], env=env)
    assert r.returncode == 0, r.stderr
    authored = yaml.safe_load(out.read_text())
    assert authored["authoring"]["steps"] == 15 and "palm_center" in r.stdout
    no_demo = run_dexfg(["contact", "--category", "example_blocks"], env=env)
    assert no_demo.returncode == 2 and "has no demonstrations" in no_demo.stderr


BUILTIN_CATEGORIES = ["camera", "flashlight", "hammer", "key", "knife", "mug", "pen", "phone", "scissors",
                      "spray_bottle"]


@pytest.mark.parametrize("name", BUILTIN_CATEGORIES)
def test_builtin_demo_touches_its_regions_without_penetrating(name):
    """Every built-in category ships a demonstration whose targeted segments touch their regions."""
    from dexfg_framework import canonical
    from dexfg_framework.contact.extract import extract_contact

    reg = get_registry(load_entrypoints=False)
    cat = reg.category(name)
    paths = cat.demo_paths()
    assert paths, f"{name} has no demonstration"
    demo = load_demo(paths[0], reg, category=cat)
    assert demo.object.index == 0  # on the template instance
    maps = extract_contact(demo.object, demo.hand)
    assert 0.0 <= maps.object_contact.min() and maps.object_contact.max() <= 1.0
    masks = demo.object.region_masks(maps.object_points)
    for key, region in demo.spec.targets.items():
        seg = canonical.SEGMENT_INDEX[key if key in canonical.SEGMENT_INDEX else canonical.ANCHORS[key]]
        touching = maps.object_in_contact & (maps.object_segment == seg) & masks[region]
        assert touching.any(), f"{name}: {key} does not touch {region}"
    depth = -demo.object.signed_distance_exact(demo.hand.points).min()
    assert depth < 0.0015, f"{name}: the hand is {depth * 1000:.1f} mm inside the object"
    in_hand = -demo.hand.signed_distance(maps.object_points).min()
    assert in_hand < 0.0025, f"{name}: the object is {in_hand * 1000:.1f} mm inside the hand"
