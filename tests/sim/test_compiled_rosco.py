"""ROSCO called from the compiled floating loop is the same ROSCO as stepped from Python:
the same commands, to the last bit, on a short coupled case. Kind: regression of the
interface (the DISCON call through its address)."""

from __future__ import annotations

import numpy as np

from fowtsim.cases.floating_runs import build_floating
from fowtsim.cases.schema import parse_case
from fowtsim.sim.control import PythonStepped


def test_rosco_in_the_compiled_loop_matches_rosco_stepped_from_python():
    case = parse_case({"kind": "floating-turbine", "name": "rosco", "mass": "paper-table1", "duration": 60.0,
                       "dt": 0.05, "rotor": {"n_radial": 20, "n_azimuth": 12},
                       "waves": {"kind": "regular", "height": 5.0, "period": 10.0, "ramp": 20.0},
                       "wind": {"kind": "steady", "mean": 13.0}, "thrust_ramp": 20.0,
                       "control": {"strategy": "rosco", "wind_signal": "hub"}}, "case.yaml")
    runs = []
    for stepped in (False, True):
        sim, op = build_floating(case)
        rosco = sim.controller
        if stepped:
            sim.controller = PythonStepped(rosco)
        runs.append(sim.run(op.rotor_speed, op.pitch, op.generator_torque))
        rosco.close()
    compiled, python = runs
    for name in ("BldPitch1", "GenTq", "RotSpeed", "PtfmPitch", "PtfmSurge"):
        assert np.array_equal(compiled[name].values, python[name].values), name
    # ROSCO really acts: it pitches through the regular-wave motion above rated
    late = compiled.sel(time=slice(30, None))
    assert float(late.BldPitch1.std()) > 0.05 and float(late.BldPitch1.mean()) > 5.0
    assert np.isnan(compiled.WindOp.values).all()  # ROSCO reports no operating-point wind
