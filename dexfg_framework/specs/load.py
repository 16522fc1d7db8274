"""Load YAML files into strict pydantic models with messages that name file, line, field and value."""
from __future__ import annotations

import reprlib
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from dexfg_framework.errors import SpecError

M = TypeVar("M", bound=BaseModel)

_repr = reprlib.Repr()
_repr.maxstring = 60
_repr.maxother = 60


class StrictModel(BaseModel):
    """Base of every file model: unknown keys fail loudly, instances are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)


def dotted(loc: tuple[Any, ...]) -> str:
    """``('anchors', 1, 'link')`` -> ``'anchors[1].link'``."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def yaml_line(text: str, loc: tuple[Any, ...]) -> int | None:
    """1-based line of the YAML node at ``loc`` (or of its deepest existing parent)."""
    try:
        node = yaml.compose(text)
    except yaml.YAMLError:
        return None
    line = node.start_mark.line + 1 if node is not None else None
    for part in loc:
        if isinstance(node, yaml.MappingNode):
            nxt = None
            for key, value in node.value:
                if key.value == str(part):
                    nxt = value
                    line = key.start_mark.line + 1
                    break
            if nxt is None:
                return line
            node = nxt
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and part < len(node.value):
            node = node.value[part]
            line = node.start_mark.line + 1
        else:
            return line
    return line


class DuplicateKeyError(yaml.YAMLError):
    """A mapping gives the same key twice (PyYAML would keep the last silently)."""


class UniqueKeyLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` (no Python objects are built) that refuses a key given twice in one
    mapping, with both lines."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        if isinstance(node, yaml.MappingNode):
            seen: dict[Any, int] = {}
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                line = key_node.start_mark.line + 1
                try:
                    if key in seen:
                        raise DuplicateKeyError(f"key {key!r} is given twice, on line {seen[key]} and line {line} "
                                                f"(remove one)")
                    seen[key] = line
                except TypeError:  # an unhashable key: the base class reports it
                    continue
        return super().construct_mapping(node, deep)


def parse_yaml(text: str) -> Any:
    """``yaml.safe_load`` that refuses duplicate keys (:class:`UniqueKeyLoader`)."""
    return yaml.load(text, Loader=UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass


def read_yaml(path: Path) -> tuple[Any, str]:
    """Parse a YAML file safely; returns (data, text). Raises SpecError naming the file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError(f"{path}: file not found") from None
    except (OSError, UnicodeDecodeError) as e:
        raise SpecError(f"{path}: cannot read: {e}") from None
    try:
        return parse_yaml(text), text
    except DuplicateKeyError as e:
        raise SpecError(f"{path}: {e}") from None
    except yaml.YAMLError as e:
        raise SpecError(f"{path}: not valid YAML: {e}") from None


def validation_message(path: Path | str, model: type[BaseModel], err: ValidationError, text: str | None) -> str:
    """Format a pydantic ValidationError as one line per problem, with YAML line numbers."""
    lines = [f"{path}: {err.error_count()} problem(s) in {model.__name__}:"]
    for e in err.errors(include_url=False):
        loc = tuple(e["loc"])
        line = yaml_line(text, loc) if text is not None else None
        where = f"line {line} " if line is not None else ""
        lines.append(f"  {where}{dotted(loc)}: {e['msg']} (got {_repr.repr(e.get('input'))})")
    return "\n".join(lines)


def load_spec(path: Path | str, model: type[M], context: dict[str, Any] | None = None) -> M:
    """Read ``path`` (YAML) and validate it as ``model``.

    Raises:
        SpecError: with the file, line, dotted field, problem and offending value.
    """
    path = Path(path)
    raw, text = read_yaml(path)
    if raw is None:
        raise SpecError(f"{path}: file is empty, expected a {model.__name__} mapping")
    try:
        return model.model_validate(raw, context=context)
    except ValidationError as e:
        raise SpecError(validation_message(path, model, e, text)) from None
