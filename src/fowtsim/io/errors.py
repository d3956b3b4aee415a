"""The error raised for unreadable or inconsistent input files."""

from __future__ import annotations

import errno
import shutil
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


class NoSpaceError(InputFileError):
    """The disk that holds an output file is full (or the user's quota is used up): a
    sweep stops on it instead of running cases whose results it cannot keep."""


_NO_SPACE = {errno.ENOSPC, errno.EDQUOT}
_MB = 1024.0**2


def write_error(path: str | Path, exc: BaseException, needed_bytes: float = 0.0) -> InputFileError:
    """The named error of a failed write of ``path``: a full disk says so (with the free
    space), a refused permission says so, others keep their own words. netCDF reports a
    full disk only as "HDF error", so a RuntimeError is a full disk when the free space
    left is below what the file needs."""
    target = Path(path)
    if isinstance(exc, OSError) and exc.errno in _NO_SPACE:
        return NoSpaceError(target, f"cannot write: no space left on the device ({_free_mb(target)} MB free)")
    if isinstance(exc, OSError):
        return InputFileError(target, f"cannot write: {exc.strerror or exc}")
    free = _free_bytes(target)
    if free is not None and free < needed_bytes:
        return NoSpaceError(target, f"cannot write: no space left on the device ({free / _MB:.1f} MB free, "
                                    f"about {needed_bytes / _MB:.1f} MB needed; netCDF: {exc})")
    return InputFileError(target, f"cannot write (netCDF: {exc})")


def _free_bytes(path: Path) -> float | None:
    for folder in (path.parent, *path.parent.parents):
        try:
            return float(shutil.disk_usage(folder).free)
        except OSError:
            continue
    return None


def _free_mb(path: Path) -> str:
    free = _free_bytes(path)
    return "?" if free is None else f"{free / _MB:.1f}"


def require_file(path: str | Path, what: str) -> Path:
    """Return ``path`` as a Path, or raise InputFileError naming ``what`` if it is absent."""
    p = Path(path)
    if p.is_dir():
        raise InputFileError(p, f"is a folder, not a {what}")
    if not p.is_file():
        raise InputFileError(p, f"{what} not found")
    return p
