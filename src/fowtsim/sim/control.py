"""The controllers the compiled time loops call: one pair of entry points,
:func:`controller_command` and :func:`current_commands`, whose implementation is chosen
by the controller's array structure when the loop is compiled: the paper's controller
(:class:`fowtsim.control.controller.ControllerArrays`) or ROSCO
(:class:`fowtsim.control.rosco_bridge.RoscoArrays`, DISCON called through its address).
A controller without arrays (a user's Python object) is stepped from Python.
"""

from __future__ import annotations

import math

from fowtsim._numerics import dispatch_on_first
from fowtsim.control import controller as ck
from fowtsim.control import rosco_bridge as rb


def compiled_controller(controller) -> bool:
    """Whether the compiled loops can call ``controller``: it packs its arrays (the paper's
    family, ROSCO); any other controller is stepped from Python."""
    return callable(getattr(controller, "packed", None))


def controller_command(controller, time, rotor_speed, wind_signal, hub_velocity, fore_aft_acc, rotational_acc, out):
    """One control period from the measurements (time [s], rotor speed [rad/s], wind signal
    [m/s], hub fore-aft velocity [m/s], tower-top fore-aft [m/s^2] and rotational
    [rad/s^2] accelerations): writes (pitch [rad], torque [N m], operating-point wind or
    NaN) into ``out`` (4,); returns < 0 if the controller failed."""
    raise NotImplementedError("compiled code only")


def current_commands(controller):
    """(pitch [rad], generator torque [N m]) the controller commands now."""
    raise NotImplementedError("compiled code only")


def _paper_command(controller, time, rotor_speed, wind_signal, hub_velocity, fore_aft_acc, rotational_acc, out):
    ck.controller_step(rotor_speed, wind_signal, hub_velocity, controller, out)
    return 0


def _rosco_command(controller, time, rotor_speed, wind_signal, hub_velocity, fore_aft_acc, rotational_acc, out):
    v = controller.values
    v[rb.V_FORE_AFT_ACC] = fore_aft_acc
    v[rb.V_ROT_ACC] = rotational_acc
    fail = rb.rosco_step(1, time, rotor_speed, wind_signal, controller)
    out[0] = v[rb.V_PITCH]
    out[1] = v[rb.V_TORQUE]
    out[2] = math.nan
    return fail


def _paper_current(controller):
    return controller.state[ck.S_PITCH], controller.state[ck.S_TORQUE]


def _rosco_current(controller):
    return controller.values[rb.V_PITCH], controller.values[rb.V_TORQUE]


dispatch_on_first(controller_command, {ck.ControllerArrays: _paper_command, rb.RoscoArrays: _rosco_command})
dispatch_on_first(current_commands, {ck.ControllerArrays: _paper_current, rb.RoscoArrays: _rosco_current})


class PythonStepped:
    """A compiled controller (ROSCO, the paper's) without its arrays: the loops then step
    it from Python, as a user's controller (for comparison and debugging)."""

    def __init__(self, controller):
        self.controller = controller
        self.params = getattr(controller, "params", None)

    def reset(self, time: float, rotor_speed: float, pitch: float, torque: float) -> None:
        self.controller.reset(time, rotor_speed, pitch, torque)

    def step(self, time: float, rotor_speed: float, wind_speed: float, hub_velocity: float = 0.0,
             pitch: float | None = None, torque: float | None = None):
        return self.controller.step(time, rotor_speed, wind_speed, hub_velocity, pitch, torque)

    @property
    def operating_point_wind(self) -> float:
        return float(getattr(self.controller, "operating_point_wind", math.nan))

    def set_platform_motion(self, fore_aft_acceleration: float, rotational_acceleration: float) -> None:
        motion = getattr(self.controller, "set_platform_motion", None)
        if motion is not None:
            motion(fore_aft_acceleration, rotational_acceleration)
