"""A Gymnasium environment around the step API (``pip install fowtsim[gym]``)::

    from fowtsim.cases.gym_env import FloatingTurbineEnv
    env = FloatingTurbineEnv("examples/floating/table5_regular_12mps_modified.yaml")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Action: collective blade pitch [rad] and generator torque [N m] held for ``control_every``
steps of the case (within the turbine's pitch range and up to its maximum torque).
Observation (float32): platform surge [m], heave [m], pitch [rad], their rates [m/s, rad/s],
rotor speed [rad/s], the controller's wind signal [m/s] and the hub fore-aft velocity
[m/s]. Reward per action: -((Omega - Omega_rated) / Omega_rated)^2 - (pitch rate [deg/s])^2
(rotor-speed regulation and platform-pitch damping, the two aims of the paper's modified
strategy). The episode is truncated at the case's duration and terminated if the run goes
unstable. The case's own controller is not used.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as exc:  # pragma: no cover - exercised without the extra only
    from fowtsim.errors import DependencyError

    raise DependencyError("the Gymnasium environment needs gymnasium: run `pip install fowtsim[gym]`") from exc

from fowtsim.cases.schema import load_case
from fowtsim.cases.simulation import Simulation
from fowtsim.sim.platform import SimulationUnstable

_OBSERVED = ("surge", "heave", "pitch", "surge_rate", "heave_rate", "pitch_rate", "rotor_speed", "wind_signal",
             "hub_velocity")


class FloatingTurbineEnv(gymnasium.Env):
    """Pitch and torque of a floating-turbine case as a reinforcement-learning task."""

    metadata = {"render_modes": []}

    def __init__(self, case, control_every: int = 10):
        if isinstance(case, (str, Path)):
            self._source = Path(case)
            case = load_case(case)
        else:
            self._source = None
        if int(control_every) < 1:
            raise ValueError(f"control_every must be >= 1, got {control_every}")
        self.case, self.control_every = case, int(control_every)
        self._sim: Simulation | None = None
        self._open()
        lim = self._sim._sim.turbine.limits
        self.rated_speed = float(lim.rated_rotor_speed)
        self.action_space = spaces.Box(low=np.array([lim.min_pitch, 0.0], np.float32),
                                       high=np.array([lim.max_pitch, lim.max_generator_torque], np.float32),
                                       dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(len(_OBSERVED),), dtype=np.float32)

    def _open(self) -> None:
        if self._sim is not None:
            self._sim.close()
        self._sim = Simulation(self.case, self._source)

    def _observation(self) -> np.ndarray:
        y, ch = self._sim.state, self._sim.channels
        signal = ch["Wind1VelX"] if self._sim._sim.wind_signal == "hub" else ch["RAwind"]
        return np.array([y[0], y[2], y[4], y[6], y[8], y[10], y[12], signal, ch["HubTVxi"]], np.float32)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)  # the case's own seeds make every episode the same sea and wind
        self._open()
        return self._observation(), {"time": self._sim.time}

    def step(self, action):
        pitch, torque = (float(a) for a in np.clip(action, self.action_space.low, self.action_space.high))
        terminated = False
        for _ in range(self.control_every):
            if self._sim.finished:
                break
            self._sim.command(pitch=pitch, torque=torque)
            try:
                self._sim.step()
            except SimulationUnstable:
                terminated = True
                break
        obs = self._observation()
        speed_error = (float(obs[6]) - self.rated_speed) / self.rated_speed
        reward = -(speed_error**2) - float(np.rad2deg(obs[5])) ** 2
        if terminated or not np.all(np.isfinite(obs)):
            return np.nan_to_num(obs), -1e3, True, False, {"time": self._sim.time}
        return obs, float(reward), False, self._sim.finished, {"time": self._sim.time}

    def close(self) -> None:
        if self._sim is not None:
            self._sim.close()
            self._sim = None
