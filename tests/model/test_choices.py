"""One registry per model family (fowtsim.model.choices): the implementations, the case
schema and the command line all offer exactly its names. Kind: regression."""

from __future__ import annotations

from fowtsim.cases.schema import Control, Hydro, Mooring, Waves, Wind
from fowtsim.cli import main
from fowtsim.control.strategies import STRATEGIES
from fowtsim.model import choices


def _enum(model, field):
    schema = model.model_json_schema(by_alias=True)["properties"][field]
    return tuple(schema["enum"])


def test_the_schema_and_the_implementations_offer_the_registry():
    assert tuple(STRATEGIES) == choices.PAPER_STRATEGIES
    assert _enum(Control, "strategy") == choices.CONTROL_STRATEGIES
    assert _enum(Control, "wind_signal") == choices.WIND_SIGNALS
    assert _enum(Hydro, "drag") == choices.DRAG_MODELS and _enum(Hydro, "database") == choices.HYDRO_DATABASES
    assert _enum(Mooring, "model") == choices.MOORING_MODELS
    assert _enum(Waves, "kind") == choices.WAVE_KINDS
    assert _enum(Wind, "kind") == choices.WIND_KINDS and _enum(Wind, "class") == tuple(choices.TURBULENCE_CLASSES)


def test_the_command_line_offers_the_registry():
    decay = {p.name: p for p in main.commands["decay"].params}
    assert tuple(decay["drag_model"].type.choices) == choices.DRAG_MODELS
    assert tuple(decay["mooring_model"].type.choices) == choices.MOORING_MODELS
    assert tuple(decay["mass_preset"].type.choices) == choices.MASS_PRESETS
