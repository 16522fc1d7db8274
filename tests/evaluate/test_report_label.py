"""The evaluation report's name for what made a dataset."""
from dexfg_framework.evaluate.report import method_label


def test_method_label_names_the_settings_that_differ_from_the_paper_pipeline():
    base = {"hand": "allegro", "config": {"planner": "dexfg", "init": "mapping", "refine": True,
                                          "refinement": {"close_deg": 0.0}}}
    assert method_label(base) == "dexfg/allegro"
    closed = {**base, "config": {**base["config"], "refinement": {"close_deg": 30.0}}}
    assert method_label(closed) == "dexfg/allegro close=30deg"
    direct = {**base, "config": {**base["config"], "init": "direct", "refine": False}}
    assert method_label(direct) == "dexfg/allegro init=direct (no refine)"
