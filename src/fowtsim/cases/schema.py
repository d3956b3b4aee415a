"""The case file schema (YAML), validated strictly: unknown keys are rejected, every
quantity has a unit (SI by default, or written with the value: "1 h", "8.5 m"), and
impossible values name the key.

A platform case::

    name: jonswap-8.5m
    platform: VolturnUS-S          # or an OpenFAST .fst
    mass: deck                     # or paper-table1 (Table 1 of the paper)
    duration: 1 h
    dt: auto                       # wave period / 200 (the paper's choice)
    waves: {kind: jonswap, hs: 8.5, tp: 13.1, gamma: 2.75, seed: 1}
    hydro: {drag: members}         # members | quadratic (HydroDyn AddBQuad) | none
    mooring: {model: quasi-static} # quasi-static | moordyn | none

A floating turbine adds ``kind: floating-turbine``, the turbine, its rotor discretisation,
the wind, the controller and a thrust ramp; a bottom-fixed one (``kind: fixed-turbine``)
has no platform or waves.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from fowtsim.cases.units import Angle, Force, Length, Moment, Speed, Time
from fowtsim.io.errors import InputFileError, require_file
from fowtsim.model.choices import (BLADE_GEOMETRIES, CONTROL_STRATEGIES, DOF_NAMES, DRAG_MODELS, HYDRO_DATABASES,
                                   INFLOW_MODELS, MASS_PRESETS, MAX_MEAN_WIND_SPEED, MOORING_MODELS, TURBULENCE_CLASSES,
                                   TURBULENCE_PERIODS, UNSTEADY_AERO_MODELS, WAVE_KINDS, WIND_KINDS, WIND_SIGNALS)


# the coarsest step of a case with waves: 20 per wave period (regular) or peak period
# (JONSWAP); ABM4 and the wave kinematics sampled at the step lose the loads' amplitude and
# phase below that (the paper uses 200)
MIN_STEPS_PER_WAVE_PERIOD = 20


class _Strict(BaseModel):
    # a non-finite number (.inf, .nan) is never a meaningful setting: refused where read
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class Waves(_Strict):
    """Still water, a regular Airy wave (height, period) or a JONSWAP sea (hs, tp)."""

    kind: Literal[WAVE_KINDS] = Field("still", description="sea state")
    height: Length | None = Field(None, description="regular wave height, crest to trough [m]")
    period: Time | None = Field(None, description="regular wave period [s]")
    hs: Length | None = Field(None, description="significant wave height [m]")
    tp: Time | None = Field(None, description="spectral peak period [s]")
    gamma: float = Field(2.75, ge=1.0, le=10.0, description="JONSWAP peakedness [-]")
    heading: Angle = Field(0.0, description="direction the waves travel to [deg], 0 = +x")
    seed: int = Field(1, ge=0, description="random seed of the phases (numpy takes 0 and up)")
    phase: Angle = Field(0.0, description="regular wave phase at the origin [deg]")
    ramp: Time = Field(0.0, ge=0.0, description="time over which the waves are ramped in [s]")

    @model_validator(mode="after")
    def _complete(self) -> Waves:
        need = {"regular": ("height", "period"), "jonswap": ("hs", "tp"), "still": ()}[self.kind]
        for key in need:
            if getattr(self, key) is None:
                raise ValueError(f"waves.{key} is required for waves.kind = {self.kind}")
        for key in ("height", "hs"):
            v = getattr(self, key)
            if v is not None and v < 0:
                raise ValueError(f"waves.{key} must be >= 0 m, got {v}")
        for key in ("period", "tp"):
            v = getattr(self, key)
            if v is not None and v <= 0:
                raise ValueError(f"waves.{key} must be > 0 s, got {v}")
        other = {"regular": ("hs", "tp"), "jonswap": ("height", "period"),
                 "still": ("height", "period", "hs", "tp")}[self.kind]
        for key in other:
            if getattr(self, key) is not None:
                raise ValueError(f"waves.{key} does not apply to waves.kind = {self.kind}")
        return self

    @property
    def period_for_step(self) -> float | None:
        return self.period if self.kind == "regular" else self.tp if self.kind == "jonswap" else None


class Hydro(_Strict):
    drag: Literal[DRAG_MODELS] = Field(
        "members", description="Morison drag on the members (paper), HydroDyn's AddBQuad, or none")
    database: Literal[HYDRO_DATABASES] = Field(
        "wamit", description="WAMIT files of the deck, or Capytaine on a mesh of the members (cached)")
    panel_size: Length = Field(2.5, gt=0, description="Capytaine panel size [m]")
    omega_step: float = Field(0.1, gt=0, description="Capytaine frequency step [rad/s]")
    omega_max: float = Field(2.5, gt=0, description="highest Capytaine frequency [rad/s]")
    radiation_memory: Time = Field(60.0, gt=0, description="length of the retardation kernel [s]")
    strip_length: Length = Field(2.0, gt=0, description="Morison strip length [m]")


class Mooring(_Strict):
    model: Literal[MOORING_MODELS] = Field(
        "quasi-static", description="catenaries, MoorDyn's lumped-mass lines, or no mooring")
    moordyn_dt: Time = Field(0.001, gt=0, description="MoorDyn internal step [s]")


class Initial(_Strict):
    """Offsets from the static equilibrium at t = 0 (m and deg)."""

    surge: Length = Field(0.0, description="offset from the static equilibrium [m]")
    sway: Length = Field(0.0, description="offset from the static equilibrium [m]")
    heave: Length = Field(0.0, description="offset from the static equilibrium [m]")
    roll: Angle = Field(0.0, description="offset from the static equilibrium [deg]")
    pitch: Angle = Field(0.0, description="offset from the static equilibrium [deg]")
    yaw: Angle = Field(0.0, description="offset from the static equilibrium [deg]")


class ExternalLoad(_Strict):
    """A constant load on the platform reference point, ramped in over ``ramp``."""

    fx: Force = Field(0.0, description="force on the reference point [N]")
    fy: Force = Field(0.0, description="force on the reference point [N]")
    fz: Force = Field(0.0, description="force on the reference point [N]")
    mx: Moment = Field(0.0, description="moment about the reference point [N m]")
    my: Moment = Field(0.0, description="moment about the reference point [N m]")
    mz: Moment = Field(0.0, description="moment about the reference point [N m]")
    ramp: Time = Field(0.0, ge=0.0, description="time over which the load is ramped in [s]")


class Output(_Strict):
    plots: bool = Field(True, description="write the figures")
    statistics_after: Time = Field(0.0, ge=0.0, description="start of the statistics window [s]")


class PlatformCase(_Strict):
    kind: Literal["platform"] = Field("platform", description="case kind")
    name: str = Field("case", description="case name, used for the output file names")
    platform: str = Field("VolturnUS-S", description="built-in platform or an OpenFAST .fst")
    members_from: str | None = Field(None, description="windIO file with the Morison members (for a .fst)")
    mass: Literal[MASS_PRESETS] = Field(
        "deck", description="system mass: the deck's ElastoDyn, or the paper's Table 1")
    water_depth: Length | None = Field(None, description="overrides the platform's water depth [m]")
    duration: Time = Field(600.0, gt=0, description="simulated time [s]")
    dt: Time | Literal["auto"] = Field("auto", description="time step [s]; auto = wave period / 200")
    waves: Waves = Waves()
    hydro: Hydro = Hydro()
    mooring: Mooring = Mooring()
    initial: Initial = Initial()
    external_load: ExternalLoad = ExternalLoad()
    output: Output = Output()
    dofs: list[Literal[DOF_NAMES]] = Field(
        list(DOF_NAMES), description="the platform DOFs that move (ElastoDyn's PtfmSgDOF .. PtfmYDOF); the others "
                                     "are held at their initial offset from the equilibrium of the free ones")

    @model_validator(mode="after")
    def _check(self) -> PlatformCase:
        if len(set(self.dofs)) != len(self.dofs):
            raise ValueError(f"dofs must be distinct, got {self.dofs}")
        if self.dt != "auto" and not self.dt > 0:
            raise ValueError(f"dt must be > 0 s, got {self.dt}")
        if self.water_depth is not None and not self.water_depth > 0:
            raise ValueError(f"water_depth must be > 0 m, got {self.water_depth}")
        if self.dt != "auto" and self.dt > self.duration:
            raise ValueError("dt is longer than the duration")
        period = self.waves.period_for_step
        if self.dt != "auto" and period and self.dt > period / MIN_STEPS_PER_WAVE_PERIOD:
            raise ValueError(f"dt {self.dt:g} s is coarser than the wave period / {MIN_STEPS_PER_WAVE_PERIOD} = "
                             f"{period / MIN_STEPS_PER_WAVE_PERIOD:.3g} s: fewer steps per period would misrepresent "
                             "the wave loads and the platform's response (the paper steps at period / 200, which "
                             "dt: auto gives)")
        return self

    @property
    def time_step(self) -> float:
        if self.dt != "auto":
            return float(self.dt)
        period = self.waves.period_for_step
        return period / 200.0 if period else 0.05


class Rotor(_Strict):
    n_radial: int = Field(50, ge=1, le=500, description="radial intervals N_r of the disk")
    n_azimuth: int = Field(36, ge=1, le=360, description="azimuthal intervals N_theta")
    blade: Literal[BLADE_GEOMETRIES] = Field(
        "straight", description="blade geometry: straight along the coned pitch axis (the paper), or curved "
                                "with the turbine's precurve and presweep (AeroDyn's BlCrvAC, BlSwpAC; windIO's "
                                "reference axis)")
    inflow: Literal[INFLOW_MODELS] = Field(
        "quasi-steady", description="induction model: quasi-steady BEMT (the paper), or dynamic inflow (Oye's "
                                    "filter, AeroDyn's DBEMT)")
    tau1: Time | None = Field(None, ge=0.0, description="dynamic inflow time constant tau1 [s]: default from the "
                                                        "operating point at every step (DBEMT_Mod 2); a value "
                                                        "keeps it constant (DBEMT_Mod 1)")
    unsteady_aero: Literal[UNSTEADY_AERO_MODELS] = Field(
        "none", description="blade-section aerodynamics: static polars (the paper), or the Hansen-Gaunaa-Madsen "
                            "unsteady airfoil model (hgm: AeroDyn's UA_Mod 4; loads only, the induction keeps the "
                            "static polars as in AeroDyn)")

    @model_validator(mode="after")
    def _tau1_needs_dynamic(self) -> Rotor:
        if self.tau1 is not None and self.inflow != "dynamic":
            raise ValueError("rotor.tau1 is set but rotor.inflow is quasi-steady; set rotor.inflow: dynamic")
        return self


class Wind(_Strict):
    """Steady (uniform or sheared), IEC turbulent, or a TurbSim .bts file."""

    kind: Literal[WIND_KINDS] = Field("steady", description="wind field")
    mean: Speed | None = Field(None, le=MAX_MEAN_WIND_SPEED,
                               description="mean hub-height wind speed [m/s], at most the IEC class I reference "
                                           "speed: an operating turbine's schedule ends at cut-out, far below")
    ti: float | None = Field(None, ge=0.0, le=1.0, description="turbulence intensity [-] (overrides class)")
    turbulence_class: Literal[tuple(TURBULENCE_CLASSES)] = Field("B", alias="class",
                                                            description="IEC NTM turbulence class")
    shear: float = Field(0.14, ge=-1.0, le=1.0, description="power-law shear exponent")
    seed: int = Field(1, ge=0, description="random seed of the turbulence (numpy takes 0 and up)")
    period: Literal[TURBULENCE_PERIODS] = Field(
        "smooth", description="the turbulence's period: the case's duration rounded up to a fast FFT length "
                              "(smooth, as TurbSim) or exactly duration / dt (exact, the realization of fowtsim's "
                              "turbulence generator version 1)")
    file: str | None = Field(None, description="TurbSim .bts file for kind = bts")

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True, allow_inf_nan=False)

    @model_validator(mode="after")
    def _complete(self) -> Wind:
        if self.kind in ("steady", "turbulent"):
            if self.mean is None:
                raise ValueError(f"wind.mean is required for wind.kind = {self.kind}")
            if not self.mean > 0:
                raise ValueError(f"wind.mean must be > 0 m/s, got {self.mean}")
        if self.kind == "bts" and not self.file:
            raise ValueError("wind.file is required for wind.kind = bts")
        if self.kind == "steady" and self.ti is not None:
            raise ValueError("wind.ti does not apply to steady wind")
        if self.kind != "turbulent" and self.period != "smooth":
            raise ValueError(f"wind.period applies to turbulent wind, not to wind.kind = {self.kind}")
        return self


class Control(_Strict):
    strategy: Literal[CONTROL_STRATEGIES] = Field(
        "baseline", description="named strategy (paper Table 3 and Section 4.2.4), ROSCO, or a user class")
    wind_signal: Literal[WIND_SIGNALS] = Field("rotor_average", description="HHwind or RAwind")
    parameters: dict[str, float | bool | str] = Field(
        default_factory=dict,
        description="overrides of the paper-family strategy's parameters, checked when the case is read: "
                    "pitch_omega, torque_omega, wind_filter, hub_velocity_filter, hub_velocity_washout "
                    "[rad/s; the washout 0: none], pitch_zeta, torque_zeta [-], constant_k_beta [deg/(m/s)], max_pitch_rate [deg/s] (a number in "
                    "that unit, or a string with a unit: \"8 deg/s\"), relative_wind, "
                    "k_tau [true/false], k_beta [none/constant/scheduled], feedback_form "
                    "[linearised/schedule], gain_fit_low, gain_fit_high [m/s above rated: the band "
                    "of the pitch gains' near-rated line, default 2 and 6], pitch_kp_min [s: a floor on "
                    "the pitch loop's proportional gain, none by default]; for strategy python, the "
                    "arguments of the user's class")
    discon: str | None = Field(None, description="DISCON.IN for strategy rosco (default: the UMaineSemi one)")
    python: str | None = Field(None, description="'module:Class' of a user controller for strategy python")

    @model_validator(mode="after")
    def _typed_parameters(self) -> Control:
        if self.strategy not in ("rosco", "python"):
            _check_strategy_parameters(self.strategy, self.parameters)
        return self


# the numeric strategy parameters: (the unit a bare number is in, {unit: factor to SI})
_RATE = {"rad/s": 1.0, "deg/s": math.pi / 180.0, "Hz": 2.0 * math.pi}
STRATEGY_PARAMETER_UNITS = {
    "pitch_omega": ("rad/s", _RATE), "torque_omega": ("rad/s", _RATE), "wind_filter": ("rad/s", _RATE),
    "hub_velocity_filter": ("rad/s", _RATE), "hub_velocity_washout": ("rad/s", _RATE),
    "pitch_zeta": ("-", {"-": 1.0}), "torque_zeta": ("-", {"-": 1.0}),
    "constant_k_beta": ("deg/(m/s)", {"deg/(m/s)": math.pi / 180.0, "rad/(m/s)": 1.0}),
    "max_pitch_rate": ("deg/s", {"deg/s": math.pi / 180.0, "rad/s": 1.0}),
    "gain_fit_low": ("m/s", {"m/s": 1.0}), "gain_fit_high": ("m/s", {"m/s": 1.0}),
    "pitch_kp_min": ("s", {"s": 1.0}),
}
_NUMBER_WITH_UNIT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S.*?)?\s*$")


def strategy_overrides(name: str, parameters: dict) -> dict:
    """The ``control.parameters`` of a paper-family strategy in SI units, checked: an
    unknown key, a wrong type or a unit of the wrong kind is an error naming
    ``parameters.KEY``. A bare number is in the key's case-file unit
    (:data:`STRATEGY_PARAMETER_UNITS`); a string may carry a unit (``"8 deg/s"``)."""
    from dataclasses import fields

    from fowtsim.control.strategies import StrategyParameters

    kinds = {f.name: str(f.type) for f in fields(StrategyParameters) if f.name != "name"}
    out = {}
    for key, value in parameters.items():
        where = f"parameters.{key}"
        if key not in kinds:
            raise ValueError(f"{where}: unknown parameter of strategy {name!r} (known: {', '.join(sorted(kinds))})")
        kind = kinds[key]
        if kind == "bool":
            if not isinstance(value, bool):
                raise ValueError(f"{where}: expected true or false, got {value!r}")
        elif kind == "str":
            if not isinstance(value, str):
                raise ValueError(f"{where}: expected a name, got {value!r}")
        else:
            unit, factors = STRATEGY_PARAMETER_UNITS[key]
            if isinstance(value, str):
                m = _NUMBER_WITH_UNIT.match(value)
                written = (m.group(2) or unit).replace(" ", "") if m else None
                if m is None or written not in factors:
                    raise ValueError(f"{where}: expected a number in {unit} or with one of the units "
                                     f"{', '.join(factors)}, got {value!r}")
                number, factor = float(m.group(1)), factors[written]
            elif isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"{where}: expected a number in {unit}, got {value!r}")
            else:
                number, factor = float(value), factors[unit]
            if not math.isfinite(number):
                raise ValueError(f"{where}: expected a finite number, got {value!r}")
            value = number * factor
        out[key] = value
    return out


def _check_strategy_parameters(name: str, parameters: dict) -> None:
    """Reject, when the case is read, parameters the strategy cannot take (naming the key)."""
    from fowtsim.control.strategies import strategy

    try:
        strategy(name, **strategy_overrides(name, parameters))
    except ValueError as exc:  # ControlError: a value the strategy cannot take
        msg = str(exc)
        raise ValueError(msg if msg.startswith("parameters.") else f"parameters: {msg}") from None


class FixedTurbineCase(_Strict):
    """A bottom-fixed turbine in wind (paper Section 4.1)."""

    kind: Literal["fixed-turbine"] = Field(description="case kind")
    name: str = Field("case", description="case name, used for the output file names")
    turbine: str = Field("IEA-15-240-RWT", description="built-in turbine, an OpenFAST .fst or a windIO .yaml")
    duration: Time = Field(600.0, gt=0, description="simulated time [s]")
    dt: Time = Field(0.05, gt=0, description="time step [s] (the paper: 0.05 s for the fixed rotor)")
    rotor: Rotor = Rotor()
    wind: Wind
    control: Control = Control()
    output: Output = Output()

    @model_validator(mode="after")
    def _check(self) -> FixedTurbineCase:
        if self.dt > self.duration:
            raise ValueError("dt is longer than the duration")
        if self.control.strategy == "python" and not self.control.python:
            raise ValueError("control.python ('module:Class') is required for strategy python")
        return self


class FloatingTurbineCase(PlatformCase):
    """A turbine on the floating platform in wind and waves (paper Section 4.2).

    The rotor's loads and, with ``thrust_ramp``, the waves are ramped in; the platform
    starts from the static equilibrium under the steady rotor loads of the mean wind (or
    without them when the thrust is ramped in), offset by ``initial``.
    """

    kind: Literal["floating-turbine"] = Field(description="case kind")
    turbine: str = Field("IEA-15-240-RWT", description="built-in turbine, an OpenFAST .fst or a windIO .yaml")
    rotor: Rotor = Rotor()
    wind: Wind
    control: Control = Control()
    thrust_ramp: Time = Field(0.0, ge=0.0, description="time over which the rotor loads on the platform "
                                                        "are ramped in [s] (the paper's Fig. 13: 100 s)")

    @model_validator(mode="after")
    def _check_control(self) -> FloatingTurbineCase:
        if self.control.strategy == "python" and not self.control.python:
            raise ValueError("control.python ('module:Class') is required for strategy python")
        return self


def _format_error(exc: ValidationError) -> str:
    parts = []
    for err in exc.errors():
        loc = ".".join(str(x) for x in err["loc"])
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "extra_forbidden":
            msg = "unknown key"
        parts.append(f"{loc}: {msg}" if loc else msg)
    return "; ".join(parts)


def parse_case(data: dict, source: str | Path | None = None) -> PlatformCase | FixedTurbineCase | FloatingTurbineCase:
    """Validate a case given as a dict (the parsed YAML); ``kind`` picks the schema."""
    if not isinstance(data, dict):
        raise InputFileError(source, "a case file must be a mapping of keys to values")
    kinds = {"platform": PlatformCase, "fixed-turbine": FixedTurbineCase, "floating-turbine": FloatingTurbineCase}
    kind = data.get("kind", "platform")
    if kind not in kinds:
        raise InputFileError(source, f"kind: must be one of {', '.join(kinds)}, got {kind!r}")
    try:
        return kinds[kind].model_validate(data)
    except ValidationError as exc:
        raise InputFileError(source, _format_error(exc)) from None


def load_case(path: str | Path) -> PlatformCase | FixedTurbineCase | FloatingTurbineCase:
    """Read and validate a YAML case file."""
    p = require_file(path, "case file")
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise InputFileError(p, f"not a text (UTF-8) file: byte {exc.start} is 0x{exc.object[exc.start]:02x}") from None
    except yaml.YAMLError as exc:
        raise InputFileError(p, f"not valid YAML: {exc}") from None
    if data is None:
        raise InputFileError(p, "is empty: a case file names at least its kind (platform, fixed-turbine, "
                                "floating-turbine)")
    return parse_case(data, p)
