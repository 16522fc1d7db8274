"""Every DexFG extension point. Plugins implement these with ``@dexfg_framework.hookimpl``.

Plugins are found through the ``dexfg`` entry-point group::

    [project.entry-points.dexfg]
    my_hand = "my_hand_plugin"

A hook returns *folders*, not loaded objects: the core loads and validates them,
so every hand fails in the same way, with messages naming the plugin and file.
"""
# Hook specifications are signatures only (pluggy never runs their bodies).
# mypy: disable-error-code="empty-body"
from __future__ import annotations

from typing import TYPE_CHECKING

from dexfg_framework.plugin import hookspec

if TYPE_CHECKING:
    from importlib.resources.abc import Traversable
    from pathlib import Path


@hookspec
def dexfg_register_hands() -> list[Path | Traversable]:
    """Return the hand description folders this plugin provides.

    Each folder holds a ``hand.yaml`` (see :class:`dexfg_framework.specs.hand.HandSpec`),
    the ``anchors.yaml`` it names and the URDF or xacro file it names. The hand's
    name is ``hand.yaml``'s ``name``; two plugins giving the same name is an error.
    """


@hookspec
def dexfg_register_object_categories() -> list[Path | Traversable]:
    """Return the object category folders this plugin provides.

    Each folder holds a ``category.yaml`` (see :class:`dexfg_framework.specs.category.CategorySpec`),
    its demonstration files and mesh files, if any. Two plugins giving the same category name is
    an error.
    """


@hookspec
def dexfg_register_shape_generators() -> list[type]:
    """Return procedural shape generator classes (subclasses of
    :class:`dexfg_framework.objects.generator.ShapeGenerator`), found by their ``name`` from a
    ``category.yaml``'s ``generator.name``."""


@hookspec
def dexfg_register_planners() -> list[type]:
    """Return grasp planner classes (subclasses of :class:`dexfg_framework.planners.Planner`), found by
    their ``name`` (``dexfg synth --planner NAME``). Two plugins giving the same name is an error."""
