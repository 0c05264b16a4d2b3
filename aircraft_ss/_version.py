"""The package version, importable without importing any floor (for ``aircraft-ss --version``)."""

__version__ = "0.2.0"
