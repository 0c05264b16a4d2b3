"""Robust re-tuning over a parameter box (aircraft_ss.active.retune)."""

import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.active import lqr_design
from aircraft_ss.active.retune import compare_robustness, robust_lqr
from aircraft_ss.active.uncertainty import parameter_box, robustness_study


@pytest.fixture(scope="module")
def nominal():
    return paper_model()


def test_robust_retune_is_no_worse_at_the_vertices(nominal):
    box = parameter_box(nominal, {"k_fs": (25e3, 45e3), "strut_c": (0.7, 1.3, ("c_ll", "c_lr", "c_ln"))})
    base = robustness_study(lqr_design(nominal), box, levels=None)
    rob = robust_lqr(nominal, box, tune=("seat", "stroke"), maxiter=12, n_freq=400)
    again = robustness_study(rob, box, levels=None)
    assert again.stable.all()
    # the re-tune minimises the worst vertex, starting from the nominal weights
    assert np.nanmax(again.a_w) <= np.nanmax(base.a_w) * (1 + 1e-3)
    text = compare_robustness([base, again])
    assert "lqr_robust" in text and "worst a_w" in text
