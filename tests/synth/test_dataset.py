"""Dataset safety: reads never write, damaged lines are skipped and reported (and quarantined only by
a writer), one writer at a time, a dead writer's lock is taken over, bad arguments write nothing."""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import pytest

from support import run_dexfg
from dexfg_framework.errors import DexfgError
from dexfg_framework.synth.dataset import (DatasetBusyError, DatasetWarning, GraspDataset, WriterLock,
                                           read_manifest)

TINY = ["--hand", "parallel_gripper", "--category", "mug", "--steps", "4", "--seeds", "2", "--no-refine",
        "--threads", "1"]


def _tree(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` -> the sha256 of its bytes."""
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def made(tmp_path_factory) -> Path:
    """A real three-record dataset (parallel gripper on three mugs, a few optimisation steps)."""
    out = tmp_path_factory.mktemp("made") / "ds"
    r = run_dexfg(["synth", *TINY, "--instances", "0", "1", "2", "--out", str(out)])
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture
def damaged(made, tmp_path) -> Path:
    """The dataset with four damaged lines between its records: cut JSON, a JSON list, binary
    bytes, a record whose joint angle is a string, and a duplicate of the first record."""
    ds = tmp_path / "damaged"
    shutil.copytree(made, ds)
    shard = ds / "shards" / "shard-00000.jsonl"
    lines = shard.read_bytes().splitlines(keepends=True)
    assert len(lines) == 3
    bad_q = json.loads(lines[2])
    bad_q["key"] = "mug_009"
    bad_q["optimized"]["q"] = {k: "0.1" for k in bad_q["optimized"]["q"]}
    shard.write_bytes(lines[0] + b'{"key": "mug_0\n' + b"[1, 2]\n" + lines[1] + b"\xff\xfe\x00\x01binary\n"
                      + (json.dumps(bad_q) + "\n").encode() + lines[0] + lines[2])
    return ds


def test_a_read_changes_no_byte_and_reports_every_damaged_line(damaged):
    before = _tree(damaged)
    seen = []
    ds = GraspDataset.open(damaged, on_problem=seen.append)
    recs = list(ds.records())
    assert [r["key"] for r in recs] == ["mug_000", "mug_001", "mug_002"]  # the records after damage are read
    assert [(p.shard.name, p.line) for p in seen] == [("shard-00000.jsonl", n) for n in (2, 3, 5, 6, 7)]
    errors = [p.error for p in seen]
    assert "not JSON" in errors[0] and "JSON list" in errors[1] and "not UTF-8" in errors[2]
    assert "optimized.q." in errors[3] and "'0.1'" in errors[3] and "duplicate key 'mug_000'" in errors[4]
    assert _tree(damaged) == before
    with warnings.catch_warnings(record=True) as caught:  # the default reporting: Python warnings
        warnings.simplefilter("always")
        GraspDataset.open(damaged)
    assert [w.category for w in caught] == [DatasetWarning] * 5 and "line 2" in str(caught[0].message)
    with pytest.raises(DexfgError, match="read-only"):
        ds.append(recs[0] | {"key": "new"})


def test_cli_show_and_eval_of_a_damaged_dataset_change_nothing_and_exit_2(damaged):
    records = _tree(damaged)
    r = run_dexfg(["dataset", "show", str(damaged), "--json"])
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert json.loads(r.stdout)["records"] == 3
    assert "shard-00000.jsonl: line 5: not UTF-8 text" in r.stderr and "dexfg dataset repair" in r.stderr
    assert _tree(damaged) == records
    r = run_dexfg(["eval", str(damaged), "--no-sim", "--workers", "1", "--json"])
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "line 2: not JSON" in r.stderr
    # the evaluation cache is eval's own file; every dataset file is as it was
    after = _tree(damaged)
    assert {k: v for k, v in after.items() if not k.startswith("evaluation.")} == records
    assert len((damaged / "evaluation.jsonl").read_text().splitlines()) == 3


def test_a_writer_moves_damaged_lines_to_quarantine_and_loses_no_byte(damaged):
    shard = damaged / "shards" / "shard-00000.jsonl"
    before = sorted(shard.read_bytes().splitlines(keepends=True))
    with WriterLock(damaged) as lock:
        ds = GraspDataset.create_or_resume(damaged, read_manifest(damaged), {}, lock=lock, on_problem=list.append)
        assert len(ds) == 3 and len(ds.quarantined) == 5 and not ds.problems
    quarantine = shard.with_name(shard.name + ".quarantine")
    after = sorted(shard.read_bytes().splitlines(keepends=True) + quarantine.read_bytes().splitlines(keepends=True))
    assert after == before
    assert [json.loads(x)["key"] for x in shard.read_bytes().splitlines()] == ["mug_000", "mug_001", "mug_002"]
    r = run_dexfg(["dataset", "show", str(damaged)])
    assert r.returncode == 0 and "warning" not in r.stderr


def test_a_second_writer_is_refused_naming_the_holder_and_writes_nothing(made, tmp_path):
    ds = tmp_path / "busy"
    shutil.copytree(made, ds)
    before = _tree(ds)
    with WriterLock(ds):
        with pytest.raises(DatasetBusyError, match=f"pid {os.getpid()} on host {socket.gethostname()}"):
            WriterLock(ds).acquire()
        r = run_dexfg(["synth", *TINY, "--instances", "0", "1", "2", "3", "--out", str(ds)])
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert f"pid {os.getpid()}" in r.stderr and socket.gethostname() in r.stderr
    assert {k: v for k, v in _tree(ds).items() if k != "writer.lock"} == \
        {k: v for k, v in before.items() if k != "writer.lock"}


def test_the_lock_of_a_killed_writer_is_taken_over(tmp_path):
    folder = tmp_path / "ds"
    holder = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
        import sys, time
        from dexfg_framework.synth.dataset import WriterLock
        WriterLock({str(folder)!r}).acquire()
        print("locked", flush=True)
        time.sleep(120)
        """)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(DatasetBusyError, match=f"pid {holder.pid}"):
            WriterLock(folder).acquire()
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
    lock = WriterLock(folder).acquire()
    assert lock.took_over["pid"] == holder.pid
    lock.release()
    assert (folder / "writer.lock").read_bytes() == b""  # a clean release leaves nothing to take over


def test_a_resumed_run_into_a_damaged_dataset_keeps_every_record_once(damaged):
    r = run_dexfg(["synth", *TINY, "--instances", "0", "1", "2", "3", "--out", str(damaged)])
    assert r.returncode == 0, r.stderr
    assert "moved 5 damaged line(s)" in r.stderr
    keys = [json.loads(x)["key"] for x in (damaged / "shards" / "shard-00000.jsonl").read_bytes().splitlines()]
    assert keys == ["mug_000", "mug_001", "mug_002", "mug_003"]


@pytest.mark.parametrize("args, message", [
    (["--seeds", "0"], "--seeds: 0 is below 1"),
    (["--steps", "-1"], "--steps: -1 is below 0"),
    (["--grasps", "0"], "--grasps: 0 is below 1"),
    (["--objects", "0"], "--objects: 0 is below 1"),
    (["--threads", "0"], "--threads: 0 is below 1"),
    (["--seed", "-3"], "--seed: -3 is below 0"),
    (["--steps", "ten"], "'ten' is not a whole number"),
    (["--weight", "coverage"], "--weight 'coverage': give NAME=VALUE"),
    (["--weight", "coverage=lots"], "--weight 'coverage=lots': give NAME=VALUE"),
    (["--weight", "coverage=-1"], "--weight coverage=-1.0: give a finite number >= 0"),
    (["--weight", "coverage=nan"], "--weight coverage=nan: give a finite number >= 0"),
    (["--weight", "covrage=3"], "--weight covrage=3.0: not a loss weight"),
    (["--close-deg", "-1"], "--close-deg -1.0: give 0 (no closing step) to 90 degrees"),
    (["--close-deg", "nan"], "--close-deg nan: give 0"),
    (["--free-finger-weight", "1.5"], "--free-finger-weight 1.5: give 0 to 1"),
    (["--free-finger-weight", "nan"], "--free-finger-weight nan: give 0 to 1"),
])
def test_bad_numbers_exit_2_and_write_nothing(tmp_path, args, message):
    out = tmp_path / "out"
    r = run_dexfg(["synth", "--hand", "shadow", "--category", "mug", *args, "--out", str(out)])
    assert r.returncode == 2 and message in r.stderr and "Traceback" not in r.stderr
    assert not out.exists()


def test_bad_out_folders_are_refused_before_any_setup(made, tmp_path):
    a_file = tmp_path / "file.txt"
    a_file.write_text("keep me")
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    cases = [(a_file, "is a file, not a dataset folder"), (a_file / "sub", "cannot be created, "),
             (other, "is not a DexFG dataset")]
    for out, message in cases:
        r = run_dexfg(["synth", *TINY, "--out", str(out)])
        assert r.returncode == 2 and message in r.stderr and "Traceback" not in r.stderr, (out, r.stderr)
    assert a_file.read_text() == "keep me" and sorted(p.name for p in other.iterdir()) == ["notes.txt"]
    # another run's dataset (other settings) is refused by its manifest, before any work
    before = _tree(made)
    r = run_dexfg(["synth", *TINY[:-3], "--threads", "1", "--out", str(made)])
    assert r.returncode == 2 and "config_hash" in r.stderr
    assert _tree(made) == before
    # an unknown hand found after the lock was taken: the folder made for it is removed again
    fresh = tmp_path / "fresh"
    r = run_dexfg(["synth", "--hand", "shadw", "--category", "mug", "--out", str(fresh)])
    assert r.returncode == 2 and "shadow" in r.stderr and not fresh.exists()


def test_malformed_manifests_are_clear_errors(made, tmp_path):
    for name, content in [("binary", b"\x00\xffPK\x03\x04"), ("list", b"[1, 2]"), ("nohand", b'{"category": "mug"}')]:
        ds = tmp_path / name
        shutil.copytree(made, ds)
        (ds / "manifest.json").write_bytes(content)
        for cmd in (["dataset", "show", str(ds)], ["eval", str(ds), "--no-sim"]):
            r = run_dexfg(cmd)
            assert r.returncode == 2 and "manifest.json: damaged manifest" in r.stderr, (name, cmd, r.stderr)
            assert "Traceback" not in r.stderr


def test_split_selects_the_training_or_the_held_out_instances(tmp_path):
    from dexfg_framework.errors import DexfgError
    from dexfg_framework.registry import get_registry
    from dexfg_framework.synth.pipeline import instance_list

    cat = get_registry(load_entrypoints=False).category("mug")
    train = instance_list(cat, None, None, "train")
    assert train == cat.train_indices + cat.extra_indices and not set(train) & set(cat.test_indices)
    assert len(train) == 36  # 16 of the shape model's and the 20 extra ones
    assert instance_list(cat, None, None, "test") == cat.test_indices
    assert instance_list(cat, None, 3, "test") == cat.test_indices[:3]
    assert instance_list(cat, None, None) is None  # every instance
    with pytest.raises(DexfgError, match=r"--instances mug_016: not in the train split of 'mug'"):
        instance_list(cat, ["16"], None, "train")
    out = tmp_path / "out"
    r = run_dexfg(["synth", *TINY, "--split", "train", "--instances", "mug_017", "--out", str(out)])
    assert r.returncode == 2 and "not in the train split" in r.stderr and not out.exists()


def test_a_resumed_run_on_more_instances_lists_them_in_the_manifest(made, tmp_path):
    ds_dir = tmp_path / "more"
    shutil.copytree(made, ds_dir)
    manifest = read_manifest(ds_dir)
    before = list(manifest["instances"])
    with GraspDataset.create_or_resume(ds_dir, {**manifest, "instances": before + ["mug_020"]}, {}) as ds:
        assert ds.manifest["instances"] == before + ["mug_020"]
    assert read_manifest(ds_dir)["instances"] == before + ["mug_020"]
    with GraspDataset.create_or_resume(ds_dir, {**manifest, "instances": before[:1]}, {}):  # fewer: kept
        pass
    assert read_manifest(ds_dir)["instances"] == before + ["mug_020"]


def test_a_run_resumed_by_other_code_says_so_and_the_manifest_lists_it(made, tmp_path, capsys):
    """The manifest keeps the code that made the dataset; resuming with other code (the settings
    the same) goes on, says so once on stderr and lists the new code in ``code_resumed``."""
    from dexfg_framework.versions import code_fingerprint

    ds_dir = tmp_path / "code"
    shutil.copytree(made, ds_dir)
    manifest = read_manifest(ds_dir)
    assert manifest["code"] == code_fingerprint() and len(manifest["code"]) == 16
    with GraspDataset.create_or_resume(ds_dir, manifest, {}):  # the same code: nothing said or written
        pass
    assert "other DexFG code" not in capsys.readouterr().err and read_manifest(ds_dir) == manifest
    (ds_dir / "manifest.json").write_text(json.dumps({**manifest, "code": "0123456789abcdef"}))
    with GraspDataset.create_or_resume(ds_dir, manifest, {}) as ds:
        assert ds.manifest["code_resumed"] == [code_fingerprint()]
    err = capsys.readouterr().err
    assert "other DexFG code" in err and "0123456789abcdef" in err and str(ds_dir) in err
    after = read_manifest(ds_dir)
    assert after["code"] == "0123456789abcdef" and after["code_resumed"] == [code_fingerprint()]
    with GraspDataset.create_or_resume(ds_dir, manifest, {}):  # said once per code
        pass
    assert "other DexFG code" not in capsys.readouterr().err and read_manifest(ds_dir) == after
    assert GraspDataset.open(ds_dir).summary()["code_resumed"] == [code_fingerprint()]
    shown = run_dexfg(["dataset", "show", str(ds_dir)])
    assert shown.returncode == 0 and f"resumed by other code: {code_fingerprint()}" in shown.stdout
    assert "code 0123456789abcdef" in shown.stdout
    # each record names its code; the records written before records kept it count as unknown once
    # other code has resumed the run (they could be either's)
    records = list(GraspDataset.open(ds_dir).records())
    assert all(r["code"] == code_fingerprint() for r in records)
    assert GraspDataset.open(ds_dir).summary()["records_by_code"] == {code_fingerprint(): len(records)}
    assert f"records by code: {code_fingerprint()} {len(records)}" in shown.stdout
