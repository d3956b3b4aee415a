"""Steady-state operating points over the wind-speed range and their aerodynamic
sensitivities (paper Section 2.3.1, Eqs. 10, 11, 24, and Section 4.1.1, Fig. 7).

Regions, as in the paper and ROSCO:

* 1.5: rotor speed held at its minimum; the pitch maximises Cp at the resulting
  (higher than optimal) tip-speed ratio, never below the minimum pitch;
* 2: optimal tip-speed ratio, fine pitch;
* 2.5: rotor speed at rated but aerodynamic torque still below rated (a narrow band
  that exists only if rated speed is reached before rated torque), fine pitch;
* 3: rated rotor speed and rated generator torque; the pitch holds the aerodynamic
  torque at the rated generator torque.

In steady state the generator torque equals the aerodynamic torque (Eq. 9), so the
electrical power is ``generator_efficiency * tau_a * Omega``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from fowtsim.aero.steady import SteadyRotor
from fowtsim.errors import ModelError
from fowtsim.model.turbine import Turbine

# finite-difference steps of the sensitivities: rotor speed relative, pitch [rad], wind [m/s]
_H_OMEGA = 1e-3
_H_PITCH = 1e-3
_H_WIND = 1e-2
_MIN_PITCH_SEARCH = np.deg2rad(15.0)


@dataclass(frozen=True)
class OperatingPoint:
    """One steady operating point; SI units, angles in rad, torque about the shaft.

    Sensitivities are partial derivatives of the aerodynamic torque ``tau`` and thrust
    ``F`` (Eqs. 10, 24), plus the closed-loop derivatives along the schedule
    ``d/dV = d/dV + d/dOmega dOmega/dV + d/dbeta dbeta/dV`` used by Eqs. (28)-(31).
    """

    wind_speed: float
    region: str
    rotor_speed: float
    pitch: float
    tsr: float
    aero_torque: float
    thrust: float
    aero_power: float
    electrical_power: float
    generator_torque: float
    cp: float
    ct: float
    dtau_domega: float
    dtau_dbeta: float
    dtau_dv: float
    dthrust_domega: float
    dthrust_dbeta: float
    dthrust_dv: float
    dtau_dv_closed_loop: float
    dthrust_dv_closed_loop: float
    domega_dv: float
    dbeta_dv: float


class OperatingSchedule:
    """Finds the steady schedule of a turbine with the BEMT of a rotor disk.

    Parameters
    ----------
    turbine : Turbine
    steady : SteadyRotor
        The rotor in steady wind (its disk sets the resolution, its shear the inflow).
    """

    def __init__(self, turbine: Turbine, steady: SteadyRotor, rated_wind_speed: float | None = None):
        self.turbine = turbine
        self.steady = steady
        lim = turbine.limits
        self.tau_rated = lim.rated_generator_torque
        self.omega_min = lim.min_rotor_speed
        self.omega_rated = lim.rated_rotor_speed
        self.pitch_min = lim.min_pitch
        self.pitch_max = lim.max_pitch
        self.tip_radius = turbine.rotor.tip_radius
        self._rated_wind_speed = rated_wind_speed  # found by the first use when not given

    # --- the schedule ---------------------------------------------------------------
    def _torque(self, v: float, omega: float, pitch: float) -> float:
        return self.steady.loads(v, omega, pitch).torque

    def _below_rated_speed(self, v: float) -> float:
        lim = self.turbine.limits
        return float(np.clip(lim.optimal_tsr * v / self.tip_radius, self.omega_min, self.omega_rated))

    def _best_pitch(self, v: float, omega: float) -> float:
        """Pitch >= minimum pitch that maximises power at (v, omega) (region 1.5)."""
        res = minimize_scalar(lambda b: -self._torque(v, omega, b),
                              bounds=(self.pitch_min, self.pitch_min + _MIN_PITCH_SEARCH),
                              method="bounded", options={"xatol": 1e-5})
        best = float(res.x)
        # the bounded search never returns the bound itself; keep it if it is as good
        if self._torque(v, omega, self.pitch_min) >= -res.fun - 1e-9 * abs(res.fun):
            best = self.pitch_min
        return best

    def _below_rated_pitch(self, v: float, omega: float) -> float:
        tsr_opt = self.turbine.limits.optimal_tsr
        if omega * self.tip_radius / v > tsr_opt * (1 + 1e-9):
            return self._best_pitch(v, omega)
        return self.pitch_min

    @property
    def rated_wind_speed(self) -> float:
        """Wind speed at which the below-rated schedule reaches rated torque [m/s]."""
        if self._rated_wind_speed is None:
            lim = self.turbine.limits

            def excess(v: float) -> float:
                omega = self._below_rated_speed(v)
                return self._torque(v, omega, self._below_rated_pitch(v, omega)) - self.tau_rated

            self._rated_wind_speed = float(brentq(excess, lim.cut_in_wind_speed,
                                                  lim.cut_out_wind_speed, xtol=1e-6))
        return self._rated_wind_speed

    def setpoint(self, v: float) -> tuple[str, float, float]:
        """(region, rotor speed [rad/s], pitch [rad]) of the steady schedule at ``v``."""
        if v <= self.rated_wind_speed * (1.0 + 1e-9):
            omega = self._below_rated_speed(v)
            pitch = self._below_rated_pitch(v, omega)
            tsr_opt = self.turbine.limits.optimal_tsr
            if omega <= self.omega_min * (1 + 1e-12) and omega * self.tip_radius / v > tsr_opt:
                return "1.5", omega, pitch
            if omega >= self.omega_rated * (1 - 1e-12):
                return "2.5", omega, pitch
            return "2", omega, pitch
        omega = self.omega_rated
        if self._torque(v, omega, self.pitch_min) <= self.tau_rated:
            # just above rated wind: rated torque reached below rated speed at fine pitch
            low = self._below_rated_speed(v)
            if self._torque(v, low, self.pitch_min) <= self.tau_rated:
                return "3", low, self.pitch_min
            omega = brentq(lambda w: self._torque(v, w, self.pitch_min) - self.tau_rated,
                           low, self.omega_rated, xtol=1e-9)
            return "3", float(omega), self.pitch_min
        if self._torque(v, omega, self.pitch_max) > self.tau_rated:
            raise ModelError(f"wind speed {v} m/s: even the maximum pitch "
                             f"{np.rad2deg(self.pitch_max):.1f} deg cannot hold rated torque")
        pitch = brentq(lambda b: self._torque(v, omega, b) - self.tau_rated,
                       self.pitch_min, self.pitch_max, xtol=1e-9)
        return "3", omega, float(pitch)

    # --- operating points with sensitivities -----------------------------------------
    def operating_point(self, v: float) -> OperatingPoint:
        """The steady operating point at wind speed ``v`` with its sensitivities."""
        region, omega, pitch = self.setpoint(v)
        st = self.steady
        base = st.loads(v, omega, pitch)
        ho = _H_OMEGA * omega

        def diff(dv: float, domega: float, dpitch: float) -> tuple[float, float]:
            plus = st.loads(v + dv, omega + domega, pitch + dpitch)
            minus = st.loads(v - dv, omega - domega, pitch - dpitch)
            h = 2.0 * (dv or domega or dpitch)
            return (plus.torque - minus.torque) / h, (plus.thrust - minus.thrust) / h

        dtau_dw, dthr_dw = diff(0.0, ho, 0.0)
        dtau_db, dthr_db = diff(0.0, 0.0, _H_PITCH)
        dtau_dv, dthr_dv = diff(_H_WIND, 0.0, 0.0)
        domega_dv, dbeta_dv = self._schedule_slopes(v, region, omega, pitch, dtau_dv, dtau_db,
                                                    dtau_dw)
        rotor = self.turbine.rotor
        q = 0.5 * rotor.air_density * v**2 * rotor.swept_area
        eta = self.turbine.drivetrain.generator_efficiency
        # above rated the generator holds rated torque and the pitch (or the speed) was solved
        # for the aerodynamic torque to match it, to the root's tolerance: the aerodynamic
        # torque may lie a few 1e-9 above rated, the generator's never does
        generator_torque = min(base.torque, self.tau_rated) if region == "3" else base.torque
        return OperatingPoint(
            wind_speed=float(v), region=region, rotor_speed=float(omega), pitch=float(pitch),
            tsr=float(omega * self.tip_radius / v), aero_torque=base.torque, thrust=base.thrust,
            aero_power=base.power, electrical_power=eta * base.power, generator_torque=generator_torque,
            cp=base.power / (q * v), ct=base.thrust / q,
            dtau_domega=dtau_dw, dtau_dbeta=dtau_db, dtau_dv=dtau_dv,
            dthrust_domega=dthr_dw, dthrust_dbeta=dthr_db, dthrust_dv=dthr_dv,
            dtau_dv_closed_loop=dtau_dv + dtau_dw * domega_dv + dtau_db * dbeta_dv,
            dthrust_dv_closed_loop=dthr_dv + dthr_dw * domega_dv + dthr_db * dbeta_dv,
            domega_dv=domega_dv, dbeta_dv=dbeta_dv)

    def _schedule_slopes(self, v: float, region: str, omega: float, pitch: float,
                         dtau_dv: float, dtau_db: float, dtau_dw: float) -> tuple[float, float]:
        """dOmega/dV and dbeta/dV of the schedule at ``v``."""
        if region == "2":
            return self.turbine.limits.optimal_tsr / self.tip_radius, 0.0
        if region == "3" and pitch > self.pitch_min:
            # the pitch keeps tau_a = tau_rated at constant speed: implicit function theorem
            return 0.0, -dtau_dv / dtau_db
        if region == "3":
            # speed keeps tau_a = tau_rated at fine pitch
            return -dtau_dv / dtau_dw, 0.0
        if region == "1.5":
            h = _H_WIND
            up = self._below_rated_pitch(v + h, omega)
            dn = self._below_rated_pitch(v - h, omega)
            return 0.0, (up - dn) / (2 * h)
        return 0.0, 0.0

    def table(self, wind_speeds: np.ndarray, include_rated: bool = True) -> list[OperatingPoint]:
        """Operating points at ``wind_speeds`` (and at the rated wind speed), sorted."""
        v = [float(x) for x in np.asarray(wind_speeds, float)]
        if include_rated:
            vr = self.rated_wind_speed
            if all(abs(x - vr) > 1e-6 for x in v):
                v.append(vr)
        return [self.operating_point(x) for x in sorted(v)]


# column name -> (attribute, factor) of the operating-point table; units in the names
_COLUMNS = {
    "wind_speed": ("wind_speed", 1.0),
    "region": ("region", None),
    "rotor_speed_rpm": ("rotor_speed", 30.0 / np.pi),
    "pitch_deg": ("pitch", 180.0 / np.pi),
    "tsr": ("tsr", 1.0),
    "aero_power_kw": ("aero_power", 1e-3),
    "electrical_power_kw": ("electrical_power", 1e-3),
    "aero_torque_knm": ("aero_torque", 1e-3),
    "generator_torque_knm": ("generator_torque", 1e-3),
    "thrust_kn": ("thrust", 1e-3),
    "cp": ("cp", 1.0),
    "ct": ("ct", 1.0),
    "dtau_domega_knm_s_per_rad": ("dtau_domega", 1e-3),
    "dtau_dbeta_knm_per_rad": ("dtau_dbeta", 1e-3),
    "dtau_dv_knm_s_per_m": ("dtau_dv", 1e-3),
    "dthrust_domega_kn_s_per_rad": ("dthrust_domega", 1e-3),
    "dthrust_dbeta_kn_per_rad": ("dthrust_dbeta", 1e-3),
    "dthrust_dv_kn_s_per_m": ("dthrust_dv", 1e-3),
    "dtau_dv_closed_loop_knm_s_per_m": ("dtau_dv_closed_loop", 1e-3),
    "dthrust_dv_closed_loop_kn_s_per_m": ("dthrust_dv_closed_loop", 1e-3),
    "domega_dv_rad_per_m": ("domega_dv", 1.0),
    "dbeta_dv_rad_s_per_m": ("dbeta_dv", 1.0),
}


def operating_point_columns(points: list[OperatingPoint]) -> dict[str, list]:
    """The operating points as named columns with the units the names carry."""
    out: dict[str, list] = {}
    for name, (attr, factor) in _COLUMNS.items():
        values = [getattr(p, attr) for p in points]
        out[name] = values if factor is None else [float(v) * factor for v in values]
    return out
