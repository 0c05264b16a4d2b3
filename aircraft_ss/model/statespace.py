"""First-order plants of a :class:`~aircraft_ss.model.Model`: the named 22-state ``control.StateSpace`` and
its realizations."""

from __future__ import annotations

from typing import TYPE_CHECKING

import control
import numpy as np
import scipy.linalg

from .._checks import flag, text
from ..exceptions import ModelError
from .naming import floor_outputs, short_names, state_names
from .variants import FLOOR

if TYPE_CHECKING:
    from .core import Model

__all__ = ['to_statespace', 'output_groups', 'REALIZATIONS', 'realization_transform']


def _check_signal_names(model: Model) -> None:
    """Reject duplicate state, input or output names (python-control would merge them)."""
    from .naming import state_names
    from .statespace import output_groups

    src = model.description.source
    if FLOOR in model.ground_inputs and model.description.fuselage:
        raise ModelError(
            f"{src}: the ground input name {FLOOR!r} is reserved for the moving floor of the "
            f"'pilot' variant; give the runway input another name (e.g. 'r_{FLOOR}')")
    outputs = [name for names in output_groups(model).values() for name in names]
    for kind, names in (("state", state_names(model.dofs)),
                        ("input", [*model.ground_inputs, *model.actuators]),
                        ("output", outputs)):
        seen: set[str] = set()
        for name in names:
            if name in seen:
                raise ModelError(
                    f"{src}: two {kind}s of the plant would be named {name!r} (from the body, "
                    f"ground input and actuator names, with the suffixes _dot, _ddot and the "
                    f"prefixes stroke_, tyre_); rename one")
            seen.add(name)

#: State coordinates :func:`to_statespace` offers (see :func:`realization_transform`).
REALIZATIONS = ("physical", "scaled", "modal")


def output_groups(model: Model) -> dict[str, list[str]]:
    """Names of the plant's outputs, grouped by kind.

    Parameters
    ----------
    model : Model

    Returns
    -------
    dict
        ``"displacement"``, ``"velocity"``, ``"acceleration"`` (only the proper
        ones), ``"stroke"``, ``"tyre"`` and ``"floor"`` lists of output names.

    Notes
    -----
    Names come from the roles (:attr:`Model.topology`): ``tyre_<g>`` for the
    tyre link of each gear and ``stroke_<a>`` for each link with an actuator,
    ``<g>`` and ``<a>`` the short forms (:func:`short_names`) of the gear's
    ground input and of the actuator; ``floor_ddot`` for the floor under the
    seat of a model with one occupant, ``floor_ddot_<occupant>`` for each
    occupant of a model with several (see :func:`floor_outputs`).
    """
    return {k: [name for name, _, _ in rows] for k, rows in _outputs(model, damping=True).items()}


def _first_order(model: Model, damping: bool):
    """Blocks of the plant: F = M^-1 C_r, A21, A22 and B2 (rows of v')."""
    Minv = scipy.linalg.solve(model.M, np.eye(model.n), assume_a="pos")
    C = model.C if damping else np.zeros_like(model.C)
    C_r = model.C_r if damping else np.zeros_like(model.C_r)
    F = Minv @ C_r  # v = x' - F r
    A21 = -Minv @ model.K
    A22 = -Minv @ C
    B2 = np.hstack([Minv @ (model.K_r - C @ F), Minv @ model.B_u])
    return F, A21, A22, B2


def _outputs(model: Model, damping: bool):
    """Rows (name, C row, D row) of every output, grouped; C rows over [x, v]."""
    n = model.n
    na = len(model.actuators)
    F, A21, A22, B2 = _first_order(model, damping)
    Dvel = np.hstack([F, np.zeros((n, na))])
    eye = np.eye(n)
    tol = 1e-12 * max(np.abs(F).max(initial=0.0), 1e-300)
    groups: dict[str, list] = {k: [] for k in
                                ("displacement", "velocity", "acceleration", "stroke", "tyre", "floor")}
    for i, d in enumerate(model.dofs):
        groups["displacement"].append((d, np.r_[eye[i], np.zeros(n)], np.zeros(B2.shape[1])))
        groups["velocity"].append((f"{d}_dot", np.r_[np.zeros(n), eye[i]], Dvel[i]))
    for i, d in enumerate(model.dofs):
        if np.all(np.abs(F[i]) <= tol):  # x'' = v' is proper
            groups["acceleration"].append((f"{d}_ddot", np.r_[A21[i], A22[i]], B2[i]))
    topo = model.topology
    tyres = {g.tyre_link: g.ground for g in topo.gears}
    tyre_key = short_names(tyres.values())
    # a ground input under one tyre names its tyre output; one under several
    # tyres (bodies side by side on one input) names each by its link
    grounds = list(tyres.values())
    tyre_label = {link: link if grounds.count(gr) > 1 else tyre_key[gr] for link, gr in tyres.items()}
    stroke_key = short_names(link.actuator for link in model.description.links if link.actuator)
    for j, link in enumerate(model.description.links):
        u, g = model.U[j], model.G[j]
        rows = (np.r_[-u, np.zeros(n)], np.r_[g, np.zeros(na)])  # compression = -(u x - g r)
        if link.actuator:
            groups["stroke"].append((f"stroke_{stroke_key[link.actuator]}", *rows))
        if link.name in tyres:
            groups["tyre"].append((f"tyre_{tyre_label[link.name]}", *rows))
    for occ, name in floor_outputs(model).items():
        pv = model.point_vector(topo.occupant(occ).point)
        groups["floor"].append((name, np.r_[pv @ A21, pv @ A22], pv @ B2))
    return groups


def to_statespace(model: Model, damping: bool = True, name: str | None = None,
                  realization: str = "physical") -> control.StateSpace:
    """Convert a model to a python-control ``StateSpace`` with named signals.

    Parameters
    ----------
    model : Model
        The second-order model (SI).
    damping : bool, optional
        ``False`` drops every damper (C = 0), giving the undamped plant whose
        poles are ``+-j omega_i`` of the natural frequencies.
    name : str, optional
        System name (default ``"<model>_<variant>"``).
    realization : {"physical", "scaled", "modal"}, optional
        State coordinates (see :func:`realization_transform`): ``"physical"``
        (default) the states below; ``"scaled"`` the same states, same
        names, in energy units; ``"modal"`` one real 2x2 block per damped
        mode. Inputs, outputs and the input/output behaviour are the same
        for all three.

    Returns
    -------
    control.StateSpace
        ``2n`` states ``"<dof>"``, ``"<dof>_dot"`` (m, rad; m/s, rad/s);
        inputs: the ground motions (``r_n, r_l, r_r``, m; ``floor`` for the
        ``"pilot"`` variant) then the link forces (``u_n, u_l, u_r``, N,
        positive extending the gear); outputs: every ``"<dof>"`` and
        ``"<dof>_dot"``, the proper ``"<dof>_ddot"`` (m/s^2, rad/s^2), gear
        strokes ``stroke_<actuator>`` and tyre deflections ``tyre_<ground
        input>`` as compressions (m; ``stroke_n``, ``tyre_n`` ... for the paper
        model, see :func:`output_groups`), and the floor acceleration under
        each occupant's seat (m/s^2): ``floor_ddot`` for a model with one
        occupant, ``floor_ddot_<occupant>`` for each of several.

    Notes
    -----
    A tyre output is named by its ground input (``tyre_n`` for ``r_n``);
    when several links stand on one ground input alone, each is named by
    its link instead (``tyre_<link>``). Every state, input and output name
    is unique: a description that would repeat one is refused when the
    model is built.

    States ``"<dof>_dot"`` of DOFs with a damper to the ground (the tyres) hold
    ``x' - M^-1 C_r r`` (see the module docstring); the outputs give the true
    velocities. The tyre accelerations ``y_tn_ddot, y_tl_ddot, y_tr_ddot`` are
    not outputs: the tyre damper passes the runway *rate* straight into them,
    ``x'' = v' + M^-1 C_r r'``, which is not a proper function of the inputs
    (with ``damping=False`` they are proper and present).

    Examples
    --------
    >>> import numpy as np, control
    >>> from aircraft_ss import paper_model
    >>> sys = paper_model().to_statespace()
    >>> sys.nstates, sys.input_labels
    (22, ['r_n', 'r_l', 'r_r', 'u_n', 'u_l', 'u_r'])
    >>> sys["y_h_ddot", "r_n"].ninputs, sys["y_h_ddot", "r_n"].noutputs
    (1, 1)
    >>> rise = sys[["y_f", "y_h", "theta"], ["r_n", "r_l", "r_r"]].dcgain().sum(axis=1)
    >>> np.round(rise, 9) + 0.0    # a uniform 1 m runway rise lifts all by 1 m
    array([1., 1., 0.])
    """
    damping = flag("damping", damping)
    name = text("name", name)
    n = model.n
    F, A21, A22, B2 = _first_order(model, damping)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [A21, A22]])
    B = np.vstack([np.hstack([F, np.zeros((n, len(model.actuators)))]), B2])
    rows = [row for group in _outputs(model, damping).values() for row in group]
    Cout = np.array([r[1] for r in rows])
    Dout = np.array([r[2] for r in rows])
    states = state_names(model.dofs)
    if realization != "physical":
        T, states, Am, project = _realization(model, realization, damping, A)
        B = project(B)
        Cout = Cout @ T
        A = Am
    return control.ss(
        A, B, Cout, Dout,
        states=states,
        inputs=list(model.ground_inputs) + list(model.actuators),
        outputs=[r[0] for r in rows],
        name=name or f"{model.description.name}_{model.variant}",
    )


def _energy_scale(model: Model) -> np.ndarray:
    """Diagonal of the scaled realisation's transform: 1/sqrt(K_ii), 1/sqrt(M_ii)."""
    return np.r_[1.0 / np.sqrt(np.diag(model.K)), 1.0 / np.sqrt(np.diag(model.M))]


def _mirror(model: Model):
    """The model's mirror symmetry as a signed DOF permutation S (S @ S = I), or None.

    Candidates: the fuselage roll DOF reverses; two DOFs with equal mass,
    stiffness and damping diagonals swap when that leaves the rest fixed.
    Accepted only if ``S' M S = M``, ``S' K S = K``, ``S' C S = C`` hold to
    1e-12 and S maps the ground and actuator input columns onto each other.
    """
    roll = (model.description.fuselage or {}).get("roll")
    if not roll or roll not in model.dofs:
        return None
    n = model.n
    diag = np.column_stack([np.diag(model.M), np.diag(model.K), np.diag(model.C)])
    S = np.eye(n)
    S[model.index(roll), model.index(roll)] = -1.0
    free = [i for i in range(n) if model.dofs[i] != roll]
    for i in free:
        if S[i, i] != 1.0 or np.count_nonzero(S[i]) != 1:
            continue
        for j in free:
            if j <= i or S[j, j] != 1.0:
                continue
            if np.allclose(diag[i], diag[j], rtol=1e-12, atol=0.0):
                trial = S.copy()
                trial[[i, j]] = trial[[j, i]]
                if _invariant(model, trial):
                    S = trial
                    break
    if not _invariant(model, S) or np.array_equal(S, np.eye(n)):
        return None
    return S


def _invariant(model: Model, S) -> bool:
    for M in (model.M, model.K, model.C):
        if not np.allclose(S.T @ M @ S, M, rtol=0.0, atol=1e-12 * np.abs(M).max()):
            return False
    for B in (model.K_r, model.C_r, model.B_u):
        if B.size:
            SB = S @ B
            # every column of S B is a column of B (inputs map onto inputs)
            for col in SB.T:
                if not np.any(np.all(np.isclose(B.T, col, rtol=0.0,
                                                atol=1e-12 * max(np.abs(B).max(), 1e-300)),
                                     axis=1)):
                    return False
    return True


def _symmetry_bases(S):
    """Orthonormal bases (Qs, Qa) of the +1 and -1 eigenspaces of a signed permutation."""
    n = S.shape[0]
    sym, anti, done = [], [], set()
    for i in range(n):
        if i in done:
            continue
        j = int(np.flatnonzero(S[:, i])[0])
        e = np.zeros(n)
        if j == i:
            e[i] = 1.0
            (sym if S[i, i] > 0 else anti).append(e)
        else:
            e[i] = e[j] = np.sqrt(0.5)
            f = np.zeros(n)
            f[i], f[j] = np.sqrt(0.5), -np.sqrt(0.5)
            sym.append(e)
            anti.append(f)
            done.add(j)
        done.add(i)
    return np.array(sym).T, np.array(anti).T


def _modal_blocks(As):
    """Real modal basis of one matrix: list of (|lam|, columns, A block) per mode."""
    from ..algorithms.fastresponse import ModalForm

    mf = ModalForm(As)
    lam, Vk = mf.lam[mf.keep], mf.from_balanced(mf.Vk)
    out = []
    for i in range(lam.size):
        v = Vk[:, i] / np.linalg.norm(Vk[:, i])
        if lam[i].imag > 0:
            # A [a b] = [a b] [[s, w], [-w, s]] for v = a + jb, lam = s + jw
            s_, w_ = lam[i].real, lam[i].imag
            out.append((lam[i], np.column_stack([v.real, v.imag]),
                        np.array([[s_, w_], [-w_, s_]])))
        else:
            out.append((lam[i], v.real[:, None], np.array([[lam[i].real]])))
    return out


def _realization(model: Model, realization: str, damping: bool, A: np.ndarray):
    """(T, state names, realised A, projection B -> T^-1 B) with x_physical = T z."""
    if realization not in REALIZATIONS:
        raise ValueError(f"realization: must be one of {', '.join(map(repr, REALIZATIONS))}, "
                         f"got {realization!r}")
    t = _energy_scale(model)
    As = A * t[None, :] / t[:, None]
    if realization == "scaled":
        return np.diag(t), state_names(model.dofs), As, lambda B: B / t[:, None]
    n = model.n
    S = _mirror(model)
    if S is None:
        subspaces = [np.eye(2 * n)]
    else:
        Qs, Qa = _symmetry_bases(S)
        subspaces = [scipy.linalg.block_diag(Q, Q) for Q in (Qs, Qa)]
        Q = np.hstack(subspaces)
        cross = Q.T @ As @ Q
        k = subspaces[0].shape[1]
        if np.abs(cross[:k, k:]).max(initial=0.0) > 1e-12 * np.abs(As).max():
            subspaces = [np.eye(2 * n)]          # not decoupled after all
    modes = []                                   # (lam, subspace index, local cols, block)
    for q, Q in enumerate(subspaces):
        for lam, cols, block in _modal_blocks(Q.T @ As @ Q):
            modes.append((lam, q, cols, block))
    modes.sort(key=lambda m: abs(m[0]))
    cols, blocks, names = [], [], []
    for k, (lam, q, local, block) in enumerate(modes, start=1):
        v = subspaces[q] @ local
        share = (v[:n] ** 2 + v[n:] ** 2).sum(axis=1)       # energy of each DOF
        tag = f"mode{k}_{model.dofs[int(np.argmax(share))]}_{abs(lam) / (2 * np.pi):.2f}Hz"
        cols.append(v)
        blocks.append(block)
        names += [f"{tag}_re", f"{tag}_im"] if block.shape[0] == 2 else [tag]
    T = t[:, None] * np.hstack(cols)

    def project(B):
        """T^-1 B subspace by subspace: an input with no component in a subspace
        (a symmetric input and the antisymmetric modes) gets exact zeros there."""
        Bs = B / t[:, None]
        parts = {}
        for q, Q in enumerate(subspaces):
            local = [m[2] for m in modes if m[1] == q]
            parts[q] = iter(np.linalg.solve(np.hstack(local), Q.T @ Bs)
                            .reshape(-1, B.shape[1]))
        rows = []
        for _, q, local, _ in modes:
            rows += [next(parts[q]) for _ in range(local.shape[1])]
        return np.array(rows)

    return T, names, scipy.linalg.block_diag(*blocks), project


def realization_transform(model: Model, realization: str = "scaled",
                          damping: bool = True) -> np.ndarray:
    r"""The state transformation of a realisation: ``x_physical = T @ z``.

    Parameters
    ----------
    model : Model
        The model.
    realization : {"physical", "scaled", "modal"}, optional
        Default ``"scaled"``.
    damping : bool, optional
        As for :func:`to_statespace`.

    Returns
    -------
    ndarray, shape (2n, 2n)
        ``T`` with ``x = T z`` between the physical states ``x`` (m, rad;
        the rate states of :func:`to_statespace`, m/s, rad/s) and the
        states ``z`` of ``to_statespace(realization=...)``: so
        ``A_z = T^-1 A T``, ``B_z = T^-1 B``, ``C_z = C T``, ``D`` unchanged.

    Raises
    ------
    ValueError
        For an unknown `realization`.

    Notes
    -----
    ``"scaled"``: ``T = diag(1/sqrt(K_ii), 1/sqrt(M_ii))``, so a
    displacement state holds ``sqrt(K_ii) x_i`` and a rate state
    ``sqrt(M_ii) v_i``, both in sqrt(J): twice the square root of the
    strain and kinetic energy the DOF would store alone. States keep their
    names. On the paper model it lowers the 2-norm condition number of
    ``A`` from 2.1e5 to 4.7e3 (cond(T) = 3.3e3).

    ``"modal"``: the real modal form of the damped eigenproblem, computed
    on the scaled ``A`` (balanced and condition-checked as in
    :mod:`aircraft_ss.algorithms.fastresponse`): for each complex pair
    ``lam = s + jw`` with eigenvector ``a + jb`` (unit norm in scaled
    coordinates) the states ``z_re, z_im`` obey
    ``[z_re; z_im]' = [[s, w], [-w, s]] [z_re; z_im]`` and ``x = T z`` with
    columns ``a, b``; a real (overdamped) eigenvalue gives one state.
    Modes are sorted by ``|lam|`` and named
    ``"mode<k>_<dominant DOF>_<|lam|/2pi in Hz>Hz_re"`` / ``"_im"`` (no
    suffix for a real one), the dominant DOF the one holding the largest
    share of the mode's energy. ``A`` is exactly block diagonal.

    If the model is left-right symmetric (a roll DOF that reverses and
    pairs of DOFs that swap, found from the model and accepted only if
    ``M``, ``K``, ``C`` and the input maps are invariant to 1e-12), the
    symmetric and antisymmetric motions are decomposed separately, so every
    mode is exactly one or the other and a symmetric input (the nose tyre,
    the nose actuator) has exactly zero input into the antisymmetric (roll)
    modes: python-control's ``minreal`` at its default tolerance then
    removes exactly those states. On the paper model: cond(V) = 12 for the
    eigenvectors (scaled coordinates), cond(T) = 4.0e3, cond(A) = 3.8e3.
    The Krylov matrices of ``control.ctrb``/``obsv`` stay numerically rank
    2 in any coordinates (eigenvalues from 0.66 to 2500 rad/s); per modal
    block they give the right ranks (0 for an uncontrollable mode).

    Examples
    --------
    >>> import numpy as np
    >>> from aircraft_ss import paper_model
    >>> model = paper_model()
    >>> T = realization_transform(model, "scaled")
    >>> phys, scaled = model.to_statespace(), model.to_statespace(realization="scaled")
    >>> bool(np.allclose(T @ scaled.A, phys.A @ T)), scaled.state_labels == phys.state_labels
    (True, True)
    >>> modal = model.to_statespace(realization="modal")
    >>> modal.state_labels[3:5]              # the roll mode, a complex pair
    ['mode4_phi_1.64Hz_re', 'mode4_phi_1.64Hz_im']
    """
    damping = flag("damping", damping)
    if realization == "physical":
        return np.eye(2 * model.n)
    n = model.n
    F, A21, A22, B2 = _first_order(model, damping)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [A21, A22]])
    return _realization(model, realization, damping, A)[0]
