"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.model.gearlaws`,
:mod:`aircraft_ss.nonlinear.droptest`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'DESIGN_SINK_RATE': 'aircraft_ss.model.gearlaws.DESIGN_SINK_RATE',
    'DropTest': 'aircraft_ss.nonlinear.droptest.DropTest',
    'G': 'aircraft_ss.model.gearlaws.G',
    'OleoStrut': 'aircraft_ss.model.gearlaws.OleoStrut',
    'P_ATM': 'aircraft_ss.model.gearlaws.P_ATM',
    'Tyre': 'aircraft_ss.model.gearlaws.Tyre',
    'calibrate_oleo': 'aircraft_ss.model.gearlaws.calibrate_oleo',
    'drop_test': 'aircraft_ss.nonlinear.droptest.drop_test',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
