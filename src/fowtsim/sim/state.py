"""The single definition of the platform state layout and its output channels.

y = (xi, xi_dot): xi = surge, sway, heave [m], roll, pitch, yaw [rad] about the
reference point on the centreline at the still-water level; xi_dot their rates.
Output channels use OpenFAST names and units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fowtsim.model.platform import DOF_NAMES

N_DOF = 6
POSITION = slice(0, 6)
VELOCITY = slice(6, 12)
N_STATE = 12


@dataclass(frozen=True)
class Channel:
    name: str
    units: str
    long_name: str
    index: int
    scale: float = 1.0


_DEG = float(np.rad2deg(1.0))
PLATFORM_CHANNELS = (
    Channel("PtfmSurge", "m", "platform surge", 0),
    Channel("PtfmSway", "m", "platform sway", 1),
    Channel("PtfmHeave", "m", "platform heave", 2),
    Channel("PtfmRoll", "deg", "platform roll", 3, _DEG),
    Channel("PtfmPitch", "deg", "platform pitch", 4, _DEG),
    Channel("PtfmYaw", "deg", "platform yaw", 5, _DEG),
    Channel("PtfmTVxi", "m/s", "platform surge velocity", 6),
    Channel("PtfmTVyi", "m/s", "platform sway velocity", 7),
    Channel("PtfmTVzi", "m/s", "platform heave velocity", 8),
    Channel("PtfmRVxi", "deg/s", "platform roll rate", 9, _DEG),
    Channel("PtfmRVyi", "deg/s", "platform pitch rate", 10, _DEG),
    Channel("PtfmRVzi", "deg/s", "platform yaw rate", 11, _DEG),
)
DOF_CHANNEL = dict(zip(DOF_NAMES, (c.name for c in PLATFORM_CHANNELS[:6])))
