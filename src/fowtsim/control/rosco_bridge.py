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
  a floating run sets them from the platform motion through :meth:`set_platform_motion`;
* blade root moments (IPC), yaw error, azimuth: 0 (IPC and yaw control stay off).

The DISCON.IN is copied to a private folder with ``LoggingLevel`` 0 (no .dbg files in
the working directory) and its rotor-performance file made absolute. ROSCO keeps its
state in the library itself and refuses a second initialisation of a loaded library, so
each controller loads its own copy of ``libdiscon.so`` from that folder (ROSCO's own
tests do the same): several controllers can run one after another or side by side in
one process.
"""

from __future__ import annotations

import ctypes
import importlib.util
import re
import shutil
import tempfile
from pathlib import Path

import numpy as np

from fowtsim.control.schedule import ControlError
from fowtsim.errors import DependencyError, SimulationError

ROSCO_INSTALL = "pip install --no-deps rosco==2.10.6"
_AVR_SIZE = 500
_CHAR_BUFFER = 500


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


class RoscoController:
    """ROSCO behind fowtsim's controller interface (``reset``/``step``).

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
        self.params = type("RoscoParams", (), {"name": "rosco"})()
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
        self._fn = lib.DISCON
        self._fn.argtypes = [ctypes.POINTER(ctypes.c_float), ctypes.POINTER(ctypes.c_int32),
                             ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p]
        self._infile = str(self.discon_in).encode()
        self._outname = str(Path(self._folder.name) / "rosco").encode()
        self._msg = ctypes.create_string_buffer(1000)
        self._fail = ctypes.c_int32(0)
        self.avr = np.zeros(_AVR_SIZE, np.float32)
        self.fore_aft_acceleration = 0.0
        self.rotational_acceleration = 0.0
        self.pitch = 0.0
        self.torque = 0.0

    def set_platform_motion(self, fore_aft_acceleration: float, rotational_acceleration: float) -> None:
        """Tower-top fore-aft [m/s^2] and nacelle rotational [rad/s^2] accelerations."""
        self.fore_aft_acceleration = float(fore_aft_acceleration)
        self.rotational_acceleration = float(rotational_acceleration)

    def _call(self, status: int, time: float, rotor_speed: float, wind_speed: float) -> None:
        a = self.avr
        a[0] = status
        a[1] = time
        a[2] = self.dt
        a[3] = a[32] = a[33] = self.pitch
        a[14] = self.efficiency * self.torque * self.gear * rotor_speed
        a[19] = rotor_speed * self.gear
        a[20] = rotor_speed
        a[22] = self.torque
        a[23] = 0.0
        a[26] = wind_speed
        a[36] = 0.0
        a[52] = self.fore_aft_acceleration
        a[60] = 3
        a[82] = self.rotational_acceleration
        a[48] = len(self._infile)
        a[49] = len(self._infile)
        a[50] = len(self._outname)
        a[51] = _CHAR_BUFFER
        self._fn(a.ctypes.data_as(ctypes.POINTER(ctypes.c_float)), ctypes.byref(self._fail),
                 self._infile, self._outname, self._msg)
        if self._fail.value < 0:
            raise SimulationError(f"ROSCO failed at t = {time:.3f} s: {self._msg.value.decode(errors='replace').strip()}")

    def reset(self, time: float, rotor_speed: float, pitch: float, torque: float) -> None:
        self.avr[:] = 0.0
        self.pitch, self.torque = float(pitch), float(torque)
        self._call(0, time, rotor_speed, 10.0)

    def step(self, time: float, rotor_speed: float, wind_speed: float, hub_velocity: float = 0.0,
             pitch: float | None = None, torque: float | None = None):
        """One ROSCO call; the measured pitch and torque default to the last commands."""
        if pitch is not None:
            self.pitch = float(pitch)
        if torque is not None:
            self.torque = float(torque)
        self._call(1, time, rotor_speed, wind_speed)
        self.pitch = float(self.avr[41])
        self.torque = float(self.avr[46])
        return self.pitch, self.torque

    def close(self) -> None:
        if self._folder is not None:
            try:
                self._call(-1, float(self.avr[1]), float(self.avr[20]), float(self.avr[26]))
            except ControlError:
                pass
            self._folder.cleanup()
            self._folder = None

    def __del__(self):
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass
