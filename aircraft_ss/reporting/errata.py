"""Errata of the reference paper, each shown by its effect on Table 2.

The shipped description (``data/paper.toml``) is assembled from the physical
links, so the typographical errors of the printed appendix matrices and of
Eq. (1) cannot enter it; two parameter values of Table 1 are corrected there.
This module rebuilds what the printed material would give, one erratum at a
time, so that every correction is shown by the frequencies it changes.
:func:`errata_markdown` writes ``docs/errata.md``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import scipy.linalg

from ..model.shipped import paper_model, paper_results

if TYPE_CHECKING:
    from ..model.core import Model

__all__ = ["Erratum", "ERRATA", "frequencies_without", "errata_table", "errata_markdown"]


@dataclass(frozen=True)
class Erratum:
    """One error of the printed paper and how to undo its correction.

    Attributes
    ----------
    key : str
        Short label (``"E1"`` ...).
    title : str
        One line.
    explanation : str
        What is printed, what belongs there, and why.
    printed_values : dict
        Parameters (path -> SI value) as printed, for a Table 1 erratum.
    printed_K : callable or None
        For a matrix or equation erratum: ``f(model, K) -> K`` with the
        printed entries put into ``K`` (SI).
    """

    key: str
    title: str
    explanation: str
    printed_values: dict
    printed_K: Callable[[Model, np.ndarray], np.ndarray] | None = None


def _sym(model: Model, symbol: str) -> float:
    return model.description.value(symbol)


def _dofs(model: Model, *roles: str) -> list[int]:
    """Indices of the paper model's DOFs by role: ``"nose"``, ``"left"``, ``"right"``
    (the gears' tyres), ``"bounce"``, ``"pitch"``, ``"roll"``, ``"seat"``, ``"head"``."""
    topo = model.topology
    names = {g.name: g.tyre for g in topo.gears}
    names.update({r: d for r, d in topo.fuselage.items() if d})
    names.update(seat=topo.occupant().seat, head=topo.occupant().head)
    return [model.index(names[r]) for r in roles]


def _appendix_nose_coupling(model: Model, K: np.ndarray) -> np.ndarray:
    K = K.copy()
    i, f = _dofs(model, "nose", "bounce")
    K[i, f] = K[f, i] = -_sym(model, "k_tn")
    return K


def _appendix_lateral_arms(model: Model, K: np.ndarray) -> np.ndarray:
    K = K.copy()
    v = {s: _sym(model, s) for s in ("k_ll", "k_lr", "l_t", "l_l", "l_r")}
    tl, f, th, ph = _dofs(model, "left", "bounce", "pitch", "roll")
    K[tl, ph] = K[ph, tl] = -v["k_ll"] * v["l_r"]
    K[f, ph] = K[ph, f] = v["k_ll"] * v["l_t"] - v["k_lr"] * v["l_r"]
    K[th, ph] = K[ph, th] = v["k_ll"] * v["l_t"] * v["l_t"] - v["k_lr"] * v["l_r"] * v["l_t"]
    K[ph, ph] = v["k_ll"] * v["l_t"] ** 2 + v["k_lr"] * v["l_r"] ** 2
    return K


def _equation_1(model: Model, K: np.ndarray) -> np.ndarray:
    """The pitch row of K as Eq. (1) prints it (not symmetric)."""
    K = K.copy()
    v = {s: _sym(model, s) for s in ("k_ln", "l_n", "k_fs", "l_p", "l_l")}
    th, f, tn, s = _dofs(model, "pitch", "bounce", "nose", "seat")
    # the nose-gear term k_ln l_n (-y_f + l_n theta + y_tn) is printed twice
    K[th, f] += -v["k_ln"] * v["l_n"]
    K[th, th] += v["k_ln"] * v["l_n"] ** 2
    K[th, tn] += v["k_ln"] * v["l_n"]
    # the seat term k_fs l_p (y_s - y_f + l_L theta) writes l_L for l_p
    K[th, th] += v["k_fs"] * v["l_p"] * (v["l_l"] - v["l_p"])
    return K


ERRATA: tuple[Erratum, ...] = (
    Erratum(
        "E1",
        "Appendix K11/C11: nose tyre coupled to the fuselage through the tyre stiffness",
        "Entries (y_tn, y_f) and (y_f, y_tn) of K11 print -k_tn (and of C11 -c_tn). The "
        "nose tyre reaches the fuselage only through the nose landing gear, so -k_ln "
        "(-c_ln) belongs there, as the main-gear entries (-k_ll, -k_lr) already have it.",
        {},
        _appendix_nose_coupling,
    ),
    Erratum(
        "E2",
        "Appendix K11/C11: lateral arm l_t written where l_l belongs",
        "The roll terms of the left main gear use its lateral arm l_l: K11 prints "
        "(y_f, phi) = k_ll l_t - k_lr l_r for k_ll l_l - k_lr l_r, (theta, phi) = "
        "k_ll l_t l_t - k_lr l_r l_t for k_ll l_l l_t - k_lr l_r l_t, (phi, phi) = "
        "k_ll l_t^2 + k_lr l_r^2 for k_ll l_l^2 + k_lr l_r^2, and (y_tl, phi) = -k_ll l_r "
        "for -k_ll l_l (harmless while l_l = l_r). The same in C11.",
        {},
        _appendix_lateral_arms,
    ),
    Erratum(
        "E3",
        "Eq. (1): nose-gear stiffness term repeated, seat arm written l_L",
        "Eq. (1), the pitch equation, contains k_ln l_n (-y_f + l_n theta + y_tn) twice "
        "and writes the seat terms as k_fs l_p (y_s - y_f + l_L theta) and "
        "c_fs l_p (...+ l_L theta'), where the seat sits at x = -l_p. Used as printed, "
        "the pitch row breaks the symmetry of K.",
        {},
        _equation_1,
    ),
    Erratum(
        "E4",
        "Table 1: k_pl and k_lu printed in N/mm; the cited pilot model has N/m",
        "Table 1 prints k_pl = 2x10^4 and k_lu = 1x10^4 N/mm. The four-DOF seated-human "
        "model it takes them from (reference [4] of the paper, a review of lumped "
        "seated-human models) has 2x10^4 and 1x10^4 N/m. At N/mm the lower torso is "
        "all but locked to the pelvis and the upper torso, and the four pilot "
        "frequencies of Table 2 are lost (column 'without E4').",
        {"links.pelvis_lower_torso.k": 2e7, "links.lower_upper_torso.k": 1e7},
    ),
    Erratum(
        "E5",
        "Table 1: landing-gear stiffnesses ten times too large",
        "Table 1 prints k_ln = 6.73x10^3 and k_ll = k_lr = 4.08x10^3 N/mm. Table 2 is "
        "reproduced only with 673 and 408 N/mm, i.e. a tenth of the printed values "
        "(6.73x10^5 and 4.08x10^5 N/m, the magnitudes given for this gear in the "
        "cited six-DOF active-gear study, reference [2] of the paper): at the printed "
        "values the four aircraft modes below 5 Hz are all too high (column 'without E5').",
        {"links.nose_gear.k": 6.73e6, "links.left_gear.k": 4.08e6,
         "links.right_gear.k": 4.08e6},
    ),
)


def _frequencies(model: Model, K: np.ndarray) -> np.ndarray:
    if np.allclose(K, K.T, rtol=0, atol=1e-9 * np.abs(K).max()):
        w2 = scipy.linalg.eigh(K, model.M, eigvals_only=True)
    else:
        w2 = np.sort(scipy.linalg.eigvals(K, model.M).real)
    with np.errstate(invalid="ignore"):
        return np.sqrt(np.where(w2 >= 0, w2, np.nan)) / (2 * np.pi)


def frequencies_without(*keys: str) -> np.ndarray:
    """Natural frequencies (Hz) of the paper model with some errata left uncorrected.

    Parameters
    ----------
    *keys : str
        Errata to leave as printed (``"E4"``, ``"E5"`` ...); none gives the
        shipped, corrected model.

    Returns
    -------
    ndarray
        The 11 frequencies (Hz), ascending.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(frequencies_without("E5")[:3], 2)
    array([1.41, 1.89, 2.64])
    """
    known = {e.key: e for e in ERRATA}
    for k in keys:
        if k not in known:
            raise ValueError(f"unknown erratum {k!r}; known: {', '.join(known)}")
    values = {}
    for k in keys:
        values.update(known[k].printed_values)
    model = paper_model(**values)
    K = model.K
    for k in keys:
        if known[k].printed_K is not None:
            K = known[k].printed_K(model, K)
    return _frequencies(model, K)


def _free_vibration_finding() -> str:
    from ..analysis.freevibration import free_vibration

    model = paper_model()
    r = free_vibration(model, duration=2.0)     # 1 mm at the nose tyre
    topo = model.topology
    amp = {role: float(np.abs(r.outputs[r.output_labels.index(dof)]).max())
           for role, dof in (("bounce", topo.fuselage["bounce"]), ("head", topo.occupant().head))}
    return "\n".join([
        "- Figs. 5-8: the paper states that after an initial nose-tyre displacement the",
        "  fuselage bounce amplitude is of order 1e-7 m and the nose tyre and head of order",
        f"  1e-3 m. Undamped, from 1 mm at the nose tyre, this model gives {amp['bounce']:.1e} m",
        f"  for the fuselage and {amp['head']:.1e} m for the head. The paper's orders of",
        "  magnitude are not reproduced by the model that reproduces its Table 2; the",
        "  amplitudes are linear in the initial displacement, as the paper says.",
    ])


def _cell(value: float) -> str:
    return "" if np.isnan(value) else f"{value:.3f}"


def errata_table() -> dict[str, np.ndarray]:
    """Frequency columns (Hz): Table 2, the corrected model, each erratum left in, all left in.

    Returns
    -------
    dict of str to ndarray
    """
    cols = {"Table 2": np.asarray(paper_results()["table2"]["frequencies_hz"], float),
            "corrected": frequencies_without()}
    for e in ERRATA:
        cols[f"without {e.key}"] = frequencies_without(e.key)
    cols["as printed"] = frequencies_without(*(e.key for e in ERRATA))
    return cols


def errata_markdown() -> str:
    """The text of ``docs/errata.md``, tables computed by the model.

    Returns
    -------
    str
        Markdown.
    """
    cols = errata_table()
    table2 = cols["Table 2"]
    corrected = cols["corrected"]
    lines = [
        "# Errata of the reference paper",
        "",
        "<!-- generated by `aircraft-ss errata --out docs/errata.md`; do not edit by hand -->",
        "",
        "The reference paper (doi:10.21595/vp.2020.21394) prints its model in three",
        "places: Table 1 (parameters), Eq. (1) (the pitch equation) and the appendix",
        "(sub-matrices of K and C). They disagree with each other and with Table 2.",
        "aircraft_ss never transcribes the printed matrices: it assembles M, C and K",
        "from the physical links of `aircraft_ss/data/paper.toml`, which makes them",
        "symmetric and consistent by construction, so E1-E3 cannot occur in it. E4 and",
        "E5 are parameter values, corrected in the description with a source note.",
        "",
        "Each column below leaves one erratum uncorrected (everything else corrected);",
        "the last column leaves all of them as printed. Frequencies in Hz.",
        "",
    ]
    for e in ERRATA:
        lines += [f"## {e.key}. {e.title}", "", e.explanation, ""]
    head = list(cols)
    lines += ["## Natural frequencies with and without each correction", "",
              "| mode | " + " | ".join(head) + " |",
              "|---:|" + "---:|" * len(head)]
    for j in range(len(table2)):
        lines.append(f"| {j + 1} | " + " | ".join(_cell(cols[h][j]) for h in head) + " |")
    diff = corrected - table2
    worst = int(np.argmax(np.abs(diff)))
    rounded = np.round(corrected, 2)
    off = [j for j in range(len(table2)) if abs(rounded[j] - table2[j]) > 0.005]
    truncated = np.floor(corrected * 100) / 100
    trunc_off = [j for j in range(len(table2)) if abs(truncated[j] - table2[j]) > 0.005]
    lines += [
        "",
        "## What remains",
        "",
        f"With every correction the 11 frequencies agree with Table 2 within "
        f"{abs(diff[worst]):.4f} Hz (largest at mode {worst + 1}); all are within 0.01 Hz.",
        "Rounded to the printed two decimals, "
        + (", ".join(f"mode {j + 1} gives {rounded[j]:.2f} against {table2[j]:.2f}" for j in off)
           if off else "every mode gives the printed digits")
        + (": one unit of the last digit. Truncation instead of rounding would fix "
           "these but break " + ", ".join(f"mode {j + 1} ({truncated[j]:.2f})" for j in trunc_off)
           + "; no single rounding rule gives all eleven printed digits, so the paper's "
           "unrounded inputs probably differed slightly from Table 1."
           if off else "."),
    ]
    if np.isnan(cols["as printed"]).any():
        lines += ["", "In the column 'as printed' a blank marks a negative eigenvalue: the "
                  "printed material, taken together, does not give a positive-definite K."]
    lines += [
        "",
        "## Other findings",
        "",
        _free_vibration_finding(),
        "",
        "- Fig. 9: its text (mode 1: main tyres in opposition, the rest still; modes 2",
        "  and 3: all nine masses in phase) describes the first three modes of the full",
        "  11-DOF model drawn on its nine vertical DOFs (mode 1 is the roll mode), not",
        "  the modes of the 9-DOF model with pitch and roll held at zero, whose first",
        "  mode is fuselage bounce. The reproduction report draws both.",
        "",
    ]
    return "\n".join(lines)
