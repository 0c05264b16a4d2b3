"""Each erratum matters: undoing its correction breaks Table 2; docs/errata.md is current."""

from pathlib import Path

import numpy as np
import pytest

from aircraft_ss.reporting.errata import ERRATA, errata_markdown, errata_table, frequencies_without


def test_corrected_model_reproduces_table2(table2):
    np.testing.assert_allclose(frequencies_without(), table2, atol=0.01)


@pytest.mark.parametrize("key", [e.key for e in ERRATA])
def test_each_erratum_breaks_table2(key, table2):
    f = frequencies_without(key)
    assert np.nanmax(np.abs(f - table2)) > 0.02


def test_printed_values_are_table1(model):
    # the printed values really are Table 1's: 6.73e3 and 4.08e3 N/mm, 2e4 and 1e4 N/mm
    e = {x.key: x for x in ERRATA}
    assert e["E5"].printed_values["links.nose_gear.k"] == pytest.approx(10 * model.description.value("k_ln"))
    assert e["E4"].printed_values["links.pelvis_lower_torso.k"] == pytest.approx(
        1000 * model.description.value("k_pl"))


def test_matrix_errata_break_symmetry_or_values(model):
    e = {x.key: x for x in ERRATA}
    K1 = e["E1"].printed_K(model, model.K)
    assert K1[0, 3] == -model.description.value("k_tn") and K1[0, 3] != model.K[0, 3]
    K3 = e["E3"].printed_K(model, model.K)
    assert not np.allclose(K3, K3.T)   # Eq. (1) as printed is not symmetric


def test_unknown_erratum():
    with pytest.raises(ValueError, match="unknown erratum 'E9'"):
        frequencies_without("E9")


def test_table_columns():
    cols = errata_table()
    assert list(cols)[:2] == ["Table 2", "corrected"]
    assert "as printed" in cols and all(len(v) == 11 for v in cols.values())


def test_docs_errata_is_generated_and_current():
    path = Path(__file__).resolve().parents[2] / "docs" / "errata.md"
    assert path.read_text(encoding="utf-8") == errata_markdown(), (
        "docs/errata.md is stale: run `aircraft-ss errata --out docs/errata.md --force`")
