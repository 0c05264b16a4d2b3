"""Signal names of a model's state-space plant (states, outputs, floor points), from the roles."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .core import Model

__all__ = ['state_names', 'floor_points', 'floor_outputs', 'short_names']


def state_names(dofs) -> list[str]:
    """State names of a plant: ``"<dof>"`` then ``"<dof>_dot"``.

    Parameters
    ----------
    dofs : sequence of str
        DOF names.

    Returns
    -------
    list of str
        The displacements (m, rad), then the rates (m/s, rad/s).

    Examples
    --------
    >>> state_names(["y_f", "theta"])
    ['y_f', 'theta', 'y_f_dot', 'theta_dot']
    """
    return [*dofs, *(f"{d}_dot" for d in dofs)]


def short_names(names) -> dict[str, str]:
    """Short forms of input names for output names: the part after the first ``_``.

    Parameters
    ----------
    names : sequence of str
        Input names (ground inputs or actuators).

    Returns
    -------
    dict
        ``{name: short}``: the part of each name after its first underscore
        (the whole name where it has none); every name kept whole if two short
        forms would clash.

    Examples
    --------
    >>> short_names(["runway_nose", "runway_left"])
    {'runway_nose': 'nose', 'runway_left': 'left'}
    >>> short_names(["runway_left", "taxiway_left"])
    {'runway_left': 'runway_left', 'taxiway_left': 'taxiway_left'}
    """
    names = list(dict.fromkeys(names))
    short = {n: n.split("_", 1)[1] if "_" in n.strip("_") else n for n in names}
    if len(set(short.values())) < len(short):
        return {n: n for n in names}
    return short


def floor_points(model: Model) -> list[str]:
    """Fuselage points that carry the occupant (the seat mount of the paper model).

    Parameters
    ----------
    model : Model
        Any variant with an occupant on the fuselage.

    Returns
    -------
    list of str
        Point names; the floor acceleration ``floor_ddot`` (m/s^2) is taken
        at these.
    """
    return list(dict.fromkeys(o.point for o in model.topology.occupants if o.point))


def floor_outputs(model: Model) -> dict[str, str]:
    """The floor-acceleration output of each occupant seated on the fuselage.

    Parameters
    ----------
    model : Model
        Any variant.

    Returns
    -------
    dict
        ``{occupant name: output name}``: ``"floor_ddot"`` where the model has
        one occupant, ``"floor_ddot_<occupant>"`` for each where it has several
        (m/s^2, the vertical acceleration of the fuselage point under the
        seat); empty for a model whose occupants sit on no fuselage point (the
        ``"pilot"`` variant).

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> floor_outputs(paper_model())
    {'pilot': 'floor_ddot'}
    """
    seated = [o for o in model.topology.occupants if o.point]
    if len(model.topology.occupants) == 1:
        return {o.name: "floor_ddot" for o in seated}
    return {o.name: f"floor_ddot_{o.name}" for o in seated}
