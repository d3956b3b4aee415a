"""MoorDyn (dynamic lumped-mass lines, the moordyn package) against the quasi-static
model: the static offset under a constant horizontal force, and a coupled run."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.mooring.moordyn_bridge import MoorDynMooring
from fowtsim.sim.drivers import simulate_platform, static_equilibrium
from fowtsim.sim.platform import PlatformModel
from fowtsim.waves import WaveRealisation

pytest.importorskip("moordyn")


def test_static_offset_under_a_horizontal_force_agrees_with_quasi_static(volturn):
    force = 2.0e6  # about the rated thrust
    model = PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.1, duration=1.0)
    q0 = static_equilibrium(model)
    q_qs = static_equilibrium(model, np.array([force, 0, 0, 0, 0, 0]))

    def moordyn_surge_force(surge):
        q = q_qs.copy()
        q[0] = surge
        with MoorDynMooring(volturn.mooring) as md:
            return md.initialise(q)[0]

    # secant on MoorDyn's settled (dynamic-relaxation) surge force, from the QS answer
    x0, x1 = q_qs[0], q_qs[0] * 1.02
    # residual: the surge balance with MoorDyn's lines in place of the quasi-static ones
    # (hydrostatics have no surge restoring, so the lines alone balance the force)
    f0 = moordyn_surge_force(x0) + force
    for _ in range(4):
        f1 = moordyn_surge_force(x1) + force
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
        if abs(f1) < 1e3:
            break
    offset_md = x1 - q0[0]
    offset_qs = q_qs[0] - q0[0]
    assert offset_qs > 5.0
    assert offset_md == pytest.approx(offset_qs, rel=0.04)


def test_coupled_moordyn_run_matches_quasi_static_wave_response(volturn):
    waves = WaveRealisation.regular(4.0, 10.0, depth=volturn.water_depth)
    out = {}
    for mooring in ("quasi-static", "moordyn"):
        model = PlatformModel.build(volturn, waves, dt=0.05, duration=80.0, mooring_model=mooring,
                                    wave_ramp=20.0)
        out[mooring] = simulate_platform(model)
    for name in ("PtfmHeave", "PtfmPitch"):
        qs = out["quasi-static"][name].sel(time=slice(40, None)).values
        md = out["moordyn"][name].sel(time=slice(40, None)).values
        assert np.ptp(md) == pytest.approx(np.ptp(qs), rel=0.05), name
    tension = out["moordyn"].FairTen1.values
    assert np.all(np.isfinite(tension)) and 2000 < tension.mean() < 2800
