"""The :class:`Model`: a description assembled into ``M x'' + C x' + K x = F`` with its DOF names."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .._checks import flag
from ..exceptions import ModelError
from ..results import Result
from .assembly import Assembly, assemble
from .conditioning import _check_not_free
from .description import Description
from .modal import ModalResult, modal_analysis
from .roles import Topology, topology
from .statespace import _check_signal_names

__all__ = ['Model']


class Model(Result):
    """Second-order model ``M x'' + C x' + K x = K_r r + C_r r' + B_u u``.

    Built from a :class:`~aircraft_ss.model.description.Description` by the one
    assembly routine; never from typed matrices.

    Parameters
    ----------
    description : Description
        The validated model description.
    variant : str
        Which variant this model is (informational; see :func:`make_variant`).

    Attributes
    ----------
    dofs : tuple of str
        DOF names in state order (the paper's Eq. (6) for :func:`paper_model`).
    M, C, K : ndarray, shape (n, n)
        Mass (kg; kg*m^2 for rotations), damping (N*s/m) and stiffness (N/m)
        matrices; rotation rows and columns are per radian.
    ground_inputs : tuple of str
        Prescribed ground motions, e.g. ``("r_n", "r_l", "r_r")`` (m).
    K_r, C_r : ndarray, shape (n, n_ground)
        Generalised force per metre (N/m) and per m/s (N*s/m) of each ground input.
    actuators : tuple of str
        Force inputs acting in links, e.g. ``("u_n", "u_l", "u_r")`` (N).
    B_u : ndarray, shape (n, n_act)
        Generalised force per newton of each actuator (positive extends its link).
    links : tuple of str
        Link names; ``U`` (n_links, n) and ``G`` (n_links, n_ground) give their
        deflections ``U @ x - G @ r`` (m, positive when extended).
    points : tuple of str
        Fuselage points; ``P`` (n_points, n) gives their vertical motion ``P @ x`` (m).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> model = paper_model()
    >>> model.dofs[:6]
    ('y_tn', 'y_tl', 'y_tr', 'y_f', 'theta', 'phi')
    >>> print(f"{model.modes().frequencies_hz[0]:.3f} Hz")
    0.754 Hz
    """

    def __init__(self, description: Description, variant: str = "full"):
        if not isinstance(description, Description):
            raise ModelError(
                f"Model needs a Description (from aircraft_ss.model.read_description or "
                f"parse_description; or use load_model(path) or paper_model()), got "
                f"{type(description).__name__}")
        self.description = description
        self.variant = variant
        a: Assembly = assemble(description)
        self.dofs = description.dofs
        self.labels = tuple(b.label or b.name for b in description.bodies)
        self.M, self.C, self.K = a.M[0], a.C[0], a.K[0]
        self.ground_inputs = description.ground_inputs
        self.K_r, self.C_r = a.K_r[0], a.C_r[0]
        self.actuators = description.actuators
        self.B_u = a.B_u[0]
        self.links = tuple(link.name for link in description.links)
        self.U, self.G = a.U[0], a.G
        self.points = tuple(p.name for p in description.points)
        self.P = a.P[0]
        self.topology: Topology = topology(description)
        """Roles: occupants, gears, fuselage DOFs (see :mod:`aircraft_ss.model.roles`)."""
        _check_not_free(self)
        _check_signal_names(self)

    # -- conveniences ----------------------------------------------------
    @property
    def n(self) -> int:
        """Number of DOFs."""
        return len(self.dofs)

    @property
    def parameters(self) -> dict[str, float]:
        """Every parameter of the description by path, SI values."""
        return {k: p.value for k, p in self.description.parameters.items()}

    def index(self, dof: str) -> int:
        """Position of a DOF in the state vector.

        Parameters
        ----------
        dof : str
            A DOF name of ``dofs`` (``"y_h"``, ``"theta"``, ...).

        Returns
        -------
        int
            Its 0-based index in ``dofs``: the row and column of ``M``, ``C``,
            ``K``, and the position of its displacement (m or rad) in the
            state ``[x; v]`` (its velocity is at ``n + index``).

        Raises
        ------
        ModelError
            If the model has no such DOF.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> paper_model().index("y_h")
        10
        """
        try:
            return self.dofs.index(dof)
        except ValueError:
            raise ModelError(f"no DOF {dof!r}; the model has {', '.join(self.dofs)}") from None

    def link_vector(self, link: str) -> tuple[np.ndarray, np.ndarray]:
        """Deflection vectors ``(u, g)`` of a link: deflection = u @ x - g @ r (m).

        Parameters
        ----------
        link : str
            A link name of ``links`` (``"seat_suspension"``, ``"nose_tyre"``, ...).

        Returns
        -------
        u : ndarray, shape (n,)
            Row of ``U``: deflection (m, positive when extended) per unit of
            each DOF (per m of a translation, per rad of a rotation, i.e. m/rad).
        g : ndarray, shape (n_ground,)
            Row of ``G``: deflection per metre of each ground input (m/m, -),
            entering with a minus sign.

        Raises
        ------
        ModelError
            If the model has no such link.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> u, g = paper_model().link_vector("nose_tyre")
        >>> u[:4].tolist(), g.tolist()
        ([1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
        """
        if link not in self.links:
            raise ModelError(f"no link {link!r}; the model has {', '.join(self.links)}")
        j = self.links.index(link)
        return self.U[j], self.G[j]

    def point_vector(self, point: str) -> np.ndarray:
        """Vector ``p`` with the point's vertical motion ``p @ x`` (m).

        Parameters
        ----------
        point : str
            A fuselage point of ``points`` (``"seat_mount"``, ...).

        Returns
        -------
        ndarray, shape (n,)
            Row of ``P``: the point's vertical motion (m) per unit of each DOF
            (1 for the fuselage bounce, the signed lever arm in m/rad for
            pitch and roll, 0 elsewhere).

        Raises
        ------
        ModelError
            If the model has no such point.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> model = paper_model()
        >>> p = model.point_vector("seat_mount")
        >>> float(p[model.index("y_f")]), float(p[model.index("theta")])   # -, m/rad
        (1.0, -7.0)
        """
        if point not in self.points:
            raise ModelError(f"no point {point!r}; the model has {', '.join(self.points) or 'none'}")
        return self.P[self.points.index(point)]

    def with_values(self, **values: float) -> Model:
        """A copy with parameters changed, by path or symbol, SI values.

        Parameters
        ----------
        **values : float
            New values by symbol as keywords (``k_fs=62e3``) or by
            description path through a mapping
            (``**{"links.seat_suspension.k": 62e3}``), in SI: kg, kg*m^2,
            N/m, N*s/m, m. A symbol naming several values (``l_t``) changes
            them together.

        Returns
        -------
        Model
            A new model of the same variant, reassembled from the changed
            description; this model is unchanged.

        Raises
        ------
        ModelError
            For an unknown name, a value that is not finite and positive
            (zero allowed for a damping), or a resulting free body.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> stiff = paper_model().with_values(k_fs=62e3)   # seat twice as stiff
        >>> float(stiff.description.value("links.seat_suspension.k"))
        62000.0
        """
        return Model(self.description.with_values(values), self.variant)

    def modes(self) -> ModalResult:
        """Undamped natural frequencies and mass-normalised mode shapes.

        Returns
        -------
        ModalResult
            ``frequencies_hz`` (Hz) and ``omega`` (rad/s) ascending;
            ``shapes`` columns with ``S.T @ M @ S = I``.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> modes = paper_model().modes()
        >>> print(f"{modes.frequencies_hz[-1]:.2f} Hz", modes.dominant[-1])   # the head mode
        37.00 Hz y_h
        """
        result = modal_analysis(self.M, self.K, self.dofs, self.labels)
        if self.description.beams:
            from .beam import beam_mode_names

            result = replace(result, names=beam_mode_names(
                self.description, self.M, self.K, result.shapes, self.labels))
        return result

    def frequency_sensitivities(self, include_damping: bool = False):
        """Analytic derivatives of every natural frequency w.r.t. every parameter.

        See :func:`aircraft_ss.model.sensitivity.frequency_sensitivities`.

        Parameters
        ----------
        include_damping : bool, optional
            Also list the damping parameters (their columns are zero: the
            undamped frequencies do not depend on damping). Default False.

        Returns
        -------
        SensitivityResult
            ``frequencies_hz`` (n,), Hz; ``absolute`` (n, P), ``df/dp`` in Hz
            per SI unit of each parameter; ``normalised`` (n, P),
            ``p/f df/dp`` (-); with the parameter paths and symbols.

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> sens = paper_model().frequency_sensitivities()
        >>> sens.absolute.shape[0]
        11
        """
        include_damping = flag("include_damping", include_damping)
        from .sensitivity import frequency_sensitivities

        return frequency_sensitivities(self, include_damping)

    def to_statespace(self, damping: bool = True, name: str | None = None,
                      realization: str = "physical"):
        """The first-order plant as a named python-control ``StateSpace``.

        See :func:`aircraft_ss.model.statespace.to_statespace`.

        Parameters
        ----------
        damping : bool, optional
            ``False`` drops every damper (C = 0): the undamped plant, whose
            poles are ``+-j omega_i`` (rad/s). Default True.
        name : str, optional
            System name (default ``"<model>_<variant>"``).
        realization : {"physical", "scaled", "modal"}, optional
            State coordinates (default ``"physical"``); see
            :func:`aircraft_ss.model.statespace.realization_transform`. The
            inputs, outputs and input/output behaviour are the same.

        Returns
        -------
        control.StateSpace
            ``2n`` states ``"<dof>"`` (m, rad) and ``"<dof>_dot"`` (m/s,
            rad/s); inputs the ground motions (m; ``floor`` or
            ``floor_<point>`` in the ``"pilot"`` variant) then the actuator
            forces (N); outputs the displacements (m, rad), velocities (m/s,
            rad/s), proper accelerations ``"<dof>_ddot"`` (m/s^2, rad/s^2),
            gear strokes ``stroke_*`` and tyre deflections ``tyre_*`` as
            compressions (m) and the floor acceleration under each occupant,
            ``floor_ddot`` (one occupant) or ``floor_ddot_<occupant>``
            (several), m/s^2 (see :func:`aircraft_ss.model.statespace.output_groups`).

        Examples
        --------
        >>> from aircraft_ss import paper_model
        >>> sys = paper_model("vertical").to_statespace(damping=False)
        >>> sys.nstates, sys.input_labels
        (18, ['r_n', 'r_l', 'r_r', 'u_n', 'u_l', 'u_r'])
        """
        damping = flag("damping", damping)
        from .statespace import to_statespace

        return to_statespace(self, damping=damping, name=name, realization=realization)

    # -- display: the result base's table, text and rich display ----------
    _units = {"mass": "kg", "inertia": "kg*m^2"}

    def table(self) -> list[dict]:
        """One row per DOF: its name, label, role and mass or inertia.

        Returns
        -------
        list of dict
            ``dof``, ``label``, ``role`` (from :attr:`topology`: occupant
            body, gear tyre, fuselage motion; ``""`` for others), ``mass``
            (kg, translations) or ``inertia`` (kg*m^2, rotations), the body's
            value where it has one, else the diagonal of ``M``.
        """
        roles = {}
        for occ in self.topology.occupants:
            for k, b in enumerate(occ.bodies):
                where = "seat" if k == 0 else "head" if k == len(occ.bodies) - 1 else "body"
                roles[b] = f"{occ.title} {where}"
        for g in self.topology.gears:
            roles[g.tyre] = f"{g.title} tyre"
        for motion, dof in self.topology.fuselage.items():
            if dof:
                roles[dof] = f"fuselage {motion}"
        bodies = {b.name: b for b in self.description.bodies}
        rows = []
        for i, dof in enumerate(self.dofs):
            body = bodies.get(dof)
            value = (float(self.description.value(body.parameter))
                     if body is not None and body.parameter in self.description.parameters else float(self.M[i, i]))
            rotational = body.rotational if body is not None else False
            rows.append({"dof": dof, "label": self.labels[i], "role": roles.get(dof, ""),
                         "mass": None if rotational else value, "inertia": value if rotational else None})
        return rows

    def headline(self) -> str:
        """One line: the model's title, variant and size.

        Returns
        -------
        str
        """
        d = self.description
        return (f"{d.title or d.name} ({self.variant!r} variant): {self.n} DOFs, "
                f"{len(self.ground_inputs)} ground inputs, {len(self.actuators)} actuators")

    def verdicts(self) -> list[str]:
        """The roles in words: occupants with their bodies, gears with their links.

        Returns
        -------
        list of str
        """
        topo = self.topology
        out = [f"occupant {o.title}: {', '.join(o.bodies)} (seat on {o.point or o.floor_input})"
               for o in topo.occupants]
        out += [f"gear {g.title}: tyre {g.tyre}, strut {g.strut}"
                + (f", actuator {g.actuator}" if g.actuator else "") for g in topo.gears]
        if topo.fuselage_dofs:
            out.append(f"fuselage: {', '.join(f'{r} {d}' for r, d in topo.fuselage.items() if d)}")
        return out

    def _repr_html_(self) -> str:
        modes = self.modes()
        return (super()._repr_html_() + f"<p><b>undamped modes</b></p>{modes._repr_html_()}")

    def _repr_markdown_(self) -> str:
        return super()._repr_markdown_() + "\n\n**undamped modes**\n\n" + self.modes().markdown()

    def __repr__(self) -> str:
        return (f"Model({self.description.name!r}, variant={self.variant!r}, "
                f"dofs={len(self.dofs)}, inputs={self.ground_inputs + self.actuators})")
