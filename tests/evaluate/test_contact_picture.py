"""The contact agreement picture's colours: each object sample coloured by who touches it."""
import importlib.util
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def test_each_sample_is_coloured_by_who_touches_it():
    spec = importlib.util.spec_from_file_location("picture", ROOT / "benchmarks" / "contact_agreement_picture.py")
    picture = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(picture)
    grasp = np.array([True, True, False, False])
    demo = np.array([True, False, True, False])
    col = picture.sample_colours(grasp, demo)
    assert col.shape == (4, 4)
    for i, who in enumerate(["both", "grasp", "demo", "none"]):
        assert tuple(col[i]) == picture.COLOURS[who]
