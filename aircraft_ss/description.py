"""Deprecated path of version 0.1: its names moved to :mod:`aircraft_ss.exceptions`,
:mod:`aircraft_ss.model.description`, :mod:`aircraft_ss.model.reader`.

Each name still resolves here, with a ``DeprecationWarning`` naming its new path.
"""

from ._deprecation import lazy_module

_MOVED = {
    'Beam': 'aircraft_ss.model.description.Beam',
    'Body': 'aircraft_ss.model.description.Body',
    'Description': 'aircraft_ss.model.description.Description',
    'GearRole': 'aircraft_ss.model.description.GearRole',
    'Link': 'aircraft_ss.model.description.Link',
    'ModelError': 'aircraft_ss.exceptions.ModelError',
    'OccupantRole': 'aircraft_ss.model.description.OccupantRole',
    'Parameter': 'aircraft_ss.model.description.Parameter',
    'Point': 'aircraft_ss.model.description.Point',
    'parse_description': 'aircraft_ss.model.reader.parse_description',
    'read_description': 'aircraft_ss.model.reader.read_description',
}

__all__ = list(_MOVED)
__getattr__, __dir__ = lazy_module(__name__, {}, _MOVED)
