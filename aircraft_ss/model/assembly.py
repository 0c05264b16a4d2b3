"""One assembly routine: a description and its parameter values into M, C, K and the input maps."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .._checks import flag
from ..exceptions import ModelError
from .beam import element_mass, element_stiffness, hermite
from .description import GROUND, Description, parameter_matrix

if TYPE_CHECKING:
    from .description import Description

__all__ = ['Assembly', 'assemble']


@dataclass(frozen=True)
class Assembly:
    """Stacked matrices of N variants of one description (SI units).

    Attributes
    ----------
    M, C, K : ndarray, shape (N, n, n)
        Mass (kg, kg*m^2), damping (N*s/m ...) and stiffness (N/m ...) matrices.
    K_r, C_r : ndarray, shape (N, n, n_ground)
        Generalised force per metre and per m/s of each ground input.
        ``C`` and ``C_r`` are None when assembled with ``damping=False``.
    B_u : ndarray, shape (N, n, n_act)
        Generalised force per newton of each actuator.
    U : ndarray, shape (N, n_links, n)
        Link deflection vectors (deflection = U @ x - G @ r, m).
    G : ndarray, shape (n_links, n_ground)
        Ground incidence of each link.
    P : ndarray, shape (N, n_points, n)
        Point vectors: vertical motion of fuselage point i is ``P[:, i] @ x`` (m).
    k, c : ndarray, shape (N, n_links)
        Link stiffnesses (N/m) and dampings (N*s/m).
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    K_r: np.ndarray
    C_r: np.ndarray
    B_u: np.ndarray
    U: np.ndarray
    G: np.ndarray
    P: np.ndarray
    k: np.ndarray
    c: np.ndarray


def geometry(desc: Description, values: np.ndarray):
    """Link deflection vectors, ground incidence and point vectors for N parameter sets.

    Parameters
    ----------
    desc : Description
        Structure of the model.
    values : ndarray, shape (N, n_parameters)
        SI parameter values, columns in the order of ``desc.parameters``
        (only the lengths, m, matter here).

    Returns
    -------
    U : ndarray, shape (N, n_links, n_dofs)
        Deflection vector ``u_l`` of each link (-, or m/rad on pitch and
        roll): ``+1`` at the top body, ``-1`` at the bottom, a point's vector
        (``+-p``) at a fuselage point.
    G : ndarray, shape (n_links, n_ground)
        Ground incidence ``g_l`` (-): ``+1`` where the link's bottom is a
        ground input, ``-1`` where its top is; the extension of link ``l``
        is ``u_l @ x - g_l @ r`` (m).
    P : ndarray, shape (N, n_points, n_dofs)
        Point vectors: ``p @ x`` the vertical motion of the point (m), 1 on
        the bounce DOF, the signed aft and left positions (m) on pitch and
        roll.

    Notes
    -----
    Every entry is affine in the lengths, so ``geometry(desc, e_j) -
    geometry(desc, 0)`` (``e_j`` a unit length in column ``j``, every other
    value 0) is exactly the derivative of ``U`` and ``P`` with respect to
    length ``j``.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.model.description import parameter_matrix
    >>> desc = paper_model().description
    >>> U, G, P = geometry(desc, parameter_matrix(desc))
    >>> U.shape, G.shape, P.shape
    ((1, 12, 11), (12, 3), (1, 4, 11))
    """
    N = values.shape[0]
    col = {name: i for i, name in enumerate(desc.parameters)}
    index = {d: i for i, d in enumerate(desc.dofs)}
    n = len(index)
    gindex = {g: i for i, g in enumerate(desc.ground_inputs)}
    fus = desc.fuselage
    P = np.zeros((N, len(desc.points), n))
    beam = next((b for b in desc.beams if b.name == fus.get("beam")), None) if fus else None
    for i, p in enumerate(desc.points):
        if beam is not None:
            x = p.x_sign * values[:, col[p.x_parameter]] if p.x_parameter else np.zeros(N)
            P[:, i, :] = _beam_point(beam, x, values, col, index, n)
        else:
            P[:, i, index[fus["bounce"]]] = 1.0
        if p.x_parameter is not None and beam is None:
            P[:, i, index[fus["pitch"]]] = p.x_sign * values[:, col[p.x_parameter]]
        if p.z_parameter is not None:
            P[:, i, index[fus["roll"]]] = p.z_sign * values[:, col[p.z_parameter]]
    pindex = {p.name: i for i, p in enumerate(desc.points)}
    U = np.zeros((N, len(desc.links), n))
    G = np.zeros((len(desc.links), len(gindex)))
    for j, link in enumerate(desc.links):
        for place, sign in ((link.top, 1.0), (link.bottom, -1.0)):
            if place.startswith(GROUND):
                G[j, gindex[place[len(GROUND):]]] -= sign
            elif place in index:
                U[:, j, index[place]] += sign
            else:
                U[:, j, :] += sign * P[:, pindex[place], :]
    return U, G, P


def _symmetric(A: np.ndarray) -> np.ndarray:
    """``(A + A^T) / 2`` over the last two axes: bitwise symmetric."""
    return 0.5 * (A + A.transpose(0, 2, 1))
def _beam_point(beam, x, values, col, index, n):
    """Rows (N, n): vertical motion of the beam at stations ``x`` (N,), m."""
    X = np.stack([values[:, col[s]] for s in beam.stations], axis=1)   # (N, nodes)
    N = X.shape[0]
    if ((x < X[:, 0]) | (x > X[:, -1])).any():
        raise ModelError(f"a point at {x.min():g} .. {x.max():g} m aft lies off the beam "
                         f"{beam.name!r} ({X[:, 0].min():g} .. {X[:, -1].max():g} m)")
    e = np.clip((X[:, 1:-1] <= x[:, None]).sum(axis=1), 0, X.shape[1] - 2)   # element index
    rows = np.arange(N)
    L = X[rows, e + 1] - X[rows, e]
    shape = hermite((x - X[rows, e]) / L, L)                            # (N, 4)
    out = np.zeros((N, n))
    wi = np.array([index[d] for d in beam.w])
    pi = np.array([index[d] for d in beam.psi])
    for k, dofs in enumerate((wi[e], pi[e], wi[e + 1], pi[e + 1])):
        out[rows, dofs] += shape[:, k]
    return out


def _add_beams(desc: Description, values: np.ndarray, col, M: np.ndarray, K: np.ndarray) -> None:
    """Add ``T_e^T m_e T_e`` and ``T_e^T k_e T_e`` of every beam element to M and K."""
    index = {d: i for i, d in enumerate(desc.dofs)}
    for beam in desc.beams:
        for e in range(len(beam.stations) - 1):
            L = values[:, col[beam.stations[e + 1]]] - values[:, col[beam.stations[e]]]
            if not (L > 0).all():
                raise ModelError(f"{desc.source}: beams.{beam.name}: node {e + 2} is not aft of "
                                 f"node {e + 1} in every parameter set (element length <= 0)")
            ix = np.array([index[beam.w[e]], index[beam.psi[e]],
                           index[beam.w[e + 1]], index[beam.psi[e + 1]]])
            K[:, ix[:, None], ix[None, :]] += element_stiffness(values[:, col[beam.EI[e]]], L)
            M[:, ix[:, None], ix[None, :]] += element_mass(values[:, col[beam.mass_per_length[e]]], L)


def assemble(desc: Description, values: np.ndarray | None = None, *, damping: bool = True) -> Assembly:
    """Assemble the matrices of one description for N parameter sets.

    Parameters
    ----------
    desc : Description
        Structure of the model.
    values : ndarray, shape (N, n_parameters), optional
        SI parameter values, columns in the order of ``desc.parameters``;
        default: the description's own values (N = 1).
    damping : bool, optional
        Also assemble ``C`` and ``C_r`` (default True); False leaves them
        None (a sweep of undamped frequencies does not need them).

    Returns
    -------
    Assembly
        The stacked matrices.

    Notes
    -----
    With ``u_l`` the deflection vector and ``g_l`` the ground incidence of
    link ``l``::

        K = sum_l k_l u_l u_l^T        C = sum_l c_l u_l u_l^T
        K_r = sum_l k_l u_l g_l^T      C_r = sum_l c_l u_l g_l^T

    so that ``M x'' + C x' + K x = K_r r + C_r r' + B_u f``.

    When N > 1 and no length differs between the rows, the deflection
    vectors are shared and each matrix is one ``(N, L) @ (L, n(n+1)/2)``
    product over its upper triangle, mirrored (so bitwise symmetric; ``U``,
    ``P`` and ``B_u`` are then read-only broadcast views). That
    product sums the links in another order than the single-model route, so
    an entry that cancels exactly there (the pitch-roll coupling of a
    left-right symmetric aircraft) is left at rounding level, about 1e-16 of
    the largest entry.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> a = assemble(paper_model().description)
    >>> a.K.shape, bool((a.K == a.K.transpose(0, 2, 1)).all())
    ((1, 11, 11), True)
    """
    damping = flag("damping", damping)
    if values is None:
        values = parameter_matrix(desc)
    values = np.asarray(values, dtype=float)
    if values.ndim != 2 or values.shape[1] != len(desc.parameters):
        raise ValueError(
            f"values must have shape (N, {len(desc.parameters)}), got {values.shape}"
        )
    N = values.shape[0]
    col = {name: i for i, name in enumerate(desc.parameters)}
    n = len(desc.dofs)
    act = [j for j, link in enumerate(desc.links) if link.actuator]

    masses = np.stack([values[:, col[b.parameter]] for b in desc.bodies], axis=1)
    M = np.zeros((N, n, n))
    M[:, np.arange(n), np.arange(n)] = masses
    k = np.stack([values[:, col[link.k_parameter]] for link in desc.links], axis=1) \
        if desc.links else np.zeros((N, 0))
    c = np.stack([values[:, col[link.c_parameter]] for link in desc.links], axis=1) \
        if desc.links else np.zeros((N, 0))

    lengths = [col[name] for p in desc.points
               for name in (p.x_parameter, p.z_parameter) if name is not None]
    lengths += [col[s] for b in desc.beams for s in b.stations]
    if N > 1 and (values[:, lengths] == values[:1, lengths]).all():
        # The same geometry in every variant, hence the same deflection
        # vectors: K = k @ vec(u_l u_l^T) is one (N, L) x (L, n^2) product
        # instead of N small ones; U and P are read-only views of one copy.
        U1, G, P1 = geometry(desc, values[:1])
        U0 = U1[0]
        L = U0.shape[0]
        iu, ju = np.triu_indices(n)
        mirror = np.empty((n, n), dtype=np.intp)   # each entry's column of the upper triangle
        mirror[iu, ju] = mirror[ju, iu] = np.arange(iu.size)
        outer = U0[:, iu] * U0[:, ju]               # (L, n(n+1)/2)
        ground = (U0[:, :, None] * G[:, None, :]).reshape(L, -1)
        K = np.take(k @ outer, mirror.ravel(), axis=1).reshape(N, n, n)
        C = np.take(c @ outer, mirror.ravel(), axis=1).reshape(N, n, n) if damping else None
        K_r = (k @ ground).reshape(N, n, G.shape[1])
        C_r = (c @ ground).reshape(N, n, G.shape[1]) if damping else None
        mirrored = True
        U = np.broadcast_to(U0, (N,) + U0.shape)
        P = np.broadcast_to(P1[0], (N,) + P1.shape[1:])
        B_u = np.broadcast_to(U0[act].T, (N, n, len(act)))
    else:
        U, G, P = geometry(desc, values)
        K = np.einsum("nl,nli,nlj->nij", k, U, U)
        C = np.einsum("nl,nli,nlj->nij", c, U, U) if damping else None
        K_r = np.einsum("nl,nli,lj->nij", k, U, G)
        C_r = np.einsum("nl,nli,lj->nij", c, U, G) if damping else None
        mirrored = False
        B_u = np.ascontiguousarray(U[:, act, :].transpose(0, 2, 1))
    if desc.beams:
        _add_beams(desc, values, col, M, K)
        mirrored = False
    # Summing k (u_i u_j) and k (u_j u_i) rounds differently, so the sums above
    # may differ from their transposes in the last bit; (A + A^T) / 2 is
    # bitwise symmetric (floating addition commutes; halving is exact).
    if not mirrored:
        K = _symmetric(K)
        C = None if C is None else _symmetric(C)
    return Assembly(M, C, K, K_r, C_r, B_u, U, G, P, k, c)
