"""aircraft_ss: ride dynamics of an aircraft with its pilot on board.

The reference paper's 11-DOF aircraft-and-pilot model as data, assembled into
``M x'' + C x' + K x = F`` and converted to named python-control state-space
plants for modal, runway, ride-comfort and active-gear studies. SI units
throughout; frequencies in rad/s where python-control takes them, in Hz in
tables and plots.

The package is built in floors, each importing only from the floors before it:
:mod:`~aircraft_ss.algorithms` -> :mod:`~aircraft_ss.model` ->
:mod:`~aircraft_ss.excitation` -> :mod:`~aircraft_ss.analysis` ->
:mod:`~aircraft_ss.comfort` -> :mod:`~aircraft_ss.active` ->
:mod:`~aircraft_ss.nonlinear` -> :mod:`~aircraft_ss.roughness` ->
:mod:`~aircraft_ss.reporting`.
This module is a curated facade over them; nothing is imported until a name
is first used, so ``import aircraft_ss`` is cheap and has no side effects.
"""

from ._deprecation import lazy_module
from ._version import __version__ as __version__

_FLOORS = ("algorithms", "model", "excitation", "analysis", "comfort", "active", "nonlinear", "roughness",
           "reporting", "plotting", "results")

_EXPORTS = {
    # the floors, as submodules
    **{floor: "" for floor in _FLOORS},
    # the model
    "Description": ".model.description",
    "ModelError": ".exceptions",
    "parse_description": ".model.reader",
    "read_description": ".model.reader",
    "Model": ".model.core",
    "VARIANTS": ".model.variants",
    "make_variant": ".model.variants",
    "load_model": ".model.shipped",
    "paper_model": ".model.shipped",
    "flexible_model": ".model.shipped",
    "ModalResult": ".model.modal",
    "modal_analysis": ".model.modal",
    # fast responses
    "modal_forced_response": ".algorithms.fastresponse",
    "modal_frequency_response": ".algorithms.fastresponse",
    # runway inputs
    "landing_impact": ".excitation.inputs",
    "runway_frequency_response": ".excitation.inputs",
    "runway_geometry": ".excitation.inputs",
    "runway_system": ".excitation.inputs",
    "taxi": ".excitation.inputs",
    "taxi_inputs": ".excitation.inputs",
    # analyses
    "damped_modes": ".analysis.freevibration",
    "free_vibration": ".analysis.freevibration",
    "floor_to_head": ".analysis.transmissibility",
    "runway_to_head": ".analysis.transmissibility",
    "seat_to_head": ".analysis.transmissibility",
    "SweepResult": ".analysis.sweeps",
    "sweep": ".analysis.sweeps",
    "pilot_population": ".analysis.population",
    # comfort
    "random_runway_rms": ".comfort.randomrunway",
    # robust active gear
    "generalized_plant": ".active.robust",
    "h2_design": ".active.robust",
    "hinf_design": ".active.robust",
    # the live explorer in Jupyter (the optional [explore] extra, imported on first use)
    "explore": ".reporting.explorer",
    # modules of version 0.1, still importable under these names (deprecated paths)
    "runway": "",
    "ridecomfort": "",
    "robust": "",
    "transmissibility": "",
    "polezero": "",
}

__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_module(__name__, _EXPORTS)
