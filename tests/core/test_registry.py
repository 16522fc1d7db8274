"""Plugin discovery through the ``dexfg`` entry points, and how broken plugins are reported."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from support import BUILTIN_HANDS, EXAMPLE_PLUGIN, HAND_DIR, ROOT
from dexfg_framework.errors import DexfgError, DuplicateNameError, UnknownNameError
from dexfg_framework.registry import get_registry

DEXFG = [sys.executable, "-m", "dexfg_framework.cli.main"]


def _fake_distribution(site: Path, dist: str, ep_name: str, module: str, source: str) -> None:
    """Write an installed distribution (dist-info with an entry point) and its module into ``site``."""
    info = site / f"{dist}-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[dexfg]\n{ep_name} = {module}\n")
    (site / f"{module}.py").write_text(textwrap.dedent(source))


def test_builtin_hands_come_through_the_entry_point():
    reg = get_registry()
    assert "builtin" in reg.plugin_names
    hands = reg.hands()
    assert set(BUILTIN_HANDS) <= set(hands)
    assert all(hands[n].source == "builtin" for n in BUILTIN_HANDS)


def test_unknown_hand_suggests_the_close_match(registry):
    with pytest.raises(UnknownNameError, match="Did you mean 'shadow'"):
        registry.hand("shadw")


def test_broken_plugins_are_reported_by_name_and_the_rest_still_load(tmp_path, monkeypatch):
    site = tmp_path / "site"
    _fake_distribution(site, "dexfg_broken_import", "broken_import", "broken_import_mod",
                       "raise ImportError('this plugin needs a library that is not installed')\n")
    _fake_distribution(site, "dexfg_raising_hook", "raising_hook", "raising_hook_mod", """
        from dexfg_framework import hookimpl
        @hookimpl
        def dexfg_register_hands():
            raise RuntimeError("hook exploded")
        """)
    bad_hand = tmp_path / "bad_hand"
    shutil.copytree(HAND_DIR / "shadow", bad_hand)
    (bad_hand / "hand.yaml").write_text((bad_hand / "hand.yaml").read_text().replace("name: shadow", "name: Bad Name"))
    _fake_distribution(site, "dexfg_unknown_hook", "unknown_hook", "unknown_hook_mod", """
        from dexfg_framework import hookimpl
        @hookimpl
        def dexfg_register_handz():
            return []
        """)
    _fake_distribution(site, "dexfg_invalid_spec", "invalid_spec", "invalid_spec_mod", f"""
        from dexfg_framework import hookimpl
        @hookimpl
        def dexfg_register_hands():
            return [{str(bad_hand)!r}]
        """)
    monkeypatch.syspath_prepend(str(site))
    reg = get_registry()
    hands = reg.hands()
    assert set(BUILTIN_HANDS) <= set(hands)
    text = "\n".join(reg.problems)
    assert "plugin 'broken_import' (distribution dexfg_broken_import): failed to import" in text
    assert "needs a library that is not installed" in text
    assert "plugin 'raising_hook': dexfg_register_hands raised RuntimeError: hook exploded" in text
    assert "plugin 'invalid_spec': invalid hand:" in text and "name: String should match pattern" in text
    assert "plugin 'unknown_hook':" in text and "dexfg_register_handz" in text
    with pytest.raises(DexfgError, match="(?s)no hand .bad.*Plugins with problems:"):
        reg.hand("bad")


def test_disabled_plugins_are_not_loaded(tmp_path, monkeypatch):
    site = tmp_path / "site"
    _fake_distribution(site, "dexfg_broken_import", "broken_import", "broken_import_mod", "raise ImportError\n")
    monkeypatch.syspath_prepend(str(site))
    monkeypatch.setenv("DEXFG_DISABLE_PLUGINS", "broken_import")
    assert get_registry().problems == []


def test_duplicate_hand_names_name_both_plugins(tmp_path, monkeypatch):
    site = tmp_path / "site"
    _fake_distribution(site, "dexfg_shadow_fork", "shadow_fork", "shadow_fork_mod", f"""
        from dexfg_framework import hookimpl
        @hookimpl
        def dexfg_register_hands():
            return [{str(HAND_DIR / 'shadow')!r}]
        """)
    monkeypatch.syspath_prepend(str(site))
    with pytest.raises(DuplicateNameError, match="hand 'shadow' is provided by both plugin '(builtin|shadow_fork)'"
                                                 ".*and plugin '(shadow_fork|builtin)'"):
        get_registry().hands()


def test_hand_path_adds_data_only_hands(tmp_path, monkeypatch, hand_copy):
    folder = hand_copy("example")
    monkeypatch.setenv("DEXFG_HAND_PATH", str(folder.parent))
    hands = get_registry(load_entrypoints=False).hands()
    assert hands["example_claw"].source == "DEXFG_HAND_PATH"


@pytest.fixture(scope="module")
def installed_example(tmp_path_factory):
    """The example plugin distribution, pip-installed into its own target folder."""
    target = tmp_path_factory.mktemp("example_site")
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation",
                    "--disable-pip-version-check", "--target", str(target), str(EXAMPLE_PLUGIN)],
                   check=True, capture_output=True, cwd=tmp_path_factory.mktemp("build"))
    return target


def test_pip_installed_example_plugin_is_discovered(installed_example):
    env = dict(os.environ, PYTHONPATH=f"{installed_example}{os.pathsep}{ROOT}")
    out = subprocess.run(DEXFG + ["hands", "list", "--json"], env=env, capture_output=True, text=True, check=True)
    rows = {r["name"]: r for r in json.loads(out.stdout)}
    assert rows["example_claw"]["source"] == "example_hand"
    assert (rows["example_claw"]["dof"], rows["example_claw"]["doa"]) == (4, 2)
    assert set(BUILTIN_HANDS) <= set(rows)
    # the plugin's data came from the installed copy, not the source tree
    show = subprocess.run(DEXFG + ["hands", "show", "example_claw", "--json"], env=env, capture_output=True,
                          text=True, check=True)
    assert str(installed_example) in json.loads(show.stdout)["folder"]
