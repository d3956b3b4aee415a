"""Small tabular outputs (CSV) and atomic file writing."""

from __future__ import annotations

import csv
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator, Mapping, Sequence


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_UMASK = _current_umask()


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; move it onto ``path`` only on success.

    An interrupted or failed write leaves any earlier ``path`` untouched. The file gets
    the mode an ordinary new file would (0666 less the umask), not the temporary file's
    private 0600, so results can be shared as any other file.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        os.chmod(tmp_path, 0o666 & ~_UMASK)
        os.replace(tmp_path, target)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_csv(columns: Mapping[str, Sequence], path: str | Path, float_format: str = "{:.6g}") -> Path:
    """Write equal-length columns to a CSV file atomically; returns the path."""
    names = list(columns)
    n = {len(columns[k]) for k in names}
    if len(n) > 1:
        raise ValueError(f"columns differ in length: {sorted(n)}")
    rows = zip(*(columns[k] for k in names))
    with atomic_path(path) as tmp:
        with open(tmp, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(names)
            for row in rows:
                w.writerow([float_format.format(x) if isinstance(x, float) else x for x in row])
    return Path(path)
