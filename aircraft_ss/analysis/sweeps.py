"""Parameter sweeps: many variants of one model solved as one batched eigenproblem."""

from __future__ import annotations

import time
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.optimize

from ..algorithms.blasthreads import blas_threads
from ..algorithms.eigen import batched_eigh, track_modes
from ..exceptions import ModelError
from ..model.assembly import Assembly, assemble
from ..model.conditioning import (
    FREE_BODY_TOL,
    RESOLUTION_ERROR,
    RESOLUTION_WARNING,
    eigenvalue_resolution,
    element_rows,
    free_motions,
)
from ..model.description import Description, parameter_matrix
from ..results import Result

__all__ = ['SweepResult', 'sweep', 'SweepDesign', 'as_description', 'sweep_design', 'solve_variants']

#: SI unit of each parameter dimension, for labels.
UNITS = {"mass": "kg", "inertia": "kg*m^2", "stiffness": "N/m", "damping": "N*s/m",
         "length": "m"}

#: The one free-body tolerance, shared with :class:`~aircraft_ss.model.Model`
#: (see :func:`~aircraft_ss.model.free_motions`).
SINGULAR = FREE_BODY_TOL

_DAMPING = {True: "modal", "modal": "modal", "exact": "exact", False: None, None: None}


# ---------------------------------------------------------------------------
# the design: names, paths and N rows of parameter values


def as_description(model) -> Description:
    """The description of a model, or the description itself.

    Parameters
    ----------
    model : Model or Description
        A model (any variant) or a model description.

    Returns
    -------
    Description
        ``model`` itself if it is a description, else ``model.description``.

    Raises
    ------
    ValueError
        If ``model`` is neither.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> as_description(paper_model()).dofs[0]
    'y_tn'
    """
    if isinstance(model, Description):
        return model
    desc = getattr(model, "description", None)
    if not isinstance(desc, Description):
        raise ValueError(f"model must be a Model or a Description, got {type(model).__name__}")
    return desc


@dataclass(frozen=True)
class SweepDesign:
    """The N variants of a sweep: parameter names, their description paths and values.

    Attributes
    ----------
    names : tuple of str
        The parameter names as given (paths or symbols), in order.
    paths : dict of str to tuple of str
        Description paths each name sets.
    arrays : dict of str to ndarray, shape (N,)
        Values of each name (SI: kg, kg*m^2, N/m, N*s/m, m), one per variant.
    values : ndarray, shape (N, n_parameters)
        Full parameter matrix of the variants, the columns in the order of
        ``Description.parameters`` (for :func:`aircraft_ss.model.assembly.assemble`).
    """

    names: tuple[str, ...]
    paths: dict[str, tuple[str, ...]]
    arrays: dict[str, np.ndarray]
    values: np.ndarray  # (N, n_parameters)

    def at(self, i: int) -> str:
        """The values of one variant, for a message.

        Parameters
        ----------
        i : int
            Variant index (0 ... N - 1).

        Returns
        -------
        str
            ``"name=value, ..."`` (SI values, 6 significant digits).
        """
        return ", ".join(f"{name}={self.arrays[name][i]:.6g}" for name in self.names)


def _more_invalid(bad: np.ndarray, shown: int = 10) -> str:
    """`` (also invalid: 5, 9, ...)`` for the invalid variants after the first."""
    rest = np.flatnonzero(bad)[1:]
    if not rest.size:
        return ""
    listing = ", ".join(str(int(i)) for i in rest[:shown])
    if rest.size > shown:
        listing += f", ... ({rest.size} in all)"
    return f" (also invalid: variants {listing})"


def sweep_design(desc: Description, params, what: str = "sweep variant") -> SweepDesign:
    """The N variants that ``params`` describe, checked.

    Parameters
    ----------
    desc : Description
        The model description whose values are changed.
    params : dict of str to array_like
        Values by description path or reference symbol, each a scalar or
        N values in SI units (kg, kg*m^2, N/m, N*s/m, m), as for :func:`sweep`.
    what : str, optional
        What a variant is called in the messages (default ``"sweep variant"``;
        ``"sample"`` for :func:`aircraft_ss.analysis.population.pilot_population`).

    Returns
    -------
    SweepDesign
        Names, paths, per-name values and the (N, n_parameters) parameter matrix.

    Raises
    ------
    ValueError
        For malformed ``params`` (not a mapping, empty, not numbers, arrays
        of different lengths, two names setting one value).
    ModelError
        For an unknown name, or a value that is not finite or not positive
        (not negative for a damping), naming the first such variant.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> design = sweep_design(paper_model().description, {"k_fs": [3e4, 4e4]})
    >>> design.values.shape[0], design.at(1)
    (2, 'k_fs=40000')
    """
    if not isinstance(params, Mapping):
        raise ValueError(f"params must be a mapping of parameter name to values, "
                         f"got {type(params).__name__}")
    if not params:
        raise ValueError("params is empty: give at least one parameter to sweep")
    paths: dict[str, tuple[str, ...]] = {}
    owner: dict[str, str] = {}
    raw: dict[str, np.ndarray] = {}
    for name, value in params.items():
        if not isinstance(name, str):
            raise ValueError(f"params: parameter names must be strings, got {name!r}")
        paths[name] = desc.resolve(name)  # ModelError listing the known names
        for path in paths[name]:
            if path in owner:
                raise ValueError(f"params: {name!r} and {owner[path]!r} both set {path}")
            owner[path] = name
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"params[{name!r}]: expected numbers, got {value!r}") from None
        if arr.ndim > 1:
            raise ValueError(f"params[{name!r}]: expected a 1-D array of values, got shape {arr.shape}")
        raw[name] = arr
    lengths = {name: a.size for name, a in raw.items() if a.ndim == 1}
    if len(set(lengths.values())) > 1:
        listing = ", ".join(f"{name}: {size}" for name, size in lengths.items())
        raise ValueError(f"params: all arrays must have the same length N; got {listing} values")
    N = next(iter(lengths.values())) if lengths else 1
    if N == 0:
        raise ValueError(f"params: empty sweep ({', '.join(lengths)} have no values)")
    arrays = {name: np.broadcast_to(a, (N,)).copy() for name, a in raw.items()}
    values = parameter_matrix(desc, N)
    col = {p: i for i, p in enumerate(desc.parameters)}
    for name, arr in arrays.items():
        for path in paths[name]:
            dim = desc.parameters[path].dimension
            finite = np.isfinite(arr)
            bad = ~finite | ((arr < 0) if dim == "damping" else (arr <= 0))
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                need = "finite" if not finite[i] else (
                    "not negative" if dim == "damping" else "positive")
                raise ModelError(
                    f"{what} {i}: {name} ({path}) = {arr[i]!r}, but a {dim} must be {need}"
                    + _more_invalid(bad))
            values[:, col[path]] = arr
    return SweepDesign(tuple(params), paths, arrays, values)


# ---------------------------------------------------------------------------
# sweeps


@dataclass(frozen=True, eq=False)
class SweepResult(Result):
    """Natural frequencies (and more) of N variants of one model.

    Attributes
    ----------
    params : dict of str to ndarray, shape (N,)
        The swept values (SI), by the names given.
    paths : dict of str to tuple of str
        The description paths each name sets.
    dimensions : dict of str to str
        ``"mass"``, ``"stiffness"``, ... of each name.
    omega : ndarray, shape (N, n)
        Undamped natural frequencies (rad/s); column ``i`` is tracked mode
        ``i`` if ``tracked``, else the ``i``-th lowest.
    damping_ratios : ndarray, shape (N, n), or None
        Damping ratios (-) of the same columns; see ``damping_method``.
    damping_method : str or None
        ``"modal"``: the proportional-damping estimate
        ``zeta_i = (S^T C S)_ii / (2 omega_i)``; ``"exact"``: from the poles of
        the damped first-order system; None: not computed.
    poles : ndarray, shape (N, n, 2), complex, or None
        With ``damping_method="exact"``, the two poles (rad/s) of each mode: a
        conjugate pair (positive imaginary part first) or, for an overdamped
        mode, two real poles (slower first).
    shapes : ndarray, shape (N, n, n), or None
        Mass-normalised mode shapes (columns as ``omega``), if asked for.
    dofs : tuple of str
        DOF names, the rows of ``shapes``.
    tracked : bool
        Whether the columns were ordered by MAC tracking.
    mac : ndarray, shape (N, n), or None
        With tracking, the MAC of each tracked mode between consecutive
        variants (see :func:`track_modes`).
    timings : dict of str to float
        Wall-clock seconds of ``"assemble"``, ``"solve"``, ``"damping"`` and
        ``"track"``.
    """

    params: dict[str, np.ndarray]
    paths: dict[str, tuple[str, ...]]
    dimensions: dict[str, str]
    omega: np.ndarray
    damping_ratios: np.ndarray | None
    damping_method: str | None
    poles: np.ndarray | None
    shapes: np.ndarray | None
    dofs: tuple[str, ...]
    tracked: bool
    mac: np.ndarray | None
    model_name: str = ""
    timings: dict[str, float] = field(default_factory=dict)
    dominant: tuple[str, ...] | None = None

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Undamped natural frequencies (Hz), shape (N, n).

        Returns
        -------
        ndarray, shape (N, n)
            ``omega / (2 pi)`` (Hz), columns as ``omega`` (tracked modes or
            ascending frequency).
        """
        return self.omega / (2 * np.pi)

    @property
    def n_variants(self) -> int:
        """Number of variants N.

        Returns
        -------
        int
            The number of rows of ``omega`` (one per variant).
        """
        return self.omega.shape[0]

    def to_dict(self) -> dict:
        """Plain-Python (JSON-ready) content: lists, floats and strings; SI and Hz.

        Returns
        -------
        dict
            ``"model"`` (str, the description name), ``"params"`` (name ->
            list of the N swept values, SI), ``"paths"`` (name -> list of
            description paths), ``"dofs"`` (list of str), ``"tracked"``
            (bool), ``"frequencies_hz"`` (N x n nested lists, Hz),
            ``"damping_method"`` (``"modal"``, ``"exact"`` or None),
            ``"damping_ratios"`` (N x n, -), ``"shapes"`` (N x n x n,
            mass-normalised: m or rad per unit modal coordinate),
            ``"mac"`` (N x n, -), each None if not computed, ``"timings"``
            (str -> s); and, only with ``damping_method="exact"``, ``"poles"``:
            ``{"real": ..., "imag": ...}``, N x n x 2 nested lists (rad/s);
            and, as every result's (:meth:`aircraft_ss.results.Result.to_dict`),
            ``"type"``, ``"summary"``, ``"verdicts"``, ``"units"`` and ``"table"``.
            ``omega`` (rad/s) and ``dimensions`` are not included.

        Examples
        --------
        >>> import json
        >>> from aircraft_ss import paper_model
        >>> d = sweep(paper_model("pilot"), {"k_fs": [20e3, 40e3]}).to_dict()
        >>> d["params"], d["paths"]
        ({'k_fs': [20000.0, 40000.0]}, {'k_fs': ['links.seat_suspension.k']})
        >>> len(d["frequencies_hz"]), len(d["frequencies_hz"][0]), d["shapes"]
        (2, 5, None)
        >>> type(json.dumps(d))
        <class 'str'>
        """
        def tolist(a):
            return None if a is None else np.asarray(a).tolist()

        out = {
            "model": self.model_name,
            "params": {k: v.tolist() for k, v in self.params.items()},
            "paths": {k: list(v) for k, v in self.paths.items()},
            "dofs": list(self.dofs),
            "tracked": self.tracked,
            "frequencies_hz": tolist(self.frequencies_hz),
            "damping_method": self.damping_method,
            "damping_ratios": tolist(self.damping_ratios),
            "shapes": tolist(self.shapes),
            "mac": tolist(self.mac),
            "timings": dict(self.timings),
        }
        if self.poles is not None:
            out["poles"] = {"real": self.poles.real.tolist(), "imag": self.poles.imag.tolist()}
        # and what every result's to_dict has: type, summary, verdicts, units and rows
        out.update(Result.to_dict(self))
        return out

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        how = "tracked by MAC" if self.tracked else "sorted by frequency"
        lines = [f"Modal sweep of {self.n_variants} variants"
                 + (f" of {self.model_name!r}" if self.model_name else "")
                 + f", {self.omega.shape[1]} modes, {how}"]
        if self.tracked and self.mac is not None and self.n_variants > 1:
            lines[0] += f" (lowest step MAC {self.mac[1:].min():.3f})"
        for name, v in self.params.items():
            path = ", ".join(self.paths[name])
            label = name if path == name else f"{name} ({path})"
            lines.append(f"  {label}: {v[0]:.6g} ... {v[-1]:.6g} {UNITS[self.dimensions[name]]}"
                         f" (min {v.min():.6g}, max {v.max():.6g})")
        f = self.frequencies_hz
        head = f"{'mode':>4} {'first (Hz)':>11} {'last (Hz)':>10} {'min (Hz)':>9} {'max (Hz)':>9}"
        if self.damping_ratios is not None:
            head += f" {'zeta min':>9} {'zeta max':>9}"
        lines.append(head)
        for i in range(f.shape[1]):
            row = (f"{i + 1:>4} {f[0, i]:>11.3f} {f[-1, i]:>10.3f} "
                   f"{f[:, i].min():>9.3f} {f[:, i].max():>9.3f}")
            if self.damping_ratios is not None:
                z = self.damping_ratios[:, i]
                row += f" {z.min():>9.3f} {z.max():>9.3f}"
            lines.append(row)
        if self.damping_method:
            lines.append(f"damping ratios: {self.damping_method}"
                         + (" (proportional-damping estimate)" if self.damping_method == "modal" else
                            " (from the poles of the damped system)"))
        return "\n".join(lines)

    def table(self) -> list[dict]:
        """One row per mode: its frequency (Hz) at the first and last variant, its range (and damping ratios).

        Returns
        -------
        list of dict
            ``mode``, ``first_hz``, ``last_hz``, ``min_hz``, ``max_hz`` and,
            where computed, ``zeta_min`` and ``zeta_max`` (-).
        """
        f = self.frequencies_hz
        rows = []
        for i in range(f.shape[1]):
            row = {"mode": i + 1, "first_hz": float(f[0, i]), "last_hz": float(f[-1, i]),
                   "min_hz": float(f[:, i].min()), "max_hz": float(f[:, i].max())}
            if self.damping_ratios is not None:
                row["zeta_min"] = float(self.damping_ratios[:, i].min())
                row["zeta_max"] = float(self.damping_ratios[:, i].max())
            rows.append(row)
        return rows


def sweep_result_plot(result, param=None, modes=None, *, ax=None, fig=None):
    """Natural frequency (Hz) against a swept parameter.

    Parameters
    ----------
    result : SweepResult
        The result to draw.
    param : str, optional
        Which swept name to put on the x axis (default: the first).
    modes : list of int, optional
        1-based columns to draw (default all).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure is made if omitted.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).

    Returns
    -------
    control.ControlPlot
        One axes: natural frequency (Hz) against the parameter (its SI
        unit); every mode its own colour and line style, labelled with
        its dominant DOF (at the first variant), the legend beside the
        axes.
    """
    if ax is None and fig is not None:        # a given figure: its first axes, or a new one
        from ..results import plot_axes

        ax = plot_axes(None, fig)
    import matplotlib.pyplot as plt

    from ..plotting import control_plot

    param = next(iter(result.params)) if param is None else param
    if param not in result.params:
        raise ValueError(f"param {param!r} was not swept; swept are {', '.join(result.params)}")
    n = result.omega.shape[1]
    modes = list(range(1, n + 1)) if modes is None else list(modes)
    for m in modes:
        if not 1 <= m <= n:
            raise ValueError(f"mode {m} out of range 1..{n}")
    x = result.params[param]
    ordered = result.n_variants > 1 and (np.all(np.diff(x) > 0) or np.all(np.diff(x) < 0))
    if ax is None:
        _, ax = plt.subplots(figsize=(8.5, 4.5), layout="constrained")
    colors = plt.get_cmap("tab20")(np.linspace(0, 1, 20))
    dashes = ("-", "--", "-.", ":")
    lines = []
    for k, m in enumerate(modes):
        c = colors[(2 * k) % 20 if k < 10 else (2 * k + 1) % 20]
        style = dict(lw=1.5, ls=dashes[k % 4]) if ordered else dict(ls="none", marker=".", ms=3)
        dof = f" ({result.dominant[m - 1]})" if result.dominant else ""
        lines.extend(ax.plot(x, result.frequencies_hz[:, m - 1], color=c,
                             label=f"mode {m}{dof}", **style))
    ax.set_xlabel(f"{param} ({UNITS[result.dimensions[param]]})")
    ax.set_ylabel("natural frequency (Hz)")
    ax.set_title("tracked modes" if result.tracked else "modes sorted by frequency")
    ax.grid(alpha=0.3)
    legend = None
    if len(modes) <= 24:
        legend = ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return control_plot([lines], [[ax]], ax.figure, legend)


def solve_variants(design: SweepDesign, a: Assembly, vectors: bool, what: str = "sweep variant",
                   beams: bool = False):
    """Undamped eigenproblems of the N assembled variants, with the free-body and resolution checks.

    Parameters
    ----------
    design : SweepDesign
        The variants (for the messages).
    a : Assembly
        Their batched assembly (``M``, ``K`` of shape (N, n, n)).
    vectors : bool
        Also return the mass-normalised mode shapes.
    what : str, optional
        What a variant is called in the messages (default ``"sweep variant"``).
    beams : bool, optional
        The model has beam elements: motions that deflect no link but bend a
        beam are not free (default False).

    Returns
    -------
    w2 : ndarray, shape (N, n)
        Squared natural frequencies (rad^2/s^2), ascending per variant.
    S : ndarray, shape (N, n, n) or None
        Mass-normalised mode shapes (columns), or None without ``vectors``.

    Raises
    ------
    ModelError
        For a variant with a free body, or whose slowest mode cannot be
        resolved in floating point (a RuntimeWarning when it is resolved
        only coarsely).
    """
    free = _free_variants(design, a, beams)
    if free.any():
        i = int(np.flatnonzero(free)[0])
        raise ModelError(
            f"{what} {i} ({design.at(i)}): the model has a free body (a motion that deflects "
            f"no link)" + _more_invalid(free))
    w2, S = batched_eigh(a.K, a.M, vectors=vectors)
    error = eigenvalue_resolution(w2)
    bad = ~(error <= RESOLUTION_ERROR)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ModelError(
            f"{what} {i} ({design.at(i)}): the slowest mode cannot be resolved in floating point "
            f"(smallest omega^2 = {w2[i, 0]:.3g}, largest {w2[i, -1]:.3g} rad^2/s^2): the "
            f"stiffness-to-mass ratios span too wide a range" + _more_invalid(bad))
    if (error > RESOLUTION_WARNING).any():
        i = int(np.argmax(error))
        warnings.warn(f"{what} {i} ({design.at(i)}): the slowest natural frequency is resolved "
                      f"only to about {error[i] / 2:.1e} (relative)", RuntimeWarning, stacklevel=3)
    return w2, S


def _distinct_rows(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices of one row of each distinct value of ``X`` (N, m) and each row's group.

    Exact: rows are grouped by a random projection and every row is then
    compared with its group's representative; on a collision the rows are
    sorted (:func:`numpy.unique`); a value that is not finite gives one group
    per row.
    """
    N = X.shape[0]
    if N == 1 or (X == X[0]).all():
        return np.zeros(1, dtype=int), np.zeros(N, dtype=int)
    if not np.isfinite(X).all():
        return np.arange(N), np.arange(N)
    h = X @ np.random.default_rng(0).standard_normal(X.shape[1])
    _, rep, group = np.unique(h, return_index=True, return_inverse=True)
    group = group.reshape(N)
    if not (X == X[rep[group]]).all():
        _, rep, group = np.unique(X, axis=0, return_index=True, return_inverse=True)
        group = group.reshape(N)
    return rep, group


def _free_variants(design: SweepDesign, a: Assembly, beams: bool) -> np.ndarray:
    """Which variants have a free body, the geometry tested once per distinct geometry.

    The test depends on the link deflection vectors ``U`` alone (and, with
    beam elements, on the beams' values): the link stiffnesses, dampings and
    masses a sweep changes cannot free a body, so each distinct geometry is
    tested once (:func:`~aircraft_ss.model.free_motions`) and its verdict
    shared by the variants that have it.
    """
    N = a.U.shape[0]
    key = a.U.reshape(N, -1)
    if beams:              # beam elements stiffen motions that deflect no link
        swept = [design.arrays[name][:, None] for name in design.names
                 if any(path.startswith("beams.") for path in design.paths[name])]
        key = np.concatenate([key, *swept], axis=1)
    rep, group = _distinct_rows(key)
    U = a.U[rep]
    if beams:
        U = np.concatenate([U, element_rows(a.K[rep], U, a.k[rep])], axis=1)
    free, _ = free_motions(U)
    return free[group]


def _exact_poles(omega: np.ndarray, S: np.ndarray, C: np.ndarray) -> np.ndarray:
    """The two poles of each undamped mode, shape (N, n, 2), by modal projection."""
    N, n = omega.shape
    Cm = np.swapaxes(S, 1, 2) @ C @ S  # modal damping matrix (1/s)
    A = np.zeros((N, 2 * n, 2 * n))
    A[:, :n, n:] = np.eye(n)
    A[:, n + np.arange(n), np.arange(n)] = -omega ** 2
    A[:, n:, n:] = -Cm
    lam, vec = np.linalg.eig(A)
    lam = lam.astype(complex)
    q = np.abs(vec[:, :n, :]) ** 2  # modal participation of each pole
    q /= q.sum(axis=1, keepdims=True)
    owner = np.argmax(q, axis=1)  # (N, 2n)
    # poles grouped by owning mode: sort by magnitude, then (stably) by owner
    by_mag = np.argsort(np.abs(lam), axis=1)
    by_owner = np.take_along_axis(by_mag, np.argsort(np.take_along_axis(owner, by_mag, 1), 1,
                                                     kind="stable"), 1)
    poles = np.take_along_axis(lam, by_owner, 1).reshape(N, n, 2)
    counts_ok = (np.sort(owner, axis=1) == np.repeat(np.arange(n), 2)).all(axis=1)
    a, b = poles[..., 0], poles[..., 1]
    both_real = (a.imag == 0) & (b.imag == 0)
    conjugate = (a.imag != 0) & (np.abs(a - b.conj()) <= 1e-8 * np.abs(a))
    ok = counts_ok & (both_real | conjugate).all(axis=1)
    for k in np.flatnonzero(~ok):  # ambiguous projections: assign by the Hungarian algorithm
        poles[k] = _pair_poles(lam[k], q[k])
    # order within a mode: complex -> positive imaginary part first; real -> slower first
    a, b = poles[..., 0].copy(), poles[..., 1].copy()
    swap = np.where(a.imag != 0, a.imag < b.imag, np.abs(a) > np.abs(b))
    poles[..., 0] = np.where(swap, b, a)
    poles[..., 1] = np.where(swap, a, b)
    return poles


def _pair_poles(lam: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Assign 2n poles to n modes: conjugate pairs first, then real poles two by two."""
    n = q.shape[0]
    out = np.empty((n, 2), dtype=complex)
    upper = np.flatnonzero(lam.imag > 0)
    real = np.flatnonzero(lam.imag == 0)
    rows, cols = scipy.optimize.linear_sum_assignment(-q[:, upper])
    for r, c in zip(rows, cols):
        out[r] = lam[upper[c]], lam[upper[c]].conjugate()
    rest = np.setdiff1d(np.arange(n), rows)
    if len(rest):
        rr, cc = scipy.optimize.linear_sum_assignment(-np.vstack([q[rest][:, real]] * 2))
        slots = {}
        for r, c in zip(rr, cc):
            slots.setdefault(rest[r % len(rest)], []).append(lam[real[c]])
        for mode, pair in slots.items():
            out[mode] = pair
    return out


def sweep(model, params: Mapping[str, object], modes: bool = False, damping_method="modal",
          track: bool = True) -> SweepResult:
    """Natural frequencies of N variants of a model, batched.

    Parameters
    ----------
    model : Model or Description
        The model (any variant) whose description values are changed.
    params : dict of str to array_like
        Values to change, by description path (``"links.seat_suspension.k"``,
        ``"bodies.y_h.mass"``, ``"points.seat_mount.forward"``) or reference
        symbol (``"k_fs"``, ``"m_h"``, ``"l_p"``; a symbol naming several
        values, such as ``"l_t"``, changes them together), each an array of
        N values in SI units (N/m, kg, kg*m^2, N*s/m, m): row ``k`` of all
        arrays together is variant ``k``, a full N-row design. A scalar is
        used for every variant.
    modes : bool, optional
        Also return the mass-normalised mode shapes (default False).
    damping_method : {"modal", "exact", None}, optional
        How to compute the damping ratios: ``"modal"`` (default, also
        ``True``) the proportional-damping estimate; ``"exact"`` from the
        poles of the damped system; ``None`` (also ``False``) not at all.
    track : bool, optional
        Order the columns by mode identity (MAC tracking, default True);
        meaningful for a 1-D ordered sweep only. With False the columns are
        sorted by frequency in each variant (use it for a Monte Carlo design).

    Returns
    -------
    SweepResult
        ``frequencies_hz`` (N, n) in Hz, ``omega`` in rad/s,
        ``damping_ratios`` (N, n), ``shapes`` (N, n, n) if asked.

    Raises
    ------
    ModelError
        For an unknown parameter name (the message lists the known paths and
        symbols), or a variant whose values make the model invalid (not
        finite, not positive where a positive value is needed, or a singular
        K); the message names the variant index and the parameter.
    ValueError
        For an empty sweep, arrays of different lengths, a value set twice
        (by a path and by a symbol), or a bad ``damping_method``.

    Notes
    -----
    The N parameter rows are assembled by one call of
    :func:`aircraft_ss.model.assembly.assemble` and the N undamped problems
    ``(K - omega^2 M) s = 0`` solved by one batched symmetric eigensolver
    call (:func:`batched_eigh`); only the eigenvalues are computed when
    neither shapes, damping nor tracking are asked for.

    Damping ratios, ``damping_method="modal"``: with mass-normalised shapes ``S``,
    ``zeta_i = (S^T C S)_ii / (2 omega_i)``, exact for proportional damping
    and an estimate otherwise (it neglects the off-diagonal modal damping;
    values above 1 mean an overdamped mode).
    ``damping_method="exact"``: the first-order matrix in modal coordinates
    ``[[0, I], [-diag(omega^2), -S^T C S]]`` (the same poles as the plant)
    is solved for its 2n poles and eigenvectors by one batched
    :func:`numpy.linalg.eig`; each pole belongs to the undamped mode that
    carries most of its eigenvector (modal projection); each mode gets two
    poles ``p1, p2`` (a conjugate pair, or two real poles for an overdamped
    mode) and ``zeta = -(p1 + p2) / (2 sqrt(p1 p2))``. Where the projection
    is ambiguous the poles are assigned by the Hungarian algorithm.

    Tracking: see :func:`track_modes`; damping ratios and shapes are
    reordered with the frequencies.

    Examples
    --------
    Seat suspension stiffness from 15.5 to 62 kN/m on the pilot-on-a-rigid-
    floor model:

    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> r = sweep(paper_model("pilot"), {"k_fs": np.linspace(15.5e3, 62e3, 5)})
    >>> print(np.round(r.frequencies_hz[:, 0], 2))      # the pelvis mode, Hz
    [2.06 2.55 2.86 3.09 3.26]
    """
    desc = as_description(model)
    method = _DAMPING.get(damping_method if isinstance(damping_method, (bool, str, type(None))) else "?", "?")
    if method == "?":
        raise ValueError(f"damping_method must be 'modal', 'exact' or None (True, False), "
                         f"got {damping_method!r}")
    design = sweep_design(desc, params)
    timings = {}
    t0 = time.perf_counter()
    with blas_threads(1):   # thin (N, links) products: BLAS threads only wait for each other
        a = assemble(desc, design.values, damping=bool(method))
    t1 = time.perf_counter()
    timings["assemble"] = t1 - t0
    w2, S = solve_variants(design, a, vectors=bool(modes or track or method), beams=bool(desc.beams))
    omega = np.sqrt(w2)
    t2 = time.perf_counter()
    timings["solve"] = t2 - t1
    zeta = poles = None
    if method == "modal":
        zeta = np.einsum("nki,nkl,nli->ni", S, a.C, S) / (2 * omega)
    elif method == "exact":
        poles = _exact_poles(omega, S, a.C)
        prod = np.abs(poles[..., 0] * poles[..., 1])
        zeta = -(poles[..., 0] + poles[..., 1]).real / (2 * np.sqrt(prod))
    t3 = time.perf_counter()
    if method:
        timings["damping"] = t3 - t2
    mac = None
    if track:
        order, mac = track_modes(S, a.M)
        omega = np.take_along_axis(omega, order, axis=1)
        if modes:                      # (order[0] is the identity: S[0] below stays)
            S = np.take_along_axis(S, order[:, None, :], axis=2)
        if zeta is not None:
            zeta = np.take_along_axis(zeta, order, axis=1)
        if poles is not None:
            poles = np.take_along_axis(poles, order[:, :, None], axis=1)
        timings["track"] = time.perf_counter() - t3
    dims = {name: desc.parameters[design.paths[name][0]].dimension for name in design.names}
    dominant = None
    if S is not None:
        energy = S[0] * (a.M[0] @ S[0])
        dominant = tuple(desc.dofs[i] for i in np.argmax(energy, axis=0))
    return SweepResult(design.arrays, design.paths, dims, omega, zeta, method, poles,
                       S if modes else None, desc.dofs, bool(track), mac, desc.name, timings,
                       dominant)
