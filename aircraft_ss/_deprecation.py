"""Deprecation helpers: one warning for a renamed keyword, a renamed function or a moved name.

Every deprecated name of the package goes through this module, so that each
warning reads the same way ("``old`` is deprecated, use ``new``") and names
the replacement. Like python-control's ``config._process_legacy_keyword``
(keywords) and scikit-rf's ``skrf/io/__init__.py`` (a module ``__getattr__``
for moved names).
"""

from __future__ import annotations

import functools
import importlib
import warnings

__all__ = ["warn_deprecated", "legacy_keyword", "renamed", "lazy_module"]


def warn_deprecated(old: str, new: str, stacklevel: int = 3) -> None:
    """Issue one ``DeprecationWarning`` naming the old and the new name.

    Parameters
    ----------
    old, new : str
        The deprecated name and its replacement, as a user would type them.
    stacklevel : int, optional
        Passed to :func:`warnings.warn` (default 3: the caller's caller).

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     warn_deprecated("f(T=...)", "f(duration=...)")
    >>> str(w[0].message)
    'f(T=...) is deprecated, use f(duration=...)'
    """
    warnings.warn(f"{old} is deprecated, use {new}", DeprecationWarning, stacklevel=stacklevel)


def legacy_keyword(kwargs: dict, func: str, old: str, new: str, value=None):
    """Take a renamed keyword out of ``kwargs`` with a warning.

    Parameters
    ----------
    kwargs : dict
        The function's ``**kwargs``; ``old`` is removed from it.
    func : str
        The function's name, for the messages.
    old, new : str
        The old and the new keyword.
    value : object, optional
        The value given under ``new`` (``None`` if not given).

    Returns
    -------
    object
        The value to use: ``value``, or the one given under ``old``.

    Raises
    ------
    TypeError
        If both the old and the new keyword were given.

    Examples
    --------
    >>> import warnings
    >>> kw = {"T": 2.0}
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     legacy_keyword(kw, "free_vibration", "T", "duration")
    2.0
    """
    if old not in kwargs:
        return value
    given = kwargs.pop(old)
    if value is not None:
        raise TypeError(f"{func}: give {new} or its deprecated name {old}, not both")
    warn_deprecated(f"{func}({old}=...)", f"{func}({new}=...)", stacklevel=4)
    return given


def renamed(func, old: str, new: str):
    """A wrapper of ``func`` under its old name that warns once per call site.

    Parameters
    ----------
    func : callable
        The function under its new name.
    old, new : str
        Qualified old and new names, for the message.

    Returns
    -------
    callable

    Examples
    --------
    >>> import warnings
    >>> f = renamed(abs, "pkg.magnitude", "abs")
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     f(-2)
    2
    """
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        warn_deprecated(old, new)
        return func(*args, **kwargs)

    wrapper.__doc__ = f"Deprecated name of :func:`{new}`."
    return wrapper


def lazy_module(name: str, exports: dict[str, str], moved: dict[str, str] | None = None):
    """``__getattr__`` and ``__dir__`` for a package facade that imports on first use.

    Parameters
    ----------
    name : str
        The facade's ``__name__``.
    exports : dict
        Public name -> module it lives in (absolute, or relative to ``name``
        with a leading dot). A module's own name maps to ``""`` when the
        export is the submodule itself.
    moved : dict, optional
        Old name -> qualified new name (``"pkg.module.attr"``): still resolved,
        with one ``DeprecationWarning`` naming the new path.

    Returns
    -------
    (callable, callable)
        The module's ``__getattr__`` and ``__dir__``.

    Examples
    --------
    >>> ga, _ = lazy_module("aircraft_ss", {"paper_model": ".model.shipped"})
    >>> ga("paper_model").__name__
    'paper_model'
    """
    moved = dict(moved or {})

    def __getattr__(attr):
        import sys

        facade = sys.modules.get(name)
        if attr in exports:
            where = exports[attr]
            if where == "":
                value = importlib.import_module(f"{name}.{attr}")
            else:
                mod = importlib.import_module(where, name if where.startswith(".") else None)
                value = getattr(mod, attr)
        elif attr in moved:
            path, _, new_attr = moved[attr].rpartition(".")
            warn_deprecated(f"{name}.{attr}", moved[attr])
            value = getattr(importlib.import_module(path), new_attr)
            return value          # not cached: the warning stays visible at every new call site
        else:
            raise AttributeError(f"module {name!r} has no attribute {attr!r}")
        if facade is not None:
            setattr(facade, attr, value)   # later look-ups are plain attribute reads
        return value

    def __dir__():
        return sorted(set(exports) | {"__doc__", "__name__", "__all__"})

    return __getattr__, __dir__
