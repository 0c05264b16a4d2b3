"""The plotting protocol, the figure helpers and every figure of the report.

The notebooks' figures are checked by tests/test_notebooks.py with the same
checks (tests/_figure_checks.py).
"""

import inspect
import time
import warnings

import matplotlib

matplotlib.use("Agg")

import _figure_checks
import control
import matplotlib.pyplot as plt
import numpy as np
import pytest
import scipy.signal
from _package import control_result_instances, public_modules

import aircraft_ss
from aircraft_ss import paper_model
from aircraft_ss.algorithms.grids import omega_grid
from aircraft_ss.analysis.freevibration import damped_modes, free_vibration_study
from aircraft_ss.analysis.polezero import ZERO_LIMIT, channel_zeros, pole_zero_map
from aircraft_ss.plotting import MAX_CHANNELS, bode, channel_grid, display_scale, phase_branches, singular_value_plot


@pytest.fixture(scope="module")
def model():
    return paper_model()


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _ride_pairs(model):
    dm = damped_modes(model)
    keep = dm.oscillatory & (dm.frequency_hz >= 0.1) & (dm.frequency_hz <= 40.0)
    return dm.poles[keep], np.asarray(dm.dominant)[keep], dm.frequency_hz[keep]


def _texts(ax):
    out = [t.get_text() for t in ax.texts]
    for child in ax.child_axes:
        out += [t.get_text() for t in child.texts]
    return out


def _assert_labelled_map(cplt, model):
    ax = cplt.axes[0, 0]
    assert _figure_checks.pole_map_problems(cplt.figure) == []
    assert ax.get_xlabel() == "real part σ (rad/s)" and ax.get_ylabel() == "imaginary part ω (rad/s)"
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    texts = _texts(ax)
    poles, dominant, f = _ride_pairs(model)
    for p, d, fn in zip(poles, dominant, f):
        assert x0 <= p.real <= x1 and y0 <= p.imag <= y1, p      # every ride pair in view
        assert f"{d}, {fn:.3g} Hz" in texts, (d, fn)            # and labelled by its mode
    # the grid: natural-frequency arcs labelled in Hz, damping-ratio rays
    assert any(t.endswith(" Hz") and t[:-3].replace(".", "").isdigit() for t in texts)
    assert any(t.startswith("ζ=") for t in texts)


# ---------------------------------------------------------------------------
# pole-zero maps and zeros


def test_readme_pole_zero_example_shows_the_ride_modes(model):
    T = aircraft_ss.runway_to_head(model, 10.0)
    cplt = T.pole_zero_plot()
    assert isinstance(cplt, control.ControlPlot)
    _assert_labelled_map(cplt, model)
    ax = cplt.axes[0, 0]
    # the view is the ride band, not +-3e7 rad/s: the head pole pair fills it
    head = max(_ride_pairs(model)[0], key=lambda p: abs(p))
    assert ax.get_ylim()[1] < 1.5 * head.imag
    legend = [t.get_text() for t in cplt.legend.get_texts()]
    assert any(t.startswith("Pade delay poles (6)") for t in legend)
    assert any(t.startswith("zeros tied to the Pade delay") for t in legend)
    assert any("beyond the view" in t for t in legend)
    # the full map shows the fast tyre poles too, and still no numerically infinite zero
    full = T.pole_zero_plot(full=True).axes[0, 0]
    assert full.get_xlim()[0] < -2000
    assert "all poles and zeros" in full.get_title()
    assert np.abs(T.map.zeros).max() <= ZERO_LIMIT * np.abs(T.map.poles).max()


def test_pade_poles_are_the_delay_blocks_own(model):
    T = aircraft_ss.runway_to_head(model, 10.0)
    pk = np.asarray(T.map.pole_kinds)
    delay = np.sort_complex(T.map.poles[pk == "delay"])
    tau = (7.76 + 1.94) / 10.0
    num, den = control.pade(tau, 6)
    np.testing.assert_allclose(delay, np.sort_complex(np.roots(den)), rtol=1e-6)
    plant = np.sort_complex(model.to_statespace().poles())
    np.testing.assert_allclose(np.sort_complex(T.map.poles[pk == "system"]), plant, rtol=1e-8)


def test_report_pole_map_and_damped_modes_plot(model):
    cplt = damped_modes(model).plot()
    _assert_labelled_map(cplt, model)
    full = damped_modes(model).plot(full=True).axes[0, 0]
    xs = np.concatenate([l.get_xdata() for l in full.lines if l.get_marker() == "x"])
    assert xs.min() == pytest.approx(model.to_statespace().poles().real.min())


def test_channel_zeros_textbook_and_rosenbrock(model, no_slycot):
    # no_slycot: the last check is about python-control's own (SciPy) zeros;
    # with slycot, StateSpace.zeros() calls SLICOT ab08nd instead
    # (s + 2)(s + 5) / (s^3 + 4 s^2 + 6 s + 4): zeros at -2 and -5, relative degree 1
    # (the denominator is (s + 2)(s^2 + 2 s + 2): realised by SciPy's tf2ss, not
    # control.ss(tf), which with slycot installed cancels the pair at -2)
    sys = control.ss(*scipy.signal.tf2ss([1, 7, 10], [1, 4, 6, 4]))
    np.testing.assert_allclose(np.sort(channel_zeros(sys).real), [-5, -2], rtol=1e-9)
    # a chain of masses: force on the first, displacement of the last has no finite zero
    k, m = 1e4, 1.0
    K = k * np.array([[2, -1, 0], [-1, 2, -1], [0, -1, 1]])
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-K / m, np.zeros((3, 3))]])
    B = np.zeros((6, 1))
    B[3] = 1 / m
    C = np.zeros((1, 6))
    C[0, 2] = 1
    assert channel_zeros(control.ss(A, B, C, 0)).size == 0
    # runway to head: every zero kept makes the Rosenbrock matrix singular
    T = aircraft_ss.runway_to_head(model, 10.0)
    s = T.system
    n = s.nstates
    z = channel_zeros(s)
    assert z.size > 10
    rosen = np.block([[s.A, s.B], [s.C, s.D]])
    for zi in z:
        M = rosen - zi * np.block([[np.eye(n), np.zeros((n, 1))], [np.zeros((1, n + 1))]])
        sv = np.linalg.svd(M / np.abs(M).max(axis=1, keepdims=True), compute_uv=False)
        assert sv[-1] < 1e-8 * sv[0], zi
    # and the default limit removes what python-control reports as |z| ~ 3e7
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        raw = s.zeros()
    assert np.abs(raw).max() > 1e6 > np.abs(z).max()
    with pytest.raises(ValueError, match="SISO"):
        channel_zeros(model.to_statespace())


def test_pole_zero_map_labels_each_mode(model):
    pz = pole_zero_map(model.to_statespace(), damped_modes(model))
    assert len(pz.in_band()) == int(sum(1 + o for o, f in zip(damped_modes(model).oscillatory,
                                                              damped_modes(model).frequency_hz)
                                        if 0.1 <= f <= 40.0))
    assert all(lab for lab in pz.pole_labels)


# ---------------------------------------------------------------------------
# Bode plots, phases and MIMO summaries


def test_phase_branches_never_360_apart():
    rng = np.random.default_rng(0)
    base = np.cumsum(rng.normal(0, 40, 500))
    curves = [base + 360 * rng.integers(-3, 4, 500), base + 20 + 360 * rng.integers(-3, 4, 500)]
    a, b = phase_branches(curves)
    # the same angles, only the branch changed ...
    for got, given in ((a, curves[0]), (b, curves[1])):
        np.testing.assert_allclose(np.cos(np.radians(got)), np.cos(np.radians(given)), atol=1e-9)
    # ... the second on the first's branch, so 20 deg apart everywhere
    np.testing.assert_allclose(b - a, 20.0, atol=1e-9)


def test_active_bode_units_phases_and_styles(model):
    from aircraft_ss.active import compare, lqg_design, lqr_design, rough_run, skyhook_design

    cmp = compare(model, [skyhook_design(model), lqr_design(model), lqg_design(model)],
                  [rough_run(model, duration=2.0)])
    cplt = cmp.bode()
    assert _figure_checks.problems([cplt.figure]) == []
    mag, ph = cplt.axes[0, 0], cplt.axes[1, 0]
    assert mag.get_ylabel() == "|y_h_ddot / r| (m/s²/m)"
    assert ph.get_xlabel() == "frequency (Hz)"
    styles = {(l.get_color(), l.get_linestyle()) for l in mag.lines}
    assert len(styles) == 4                                  # LQR and LQG told apart
    assert "y_h_ddot" in cplt.figure._suptitle.get_text() and "head acceleration" in \
        cplt.figure._suptitle.get_text()
    # the phase curves: the true phase of each response, all within 270 deg of passive
    f = np.asarray(ph.lines[0].get_xdata())
    ref = np.asarray(ph.lines[0].get_ydata())
    for line in ph.lines[1:]:
        y = np.asarray(line.get_ydata())
        x = np.asarray(line.get_xdata())
        common, i, j = np.intersect1d(f[np.isfinite(ref)], x[np.isfinite(y)], return_indices=True)
        assert np.all(np.abs(ref[np.isfinite(ref)][i] - y[np.isfinite(y)][j]) <= 270 + 1e-9)


def test_bode_of_a_known_oscillator():
    wn, zeta = 2 * np.pi * 3.0, 0.1
    osc = control.tf([wn ** 2], [1, 2 * zeta * wn, wn ** 2])
    w = omega_grid(0.1, 30.0, 300)
    H = np.asarray(control.frequency_response(osc, w).complex).ravel()
    cplt = bode([(w / (2 * np.pi), H, "oscillator"), (w / (2 * np.pi), -H, "inverted")],
                magnitude_label="|x / x_0| (-)")
    mag, ph = cplt.axes[:, 0]
    np.testing.assert_allclose(mag.lines[0].get_ydata(), np.abs(H))
    p0 = np.asarray(ph.lines[0].get_ydata())
    p1 = np.asarray(ph.lines[1].get_ydata())
    ok = np.isfinite(p0) & np.isfinite(p1)
    assert np.all(np.abs(np.abs(p0[ok] - p1[ok]) - 180) < 1e-6)   # a sign flip is 180 deg
    r = w / wn                                                     # closed form, no wrap
    np.testing.assert_allclose(p0, -np.degrees(np.arctan2(2 * zeta * r, 1 - r ** 2)), atol=1e-9)


def test_frequency_grid_is_the_default_everywhere():
    from aircraft_ss.analysis.transmissibility import DEFAULT_OMEGA

    np.testing.assert_array_equal(DEFAULT_OMEGA, omega_grid())
    f = omega_grid() / (2 * np.pi)
    assert f[0] == pytest.approx(0.1) and f[-1] == pytest.approx(100.0) and f.size == 1000
    with pytest.raises(ValueError, match="f_min < f_max"):
        omega_grid(10.0, 1.0)
    with pytest.raises(ValueError, match="integer >= 2"):
        omega_grid(1.0, 10.0, 1)


def test_mimo_summary_and_channel_warning(model):
    sys = model.to_statespace()
    fr = aircraft_ss.modal_frequency_response(sys, omega_grid(0.5, 20.0, 60))
    assert fr.noutputs * fr.ninputs > MAX_CHANNELS
    # the whole plant: no grid of hundreds of panels, and no warning, but the singular values
    # in one axes, the largest bounding every channel, and a note saying how to get channels
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        t0 = time.perf_counter()
        whole = channel_grid(fr)
        elapsed = time.perf_counter() - t0
    assert whole.axes.shape == (1, 1) and len(whole.figure.axes) == 1
    assert elapsed < 5.0, elapsed                       # a 270-panel grid took tens of seconds
    title = whole.axes[0, 0].get_title()
    assert f"{fr.noutputs * fr.ninputs} channels" in title and "outputs= and inputs=" in title
    top = np.asarray(whole.lines[0, 0][0].get_ydata())
    assert np.all(top >= np.abs(np.asarray(fr.complex)).max(axis=(0, 1)) * (1 - 1e-12))
    plt.close("all")
    grid = channel_grid(fr, outputs=["y_s_ddot", "y_h_ddot"], inputs=["r_n"],
                        units={"y_s_ddot": "(m/s²)/m", "y_h_ddot": "(m/s²)/m"})
    assert grid.axes.shape == (2, 1)
    acc = fr[["y_s_ddot", "y_h_ddot", "y_f_ddot"], ["r_n", "r_l", "r_r"]]
    sv = singular_value_plot(acc, unit="(m/s²)/m")
    top = np.asarray(sv.lines[0, 0][0].get_ydata())
    H = np.abs(np.asarray(acc.complex))
    assert np.all(top >= H.max(axis=(0, 1)) * (1 - 1e-12))   # sigma_max bounds every channel
    with pytest.raises(ValueError, match="unknown output"):
        channel_grid(fr, outputs=["y_q"])


# ---------------------------------------------------------------------------
# time histories and units


def test_display_scale():
    assert display_scale([3.5e-6], "m") == (1e6, "µm")
    assert display_scale([3.6e-4, -1e-5], "m") == (1e6, "µm")
    assert display_scale([2e-3], "m") == (1e3, "mm")
    assert display_scale([0.3], "rad") == (1e3, "mrad")
    assert display_scale([2.0], "m/s²") == (1.0, "m/s²")


def test_free_vibration_scales_and_words(model):
    st = free_vibration_study(model, "y_tn", (0.001, 0.002))
    und, dam = st.peak("y_f", 0.001, False), st.peak("y_f", 0.001, True)
    assert dam / und > 10                        # the paper model's 100x gap
    cplt = st.plot("y_f")
    left, right = cplt.axes[0]
    assert _figure_checks.unit_problems(cplt.figure) == []
    assert "(µm)" in left.get_ylabel()
    # separate scales: each panel's limits fit its own data
    assert left.get_ylim()[1] < 2 * 1e6 * st.peak("y_f", 0.002, False)
    assert right.get_ylim()[1] > 10 * left.get_ylim()[1]
    labels = [l.get_label() for l in left.lines] + [l.get_label() for l in right.lines]
    assert all(l.endswith(", undamped") for l in labels[:2])
    assert all(l.endswith(", damped") for l in labels[2:])
    # data plotted exactly, scaled
    np.testing.assert_allclose(np.abs(left.lines[0].get_ydata()).max(), 1e6 * und)
    # within 10x the panels share one scale
    tyre = st.plot("y_tn").axes[0]
    assert tyre[0].get_shared_y_axes().joined(tyre[0], tyre[1])
    with pytest.raises(ValueError, match="unknown signal"):
        st.plot("y_q")


# ---------------------------------------------------------------------------
# ISO 2631 plots


def test_iso2631_plots_and_third_octaves(model):
    from aircraft_ss import comfort
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.excitation import taxi

    profile = runway.iso8608("C", 300.0, seed=2, spacing=0.02)
    run = taxi(model, profile, 10.0, t=np.arange(0.0, 25.0, 2e-3))
    seat = run.outputs[run.output_labels.index("y_s_ddot")]
    ev = comfort.evaluate(run.time, seat, "Wk", settle=5.0)
    f, un, wt = ev.third_octave()
    # Parseval: the weighted bands add up to a_w (the weighting leaves little outside 0.45-90 Hz)
    assert np.sqrt((wt ** 2).sum()) == pytest.approx(ev.a_w, rel=5e-3)
    assert f[0] == pytest.approx(10 ** -0.3) and f[-1] == pytest.approx(10 ** 1.9)
    # the weighting takes away where |Wk| < 1, far below and far above the 4-8 Hz band
    assert wt[0] < un[0] and wt[-5] < un[-5]
    cplt = ev.plot()
    ax = cplt.axes[0, 0]
    mtvv = [l for l in ax.lines if l.get_marker() == "v"][0]
    assert mtvv.get_ydata()[0] == pytest.approx(ev.mtvv)
    running = np.asarray(ev.running.outputs).ravel()
    assert mtvv.get_xdata()[0] == pytest.approx(ev.running.time[np.argmax(running)])
    spec = ev.plot_spectrum()
    sax = spec.axes[0, 0]
    levels = {round(l.get_ydata()[0], 3) for l in sax.lines if len(l.get_ydata()) == 2}
    assert {lo for lo, _, _ in comfort.COMFORT_SCALE[1:]} <= levels
    assert _figure_checks.problems([cplt.figure, spec.figure]) == []


def test_third_octave_of_a_sine():
    from aircraft_ss.comfort import third_octave_bands

    t = np.arange(0.0, 40.0, 1e-3)
    f, rms = third_octave_bands(t, 2.0 * np.sin(2 * np.pi * 10.0 * t))
    assert f[np.argmax(rms)] == pytest.approx(10.0)
    assert rms.max() == pytest.approx(2.0 / np.sqrt(2), rel=1e-6)
    assert np.sort(rms)[-2] < 1e-6 * rms.max()
    with pytest.raises(ValueError, match="f_range"):
        third_octave_bands(t, t, f_range=(10.0, 1.0))


# ---------------------------------------------------------------------------
# mode shapes, sweeps, sensitivities


def test_fig9_draws_every_dof_with_rotations_at_a_lever_arm(model):
    from aircraft_ss.plotting import lever_arms

    arms = lever_arms(model)
    rot = [b.name for b in model.description.bodies if b.rotational]
    assert set(arms) == set(rot)
    modes = model.modes()
    cplt = modes.plot(lever_arms=arms)
    ax = cplt.axes[0, 0]
    ticks = [t.get_text() for t in ax.get_xticklabels()]
    assert len(ticks) == model.n
    for d in rot:
        assert any(t.startswith(d) and "m" in t for t in ticks)
    # the roll mode's tallest bar is its rotation, drawn as angle x arm
    roll = int(np.argmax([modes.energy_fractions[model.index(rot[-1]), j] for j in range(3)]))
    heights = np.array([b.get_height() for b in ax.patches[roll * model.n:(roll + 1) * model.n]])
    assert np.argmax(np.abs(heights)) == model.index(rot[-1])


def test_sweep_plot_colours_legend_and_dofs(model):
    from aircraft_ss import sweep

    res = sweep(model, {"k_fs": np.linspace(5e3, 120e3, 30)})
    cplt = res.plot()
    ax = cplt.axes[0, 0]
    colours = [tuple(np.round(matplotlib.colors.to_rgba(l.get_color()), 6)) for l in ax.lines]
    styles = {(c, l.get_linestyle()) for c, l in zip(colours, ax.lines)}
    assert len(set(colours)) == len(ax.lines) == model.n and len(styles) == model.n
    labels = [l.get_label() for l in ax.lines]
    assert all(any(f"({d})" in lab for d in model.dofs) for lab in labels)
    # the legend sits beside the axes, not over the curves
    cplt.figure.canvas.draw()
    bbox = cplt.legend.get_window_extent()
    assert bbox.x0 >= ax.get_window_extent().x1 - 1


# ---------------------------------------------------------------------------
# the protocol: every public result class


def _instances(model):
    """One instance of every result class with a plot method, and how to call it."""
    from aircraft_ss import active, comfort
    from aircraft_ss.analysis.polezero import PoleZeroMap
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.model import sensitivity

    t = np.arange(0.0, 10.0, 1e-3)
    cmp = active.compare(model, [active.skyhook_design(model)], [active.rough_run(model, duration=2.0)])
    return {
        "ModalResult": model.modes(),
        "DampedModes": damped_modes(model),
        "ModalTable": active.active_plant(model).modal_table(),
        "FreeVibrationStudy": free_vibration_study(model, "y_tn", (0.001,), duration=0.5),
        "PoleZeroMap": damped_modes(model).pole_zero_map(),
        "Transmissibility": aircraft_ss.seat_to_head(model),
        "ComfortResult": comfort.evaluate(t, np.sin(2 * np.pi * 5 * t), settle=1.0),
        "RandomRunwayResult": aircraft_ss.comfort.random_runway_rms(model, "C", 10.0),
        "SpeedSweepResult": aircraft_ss.comfort.comfort_speed_sweep(model, ("C",), [5.0, 10.0]),
        "Profile": runway.sine(0.01, 2.0, 10.0),
        "ComparisonResult": cmp,
        "SweepResult": aircraft_ss.analysis.sweep(model, {"k_fs": np.linspace(2e4, 6e4, 4)}),
        "PopulationResult": aircraft_ss.analysis.pilot_population(model, 30, seed=1),
        "SensitivityResult": sensitivity.frequency_sensitivities(model),
        **_ground_instances(model),
        **_roughness_instances(model),
        **control_result_instances(model),
        "_unused": PoleZeroMap,
    }


def _roughness_instances(model):
    """The runway-roughness result classes, on a short profile with a gap."""
    import tempfile
    from pathlib import Path

    from aircraft_ss import roughness
    from aircraft_ss.excitation import profiles as runway

    rough = runway.iso8608("C", 120.0, seed=2, spacing=0.05)
    path = Path(tempfile.mkdtemp()) / "p.csv"
    path.write_text("distance,elevation\n" + "".join(
        f"{d:g},{'' if 1000 <= i < 1010 else h}\n" for i, (d, h) in enumerate(zip(rough.distance, rough.height))))
    measured = roughness.read_profile(path)
    a = roughness.assess(rough, speeds=[10.0, 20.0], straightedge_length=3.0, straightedge_limit=0.005)
    return {"MeasuredProfile": measured, "IRIResult": a.iri, "ISO8608Fit": a.fit,
            "StraightedgeResult": a.straightedge, "RunwayResponse": a.response, "Assessment": a}


def _ground_instances(model):
    """The nonlinear-gear result classes, from short runs (a few hundred RK4 steps each)."""
    from aircraft_ss import active
    from aircraft_ss.excitation import profiles as runway
    from aircraft_ss.model.gearlaws import G
    from aircraft_ss.nonlinear import GroundPlant, compare_landings, landing_run, monte_carlo
    from aircraft_ss.nonlinear.closedloop import compare_nonlinear
    from aircraft_ss.nonlinear.droptest import drop_test

    plant = GroundPlant(model)
    law = plant.laws[1]
    rough = [runway.iso8608("C", 20.0, seed=s) for s in (1, 2, 3)]
    cmp = compare_nonlinear(plant, [active.skyhook_design(model)], rough[0], 10.0, 1.0, dt=1e-3)
    return {
        "DropTest": drop_test(law.strut, law.tyre, law.static_load / G, 260.0, 3.0, duration=0.05),
        "GroundRun": landing_run(plant, 2.0, duration=0.1),
        "MonteCarloResult": monte_carlo(plant, rough, 10.0, duration=0.3, batch=2, engine="numpy"),
        "LinearComparison": compare_landings(plant, [0.5, 1.0], duration=0.1),
        "NonlinearComparison": cmp,
        "ClosedLoopRun": cmp.runs[0],
    }


def _draws(cls) -> bool:
    """A result type with a plot function (the result base's one plot path)."""
    from aircraft_ss.results import Result

    if issubclass(cls, Result):
        try:
            cls.plot_function()
        except TypeError:
            return False
        return True
    return callable(getattr(cls, "plot", None))


def _result_classes():
    found = {}
    for mod in public_modules():
        for name, obj in inspect.getmembers(mod, inspect.isclass):
            if obj.__module__ == mod.__name__ and not name.startswith("_") and _draws(obj):
                found[name] = obj
    return found


#: Result types whose plot draws several axes: given a figure, never one axes.
MULTI_AXES = {"FreeVibrationStudy", "PopulationResult"}


def test_every_result_class_plots_into_given_axes_and_returns_a_controlplot(model):
    classes = _result_classes()
    instances = _instances(model)
    missing = set(classes) - set(instances)
    assert not missing, f"result classes without a protocol test: {sorted(missing)}"
    assert len(classes) >= 12
    for name, cls in classes.items():
        obj = instances[name]
        assert isinstance(obj, cls)
        params = inspect.signature(cls.plot).parameters
        assert "ax" in params and "fig" in params, f"{name}.plot takes ax= and fig="
        args = ("y_f",) if name == "FreeVibrationStudy" else ()
        if name not in MULTI_AXES:
            fig, ax = plt.subplots()
            cplt = obj.plot(*args, ax=ax)
            assert isinstance(cplt, control.ControlPlot), name
            assert ax in list(cplt.axes.flat) and cplt.figure is fig, name
            assert _figure_checks.problems([fig]) == [], name
        fig = plt.figure(layout="constrained")
        cplt = obj.plot(*args, fig=fig)
        assert isinstance(cplt, control.ControlPlot), name
        assert cplt.figure is fig and all(a.figure is fig for a in cplt.axes.flat), name
        assert _figure_checks.problems([fig]) == [], name
        # without ax / fig: a new figure, same type
        assert isinstance(obj.plot(*args), control.ControlPlot), name
        plt.close("all")


# ---------------------------------------------------------------------------
# the report's figures


def test_every_report_figure_passes_the_checks(tmp_path, monkeypatch, model):
    from aircraft_ss.reporting import report

    drawn = {}

    def keep(self, name, fig):
        self._check_name(name)
        drawn[name] = fig
        return name

    monkeypatch.setattr(report._Writer, "figure", keep)
    lines = []
    report.write_report(tmp_path / "r", progress=lines.append, workers=1)   # the figures in this process
    assert len(lines) == len(report.SECTIONS)
    assert {"poles.png", "transmissibility.png", "active_bode.png", "fig9_mode_shapes.png",
            "comfort_iso2631.png", "runway_to_head_poles.png"} <= set(drawn)
    problems = _figure_checks.problems(drawn.values())
    assert problems == []
    poles = drawn["poles.png"]
    fake = control.ControlPlot(np.array([[poles.axes[0].lines]], dtype=object),
                               np.array([[poles.axes[0]]]), poles)
    _assert_labelled_map(fake, model)
    # Fig. 9 shows pitch and roll on the full model
    ticks = [t.get_text() for t in drawn["fig9_mode_shapes.png"].axes[0].get_xticklabels()]
    assert len(ticks) == model.n
