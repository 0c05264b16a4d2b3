"""Transmissibility to the pilot's head: two routes that must agree, limits, peaks."""

import matplotlib

matplotlib.use("Agg")

import control
import matplotlib.pyplot as plt
import numpy as np
import pytest

from aircraft_ss import paper_model
from aircraft_ss.algorithms.peaks import Peak
from aircraft_ss.analysis.transmissibility import find_peaks, floor_to_head, runway_to_head, seat_to_head
from aircraft_ss.excitation import runway_frequency_response, runway_geometry

OMEGA = 2 * np.pi * np.logspace(-1, 1.7, 600)


@pytest.fixture(scope="module")
def full():
    return paper_model()


@pytest.fixture(scope="module")
def pilot():
    return paper_model("pilot")


def values(T):
    return np.asarray(T.response.complex).reshape(-1)


def test_floor_to_head_full_equals_pilot_on_moving_floor(full, pilot):
    """Full-model ratio y_h''/floor'' == pilot variant's transfer function y_h/floor."""
    a, b = floor_to_head(full, OMEGA), floor_to_head(pilot, OMEGA)
    np.testing.assert_allclose(values(a), values(b), rtol=1e-9)
    assert a.system is None and b.system is not None
    assert a.response.input_labels == ["floor_ddot"] and a.response.output_labels == ["y_h_ddot"]


def test_seat_to_head_full_equals_pilot(full, pilot):
    np.testing.assert_allclose(values(seat_to_head(full, OMEGA)), values(seat_to_head(pilot, OMEGA)), rtol=1e-9)


def test_ratio_independent_of_excitation(full):
    """The pilot is driven through the floor only: the ratio is the same for each tyre's input."""
    plant = full.to_statespace()
    H = np.asarray(control.frequency_response(plant[:, [0, 1, 2]], OMEGA).complex)
    out = plant.output_labels
    for num, den, func in (("y_h_ddot", "floor_ddot", floor_to_head), ("y_h_ddot", "y_s_ddot", seat_to_head)):
        ratios = H[out.index(num)] / H[out.index(den)]
        np.testing.assert_allclose(ratios[1], ratios[0], rtol=1e-8)
        np.testing.assert_allclose(values(func(full, OMEGA)), ratios[0], rtol=1e-8)


def test_low_frequency_limit_is_one(full, pilot):
    w = [1e-3, 1e-2]
    for T in (seat_to_head(full, w), floor_to_head(full, w), floor_to_head(pilot, w)):
        np.testing.assert_allclose(values(T), 1.0, atol=1e-5)


def test_pilot_system_is_the_plant_channel(pilot):
    T = floor_to_head(pilot, OMEGA)
    plant = pilot.to_statespace()
    np.testing.assert_allclose(np.sort_complex(T.system.poles()), np.sort_complex(np.linalg.eigvals(plant.A)))
    direct = np.asarray(control.frequency_response(T.system, OMEGA).complex).reshape(-1)
    np.testing.assert_allclose(values(T), direct, rtol=1e-9)
    assert T.system.input_labels == ["floor"] and T.system.output_labels == ["y_h"]


def test_peaks_are_maxima(full, pilot):
    for T in (seat_to_head(pilot), floor_to_head(full)):
        (peak,) = T.peaks
        fine = 2 * np.pi * np.linspace(0.9, 1.1, 20001) * peak.frequency_hz
        ref = seat_to_head(pilot, fine) if T.name == "seat-to-head" else floor_to_head(full, fine)
        m = np.abs(values(ref))
        assert peak.gain == pytest.approx(m.max(), rel=1e-5)
        assert peak.frequency_hz == pytest.approx(fine[m.argmax()] / (2 * np.pi), rel=1e-4)


def test_find_peaks_single_dof_closed_form():
    """Base-excited oscillator: T = sqrt(1 + (2 z r)^2) / sqrt((1 - r^2)^2 + (2 z r)^2)."""
    wn, zeta = 2 * np.pi * 3.0, 0.15
    sys = control.ss([[0, 1], [-wn**2, -2 * zeta * wn]], [[0], [1]],
                     [[wn**2, 2 * zeta * wn]], [[0]])         # base motion -> mass motion
    (peak,) = find_peaks(control.frequency_response(sys, 2 * np.pi * np.logspace(-1, 2, 800)))
    r = np.sqrt(np.sqrt(1 + 8 * zeta**2) - 1) / (2 * zeta)
    gain = np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r**2) ** 2 + (2 * zeta * r) ** 2))
    assert peak.frequency_hz == pytest.approx(3.0 * r, rel=1e-4)
    assert peak.gain == pytest.approx(gain, rel=1e-5)


def test_find_peaks_filters():
    w = np.linspace(1, 100, 2000)
    two = control.tf([1], [1, 0.2, 100]) + control.tf([0.01], [1, 1, 2500])
    fr = control.frequency_response(two, w)
    assert len(find_peaks(fr, min_fraction=0.0)) == 2
    assert len(find_peaks(fr)) == 1                 # the second is below 10 % of the first
    with pytest.raises(ValueError, match="SISO"):
        find_peaks(control.frequency_response(control.ss(np.eye(2) * -1, np.eye(2), np.eye(2), 0), w))
    with pytest.raises(ValueError, match="prominence"):
        find_peaks(fr, prominence=1.0)
    with pytest.raises(ValueError, match="FrequencyResponseData"):
        find_peaks(np.ones(3))


@pytest.mark.parametrize("speed", [20.0, 40.0])
def test_runway_to_head(full, speed):
    T = runway_to_head(full, speed, OMEGA)
    H = runway_frequency_response(full, OMEGA, speed)
    np.testing.assert_array_equal(values(T), np.asarray(H.complex)[H.output_labels.index("y_h_ddot"), 0])
    assert T.units == "(m/s^2)/m"
    # the wheelbase delay makes a comb: resonance peaks V / (l_n + l_t) apart above the body modes
    comb = speed / runway_geometry(full).wheelbase
    f = np.array([p.frequency_hz for p in find_peaks(T.response, min_fraction=0.0)])
    f = f[f > 8.0]
    assert np.median(np.diff(f)) == pytest.approx(comb, rel=0.1)
    # its Pade system agrees within the stated band w tau < 5.9
    tau = 1 / comb
    w = OMEGA[OMEGA * tau < 5.9]
    approx = np.asarray(control.frequency_response(T.system, w).complex).reshape(-1)
    exact = values(T)[: w.size]
    assert np.all(np.abs(approx - exact) <= 2e-3 * np.abs(exact).max())


def test_plots(full, pilot):
    T = floor_to_head(pilot)
    cp = T.plot()
    assert isinstance(cp, control.ControlPlot)
    assert "Hz" in cp.axes[-1, 0].get_xlabel()
    pz = T.pole_zero_plot()
    assert isinstance(pz, control.ControlPlot)
    pz2 = runway_to_head(full, 30.0).pole_zero_plot()
    assert isinstance(pz2, control.ControlPlot)
    with pytest.raises(ValueError, match="ratio"):
        seat_to_head(full).pole_zero_plot()
    plt.close("all")


def test_str(full):
    text = str(floor_to_head(full))
    assert "floor-to-head" in text and "Hz" in text
    assert str(Peak(2.5, 2.0)) == "2.500 Hz: 2"
    assert "no peak" in str(floor_to_head(full, [1e-3, 1e-2, 1e-1]))


def test_errors(full):
    aircraft = paper_model("aircraft")
    with pytest.raises(ValueError, match="floor-to-head: the 'aircraft' variant has no occupant"):
        floor_to_head(aircraft)
    with pytest.raises(ValueError, match="seat-to-head: the 'aircraft' variant has no occupant"):
        seat_to_head(aircraft)
    with pytest.raises(ValueError, match="no occupant 'copilot'; the model has pilot"):
        seat_to_head(full, occupant="copilot")
    with pytest.raises(ValueError, match="no occupant 'copilot'"):
        runway_to_head(full, 10.0, occupant="copilot")
    with pytest.raises(ValueError, match="speed"):
        runway_to_head(full, 0.0)
    with pytest.raises(ValueError, match="runway"):
        runway_to_head(paper_model("pilot"), 10.0)
    with pytest.raises(ValueError, match="omega"):
        seat_to_head(full, [-1.0])


def test_carried_bodies_and_the_seat_as_only_support(full):
    from aircraft_ss.analysis.transmissibility import carried_bodies
    assert carried_bodies(full, "y_s", "y_h") == ("y_p", "y_l", "y_u", "y_h")
    # the pelvis as base: what it carries above it
    assert set(carried_bodies(full, "y_p", "y_h")) <= {"y_l", "y_u", "y_h"}
    with pytest.raises(ValueError, match="not carried by the seat 'y_s' alone"):
        carried_bodies(full, "y_s", "y_f")
    with pytest.raises(ValueError, match="is the seat itself"):
        carried_bodies(full, "y_s", "y_s")


def test_base_transmissibility_single_dof_closed_form():
    """Mass m on a spring k and damper c over a moving base: (k + j w c) / (k - w^2 m + j w c)."""
    from aircraft_ss.analysis.transmissibility import base_transmissibility
    m, k, c = 2.0, 8e3, 40.0
    M = np.diag([1.0, m])
    K = np.array([[k, -k], [-k, k]])
    C = np.array([[c, -c], [-c, c]])
    w = np.linspace(0.0, 200.0, 401)
    H = base_transmissibility(np.stack([M, M]), np.stack([C, C]), np.stack([K, 2 * K]), 0, [1], 1, w)
    np.testing.assert_allclose(H[0], (k + 1j * w * c) / (k - w ** 2 * m + 1j * w * c), rtol=1e-12)
    np.testing.assert_allclose(H[1], (2 * k + 1j * w * c) / (2 * k - w ** 2 * m + 1j * w * c), rtol=1e-12)
