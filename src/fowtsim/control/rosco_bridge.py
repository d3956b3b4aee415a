"""The ROSCO controller in the loop: ``libdiscon.so`` from the rosco package, called
through ctypes with the Bladed-style avrSWAP array (indices below are 0-based, as in
rosco.toolbox.control_interface).

What the rigid model passes for the measurements ROSCO reads:

* generator speed = rotor speed x gearbox ratio, rotor speed, measured pitch and torque
  (the last commands: the actuators of the rigid model are ideal), electrical power;
* hub-height wind speed = the wind signal of the simulation (ROSCO's own estimator,
  WE_Mode, uses it only as its initial guess and for WE_Mode 0);
* nacelle fore-aft rotational acceleration (avrSWAP 83, for Fl_Mode 2) and tower-top
  fore-aft acceleration (avrSWAP 53): 0 on a fixed tower (a rigid tower has no bending);
  a floating run gives them from the platform motion (the measurements);
* blade root moments (IPC), yaw error, azimuth: 0 (IPC and yaw control stay off).

The DISCON.IN is copied to a private folder with ``LoggingLevel`` 0 (no .dbg files in
the working directory) and its rotor-performance file made absolute. ROSCO keeps its
state in the library itself and refuses a second initialisation of a loaded library, so
each controller loads its own copy of ``libdiscon.so`` from that folder (ROSCO's own
tests do the same): several controllers can run one after another or side by side in
one process.

The time loops call ROSCO from compiled code (:func:`rosco_step` with the
:class:`RoscoArrays` of :meth:`RoscoController.packed`: the library's ``DISCON`` is a
plain C function that numba calls through its address, passed as an argument so the
loops stay cached); :meth:`RoscoController.step` is the same call from Python.
"""

from __future__ import annotations

import ctypes
import importlib.util
import re
import shutil
import tempfile
from pathlib import Path
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import njit
from fowtsim.control.interface import Command, Controller, Measurements
from fowtsim.control.schedule import ControlError
from fowtsim.errors import DependencyError, SimulationError

ROSCO_INSTALL = "pip install --no-deps rosco==2.10.6"
_AVR_SIZE = 500
_CHAR_BUFFER = 500
# DISCON(float *avrSWAP, int *aviFAIL, char *accINFILE, char *avcOUTNAME, char *avcMSG)
_DISCON_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                                ctypes.c_void_p)
# slots of RoscoArrays.values
V_DT, V_GEAR, V_EFFICIENCY, V_PITCH, V_TORQUE, V_FORE_AFT_ACC, V_ROT_ACC = range(7)


class RoscoArrays(NamedTuple):
    """One ROSCO instance as :func:`rosco_step` calls it."""

    discon: object        # the library's DISCON, a ctypes function of void pointers
    avr: np.ndarray       # (500,) float32 avrSWAP exchange array
    fail: np.ndarray      # (1,) int32 aviFAIL (< 0: ROSCO failed)
    infile: np.ndarray    # DISCON.IN path, NUL-terminated bytes (uint8)
    outname: np.ndarray   # output root name, NUL-terminated bytes
    message: np.ndarray   # (1000,) uint8 ROSCO's message buffer
    values: np.ndarray    # (7,) float64: dt [s], gear ratio, efficiency, measured pitch [rad],
    #                       torque [N m], tower-top fore-aft [m/s^2] and rotational [rad/s^2] acceleration


@njit
def rosco_step(status, time, rotor_speed, wind_speed, rosco):
    """One DISCON call with the measurements of the rigid model (module docstring); the
    pitch [rad] and generator torque [N m] commands become the measured ones of the next
    call. Returns ROSCO's aviFAIL (< 0: failed, the message is in ``rosco.message``)."""
    a, v = rosco.avr, rosco.values
    a[0] = status
    a[1] = time
    a[2] = v[V_DT]
    a[3] = v[V_PITCH]
    a[32] = v[V_PITCH]
    a[33] = v[V_PITCH]
    a[14] = v[V_EFFICIENCY] * v[V_TORQUE] * v[V_GEAR] * rotor_speed
    a[19] = rotor_speed * v[V_GEAR]
    a[20] = rotor_speed
    a[22] = v[V_TORQUE]
    a[23] = 0.0
    a[26] = wind_speed
    a[36] = 0.0
    a[52] = v[V_FORE_AFT_ACC]
    a[60] = 3
    a[82] = v[V_ROT_ACC]
    a[48] = rosco.infile.size - 1
    a[49] = rosco.infile.size - 1
    a[50] = rosco.outname.size - 1
    a[51] = _CHAR_BUFFER
    rosco.discon(a.ctypes.data, rosco.fail.ctypes.data, rosco.infile.ctypes.data, rosco.outname.ctypes.data,
                 rosco.message.ctypes.data)
    if status > 0:
        v[V_PITCH] = a[41]
        v[V_TORQUE] = a[46]
    return rosco.fail[0]


def rosco_library() -> Path:
    """``rosco/lib/libdiscon.so`` of the installed rosco package."""
    spec = importlib.util.find_spec("rosco")
    if spec is None or not spec.submodule_search_locations:
        raise DependencyError(f"the rosco package is not installed: run `{ROSCO_INSTALL}`")
    lib = Path(list(spec.submodule_search_locations)[0]) / "lib" / "libdiscon.so"
    if not lib.is_file():
        raise DependencyError(f"{lib} not found: reinstall with `{ROSCO_INSTALL}`")
    return lib


def _prepared_discon(source: Path, folder: Path, logging_level: int) -> Path:
    text = source.read_text(errors="replace").splitlines()
    out = []
    for line in text:
        m = re.match(r'^(\s*)(\S+)(\s+!\s*)(\w+)(.*)$', line)
        if m and m.group(4) == "LoggingLevel":
            line = f"{m.group(1)}{logging_level}{m.group(3)}{m.group(4)}{m.group(5)}"
        elif m and m.group(4) in ("PerfFileName", "OL_Filename"):
            value = m.group(2).strip('"')
            if value != "unused" and not Path(value).is_absolute():
                target = (source.parent / value).resolve()
                if m.group(4) == "PerfFileName" and not target.is_file():
                    raise ControlError(f"{source}: PerfFileName {value!r} not found (looked for {target})")
                line = f'{m.group(1)}"{target}"{m.group(3)}{m.group(4)}{m.group(5)}'
        out.append(line)
    path = folder / source.name
    path.write_text("\n".join(out) + "\n")
    return path


class RoscoController(Controller):
    """ROSCO behind fowtsim's controller interface (:mod:`fowtsim.control.interface`).

    Parameters
    ----------
    discon_in : the DISCON.IN to run (e.g. the UMaineSemi one shipped with rosco).
    dt : control period [s], passed to ROSCO every call.
    gearbox_ratio, generator_efficiency : to form generator speed and power.
    """

    def __init__(self, discon_in: str | Path, dt: float, gearbox_ratio: float = 1.0,
                 generator_efficiency: float = 1.0, logging_level: int = 0, library: Path | None = None):
        source = Path(discon_in)
        if not source.is_file():
            raise ControlError(f"{source}: DISCON.IN not found")
        if not dt > 0:
            raise ControlError(f"control time step must be positive, got {dt}")
        self.name = "rosco"
        self.dt, self.gear, self.efficiency = float(dt), float(gearbox_ratio), float(generator_efficiency)
        self._folder = tempfile.TemporaryDirectory(prefix="fowtsim-rosco-")
        self.discon_in = _prepared_discon(source, Path(self._folder.name), logging_level)
        source_lib = Path(library or rosco_library())
        # loading the original first brings in its bundled dependencies (found through its
        # $ORIGIN rpath); the copy's NEEDED entries then resolve to them by soname
        ctypes.CDLL(str(source_lib))
        private_lib = Path(self._folder.name) / "libdiscon.so"
        shutil.copy2(source_lib, private_lib)
        lib = ctypes.CDLL(str(private_lib))
        self._lib = lib
        self._discon = _DISCON_TYPE(ctypes.cast(lib.DISCON, ctypes.c_void_p).value)
        infile, outname = str(self.discon_in).encode(), str(Path(self._folder.name) / "rosco").encode()
        self.values = np.zeros(7)
        self.values[[V_DT, V_GEAR, V_EFFICIENCY]] = self.dt, self.gear, self.efficiency
        self._arrays = RoscoArrays(self._discon, np.zeros(_AVR_SIZE, np.float32), np.zeros(1, np.int32),
                                   np.frombuffer(infile + b"\0", np.uint8).copy(),
                                   np.frombuffer(outname + b"\0", np.uint8).copy(), np.zeros(1000, np.uint8),
                                   self.values)
        self.avr = self._arrays.avr

    @property
    def pitch(self) -> float:
        return float(self.values[V_PITCH])

    @property
    def torque(self) -> float:
        return float(self.values[V_TORQUE])

    def packed(self) -> RoscoArrays:
        """The arrays the compiled loops call ROSCO with (shared with this object)."""
        return self._arrays

    def failure_message(self) -> str:
        """ROSCO's message of its last call."""
        return bytes(self._arrays.message).split(b"\0", 1)[0].decode(errors="replace").strip()

    def _call(self, status: int, time: float, rotor_speed: float, wind_speed: float) -> None:
        if rosco_step(status, float(time), float(rotor_speed), float(wind_speed), self._arrays) < 0:
            raise SimulationError(f"ROSCO failed at t = {time:.3f} s: {self.failure_message()}")

    def reset(self, m: Measurements) -> None:
        self.avr[:] = 0.0
        self.values[V_PITCH], self.values[V_TORQUE] = m.pitch, m.torque
        self._call(0, m.time, m.rotor_speed, 10.0)

    def step(self, m: Measurements) -> Command:
        """One ROSCO call with the measurements (the module docstring says which it reads)."""
        v = self.values
        v[V_PITCH], v[V_TORQUE] = m.pitch, m.torque
        v[V_FORE_AFT_ACC], v[V_ROT_ACC] = m.fore_aft_acceleration, m.rotational_acceleration
        self._call(1, m.time, m.rotor_speed, m.wind_signal)
        return Command.collective(self.pitch, self.torque)

    def close(self) -> None:
        if self._folder is not None:
            try:
                self._call(-1, float(self.avr[1]), float(self.avr[20]), float(self.avr[26]))
            except SimulationError:
                pass
            self._folder.cleanup()
            self._folder = None

    def __del__(self):
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass
