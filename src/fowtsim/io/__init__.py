"""Every file format in and out. Depends on :mod:`fowtsim.model` only."""

from fowtsim.io.errors import InputFileError

__all__ = ["InputFileError"]
