"""The report's tables from per-grasp results: the headline eps is GraspIt!'s L-infinity variant,
every (method, category) under SR 0.85 gets its failures counted per SR-protocol phase, and a row
made or evaluated by more than one version of the code is named."""
from dexfg_framework.evaluate.report import code_table, failure_table, markdown_tables, summarise


def _row(category, success, phase=None, method="dexfg/allegro"):
    return {"method": method, "category": category, "success": success, "failed_phase": phase,
            "eps_quality": 0.04, "eps_graspit_linf": 0.4, "eps_graspit_l1": 0.05, "q1_dexgraspnet": 0.07}


def test_failures_are_counted_per_phase_for_weak_categories_only():
    rows = ([_row("mug", True)] * 6 + [_row("mug", False, "lift")] * 3 + [_row("mug", False, "shake_ty")]
            + [_row("knife", True)] * 9 + [_row("knife", False, "hold")])
    s = summarise(rows)
    assert s["methods"]["dexfg/allegro"]["categories"]["mug"]["failed_phases"] == {"lift": 3, "shake_ty": 1}
    table = failure_table(s)
    assert "| dexfg/allegro | mug | 10 | 0.60 | 3 | 1 |" in table  # phases in protocol order: lift, shake_ty
    assert table.index("lift") < table.index("shake_ty")
    assert "knife" not in table  # SR 0.90: not under 0.85
    assert failure_table(summarise([_row("knife", True)] * 3)) == ""


def test_the_headline_eps_is_graspit_l_infinity():
    text = markdown_tables(summarise([_row("mug", True)]))
    header = next(line for line in text.splitlines() if line.startswith("| method | grasps |"))
    assert header.split(" | ")[2] == "eps (GraspIt! L-inf)"
    row = next(line for line in text.splitlines() if line.startswith("| dexfg/allegro | 1 |"))
    assert row.split(" | ")[2] == "0.400"


def test_a_row_made_or_evaluated_by_more_than_one_code_is_named():
    one = dict(_row("mug", True), made_by_code="aaaa", eval_code="aaaa")
    mixed = [dict(_row("mug", True, method="dexfg/schunk_svh"), made_by_code=c, eval_code="aaaa")
             for c in ("aaaa", "aaaa", "bbbb")]
    old = dict(_row("mug", True, method="graspit/allegro"), made_by_code=None)  # kept no code
    s = summarise([one, *mixed, old])
    assert s["methods"]["dexfg/schunk_svh"]["code"] == {"made": {"aaaa": 2, "bbbb": 1}, "evaluated": {"aaaa": 3}}
    table = code_table(s)
    assert "**Mixed code**: dexfg/schunk_svh hold" in table
    assert "| dexfg/schunk_svh | `aaaa` 2, `bbbb` 1 | `aaaa` |" in table
    assert "| dexfg/allegro | `aaaa` | `aaaa` |" in table
    assert "| graspit/allegro | `not recorded` | `not recorded` |" in table
    assert "Mixed code" not in code_table(summarise([one])) and code_table(summarise([one])) in markdown_tables(
        summarise([one]))
