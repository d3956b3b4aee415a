"""The controllers the compiled time loops call: one pair of entry points,
:func:`controller_command` and :func:`current_commands`, whose implementation is chosen
by the controller's array structure when the loop is compiled: the paper's controller
(:class:`fowtsim.control.controller.ControllerArrays`) or ROSCO
(:class:`fowtsim.control.rosco_bridge.RoscoArrays`, DISCON called through its address).
A controller without arrays (a user's Python object) is stepped from Python.
"""

from __future__ import annotations

import math

from fowtsim._numerics import dispatch_on_first, unliteral
from fowtsim.control import controller as ck
from fowtsim.control import rosco_bridge as rb
from fowtsim.control.interface import Command, Controller, Measurements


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
    fail = rb.rosco_step(unliteral(1), time, rotor_speed, wind_signal, controller)  # the Python path's version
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


class PythonStepped(Controller):
    """A compiled controller (ROSCO, the paper's) without its arrays: the loops then step
    it from Python, as a user's controller (for comparison and debugging)."""

    def __init__(self, controller: Controller):
        self.controller = controller
        self.name = controller.name

    def reset(self, measurements: Measurements) -> None:
        self.controller.reset(measurements)

    def step(self, measurements: Measurements) -> Command:
        return self.controller.step(measurements)

    @property
    def operating_point_wind(self) -> float:
        return self.controller.operating_point_wind
