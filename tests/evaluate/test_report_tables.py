"""The report's tables from per-grasp results: the headline eps is GraspIt!'s L-infinity variant,
and every (method, category) under SR 0.85 gets its failures counted per SR-protocol phase."""
from dexfg_framework.evaluate.report import failure_table, markdown_tables, summarise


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
