"""``dexfg``: the command line. Errors meant for users print without a traceback and exit 2."""
from __future__ import annotations

import argparse
import sys


def build_parser() -> argparse.ArgumentParser:
    from dexfg_framework import __version__
    from dexfg_framework.cli import categories, contact, evaluate, hands, nets, scan, shape, synth
    from dexfg_framework.versions import code_fingerprint, versions_line

    parser = argparse.ArgumentParser(prog="dexfg", description="DexFG: functional dexterous grasp synthesis")
    parser.add_argument("--version", action="version",
                        version=f"dexfg {__version__}, code {code_fingerprint()} ({versions_line()})")
    sub = parser.add_subparsers(dest="command", required=True)
    hands.add_parser(sub)
    categories.add_parser(sub)
    scan.add_parser(sub)
    contact.add_parser(sub)
    train_sub = shape.add_parser(sub)
    synth.add_parser(sub)
    evaluate.add_parser(sub)
    nets.add_parser(sub, train_sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    from dexfg_framework.errors import DexfgError

    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except DexfgError as e:
        print(f"dexfg: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("dexfg: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into a reader that stopped early (`| head`)
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


if __name__ == "__main__":
    sys.exit(main())
