import os

os.environ.setdefault("MPLBACKEND", "Agg")

import pytest  # noqa: E402


@pytest.fixture(scope="session")
def model():
    from aircraft_ss import paper_model

    return paper_model()


@pytest.fixture(scope="session")
def ground_plant(model):
    """The paper model on its nonlinear gears, built once (its step matrices cached on it)."""
    from aircraft_ss.nonlinear import GroundPlant

    return GroundPlant(model)


@pytest.fixture(scope="session")
def paper_lqr(model):
    """The LQR design of the paper model, designed once per session."""
    from aircraft_ss.active import lqr_design

    return lqr_design(model)


@pytest.fixture(scope="session")
def paper_lqg(model):
    """The LQG design of the paper model, designed once per session."""
    from aircraft_ss.active import lqg_design

    return lqg_design(model)


@pytest.fixture(scope="session")
def table2():
    import numpy as np

    from aircraft_ss.model.shipped import paper_results

    return np.asarray(paper_results()["table2"]["frequencies_hz"])


@pytest.fixture
def no_slycot(monkeypatch):
    """python-control as it behaves without slycot, whether or not slycot is installed.

    ``import slycot`` (and ``from slycot import ...``) raises ImportError and
    python-control's cached answer to "is slycot installed?" is reset to no.
    """
    import sys

    import control.exception

    monkeypatch.setitem(sys.modules, "slycot", None)
    monkeypatch.setattr(control.exception, "slycot_installed", False)
    yield
