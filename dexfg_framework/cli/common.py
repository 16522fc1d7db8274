"""Pieces the ``dexfg`` subcommands share."""
from __future__ import annotations

import argparse
import sys


def int_at_least(least: int):
    """An argparse ``type``: a whole number >= ``least`` (else a usage error, exit 2)."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if value < least:
            raise argparse.ArgumentTypeError(f"{value} is below {least}; give a whole number >= {least}")
        return value
    parse.__name__ = f"int >= {least}"
    return parse


def registry(load: str):
    """The plugin registry with ``load`` ('hands' or 'categories') loaded; plugin problems go to stderr."""
    from dexfg_framework.registry import get_registry

    reg = get_registry()
    getattr(reg, load)()
    for p in reg.problems:
        print(f"dexfg: warning: {p}", file=sys.stderr)
    return reg


def report_check(path: str, problems: list[str]) -> int:
    """Print a check's outcome: 'PATH: ok' and 0, or every problem on stderr and 1."""
    if not problems:
        print(f"{path}: ok")
        return 0
    for p in problems:
        print(p, file=sys.stderr)
    print(f"{path}: {len(problems)} problem(s)", file=sys.stderr)
    return 1
