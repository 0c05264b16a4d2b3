"""Errors of the package, shared by every floor."""

from __future__ import annotations

__all__ = ['ModelError']


class ModelError(ValueError):
    """An invalid model description, or a model that cannot be built.

    The message names the offending entry (and the file, when there is one).
    """
