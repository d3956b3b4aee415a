"""The Gymnasium environment passes Gymnasium's own environment checker, and a constant
action near the steady operating point keeps the turbine running. Kind: interface."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.cases.schema import parse_case

gymnasium = pytest.importorskip("gymnasium")

CASE = {"kind": "floating-turbine", "name": "gym", "mass": "paper-table1", "duration": 20.0, "dt": 0.1,
        "rotor": {"n_radial": 10, "n_azimuth": 8}, "waves": {"kind": "regular", "height": 2.0, "period": 10.0},
        "wind": {"kind": "steady", "mean": 13.0}, "control": {"strategy": "modified"}}


def test_environment_passes_gymnasiums_checker():
    from gymnasium.utils.env_checker import check_env

    from fowtsim.cases.gym_env import FloatingTurbineEnv

    env = FloatingTurbineEnv(parse_case(CASE, "case.yaml"), control_every=20)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=1)
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    steps, truncated = 0, False
    while not truncated:
        obs, reward, terminated, truncated, info = env.step(np.array([np.deg2rad(8.0), 19.7e6], np.float32))
        assert not terminated and np.isfinite(reward)
        steps += 1
    assert steps == 10 and info["time"] == pytest.approx(20.0)
    assert 0.5 < obs[6] < 1.0  # rotor speed [rad/s] near rated (0.79)
    env.close()
