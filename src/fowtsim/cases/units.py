"""Quantities in case files: a bare number in the field's SI unit, or a string with a
unit ("1 h", "8 deg/s", "13.1 s"). A unit of the wrong kind is an error naming the key."""

from __future__ import annotations

import math
import re
from typing import Annotated, Any

from pydantic import BeforeValidator

# unit -> (dimension, factor to the field's internal unit)
_UNITS: dict[str, tuple[str, float]] = {
    "m": ("length", 1.0), "km": ("length", 1000.0), "cm": ("length", 0.01), "mm": ("length", 0.001),
    "s": ("time", 1.0), "min": ("time", 60.0), "h": ("time", 3600.0), "ms": ("time", 1e-3),
    "deg": ("angle", 1.0), "rad": ("angle", 180.0 / math.pi),
    "Hz": ("frequency", 1.0),
    "N": ("force", 1.0), "kN": ("force", 1e3), "MN": ("force", 1e6), "GN": ("force", 1e9),
    "N*m": ("moment", 1.0), "kN*m": ("moment", 1e3), "MN*m": ("moment", 1e6),
    "Nm": ("moment", 1.0), "kNm": ("moment", 1e3), "MNm": ("moment", 1e6),
    "m/s": ("speed", 1.0), "-": ("ratio", 1.0), "%": ("ratio", 0.01),
}
# unit spellings are matched without regard to case, except where that is ambiguous
# (m/M, s/S do not clash here; "mN" would be millinewton and is not accepted)
_LOWER = {u.lower(): u for u in _UNITS}
_EXPECTED = {
    "length": "m", "time": "s", "angle": "deg", "frequency": "Hz", "force": "N", "moment": "N m",
    "speed": "m/s", "ratio": "-",
}
_NUMBER_UNIT = re.compile(r"^\s*([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)\s*(.*?)\s*$")


def _converter(dimension: str):
    def convert(value: Any) -> Any:
        if isinstance(value, bool):
            raise ValueError(f"expected a number in {_EXPECTED[dimension]}, got {value!r}")
        if isinstance(value, (int, float)):
            return float(value)
        if isinstance(value, str):
            m = _NUMBER_UNIT.match(value)
            if not m:
                raise ValueError(f"expected a number with an optional unit, got {value!r}")
            number, written = float(m.group(1)), m.group(4).replace(" ", "*")
            if not written:
                return number
            unit = _LOWER.get(written.lower())
            if unit is None or _UNITS[unit][0] != dimension:
                kinds = [u for u, (d, _) in _UNITS.items() if d == dimension]
                raise ValueError(f"unit {m.group(4)!r} is not a {dimension} unit "
                                 f"(use {_EXPECTED[dimension]}, or one of {', '.join(kinds)})")
            return number * _UNITS[unit][1]
        return value

    return convert


Length = Annotated[float, BeforeValidator(_converter("length"))]
Time = Annotated[float, BeforeValidator(_converter("time"))]
Angle = Annotated[float, BeforeValidator(_converter("angle"))]
Force = Annotated[float, BeforeValidator(_converter("force"))]
Moment = Annotated[float, BeforeValidator(_converter("moment"))]
Speed = Annotated[float, BeforeValidator(_converter("speed"))]
