"""A live explorer of a model in Jupyter: sliders on its values, the ride figures redrawn.

:func:`explore` shows, for the values its sliders set,

- the occupant's floor-to-head acceleration transmissibility (Bode:
  magnitude and phase against frequency in Hz;
  :func:`aircraft_ss.analysis.transmissibility.floor_to_head`), the starting model's
  curve in grey beneath;
- the ride-band poles of the damped plant (0.1-40 Hz,
  :func:`aircraft_ss.analysis.freevibration.damped_modes`), each pair at its damping
  ratio and natural frequency and labelled with its dominant DOF;
- the seat ``a_w`` (ISO 2631-1, ``Wk``, seat surface) with its Annex C
  comfort label and the head's ``Wk``-weighted r.m.s. (not a quantity of the
  standard, which weights the seat surface; shown for comparison) on an
  ISO 8608 random runway at the chosen speed and roughness class
  (:func:`aircraft_ss.comfort.randomrunway.random_runway_rms`: the one-track runway
  response through the batched modal frequency response);
- a button that writes the current values as a ``model.with_values(...)``
  call, to carry into a script.

Sliders: the model values named by the caller (symbols or description
paths), by default the ones the model's roles point to
(:func:`default_symbols`): the occupant's seat link and torso links
(stiffness and damping), every gear strut (stiffness and damping) and the
occupant's masses. Speed and roughness class have their own controls.

The figures are small SVG drawings made here from the computed arrays, so an
update costs the computation and a few kilobytes of text, and no figure
rendering on the kernel (``benchmarks/run.py`` times 20 updates, its ``explorer`` case).
ipywidgets is the optional ``[explore]`` extra, imported when an explorer is
made.
"""

from __future__ import annotations

import difflib
import html
import math
import time
from collections.abc import Mapping, Sequence

import numpy as np

from .._checks import flag
from ..algorithms.grids import RIDE_BAND_HZ, omega_grid
from ..analysis.freevibration import damped_modes
from ..analysis.transmissibility import floor_to_head
from ..comfort.iso2631 import comfort_label
from ..comfort.randomrunway import random_runway_rms
from ..exceptions import ModelError

__all__ = ["Explorer", "default_symbols", "explore"]

#: ISO 8608 roughness classes (class means) offered by the explorer.
ROUGHNESS_CLASSES = ("A", "B", "C", "D", "E", "F", "G", "H")

#: Frequencies of the transmissibility (rad/s): 400 log-spaced points over
#: 0.1-100 Hz, 133 a decade (the package's default grid has 1000).
BODE_OMEGA = omega_grid(0.1, 100.0, 400)

#: Each slider spans its starting value divided and multiplied by this (log scale).
SPAN = 4.0

_DIMENSION_UNITS = {"mass": "kg", "inertia": "kg*m^2", "stiffness": "N/m", "damping": "N*s/m", "length": "m"}


def _name_of(desc, path: str) -> str:
    """The symbol of a parameter path where the symbol names that value alone, else the path."""
    sym = desc.parameters[path].symbol
    if sym and desc.symbols.get(sym) == (path,):
        return sym
    return path


def default_symbols(model, occupant: str | None = None) -> dict[str, tuple[str, ...]]:
    """The values an explorer offers by default, by role, from the model's topology.

    Parameters
    ----------
    model : Model
        Any model with an occupant; gears are optional.
    occupant : str, optional
        Occupant name (:attr:`Model.topology`); default the first declared.

    Returns
    -------
    dict of str to tuple of str
        ``{"seat": ..., "torso": ..., "gears": ..., "masses": ...}``: the
        stiffness (N/m) and damping (N*s/m) of the occupant's seat link, of
        its torso links (links joining two of its bodies other than the seat
        and the head), of every gear strut, and the occupant's masses (kg).
        Each value by its symbol where the symbol names it alone, else by its
        description path. Empty groups are left out.

    Raises
    ------
    ModelError
        If the model has no occupant (of that name).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> groups = default_symbols(paper_model())
    >>> groups["seat"], len(groups["torso"]), len(groups["gears"]), len(groups["masses"])
    (('k_fs', 'c_fs'), 6, 6, 5)
    """
    desc = model.description
    occ = model.topology.occupant(occupant)
    links = {link.name: link for link in desc.links}
    inner = set(occ.bodies[1:-1])

    def kc(names):
        return tuple(_name_of(desc, p) for n in names for p in (links[n].k_parameter, links[n].c_parameter))

    torso = [link.name for link in desc.links if link.top in inner and link.bottom in inner]
    bodies = {b.name: b for b in desc.bodies}
    groups = {"seat": kc([occ.seat_link]), "torso": kc(torso),
              "gears": kc([g.strut for g in model.topology.gears]),
              "masses": tuple(_name_of(desc, bodies[b].parameter) for b in occ.bodies)}
    return {k: v for k, v in groups.items() if v}


def _paths(desc, name: str) -> tuple[str, ...]:
    if name in desc.parameters:
        return (name,)
    syms = desc.symbols
    if name in syms:
        return syms[name]
    close = difflib.get_close_matches(name, list(syms) + list(desc.parameters), n=3)
    hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
    raise ModelError(f"explore: no value {name!r} in the model (a symbol such as "
                     f"{next(iter(syms), 'k')!r} or a description path){hint}")


# ---------------------------------------------------------------------------
# small SVG figures


class _Axes:
    """Pixel mapping and SVG of one axes box (linear or log axes)."""

    def __init__(self, x0, y0, w, h, xlim, ylim, xlog=False, ylog=False):
        self.x0, self.y0, self.w, self.h = x0, y0, w, h
        self.xlog, self.ylog = flag("xlog", xlog), flag("ylog", ylog)
        self.xlim = tuple(math.log10(v) for v in xlim) if xlog else tuple(xlim)
        self.ylim = tuple(math.log10(v) for v in ylim) if ylog else tuple(ylim)
        self.parts: list[str] = []

    def px(self, x, y):
        x = np.log10(x) if self.xlog else np.asarray(x, float)
        y = np.log10(y) if self.ylog else np.asarray(y, float)
        X = self.x0 + (x - self.xlim[0]) / (self.xlim[1] - self.xlim[0]) * self.w
        Y = self.y0 + self.h - (y - self.ylim[0]) / (self.ylim[1] - self.ylim[0]) * self.h
        return X, Y

    def frame(self, xlabel, ylabel, title):
        x0, y0, w, h = self.x0, self.y0, self.w, self.h
        p = self.parts
        p.append(f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#444"/>')
        for axis, lim, log in (("x", self.xlim, self.xlog), ("y", self.ylim, self.ylog)):
            for v, text in _ticks(lim, log):
                if axis == "x":
                    X = x0 + (v - lim[0]) / (lim[1] - lim[0]) * w
                    p.append(f'<line x1="{X:.1f}" y1="{y0}" x2="{X:.1f}" y2="{y0 + h}" stroke="#ddd"/>')
                    p.append(f'<text x="{X:.1f}" y="{y0 + h + 13}" font-size="10" '
                             f'text-anchor="middle">{text}</text>')
                else:
                    Y = y0 + h - (v - lim[0]) / (lim[1] - lim[0]) * h
                    p.append(f'<line x1="{x0}" y1="{Y:.1f}" x2="{x0 + w}" y2="{Y:.1f}" stroke="#ddd"/>')
                    p.append(f'<text x="{x0 - 4}" y="{Y + 3:.1f}" font-size="10" '
                             f'text-anchor="end">{text}</text>')
        p.append(f'<text x="{x0 + w / 2}" y="{y0 + h + 27}" font-size="11" '
                 f'text-anchor="middle">{html.escape(xlabel)}</text>')
        p.append(f'<text x="{x0 - 38}" y="{y0 + h / 2}" font-size="11" text-anchor="middle" '
                 f'transform="rotate(-90 {x0 - 38} {y0 + h / 2})">{html.escape(ylabel)}</text>')
        p.append(f'<text x="{x0 + w / 2}" y="{y0 - 6}" font-size="12" '
                 f'text-anchor="middle">{html.escape(title)}</text>')

    def line(self, x, y, color, cls, width=1.5):
        X, Y = self.px(x, y)
        ok = np.isfinite(X) & np.isfinite(Y)
        pts = " ".join(f"{a:.1f},{b:.1f}" for a, b in zip(X[ok], Y[ok]))
        self.parts.append(f'<polyline class="{cls}" points="{pts}" fill="none" stroke="{color}" '
                          f'stroke-width="{width}" clip-path="url(#clip{id(self)})"/>')

    def svg_clip(self):
        return (f'<clipPath id="clip{id(self)}"><rect x="{self.x0}" y="{self.y0}" width="{self.w}" '
                f'height="{self.h}"/></clipPath>')


def _ticks(lim, log):
    lo, hi = lim
    if log:
        return [(float(e), _fmt_decade(e)) for e in range(math.ceil(lo - 1e-9), math.floor(hi + 1e-9) + 1)]
    step = _nice_step((hi - lo) / 5)
    start = math.ceil(lo / step - 1e-9) * step
    return [(v, f"{v:g}") for v in np.arange(start, hi + step * 1e-6, step)]


def _fmt_decade(e: int) -> str:
    return f"{10.0 ** e:g}"


def _nice_step(raw: float) -> float:
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if raw <= m * mag:
            return m * mag
    return 10 * mag


def _svg(width, height, axes: Sequence[_Axes], extra="") -> str:
    body = "".join(a.svg_clip() for a in axes)
    parts = "".join("".join(a.parts) for a in axes)
    return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
            f'font-family="sans-serif"><defs>{body}</defs>{parts}{extra}</svg>')


def _limits(values, floor=None, pad=1.3):
    v = np.asarray(values, float)
    v = v[np.isfinite(v) & (v > 0)]
    lo, hi = (float(v.min()) / pad, float(v.max()) * pad) if v.size else (1e-3, 1.0)
    if floor is not None:
        lo = max(lo, floor)
    return 10 ** math.floor(math.log10(lo)), 10 ** math.ceil(math.log10(hi))


# ---------------------------------------------------------------------------


class Explorer:
    """The live explorer of one model (see :func:`explore`).

    Parameters
    ----------
    model : Model
        The starting model (a model with an occupant and runway geometry:
        the ``"full"`` variant or any model of the same roles).
    symbols : sequence of str or mapping of str to sequence of str, optional
        Values to put on sliders, by symbol (``"k_fs"``) or description path
        (``"links.seat_suspension.k"``), SI; a mapping groups them under
        headings. Default :func:`default_symbols`.
    speed : float, optional
        Starting taxi speed (m/s), default 10.
    roughness_class : str, optional
        Starting ISO 8608 class, default ``"C"``.
    occupant : str, optional
        Occupant name; default the first declared.
    span : float, optional
        Each slider runs from its starting value / ``span`` to
        value * ``span`` on a log scale (default 4).

    Attributes
    ----------
    sliders : dict of str to ipywidgets.FloatLogSlider
        One per value (SI units), by the name given.
    speed, roughness : ipywidgets widgets
        Taxi speed (m/s) and ISO 8608 class.
    transmissibility : Transmissibility
        The current floor-to-head transmissibility (dimensionless).
    modes : DampedModes
        The current damped modes.
    ride : RandomRunwayResult
        The current random-runway figures (m/s^2).
    update_seconds : float
        Wall time of the last update (s): the model reassembled, the three
        computations and the two figures drawn.
    widget : ipywidgets.VBox
        What the notebook shows.
    """

    def __init__(self, model, symbols=None, *, speed: float = 10.0, roughness_class: str = "C",
                 occupant: str | None = None, span: float = SPAN):
        try:
            import ipywidgets as w
        except ImportError:
            raise ImportError("explore needs ipywidgets: pip install 'aircraft_ss[explore]'") from None
        self.base = model
        self.occupant = model.topology.occupant(occupant).name
        desc = model.description
        if symbols is None:
            groups = default_symbols(model, self.occupant)
        elif isinstance(symbols, Mapping):
            groups = {str(k): tuple(v) for k, v in symbols.items()}
        elif isinstance(symbols, str):
            groups = {"values": (symbols,)}
        else:
            groups = {"values": tuple(symbols)}
        if not (isinstance(span, (int, float)) and span > 1):
            raise ValueError(f"explore: span must be a number > 1, got {span!r}")
        if roughness_class not in ROUGHNESS_CLASSES:
            raise ValueError(f"explore: roughness_class must be one of {', '.join(ROUGHNESS_CLASSES)}, "
                             f"got {roughness_class!r}")
        self.groups = groups
        self.start: dict[str, float] = {}
        self.sliders = {}
        boxes = []
        for group, names in groups.items():
            row = []
            for name in names:
                paths = _paths(desc, name)
                v0 = float(desc.value(paths[0]))
                unit = _DIMENSION_UNITS.get(desc.parameters[paths[0]].dimension, "")
                if v0 <= 0:
                    raise ModelError(f"explore: {name!r} is {v0:g} {unit}; a slider needs a value > 0")
                self.start[name] = v0
                s = w.FloatLogSlider(value=v0, base=10, min=math.log10(v0 / span), max=math.log10(v0 * span),
                                     step=math.log10(span) / 200, description=name,
                                     readout_format=".4g", continuous_update=False,
                                     tooltip=f"{paths[0]} ({unit})",
                                     style={"description_width": "initial"},
                                     layout=w.Layout(width="330px"))
                s.add_class(f"ass-slider-{_css(name)}")
                self.sliders[name] = s
                row.append(w.HBox([s, w.Label(unit)]))
            boxes.append(w.VBox([w.HTML(f"<b>{html.escape(group)}</b>")] + row))
        self.speed = w.FloatSlider(value=float(speed), min=1.0, max=80.0, step=0.5, description="speed",
                                   readout_format=".1f", continuous_update=False,
                                   style={"description_width": "initial"})
        self.speed.add_class("ass-slider-speed")
        self.roughness = w.Dropdown(options=ROUGHNESS_CLASSES, value=roughness_class,
                                    description="ISO 8608 class", style={"description_width": "initial"})
        self.figures = w.HTML()
        self.readout = w.HTML()
        self.readout.add_class("ass-readout")
        self.code = w.HTML()
        self.code.add_class("ass-code")
        self.button = w.Button(description="as with_values(...)", tooltip="the current values as a call")
        self.button.on_click(lambda _: self.show_call())
        self._base_curve = None
        self.update_seconds = math.nan
        controls = w.VBox([w.HBox([self.speed, w.Label("m/s"), self.roughness])]
                          + [w.HBox(boxes[i:i + 2]) for i in range(0, len(boxes), 2)])
        self.widget = w.VBox([controls, self.figures, self.readout, w.HBox([self.button]), self.code])
        for s in (*self.sliders.values(), self.speed, self.roughness):
            s.observe(self._changed, names="value")
        self.update()

    # -- state -------------------------------------------------------------
    @property
    def values(self) -> dict[str, float]:
        """The sliders' values by name (SI units)."""
        return {name: float(s.value) for name, s in self.sliders.items()}

    def changed(self) -> dict[str, float]:
        """The values that differ from the starting model's (SI units).

        Returns
        -------
        dict of str to float
        """
        return {k: v for k, v in self.values.items() if v != self.start[k]}

    def current_model(self):
        """The starting model with the sliders' values.

        Returns
        -------
        Model
        """
        return self.base.with_values(**self.changed())

    def with_values_call(self, model_name: str = "model") -> str:
        """The current values as Python: ``model.with_values(...)``.

        Parameters
        ----------
        model_name : str, optional
            The variable the call is made on.

        Returns
        -------
        str
            Symbols as keywords, paths in a ``**{...}`` mapping; values in SI
            with every digit (``repr``), so the call gives this very model.
        """
        kw, paths = [], []
        for k, v in self.changed().items():
            (kw if k.isidentifier() else paths).append((k, v))
        args = [f"{k}={v!r}" for k, v in kw]
        if paths:
            args.append("**{" + ", ".join(f"{k!r}: {v!r}" for k, v in paths) + "}")
        return f"{model_name}.with_values({', '.join(args)})"

    def show_call(self) -> str:
        """Show :meth:`with_values_call` under the button; return it.

        Returns
        -------
        str
        """
        call = self.with_values_call()
        self.code.value = f"<pre class='ass-call'>{html.escape(call)}</pre>"
        return call

    @property
    def seat_a_w(self) -> float:
        """Seat ``a_w`` (m/s^2, ISO 2631-1 ``Wk``) of the current values."""
        return float(self.ride.a_w)

    @property
    def head_a_w(self) -> float:
        """``Wk``-weighted r.m.s. head acceleration (m/s^2; not an ISO 2631-1 quantity)."""
        return float(self.ride.head_wk_nonstandard)

    @property
    def bode_data(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The plotted transmissibility: frequency (Hz), magnitude (-) and phase (deg)."""
        f = self.transmissibility.frequencies_hz
        H = np.asarray(self.transmissibility.response.complex).reshape(-1)
        return f, np.abs(H), np.degrees(np.unwrap(np.angle(H)))

    @property
    def pole_data(self) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
        """The plotted ride-band modes: damping ratio (-), natural frequency (Hz), labels."""
        m = self.modes
        sel = (m.frequency_hz >= RIDE_BAND_HZ[0]) & (m.frequency_hz <= RIDE_BAND_HZ[1])
        labels = tuple(f"{d}, {f:.3g} Hz" + ("" if o else " (real)")
                       for d, f, o, s in zip(m.dominant, m.frequency_hz, m.oscillatory, sel) if s)
        return np.asarray(m.zeta)[sel], np.asarray(m.frequency_hz)[sel], labels

    # -- update ------------------------------------------------------------
    def _changed(self, change):
        self.update()

    def update(self) -> float:
        """Recompute and redraw for the current values.

        Returns
        -------
        float
            Wall time of the update (s), also :attr:`update_seconds`.
        """
        t0 = time.perf_counter()
        model = self.current_model()
        self.model = model
        self.transmissibility = floor_to_head(model, BODE_OMEGA, occupant=self.occupant)
        self.modes = damped_modes(model)
        self.ride = random_runway_rms(model, self.roughness.value, self.speed.value,
                                                  attribution="bins", occupant=self.occupant)
        if self._base_curve is None:
            self._base_curve = self.bode_data
        self.figures.value = self._draw()
        self.readout.value = self._readout()
        self.update_seconds = time.perf_counter() - t0
        return self.update_seconds

    def _readout(self) -> str:
        seat, head = self.seat_a_w, self.head_a_w
        return (f"<div>ISO 8608 class {html.escape(self.roughness.value)} at {self.speed.value:g} m/s, "
                f"one track: "
                f"seat a<sub>w</sub> = <span class='ass-seat-aw' data-value='{seat!r}'>{seat:.4g}</span> "
                f"m/s&sup2; (ISO 2631-1 W<sub>k</sub>): <b class='ass-verdict'>"
                f"{html.escape(comfort_label(seat))}</b> (Annex C); "
                f"head W<sub>k</sub> r.m.s. = <span class='ass-head-aw' data-value='{head!r}'>{head:.4g}"
                f"</span> m/s&sup2;: {html.escape(comfort_label(head))} "
                f"(the standard weights the seat surface; the head value is for comparison)</div>")

    def _draw(self) -> str:
        f, mag, ph = self.bode_data
        f0, mag0, ph0 = self._base_curve
        occ = self.base.topology.occupant(self.occupant)
        fl = (float(f[0]), float(f[-1]))
        a1 = _Axes(60, 24, 330, 150, fl, _limits(np.r_[mag, mag0], floor=1e-3), xlog=True, ylog=True)
        a1.frame("", "|head / floor| (-)", f"floor-to-head transmissibility ({occ.head}_ddot / floor)")
        a1.line(f0, mag0, "#bbb", "ass-bode-start")
        a1.line(f, mag, "#1f77b4", "ass-bode-magnitude")
        lo = 90 * math.floor(min(ph.min(), ph0.min()) / 90)
        hi = 90 * math.ceil(max(ph.max(), ph0.max()) / 90)
        a2 = _Axes(60, 206, 330, 90, fl, (lo, hi if hi > lo else lo + 90), xlog=True)
        a2.frame("frequency (Hz)", "phase (deg)", "")
        a2.line(f0, ph0, "#bbb", "ass-bode-start-phase")
        a2.line(f, ph, "#1f77b4", "ass-bode-phase")
        zeta, fn, labels = self.pole_data
        a3 = _Axes(480, 24, 330, 272, (0.0, 1.05), RIDE_BAND_HZ, ylog=True)
        a3.frame("damping ratio ζ (-)", "natural frequency (Hz)", "ride-band modes of the damped plant")
        X, Y = a3.px(np.clip(zeta, 0, 1.05), fn)
        order = np.argsort(Y)
        last = -1e9
        right = a3.x0 + 0.6 * a3.w
        for i in order:
            ty = max(Y[i] + 3, last + 11)
            last = ty
            left = X[i] > right                     # labels of the well-damped modes to the left
            tx, anchor = (X[i] - 6, "end") if left else (X[i] + 6, "start")
            a3.parts.append(f'<circle class="ass-pole" cx="{X[i]:.1f}" cy="{Y[i]:.1f}" r="3.5" fill="#d62728"/>'
                            f'<text x="{tx:.1f}" y="{ty:.1f}" font-size="9" text-anchor="{anchor}">'
                            f'{html.escape(labels[i])}</text>')
        return _svg(840, 330, (a1, a2, a3))

    # -- display -------------------------------------------------------------
    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def __repr__(self) -> str:
        return (f"<Explorer of {self.base.description.name!r}: {len(self.sliders)} sliders, "
                f"seat a_w {self.seat_a_w:.4g} m/s^2>")


def _css(name: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in name)


def explore(model, symbols=None, **options) -> Explorer:
    """A live explorer of ``model``: sliders on its values, the ride figures redrawn.

    Parameters
    ----------
    model : Model
        The starting model (with an occupant and runway geometry).
    symbols : sequence of str or mapping, optional
        Values to put on sliders, by symbol or description path (SI); default
        :func:`default_symbols` (seat, torso and gear stiffness and damping,
        the occupant's masses, from the model's roles).
    **options
        ``speed`` (m/s), ``roughness_class``, ``occupant``, ``span``: see
        :class:`Explorer`.

    Returns
    -------
    Explorer
        Shown by the notebook when it is a cell's value; ``.widget`` is the
        ipywidgets box.

    Raises
    ------
    ImportError
        Without ipywidgets (install ``aircraft_ss[explore]``).
    ModelError
        For a name that is not a value of the model (with the close ones).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> ex = explore(paper_model(), ["k_fs"])            # class C at 10 m/s
    >>> print(f"seat a_w {ex.seat_a_w:.3g} m/s^2")
    seat a_w 2.37 m/s^2
    >>> ex.sliders["k_fs"].value = 62e3                  # the seat twice as stiff
    >>> print(f"seat a_w {ex.seat_a_w:.3g} m/s^2")
    seat a_w 3.7 m/s^2
    >>> ex.with_values_call()
    'model.with_values(k_fs=62000.0)'
    """
    return Explorer(model, symbols, **options)
