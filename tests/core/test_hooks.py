"""Every extension point in ``registry/hookspecs.py`` is documented in the README and exercised
here by one test plugin that implements all of them (a hand folder, a procedural category with its
own generator, a planner); a hook added without both fails these tests."""
from __future__ import annotations

import inspect
import shutil

import trimesh

from support import EXAMPLE_HAND, ROOT
from dexfg_framework import hookimpl
from dexfg_framework.objects.generator import GeneratedObject, Param, ShapeGenerator, box_region
from dexfg_framework.planners.base import PlannedGrasp, Planner
from dexfg_framework.registry import get_registry, hookspecs

#: hook -> how the registry shows what a plugin gave through it
SURFACED_BY = {
    "dexfg_register_hands": lambda reg: set(reg.hands()),
    "dexfg_register_object_categories": lambda reg: set(reg.categories()),
    "dexfg_register_shape_generators": lambda reg: set(reg.generators()),
    "dexfg_register_planners": lambda reg: set(reg.planners()),
}


def hook_names() -> list[str]:
    return sorted(name for name, f in inspect.getmembers(hookspecs, inspect.isfunction)
                  if hasattr(f, "dexfg_spec"))


def test_every_hook_is_documented_in_the_readme():
    readme = (ROOT / "README.md").read_text()
    missing = [h for h in hook_names() if f"`{h}`" not in readme]
    assert not missing, f"README.md does not document hooks {missing}"


class CubeGenerator(ShapeGenerator):
    name = "test_cube"
    params = {"size": Param(0.04, 0.08)}
    keypoint_names = ("top", "base", "corner_ppp", "corner_mmp", "corner_pmm")
    region_names = ("top",)

    def build(self, p):
        s = p["size"]
        mesh = trimesh.creation.box((s, s, s))
        mesh.apply_translation((0, 0, s / 2))
        h = s / 2
        kp = {"top": [0.0, 0.0, s], "base": [0.0, 0.0, 0.0], "corner_ppp": [h, h, s], "corner_mmp": [-h, -h, s],
              "corner_pmm": [h, -h, 0.0]}
        return GeneratedObject(mesh, kp, {"top": box_region((0, 0, s), (h, h, 0.005))})


class StayPlanner(Planner):
    name = "test_stay"
    summary = "returns the init (a test plugin)"

    def plan(self, problem, n_grasps, seed):
        return [PlannedGrasp(problem.q_init, problem.wrist_init, 0.0) for _ in range(n_grasps)]


def test_one_plugin_through_every_hook_reaches_the_registry(tmp_path):
    hand = tmp_path / "claw"
    shutil.copytree(EXAMPLE_HAND, hand)
    cat = tmp_path / "cubes"
    cat.mkdir()
    (cat / "category.yaml").write_text(
        "schema_version: 1\nname: test_cubes\ndescription: cubes from a plugin's generator\n"
        "source: tests/core/test_hooks.py\ncanonical_frame: {origin: centre of the base, up: [0, 0, 1], "
        "functional: [1, 0, 0]}\ngenerator: {name: test_cube, seed: 0, count: 4}\nsplit: {test: [3]}\n"
        "keypoints: [top, base, corner_ppp, corner_mmp, corner_pmm]\nregions: [top]\n")

    class AllHooks:
        @hookimpl
        def dexfg_register_hands(self):
            return [hand]

        @hookimpl
        def dexfg_register_object_categories(self):
            return [cat]

        @hookimpl
        def dexfg_register_shape_generators(self):
            return [CubeGenerator]

        @hookimpl
        def dexfg_register_planners(self):
            return [StayPlanner]

    implemented = sorted(n for n in vars(AllHooks) if n.startswith("dexfg_"))
    assert implemented == hook_names(), "the test plugin must implement every hook"
    assert sorted(SURFACED_BY) == hook_names(), "every hook needs a way to see it in the registry"
    before = get_registry(load_entrypoints=False)
    reg = get_registry(load_entrypoints=False)
    reg.register(AllHooks(), "all_hooks")
    given = {"dexfg_register_hands": "example_claw", "dexfg_register_object_categories": "test_cubes",
             "dexfg_register_shape_generators": "test_cube", "dexfg_register_planners": "test_stay"}
    for hook in hook_names():
        assert given[hook] in SURFACED_BY[hook](reg) - SURFACED_BY[hook](before), hook
    assert not reg.problems, reg.problems
    cubes = reg.category("test_cubes")
    sizes = {round(float(cubes.instance(i).mesh.extents[0]), 4) for i in range(4)}
    assert len(sizes) == 4 and cubes.source == "all_hooks"
