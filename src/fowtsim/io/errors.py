"""The error raised for unreadable or inconsistent input files."""

from __future__ import annotations

from pathlib import Path

from fowtsim.errors import InputError


class InputFileError(InputError):
    """An input file is missing, truncated or holds a value that cannot be used.

    The message always names the file and, where there is one, the key.
    """

    def __init__(self, path: str | Path | None, message: str, key: str | None = None):
        where = f"{path}" if path is not None else "input"
        if key is not None:
            where += f": {key}"
        super().__init__(f"{where}: {message}")
        self.path = None if path is None else Path(path)
        self.key = key


def require_file(path: str | Path, what: str) -> Path:
    """Return ``path`` as a Path, or raise InputFileError naming ``what`` if it is absent."""
    p = Path(path)
    if p.is_dir():
        raise InputFileError(p, f"is a folder, not a {what}")
    if not p.is_file():
        raise InputFileError(p, f"{what} not found")
    return p
