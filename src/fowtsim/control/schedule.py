"""The controller schedule (paper Section 2.3, Eqs. 9-31): steady operating points over
the wind speed, the PI gains of the pitch and torque loops from omega_des and zeta_des,
and the platform-motion feedback gains k_beta (Eq. 29) and k_tau (Eq. 31).

Gains, from the linearised rotor (Eq. 11): A = (dtau/dOmega)/I_r, B_beta =
(dtau/dbeta)/I_r, B_tau = -1/I_r;
pitch (above rated): k_p = -(2 zeta omega + A)/B_beta, k_i = -omega^2/B_beta (Eqs. 16-17);
torque (below rated): k_p = -(2 zeta omega + A)/B_tau, k_i = -omega^2/B_tau (Eqs. 19-20).
Near rated, dtau/dbeta -> 0 makes the pitch gains blow up; as the paper does, they are
replaced there by a straight line fitted to the gains a little further above rated
(by default: fitted over V_rated + 2..6 m/s, used below V_rated + 2 m/s).
k_beta is 0 below rated and Eq. (29) above. Eq. (29) is singular just above rated (at
fine pitch dtau/dbeta -> 0, so the schedule's dbeta/dV and with it dF/dV blow up), so it
is bounded by ``k_beta_max`` (default: the paper's constant k_beta, 3.54 deg/(m/s), which
Eq. 29 reaches about 0.35 m/s above rated for the IEA 15 MW); over V_rated .. V_rated +
1 m/s the gain follows a 10th-order polynomial fitted to 0 below rated and to the bounded
Eq. (29) above (over V_rated - 1 .. V_rated + 1.5 m/s), so it has no jump (Fig. 12; the
paper names the polynomial order, not its construction). The gain thus reaches Eq. (29)
within a few tenths of a m/s above rated and C_aero (Eq. 28) stays near zero from there
on: a turbulent wind keeps the operating point in this band much of the time. k_tau
follows Eq. (31) with this k_beta. The polynomial needs the operating points a few
hundredths of a m/s apart near rated (``control_schedule`` adds them); with a coarser
table the bounded Eq. (29) is used as it is.

The linearised form of the modified strategy (the default, see
:mod:`fowtsim.control.strategies`) uses the first-order sum of the relative-wind schedule
and Eqs. (29, 31) instead: with dOmega/dV = 0 above rated, Eq. (29) is
k_beta = dbeta_ss/dV + (dF/dV)_open / (dF/dbeta), and the schedule's own response to the
hub velocity, -dbeta_ss/dV x_hub, cancels its first term, so the net pitch answer to the
hub velocity is the thrust-neutral gain ``k_beta_linear`` = (dF/dV)/(dF/dbeta) (partial
derivatives at constant speed and pitch; finite at rated, -1.8 .. -1.0 deg/(m/s) for the
IEA 15 MW). The torque gain that keeps the aerodynamic torque balanced (Eq. 30 = 0) is then
``k_tau_linear`` = -dtau/dV + k_beta_linear dtau/dbeta, which above rated equals Eq. (31)
with the unbounded Eq. (29) and below rated is -dtau/dV at fixed pitch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fowtsim.model.rotor import ModelError
from fowtsim.model.turbine import Turbine

DEFAULT_PITCH_TUNING = (0.04, 1.0)    # omega_des [rad/s], zeta_des [-] (paper Section 3)
DEFAULT_TORQUE_TUNING = (0.08, 1.0)
DEFAULT_NEAR_RATED_FIT = (2.0, 6.0)  # m/s above rated: the pitch gains' line fitted over this band
CONSTANT_K_BETA = np.deg2rad(3.54)    # rad/(m/s), the paper's constant k_beta (Table 3)


class ControlError(ModelError):
    """Controller parameters that cannot work (names the parameter)."""


@dataclass(frozen=True, eq=False)
class ControlSchedule:
    """Tables over the wind speed (the operating-point signal) for the controller.

    Built by :meth:`from_points` from steady operating points, i.e. objects with the
    attributes of :class:`fowtsim.aero.operating_points.OperatingPoint` (the aero layer
    computes them; control does not import it).
    """

    wind_speed: np.ndarray
    rotor_speed: np.ndarray
    pitch: np.ndarray
    generator_torque: np.ndarray
    above_rated: np.ndarray
    pitch_kp: np.ndarray
    pitch_ki: np.ndarray
    torque_kp: np.ndarray
    torque_ki: np.ndarray
    k_beta_eq29: np.ndarray
    k_beta: np.ndarray
    k_tau: np.ndarray
    k_beta_linear: np.ndarray
    k_tau_linear: np.ndarray
    rated_wind_speed: float
    rotor_inertia: float
    pitch_tuning: tuple[float, float]
    torque_tuning: tuple[float, float]

    @staticmethod
    def from_points(turbine: Turbine, points: list, rated_wind_speed: float, *,
                    pitch_tuning=DEFAULT_PITCH_TUNING, torque_tuning=DEFAULT_TORQUE_TUNING,
                    near_rated_fit: tuple[float, float] = DEFAULT_NEAR_RATED_FIT,
                    transition: tuple[float, float] = (1.0, 1.0),
                    k_beta_max: float = CONSTANT_K_BETA) -> ControlSchedule:
        """``transition`` = (fit support below rated, width of the polynomial band above
        rated) [m/s]; ``k_beta_max`` [rad/(m/s)] bounds Eq. (29) near its singularity."""
        if not k_beta_max > 0:
            raise ControlError(f"k_beta_max must be positive, got {k_beta_max}")
        for name, (w, z) in (("pitch", pitch_tuning), ("torque", torque_tuning)):
            if not w > 0:
                raise ControlError(f"{name} omega_des must be positive, got {w}")
            if not z > 0:
                raise ControlError(f"{name} zeta_des must be positive, got {z}")
        v = np.array([p.wind_speed for p in points])
        if np.any(np.diff(v) <= 0):
            raise ControlError("operating points must have increasing wind speeds")
        inertia = turbine.rotor_inertia
        a = np.array([p.dtau_domega for p in points]) / inertia
        b_beta = np.array([p.dtau_dbeta for p in points]) / inertia
        above = v > rated_wind_speed + 1e-9
        w_b, z_b = pitch_tuning
        with np.errstate(divide="ignore", invalid="ignore"):
            kp_b = np.where(above, -(2 * z_b * w_b + a) / b_beta, 0.0)
            ki_b = np.where(above, -w_b**2 / b_beta, 0.0)
        lo, hi = rated_wind_speed + near_rated_fit[0], rated_wind_speed + near_rated_fit[1]
        fit = above & (v >= lo) & (v <= hi)
        near = above & (v < lo)
        if near.any() and fit.sum() < 2:
            # the line would be needed and cannot be made: the gains must not silently stay Eq. (16)'s
            raise ControlError(
                f"the pitch gains' near-rated fit band, {near_rated_fit[0]:g} to {near_rated_fit[1]:g} m/s above "
                f"rated (control.parameters gain_fit_low, gain_fit_high), holds {int(fit.sum())} point(s) of the "
                f"schedule; at least 2 are needed, within the {v[above].max() - rated_wind_speed:.2f} m/s above "
                f"rated that the schedule covers")
        if fit.sum() >= 2:
            for k in (kp_b, ki_b):
                line = np.polyfit(v[fit], k[fit], 1)
                k[near] = np.polyval(line, v[near])
        w_t, z_t = torque_tuning
        b_tau = -1.0 / inertia
        kp_t = np.where(~above, -(2 * z_t * w_t + a) / b_tau, 0.0)
        ki_t = np.where(~above, -w_t**2 / b_tau, 0.0)

        dthr_cl = np.array([p.dthrust_dv_closed_loop for p in points])
        dthr_db = np.array([p.dthrust_dbeta for p in points])
        dtau_cl = np.array([p.dtau_dv_closed_loop for p in points])
        dtau_db = np.array([p.dtau_dbeta for p in points])
        k_beta_eq29 = np.where(above, dthr_cl / dthr_db, 0.0)
        target = np.where(above, np.clip(k_beta_eq29, 0.0, k_beta_max), 0.0)
        k_beta = target.copy()
        below, width = transition
        x = (v - rated_wind_speed) / width
        support = (v >= rated_wind_speed - below) & (v <= rated_wind_speed + 1.5 * width)
        band = above & (v < rated_wind_speed + width)
        if band.any() and support.sum() > 20:
            poly = np.polyfit(x[support], target[support], 10)
            k_beta[band] = np.clip(np.polyval(poly, x[band]), 0.0, k_beta_max)
        k_tau = -dtau_cl + k_beta * dtau_db
        dthr_dv = np.array([p.dthrust_dv for p in points])
        dtau_dv = np.array([p.dtau_dv for p in points])
        k_beta_linear = np.where(above, dthr_dv / dthr_db, 0.0)
        k_tau_linear = -dtau_dv + k_beta_linear * dtau_db
        return ControlSchedule(
            wind_speed=v, rotor_speed=np.array([p.rotor_speed for p in points]),
            pitch=np.array([p.pitch for p in points]),
            generator_torque=np.array([p.generator_torque for p in points]),
            above_rated=above, pitch_kp=kp_b, pitch_ki=ki_b, torque_kp=kp_t, torque_ki=ki_t,
            k_beta_eq29=k_beta_eq29, k_beta=k_beta, k_tau=k_tau,
            k_beta_linear=k_beta_linear, k_tau_linear=k_tau_linear,
            rated_wind_speed=float(rated_wind_speed), rotor_inertia=float(inertia),
            pitch_tuning=tuple(pitch_tuning), torque_tuning=tuple(torque_tuning))

    def columns(self) -> dict[str, np.ndarray]:
        """The gain table with units in the names (for CSV output and Fig. 12)."""
        deg = np.rad2deg(1.0)
        return {
            "wind_speed": self.wind_speed, "rotor_speed_rpm": self.rotor_speed * 30 / np.pi,
            "pitch_deg": self.pitch * deg, "generator_torque_knm": self.generator_torque / 1e3,
            "pitch_kp_s": self.pitch_kp, "pitch_ki": self.pitch_ki,
            "torque_kp_nm_s": self.torque_kp, "torque_ki_nm": self.torque_ki,
            "k_beta_eq29_deg_s_per_m": self.k_beta_eq29 * deg, "k_beta_deg_s_per_m": self.k_beta * deg,
            "k_tau_nm_s_per_m": self.k_tau,
            "k_beta_linear_deg_s_per_m": self.k_beta_linear * deg,
            "k_tau_linear_nm_s_per_m": self.k_tau_linear,
        }
