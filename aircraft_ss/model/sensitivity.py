"""Analytic sensitivities of the natural frequencies to every value of the description.

For the undamped problem ``(K - omega_i^2 M) s_i = 0`` with mass-normalised
``s_i`` (``s_i^T M s_i = 1``), the derivative of a simple eigenvalue with
respect to any parameter ``p`` is

    d(omega_i^2)/dp = s_i^T (dK/dp - omega_i^2 dM/dp) s_i,

and ``dK/dp``, ``dM/dp`` follow from the one assembly rule
``K = sum_l k_l u_l u_l^T``, ``M = diag(masses)``:

- a body's mass or inertia ``m_b``: ``dM/dp = e_b e_b^T``;
- a link's stiffness ``k_l``: ``dK/dp = u_l u_l^T``;
- a length (the position of a fuselage point, ``x = x_sign * p`` aft or
  ``z = z_sign * p`` left): the point's vertical motion ``y_f + x theta + z phi``
  is linear in ``p``, so the deflection vector of every link attached there
  changes by ``du_l/dp = sign_l * x_sign * e_theta`` (or ``z_sign * e_phi``),
  with ``sign_l = +1`` at the link's top and ``-1`` at its bottom, and
  ``dK/dp = sum_l k_l (du_l u_l^T + u_l du_l^T)``;
- a damping: the undamped frequencies do not depend on it (zero).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import flag, suggest
from ..exceptions import ModelError
from ..results import Result

if TYPE_CHECKING:
    from .description import Description

__all__ = ["SensitivityResult", "frequency_sensitivities", "parameter_derivatives"]

#: Relative gap of omega^2 below which two frequencies count as repeated.
REPEATED = 1e-9


@dataclass(frozen=True, eq=False)
class SensitivityResult(Result):
    """Derivatives of every natural frequency with respect to every parameter.

    Attributes
    ----------
    frequencies_hz : ndarray, shape (n,)
        Natural frequencies (Hz), ascending.
    absolute : ndarray, shape (n, P)
        ``df_i/dp_j`` in Hz per SI unit of the parameter (Hz per kg, per
        N/m, per kg*m^2, per m, per N*s/m).
    normalised : ndarray, shape (n, P)
        ``(p_j / f_i) df_i/dp_j`` (-): the percent change of the frequency per
        percent change of the parameter.
    names : tuple of str
        Parameter paths (``"links.seat_suspension.k"``), the columns.
    symbols : tuple of str or None
        Reference symbol of each column (``"k_fs"``), None where there is none.
    dimensions : tuple of str
        ``"mass"``, ``"inertia"``, ``"stiffness"``, ``"length"`` or ``"damping"``.
    values : ndarray, shape (P,)
        Parameter values (SI).
    dofs : tuple of str
        DOF names.
    dominant : tuple of str
        DOF with the largest kinetic-energy share in each mode.
    repeated : tuple of tuple of int
        Groups of (0-based) modes whose frequencies are repeated (see
        :func:`frequency_sensitivities`); empty for distinct frequencies.
    """

    frequencies_hz: np.ndarray
    absolute: np.ndarray
    normalised: np.ndarray
    names: tuple[str, ...]
    symbols: tuple[str | None, ...]
    dimensions: tuple[str, ...]
    values: np.ndarray
    dofs: tuple[str, ...]
    dominant: tuple[str, ...]
    repeated: tuple[tuple[int, ...], ...] = ()

    @property
    def labels(self) -> tuple[str, ...]:
        """Column labels: the symbol where there is one, else the path.

        Returns
        -------
        tuple of str
            One label per column of ``absolute`` and ``normalised``, e.g.
            ``"k_fs"`` (or ``"links.seat_suspension.k"`` if it had no
            symbol). A symbol naming several values (``"l_t"``) labels
            each of their columns.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> sens = paper_model().frequency_sensitivities()
        >>> sens.labels[:4], sens.names[0]
        (('m_tn', 'm_tl', 'm_tr', 'm_f'), 'bodies.y_tn.mass')
        """
        return tuple(s or n for s, n in zip(self.symbols, self.names))

    def column(self, name: str) -> np.ndarray:
        """Absolute sensitivities (Hz per SI unit) of all modes to one parameter.

        Parameters
        ----------
        name : str
            A parameter path (``"links.seat_suspension.k"``) or symbol
            (``"k_fs"``): for a symbol naming several paths (``"l_t"``) the
            columns are summed (the values change together).

        Returns
        -------
        ndarray, shape (n,)
            ``df_i/dp`` of every mode, ascending frequency order, in Hz per
            SI unit of the parameter (Hz per kg, per kg*m^2, per N/m, per m
            or per N*s/m).

        Raises
        ------
        ValueError
            If no column has that path or symbol.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> sens = paper_model().frequency_sensitivities()
        >>> d = sens.column("k_fs")            # Hz per N/m, one value per mode
        >>> d.shape, int(np.argmax(d)) + 1     # mode 5 moves most
        ((11,), 5)
        """
        idx = [i for i, (n, s) in enumerate(zip(self.names, self.symbols)) if name in (n, s)]
        if not idx:
            raise ValueError(f"no parameter {name!r}; known are {', '.join(self.labels)}")
        return self.absolute[:, idx].sum(axis=1)

    def by_symbol(self) -> SensitivityResult:
        """The same with the columns sharing a symbol summed (changed together).

        Returns
        -------
        SensitivityResult
            A new result whose columns are the distinct :attr:`labels`: the
            columns of a symbol naming several paths (``"l_t"``) are summed
            into one ``absolute`` column (Hz per SI unit) named by the
            symbol, with the value of its first path; ``normalised`` (-)
            is recomputed from those sums. Other columns, the frequencies
            (Hz) and the mode data are unchanged.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> sens = paper_model().frequency_sensitivities()
        >>> merged = sens.by_symbol()
        >>> len(sens.names), len(merged.names), "l_t" in merged.names
        (29, 28, True)
        """
        groups: dict[str, list[int]] = {}
        for i, label in enumerate(self.labels):
            groups.setdefault(label, []).append(i)
        names, symbols, dims, values, cols = [], [], [], [], []
        for label, idx in groups.items():
            names.append(label if len(idx) > 1 else self.names[idx[0]])
            symbols.append(self.symbols[idx[0]])
            dims.append(self.dimensions[idx[0]])
            values.append(self.values[idx[0]])
            cols.append(self.absolute[:, idx].sum(axis=1))
        absolute = np.stack(cols, axis=1)
        values = np.asarray(values)
        return SensitivityResult(self.frequencies_hz, absolute,
                                 absolute * values / self.frequencies_hz[:, None],
                                 tuple(names), tuple(symbols), tuple(dims), values,
                                 self.dofs, self.dominant, self.repeated)

    def largest(self, mode: int, count: int = 3) -> list[tuple[str, float]]:
        """The ``count`` largest normalised sensitivities of a (1-based) mode, by magnitude.

        Parameters
        ----------
        mode : int
            Mode number, 1-based in ascending frequency (1 .. n).
        count : int, optional
            How many parameters to return (default 3).

        Returns
        -------
        list of (str, float)
            ``(label, p/f df/dp)`` pairs, label as in :attr:`labels`, the
            normalised sensitivity dimensionless (-), in descending order of
            magnitude (signed values; ties keep the column order).

        Raises
        ------
        ValueError
            If ``mode`` is out of range.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> sens = paper_model("pilot").frequency_sensitivities()
        >>> [(name, round(v, 2)) for name, v in sens.largest(5, 2)]
        [('k_uh', 0.47), ('m_h', -0.35)]
        """
        n = self.frequencies_hz.size
        if not 1 <= mode <= n:
            raise ValueError(f"mode {mode} out of range 1..{n}")
        row = self.normalised[mode - 1]
        order = np.argsort(-np.abs(row), kind="stable")[:count]
        return [(self.labels[j], float(row[j])) for j in order]

    def text(self) -> str:
        """The result as text (also ``str()``).

        Returns
        -------
        str
        """
        lines = ["Normalised frequency sensitivities (p/f df/dp), largest three per mode",
                 f"{'mode':>4} {'f (Hz)':>8}  {'dominant':<8}  largest"]
        for i, f in enumerate(self.frequencies_hz):
            top = "  ".join(f"{label} {v:+.3f}" for label, v in self.largest(i + 1))
            lines.append(f"{i + 1:>4} {f:>8.3f}  {self.dominant[i]:<8}  {top}")
        for group in self.repeated:
            lines.append("modes " + ", ".join(str(i + 1) for i in group)
                         + " have repeated frequencies: right derivatives (parameter increasing)")
        return "\n".join(lines)

    _units = {"frequency_hz": "Hz"}

    def table(self) -> list[dict]:
        """One row per mode: frequency (Hz), dominant DOF, normalised sensitivity p/f df/dp (-) to each value.

        The columns are by symbol, the values sharing a symbol summed (:meth:`by_symbol`).

        Returns
        -------
        list of dict
        """
        merged = self.by_symbol()
        return [{"mode": i + 1, "frequency_hz": float(f), "dominant": self.dominant[i],
                 **{lab: float(merged.normalised[i, j]) for j, lab in enumerate(merged.labels)}}
                for i, f in enumerate(self.frequencies_hz)]

    def headline(self) -> str:
        """One line: how many modes and values.

        Returns
        -------
        str
        """
        return (f"normalised frequency sensitivities p/f df/dp (-) of {self.frequencies_hz.size} modes "
                f"to {len(self.names)} values")


def sensitivity_result_plot(result, normalised=True, skip_zero=True, *, ax=None, fig=None):
    """Heat map of the sensitivities, modes against parameters.

    Parameters
    ----------
    result : SensitivityResult
        The result to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure is made if omitted.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in when ``ax`` is not given (its first axes, or a new one).
    normalised : bool, optional
        Draw ``p/f df/dp`` (-, default) rather than ``df/dp`` (Hz per SI
        unit, whose columns have different units).
    skip_zero : bool, optional
        Leave out parameters with no effect on any frequency (dampings);
        default True.

    Returns
    -------
    control.ControlPlot
        One axes holding the heat map (``lines[0, 0][0]``, an
        ``AxesImage``): modes as rows, labelled with their frequency in
        Hz and dominant DOF; parameters as columns, one per distinct
        label (columns sharing a symbol, such as both main-gear
        positions of ``l_t``, merged by :meth:`by_symbol`), on a
        symmetric diverging colour scale with a colour bar.
    """
    normalised = flag("normalised", normalised)
    skip_zero = flag("skip_zero", skip_zero)
    if ax is None and fig is not None:        # a given figure: its first axes, or a new one
        from ..results import plot_axes

        ax = plot_axes(None, fig)
    import matplotlib.pyplot as plt

    from ..plotting import control_plot

    if len(set(result.labels)) < len(result.labels):
        return result.by_symbol().plot(ax=ax, fig=fig, normalised=normalised, skip_zero=skip_zero)
    data = result.normalised if normalised else result.absolute
    keep = np.flatnonzero(np.abs(data).max(axis=0) > 0) if skip_zero else np.arange(data.shape[1])
    data = data[:, keep]
    if ax is None:
        _, ax = plt.subplots(figsize=(max(6, 0.32 * len(keep) + 2), 0.35 * data.shape[0] + 2),
                             layout="constrained")
    vmax = float(np.abs(data).max()) or 1.0
    image = ax.imshow(data, cmap="RdBu_r", vmin=-vmax, vmax=vmax, aspect="auto")
    ax.set_xticks(np.arange(len(keep)), [result.labels[j] for j in keep], rotation=90,
                  fontsize="small")
    ax.set_yticks(np.arange(data.shape[0]),
                  [f"{i + 1}: {f:.2f} Hz ({d})" for i, (f, d) in
                   enumerate(zip(result.frequencies_hz, result.dominant))], fontsize="small")
    ax.figure.colorbar(image, ax=ax, label="p/f df/dp (-)" if normalised else "df/dp (Hz per SI unit)")
    ax.set_xlabel("parameter (symbol or path)")
    ax.set_ylabel("mode: natural frequency (Hz) and dominant DOF")
    ax.set_title("natural-frequency sensitivities")
    return control_plot([[image]], [[ax]], ax.figure)


def parameter_derivatives(desc: Description, names=None):
    """``dK/dp`` and ``dM/dp`` of a description, analytically.

    Parameters
    ----------
    desc : Description
        The model description.
    names : sequence of str, optional
        Parameter paths (default: all of ``desc.parameters``).

    Returns
    -------
    dK, dM : ndarray, shape (P, n, n)
        Derivatives of the stiffness matrix (N/m per SI unit of the
        parameter) and of the mass matrix (kg per SI unit); zero for a
        damping.

    Notes
    -----
    See the module notes: ``e_b e_b^T`` for a mass or inertia, ``u_l u_l^T``
    for a link stiffness, ``sum_l k_l (du_l u_l^T + u_l du_l^T)`` for a length
    (``du_l`` from the point geometry; ``u`` is linear in the point
    coordinates, so this is exact), zero for a damping.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> desc = paper_model().description
    >>> dK, dM = parameter_derivatives(desc, ["links.seat_suspension.k", "bodies.y_h.mass"])
    >>> int(dK[0, 6, 6]), int(dK[0, 6, 3]), int(dM[1, 10, 10])
    (1, -1, 1)
    """
    from .assembly import assemble, geometry

    names = list(desc.parameters) if names is None else list(names)
    for name in names:
        if name not in desc.parameters:
            raise ModelError(f"{desc.source}: unknown parameter path {name!r}"
                             f"{suggest(name, desc.parameters)}")
    if desc.beams:
        return _beam_derivatives(desc, names)
    a = assemble(desc)
    U, k = a.U[0], a.k[0]
    dofs = desc.dofs
    index = {d: i for i, d in enumerate(dofs)}
    n, P = len(dofs), len(names)
    dK = np.zeros((P, n, n))
    dM = np.zeros((P, n, n))
    columns = list(desc.parameters)
    lengths = [j for j, name in enumerate(names) if desc.parameters[name].dimension == "length"]
    if lengths:
        # U is affine in the lengths: U(e_p) - U(0) is exactly dU/dp
        unit = np.zeros((len(lengths) + 1, len(columns)))
        for row, j in enumerate(lengths, start=1):
            unit[row, columns.index(names[j])] = 1.0
        Ud = geometry(desc, unit)[0]
        dU = {j: Ud[row] - Ud[0] for row, j in enumerate(lengths, start=1)}
    for j, name in enumerate(names):
        dim = desc.parameters[name].dimension
        if dim in ("mass", "inertia"):
            for b in desc.bodies:
                if b.parameter == name:
                    dM[j, index[b.name], index[b.name]] += 1.0
        elif dim == "stiffness":
            for l, link in enumerate(desc.links):
                if link.k_parameter == name:
                    dK[j] += np.outer(U[l], U[l])
        elif dim == "length":
            for l, du in enumerate(dU[j]):
                if du.any():
                    dK[j] += k[l] * (np.outer(du, U[l]) + np.outer(U[l], du))
    return dK, dM


def _beam_derivatives(desc, names):
    """dK, dM of a model with beam elements by central differences of the batched assembly.

    K and M are linear in EI, the mass per length and the node masses (the
    difference is exact there up to rounding); the node and point positions
    enter nonlinearly (step 1e-6 of the length scale)."""
    from .assembly import assemble
    from .description import parameter_matrix

    col = {name: i for i, name in enumerate(desc.parameters)}
    base = parameter_matrix(desc)[0]
    scale = max(abs(desc.parameters[s].value) for b in desc.beams for s in b.stations)
    rows = np.repeat(base[None, :], 2 * len(names), axis=0)
    steps = []
    for j, name in enumerate(names):
        p = desc.parameters[name]
        h = 1e-6 * (abs(p.value) if p.dimension != "position" else scale) or 1e-6
        rows[2 * j, col[name]] += h
        rows[2 * j + 1, col[name]] -= h
        steps.append(h)
    a = assemble(desc, rows)
    h = np.asarray(steps)[:, None, None]
    return (a.K[0::2] - a.K[1::2]) / (2 * h), (a.M[0::2] - a.M[1::2]) / (2 * h)


def frequency_sensitivities(model, include_damping: bool = False) -> SensitivityResult:
    """Analytic derivatives of every natural frequency with respect to every parameter.

    Parameters
    ----------
    model : Model
        The model (any variant).
    include_damping : bool, optional
        Also list the damping parameters (their columns are zero: the
        undamped natural frequencies do not depend on damping). Default False.
    damping : bool, optional
    Returns
    -------
    SensitivityResult
        ``absolute`` (n_modes x P, Hz per SI unit), ``normalised``
        (``p/f df/dp``, -), with the parameter paths and symbols.

    Notes
    -----
    For a simple eigenvalue, with mass-normalised shapes ``s_i``::

        d(omega_i^2)/dp = s_i^T (dK/dp - omega_i^2 dM/dp) s_i
        df_i/dp = d(omega_i^2)/dp / (2 omega_i) / (2 pi)
        (p / f_i) df_i/dp = p d(omega_i^2)/dp / (2 omega_i^2)

    with ``dK/dp`` and ``dM/dp`` from :func:`parameter_derivatives`. Since
    ``omega^2`` is homogeneous of degree 1 in the stiffnesses and -1 in the
    masses and inertias, the normalised sensitivities of a mode sum to 1/2
    over all stiffnesses and to -1/2 over all masses and inertias.

    Nearly repeated frequencies (modes 7 and 8 of the paper model are
    0.008 Hz apart) are distinct and need nothing special. *Exactly* repeated
    frequencies (relative gap of ``omega^2`` below ``1e-9``) are not
    differentiable in the usual sense: the shapes are any basis of the
    eigenspace, and a parameter change splits the group. For such a group
    the result is the right derivative (parameter increasing) of the
    ascending frequencies: the eigenvalues, ascending, of
    ``S_g^T (dK/dp - omega^2 dM/dp) S_g`` over the group's shapes ``S_g``;
    the left derivatives are the same values in the reverse order. The
    groups are listed in ``repeated``.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> sens = frequency_sensitivities(paper_model("pilot"))
    >>> name, value = sens.largest(5, 1)[0]     # the head mode
    >>> print(name, round(value, 2))
    k_uh 0.47
    """
    include_damping = flag("include_damping", include_damping)
    desc = model.description
    names = [p for p, par in desc.parameters.items() if include_damping or par.dimension != "damping"]
    modes = model.modes()
    w2, S = modes.omega ** 2, modes.shapes
    dK, dM = parameter_derivatives(desc, names)
    # d(omega_i^2)/dp_j = s_i^T dK_j s_i - omega_i^2 s_i^T dM_j s_i, shape (n, P)
    dw2 = (np.einsum("ki,pkl,li->ip", S, dK, S)
           - w2[:, None] * np.einsum("ki,pkl,li->ip", S, dM, S))
    repeated = _repeated_groups(w2)
    for group in repeated:
        g = list(group)
        Sg = S[:, g]
        w2g = w2[g].mean()
        A = Sg.T @ dK @ Sg - w2g * (Sg.T @ dM @ Sg)  # (P, m, m)
        dw2[g, :] = np.linalg.eigvalsh(0.5 * (A + np.swapaxes(A, 1, 2))).T
    omega = modes.omega
    absolute = dw2 / (2 * omega[:, None]) / (2 * np.pi)
    values = np.array([desc.parameters[p].value for p in names])
    normalised = values[None, :] * dw2 / (2 * w2[:, None])
    return SensitivityResult(modes.frequencies_hz, absolute, normalised, tuple(names),
                             tuple(desc.parameters[p].symbol for p in names),
                             tuple(desc.parameters[p].dimension for p in names), values,
                             modes.dofs, modes.dominant, repeated)


def _repeated_groups(w2: np.ndarray) -> tuple[tuple[int, ...], ...]:
    groups, current = [], [0]
    for i in range(1, w2.size):
        if w2[i] - w2[current[-1]] <= REPEATED * abs(w2[i]):
            current.append(i)
        else:
            if len(current) > 1:
                groups.append(tuple(current))
            current = [i]
    if len(current) > 1:
        groups.append(tuple(current))
    return tuple(groups)

