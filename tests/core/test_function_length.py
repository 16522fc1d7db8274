"""Functions stay short enough to read as named steps: none in the package is over ``MAX_LINES``.

    python tests/core/test_function_length.py     # the longest functions, longest first
"""
from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "dexfg_framework"

#: Lines from ``def`` to the last line of the body (docstring and comments included).
MAX_LINES = 90


def function_lengths(source: str, where: str) -> list[tuple[int, str]]:
    """(lines, 'FILE:LINE NAME') for every function and method in ``source``."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            assert node.end_lineno is not None
            out.append((node.end_lineno - node.lineno + 1, f"{where}:{node.lineno} {node.name}"))
    return out


def package_function_lengths() -> list[tuple[int, str]]:
    rows = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rows += function_lengths(path.read_text(), str(path.relative_to(PACKAGE.parent)))
    return sorted(rows, reverse=True)


def test_no_function_is_over_the_limit():
    too_long = [f"{where} ({n} lines)" for n, where in package_function_lengths() if n > MAX_LINES]
    assert too_long == [], f"split into named steps (limit {MAX_LINES} lines): {too_long}"


def test_the_check_sees_a_long_function():
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_LINES))
    rows = function_lengths(f"def short():\n    pass\n\n\ndef long():\n{body}\n", "m.py")
    assert sorted(rows) == [(2, "m.py:1 short"), (MAX_LINES + 1, "m.py:5 long")]


if __name__ == "__main__":
    for n, where in package_function_lengths()[:15]:
        print(f"{n:4d}  {where}")
