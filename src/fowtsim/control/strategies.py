"""Named control strategies (paper Table 3 and Section 4.2.4).

:class:`PaperController` is the paper's family behind the controller interface
(:mod:`fowtsim.control.interface`); the compiled time loops call its compiled step
directly through :meth:`PaperController.packed`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from dataclasses import fields as dataclass_fields

import numpy as np

from fowtsim.control import controller as kernel
from fowtsim.control.interface import Command, Controller, Measurements
from fowtsim.control.schedule import CONSTANT_K_BETA, DEFAULT_NEAR_RATED_FIT, ControlError, ControlSchedule
from fowtsim.model.turbine import Turbine


@dataclass(frozen=True)
class StrategyParameters:
    """Parameters of a strategy; every field can be overridden in a case file.

    ``k_beta``: "none", "constant" (``constant_k_beta`` [rad/(m/s)] above rated) or
    "scheduled" (Eq. 29); ``k_tau``: whether Eq. (31) is applied. ``relative_wind``: the
    operating point from the wind signal minus the hub velocity (the paper's choice) or
    from the inflow wind (the conventional controller). Filters are first-order low-pass
    corner frequencies [rad/s].

    ``pitch_kp_min`` [s, rad per rad/s]: a lower bound on the pitch loop's proportional gain
    (None, the default: Eqs. 16-17 as they are). With omega_des 0.04 rad/s Eq. (16) turns
    negative where the rotor's own speed damping exceeds 2 zeta omega_des (above about
    13 m/s for the IEA 15 MW): the loop then cancels part of that damping. 0 keeps it.

    ``hub_velocity_washout`` [rad/s]: the corner of a first-order high-pass (washout) on the
    filtered hub velocity that the k_beta and k_tau feedback sees (the operating point keeps
    the low-passed signal); 0, the default and the paper's controller, is none. With it the
    feedback leaves the rotor's own aerodynamic damping to the platform's slow motion and
    part of it at the platform-pitch resonance: between the modified strategy (0) and the
    same controller without feedback (large), docs/paper-comparison-notes.md.

    ``gain_fit_low``, ``gain_fit_high`` [m/s above rated]: the band over which a straight
    line is fitted to the pitch gains of Eqs. (16-17) and below which the line replaces them
    (the paper's "linear fits at near-rated operating point", no band given;
    :meth:`ControlSchedule.from_points`'s ``near_rated_fit``). A low end of 0 keeps
    Eqs. (16-17) everywhere above rated.

    ``feedback_form`` (with ``k_beta="scheduled"`` and the relative wind): how the hub
    velocity reaches the commands. "schedule" is the paper's literal form: the schedule
    (steady pitch, torque, reference speed, gains) looked up at the relative wind
    V_f - x_hub_f, plus k_beta (Eq. 29, bounded near rated) and k_tau (Eq. 31) times the
    hub velocity. "linearised" (the modified strategy's default) is its first-order
    equivalent without the singularity at rated: the schedule at the filtered wind V_f and
    the hub velocity through the thrust-neutral gain k_beta_linear = (dF/dV)/(dF/dbeta)
    and k_tau_linear = -dtau/dV + k_beta_linear dtau/dbeta (see
    :mod:`fowtsim.control.schedule`). Near rated the literal form carries the platform's
    velocity across the kink of the schedule (fine pitch below rated, steep pitch and
    capped torque above), where the feed-forward and the bounded gains no longer cancel;
    docs/theory.md has the measurements.
    """

    name: str
    pitch_omega: float = 0.04
    pitch_zeta: float = 1.0
    torque_omega: float = 0.08
    torque_zeta: float = 1.0
    relative_wind: bool = True
    k_beta: str = "none"
    constant_k_beta: float = CONSTANT_K_BETA
    k_tau: bool = False
    wind_filter: float = 0.5
    hub_velocity_filter: float = 1.0
    hub_velocity_washout: float = 0.0  # rad/s; 0: no washout
    pitch_kp_min: float | None = None  # s; None: Eq. (16) unbounded
    max_pitch_rate: float | None = None  # rad/s; None: the turbine's (2 deg/s for the IEA 15 MW)
    feedback_form: str = "schedule"
    gain_fit_low: float = DEFAULT_NEAR_RATED_FIT[0]   # m/s above rated
    gain_fit_high: float = DEFAULT_NEAR_RATED_FIT[1]  # m/s above rated

    def __post_init__(self) -> None:
        if self.k_beta not in ("none", "constant", "scheduled"):
            raise ControlError(f"k_beta must be none, constant or scheduled, got {self.k_beta!r}")
        for key in ("pitch_omega", "pitch_zeta", "torque_omega", "torque_zeta", "wind_filter",
                    "hub_velocity_filter"):
            if not getattr(self, key) > 0:
                raise ControlError(f"{key} must be positive, got {getattr(self, key)}")
        if self.pitch_kp_min is not None and not np.isfinite(self.pitch_kp_min):
            raise ControlError(f"pitch_kp_min must be a finite gain in s, got {self.pitch_kp_min}")
        if not self.hub_velocity_washout >= 0:
            raise ControlError(f"hub_velocity_washout must be zero (none) or positive, got {self.hub_velocity_washout}")
        if self.feedback_form not in FEEDBACK_FORMS:
            raise ControlError(f"feedback_form must be one of {', '.join(FEEDBACK_FORMS)}, "
                               f"got {self.feedback_form!r}")
        if self.feedback_form == "linearised" and not (self.k_beta == "scheduled" and self.relative_wind):
            raise ControlError("feedback_form 'linearised' is the first-order form of the relative-wind "
                               "schedule with k_beta 'scheduled' (the modified strategy); got "
                               f"k_beta {self.k_beta!r}, relative_wind {self.relative_wind}")
        if not (0.0 <= self.gain_fit_low < self.gain_fit_high):
            raise ControlError(f"gain_fit_low must be >= 0 and below gain_fit_high (m/s above rated), got "
                               f"{self.gain_fit_low} and {self.gain_fit_high}")
        if self.max_pitch_rate is not None and not self.max_pitch_rate > 0:
            raise ControlError(f"max_pitch_rate must be positive, got {self.max_pitch_rate}")


FEEDBACK_FORMS = ("schedule", "linearised")

# What a run of a named strategy resolved to before results recorded it (until
# 2026-12-25): the field defaults and the named strategies as they were then, so that a
# default changed since is told from what those runs did. A field added later takes its
# own default here (it must reproduce what the code did without it).
_UNRECORDED_FIELD_DEFAULTS = {
    "pitch_omega": 0.04, "pitch_zeta": 1.0, "torque_omega": 0.08, "torque_zeta": 1.0, "relative_wind": True,
    "k_beta": "none", "constant_k_beta": 0.061784655520599266, "k_tau": False, "wind_filter": 0.5,
    "hub_velocity_filter": 1.0, "hub_velocity_washout": 0.0, "max_pitch_rate": None, "feedback_form": "schedule",
    "gain_fit_low": 2.0, "gain_fit_high": 6.0, "pitch_kp_min": None,
}
_UNRECORDED_STRATEGIES = {
    "baseline": {}, "const_kbeta": {"k_beta": "constant"},
    "modified": {"k_beta": "scheduled", "k_tau": True, "feedback_form": "linearised"},
    "conventional": {"pitch_omega": 0.3, "relative_wind": False}, "detuned": {"pitch_omega": 0.2, "relative_wind": False},
}

STRATEGIES: dict[str, StrategyParameters] = {
    "baseline": StrategyParameters("baseline"),
    "const_kbeta": StrategyParameters("const_kbeta", k_beta="constant"),
    "modified": StrategyParameters("modified", k_beta="scheduled", k_tau=True, feedback_form="linearised"),
    "conventional": StrategyParameters("conventional", pitch_omega=0.3, relative_wind=False),
    "detuned": StrategyParameters("detuned", pitch_omega=0.2, relative_wind=False),
}


def strategy(name: str, **overrides) -> StrategyParameters:
    """A named strategy with its parameters overridden."""
    if name not in STRATEGIES:
        raise ControlError(f"unknown control strategy {name!r}: give one of {', '.join(STRATEGIES)}")
    try:
        return replace(STRATEGIES[name], **overrides)
    except TypeError as exc:
        raise ControlError(f"strategy {name}: {exc}") from None


def parameters_record(params: StrategyParameters) -> dict:
    """A strategy's resolved parameters as a run records them (``strategy_json``)."""
    return asdict(params)


def unrecorded_parameters(name: str, **overrides) -> dict:
    """What :func:`parameters_record` would have given for a run of ``name`` with these
    overrides (SI) before runs recorded it."""
    fields_now = {f.name: f.default for f in dataclass_fields(StrategyParameters) if f.name != "name"}
    return {**fields_now, **_UNRECORDED_FIELD_DEFAULTS, **_UNRECORDED_STRATEGIES.get(name, {}), **overrides,
            "name": name}


class PaperController(Controller):
    """The paper's baseline controller with its platform-motion feedback options."""

    def __init__(self, turbine: Turbine, schedule: ControlSchedule, params: StrategyParameters, dt: float):
        lim = turbine.limits  # validated by OperatingLimits (pitch limits in order, ...)
        if not dt > 0:
            raise ControlError(f"control time step must be positive, got {dt}")
        self.turbine, self.schedule, self.params, self.dt = turbine, schedule, params, dt
        self.grid = np.ascontiguousarray(schedule.wind_speed, float)
        linearised = params.feedback_form == "linearised"
        table = np.zeros((kernel.N_ROWS, self.grid.size))
        table[kernel.R_OMEGA] = schedule.rotor_speed
        table[kernel.R_PITCH] = schedule.pitch
        table[kernel.R_TORQUE] = schedule.generator_torque
        table[kernel.R_PKP] = (schedule.pitch_kp if params.pitch_kp_min is None
                               else np.maximum(schedule.pitch_kp, params.pitch_kp_min))
        table[kernel.R_PKI] = schedule.pitch_ki
        table[kernel.R_TKP] = schedule.torque_kp
        table[kernel.R_TKI] = schedule.torque_ki
        table[kernel.R_KBETA] = schedule.k_beta_linear if linearised else schedule.k_beta
        table[kernel.R_KTAU] = schedule.k_tau_linear if linearised else schedule.k_tau
        self.table = table
        p = np.zeros(kernel.N_PARAM)
        p[kernel.P_DT] = dt
        p[kernel.P_WIND_FILTER] = params.wind_filter
        p[kernel.P_XDOT_FILTER] = params.hub_velocity_filter
        p[kernel.P_XDOT_WASHOUT] = params.hub_velocity_washout
        # the linearised form carries the relative wind in its gains, not in the look-up
        p[kernel.P_RELATIVE] = 1.0 if params.relative_wind and not linearised else 0.0
        p[kernel.P_RATED_WIND] = schedule.rated_wind_speed
        p[kernel.P_PITCH_MIN] = lim.min_pitch
        p[kernel.P_PITCH_MAX] = lim.max_pitch
        p[kernel.P_PITCH_RATE] = params.max_pitch_rate or lim.max_pitch_rate
        p[kernel.P_TORQUE_MAX] = min(lim.max_generator_torque, lim.rated_generator_torque)
        p[kernel.P_TORQUE_RATE] = lim.max_torque_rate
        p[kernel.P_KBETA_SCALE] = 1.0 if params.k_beta == "scheduled" else 0.0
        p[kernel.P_KTAU_SCALE] = 1.0 if params.k_tau else 0.0
        p[kernel.P_KBETA_CONST] = params.constant_k_beta if params.k_beta == "constant" else 0.0
        p[kernel.P_KBETA_WEIGHTED] = 1.0 if linearised else 0.0
        self.param = p
        self.state = np.zeros(kernel.N_STATE)
        self.out = np.zeros(4)

    @property
    def name(self) -> str:
        return self.params.name

    def reset(self, m: Measurements) -> None:
        self.state[:] = 0.0
        self.state[kernel.S_PITCH] = m.pitch
        self.state[kernel.S_TORQUE] = m.torque

    def step(self, m: Measurements) -> Command:
        """Commands for the next period from the wind signal, the rotor speed and the hub
        velocity. The measured pitch and torque are the actuator states the rate limits
        start from (ideal actuators: the last commands)."""
        self.state[kernel.S_PITCH] = m.pitch
        self.state[kernel.S_TORQUE] = m.torque
        kernel.controller_step(m.rotor_speed, m.wind_signal, m.hub_velocity, self.packed(), self.out)
        return Command.collective(self.out[0], self.out[1])

    @property
    def operating_point_wind(self) -> float:
        """The operating-point wind V_op of the last step [m/s] (the ``WindOp`` channel)."""
        return float(self.out[2])

    def packed(self) -> kernel.ControllerArrays:
        return kernel.ControllerArrays(self.grid, self.table, self.param, self.state)
