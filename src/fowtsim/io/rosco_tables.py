"""Reader for the rotor performance text file ROSCO's toolbox writes (``Cp_Ct_Cq.*.txt``)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fowtsim.io.errors import InputFileError, require_file


@dataclass(frozen=True)
class RotorPerformanceTable:
    """Cp, Ct, Cq on a (TSR x pitch) grid, as ROSCO stores them."""

    pitch_deg: np.ndarray
    tsr: np.ndarray
    cp: np.ndarray
    ct: np.ndarray
    cq: np.ndarray


def read_rotor_performance(path: str | Path) -> RotorPerformanceTable:
    """Read a ROSCO ``Cp_Ct_Cq`` file (pitch vector, TSR vector, then three matrices)."""
    p = require_file(path, "rotor performance table")
    lines = p.read_text().splitlines()

    def line_after(tag: str) -> int:
        for i, line in enumerate(lines):
            if tag in line:
                return i
        raise InputFileError(p, f"section '{tag}' not found")

    try:
        pitch = np.array(lines[line_after("Pitch angle vector") + 1].split(), float)
        tsr = np.array(lines[line_after("TSR vector") + 1].split(), float)
        tables = []
        for tag in ("Power coefficient", "Thrust coefficient", "Torque coefficient"):
            start = line_after(tag) + 2
            rows = [lines[start + k].split() for k in range(tsr.size)]
            tables.append(np.array(rows, float))
    except (ValueError, IndexError) as exc:
        raise InputFileError(p, f"malformed table ({exc})") from None
    for t in tables:
        if t.shape != (tsr.size, pitch.size):
            raise InputFileError(p, f"table shape {t.shape} differs from TSR x pitch "
                                 f"{(tsr.size, pitch.size)}")
    return RotorPerformanceTable(pitch, tsr, *tables)
