"""Grasp datasets on disk: a manifest and append-only shards of JSON-lines records.

    DIR/manifest.json      framework version, hand + spec hash, category, config, planned work
    DIR/config.json        the resolved synthesis configuration
    DIR/shards/shard-00000.jsonl, ...   one record per line, each with a unique ``key``
    DIR/renders/<key>.png  optional pictures

A record is appended with one write, flushed and fsynced before the next starts. A run killed
at any point leaves at most one partial last line; opening the dataset again drops it, and the
keys already present are skipped, so a resumed run neither loses nor duplicates a record.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from dexfg_framework.errors import DexfgError

MANIFEST = "manifest.json"
RECORDS_PER_SHARD = 200


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + f".{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


class GraspDataset:
    """An open dataset folder (created or resumed)."""

    def __init__(self, folder: Path, manifest: dict):
        self.folder = Path(folder)
        self.manifest = manifest
        self.shards = self.folder / "shards"
        self._keys: set[str] = set()
        self._count = 0
        self._repair_and_index()

    # ------------------------------------------------------------------ opening
    @classmethod
    def create_or_resume(cls, folder: str | Path, manifest: dict, config: dict) -> GraspDataset:
        """Open ``folder`` for writing: new, or the same run resumed (the manifest must match)."""
        folder = Path(folder)
        path = folder / MANIFEST
        if path.is_file():
            old = read_manifest(folder)
            for key in ("hand", "hand_spec_hash", "category", "config_hash"):
                if old.get(key) != manifest.get(key):
                    raise DexfgError(f"{path}: {key} is {old.get(key)!r}, this run has {manifest.get(key)!r}; "
                                     "use another --out folder (or the same settings to resume)")
            return cls(folder, old)
        if folder.exists() and any(folder.iterdir()):
            raise DexfgError(f"{folder} exists and is not a DexFG dataset (no {MANIFEST}); choose an empty folder")
        (folder / "shards").mkdir(parents=True, exist_ok=True)
        _atomic_write(folder / "config.json", json.dumps(config, indent=2, sort_keys=True))
        _atomic_write(path, json.dumps(manifest, indent=2, sort_keys=True))
        return cls(folder, manifest)

    @classmethod
    def open(cls, folder: str | Path) -> GraspDataset:
        return cls(Path(folder), read_manifest(folder))

    def _repair_and_index(self) -> None:
        self.shards.mkdir(parents=True, exist_ok=True)
        for shard in sorted(self.shards.glob("shard-*.jsonl")):
            data = shard.read_bytes()
            good = data
            if data and not data.endswith(b"\n"):  # a write cut by a kill: drop the partial line
                good = data[:data.rfind(b"\n") + 1]
            lines = good.decode().splitlines()
            valid = []
            for line in lines:
                try:
                    rec = json.loads(line)
                except json.JSONDecodeError:
                    break  # the rest of a damaged shard is dropped
                if rec.get("key") in self._keys:
                    continue
                self._keys.add(rec["key"])
                valid.append(line)
            if len(valid) != len(lines) or good is not data:
                _atomic_write(shard, "".join(v + "\n" for v in valid))
            self._count += len(valid)

    # ------------------------------------------------------------------ records
    def __contains__(self, key: str) -> bool:
        return key in self._keys

    def __len__(self) -> int:
        return self._count

    def append(self, record: dict) -> None:
        key = record["key"]
        if key in self._keys:
            raise DexfgError(f"{self.folder}: record {key!r} is already in the dataset")
        shard = self.shards / f"shard-{self._count // RECORDS_PER_SHARD:05d}.jsonl"
        line = json.dumps(record, sort_keys=True) + "\n"
        with open(shard, "a", encoding="utf-8") as f:
            f.write(line)
            f.flush()
            os.fsync(f.fileno())
        self._keys.add(key)
        self._count += 1

    def records(self):
        """Every record, in the order written."""
        for shard in sorted(self.shards.glob("shard-*.jsonl")):
            for line in shard.read_text().splitlines():
                if line.strip():
                    yield json.loads(line)

    def summary(self) -> dict:
        recs = list(self.records())
        refined = [r for r in recs if r.get("refined")]
        return {"folder": str(self.folder), "hand": self.manifest.get("hand"),
                "category": self.manifest.get("category"), "records": len(recs),
                "planner": (self.manifest.get("config") or {}).get("planner", "dexfg"),
                "instances": sorted({r["instance"] for r in recs}),
                "planned_instances": self.manifest.get("instances"),
                "framework_version": self.manifest.get("framework_version"),
                "hand_spec_hash": self.manifest.get("hand_spec_hash"),
                "refined": len(refined),
                "mean_seconds": round(sum(r["timing"]["total"] for r in recs) / len(recs), 2) if recs else None}


def read_manifest(folder: str | Path) -> dict:
    path = Path(folder) / MANIFEST
    if not path.is_file():
        raise DexfgError(f"{folder}: not a DexFG dataset ({MANIFEST} missing)")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise DexfgError(f"{path}: damaged manifest (line {e.lineno}: {e.msg})") from None
