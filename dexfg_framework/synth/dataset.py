"""Grasp datasets on disk: a manifest and append-only shards of JSON-lines records.

    DIR/manifest.json      framework version, hand + spec hash, category, config, planned work
    DIR/config.json        the resolved synthesis configuration
    DIR/shards/shard-00000.jsonl, ...   one record per line, each with a unique ``key``
    DIR/shards/shard-00000.jsonl.quarantine   damaged lines moved out of that shard (bytes kept)
    DIR/writer.lock        held (``flock``) by the one process writing; names its pid and host
    DIR/renders/<key>.png  optional pictures

Reading (:meth:`GraspDataset.open`) never writes: a damaged line (cut by a kill, not JSON, not
UTF-8, not a record, a duplicate key) is skipped and reported with its shard and line number, and
the records after it are still read. Writing (:meth:`GraspDataset.create_or_resume`) takes the
folder's lock first (a second writer is refused, naming the holder; the lock of a process that died
is taken over), then repairs: each shard's damaged lines are appended to the shard's quarantine file
and the shard is replaced, atomically, by its valid lines. A record is appended with one write,
flushed and fsynced before the next starts, so a resumed run neither loses nor duplicates a record.
"""
from __future__ import annotations

import errno
import fcntl
import json
import math
import os
import socket
import sys
import time
import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

from dexfg_framework.atomic import atomic_write
from dexfg_framework.errors import DexfgError
from dexfg_framework.versions import code_fingerprint

MANIFEST = "manifest.json"
LOCK_FILE = "writer.lock"
EVAL_LOCK_FILE = "evaluation.lock"  # the one process appending to DIR/evaluation.jsonl
QUARANTINE_SUFFIX = ".quarantine"
RECORDS_PER_SHARD = 200
#: How a record or result whose code fingerprint was not kept (made before they kept it) is named.
NOT_RECORDED = "not recorded"


class DatasetWarning(UserWarning):
    """A damaged line skipped while reading a dataset."""


class DatasetBusyError(DexfgError):
    """Another process holds the dataset's writer lock."""


@dataclass(frozen=True)
class LineProblem:
    """A shard line that is not a valid record (1-based ``line``)."""

    shard: Path
    line: int
    error: str

    def __str__(self) -> str:
        return f"{self.shard}: line {self.line}: {self.error}; skipped"


# ---------------------------------------------------------------------------------- records
def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _grasp_problem(g, where: str) -> str | None:
    if not isinstance(g, dict):
        return f"{where} is {type(g).__name__}, not an object"
    q = g.get("q")
    if not isinstance(q, dict) or not q:
        return f"{where}.q is missing or not an object of joint angles"
    bad = [k for k, v in q.items() if not _is_number(v)]
    if bad:
        return f"{where}.q.{bad[0]} is {q[bad[0]]!r}, not a finite number"
    w = g.get("wrist")
    if not isinstance(w, dict):
        return f"{where}.wrist is missing"
    for name, n in (("position", 3), ("quaternion_wxyz", 4)):
        v = w.get(name)
        if not (isinstance(v, list) and len(v) == n and all(map(_is_number, v))):
            return f"{where}.wrist.{name} is {v!r}, not {n} finite numbers"
    return None


def record_problem(rec, manifest: dict | None = None) -> str | None:
    """Why ``rec`` (one parsed shard line) is not a grasp record of this dataset, or None."""
    if not isinstance(rec, dict):
        return f"not a record (a JSON {type(rec).__name__}, not an object)"
    for name in ("key", "hand", "category", "instance"):
        v = rec.get(name)
        if not isinstance(v, str) or not v:
            return f"field {name!r} is {'missing' if name not in rec else repr(v)}, not a non-empty string"
    if manifest:
        for name in ("hand", "category"):
            if manifest.get(name) is not None and rec[name] != manifest[name]:
                return f"field {name!r} is {rec[name]!r}, the dataset's is {manifest[name]!r}"
    problem = _grasp_problem(rec.get("optimized"), "optimized")
    if problem:
        return problem
    if rec.get("refined") is not None:
        problem = _grasp_problem(rec["refined"], "refined")
        if problem:
            return problem
    t = rec.get("timing")
    if t is not None and not (isinstance(t, dict) and _is_number(t.get("total", 0.0))):
        return f"field 'timing' is {t!r}, not an object with a numeric 'total'"
    return None


@dataclass
class _Line:
    number: int  # 1-based
    raw: bytes  # the line's bytes, its newline included when it had one
    record: dict | None  # the parsed record, or None when damaged
    error: str = ""


def _scan(shard: Path, manifest: dict | None, seen: dict[str, str]) -> list[_Line]:
    """Every line of ``shard``, parsed and checked; ``seen`` (key -> where) finds duplicate keys."""
    data = shard.read_bytes()
    out = []
    start, number = 0, 0
    while start < len(data):
        end = data.find(b"\n", start)
        cut = end < 0
        end = len(data) if cut else end + 1
        raw, number, start = data[start:end], number + 1, end
        text = raw.rstrip(b"\n")
        rec, error = None, ""
        if cut:
            error = "incomplete last line (a write was cut off)"
        elif not text.strip():
            error = "empty line"
        else:
            try:
                rec = json.loads(text.decode("utf-8"))
            except UnicodeDecodeError as e:
                error = f"not UTF-8 text (binary data at byte {e.start})"
            except json.JSONDecodeError as e:
                error = f"not JSON (column {e.colno}: {e.msg})"
            else:
                error = record_problem(rec, manifest) or ""
                if not error and rec["key"] in seen:
                    error = f"duplicate key {rec['key']!r} (first at {seen[rec['key']]})"
                if error:
                    rec = None
                else:
                    seen[rec["key"]] = f"{shard.name} line {number}"
        out.append(_Line(number, raw, rec, error))
    return out


# ---------------------------------------------------------------------------------- files
def read_manifest(folder: str | Path) -> dict:
    """The manifest of a dataset folder; a clear error when it is missing or damaged."""
    path = Path(folder) / MANIFEST
    if not path.is_file():
        raise DexfgError(f"{folder}: not a DexFG dataset ({MANIFEST} missing)")
    try:
        m = json.loads(path.read_bytes().decode("utf-8"))
    except UnicodeDecodeError as e:
        raise DexfgError(f"{path}: damaged manifest (not UTF-8 text: binary data at byte {e.start})") from None
    except json.JSONDecodeError as e:
        raise DexfgError(f"{path}: damaged manifest (line {e.lineno}: {e.msg})") from None
    if not isinstance(m, dict):
        raise DexfgError(f"{path}: damaged manifest (a JSON {type(m).__name__}, not an object)")
    for name in ("hand", "category", "config_hash"):
        if not isinstance(m.get(name), str):
            raise DexfgError(f"{path}: damaged manifest (field {name!r} is "
                             f"{'missing' if name not in m else repr(m[name])}, not a string)")
    return m


def check_output_folder(out: str | Path, expect: dict | None = None) -> None:
    """Refuse an ``--out`` that cannot become or be this dataset, before any work is done.

    ``expect``: manifest fields (e.g. category, config_hash) an existing dataset must match.
    """
    out = Path(out)
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise DexfgError(f"--out {out}: is a file, not a dataset folder")
        if (out / MANIFEST).exists():
            old = read_manifest(out)
            for name, value in (expect or {}).items():
                if old.get(name) != value:
                    raise DexfgError(f"{out / MANIFEST}: {name} is {old.get(name)!r}, this run has {value!r}; "
                                     "use another --out folder (or the same settings to resume)")
        elif any(p.name not in (LOCK_FILE, EVAL_LOCK_FILE) for p in out.iterdir()):
            raise DexfgError(f"--out {out}: exists and is not a DexFG dataset (no {MANIFEST}); choose an empty folder")
        if not os.access(out, os.W_OK | os.X_OK):
            raise DexfgError(f"--out {out}: no permission to write in it")
        return
    parent = out.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise DexfgError(f"--out {out}: cannot be created, {parent} is a file")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise DexfgError(f"--out {out}: cannot be created, no permission to write in {parent}")


# ---------------------------------------------------------------------------------- the lock
class WriterLock:
    """The one-writer lock of a dataset folder: ``flock`` on DIR/writer.lock, which names its holder.

    The kernel releases a ``flock`` when its process dies, so the lock of a killed writer is free;
    the holder's details left in the file are reported when it is taken over.
    """

    def __init__(self, folder: str | Path, file: str = LOCK_FILE):
        self.folder = Path(folder)
        self.path = self.folder / file
        self._fd: int | None = None
        self.created_folder = False
        self.took_over: dict | None = None

    def acquire(self) -> WriterLock:
        check_output_folder(self.folder)
        if not self.folder.exists():
            try:
                self.folder.mkdir(parents=True)
            except OSError as e:
                raise DexfgError(f"--out {self.folder}: cannot be created ({e.strerror})") from None
            self.created_folder = True
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as e:
            self._undo_folder()
            raise DexfgError(f"--out {self.folder}: cannot write there ({e.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            holder = _read_holder(fd)
            os.close(fd)
            if e.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise DexfgError(f"{self.path}: cannot lock ({e.strerror})") from None
            who = (f"pid {holder.get('pid')} on host {holder.get('host')} since {holder.get('since')} "
                   f"({holder.get('command')})" if holder else "another process")
            what = "the dataset" if self.path.name == LOCK_FILE else self.path.name
            raise DatasetBusyError(f"{self.folder}: another writer holds {what}: {who}; wait for it to "
                                   f"finish, or write to another --out folder") from None
        self.took_over = _read_holder(fd) or None
        me = {"pid": os.getpid(), "host": socket.gethostname(),
              "since": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "command": " ".join(sys.argv)[:300]}
        os.ftruncate(fd, 0)
        os.pwrite(fd, (json.dumps(me) + "\n").encode(), 0)
        os.fsync(fd)
        self._fd = fd
        return self

    def release(self) -> None:
        if self._fd is None:
            return
        os.ftruncate(self._fd, 0)  # an empty file: released cleanly (nothing to take over)
        fcntl.flock(self._fd, fcntl.LOCK_UN)
        os.close(self._fd)
        self._fd = None

    def abandon(self) -> None:
        """Release, and remove the folder again if this lock created it and nothing else was written."""
        self.release()
        self._undo_folder()

    def _undo_folder(self) -> None:
        if self.created_folder and set(p.name for p in self.folder.iterdir()) <= {self.path.name}:
            self.path.unlink(missing_ok=True)
            self.folder.rmdir()
            self.created_folder = False

    @property
    def held(self) -> bool:
        return self._fd is not None

    def __enter__(self) -> WriterLock:
        return self if self.held else self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


def _read_holder(fd: int) -> dict:
    try:
        info = json.loads(os.pread(fd, 4096, 0).decode("utf-8") or "{}")
    except (UnicodeDecodeError, json.JSONDecodeError):
        return {"pid": "?", "host": "?", "since": "?", "command": "unreadable lock file"}
    return info if isinstance(info, dict) else {}


# ---------------------------------------------------------------------------------- the dataset
def count_codes(codes) -> dict[str, int]:
    """code fingerprint -> how many of ``codes`` (records or results) name it, sorted; None (made
    before they kept their code) is counted as :data:`NOT_RECORDED`."""
    out: dict[str, int] = {}
    for c in codes:
        out[c or NOT_RECORDED] = out.get(c or NOT_RECORDED, 0) + 1
    return dict(sorted(out.items()))


def _warn(problem: LineProblem) -> None:
    warnings.warn(str(problem), DatasetWarning, stacklevel=3)


class GraspDataset:
    """A dataset folder, opened read-only (:meth:`open`) or for writing (:meth:`create_or_resume`)."""

    def __init__(self, folder: Path, manifest: dict, lock: WriterLock | None = None,
                 on_problem: Callable[[LineProblem], None] = _warn):
        self.folder = Path(folder)
        self.manifest = manifest
        self.shards = self.folder / "shards"
        self.lock = lock
        self.on_problem = on_problem
        self.problems: list[LineProblem] = []
        self.quarantined: list[LineProblem] = []
        self._keys: set[str] = set()
        self._last_shard: tuple[int, int] = (0, 0)  # (index, records) of the shard appended to
        if lock is not None:
            self._repair()
        self._index()

    @property
    def writable(self) -> bool:
        return self.lock is not None and self.lock.held

    # ------------------------------------------------------------------ opening
    @classmethod
    def open(cls, folder: str | Path, on_problem: Callable[[LineProblem], None] = _warn) -> GraspDataset:
        """Open for reading: nothing in the folder is created or changed."""
        return cls(Path(folder), read_manifest(folder), on_problem=on_problem)

    @classmethod
    def create_or_resume(cls, folder: str | Path, manifest: dict, config: dict, lock: WriterLock | None = None,
                         on_problem: Callable[[LineProblem], None] = _warn) -> GraspDataset:
        """Open ``folder`` for writing: new, or the same run resumed (the manifest must match).

        The manifest keeps the fingerprint of the code that made it (``code``,
        :func:`~dexfg_framework.versions.code_fingerprint`); a run resumed by other code is allowed
        (the settings match), said on stderr and listed in ``code_resumed``, since the records
        already there stay as the earlier code made them; each record keeps its own ``code``.

        ``lock``: the folder's :class:`WriterLock`, already held (taken here when None).
        """
        folder = Path(folder)
        lock = lock if lock is not None and lock.held else WriterLock(folder).acquire()
        path = folder / MANIFEST
        code = code_fingerprint()
        if path.is_file():
            old = read_manifest(folder)
            for key in ("hand", "hand_spec_hash", "category", "config_hash"):
                if old.get(key) != manifest.get(key):
                    raise DexfgError(f"{path}: {key} is {old.get(key)!r}, this run has {manifest.get(key)!r}; "
                                     "use another --out folder (or the same settings to resume)")
            more = [n for n in manifest.get("instances", []) if n not in old.get("instances", [])]
            changed = bool(more)
            if more:  # the same run on more instances (a longer list, a category with more extra instances)
                old = {**old, "instances": list(old.get("instances", [])) + more}
            if old.get("code") != code and code not in old.get("code_resumed", []):
                print(f"dexfg: {path}: resuming a dataset made by other DexFG code (its code "
                      f"{old.get('code') or NOT_RECORDED}, this code {code}); the records already there "
                      "stay as that code made them", file=sys.stderr)
                old = {**old, "code_resumed": list(old.get("code_resumed", [])) + [code]}
                changed = True
            if changed:
                atomic_write(path, json.dumps(old, indent=2, sort_keys=True))
            return cls(folder, old, lock, on_problem)
        manifest = {**manifest, "code": code}
        if any(p.name != LOCK_FILE for p in folder.iterdir()):
            raise DexfgError(f"{folder} exists and is not a DexFG dataset (no {MANIFEST}); choose an empty folder")
        (folder / "shards").mkdir(exist_ok=True)
        atomic_write(folder / "config.json", json.dumps(config, indent=2, sort_keys=True))
        atomic_write(path, json.dumps(manifest, indent=2, sort_keys=True))  # last: it makes the folder a dataset
        lock.created_folder = False
        return cls(folder, manifest, lock, on_problem)

    def close(self) -> None:
        """Give up the writer lock (a read-only dataset has none)."""
        if self.lock is not None:
            self.lock.release()

    def __enter__(self) -> GraspDataset:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _shard_files(self) -> list[Path]:
        """The shard files in order (``shard-NNNNN.jsonl``; other names are not this dataset's)."""
        if not self.shards.is_dir():
            return []
        return sorted(p for p in self.shards.glob("shard-*.jsonl") if p.stem[len("shard-"):].isdigit())

    def _repair(self) -> None:
        """Move every damaged line of every shard to the shard's quarantine file (writers only)."""
        self.shards.mkdir(exist_ok=True)
        seen: dict[str, str] = {}
        for shard in self._shard_files():
            lines = _scan(shard, self.manifest, seen)
            bad = [ln for ln in lines if ln.record is None]
            if not bad:
                continue
            quarantine = shard.with_name(shard.name + QUARANTINE_SUFFIX)
            with open(quarantine, "ab") as f:  # first: the damaged bytes are kept before the shard changes
                for ln in bad:
                    f.write(ln.raw if ln.raw.endswith(b"\n") else ln.raw + b"\n")
                f.flush()
                os.fsync(f.fileno())
            atomic_write(shard, b"".join(ln.raw for ln in lines if ln.record is not None))
            for ln in bad:
                p = LineProblem(shard, ln.number, ln.error)
                self.quarantined.append(p)
            print(f"dexfg: {shard}: moved {len(bad)} damaged line(s) (line "
                  f"{', '.join(str(ln.number) for ln in bad[:10])}{', ...' if len(bad) > 10 else ''}) "
                  f"to {quarantine.name}", file=sys.stderr)

    def _index(self) -> None:
        seen: dict[str, str] = {}
        for shard in self._shard_files():
            lines = _scan(shard, self.manifest, seen)
            for ln in lines:
                if ln.record is None:
                    self._report(LineProblem(shard, ln.number, ln.error))
            good = sum(ln.record is not None for ln in lines)
            self._last_shard = (int(shard.stem.split("-")[1]), good)
        self._keys = set(seen)

    def _report(self, problem: LineProblem) -> None:
        if problem not in self.problems:
            self.problems.append(problem)
            self.on_problem(problem)

    # ------------------------------------------------------------------ records
    def __contains__(self, key: str) -> bool:
        return key in self._keys

    def __len__(self) -> int:
        return len(self._keys)

    def append(self, record: dict) -> None:
        """Append one record (one write, flushed and fsynced); only while holding the writer lock."""
        if not self.writable:
            raise DexfgError(f"{self.folder}: opened read-only (or its writer lock was released); cannot append")
        problem = record_problem(record, self.manifest)
        if problem:
            raise DexfgError(f"{self.folder}: record {record.get('key')!r} is invalid: {problem}")
        record = {**record, "code": code_fingerprint()}  # each record names the code that made it
        key = record["key"]
        if key in self._keys:
            raise DexfgError(f"{self.folder}: record {key!r} is already in the dataset")
        index, count = self._last_shard
        if count >= RECORDS_PER_SHARD:
            index, count = index + 1, 0
        shard = self.shards / f"shard-{index:05d}.jsonl"
        line = json.dumps(record, sort_keys=True) + "\n"
        with open(shard, "a", encoding="utf-8") as f:
            f.write(line)
            f.flush()
            os.fsync(f.fileno())
        self._keys.add(key)
        self._last_shard = (index, count + 1)

    def records(self) -> Iterator[dict]:
        """Every valid record, in the order written (damaged lines skipped and reported)."""
        seen: dict[str, str] = {}
        for shard in self._shard_files():
            for ln in _scan(shard, self.manifest, seen):
                if ln.record is None:
                    self._report(LineProblem(shard, ln.number, ln.error))
                else:
                    yield ln.record

    def made_by(self, record: dict) -> str | None:
        """The fingerprint of the code that made ``record``: its own ``code``, else (a record written
        before records kept it) the manifest's when no other code resumed the run, else None."""
        if record.get("code"):
            return str(record["code"])
        return None if self.manifest.get("code_resumed") else self.manifest.get("code")

    def summary(self) -> dict:
        recs = list(self.records())
        refined = [r for r in recs if r.get("refined")]
        times = [r["timing"]["total"] for r in recs if isinstance(r.get("timing"), dict) and "total" in r["timing"]]
        return {"folder": str(self.folder), "hand": self.manifest.get("hand"),
                "category": self.manifest.get("category"), "records": len(recs),
                "planner": (self.manifest.get("config") or {}).get("planner", "dexfg"),
                "instances": sorted({r["instance"] for r in recs}),
                "planned_instances": self.manifest.get("instances"),
                "framework_version": self.manifest.get("framework_version"),
                "code": self.manifest.get("code"), "code_resumed": self.manifest.get("code_resumed", []),
                "records_by_code": count_codes(self.made_by(r) for r in recs),
                "hand_spec_hash": self.manifest.get("hand_spec_hash"),
                "refined": len(refined),
                "mean_seconds": round(sum(times) / len(times), 2) if times else None,
                "damaged_lines": [str(p) for p in self.problems]}
