"""The built-in plugin: the hand folders under ``hand_descriptions/``, the category folders
under ``object_categories/`` and the procedural generators of ``dexfg_framework.objects.generators``.

It is registered through the ``dexfg`` entry point like any third-party plugin
(see ``pyproject.toml``).
"""
from __future__ import annotations

from pathlib import Path

from dexfg_framework.plugin import hookimpl

#: Where the built-in data lives: beside the package in a source checkout or editable install.
REPO_ROOT = Path(__file__).resolve().parents[2]
HAND_DESCRIPTIONS = REPO_ROOT / "hand_descriptions"
OBJECT_CATEGORIES = REPO_ROOT / "object_categories"


def hand_folders(root: Path) -> list[Path]:
    """``root`` itself if it is a hand folder, else the hand folders directly inside it."""
    if (root / "hand.yaml").is_file():
        return [root]
    if not root.is_dir():
        return []
    return sorted(p for p in root.iterdir() if (p / "hand.yaml").is_file())


@hookimpl
def dexfg_register_hands() -> list[Path]:
    return hand_folders(HAND_DESCRIPTIONS)


def category_folders(root: Path) -> list[Path]:
    """``root`` itself if it is a category folder, else the category folders directly inside it."""
    if (root / "category.yaml").is_file():
        return [root]
    if not root.is_dir():
        return []
    return sorted(p for p in root.iterdir() if (p / "category.yaml").is_file())


@hookimpl
def dexfg_register_object_categories() -> list[Path]:
    return category_folders(OBJECT_CATEGORIES)


@hookimpl
def dexfg_register_shape_generators() -> list[type]:
    from dexfg_framework.objects.generators import BUILTIN_GENERATORS  # lazy: plugin parts load on demand

    return list(BUILTIN_GENERATORS)


@hookimpl
def dexfg_register_planners() -> list[type]:
    from dexfg_framework.planners import BUILTIN_PLANNERS  # lazy: plugin parts load on demand

    return list(BUILTIN_PLANNERS)
