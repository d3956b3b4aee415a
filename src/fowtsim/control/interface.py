"""The controller interface: what every controller is given each control period
(:class:`Measurements`) and what it answers (:class:`Command`).

The paper's family (:class:`fowtsim.control.strategies.PaperController`), ROSCO
(:class:`fowtsim.control.rosco_bridge.RoscoController`) and a user's controller implement
:class:`Controller`. The first two also pack their data for the compiled time loops
(``packed()``, see :mod:`fowtsim.sim.control`); any other controller is stepped from
Python with the same measurements. A class written for the older positional calls
(``reset(time, rotor_speed, pitch, torque)``, ``step(time, rotor_speed, wind_speed,
hub_velocity, pitch, torque) -> (pitch, torque)``) still runs through :func:`as_controller`.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

from fowtsim.errors import ModelError


@dataclass(frozen=True)
class Measurements:
    """The measurements of one control period (SI units)."""

    time: float                           # [s]
    rotor_speed: float                    # [rad/s]
    generator_speed: float                # [rad/s] (rotor speed times the gearbox ratio)
    pitch: float                          # measured collective blade pitch [rad] (ideal actuators: the last command)
    torque: float                         # measured generator torque [N m]
    wind_signal: float = math.nan         # the wind signal the case chose (HHwind or RAwind) [m/s]
    hub_wind: float = math.nan            # HHwind, free wind at the hub [m/s]
    rotor_average_wind: float = math.nan  # RAwind, Eq. (33) [m/s]
    hub_velocity: float = 0.0             # hub fore-aft velocity [m/s] (Eq. 23)
    fore_aft_acceleration: float = 0.0    # tower-top fore-aft acceleration [m/s^2]
    rotational_acceleration: float = 0.0  # nacelle (platform) pitch acceleration [rad/s^2]
    platform_pitch: float = 0.0           # [rad]
    platform_pitch_rate: float = 0.0      # [rad/s]


@dataclass(frozen=True)
class Command:
    """Blade pitch per blade [rad] and generator torque [N m] for the next period."""

    pitch: tuple[float, ...]
    torque: float

    @classmethod
    def collective(cls, pitch: float, torque: float, n_blades: int = 3) -> Command:
        return cls((float(pitch),) * n_blades, float(torque))

    @property
    def collective_pitch(self) -> float:
        """The one pitch of the rigid rotor model (the blade pitches must agree: the BEMT
        solves the rotor with one collective pitch; individual pitch is not modelled)."""
        first = self.pitch[0]
        if any(abs(p - first) > 1e-12 for p in self.pitch) or not all(math.isfinite(p) for p in self.pitch):
            raise ModelError(f"command pitch {self.pitch} rad: the rotor model takes one finite collective pitch")
        if not math.isfinite(self.torque):
            raise ModelError(f"command torque {self.torque} N m is not finite")
        return first


class Controller(ABC):
    """A controller in the loop."""

    name: str = "controller"

    @abstractmethod
    def reset(self, measurements: Measurements) -> None:
        """Start from ``measurements`` (the initial state; no wind reading yet)."""

    @abstractmethod
    def step(self, measurements: Measurements) -> Command:
        """One control period: the commands for the next one."""

    @property
    def operating_point_wind(self) -> float:
        """The operating-point wind of the last step [m/s] (the ``WindOp`` channel), NaN
        for a controller without one."""
        return math.nan

    def close(self) -> None:
        """Release what the controller holds (files, libraries)."""


class LegacyController(Controller):
    """A controller with the older positional ``reset`` and ``step``, behind the interface."""

    def __init__(self, controller):
        for method in ("reset", "step"):
            if not callable(getattr(controller, method, None)):
                raise ModelError(f"controller {type(controller).__name__} has no {method}() method")
        self.controller = controller
        self.name = getattr(getattr(controller, "params", None), "name", None) or type(controller).__name__

    def reset(self, m: Measurements) -> None:
        self.controller.reset(m.time, m.rotor_speed, m.pitch, m.torque)

    def step(self, m: Measurements) -> Command:
        pitch, torque = self.controller.step(m.time, m.rotor_speed, m.wind_signal, m.hub_velocity, m.pitch, m.torque)
        return Command.collective(pitch, torque)

    def close(self) -> None:
        close = getattr(self.controller, "close", None)
        if callable(close):
            close()


def as_controller(controller) -> Controller:
    """``controller`` behind the interface (a :class:`Controller` as it is)."""
    return controller if isinstance(controller, Controller) else LegacyController(controller)
