"""One BLAS thread for the many small products of the step-by-step integrators.

The waveform and ETDRK4 methods multiply stacks of small matrices (a window
of 2000 steps by the 44 states of a plant) hundreds of times per run. An
OpenBLAS build threads such a product over every core; on a machine whose
cores are busy the threads then wait for each other, and a run measured at
1 s on a quiet machine took 4 s at a load average of 3 per core (1.2 s with
one thread). :func:`blas_threads` runs a block of code with fewer BLAS
threads and restores the count on exit. OpenBLAS holds the count for the
whole process (in the pthreads builds numpy and scipy ship), so BLAS calls
made by other threads meanwhile are limited too. Without an OpenBLAS that
can be found it does nothing. ``when_busy=True`` limits the threads only
while the load average is at least one per core (:func:`machine_busy`): for
wide products, which threads do speed up on idle cores.
"""

from __future__ import annotations

import contextlib
import ctypes
import glob
import os
import sys

from .._checks import flag

__all__ = ["blas_threads", "machine_busy"]

_LIBS = None   # the OpenBLAS libraries found, found once on first use


def _library_paths() -> list[str]:
    """Paths of the OpenBLAS shared libraries the process has loaded (or numpy and scipy ship)."""
    paths = []
    try:
        with open("/proc/self/maps") as f:        # Linux: what is loaded
            for line in f:
                part = line.split()[-1]
                if "openblas" in os.path.basename(part).lower() and part not in paths:
                    paths.append(part)
    except OSError:
        pass
    for name in ("numpy", "scipy"):              # wheels elsewhere: the libraries they bundle
        module = sys.modules.get(name)
        if module is None or not getattr(module, "__file__", None):
            continue
        root = os.path.dirname(os.path.dirname(module.__file__))
        for pattern in (f"{name}.libs/*openblas*", f"{name}/.dylibs/*openblas*"):
            for path in glob.glob(os.path.join(root, pattern)):
                if path not in paths:
                    paths.append(path)
    return paths


def _symbol(lib, names):
    for name in names:
        func = getattr(lib, name, None)
        if func is not None:
            return func
    return None


def _libraries():
    """``(set_local, set_global, get_global)`` of each OpenBLAS found (entries may be None)."""
    global _LIBS
    if _LIBS is None:
        found = []
        for path in _library_paths():
            try:
                lib = ctypes.CDLL(path)
            except OSError:
                continue
            local = _symbol(lib, ("openblas_set_num_threads_local",))
            setter = _symbol(lib, ("openblas_set_num_threads", "scipy_openblas_set_num_threads64_",
                                   "scipy_openblas_set_num_threads", "openblas_set_num_threads64_"))
            getter = _symbol(lib, ("openblas_get_num_threads", "scipy_openblas_get_num_threads64_",
                                   "scipy_openblas_get_num_threads", "openblas_get_num_threads64_"))
            for func in (local, setter, getter):
                if func is not None:
                    func.restype = ctypes.c_int
            if local is not None or (setter is not None and getter is not None):
                found.append((local, setter, getter))
        _LIBS = found
    return _LIBS


def machine_busy() -> bool:
    """Whether the 1-minute load average is at least the number of cores.

    Returns
    -------
    bool
        True when every core already has a runnable process (BLAS threads
        would then wait for each other); False where the load average is
        not available.

    Examples
    --------
    >>> isinstance(machine_busy(), bool)
    True
    """
    try:
        return os.getloadavg()[0] >= (os.cpu_count() or 1)
    except (OSError, AttributeError):
        return False


@contextlib.contextmanager
def blas_threads(n: int = 1, *, when_busy: bool = False):
    """Run the block with at most ``n`` OpenBLAS threads, then restore the count.

    Parameters
    ----------
    n : int, optional
        Threads (-) for the BLAS calls made inside the block; default 1.
    when_busy : bool, optional
        Limit them only while :func:`machine_busy` (wide products, which
        threads speed up on idle cores); default False: always.

    Yields
    ------
    int
        How many BLAS libraries were limited (0: none found, nothing done).

    Examples
    --------
    >>> import numpy as np
    >>> with blas_threads(1):
    ...     x = np.ones((2000, 44)) @ np.eye(44)
    >>> float(x.sum())
    88000.0
    """
    when_busy = flag("when_busy", when_busy)
    n = int(n)
    if n < 1:
        raise ValueError(f"n must be a positive number of threads, got {n!r}")
    restore = []
    for local, setter, getter in ([] if when_busy and not machine_busy() else _libraries()):
        if local is not None:
            old = local(n)
            restore.append((local, old))
        else:
            old = getter()
            if old > n:
                setter(n)
                restore.append((setter, old))
    try:
        yield len(restore)
    finally:
        for func, old in reversed(restore):
            if old >= 1:
                func(old)
