"""The install: the lock agrees with pyproject's ranges and with what is installed, and every
built-in category's generator runs (a dependency that breaks one fails here, by name, first)."""
from __future__ import annotations

import os
import re
from importlib import metadata

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from support import ROOT
from dexfg_framework.registry import get_registry

LOCK = ROOT / "requirements" / "lock.txt"


def _lock() -> dict[str, str]:
    pins = {}
    for n, line in enumerate(LOCK.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        m = re.fullmatch(r"([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;]+)", line)
        assert m, f"{LOCK}: line {n}: {line!r} is not NAME==VERSION"
        pins[canonicalize_name(m[1])] = m[2]
    return pins


def _requirements() -> list[Requirement]:
    tomllib = pytest.importorskip("tomllib")  # Python 3.11+
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(project["dependencies"]) + [r for extra in project["optional-dependencies"].values() for r in extra]
    return [Requirement(r) for r in reqs]


def test_every_dependency_has_an_upper_bound_and_the_lock_is_inside_the_ranges():
    pins = _lock()
    for req in _requirements():
        assert any(s.operator in ("<", "<=", "==", "~=") for s in req.specifier), f"{req}: no upper bound"
        name = canonicalize_name(req.name)
        if name == "torch":
            continue  # pinned by scripts/setup_env.sh, not by the lock
        assert name in pins, f"{req.name} is a dependency but not in {LOCK.name}"
        assert req.specifier.contains(pins[name], prereleases=True), \
            f"{LOCK.name} pins {req.name}=={pins[name]}, outside pyproject's {req.specifier}"
    assert "torch" not in pins, "torch is pinned by setup_env.sh (DEXFG_TORCH), not by the lock"


@pytest.mark.skipif(os.environ.get("DEXFG_INSTALL") != "locked",
                    reason="only in a locked install (scripts/test.sh sets DEXFG_INSTALL=locked)")
def test_the_locked_install_has_exactly_the_locked_versions():
    wrong = {}
    for name, version in _lock().items():
        try:
            have = metadata.version(name)
        except metadata.PackageNotFoundError:
            have = "missing"
        if have != version:
            wrong[name] = f"{have} (lock: {version})"
    assert not wrong, wrong


BUILTIN_CATEGORIES = sorted(get_registry(load_entrypoints=False).categories())


@pytest.mark.parametrize("name", BUILTIN_CATEGORIES)
def test_every_builtin_category_builds_its_template_and_a_test_instance(name):
    cat = get_registry(load_entrypoints=False).category(name)
    for i in (0, cat.test_indices[0]):
        obj = cat.instance(i)
        assert obj.mesh.is_watertight and obj.mesh.volume > 0, obj.name
        assert set(cat.spec.keypoints) <= set(obj.keypoints), obj.name


@pytest.mark.parametrize("plugin, data", [("dexfg-example-hand", "dexfg_example_hand/description"),
                                          ("dexfg-example-category", "dexfg_example_category/blocks")])
def test_a_built_wheel_of_each_example_plugin_holds_every_data_file_subfolders_included(tmp_path, plugin, data):
    """The package-data rule users copy: a mesh in a subfolder (``meshes/``) must reach the wheel
    (``description/*`` alone leaves subfolders out; ``pip install -e`` hides that)."""
    import shutil
    import subprocess
    import sys
    import zipfile

    src = tmp_path / plugin
    shutil.copytree(ROOT / "plugins" / plugin, src, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    extra = src / "src" / data / "meshes" / "deep" / "part.stl"  # a subfolder of a subfolder too
    extra.parent.mkdir(parents=True, exist_ok=True)
    extra.write_bytes(b"solid part\nendsolid part\n")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation",
                    "--disable-pip-version-check", "-w", str(tmp_path / "dist"), str(src)],
                   check=True, capture_output=True, cwd=tmp_path)
    (wheel,) = (tmp_path / "dist").glob("*.whl")
    shipped = set(zipfile.ZipFile(wheel).namelist())
    expected = {str(p.relative_to(src / "src")) for p in (src / "src" / data).rglob("*") if p.is_file()}
    assert expected and expected <= shipped, sorted(expected - shipped)
