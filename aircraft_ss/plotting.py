"""The plotting protocol: axes, labels with units, Bode and pole-zero drawing, returning ``control.ControlPlot``."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ._checks import flag
from .algorithms.grids import RIDE_BAND_HZ

__all__ = ['MAX_CHANNELS', 'STYLES', 'bode', 'channel_grid', 'control_plot', 'display_scale', 'draw_pole_zero_map',
           'lever_arms', 'new_axes', 'phase_branches', 'signal_label', 'signal_unit', 'singular_value_plot']

#: Above this many channels a Bode grid warns and suggests a summary.
MAX_CHANNELS = 36

#: Line styles that keep overlapping curves apart: (colour, dashes, marker).
STYLES = (("C0", "-", None), ("C1", "--", None), ("C2", "-.", None), ("C3", ":", None),
          ("C4", "-", "o"), ("C5", "--", "s"), ("C6", "-.", "^"), ("C7", ":", "v"),
          ("C8", "-", "D"), ("C9", "--", "x"), ("k", "-.", "+"), ("0.5", ":", "*"))


def control_plot(lines, axes, figure=None, legend=None):
    """Wrap artists in a :class:`control.ControlPlot` (the package's return type).

    Parameters
    ----------
    lines : list of list of artists, or ndarray of lists
        One list of artists per axes (same shape as ``axes``).
    axes : Axes or array of Axes
        The axes drawn in.
    figure : matplotlib.figure.Figure, optional
        Default the figure of the first axes.
    legend : Legend or array of Legend, optional

    Returns
    -------
    control.ControlPlot
    """
    import control

    axes = np.atleast_2d(np.asarray(axes, dtype=object))
    arr = np.empty(axes.shape, dtype=object)
    flat = list(lines) if not isinstance(lines, np.ndarray) else list(lines.ravel())
    if len(flat) != arr.size:
        raise ValueError(f"control_plot: {len(flat)} lists of lines for {arr.size} axes")
    for k, idx in enumerate(np.ndindex(arr.shape)):
        arr[idx] = list(flat[k])
    figure = axes.flat[0].figure if figure is None else figure
    return control.ControlPlot(arr, axes, figure, legend=legend)


def new_axes(ax=None, **subplots):
    """The axes to draw in: ``ax`` itself, or one new figure's single axes.

    Parameters
    ----------
    ax : matplotlib.axes.Axes, optional
    **subplots
        Passed to :func:`matplotlib.pyplot.subplots` for a new figure.

    Returns
    -------
    matplotlib.axes.Axes
    """
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    subplots.setdefault("layout", "constrained")
    return plt.subplots(**subplots)[1]


def _dof_of(model, name: str):
    for suffix in ("_ddot", "_dot", ""):
        if name.endswith(suffix) and name[: len(name) - len(suffix)] in model.dofs:
            return name[: len(name) - len(suffix)], suffix
    return None, None


def signal_unit(model, name: str) -> str:
    """SI unit of a plant signal, asked of the model (rotation or translation).

    Parameters
    ----------
    model : Model
    name : str
        A signal name: a DOF, ``<dof>_dot``, ``<dof>_ddot``, a runway input
        (m), an actuator force (N), or another output (by its suffix:
        ``_ddot`` m/s^2, ``_dot`` m/s, otherwise a displacement in m).

    Returns
    -------
    str
        ``"m"``, ``"m/s"``, ``"m/s²"``, ``"rad"``, ``"rad/s"``, ``"rad/s²"`` or ``"N"``.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> m = paper_model()
    >>> signal_unit(m, m.dofs[4] + "_ddot"), signal_unit(m, m.actuators[0])
    ('rad/s²', 'N')
    """
    dof, suffix = _dof_of(model, name)
    if dof is not None:
        body = next(b for b in model.description.bodies if b.name == dof)
        base = "rad" if body.rotational else "m"
        return base + {"": "", "_dot": "/s", "_ddot": "/s²"}[suffix]
    if name in tuple(getattr(model, "actuators", ())):
        return "N"
    if name.endswith("_ddot"):
        return "m/s²"
    if name.endswith("_dot"):
        return "m/s"
    return "m"


def lever_arms(model) -> dict:
    """For each rotational DOF, its longest lever arm to a fuselage point.

    Parameters
    ----------
    model : Model

    Returns
    -------
    dict of str to (float, str)
        DOF -> (arm in m, point name): the point whose vertical motion per
        radian of that rotation is largest, as ``Model.point_vector`` gives
        it. Used to draw a rotation as a vertical motion (m) beside the
        translations.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> arms = lever_arms(paper_model())
    >>> sorted((round(a, 2), p) for a, p in arms.values())
    [(1.5, 'left gear mount'), (7.76, 'nose gear mount')]
    """
    out = {}
    rot = [b.name for b in model.description.bodies if b.rotational and b.name in model.dofs]
    for dof in rot:
        j = model.dofs.index(dof)
        best = max(((abs(float(model.point_vector(pt)[j])), pt) for pt in model.points),
                   default=(0.0, ""), key=lambda item: item[0])
        if best[0] > 0:
            out[dof] = (best[0], best[1].replace("_", " "))
    return out


def signal_label(model, name: str) -> str:
    """A signal in words with its code name in brackets, e.g. ``"head acceleration [y_h_ddot]"``.

    Parameters
    ----------
    model : Model
    name : str
        A signal name (see :func:`signal_unit`).

    Returns
    -------
    str
    """
    dof, suffix = _dof_of(model, name)
    if dof is not None:
        what = model.labels[model.dofs.index(dof)]
        kind = {"": "displacement", "_dot": "velocity", "_ddot": "acceleration"}[suffix]
        body = next(b for b in model.description.bodies if b.name == dof)
        if body.rotational:
            kind = {"": "angle", "_dot": "rate", "_ddot": "angular acceleration"}[suffix]
        return f"{what} {kind} [{name}]"
    if name in tuple(getattr(model, "actuators", ())):
        return f"gear force [{name}]"
    if name in tuple(getattr(model, "ground_inputs", ())) or name == "r":
        return f"runway height [{name}]"
    return name


_PREFIXES = ((1.0, ""), (1e-3, "m"), (1e-6, "µ"), (1e-9, "n"))


def display_scale(values, unit: str) -> tuple[float, str]:
    """A readable unit for data given in SI: mm or micrometres for m, mrad for rad.

    Parameters
    ----------
    values : array_like
        Data in ``unit`` (SI).
    unit : str
        ``"m"``, ``"rad"`` or any other unit (returned unchanged).

    Returns
    -------
    factor : float
        Multiply the data by this to plot it in the returned unit.
    unit : str
        ``"m"``, ``"mm"``, ``"µm"``, ``"nm"`` (or the rad equivalents), the
        largest whose reading of ``max|values|`` is at least 1.

    Examples
    --------
    >>> display_scale([3.5e-6, -1e-6], "m")
    (1000000.0, 'µm')
    >>> display_scale([0.02], "rad")
    (1000.0, 'mrad')
    """
    if unit not in ("m", "rad"):
        return 1.0, unit
    peak = float(np.nanmax(np.abs(np.asarray(values, dtype=float)))) if np.size(values) else 0.0
    for scale, prefix in _PREFIXES:
        if peak >= scale or scale == _PREFIXES[-1][0]:
            return 1.0 / scale, prefix + unit
    return 1.0, unit  # pragma: no cover


def phase_branches(phases_deg: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Phases of several curves of one figure on consistent branches.

    Parameters
    ----------
    phases_deg : sequence of ndarray
        Phases (deg) of each curve on the same frequencies, any branch.

    Returns
    -------
    list of ndarray
        The first curve wrapped into one 360 deg window, ``(c - 180, c + 180]``
        with the centre ``c`` (0 first, then -90, -180, 90, ... deg) that
        wraps it the fewest times; every other curve unwrapped and kept, point
        by point, on a branch within 270 deg of the first (changing branch
        only where it would leave that band), so no two curves ever differ by
        a non-zero multiple of 360 deg. Where a curve jumps by
        more than 180 deg between two samples a NaN is put in (no vertical
        line across the plot).

    Examples
    --------
    >>> a, b = phase_branches([np.array([170.0, -175.0]), np.array([-190.0, 185.0])])
    >>> a.tolist(), b.tolist()
    ([-190.0, -175.0], [-190.0, -175.0])
    """
    out = []
    ref = None
    for p in phases_deg:
        p = np.asarray(p, dtype=float)
        if ref is None:
            best = None
            for centre in (0.0, -90.0, -180.0, 90.0, -45.0, -135.0, 45.0, 135.0):
                q = centre - ((centre - p + 180.0) % 360.0 - 180.0)   # (c - 180, c + 180]
                jumps = int(np.count_nonzero(np.abs(np.diff(q)) > 180.0))
                if best is None or jumps < best[0]:
                    best = (jumps, q)
            q = ref = best[1]
        else:
            u = np.degrees(np.unwrap(np.radians(p)))
            q = np.empty_like(u)
            k = np.round((u[0] - ref[0]) / 360.0)
            for i in range(u.size):
                if abs(u[i] - ref[i] - 360.0 * k) > 270.0:
                    k = np.round((u[i] - ref[i]) / 360.0)
                q[i] = u[i] - 360.0 * k
        out.append(q)
    return out


def _break_jumps(x, y, limit=180.0):
    """Insert NaN between samples where ``y`` jumps by more than ``limit``."""
    jumps = np.flatnonzero(np.abs(np.diff(y)) > limit)
    if not jumps.size:
        return x, y
    return np.insert(x, jumps + 1, np.nan), np.insert(y, jumps + 1, np.nan)


def bode(curves, *, magnitude_label: str, title: str | None = None, fig=None, ax=None,
         phase: bool = True, db: bool = False):
    """Magnitude (with its unit) and phase against frequency (Hz) for several curves.

    Parameters
    ----------
    curves : sequence of (f, H, label)
        Frequencies (Hz), complex response (units of ``magnitude_label``) and
        a legend label, one per curve (curves may have different grids).
    magnitude_label : str
        Magnitude axis label with its unit, e.g. ``"|a_head / r| ((m/s²)/m)"``.
    title : str, optional
        Figure title, in words.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in (two axes are added); default a new one.
    ax : array of two matplotlib.axes.Axes, optional
        Magnitude and phase axes to draw in (instead of ``fig``); one Axes
        with ``phase=False``.
    phase : bool, optional
        Draw the phase panel (default True).
    db : bool, optional
        Magnitude in dB instead of a log axis.

    Returns
    -------
    control.ControlPlot
        ``axes`` of shape (2, 1) (magnitude, phase) or (1, 1).

    Notes
    -----
    The phases are put on consistent branches by :func:`phase_branches`.
    Curves are told apart by colour, dash pattern and (from the fifth on)
    sparse markers.
    """
    phase = flag("phase", phase)
    db = flag("db", db)
    import matplotlib.pyplot as plt

    curves = list(curves)
    if ax is not None:
        axs = list(np.atleast_1d(np.asarray(ax, dtype=object)).ravel())
        fig = axs[0].figure
    else:
        if fig is None:
            fig = plt.figure(figsize=(8, 6 if phase else 4), layout="constrained")
        axs = list(np.atleast_1d(fig.subplots(2 if phase else 1, 1, sharex=True)))
    if len(axs) != (2 if phase else 1):
        raise ValueError(f"bode: need {2 if phase else 1} axes, got {len(axs)}")
    mag_lines, ph_lines = [], []
    phases = phase_branches([np.degrees(np.angle(np.asarray(H).ravel())) for _, H, _ in curves])
    for k, ((f, H, label), ph) in enumerate(zip(curves, phases)):
        color, ls, marker = STYLES[k % len(STYLES)]
        f = np.asarray(f, dtype=float).ravel()
        mag = np.abs(np.asarray(H).ravel())
        style = dict(color=color, ls=ls, lw=1.3 if k == 0 else 1.1, marker=marker,
                     markevery=max(1, f.size // 12) if marker else None, ms=4, mfc="none")
        y = 20 * np.log10(np.where(mag > 0, mag, np.nan)) if db else mag
        mag_lines.extend(axs[0].plot(f, y, label=label, **style))
        if not db:
            axs[0].set_yscale("log")
        if phase:
            x, p = _break_jumps(f, ph)
            ph_lines.extend(axs[1].plot(x, p, **style))
    axs[0].set_xscale("log")
    axs[0].set_ylabel(("magnitude (dB re 1 " + magnitude_label.split("(", 1)[-1].rstrip(")") + ")")
                      if db else magnitude_label)
    axs[0].grid(True, which="both", alpha=0.3)
    legend = axs[0].legend(fontsize="small", loc="best") if any(c[2] for c in curves) else None
    if phase:
        axs[1].set_ylabel("phase (deg)")
        axs[1].set_xscale("log")
        axs[1].yaxis.set_major_locator(plt.MultipleLocator(90))
        axs[1].grid(True, which="both", alpha=0.3)
        axs[1].set_xlabel("frequency (Hz)")
    else:
        axs[0].set_xlabel("frequency (Hz)")
    if title:
        fig.suptitle(title) if ax is None else axs[0].set_title(title, fontsize="medium")
    lines = [mag_lines, ph_lines] if phase else [mag_lines]
    return control_plot(lines, np.array(axs).reshape(-1, 1), fig, legend)


def singular_value_plot(response, *, unit: str = "SI units", title: str | None = None, ax=None):
    """Singular values of a MIMO frequency response against frequency (Hz).

    Parameters
    ----------
    response : control.FrequencyResponseData
        MIMO response (``omega`` rad/s).
    unit : str, optional
        Unit of the gains (outputs per input), shown on the axis.
    title : str, optional
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    control.ControlPlot
        One line per singular value (largest first), log-log.

    Notes
    -----
    The singular values come from :func:`control.singular_values_response`;
    the largest is the worst-case gain over all input directions. With
    outputs of different units they mix units: scale the plant first for a
    physical reading.
    """
    import control

    sv = control.singular_values_response(response)
    s = np.atleast_2d(np.asarray(sv.magnitude)).reshape(-1, len(sv.omega))
    f = np.asarray(sv.omega) / (2 * np.pi)
    ax = new_axes(ax, figsize=(7, 4))
    lines = []
    for k in range(s.shape[0]):
        color, ls, _ = STYLES[k % len(STYLES)]
        lines.extend(ax.loglog(f, s[k], color=color, ls=ls, lw=1.0,
                               label=f"σ{k + 1}" if k < 6 else None))
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel(f"singular value ({unit})")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(title or f"singular values of {response.noutputs} outputs x "
                 f"{response.ninputs} inputs", fontsize="medium")
    legend = ax.legend(fontsize="small", ncol=2)
    return control_plot([lines], [[ax]], ax.figure, legend)


def channel_grid(response, outputs=None, inputs=None, *, units=None, fig=None,
                 max_channels: int = MAX_CHANNELS):
    """Magnitudes of chosen channels of a MIMO response, one panel per channel.

    Parameters
    ----------
    response : control.FrequencyResponseData
        MIMO response (``omega`` rad/s) with named signals.
    outputs, inputs : sequence of str, optional
        The channels to draw (default all).
    units : dict of str to str, optional
        Unit of each output per unit input, by output name (shown on the axes).
    fig : matplotlib.figure.Figure, optional
    max_channels : int, optional
        Most panels drawn (default :data:`MAX_CHANNELS`). More channels than
        that (the whole plant, say) are summarised instead by their singular
        values (:func:`singular_value_plot`, the largest bounding every
        channel's gain) in one axes, with a note naming how to draw chosen
        channels: never a grid too large to read or draw.

    Returns
    -------
    control.ControlPlot
        ``axes`` shape (outputs, inputs); (1, 1) for the summary.
    """
    import matplotlib.pyplot as plt

    outs = list(response.output_labels) if outputs is None else list(outputs)
    ins = list(response.input_labels) if inputs is None else list(inputs)
    for name, have, what in ((outs, response.output_labels, "output"),
                             (ins, response.input_labels, "input")):
        bad = [n for n in name if n not in have]
        if bad:
            raise ValueError(f"channel_grid: unknown {what} {bad[0]!r}; have {', '.join(have)}")
    H = np.asarray(response.complex).reshape(response.noutputs, response.ninputs, -1)
    f = np.asarray(response.omega) / (2 * np.pi)
    if len(outs) * len(ins) > max_channels:
        import control

        oi = [list(response.output_labels).index(o) for o in outs]
        ii = [list(response.input_labels).index(u) for u in ins]
        sub = control.FrequencyResponseData(H[np.ix_(oi, ii)], response.omega, outputs=outs,
                                            inputs=ins)
        units_given = sorted({(units or {}).get(o, "SI units") for o in outs})
        cplt = singular_value_plot(sub, unit=" or ".join(units_given) if units else "mixed SI units",
                                   ax=fig.add_subplot() if fig is not None else None,
                                   title=f"{len(outs) * len(ins)} channels ({len(outs)} outputs x "
                                         f"{len(ins)} inputs), too many to draw one by one: their "
                                         f"singular values\n(σ1 bounds every channel's gain; name "
                                         f"outputs= and inputs= to draw up to {max_channels} channels)")
        return cplt
    if fig is None:
        fig = plt.figure(figsize=(2.6 * len(ins) + 1, 1.9 * len(outs) + 1), layout="constrained")
    axes = np.atleast_2d(fig.subplots(len(outs), len(ins), sharex=True, squeeze=False))
    lines = np.empty(axes.shape, dtype=object)
    for i, o in enumerate(outs):
        for j, u in enumerate(ins):
            ax = axes[i, j]
            h = H[response.output_labels.index(o), response.input_labels.index(u)]
            lines[i, j] = ax.loglog(f, np.abs(h), lw=1.0)
            unit = (units or {}).get(o, "SI units")
            ax.set_title(f"{u} -> {o}", fontsize="small")
            ax.set_ylabel(f"|{o}/{u}| ({unit})", fontsize="small")
            ax.grid(True, which="both", alpha=0.3)
            if i == len(outs) - 1:
                ax.set_xlabel("frequency (Hz)")
    return control_plot(lines, axes, fig)


# ---------------------------------------------------------------------------
# pole-zero maps


def _nice_hz(limit_hz: float, count: int = 6) -> list[float]:
    """Round natural frequencies (Hz) for the circles of a map reaching ``limit_hz``."""
    nice = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 1e4, 2e4, 5e4]
    rings = [v for v in nice if v <= limit_hz * 1.0001]
    return rings[-count:]


def _spread(values, gap):
    """Label positions near ``values`` (sorted) at least ``gap`` apart."""
    order = np.argsort(values)
    pos = np.asarray(values, dtype=float)[order].copy()
    for k in range(1, pos.size):
        pos[k] = max(pos[k], pos[k - 1] + gap)
    shift = max(0.0, pos[-1] - (np.max(values) + gap)) if pos.size else 0.0
    pos -= shift / 2
    out = np.empty_like(pos)
    out[order] = pos
    return out


def _draw_view(ax, pzmap, xl, yl, full, label_sel, grid_labels=True):
    """Grid, markers and labels of one view of a pole-zero map; markers outside are dropped."""
    p, z = np.asarray(pzmap.poles, complex), np.asarray(pzmap.zeros, complex)
    pk, zk = np.asarray(pzmap.pole_kinds, object), np.asarray(pzmap.zero_kinds, object)

    def inside(v):
        return (v.real >= xl[0]) & (v.real <= xl[1]) & (v.imag >= yl[0]) & (v.imag <= yl[1])

    # the grid: damping-ratio rays and natural-frequency arcs (labelled in Hz)
    rmax = math.hypot(min(xl[0], 0.0), yl[1])
    grid_style = dict(color="0.82", lw=0.7, zorder=0)
    for zeta in (0.05, 0.1, 0.2, 0.4, 0.7):
        ang = math.acos(zeta)
        for sgn in (1, -1):
            ax.plot([0, -rmax * zeta], [0, sgn * rmax * math.sin(ang)], **grid_style)
        r = min(abs(xl[0]) / max(zeta, 1e-9), yl[1] / math.sin(ang)) * 0.97
        if grid_labels:
            ax.text(-r * zeta, r * math.sin(ang), f"ζ={zeta:g}", fontsize=7, color="0.45",
                    ha="right", va="bottom")
    th = np.linspace(math.pi / 2, 3 * math.pi / 2, 200)
    for f_ring in _nice_hz(rmax / (2 * np.pi)):
        r = 2 * np.pi * f_ring
        ax.plot(r * np.cos(th), r * np.sin(th), **grid_style)
        if -r >= xl[0] and (grid_labels or r > 0.25 * (xl[1] - xl[0])):
            ax.text(-r, 0.01 * (yl[1] - yl[0]), f"{f_ring:g} Hz", fontsize=7, color="0.4",
                    ha="left", va="bottom", rotation=90)
    ax.axhline(0, color="0.6", lw=0.7, zorder=0)
    ax.axvline(0, color="0.6", lw=0.7, zorder=0)

    lines = []
    hidden = 0
    kinds = (("system", p, pk, dict(marker="x", color="C0", ms=8, mew=1.6, ls="none"),
              pzmap.pole_legend),
             ("delay", p, pk, dict(marker="+", color="C1", ms=8, mew=1.2, ls="none"),
              "Pade delay poles"),
             ("system", z, zk, dict(marker="o", color="C3", ms=7, mfc="none", mew=1.2, ls="none"),
              pzmap.zero_legend),
             ("delay", z, zk, dict(marker="s", color="C1", ms=6, mfc="none", mew=1.0, ls="none"),
              "zeros tied to the Pade delay"))
    for kind, values, vk, style, legend in kinds:
        sel = values[vk == kind]
        if not full:
            keep = inside(sel)
            hidden += int((~keep).sum())
            sel = sel[keep]
        if sel.size:
            lines.extend(ax.plot(sel.real, sel.imag, label=f"{legend} ({sel.size})"
                                 if grid_labels else None, **style))
    if label_sel is not None:
        _label_poles(ax, p, pzmap.pole_labels, label_sel & inside(p), xl, yl)
    return lines, hidden


def _label_poles(ax, p, texts, sel, xl, yl):
    """Mode labels: pairs beside their upper pole, real poles below the axis."""
    w, h = xl[1] - xl[0], yl[1] - yl[0]
    char, gap = 0.0105 * w, 0.042 * h
    boxes = []

    def free(x, y, n):
        return all(x + n * char < bx0 or x > bx1 or abs(y - by) >= gap for bx0, bx1, by in boxes)

    pairs = [i for i in np.flatnonzero(sel) if p[i].imag > 1e-9 * abs(p[i]) and texts[i]]
    for i in sorted(pairs, key=lambda k: -p[k].imag):
        x, y, n = p[i].real + 0.012 * w, p[i].imag, len(texts[i])
        if x + n * char > xl[1]:
            x = xl[1] - n * char
        while not free(x, y, n) and y > yl[0]:
            y -= gap / 2
        boxes.append((x, x + n * char, y))
        ax.annotate(texts[i], xy=(p[i].real, p[i].imag), xytext=(x, y), fontsize=7,
                    va="center", ha="left", arrowprops=dict(arrowstyle="-", color="0.55", lw=0.5))
    real = [i for i in np.flatnonzero(sel) if abs(p[i].imag) <= 1e-9 * abs(p[i]) and texts[i]]
    groups: dict[float, list[int]] = {}
    for i in sorted(real, key=lambda k: p[k].real):
        key = next((g for g in groups if abs(g - p[i].real) < 0.004 * w), p[i].real)
        groups.setdefault(key, []).append(i)
    if groups:
        keys = sorted(groups)
        xs = _spread(np.array(keys), 0.022 * w)
        for x, key in zip(xs, keys):
            names = sorted({texts[i].split(",")[0] for i in groups[key]})
            text = f"{', '.join(names)},{texts[groups[key][0]].split(',', 1)[1]}"
            ax.annotate(text, xy=(key, 0.0), xytext=(x, -0.04 * h), fontsize=6.5, rotation=90,
                        ha="center", va="top", color="0.2",
                        arrowprops=dict(arrowstyle="-", color="0.55", lw=0.5))


def draw_pole_zero_map(pzmap, *, ax=None, full: bool = False, band_hz=RIDE_BAND_HZ,
                       title: str | None = None, labels: bool = True):
    """Draw a :class:`~aircraft_ss.polezero.PoleZeroMap`: zoomed on the ride band by default.

    Parameters
    ----------
    pzmap : PoleZeroMap
        Poles and zeros (rad/s) with their kinds and mode labels.
    ax : matplotlib.axes.Axes, optional
    full : bool, optional
        Show every pole and zero (autoscaled); default False: the view holds
        the system's poles with natural frequency in ``band_hz`` and only the
        markers inside it are drawn (the legend says how many are left out).
    band_hz : (float, float), optional
        The band of the zoom (Hz), default :data:`RIDE_BAND_HZ`.
    title : str, optional
    labels : bool, optional
        Label each pole pair of the band by its mode (dominant DOF and
        frequency), in a column on the right with leader lines.

    Returns
    -------
    control.ControlPlot
        One axes; ``lines`` holds the marker artists.
    """
    full = flag("full", full)
    labels = flag("labels", labels)
    ax = new_axes(ax, figsize=(8, 6.5))
    p, z = np.asarray(pzmap.poles, complex), np.asarray(pzmap.zeros, complex)
    pk = np.asarray(pzmap.pole_kinds, object)
    lo, hi = (float(band_hz[0]), float(band_hz[1]))
    wn = np.abs(p) / (2 * np.pi)
    ride = (pk == "system") & (wn >= lo) & (wn <= hi)
    if not ride.any():
        ride = pk == "system"
    if full or not ride.any():
        pts = np.concatenate([p, z]) if z.size else p
        x0, x1 = pts.real.min(), pts.real.max()
        y1 = np.abs(pts.imag).max()
    else:
        x0, x1 = p[ride].real.min(), p[ride].real.max()
        y1 = np.abs(p[ride].imag).max()
    width = max(x1 - x0, 0.05 * y1, 1e-9)
    y1 = max(y1, 0.2 * width)
    xl = (x0 - 0.08 * width, max(x1, 0.0) + (0.25 if labels else 0.1) * width)
    yl = (-1.1 * y1, 1.1 * y1)

    # an inset for the slow modes crowded near the origin
    slow = ride & (np.abs(p) < 0.2 * np.abs(p[ride]).max())
    use_inset = not full and slow.sum() >= 4
    lines, hidden = _draw_view(ax, pzmap, xl, yl, full,
                               (ride & ~slow if use_inset else ride) if labels else None)
    if hidden:
        ax.plot([], [], ls="none", label=f"{hidden} poles/zeros beyond the view not shown "
                                         "(full=True shows all)")
    if use_inset:
        sx0, sx1 = p[slow].real.min(), p[slow].real.max()
        sy1 = np.abs(p[slow].imag).max()
        sw = max(sx1 - sx0, 0.05 * sy1, 1e-9)
        sy1 = max(sy1, 0.2 * sw)
        ixl = (sx0 - 0.1 * sw, max(sx1, 0.0) + (0.6 if labels else 0.1) * sw)
        iyl = (-0.5 * sy1, 1.12 * sy1)
        inset = ax.inset_axes([0.56, 0.56, 0.42, 0.42])
        more, _ = _draw_view(inset, pzmap, ixl, iyl, False, slow if labels else None,
                             grid_labels=False)
        lines.extend(more)
        inset.set_xlim(*ixl)
        inset.set_ylim(*iyl)
        inset.tick_params(labelsize=7)
        inset.text(0.02, 0.97, f"modes below {0.2 * np.abs(p[ride]).max() / (2 * np.pi):.2g} Hz "
                   "(rad/s)", transform=inset.transAxes, fontsize=7, va="top")
        ax.indicate_inset_zoom(inset, edgecolor="0.5")
    if not full:
        ax.set_xlim(*xl)
        ax.set_ylim(*yl)
    ax.set_xlabel("real part σ (rad/s)")
    ax.set_ylabel("imaginary part ω (rad/s)")
    band = "all poles and zeros" if full else f"zoom on the {lo:g}-{hi:g} Hz modes"
    ax.set_title(title or f"{pzmap.title}\n({band})", fontsize="medium")
    legend = ax.legend(fontsize="small", loc="lower left")
    return control_plot([lines], [[ax]], ax.figure, legend)


#: Names of version 0.1 that moved out of this module (grids are computed, not drawn).
_RELOCATED = {"frequency_grid": "aircraft_ss.algorithms.grids.omega_grid"}


def __getattr__(name):
    if name in _RELOCATED:
        from ._deprecation import warn_deprecated

        warn_deprecated(f"aircraft_ss.plotting.{name}", _RELOCATED[name])
        from .algorithms import grids

        return getattr(grids, _RELOCATED[name].rpartition('.')[2])
    raise AttributeError(f"module 'aircraft_ss.plotting' has no attribute {name!r}")
