"""One error family: every error fowtsim raises on purpose is a FowtsimError of one of
four branches, and keeps the builtin it specialises. Kind: regression."""

from __future__ import annotations

import pytest

from fowtsim.control.schedule import ControlError
from fowtsim.errors import DependencyError, FowtsimError, InputError, ModelError, SimulationError
from fowtsim.io.errors import InputFileError
from fowtsim.io.turbines import MissingDependencyError
from fowtsim.model.rotor import ModelError as RotorModelError
from fowtsim.sim.platform import SimulationUnstable
from fowtsim.waves.realisation import WaveInputError
from fowtsim.wind.field import WindFieldError


@pytest.mark.parametrize("cls, branch, builtin", [
    (InputFileError, InputError, ValueError),
    (RotorModelError, ModelError, ValueError),
    (ControlError, ModelError, ValueError),
    (WaveInputError, ModelError, ValueError),
    (WindFieldError, ModelError, ValueError),
    (SimulationUnstable, SimulationError, RuntimeError),
    (MissingDependencyError, DependencyError, RuntimeError),
])
def test_every_error_is_in_the_family(cls, branch, builtin):
    assert issubclass(cls, branch) and issubclass(cls, FowtsimError) and issubclass(cls, builtin)


def test_a_model_that_cannot_work_is_a_model_error(volturn):
    from fowtsim.sim.platform import PlatformModel
    from fowtsim.waves.realisation import WaveRealisation

    with pytest.raises(ModelError, match="drag model must be one of"):
        PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.1, duration=1.0, drag_model="cfd")
