"""What the tests share besides fixtures: repository paths, the built-in hands, cached hand models,
and ``run_dexfg`` (a ``dexfg`` command run in this process, as a subprocess would run it).

Test modules import it as ``support`` (``tests/`` is on pytest's ``pythonpath``)."""
from __future__ import annotations

import contextlib
import io
import logging
import os
import random
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
HAND_DIR = ROOT / "hand_descriptions"
EXAMPLE_PLUGIN = ROOT / "plugins" / "dexfg-example-hand"
EXAMPLE_HAND = EXAMPLE_PLUGIN / "src" / "dexfg_example_hand" / "description"
REFERENCE = ROOT.parent / "shared" / "reference"
BUILTIN_HANDS = ["allegro", "barrett", "hit_dlr_ii", "human", "parallel_gripper", "schunk_svh", "shadow"]
#: (DoF, DoA) per built-in hand, as in the DexFG paper (Schunk SVH: the real hand's 20 joints)
EXPECTED_DOF_DOA = {
    "shadow": (22, 22), "hit_dlr_ii": (20, 15), "schunk_svh": (20, 9), "allegro": (16, 16),
    "barrett": (8, 7), "parallel_gripper": (2, 1), "human": (22, 22),
}

_models: dict = {}


def hand_model(name_or_folder):
    """A cached HandModel for a built-in hand name or a folder path."""
    from dexfg_framework.hands.model import HandModel

    key = str(name_or_folder)
    if key not in _models:
        folder = name_or_folder if isinstance(name_or_folder, Path) else HAND_DIR / name_or_folder
        _models[key] = HandModel.from_folder(folder)
    return _models[key]


def requires_reference():
    return pytest.mark.skipif(not REFERENCE.is_dir(),
                              reason=f"reference data not found at {REFERENCE} (only in the project's workspace)")


#: the command line as a user runs it (a fresh interpreter): for the tests that need a real process
DEXFG = [sys.executable, "-m", "dexfg_framework.cli.main"]

#: module-level caches that a fresh ``dexfg`` process starts without: (module, attribute of a dict)
_PROCESS_CACHES = [("dexfg_framework.evaluate.metrics", "_WORKER")]
#: Python's default warning filters (``python -W`` not given): what a fresh process reports
_DEFAULT_WARNING_FILTERS = [("default", DeprecationWarning, "__main__"), ("ignore", DeprecationWarning, ""),
                            ("ignore", PendingDeprecationWarning, ""), ("ignore", ImportWarning, ""),
                            ("ignore", ResourceWarning, "")]


def _process_caches() -> list[dict]:
    return [getattr(sys.modules[m], a) for m, a in _PROCESS_CACHES
            if m in sys.modules and isinstance(getattr(sys.modules[m], a, None), dict)]


def _reaches_last_resort(record: logging.LogRecord) -> bool:
    """Whether a fresh process (no handler on the root logger) would print ``record`` through
    logging's last resort: no logger between the record's and the root has a handler."""
    logger = logging.getLogger(record.name)
    while logger.parent is not None:
        if logger.handlers or not logger.propagate:
            return False
        logger = logger.parent
    return True


def run_dexfg(args, env=None, cwd=None) -> subprocess.CompletedProcess:
    """``dexfg ARGS`` run in this process, as ``subprocess.run(DEXFG + args, capture_output=True,
    text=True, env=env, cwd=cwd)`` would: a CompletedProcess with the exit code and the text of
    stdout and stderr, without paying a fresh interpreter's imports (torch, trimesh, MuJoCo).

    As in a fresh process: ``env`` (when given) is the whole environment, ``sys.argv`` is the
    command's, warnings (Python's default filters) and log records that would reach logging's
    last resort are written to stderr, argparse's exits (usage errors: 2, ``--help`` and
    ``--version``: 0) become the exit code, and the module-level caches named in
    ``_PROCESS_CACHES`` start empty. The environment, working directory, ``sys.argv``, torch thread
    count, global random states (torch, NumPy, ``random``) and those caches are restored afterwards,
    so a command's ``--threads`` or seeding does not leak into the rest of the session.

    Any other exception propagates: in a process it would have been a traceback, so the test fails.
    A test about the process itself (a kill, a second concurrent process, the installed entry
    points of a fresh interpreter) runs ``DEXFG`` in a subprocess instead.
    """
    import torch

    from dexfg_framework.cli.main import main

    argv = [str(a) for a in args]
    out, err = _Pipe(), _Pipe()
    saved_env, saved_cwd, saved_argv = dict(os.environ), os.getcwd(), sys.argv
    saved_threads = torch.get_num_threads()
    saved_rng = torch.random.get_rng_state(), np.random.get_state(), random.getstate()  # a command may seed them
    saved_caches = [(c, dict(c)) for c in _process_caches()]
    for c, _ in saved_caches:
        c.clear()
    root = logging.getLogger()
    log_to_stderr = logging.StreamHandler(err)  # logging's last resort in a process with no handlers
    log_to_stderr.setLevel(logging.WARNING)
    log_to_stderr.addFilter(_reaches_last_resort)
    try:
        if env is not None:
            os.environ.clear()
            os.environ.update(env)
        if cwd is not None:
            os.chdir(cwd)
        sys.argv = [str(Path(sys.modules["dexfg_framework.cli.main"].__file__)), *argv]
        root.addHandler(log_to_stderr)
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), warnings.catch_warnings():
            warnings.resetwarnings()
            for action, category, module in reversed(_DEFAULT_WARNING_FILTERS):
                warnings.filterwarnings(action, category=category, module=module)
            warnings.showwarning = lambda message, category, filename, lineno, file=None, line=None: \
                sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))
            try:
                code = main(argv)
            except SystemExit as e:  # argparse: a usage error (2), --help or --version (0)
                code = e.code
                if not isinstance(code, int):
                    if code is not None:
                        print(code, file=sys.stderr)
                    code = 0 if code is None else 1
    finally:
        root.removeHandler(log_to_stderr)
        sys.argv = saved_argv
        os.chdir(saved_cwd)
        if os.environ != saved_env:
            os.environ.clear()
            os.environ.update(saved_env)
        torch.set_num_threads(saved_threads)
        torch.random.set_rng_state(saved_rng[0])
        np.random.set_state(saved_rng[1])
        random.setstate(saved_rng[2])
        for c in _process_caches():
            c.clear()
        for c, saved in saved_caches:
            c.update(saved)
    return subprocess.CompletedProcess(["dexfg", *argv], code, _text(out), _text(err))


class _Pipe(io.StringIO):
    """Captured output that reports a pipe's encoding (tqdm draws its bars by it)."""

    encoding = "utf-8"


def _text(stream: io.StringIO) -> str:
    """What ``text=True`` reads from a pipe: universal newlines (``\\r\\n`` and ``\\r`` become ``\\n``)."""
    return stream.getvalue().replace("\r\n", "\n").replace("\r", "\n")
