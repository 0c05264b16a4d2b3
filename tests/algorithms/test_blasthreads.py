"""blas_threads: the BLAS thread count limited inside the block and restored after it."""

import numpy as np
import pytest

from aircraft_ss.algorithms import blasthreads


def _counts():
    return [getter() for _, _, getter in blasthreads._libraries() if getter is not None]


def test_limited_inside_and_restored_after():
    before = _counts()
    with blasthreads.blas_threads(1) as limited:
        inside = _counts()
        x = np.ones((300, 44)) @ np.eye(44)       # BLAS still works, one thread
    assert _counts() == before
    assert limited <= len(blasthreads._libraries())
    assert all(c == 1 for c in inside)
    assert float(x.sum()) == 300 * 44


def test_when_busy_limits_only_a_busy_machine(monkeypatch):
    monkeypatch.setattr(blasthreads, "machine_busy", lambda: False)
    with blasthreads.blas_threads(1, when_busy=True) as limited:
        assert limited == 0
    monkeypatch.setattr(blasthreads, "machine_busy", lambda: True)
    with blasthreads.blas_threads(1, when_busy=True):
        assert all(c == 1 for c in _counts())


def test_restored_when_the_block_raises():
    before = _counts()
    with pytest.raises(RuntimeError), blasthreads.blas_threads(1):
        raise RuntimeError("inside")
    assert _counts() == before


def test_bad_thread_count():
    with pytest.raises(ValueError, match="positive number of threads"):
        with blasthreads.blas_threads(0):
            pass
