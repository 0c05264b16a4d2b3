"""Robust re-tuning over a parameter box: the worst-case LQR and the comparison of robustness studies."""

from __future__ import annotations

import math

import numpy as np
import scipy.optimize

from .._checks import text_table
from .uncertainty import ParameterBox, _points, _study

__all__ = ["compare_robustness", "robust_lqr"]


def compare_robustness(results) -> str:
    """Designs side by side over one box: nominal and worst seat a_w.

    Parameters
    ----------
    results : sequence of RobustnessResult
        Studies of several designs over the same box.

    Returns
    -------
    str
        One row per design: stable points, nominal a_w and reduction, worst
        a_w and reduction (m/s^2, %), and the worst point's values.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active import skyhook_design
    >>> from aircraft_ss.active.uncertainty import parameter_box, robustness_study
    >>> model = paper_model()
    >>> box = parameter_box(model, {"k_fs": (25e3, 40e3)})
    >>> print(compare_robustness([robustness_study(skyhook_design(model), box, levels=None)]))
    design ...
    skyhook ...
    """
    rows = []
    for r in results:
        i, w = r.nominal, r.worst
        where = ", ".join(f"{k}={v:.4g}" for k, v in r.values_at(w).items())
        rows.append((r.design, f"{int(r.stable.sum())}/{r.stable.size}", f"{r.a_w[i]:.4f}",
                     f"{100 * r.reduction[i]:.1f}", f"{r.a_w[w]:.4f}", f"{100 * r.reduction[w]:.1f}",
                     where))
    return text_table(("design", "stable", "nominal a_w", "red. %", "worst a_w", "red. %",
                       "worst at"), rows)


def robust_lqr(model, box: ParameterBox, *, tune=("seat", "stroke"), roughness_class: str = "C",
               speed: float = 10.0, n_freq: int = 600, name: str = "lqr_robust",
               maxiter: int = 40, weights=None, **legacy):
    r"""LQR weights re-tuned for the worst case over a parameter box (min-max over the vertices).

    Parameters
    ----------
    model : Model
        The nominal model (``box.model``).
    box : ParameterBox
        The uncertain parameters.
    tune : sequence of str, optional
        The names in the starting weights to tune (each by a factor, in
        log); default ``("seat", "stroke")``.
    roughness_class, speed : optional
        Runway of the a_w (ISO 8608 class, m/s); default class C, 10 m/s.
    n_freq : int, optional
        Frequency points of the a_w integrals during the search; default 600.
    name : str, optional
        Design name; default ``"lqr_robust"``.
    maxiter : int, optional
        Iterations of the Nelder-Mead search; default 40.
    weights : mapping, optional
        Starting weights, per named signal in the inverse of its unit (as
        :func:`~aircraft_ss.active.lqr_design`); default
        :data:`~aircraft_ss.active.DEFAULT_WEIGHTS`.
    **legacy : float
        Deprecated starting weights on squares (``stroke=1e6``, the others at
        their defaults), as :func:`~aircraft_ss.active.lqr_cost` took them.

    Returns
    -------
    ActiveDesign
        The LQR design at the tuned weights (``parameters`` holds them).

    Notes
    -----
    The objective is the largest seat ``a_w`` over the nominal point and the
    box's vertices (an unstable closed loop counts as infinitely bad), with
    each tuned term of the cost scaled by ``e^{x_k}`` (the weight
    ``w_k = w_k^0 e^{x_k / 2}``), minimised over ``x`` by
    Nelder-Mead from ``x = 0``. A vertex search: a worst case inside the box
    is checked afterwards with :func:`robustness_study` on a grid.

    Examples
    --------
    >>> from aircraft_ss import paper_model
    >>> from aircraft_ss.active.uncertainty import parameter_box
    >>> model = paper_model()
    >>> box = parameter_box(model, {"k_fs": (25e3, 40e3)})
    >>> d = robust_lqr(model, box, tune=("seat",), maxiter=3)
    >>> d.kind, d.stable
    ('lqr', True)
    """
    from .optimal import DEFAULT_WEIGHTS, legacy_weights, lqr_design

    weights, _ = legacy_weights("robust_lqr", weights, legacy)
    start = dict(DEFAULT_WEIGHTS if weights is None else weights)
    unknown = [k for k in tune if k not in start]
    if unknown or not tune:
        raise ValueError(f"tune: unknown weight(s) {unknown}; tune some of {', '.join(start)}")
    points, kind = _points(box, None, 0, 0)
    sub = ParameterBox(model, box.parameters)
    cls = roughness_class.strip().upper()

    def weights_at(x):
        w = dict(start)
        for k, xi in zip(tune, x):
            w[k] = start[k] * math.exp(float(np.clip(xi, -12, 12)) / 2)
        return w

    def objective(x):
        try:
            d = lqr_design(model, name=name, weights=weights_at(x))
        except (ValueError, np.linalg.LinAlgError):
            return 1e6
        (res,), _ = _study(sub, [d], points, kind, cls, speed, n_freq, None)
        mr, aw = res
        return 1e3 + float(mr.max()) if not np.all(mr < 0) else float(np.nanmax(aw))

    res = scipy.optimize.minimize(objective, np.zeros(len(tune)), method="Nelder-Mead",
                                  options={"maxiter": int(maxiter), "xatol": 1e-3, "fatol": 1e-5,
                                           "initial_simplex": np.vstack([np.zeros(len(tune)),
                                                                         np.eye(len(tune))])})
    return lqr_design(model, name=name, weights=weights_at(res.x))
