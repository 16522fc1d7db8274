"""Shared fixtures (a built-in-only registry, copies of hand folders to break) and the order of the
suite; shared constants and helpers are in ``support.py``."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

import dexfg_framework  # noqa: F401  (before torch: it sets OMP_WAIT_POLICY)

from support import EXAMPLE_HAND, HAND_DIR


def pytest_collection_modifyitems(items):
    """The install checks run first: a dependency that breaks a generator fails in seconds, by name."""
    items.sort(key=lambda item: item.path.name != "test_install.py")


@pytest.fixture
def registry():
    """A registry with only the built-in plugin (no installed entry points)."""
    from dexfg_framework.registry import get_registry

    return get_registry(load_entrypoints=False)


@pytest.fixture
def hand_copy(tmp_path):
    """Copy a hand folder into tmp_path so a test can break it; returns a function name -> folder."""
    count = iter(range(1000))

    def make(name: str = "example") -> Path:
        src = EXAMPLE_HAND if name == "example" else HAND_DIR / name
        dst = tmp_path / f"copy{next(count)}" / (src.name if name != "example" else "example_claw")
        shutil.copytree(src, dst)
        return dst
    return make
