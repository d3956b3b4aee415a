"""The single definition of the state layout and of every output channel.

Platform state y = (xi, xi_dot) (12,): xi = surge, sway, heave [m], roll, pitch, yaw [rad]
about the reference point on the centreline at the still-water level; xi_dot their rates.
The turbine's state appends the rotor speed Omega [rad/s] (13,). Output channels carry
OpenFAST's names and units; each names its column in the record array a time loop fills
(SI units) and the scale from SI to the channel's unit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fowtsim.model.platform import DOF_NAMES

N_DOF = 6
POSITION = slice(0, 6)
VELOCITY = slice(6, 12)
N_STATE = 12           # the platform alone
OMEGA = 12             # rotor speed in the turbine's state
N_TURBINE_STATE = 13   # platform and rotor


# why a compiled time loop stopped early (its returned status; 0: it did not)
LOOP_STATUS = {1: "non-finite or runaway platform state", 2: "a mooring line failed to converge",
               3: "rotor speed out of range (stalled or run away) or non-finite rotor loads",
               4: "the controller failed",
               5: "the controller commanded a non-finite blade pitch or generator torque"}


@dataclass(frozen=True)
class Channel:
    name: str       # as OpenFAST writes it where it has one
    units: str
    long_name: str
    index: int      # column in the record array
    scale: float = 1.0  # from the SI record to ``units``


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
WAVE_CHANNEL = Channel("Wave1Elev", "m", "wave elevation at the platform reference point", 0)


def fairlead_channels(n_lines: int) -> tuple[Channel, ...]:
    """``FairTen1..n`` [kN] from a tension record (n_steps + 1, n_lines) [N]."""
    return tuple(Channel(f"FairTen{i + 1}", "kN", f"fairlead tension, line {i + 1}", i, 1e-3) for i in range(n_lines))

# columns of the rotor record (both turbine loops fill the same layout)
(C_OMEGA, C_PITCH, C_TORQUE, C_POWER, C_THRUST, C_AERO_TORQUE, C_HH, C_RA, C_WIND_OP, C_XDOT,
 C_REL, C_TAU1, C_HUB_FY, C_HUB_FZ, C_HUB_MY, C_HUB_MZ, C_AZIMUTH, C_ROOT_MXC1) = range(18)
# C_ROOT_MXC1 .. + 5: aerodynamic root moments in-plane, out-of-plane of blades 1, 2, 3
N_ROTOR_RECORD = C_ROOT_MXC1 + 6
# the aerodynamic hub loads (shaft frame, about the apex) in the rotor record
HUB_COLUMNS = (C_THRUST, C_HUB_FY, C_HUB_FZ, C_AERO_TORQUE, C_HUB_MY, C_HUB_MZ)
ROTOR_CHANNELS = (
    Channel("RotSpeed", "rpm", "rotor speed", C_OMEGA, 30.0 / np.pi),
    Channel("BldPitch1", "deg", "blade pitch", C_PITCH, _DEG),
    Channel("GenTq", "kN m", "generator torque", C_TORQUE, 1e-3),
    Channel("GenPwr", "kW", "generator power", C_POWER, 1e-3),
    Channel("RtFldFxh", "kN", "aerodynamic rotor thrust, along the shaft (AeroDyn's RtFldFxh)", C_THRUST, 1e-3),
    Channel("RtFldMxh", "kN m", "aerodynamic rotor torque (AeroDyn's RtFldMxh)", C_AERO_TORQUE, 1e-3),
    Channel("Wind1VelX", "m/s", "hub-height wind (HHwind)", C_HH),
    Channel("RAwind", "m/s", "rotor-disk-averaged wind (Eq. 33)", C_RA),
    Channel("WindOp", "m/s", "operating-point wind of the paper's controller (NaN for other controllers)",
            C_WIND_OP),
)
FLOATING_ROTOR_CHANNELS = ROTOR_CHANNELS + (
    Channel("HubTVxi", "m/s", "hub fore-aft velocity (Eq. 23)", C_XDOT),
    Channel("RelWindX", "m/s", "relative wind at the hub, HHwind minus hub fore-aft velocity", C_REL),
)
# recorded only when the rotor's inflow is dynamic
DYNAMIC_INFLOW_CHANNELS = (
    Channel("DBEMTau1", "s", "dynamic inflow time constant tau1 (AeroDyn's DBEMTau1)", C_TAU1),
)


def rotor_channels(channels: tuple[Channel, ...], dynamic_inflow: bool) -> tuple[Channel, ...]:
    """``channels`` and, for a rotor with dynamic inflow, its channels."""
    return channels + DYNAMIC_INFLOW_CHANNELS if dynamic_inflow else channels


ROTOR_LOAD_CHANNELS = tuple(
    Channel(name, "kN" if k < 3 else "kN m", "rotor load on the platform reference point, inertial axes", k, 1e-3)
    for k, name in enumerate(("RotFxi", "RotFyi", "RotFzi", "RotMxi", "RotMyi", "RotMzi")))


# structural loads of the rigid tower, nacelle and rotor (fowtsim.structure.loads), as
# ElastoDyn names them; computed after a run from the records, not recorded columns
_LOAD_NAMES = {"F": ("kN", 1e-3, "shear force" ), "M": ("kN m", 1e-3, "moment")}
STRUCTURAL_CHANNELS = tuple(
    Channel(f"{prefix}{kind}{axis}{suffix}", _LOAD_NAMES[kind][0], f"{where} {_LOAD_NAMES[kind][2]} about/along "
            f"{axis}{suffix} (rigid structure)", -1, _LOAD_NAMES[kind][1])
    for prefix, suffix, where in (("TwrBs", "t", "tower-base"), ("YawBr", "p", "yaw-bearing"))
    for kind in "FM" for axis in "xyz") + (
    Channel("LSShftFxa", "kN", "low-speed shaft thrust: aerodynamic, weight and inertia of the rotor", -1, 1e-3),
    Channel("RotThrust", "kN", "low-speed shaft thrust (ElastoDyn's RotThrust = LSShftFxa)", -1, 1e-3),
    Channel("NcIMUTAxs", "m/s^2", "nacelle accelerometer acceleration along the shaft", -1),
) + tuple(Channel(f"Root{axis}c{b}", "kN m", f"blade {b} root {kind} moment, coned frame (rigid blade)", -1, 1e-3)
          for b in (1, 2, 3) for axis, kind in (("Mx", "in-plane"), ("My", "out-of-plane"))) + (
    Channel("RootMyb1", "kN m", "blade 1 root flapwise moment, pitched frame (rigid blade)", -1, 1e-3),)
PLATFORM_ACCELERATION_CHANNELS = (
    Channel("PtfmTAxt", "m/s^2", "platform surge acceleration, platform axes", 0),
    Channel("PtfmTAyt", "m/s^2", "platform sway acceleration, platform axes", 1),
    Channel("PtfmTAzt", "m/s^2", "platform heave acceleration, platform axes", 2),
    Channel("PtfmRAxt", "deg/s^2", "platform roll acceleration", 3, _DEG),
    Channel("PtfmRAyt", "deg/s^2", "platform pitch acceleration", 4, _DEG),
    Channel("PtfmRAzt", "deg/s^2", "platform yaw acceleration", 5, _DEG),
)


def channel_variables(channels, record: np.ndarray, n_rows: int | None = None, prefix: str = "") -> dict:
    """Dataset variables (time series with units and long names) of ``channels`` from the
    columns of ``record`` (its first ``n_rows`` rows)."""
    rows = slice(None) if n_rows is None else slice(0, n_rows)
    return {c.name: (("time",), record[rows, c.index] * c.scale, {"units": c.units, "long_name": prefix + c.long_name})
            for c in channels}
