"""The evaluation report's name for what made a dataset."""
from dexfg_framework.evaluate.report import method_label

#: a manifest's config with today's defaults (the paper pipeline's labels name what differs)
DEFAULTS = {"planner": "dexfg", "init": "mapping", "refine": True,
            "refinement": {"close_deg": 30.0}, "mapping": {"free_finger_weight": 0.2}}


def _label(hand: str, **config) -> str:
    """The label of a manifest whose config is DEFAULTS with ``config``'s entries replaced."""
    return method_label({"hand": hand, "config": {**DEFAULTS, **config}})


def test_method_label_names_the_settings_that_differ_from_the_paper_pipeline():
    assert _label("allegro") == "dexfg/allegro"
    assert _label("allegro", refinement={"close_deg": 45.0}) == "dexfg/allegro close=45deg"
    for older in ({"close_deg": 0.0}, {"mode": "reset"}):  # no closing step, or made before it existed
        assert _label("allegro", refinement=older) == "dexfg/allegro no-close"
    assert _label("allegro", init="direct", refine=False) == "dexfg/allegro init=direct (no refine)"


def test_method_label_names_the_papers_mapping_beside_the_default():
    """A dataset made before the free-finger weight existed (no such field) used the paper's mapping."""
    assert _label("schunk_svh") == "dexfg/schunk_svh"
    assert _label("schunk_svh", mapping={"free_finger_weight": 1.0}) == "dexfg/schunk_svh free-finger=1"
    assert _label("schunk_svh", mapping={"a1": 1.0}) == "dexfg/schunk_svh free-finger=1"
    assert _label("schunk_svh", init="direct", mapping={}) == "dexfg/schunk_svh init=direct"


def test_method_label_names_the_surface_coverage_term_when_it_is_on():
    """Two rows that differ only in the optional term (off by default) get two labels."""
    on = {"optim": {"weights": {"surface_coverage": 30.0, "coverage_margin": 0.1}}, "refine": False}
    assert _label("allegro", **on) == "dexfg/allegro surface-coverage=30 (no refine)"
    both = {"optim": {"weights": {"surface_coverage": 30.0, "coverage": 30.0}}, "refine": False}
    assert _label("schunk_svh", **both) == "dexfg/schunk_svh surface-coverage=30 (no refine)"
    # a category's own coverage weight for one hand (the SVH's mug) keeps the row's label
    assert _label("schunk_svh", optim={"weights": {"coverage": 30.0}}) == "dexfg/schunk_svh"
    assert _label("allegro", optim={"weights": {"surface_coverage": 0.0}}) == "dexfg/allegro"


def test_method_label_names_the_self_penetration_weight_and_the_refinements_tolerance():
    """Rows that differ only in L_SP's weight or in the penetration the refinement leaves get their
    own labels (the report merges datasets by label)."""
    spill = {"surface_coverage": 60.0, "spill": 2.0}
    assert _label("allegro", optim={"weights": {**spill, "lambda7": 20.0}}, refine=False) == (
        "dexfg/allegro surface-coverage=60 spill=2 self-pen=20 (no refine)")
    assert _label("allegro", optim={"weights": {"lambda7": 0.0}}) == "dexfg/allegro -L_SP"
    assert _label("allegro", optim={"weights": {"lambda7": 1.0}}) == "dexfg/allegro"
    tolerant = {"close_deg": 30.0, "penetration_tolerance": 0.003}
    assert _label("allegro", refinement=tolerant) == "dexfg/allegro tolerance=3mm"
    assert _label("allegro", refinement={**tolerant, "penetration_tolerance": 0.0}) == "dexfg/allegro"
    assert _label("allegro", refinement={**tolerant, "reopen_untouched": True}) == (
        "dexfg/allegro tolerance=3mm reopen-untouched")


def test_method_label_names_a_wider_search():
    """More seeds or steps than the default 5 x 200 make another row."""
    assert _label("allegro", optim={"seeds": 10, "steps": 400}) == "dexfg/allegro seeds=10 steps=400"
    assert _label("allegro", optim={"seeds": 5, "steps": 200}) == "dexfg/allegro"
    assert _label("allegro", planner="graspit", optim={"steps": 50}, refine=False) == "graspit/allegro (no refine)"
