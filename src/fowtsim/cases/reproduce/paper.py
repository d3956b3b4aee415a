"""The paper's printed values and conditions (Zhang, Stansby, Apsley & Mullings), the
numbers ``fowtsim reproduce`` puts beside its own. Each constant names where it is printed."""

from __future__ import annotations

# Section 4.1.1 (text): rated wind speed, rated and minimum rotor speed, the optimal TSR of Region 2
RATED_WIND_SPEED = 10.59  # m/s
RATED_ROTOR_SPEED = 7.56  # rpm
MIN_ROTOR_SPEED = 5.0  # rpm
OPTIMAL_TSR = 9.0

# Table 2: mean hub-height wind speed [m/s] -> turbulence intensity of the bottom-fixed runs
TABLE2 = {5.0: 0.20, 8.0: 0.15, 10.0: 0.15, 12.0: 0.15, 15.0: 0.10, 20.0: 0.10}

# Section 4.2 (text, Table 3): the constant k_beta [deg/(m/s)]
CONSTANT_K_BETA = 3.54

# Table 4 (DLC 1.6, after Allen et al. 2020): mean wind [m/s] -> (Hs [m], Tp [s]); JONSWAP gamma 2.75
TABLE4 = {8.0: (8.0, 12.7), 10.0: (8.1, 12.8), 12.0: (8.5, 13.1), 14.0: (8.5, 13.1), 16.0: (9.8, 14.1),
          18.0: (9.8, 14.1), 20.0: (9.8, 14.1)}
JONSWAP_GAMMA = 2.75

# Tables 5 and 6: strategy -> (platform pitch max [deg], std [deg], rotor speed max [rpm], std [rpm])
TABLE5 = {"conventional": (9.8145, 3.2797, 8.5914, 0.6290),
          "detuned": (5.7532, 0.5251, 7.7520, 0.0912),
          "detuned_w0.04": (5.2048, 0.4560, 7.6975, 0.0972),
          "modified": (5.0561, 0.4771, 7.5995, 0.0241)}
TABLE6 = {"conventional": (11.1719, 3.0891, 9.2586, 0.6895),
          "detuned": (9.0971, 2.1834, 8.6931, 0.4923),
          "detuned_w0.04": (7.8546, 1.2091, 8.7469, 0.3749),
          "modified": (7.2477, 0.9530, 8.4408, 0.3172)}
TABLE_STRATEGIES = {"conventional": "conventional baseline (omega_des 0.3)",
                    "detuned": "detuning (omega_des 0.2)",
                    "detuned_w0.04": "detuning (omega_des 0.04)",
                    "modified": "present modified"}

# Section 4.2.2.1 (Figs. 19-21): regular waves H 5 m, T 10 s; the baseline unstable from 11 to 14 m/s
REGULAR_WAVE_WINDS = (8.0, 10.0, 11.0, 12.0, 13.0, 14.0, 16.0, 18.0)
BASELINE_UNSTABLE = (11.0, 12.0, 13.0, 14.0)

# Section 4.2.2.2 (Fig. 25): the overspeed threshold; constant k_beta above it for u_hub > 16 m/s
OVERSPEED_THRESHOLD = 0.20

# Section 4.2.3 (Fig. 29, abstract): turbulence against steady wind, the modified strategy
TURBULENT_MAX_ROTOR_INCREASE = (0.079, 0.237)  # the maximum rotor speed raised by 7.9-23.7 %
TURBULENT_ROTOR_STD_RATIO = (6.8, 16.2)  # the rotor-speed std 6.8 to 16.2 times the steady wind's
