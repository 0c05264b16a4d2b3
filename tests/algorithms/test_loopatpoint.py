"""Loop at a point (aircraft_ss.algorithms.loopatpoint): the loop broken at one signal."""

import control
import numpy as np
import pytest

from aircraft_ss.algorithms.loopatpoint import classical_margins, loop_at_a_point
from aircraft_ss.algorithms.margins import loop_transfer


def test_classical_margins_match_python_control():
    P = control.ss(control.tf([2.0], [1, 3, 3, 1]), inputs="u", outputs="y")
    K = control.ss(control.tf([1.0, 0.5], [1.0, 0.0]), inputs="y", outputs="u")
    L = loop_transfer(P, K)
    cm = classical_margins(L)
    gm, pm, _, wg, wp, _ = control.stability_margins(control.series(P, K))
    assert cm.gain_margin[0] == pytest.approx(gm, rel=1e-6)
    assert cm.phase_margin[0] == pytest.approx(pm, rel=1e-6)
    assert cm.gain_crossover[0] == pytest.approx(wg, rel=1e-6)
    assert cm.phase_crossover[0] == pytest.approx(wp, rel=1e-6)


def test_loop_at_a_point_gives_sensitivity_diagonal():
    A = np.array([[-1.0, 0.5], [0.2, -3.0]])
    B = np.array([[1.0, 2.0], [0.5, 1.0]])
    C = np.array([[2.0, 0.0], [1.0, 1.0]])
    L = control.ss(A, B, C, 0.0, inputs=["a", "b"], outputs=["a", "b"])
    for w in (0.1, 1.0, 7.0):
        S = np.linalg.inv(np.eye(2) + L(1j * w))
        for i, name in enumerate("ab"):
            Li = loop_at_a_point(L, name)(1j * w)
            assert 1 / (1 + Li) == pytest.approx(S[i, i], rel=1e-10)
    with pytest.raises(ValueError, match="unknown channel 'c'"):
        loop_at_a_point(L, "c")
