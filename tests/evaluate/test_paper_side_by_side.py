"""The paper benchmark's side-by-side tables: ours / the paper's in every cell, and the list of the
cells where ours is worse, in each metric's own direction (higher SR, eps, precision, recall are
better; lower rotation distance and penetration)."""
import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("run_paper_benchmark", ROOT / "benchmarks" / "run_paper_benchmark.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _method(sr_by_category: dict, **metrics) -> dict:
    base = dict.fromkeys(["eps_graspit_linf", "hand_rotation_distance", "precision", "recall", "penetration_depth_cm",
                          "penetration_volume_cm3", "self_penetration_depth_cm", "self_penetration_volume_cm3"], 0.0)
    base.update(metrics)
    sr = list(sr_by_category.values())
    return {"categories": {c: {"success_rate": v} for c, v in sr_by_category.items()},
            "success_rate": sum(sr) / len(sr), **base}


def test_cells_hold_ours_and_the_papers_and_the_worse_ones_are_listed(bench):
    summary = {"categories": {"mug": {}, "pen": {}},
               "methods": {"dexfg/allegro": _method({"mug": 0.9, "pen": 0.5}, precision=0.8, recall=0.4,
                                                    penetration_depth_cm=1.5, hand_rotation_distance=0.1,
                                                    eps_graspit_linf=0.6, self_penetration_depth_cm=0.3)}}
    text, worse = bench.paper_side_by_side(summary, {"dexfg_allegro": "dexfg/allegro"})
    # the paper's Allegro row: mug 0.60, pen 0.65, average 0.71; Table VI precision 0.702, recall 0.855
    assert "| dexfg_allegro | 0.90 / 0.6 | 0.50 / 0.65 | **0.700 / 0.71** |" in text
    assert "0.800 / 0.702" in text and "0.400 / 0.855" in text
    assert set(worse) == {"dexfg_allegro SR pen: 0.50 < 0.65", "dexfg_allegro SR average: 0.700 < 0.71",
                          "dexfg_allegro recall: 0.400 < 0.855", "dexfg_allegro pen. depth (cm): 1.50 > 0.94",
                          "dexfg_allegro self-pen. depth (cm): 0.30 > 0.25"}


def test_rows_the_paper_does_not_have_or_the_run_did_not_make_are_left_out(bench):
    summary = {"categories": {"mug": {}}, "methods": {"dexfg/allegro init=mean": _method({"mug": 0.1})}}
    text, worse = bench.paper_side_by_side(summary, {"init_mean_allegro": "dexfg/allegro init=mean"})
    assert "init_mean_allegro" not in text and worse == []


def test_the_init_table_has_a_row_per_init_the_run_made(bench):
    summary = {"categories": {"mug": {}, "pen": {}},
               "methods": {"dexfg/allegro": dict(_method({"mug": 0.7, "pen": 0.9}), object_displacement_median=0.5),
                           "dexfg/allegro init=direct": dict(_method({"mug": 0.8, "pen": 0.3}),
                                                             object_displacement_median=None)}}
    text = bench.init_table(summary, {"dexfg_allegro": "dexfg/allegro", "init_direct_allegro": "dexfg/allegro init=direct"})
    assert "| mapping (the paper's) | 0.70 | 0.90 | **0.800** | 0.50 |" in text
    assert "| direct joint mapping | 0.80 | 0.30 | **0.550** | - |" in text
    assert bench.init_table(summary, {"dexfg_allegro": "dexfg/allegro"}) == ""


def test_the_contact_consistency_table_sets_each_row_beside_the_papers_synthesis(bench):
    """Per category precision / recall beside the paper's KLC+APL figures, the mean over the
    categories the run has, and the cells below the paper listed; nothing without such a row."""
    cats = {"mug": {"precision": 0.70, "recall": 0.70}, "pen": {"precision": 0.70, "recall": 0.90}}
    summary = {"categories": {"mug": {}, "pen": {}},
               "methods": {"dexfg/allegro (no refine)": {"categories": cats}}}
    text, worse = bench.contact_consistency_table(summary, {"ablation_none": "dexfg/allegro (no refine)"})
    # the paper: mug 0.689 / 0.765, pen 0.764 / 0.874; their mean 0.7265 / 0.8195
    assert "| the paper, KLC+APL (before refinement) | 0.689 / 0.765 | 0.764 / 0.874 | 0.726 / 0.820 |" in text
    assert "| ablation_none | 0.700 / 0.700 | 0.700 / 0.900 | **0.700 / 0.800** |" in text
    assert set(worse) == {"ablation_none recall mug (contact table): 0.700 < 0.765",
                          "ablation_none precision pen (contact table): 0.700 < 0.764"}
    assert bench.contact_consistency_table(summary, {"init_mean_allegro": "dexfg/allegro"}) == ("", [])


def test_a_row_with_weights_by_category_uses_each_categorys_own_and_is_one_method(bench, tmp_path):
    """The per-category rows: a category listed in the row's ``weights_by_category`` gets its own
    weights over the row's, the others the row's; the category's category.yaml weights stay under
    both; and every category's dataset label maps to one row label, so the row is one method."""
    row = "functional_bycat_unrefined_allegro"
    by_category = bench.ROWS[row][4]["weights_by_category"]
    assert by_category, "the row has no per-category weights"
    listed = sorted(by_category)[0]
    unlisted = next(c for c in bench.CATEGORIES if c not in by_category)
    own, other = bench._row_config(row, listed).optim.weights, bench._row_config(row, unlisted).optim.weights
    for name, weight in by_category[listed].items():
        assert getattr(own, name) == weight != bench.FUNCTIONAL["allegro"][name]
        assert getattr(other, name) == bench.FUNCTIONAL["allegro"][name]
    assert bench._row_config(row, "pen").optim.weights.lambda3 == 20.0  # pen's category.yaml

    for category in (listed, unlisted):
        folder = tmp_path / row / category
        folder.mkdir(parents=True)
        config = bench._row_config(row, category).as_dict()
        (folder / "manifest.json").write_text(json.dumps({"hand": "allegro", "config": config}))
    relabel = bench._row_relabels(tmp_path, [row, "functional_unrefined_allegro"])
    assert len(relabel) == 2 and len(set(relabel.values())) == 1
    label = next(iter(relabel.values()))
    assert label.endswith("spill=3 self-pen=20 seeds=10 steps=400 weights-by-category (no refine)"), label
