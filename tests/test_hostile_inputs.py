"""The hostile-input run (benchmarks/hostile_inputs.py): every case a clear error or the right answer.

Each case is one call with a hostile input against the layers of the package (model files,
beams, occupants, gears, tracks, the nonlinear gear, ground control, robust designs, reduction,
interconnections, pole maps, roughness, the command line); the harness classifies its outcome,
with a per-case timeout and a fresh working directory that must stay empty. A case that gives a
silent answer, a misleading error, a hang or a stray file fails here, with its message.
"""

from pathlib import Path

import pytest
from _package import benchmark_script

HARNESS = benchmark_script("hostile_inputs.py", "hostile_inputs")


def test_the_harness_covers_every_layer_with_a_few_hundred_inputs():
    layers = {c.layer for c in HARNESS.CASES}
    assert layers >= {"model files", "beams", "occupants", "gears", "tracks", "nonlinear gear", "ground control",
                      "robust designs", "reduction", "interconnections", "pole maps", "roughness", "cli"}
    assert len(HARNESS.CASES) >= 300


def test_the_classifier_tells_good_from_bad():
    Case = HARNESS.Case

    def raises(message):
        def call():
            raise ValueError(message)
        return call

    assert HARNESS.classify(Case("t", "named", raises("dt must be > 0"), ("dt",)))[0] == "clear error"
    assert HARNESS.classify(Case("t", "unnamed", raises("cannot convert float NaN"), ("dt",)))[0] == "misleading"
    assert HARNESS.classify(Case("t", "silent", lambda: 1.0, ("dt",)))[0] == "silent"
    assert HARNESS.classify(Case("t", "wrong", lambda: 1.0, (), lambda r: r == 2.0))[0] == "silent"
    assert HARNESS.classify(Case("t", "right", lambda: 2.0, (), lambda r: r == 2.0))[0] == "right answer"
    assert HARNESS.classify(Case("t", "refused", raises("no"), (), lambda r: True))[0] == "misleading"

    def forever():
        while True:
            pass

    assert HARNESS.classify(Case("t", "hang", forever, ("x",)), timeout=0.2)[0] == "hang"
    assert HARNESS.classify(Case("t", "stray", lambda: Path("stray.txt").write_text("x"), (), lambda r: True))[0] \
        == "written outside"


@pytest.mark.parametrize("case", HARNESS.CASES, ids=lambda c: f"{c.layer}: {c.label}"[:90])
def test_a_hostile_input_gets_a_clear_error_or_the_right_answer(case):
    outcome, detail = HARNESS.classify(case)
    assert outcome in HARNESS.GOOD, f"{outcome}: {detail}"
