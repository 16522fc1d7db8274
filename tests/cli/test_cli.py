"""The ``dexfg hands`` commands, run as a user runs them (exit codes, output, no tracebacks): in this
process through ``support.run_dexfg``, and once in a fresh interpreter (``python -m``)."""
from __future__ import annotations

import json
import subprocess

from support import BUILTIN_HANDS, DEXFG, EXPECTED_DOF_DOA, run_dexfg


def run(*args):
    return run_dexfg(args)


def test_hands_list_json_has_the_promised_fields():
    r = run("hands", "list", "--json")
    assert r.returncode == 0, r.stderr
    rows = {row["name"]: row for row in json.loads(r.stdout)}
    assert set(BUILTIN_HANDS) <= set(rows)
    for name in BUILTIN_HANDS:
        row = rows[name]
        assert {"name", "dof", "doa", "fingers", "segments", "anchors", "source"} <= set(row)
        assert (row["dof"], row["doa"]) == EXPECTED_DOF_DOA[name]
        assert row["source"] == "builtin"
    assert len(rows["human"]["anchors"]) == 41 and len(rows["human"]["segments"]) == 17
    assert rows["allegro"]["fingers"] == ["thumb", "index", "middle", "ring"]


def test_hands_list_table():
    r = run("hands", "list")
    assert r.returncode == 0
    assert r.stdout.splitlines()[0].split()[:3] == ["name", "DoF", "DoA"]


def test_hands_show_json_and_text():
    r = run("hands", "show", "schunk_svh", "--json")
    info = json.loads(r.stdout)
    assert (info["dof"], info["doa"]) == (20, 9)
    assert len(info["couplings"]) == 11
    assert len(info["spec_hash"]) == 64
    txt = run("hands", "show", "barrett")
    assert txt.returncode == 0 and "coupled joints:" in txt.stdout and "finger rules: drop" in txt.stdout


def test_unknown_hand_suggests_and_exits_2():
    # a real process: the user's error is a message and exit code 2, not a traceback
    r = subprocess.run(DEXFG + ["hands", "show", "shadw"], capture_output=True, text=True, check=False)
    assert r.returncode == 2
    assert "no hand 'shadw'" in r.stderr and "Did you mean 'shadow'?" in r.stderr
    assert "Traceback" not in r.stderr


def test_render_writes_a_png(tmp_path):
    out = tmp_path / "allegro.png"
    r = run("hands", "render", "allegro", "--out", str(out), "--pose", "closed")
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(tmp_path.glob("*.tmp.png"))  # written atomically
    bad = run("hands", "render", "allegro", "--out", str(tmp_path / "a.png"), "--pose", "fist")
    assert bad.returncode == 2 and "no pose 'fist'" in bad.stderr
