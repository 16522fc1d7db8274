"""The evaluation report's name for what made a dataset."""
from dexfg_framework.evaluate.report import method_label


def test_method_label_names_the_settings_that_differ_from_the_paper_pipeline():
    base = {"hand": "allegro", "config": {"planner": "dexfg", "init": "mapping", "refine": True,
                                          "refinement": {"close_deg": 30.0}, "mapping": {"free_finger_weight": 0.2}}}
    assert method_label(base) == "dexfg/allegro"
    wider = {**base, "config": {**base["config"], "refinement": {"close_deg": 45.0}}}
    assert method_label(wider) == "dexfg/allegro close=45deg"
    for older in ({"close_deg": 0.0}, {"mode": "reset"}):  # no closing step, or made before it existed
        assert method_label({**base, "config": {**base["config"], "refinement": older}}) == "dexfg/allegro no-close"
    direct = {**base, "config": {**base["config"], "init": "direct", "refine": False}}
    assert method_label(direct) == "dexfg/allegro init=direct (no refine)"


def test_method_label_names_the_papers_mapping_beside_the_default():
    """A dataset made before the free-finger weight existed (no such field) used the paper's mapping."""
    base = {"hand": "schunk_svh", "config": {"planner": "dexfg", "init": "mapping", "refine": True,
                                             "refinement": {"close_deg": 30.0}, "mapping": {"free_finger_weight": 0.2}}}
    assert method_label(base) == "dexfg/schunk_svh"
    paper = {**base, "config": {**base["config"], "mapping": {"free_finger_weight": 1.0}}}
    assert method_label(paper) == "dexfg/schunk_svh free-finger=1"
    older = {**base, "config": {**base["config"], "mapping": {"a1": 1.0}}}
    assert method_label(older) == "dexfg/schunk_svh free-finger=1"
    direct = {**base, "config": {**base["config"], "init": "direct", "mapping": {}}}
    assert method_label(direct) == "dexfg/schunk_svh init=direct"
