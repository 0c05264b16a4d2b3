"""Poles and zeros: zeros of known transfer functions, the antiresonance of a vibration absorber,
delay poles told apart, pole labels from the modes."""

import control
import numpy as np
import pytest

from aircraft_ss.analysis.freevibration import damped_modes
from aircraft_ss.analysis.polezero import PoleZeroMap, channel_zeros, pole_zero_map
from aircraft_ss.model import Model
from aircraft_ss.model.reader import parse_description


def _sorted(z):
    z = np.asarray(z, complex)
    scale = max(np.abs(z).max(initial=0.0), 1.0)
    return z[np.lexsort((np.round(z.imag / scale, 6), np.round(z.real / scale, 6)))]


def test_channel_zeros_are_the_numerator_roots_of_a_transfer_function():
    num = np.polymul([1, 2], [1, 1, 9])                      # zeros -2 and -0.5 +- j sqrt(35)/2
    den = np.polymul(np.polymul([1, 3, 5], [1, 0.4, 100]), [1, 7])
    z = channel_zeros(control.ss(control.tf(num, den)))
    assert z.size == 3                                     # 5 states, relative degree 2
    np.testing.assert_allclose(_sorted(z), _sorted(np.roots(num)), rtol=1e-9)


def test_channel_zeros_ignore_the_realisation_scaling():
    g = control.ss(control.tf([1, 0.5, 400], np.polymul([1, 2, 50], [1, 30, 1e4])))
    T = np.diag([1e-4, 1.0, 1e3, 10.0])
    h = control.ss(np.linalg.solve(T, g.A @ T), np.linalg.solve(T, g.B), g.C @ T, g.D)
    np.testing.assert_allclose(_sorted(channel_zeros(h)), _sorted(np.roots([1, 0.5, 400])), rtol=1e-8)
    with pytest.raises(ValueError, match="SISO"):
        channel_zeros(control.ss(-np.eye(2), np.eye(2), np.eye(2), 0))
    assert channel_zeros(control.ss([], [], [], [[2.0]])).size == 0


def _absorber():
    """A primary mass on the ground, an absorber mass on it; a force on the primary."""
    text = """
[model]
name = "absorber"
[bodies.primary]
mass = "100 kg"
[bodies.absorber]
mass = "5 kg"
[links.ground]
top = "primary"
bottom = "ground:r"
k = "4e5 N/m"
c = "200 N*s/m"
actuator = "push"
[links.tuned]
top = "absorber"
bottom = "primary"
k = "2e4 N/m"
c = "0 N*s/m"
"""
    return Model(parse_description(text))


def test_the_primary_mass_stands_still_at_the_absorbers_own_frequency():
    # receptance primary / force: zeros at +- j sqrt(k2 / m2), the absorber alone on a fixed base
    m = _absorber()
    sys = m.to_statespace()
    ch = sys[sys.output_labels.index("primary"), sys.input_labels.index("push")]
    z = channel_zeros(ch)
    np.testing.assert_allclose(_sorted(z), _sorted([1j * np.sqrt(2e4 / 5), -1j * np.sqrt(2e4 / 5)]),
                               rtol=1e-9, atol=1e-9)


def test_pole_zero_map_poles_labels_and_band():
    m = _absorber()
    sys = m.to_statespace()
    ch = sys[sys.output_labels.index("primary"), sys.input_labels.index("push")]
    pz = pole_zero_map(ch, damped_modes(m))
    assert isinstance(pz, PoleZeroMap)
    np.testing.assert_allclose(_sorted(pz.poles), _sorted(np.linalg.eigvals(ch.A)), rtol=1e-10)
    assert set(pz.pole_kinds) == {"system"} and set(pz.zero_kinds) == {"system"}
    # each pole labelled by its dominant DOF and its natural frequency (Hz)
    for p, label in zip(pz.poles, pz.pole_labels):
        dof, f = label.split(", ")
        assert dof in m.dofs
        assert f == f"{abs(p) / (2 * np.pi):.3g} Hz"
    assert len(pz.in_band((0.1, 100.0))) == 4
    assert len(pz.in_band((20.0, 100.0))) == sum(abs(p) / (2 * np.pi) >= 20 for p in pz.poles)
    # MIMO: poles only
    assert pole_zero_map(sys).zeros.size == 0


def test_delay_poles_and_zeros_are_told_apart():
    # a Pade delay in series with an oscillator: the delay block is driven by the input alone
    num, den = control.pade(0.05, 4)
    d = control.ss(control.tf(num, den))
    wn, z = 2 * np.pi * 2.0, 0.1
    o = control.ss(control.tf([wn ** 2], [1, 2 * z * wn, wn ** 2]))
    A = np.block([[o.A, o.B @ d.C], [np.zeros((4, 2)), d.A]])
    B = np.vstack([o.B @ d.D, d.B])
    C = np.hstack([o.C, o.D @ d.C])
    names = [f"d{i}" for i in range(4)]
    sys = control.ss(A, B, C, o.D @ d.D, states=["x0", "x1", *names])
    pz = pole_zero_map(sys, delay_states=names)
    delay_poles = _sorted(np.roots(den))
    kinds = np.asarray(pz.pole_kinds)
    np.testing.assert_allclose(_sorted(pz.poles[kinds == "delay"]), delay_poles, rtol=1e-8)
    np.testing.assert_allclose(_sorted(pz.poles[kinds == "system"]),
                               _sorted(np.roots([1, 2 * z * wn, wn ** 2])), rtol=1e-10)
    # the zeros are the delay's (right half plane, all pass), and so marked
    assert pz.zeros.size == 4 and set(pz.zero_kinds) == {"delay"}
    np.testing.assert_allclose(_sorted(pz.zeros), _sorted(np.roots(num)), rtol=1e-7)
    assert all(label == "" for label, k in zip(pz.pole_labels, kinds) if k == "delay")
