"""One convention for the weights of every active-gear design: per named signal, in inverse units.

The LQR and LQG (:func:`~aircraft_ss.active.lqr_design`,
:func:`~aircraft_ss.active.lqg_design`) and the generalized plant of the H2
and H-infinity designs (:func:`~aircraft_ss.active.generalized_plant`) take
their weights the same way: ``weights={signal: 1 / size}``, one entry per
named signal, each the inverse of the size of that signal that counts as
"one unit" of cost. ``{"stroke": 1 / 0.05}`` reads "1 per 50 mm of stroke",
in 1/m; ``{"force": 1 / 1e4}`` "1 per 10 kN", in 1/N. Every design then
minimises a sum of squares of the weighted signals ``w_i z_i``
(dimensionless): the LQR the integral of ``sum (w_i z_i)^2``, the H2 design
its mean, the H-infinity design its peak gain.

A signal is named by its role or by its own name:

- ``"seat"``, ``"head"``: the occupant's seat and head acceleration (m/s^2;
  weight in s^2/m). In the generalized plant (H2, H-infinity) they pass the
  ISO 2631-1 ``Wk`` weighting first (ISO 2631-1:1997, 6.4.2, the rational
  filter of :func:`aircraft_ss.comfort.weighting`), so that ``{"seat": 1}``
  makes the squared H2 norm the seat ``a_w^2``. In the LQR they are
  unweighted in frequency: a static full-state feedback has no filter states
  to carry ``Wk``.
- ``"bounce"`` (m/s^2), ``"pitch"``, ``"roll"`` (rad/s^2): the fuselage
  accelerations;
- ``"stroke"``, ``"tyre"`` (m): every gear stroke, every tyre deflection;
- ``"force"`` (N): every actuator force;
- any plant output or actuator by its name (``"stroke_n"``, ``"u_l"``,
  ``"theta_ddot"``), in the inverse of its own unit; a name overrides the
  role that includes it (``{"stroke": 20, "stroke_n": 40}``). A role name
  always means the role, also in a model whose own names include it (a seat
  DOF named ``"seat"``: ``"seat"`` is its acceleration, the role, not the
  displacement output of that name), so that the default weights mean the
  same on every model.

A weight is finite and ``>= 0``; 0 leaves the signal out. :func:`weight_terms`
resolves the names of one model.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from .._checks import flag, non_negative, suggest
from ..model.statespace import output_groups
from ..plotting import signal_unit
from .plant import role_outputs

__all__ = ["ROLES", "WeightTerm", "weight_terms", "inverse_unit"]

#: The role names a weight may take, and what each weights.
ROLES = {
    "seat": "the occupant's seat acceleration",
    "head": "the occupant's head acceleration",
    "bounce": "the fuselage bounce acceleration",
    "pitch": "the fuselage pitch acceleration",
    "roll": "the fuselage roll acceleration",
    "stroke": "every gear stroke",
    "tyre": "every tyre deflection",
    "force": "every actuator force",
}


@dataclass(frozen=True)
class WeightTerm:
    """One weighted signal.

    Attributes
    ----------
    key : str
        The name the weight was given under (a role or the signal's name).
    signal : str
        The plant output or actuator input weighted.
    weight : float
        The weight, in the inverse of ``unit``.
    unit : str
        The signal's SI unit.
    iso : str
        ``"Wk"`` if the signal passes the ISO 2631-1 ``Wk`` weighting first,
        else ``""``.
    """

    key: str
    signal: str
    weight: float
    unit: str
    iso: str = ""

    @property
    def size(self) -> float:
        """The size of the signal that costs 1 (``1 / weight``, in ``unit``).

        Returns
        -------
        float
        """
        return 1.0 / self.weight if self.weight else float("inf")


def inverse_unit(unit: str) -> str:
    """The unit of a weight on a signal of ``unit``: ``1/m``, ``s²/m``, ``1/N``.

    Parameters
    ----------
    unit : str
        The signal's SI unit.

    Returns
    -------
    str

    Examples
    --------
    >>> inverse_unit("m"), inverse_unit("m/s²"), inverse_unit("rad/s²")
    ('1/m', 's²/m', 's²/rad')
    """
    if "/" in unit:
        num, den = unit.split("/", 1)
        return f"{den}/{num}"
    return f"1/{unit}"


def weight_terms(plant, weights, *, defaults: Mapping[str, float], occupant: str | None = None,
                 iso_roles: tuple[str, ...] = (), strict: bool = True,
                 argument: str = "weights") -> tuple[WeightTerm, ...]:
    """The weighted signals of ``weights`` on an active plant.

    Parameters
    ----------
    plant : ActivePlant
        The plant (:func:`aircraft_ss.active.active_plant`).
    weights : mapping, str, sequence of str or None
        ``{name: weight}`` (weight in the inverse of the signal's unit, see
        the module notes); a name or names alone take their weight from
        ``defaults`` (1 if it has none); ``None`` is ``defaults``.
    defaults : mapping
        The design's default weights (same form).
    occupant : str, optional
        Whose seat and head ``"seat"`` and ``"head"`` are; default the first.
    iso_roles : tuple of str, optional
        Roles weighted through ISO 2631-1 ``Wk`` (the generalized plant's
        ``("seat", "head")``); default none.
    strict : bool, optional
        If True (default), a role that has no signal in this model (``"seat"``
        without an occupant, ``"roll"`` in the vertical variant) is an error;
        if False it is left out.
    argument : str, optional
        The argument name, for messages; default ``"weights"``.

    Returns
    -------
    tuple of WeightTerm
        In the order given (a role's signals in the model's order); terms
        of weight 0 left out.

    Raises
    ------
    ValueError
        For an unknown name (with the closest known ones), a weight that is
        negative or not finite, or (``strict``) a role the model lacks.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import active_plant
    >>> terms = weight_terms(active_plant(paper_model()), {"stroke": 1 / 0.05, "u_n": 1e-4},
    ...                      defaults={})
    >>> [(t.signal, round(t.size, 3), t.unit) for t in terms]
    [('stroke_n', 0.05, 'm'), ('stroke_l', 0.05, 'm'), ('stroke_r', 0.05, 'm'), ('u_n', 10000.0, 'N')]
    >>> weight_terms(active_plant(paper_model()), {"strok": 1.0}, defaults={})
    Traceback (most recent call last):
    ...
    ValueError: weights: unknown signal 'strok'; did you mean 'stroke' or 'stroke_r'? -- weight a role ...
    """
    if weights is None:
        weights = defaults
    if isinstance(weights, str):
        weights = [weights]
    if not isinstance(weights, Mapping):
        weights = {k: defaults.get(k, 1.0) for k in weights}
    model = plant.model
    outputs = list(plant.system.output_labels)
    controls = list(plant.controls)
    groups = output_groups(model)
    single = role_outputs(model, occupant)
    strict = flag("strict", strict)
    terms: dict[tuple[str, str], WeightTerm] = {}
    by_name: set[str] = set()

    def add(key, signal, value, iso=""):
        if (signal, iso) in terms and terms[(signal, iso)].key in by_name and key not in by_name:
            return                                        # a signal's own name overrides its role
        unit = signal_unit(model, signal)
        w = non_negative(f"{argument}[{key!r}]", value, inverse_unit(unit))
        terms[(signal, iso)] = WeightTerm(key, signal, w, unit, iso)

    for key, value in weights.items():
        if not isinstance(key, str):
            raise ValueError(f"{argument}: names must be strings, got {key!r}")
        if key not in ROLES and (key in outputs or key in controls):
            by_name.add(key)
            add(key, key, value)
            continue
        if key not in ROLES:
            known = list(ROLES) + outputs + controls
            raise ValueError(f"{argument}: unknown signal {key!r}{suggest(key, known)} -- weight a "
                             f"role ({', '.join(ROLES)}) or a plant output or actuator "
                             f"({', '.join(outputs + controls)})")
        if key in ("stroke", "tyre"):
            signals = [o for o in groups[key] if o in outputs]
        elif key == "force":
            signals = controls
        else:
            signals = [single[key]] if single[key] in outputs else []
        if not signals:
            if strict and not (isinstance(value, (int, float)) and value == 0):
                what = (f"an occupant, which the {model.variant!r} variant does not have"
                        if key in ("seat", "head") and not model.topology.occupants
                        else f"a signal of {ROLES[key]}, which the {model.variant!r} variant "
                             f"does not have")
                raise ValueError(f"{argument}: {key!r} needs {what}; leave it out (or give it 0)")
            continue
        for sig in signals:
            add(key, sig, value, "Wk" if key in iso_roles else "")
    return tuple(t for t in terms.values() if t.weight > 0)
