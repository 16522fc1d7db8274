"""Pieces the ``dexfg`` subcommands share."""
from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from dexfg_framework.synth.dataset import GraspDataset, LineProblem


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


def float_in(low: float, high: float = float("inf"), high_open: bool = False):
    """An argparse ``type``: a finite number in [low, high] (or [low, high) with ``high_open``)."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (low <= value and (value < high if high_open else value <= high)) or value != value:
            top = "" if high == float("inf") else f" and {'below' if high_open else 'at most'} {high:g}"
            raise argparse.ArgumentTypeError(f"{text} is out of range; give a number >= {low:g}{top}")
        return value
    parse.__name__ = f"number >= {low:g}"
    return parse


def add_threads(parser, per_worker: bool = False) -> None:
    """``--threads N``: torch's CPU threads for a command that computes."""
    parser.add_argument("--threads", type=int_at_least(1), default=None,
                        help=("torch CPU threads per worker process (default 1: the workers share the cores)"
                              if per_worker else "torch CPU threads (default: torch's, one per core; with other "
                              "jobs running, fewer is faster)"))


def add_mesh_arguments(parser, many: bool = False, what: str = "carry the demonstration to") -> None:
    """``--mesh FILE`` (``many``: several) and how the files are placed in the category frame:
    found by the category's shape model unless --mesh-scale/--mesh-rpy/--mesh-xyz say."""
    parser.add_argument("--mesh", nargs="+" if many else None, metavar="FILE",
                        help=f"{what} {'these mesh files' if many else 'this mesh file'} (OBJ/STL/PLY/GLB/OFF); "
                             "placed in the category frame automatically (unit, rotation, position found by the "
                             "shape model, see `dexfg categories align`) unless --mesh-scale/--mesh-rpy/--mesh-xyz "
                             "are given")
    parser.add_argument("--mesh-scale", type=float_in(1e-6), default=None,
                        help="file units to metres (0.001 for millimetres); with --mesh-rpy/--mesh-xyz: the file "
                             "is placed as given, not automatically")
    parser.add_argument("--mesh-rpy", type=float, nargs=3, default=None, metavar=("R", "P", "Y"),
                        help="rotation of the file into the category frame, radians")
    parser.add_argument("--mesh-xyz", type=float, nargs=3, default=None, metavar=("X", "Y", "Z"),
                        help="translation of the file into the category frame, metres (after the rotation)")


def meshes_of(args, category) -> list:
    """The ObjectMeshes of ``--mesh`` in ``category`` (a Category): placed as given when any of
    --mesh-scale/--mesh-rpy/--mesh-xyz is, else automatically (what was found goes to stderr).
    Each file is checked: a clear error naming it."""
    from dexfg_framework.objects.mesh import mesh_instance
    from dexfg_framework.shape.canonicalise import auto_mesh_instance

    files = args.mesh if isinstance(args.mesh, list) else [args.mesh] if args.mesh else []
    given = args.mesh_scale is not None or args.mesh_rpy is not None or args.mesh_xyz is not None
    out = []
    for f in files:
        if given:
            out.append(mesh_instance(f, category.name, args.mesh_scale or 1.0, tuple(args.mesh_xyz or (0, 0, 0)),
                                     tuple(args.mesh_rpy or (0, 0, 0))))
            continue
        obj, found = auto_mesh_instance(f, category)
        p = found["placement"]
        runner = found.get("runner_up")
        print(f"dexfg: {f}: placed in the {category.name} frame automatically: unit {found['unit']}, rpy "
              f"{p['rpy']}, xyz {p['xyz']}, residual {p['residual_mm']} mm"
              + (f" (runner-up {runner['residual_mm']} mm, {runner['angle_to_best_deg']} deg away)" if runner else "")
              + "; give --mesh-rpy/--mesh-xyz/--mesh-scale to place it yourself", file=sys.stderr)
        out.append(obj)
    return out


def apply_threads(args) -> None:
    """Use ``args.threads`` torch threads in this process, when given."""
    if getattr(args, "threads", None):
        import torch

        torch.set_num_threads(args.threads)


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


def print_problem(problem: LineProblem) -> None:
    """A damaged dataset line, reported on stderr as the reading goes."""
    print(f"dexfg: warning: {problem}", file=sys.stderr)


def damaged_exit(datasets: list[GraspDataset]) -> int:
    """0, or 2 with a closing line when reading skipped damaged lines (every valid record was used)."""
    n = sum(len(d.problems) for d in datasets)
    if not n:
        return 0
    folders = " ".join(str(d.folder) for d in datasets if d.problems)
    print(f"dexfg: {n} damaged line(s) skipped (nothing was changed); `dexfg dataset repair {folders}` "
          "moves them to quarantine files", file=sys.stderr)
    return 2


def step_progress(steps: int, line):
    """A training progress callback ``(step, terms)`` that rewrites one stderr line at most every
    2 s (and at the last step); ``line(step, terms, steps_per_second)`` gives its text."""
    import time

    t0 = time.perf_counter()
    last = [0.0]

    def progress(step: int, terms: dict) -> None:
        now = time.perf_counter()
        if now - last[0] > 2.0 or step == steps:
            last[0] = now
            print("\r" + line(step, terms, step / max(now - t0, 1e-9)), end="", file=sys.stderr, flush=True)
    return progress
