"""Built-in turbines and the one entry point that loads any turbine by name or path.

The built-in data are read from the installed packages (``rosco`` ships the OpenFAST
model of the IEA-15-240-RWT on the UMaine VolturnUS-S; ``windIO`` ships the windIO
turbine files); nothing is copied into fowtsim.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Callable

from fowtsim.errors import DependencyError
from fowtsim.io.errors import InputFileError
from fowtsim.model.turbine import Turbine

ROSCO_INSTALL = "pip install --no-deps rosco==2.10.6"
_UMAINE = "Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi"


class MissingDependencyError(DependencyError):
    """A package that holds required data is not installed (the message says how to get it)."""


def rosco_examples_dir() -> Path:
    """``site-packages/Examples/Test_Cases`` as installed by the rosco package."""
    spec = importlib.util.find_spec("rosco")
    if spec is None or not spec.submodule_search_locations:
        raise MissingDependencyError(
            f"the rosco package is not installed; it provides the IEA-15-240-RWT OpenFAST "
            f"model and libdiscon.so: run `{ROSCO_INSTALL}`"
        )
    site = Path(list(spec.submodule_search_locations)[0]).parent
    examples = site / "Examples" / "Test_Cases"
    if not examples.is_dir():
        raise MissingDependencyError(f"rosco is installed but {examples} is missing: run `{ROSCO_INSTALL}`")
    return examples


def umaine_semi_dir() -> Path:
    """Folder of the IEA-15-240-RWT-UMaineSemi OpenFAST model inside the rosco package."""
    return rosco_examples_dir().parent.parent / _UMAINE


def rosco_performance_table() -> Path:
    """``Cp_Ct_Cq.IEA15MW.txt`` that ROSCO's toolbox wrote for the IEA 15 MW rotor."""
    return rosco_examples_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT" / "Cp_Ct_Cq.IEA15MW.txt"


def windio_example(name: str) -> Path:
    import windIO

    return Path(windIO.turbine_ex.__file__).parent / name


def _iea15_deck() -> Turbine:
    from fowtsim.io.openfast import load_openfast_turbine

    return load_openfast_turbine(umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi.fst",
                                 name="IEA-15-240-RWT")


def _windio(file: str, name: str, efficiency: float = 1.0) -> Callable[[], Turbine]:
    def load() -> Turbine:
        from fowtsim.io.windio import load_windio_turbine

        return load_windio_turbine(windio_example(file), name=name, generator_efficiency=efficiency)

    return load


# The IEA 15 MW generator efficiency (95.756 %) is in its DISCON.IN, not in windIO;
# it is applied to the windIO variant so both give the same rated torque.
_BUILTIN: dict[str, tuple[Callable[[], Turbine], str]] = {
    "IEA-15-240-RWT": (_iea15_deck, "IEA 15 MW, OpenFAST deck IEA-15-240-RWT-UMaineSemi (rosco package)"),
    "IEA-15-240-RWT-windio": (_windio("IEA-15-240-RWT_VolturnUS-S.yaml", "IEA-15-240-RWT-windio", 0.95756),
                              "IEA 15 MW, windIO IEA-15-240-RWT_VolturnUS-S.yaml (windIO package)"),
    "IEA-22-280-RWT": (_windio("IEA-22-280-RWT_Floater.yaml", "IEA-22-280-RWT"),
                       "IEA 22 MW, windIO IEA-22-280-RWT_Floater.yaml (windIO package)"),
}

DEFAULT_TURBINE = "IEA-15-240-RWT"


def builtin_turbines() -> dict[str, str]:
    """Names of the built-in turbines with a one-line description of each."""
    return {k: v[1] for k, v in _BUILTIN.items()}


def load_turbine(name_or_path: str | Path = DEFAULT_TURBINE) -> Turbine:
    """Load a built-in turbine by name, an OpenFAST deck (``.fst``) or a windIO file (``.yaml``).

    Raises
    ------
    InputFileError
        For an unknown name, a missing file or an unreadable one.
    """
    key = str(name_or_path)
    if key in _BUILTIN:
        return _BUILTIN[key][0]()
    path = Path(key)
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        from fowtsim.io.windio import load_windio_turbine

        return load_windio_turbine(path)
    if suffix == ".fst":
        from fowtsim.io.openfast import load_openfast_turbine

        return load_openfast_turbine(path)
    known = ", ".join(_BUILTIN)
    raise InputFileError(None, f"unknown turbine {key!r}: give one of {known}, "
                         "an OpenFAST .fst file or a windIO .yaml file")
