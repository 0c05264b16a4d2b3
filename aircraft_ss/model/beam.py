"""Euler-Bernoulli beam elements: a flexible fuselage in the description format.

A beam (``[beams.<name>]`` in a description, see ``docs/model-format.md``) is a
chain of nodes at stations ``x_1 < ... < x_n`` (m, aft of the reference point)
along the fuselage axis. Each node has a vertical deflection ``w_i`` (m, up
positive) and a rotation ``psi_i = dw/dx`` (rad; with ``x`` aft, positive
``psi`` lowers the nose, like the rigid model's pitch). Two neighbouring nodes
make a two-node element of length ``L``, bending stiffness ``EI`` (N*m^2) and
mass per length ``m`` (kg/m), with the cubic Hermite shape functions

    N(s) = [1 - 3s^2 + 2s^3,  L (s - 2s^2 + s^3),  3s^2 - 2s^3,  L (s^3 - s^2)],
    s = (x - x_i) / L,

so that a point at ``x`` in the element moves by ``N(s) @ [w_i, psi_i, w_j, psi_j]``.
The element stiffness and consistent mass matrices are the textbook ones
(e.g. Przemieniecki, "Theory of Matrix Structural Analysis", 1968)::

    k_e = EI/L^3 [[12, 6L, -12, 6L], [6L, 4L^2, -6L, 2L^2],
                  [-12, -6L, 12, -6L], [6L, 2L^2, -6L, 4L^2]]
    m_e = m L/420 [[156, 22L, 54, -13L], [22L, 4L^2, 13L, -3L^2],
                   [54, 13L, 156, -22L], [-13L, -3L^2, -22L, 4L^2]]

The shape functions reproduce rigid motion ``w = a + b x`` exactly, so the
consistent mass gives the exact mass, first and second moment of the element
(a free-free beam has exactly two zero-frequency modes). The assembly
(:func:`aircraft_ss.model.assembly.assemble`) adds ``T_e^T k_e T_e`` and
``T_e^T m_e T_e`` of every element to the same K and M as the links, batched
over parameter sets.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "element_stiffness",
    "element_mass",
    "hermite",
    "beam_blocks",
    "FREE_FREE_BETA_L",
    "CANTILEVER_BETA_L",
    "beam_mode_names",
]

#: Roots ``beta_n L`` of ``cos(bL) cosh(bL) = 1``: free-free bending modes
#: ``omega_n = (beta_n L)^2 sqrt(EI / (m L^4))`` (rad/s).
FREE_FREE_BETA_L = (4.730040745, 7.853204624, 10.995607838, 14.137165491, 17.278759657)

#: Roots ``beta_n L`` of ``cos(bL) cosh(bL) = -1``: clamped-free (cantilever) modes.
CANTILEVER_BETA_L = (1.875104069, 4.694091133, 7.854757438, 10.995540735)


def _element_values(name, value, unit):
    """A 1-D float array of finite, positive element values, or a ValueError naming ``name``."""
    try:
        a = np.atleast_1d(np.asarray(value, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numbers ({unit}), got {value!r}") from None
    bad = np.flatnonzero(~(np.isfinite(a) & (a > 0)))
    if bad.size:
        raise ValueError(f"{name}[{int(bad[0])}] = {a.ravel()[bad[0]]!r} must be finite and > 0 {unit}")
    return a


def element_stiffness(EI, L) -> np.ndarray:
    """Stiffness matrices of Euler-Bernoulli elements over ``[w_i, psi_i, w_j, psi_j]``.

    Parameters
    ----------
    EI : array_like, shape (N,)
        Bending stiffness (N*m^2).
    L : array_like, shape (N,)
        Element length (m).

    Returns
    -------
    ndarray, shape (N, 4, 4)
        N/m, N/rad, N*m/m and N*m/rad entries.

    Examples
    --------
    >>> k = element_stiffness([1.0], [1.0])
    >>> k[0, 0].tolist()
    [12.0, 6.0, -12.0, 6.0]
    """
    EI, L = _element_values("EI", EI, "N*m^2"), _element_values("L", L, "m")
    one = np.ones_like(L)
    k = np.array([[12 * one, 6 * L, -12 * one, 6 * L],
                  [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                  [-12 * one, -6 * L, 12 * one, -6 * L],
                  [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    return np.moveaxis(k, -1, 0) * (EI / L**3)[:, None, None]


def element_mass(m, L) -> np.ndarray:
    """Consistent mass matrices of Euler-Bernoulli elements over ``[w_i, psi_i, w_j, psi_j]``.

    Parameters
    ----------
    m : array_like, shape (N,)
        Mass per length (kg/m).
    L : array_like, shape (N,)
        Element length (m).

    Returns
    -------
    ndarray, shape (N, 4, 4)
        kg, kg*m and kg*m^2 entries.

    Examples
    --------
    >>> me = element_mass([2.0], [3.0])[0]
    >>> r = [1.0, 0.0, 1.0, 0.0]           # rigid translation
    >>> float(round(me @ r @ r, 12))      # the element's mass, m L (kg)
    6.0
    """
    m = np.atleast_1d(np.asarray(m, dtype=float))
    L = _element_values("L", L, "m")
    one = np.ones_like(L)
    me = np.array([[156 * one, 22 * L, 54 * one, -13 * L],
                   [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                   [54 * one, 13 * L, 156 * one, -22 * L],
                   [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    return np.moveaxis(me, -1, 0) * (m * L / 420.0)[:, None, None]


def hermite(s, L) -> np.ndarray:
    """Cubic Hermite shape functions of an element at ``s = (x - x_i) / L``.

    Parameters
    ----------
    s : array_like, shape (N,)
        Position in the element, 0 at node i, 1 at node j (-).
    L : array_like, shape (N,)
        Element length (m).

    Returns
    -------
    ndarray, shape (N, 4)
        Vertical motion (m) of the point per unit ``[w_i, psi_i, w_j, psi_j]``
        (m/m, m/rad, m/m, m/rad).

    Examples
    --------
    >>> hermite([0.5], [2.0]).round(6).tolist()
    [[0.5, 0.25, 0.5, -0.25]]
    """
    s = np.atleast_1d(np.asarray(s, dtype=float))
    L = np.atleast_1d(np.asarray(L, dtype=float))
    return np.stack([1 - 3 * s**2 + 2 * s**3, L * (s - 2 * s**2 + s**3),
                     3 * s**2 - 2 * s**3, L * (s**3 - s**2)], axis=-1)


def beam_blocks(desc, values=None):
    """The assembled stiffness and mass of each beam on its own node DOFs.

    Parameters
    ----------
    desc : Description
        A description with ``[beams]``.
    values : ndarray, shape (N, n_parameters), optional
        Parameter sets (SI); default the description's own (the first is used).

    Returns
    -------
    list of tuple
        Per beam: DOF indices (2n,), node stations (n,, m), ``K_b`` (2n, 2n;
        N/m, N/rad, N*m/rad) and ``M_b`` (2n, 2n; kg, kg*m, kg*m^2) with the
        node masses and inertias.
    """
    from .description import parameter_matrix

    if values is None:
        values = parameter_matrix(desc)
    col = {name: i for i, name in enumerate(desc.parameters)}
    index = {d: i for i, d in enumerate(desc.dofs)}
    out = []
    for beam in desc.beams:
        x = np.array([values[0, col[p]] for p in beam.stations])
        n = len(x)
        Kb = np.zeros((2 * n, 2 * n))
        Mb = np.zeros((2 * n, 2 * n))
        for e in range(n - 1):
            L = x[e + 1] - x[e]
            ix = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]
            Kb[np.ix_(ix, ix)] += element_stiffness([values[0, col[beam.EI[e]]]], [L])[0]
            Mb[np.ix_(ix, ix)] += element_mass([values[0, col[beam.mass_per_length[e]]]], [L])[0]
        idx = [index[d] for pair in zip(beam.w, beam.psi) for d in pair]
        body = {bd.name: bd.parameter for bd in desc.bodies}
        for k, d in enumerate(beam.dofs):                    # node masses and inertias
            Mb[k, k] += values[0, col[body[d]]]
        out.append((idx, x, Kb, Mb))
    return out


def _rigid_basis(x):
    """Rigid translation and rotation (about x = 0) of a beam's node DOFs, shape (2n, 2)."""
    R = np.zeros((2 * len(x), 2))
    R[0::2, 0] = 1.0
    R[0::2, 1] = x
    R[1::2, 1] = 1.0
    return R


def _elastic_fraction(x, Mb, sb):
    """Share of the beam's kinetic energy not in its mass-weighted rigid fit."""
    R = _rigid_basis(x)
    q = np.linalg.solve(R.T @ Mb @ R, R.T @ Mb @ sb)
    el = sb - R @ q
    total = sb @ Mb @ sb
    return float(el @ Mb @ el / total) if total > 0 else 0.0


def beam_mode_names(desc, M, K, shapes, labels) -> tuple[str, ...]:
    """Names of the modes of a model with beams: bending, rigid-body or a body's.

    A mode is ``"<beam label> bending k"`` (k = 1, 2, ... in ascending
    frequency) if it stores more than half of its strain energy ``s^T K s``
    in the bending of a beam, or if more than half of its kinetic energy is
    in the beam's DOFs and more than half of that is elastic (not carried by
    the mass-weighted rigid fit ``w = a + b x`` of the beam's motion). Any
    other mode whose kinetic energy is mostly in the beam is ``"<beam label>
    bounce"`` or ``"<beam label> pitch"``, by the larger of the rigid-body
    kinetic energies ``a^2 m`` and ``b^2 I`` (about the centre of mass). The
    others are named by the label of the DOF with the largest kinetic-energy
    share.

    Parameters
    ----------
    desc : Description
        The model's description (with ``beams``).
    M, K : ndarray, shape (n, n)
        Mass and stiffness matrices (SI).
    shapes : ndarray, shape (n, n_modes)
        Mode shapes, columns in ascending frequency.
    labels : sequence of str
        Human-readable DOF names.

    Returns
    -------
    tuple of str
        One name per mode.
    """
    blocks = beam_blocks(desc)
    E = shapes * (M @ shapes)
    strain_total = np.einsum("im,ij,jm->m", shapes, K, shapes)
    names = [labels[i] for i in np.argmax(E, axis=0)]
    counters = [0] * len(blocks)
    for j in range(shapes.shape[1]):
        best = None
        for b, (idx, x, Kb, Mb) in enumerate(blocks):
            sb = shapes[idx, j]
            strain = sb @ Kb @ sb / strain_total[j] if strain_total[j] > 0 else 0.0
            kinetic = E[idx, j].sum()
            if strain > 0.5 or (kinetic > 0.5 and _elastic_fraction(x, Mb, sb) > 0.5):
                best = ("bending", b)
                break
            if kinetic > 0.5:
                best = ("rigid", b)
        if best is None:
            continue
        kind, b = best
        idx, x, Kb, Mb = blocks[b]
        label = desc.beams[b].label or desc.beams[b].name
        if kind == "bending":
            counters[b] += 1
            names[j] = f"{label} bending {counters[b]}"
            continue
        R = _rigid_basis(x)
        mass = R[:, 0] @ Mb @ R[:, 0]
        xc = (R[:, 0] @ Mb @ R[:, 1]) / mass
        R[0::2, 1] -= xc
        MR = R.T @ Mb @ R
        a, bb = np.linalg.solve(MR, R.T @ Mb @ shapes[idx, j])
        names[j] = f"{label} bounce" if a * a * MR[0, 0] >= bb * bb * MR[1, 1] else f"{label} pitch"
    return tuple(names)
