"""The one result base of aircraft_ss: tables, text, rich display, exports, one plot path.

Every result class of the package derives from :class:`Result`. A result
gives its rows with :meth:`~Result.table` (a list of dicts, one per row, SI
values, keys in ``snake_case``), the unit of each column in
``_units`` (``{"frequency_hz": "Hz"}``; a key ending ``_hz`` is in Hz
without saying), a one-line :meth:`~Result.headline` and, where it judges
something, :meth:`~Result.verdicts`. From those the base makes

- :meth:`~Result.text` and ``str()``, :meth:`~Result.markdown`;
- ``_repr_html_`` and ``_repr_markdown_``: the table with names and units,
  the summary line and the verdicts, the way a Jupyter notebook shows it;
- :meth:`~Result.to_pandas` (pandas is the optional ``[pandas]`` extra),
  :meth:`~Result.to_dict` and :meth:`~Result.to_json` for scripts;
- :meth:`~Result.plot`, which hands off to the one ``<name>_plot`` function
  of the result type (``GroundRun`` -> ``ground_run_plot`` in the class's
  own module, or the function named by ``_plot``), called as
  ``<name>_plot(result, *args, ax=ax, fig=fig, **kw)`` and returning a
  :class:`control.ControlPlot`, the pattern documented at the top of
  python-control's ``control/ctrlplot.py``.

:func:`plot_axes` and :func:`finish_plot` are the two halves of a
single-axes plot function that every such function shares (the axes to
draw in; the labels, grid, legend and the :class:`control.ControlPlot`).

Examples
--------
>>> from dataclasses import dataclass
>>> @dataclass(frozen=True)
... class Mass(Result):
...     name: str
...     mass: float
...     _units = {"mass": "kg"}
...     def table(self):
...         return [{"name": self.name, "mass": self.mass}]
...     def headline(self):
...         return f"one body of {self.mass:g} kg"
>>> print(Mass("seat", 15.0))
one body of 15 kg
name  mass (kg)
---------------
seat         15
>>> Mass("seat", 15.0).to_dict()["table"]
[{'name': 'seat', 'mass': 15.0}]
"""

from __future__ import annotations

import dataclasses
import html
import importlib
import json
import math
import re
from collections.abc import Mapping, Sequence
from typing import ClassVar

import numpy as np

from ._checks import flag, text_table

__all__ = [
    "Result",
    "cell_text",
    "column_unit",
    "finish_plot",
    "html_table",
    "markdown_table",
    "plot_axes",
    "plot_function_name",
    "to_jsonable",
]

_CAMEL = re.compile(r"(?<!^)(?=[A-Z][a-z])|(?<=[a-z0-9])(?=[A-Z])")


def plot_function_name(cls: type) -> str:
    """The name of the plot function of a result type: ``GroundRun`` -> ``"ground_run_plot"``.

    Parameters
    ----------
    cls : type
        The result class.

    Returns
    -------
    str

    Examples
    --------
    >>> plot_function_name(type("PoleZeroMap", (), {}))
    'pole_zero_map_plot'
    """
    return _CAMEL.sub("_", cls.__name__).lower() + "_plot"


def column_unit(key: str, units: Mapping[str, str] | None = None) -> str:
    """The unit of a table column: from ``units``, else ``"Hz"`` for a key ending ``_hz``.

    Parameters
    ----------
    key : str
        Column key of a :meth:`Result.table` row.
    units : mapping of str to str, optional
        Units by column key.

    Returns
    -------
    str
        The unit, ``""`` where none is known.

    Examples
    --------
    >>> column_unit("frequency_hz"), column_unit("mass", {"mass": "kg"}), column_unit("dof")
    ('Hz', 'kg', '')
    """
    if units and key in units:
        return units[key]
    return "Hz" if key.endswith("_hz") else ""


def _header(key: str, units) -> str:
    unit = column_unit(key, units)
    return f"{key} ({unit})" if unit else key


def cell_text(value) -> str:
    """One table cell as text: four significant digits, complex as ``a ± bj``.

    Parameters
    ----------
    value : object
        A cell of a :meth:`Result.table` row (number, bool, str, None, ...).

    Returns
    -------
    str

    Examples
    --------
    >>> cell_text(3.14159), cell_text(-1.5 + 2.25j), cell_text(None), cell_text(True)
    ('3.142', '-1.5 + 2.25j', '-', 'yes')
    """
    if value is None:
        return "-"
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.4g}"
    if isinstance(value, (complex, np.complexfloating)):
        z = complex(value)
        sign = "-" if z.imag < 0 else "+"
        return f"{z.real:.4g} {sign} {abs(z.imag):.4g}j"
    if isinstance(value, (tuple, list)):
        return ", ".join(cell_text(v) for v in value)
    return str(value)


def _columns(rows: Sequence[Mapping]) -> list[str]:
    keys: list[str] = []
    for row in rows:
        keys.extend(k for k in row if k not in keys)
    return keys


def markdown_table(rows: Sequence[Mapping], units: Mapping[str, str] | None = None) -> str:
    """Rows as a Markdown table, units in the column titles.

    Parameters
    ----------
    rows : sequence of mapping
        Table rows (:meth:`Result.table`).
    units : mapping of str to str, optional
        Units by column key.

    Returns
    -------
    str
        ``""`` for no rows.

    Examples
    --------
    >>> print(markdown_table([{"dof": "y_s", "mass": 15.0}], {"mass": "kg"}))
    | dof | mass (kg) |
    |---|---:|
    | y_s | 15 |
    """
    if not rows:
        return ""
    keys = _columns(rows)
    align = ["---:" if all(isinstance(r.get(k), (int, float, np.number)) and not isinstance(r.get(k), bool)
                            for r in rows if r.get(k) is not None) else "---" for k in keys]
    out = ["| " + " | ".join(_header(k, units) for k in keys) + " |", "|" + "|".join(align) + "|"]
    out += ["| " + " | ".join(cell_text(r.get(k)).replace("|", "\\|") for k in keys) + " |" for r in rows]
    return "\n".join(out)


def html_table(rows: Sequence[Mapping], units: Mapping[str, str] | None = None, *,
               max_rows: int = 60) -> str:
    """Rows as an HTML table, units in the column titles, at most ``max_rows`` shown.

    Parameters
    ----------
    rows : sequence of mapping
        Table rows (:meth:`Result.table`).
    units : mapping of str to str, optional
        Units by column key.
    max_rows : int, optional
        Rows shown; the rest are counted in a last line (default 60).

    Returns
    -------
    str
        ``""`` for no rows.

    Examples
    --------
    >>> html_table([{"dof": "y_s", "mass": 15.0}], {"mass": "kg"})[:40]
    '<table class="aircraft-ss"><thead><tr><t'
    """
    if not rows:
        return ""
    keys = _columns(rows)
    head = "".join(f"<th>{html.escape(_header(k, units))}</th>" for k in keys)
    body = []
    for r in rows[:max_rows]:
        cells = []
        for k in keys:
            v = r.get(k)
            numeric = isinstance(v, (int, float, complex, np.number)) and not isinstance(v, bool)
            style = ' style="text-align:right"' if numeric else ""
            cells.append(f"<td{style}>{html.escape(cell_text(v))}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    more = (f'<tr><td colspan="{len(keys)}">... {len(rows) - max_rows} more rows '
            f"(<code>.table()</code> or <code>.to_pandas()</code> has them all)</td></tr>"
            if len(rows) > max_rows else "")
    return (f'<table class="aircraft-ss"><thead><tr>{head}</tr></thead>'
            f"<tbody>{''.join(body)}{more}</tbody></table>")


def to_jsonable(value):
    """``value`` as plain JSON types: arrays as lists, complex as ``{"re", "im"}``, NaN as None.

    Parameters
    ----------
    value : object
        Numbers, strings, arrays, mappings, sequences, dataclasses.

    Returns
    -------
    object
        Built from dict, list, str, int, float, bool and None only.

    Examples
    --------
    >>> to_jsonable({"p": np.array([1 + 2j]), "f": np.float64(2.5), "x": float("nan")})
    {'p': [{'re': 1.0, 'im': 2.0}], 'f': 2.5, 'x': None}
    """
    if value is None or isinstance(value, (str, bool)):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    if isinstance(value, (complex, np.complexfloating)):
        z = complex(value)
        return {"re": to_jsonable(z.real), "im": to_jsonable(z.imag)}
    if isinstance(value, np.ndarray):
        return [to_jsonable(v) for v in value.tolist()] if value.ndim else to_jsonable(value.item())
    if isinstance(value, Mapping):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, Result):
        return value.to_dict()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: to_jsonable(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, (list, tuple, set, frozenset)):
        return [to_jsonable(v) for v in value]
    return str(value)


# ---------------------------------------------------------------------------
# the plot path


def plot_axes(ax=None, fig=None, **subplots):
    """The one axes a single-axes plot function draws in.

    Parameters
    ----------
    ax : matplotlib.axes.Axes, optional
        Drawn in when given.
    fig : matplotlib.figure.Figure, optional
        Without ``ax``: its first axes, or a new one added to it.
    **subplots
        For a new figure (neither given): passed to
        :func:`matplotlib.pyplot.subplots` (constrained layout by default).

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    ValueError
        If ``ax`` belongs to another figure than ``fig``.
    """
    if ax is not None:
        if fig is not None and ax.figure is not fig:
            raise ValueError("plot: ax belongs to another figure than fig; give one of them")
        return ax
    if fig is not None:
        return fig.axes[0] if fig.axes else fig.add_subplot()
    import matplotlib.pyplot as plt

    subplots.setdefault("layout", "constrained")
    return plt.subplots(**subplots)[1]


def finish_plot(ax, lines, *, xlabel: str, ylabel: str, title: str | None = None,
                legend: bool | str = "best", grid: bool = True):
    """Label a single-axes plot and wrap it as a :class:`control.ControlPlot`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes drawn in.
    lines : list of artists
        What was drawn.
    xlabel, ylabel : str
        Axis labels, with units in brackets.
    title : str, optional
        Axes title (medium font).
    legend : bool or str, optional
        Legend location, or False for none; a legend is drawn only where an
        artist has a label (default ``"best"``).
    grid : bool, optional
        Light grid (default True).

    Returns
    -------
    control.ControlPlot
        ``lines`` in a (1, 1) array beside the axes, the figure and the legend.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> ax = plot_axes()
    >>> cplt = finish_plot(ax, ax.plot([0, 1], [0, 1], label="a"), xlabel="time (s)", ylabel="x (m)")
    >>> cplt.axes[0, 0] is ax, cplt.legend is not None
    (True, True)
    >>> plt.close("all")
    """
    import control

    grid = flag("grid", grid)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title is not None:
        ax.set_title(title, fontsize="medium")
    if grid:
        ax.grid(alpha=0.3)
    leg = None
    if legend and any(not str(a.get_label()).startswith("_") for a in lines):
        leg = ax.legend(loc="best" if legend is True else legend, fontsize="small")
    arr = np.empty((1, 1), dtype=object)
    arr[0, 0] = list(lines)
    axes = np.empty((1, 1), dtype=object)
    axes[0, 0] = ax
    return control.ControlPlot(arr, axes, ax.figure, legend=leg)


# ---------------------------------------------------------------------------


class Result:
    """Base of every result class: table, text, rich display, exports, plot.

    Subclasses (usually frozen dataclasses) define :meth:`table`, and may set
    ``_units`` (column key -> unit), ``_plot`` (the plot function's name in the
    class's module, or ``"module:function"``) and override :meth:`headline`
    and :meth:`verdicts`; a class with a hand-made report keeps its own
    :meth:`text`.
    """

    _units: ClassVar[Mapping[str, str]] = {}
    _plot: ClassVar[str | None] = None

    # -- the content -------------------------------------------------------
    def table(self) -> list[dict]:
        """Rows as dicts, SI values (the package's ``table()`` convention).

        The default is one row of the result's scalar fields (numbers and
        strings); result types with rows override it.

        Returns
        -------
        list of dict
        """
        row = {}
        if dataclasses.is_dataclass(self):
            for f in dataclasses.fields(self):
                v = getattr(self, f.name)
                if isinstance(v, (str, bool, int, float, complex, np.number, np.bool_)) or v is None:
                    row[f.name] = v.item() if isinstance(v, (np.number, np.bool_)) else v
        return [row] if row else []

    def display_rows(self) -> list[dict]:
        """The rows shown by the rich display and exported by :meth:`to_pandas` (default :meth:`table`).

        Returns
        -------
        list of dict
        """
        return self.table()

    def column_units(self) -> dict:
        """The unit of each column of :meth:`display_rows` (``""`` where none).

        Returns
        -------
        dict of str to str
        """
        return {k: column_unit(k, self._units) for k in _columns(self.display_rows())}

    def headline(self) -> str:
        """One line saying what the result is.

        Returns
        -------
        str
        """
        first = str(self.text()).splitlines() if type(self).text is not Result.text else []
        if first:
            return first[0]
        n = len(self.display_rows())
        return f"{_CAMEL.sub(' ', type(self).__name__).lower()}: {n} row{'s' if n != 1 else ''}"

    def verdicts(self) -> list[str]:
        """The result's judgements in words (a comfort class, a limit met or not); none by default.

        Returns
        -------
        list of str
        """
        return []

    # -- text --------------------------------------------------------------
    def text(self) -> str:
        """The summary, the table (units in the column titles) and the verdicts, as plain text.

        Returns
        -------
        str
        """
        rows = self.display_rows()
        out = [self.headline()]
        if rows:
            keys = _columns(rows)
            out.append(text_table([_header(k, self._units) for k in keys],
                                  [[cell_text(r.get(k)) for k in keys] for r in rows]))
        out += self.verdicts()
        return "\n".join(out)

    def __str__(self) -> str:
        return self.text()

    def markdown(self) -> str:
        """The summary (bold), the table and the verdicts in Markdown.

        Returns
        -------
        str
        """
        out = [f"**{self.headline()}**"]
        table = markdown_table(self.display_rows(), self._units)
        if table:
            out += ["", table]
        verdicts = self.verdicts()
        if verdicts:
            out += [""] + [f"- {v}" for v in verdicts]
        return "\n".join(out)

    def _repr_markdown_(self) -> str:
        return self.markdown()

    def _repr_html_(self) -> str:
        verdicts = "".join(f"<li>{html.escape(v)}</li>" for v in self.verdicts())
        return (f'<div class="aircraft-ss-result"><p><b>{html.escape(self.headline())}</b> '
                f"<small>({html.escape(type(self).__name__)})</small></p>"
                f"{html_table(self.display_rows(), self._units)}"
                + (f"<ul>{verdicts}</ul>" if verdicts else "") + "</div>")

    # -- exports -----------------------------------------------------------
    def to_pandas(self):
        """The rows as a :class:`pandas.DataFrame` (``attrs`` hold the units and summary).

        Returns
        -------
        pandas.DataFrame
            One row per :meth:`display_rows` row, columns by key in SI;
            ``df.attrs["units"]`` maps each column to its unit,
            ``df.attrs["summary"]`` is :meth:`headline`.

        Raises
        ------
        ImportError
            Without pandas (install the ``aircraft_ss[pandas]`` extra).
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("to_pandas needs pandas: pip install 'aircraft_ss[pandas]'") from None
        rows = self.display_rows()
        df = pd.DataFrame(rows, columns=_columns(rows))
        df.attrs["units"] = self.column_units()
        df.attrs["summary"] = self.headline()
        return df

    def to_dict(self) -> dict:
        """The result for scripts: type, summary, verdicts, units and rows, in JSON types.

        Returns
        -------
        dict
            ``{"type", "summary", "verdicts", "units", "table"}``; complex
            values as ``{"re", "im"}``, non-finite numbers as None.
        """
        return {"type": type(self).__name__, "summary": self.headline(), "verdicts": self.verdicts(),
                "units": self.column_units(), "table": to_jsonable(self.display_rows())}

    def to_json(self, **kwargs) -> str:
        """:meth:`to_dict` as a JSON string.

        Parameters
        ----------
        **kwargs
            Passed to :func:`json.dumps` (``indent=2``).

        Returns
        -------
        str
        """
        return json.dumps(self.to_dict(), **kwargs)

    # -- the one plot path -------------------------------------------------
    @classmethod
    def plot_function(cls):
        """The plot function of this result type (``<name>_plot``, or the one ``_plot`` names).

        Returns
        -------
        callable
            Called as ``f(result, *args, ax=None, fig=None, **kw)``, returns a
            :class:`control.ControlPlot`.

        Raises
        ------
        TypeError
            If the result type draws nothing (neither it nor a base class has
            a plot function).
        """
        tried = []
        for klass in cls.__mro__:                   # a subclass draws as its base unless it has its own
            if klass in (Result, object) or not issubclass(klass, Result):
                continue
            name = klass.__dict__.get("_plot") or plot_function_name(klass)
            module, _, func = name.rpartition(":")
            mod = importlib.import_module(module or klass.__module__)
            fn = getattr(mod, func, None)
            if callable(fn):
                return fn
            tried.append(f"{mod.__name__}.{func}")
        raise TypeError(f"{cls.__name__} has no plot: none of {', '.join(tried)}")

    def plot(self, *args, ax=None, fig=None, **kwargs):
        """Draw the result: hand off to the plot function of its type.

        Parameters
        ----------
        *args
            What the plot function takes before its keywords (a signal name ...).
        ax : matplotlib.axes.Axes, optional
            Axes to draw in (single-axes plots; the first axes of several).
        fig : matplotlib.figure.Figure, optional
            Figure to draw in; a new one if neither is given.
        **kwargs
            Passed on (``title=...``, the plot's own options).

        Returns
        -------
        control.ControlPlot

        Notes
        -----
        A leading positional axes is taken as ``ax`` (``result.plot(ax)``), a
        leading positional figure as ``fig``.
        """
        if args and ax is None and _is_axes(args[0]):
            ax, args = args[0], args[1:]
        elif args and fig is None and _is_figure(args[0]):
            fig, args = args[0], args[1:]
        return type(self).plot_function()(self, *args, ax=ax, fig=fig, **kwargs)


def _is_figure(obj) -> bool:
    return hasattr(obj, "add_subplot") and hasattr(obj, "subfigures")    # a Figure or a SubFigure


def _is_axes(obj) -> bool:
    return hasattr(obj, "get_figure") and hasattr(obj, "plot") and hasattr(obj, "set_xlabel")
