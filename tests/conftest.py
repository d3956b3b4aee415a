"""Shared fixtures: the built-in turbines are loaded once per test session."""

from __future__ import annotations

import pytest

from fowtsim.io.turbines import load_turbine, rosco_performance_table


@pytest.fixture(scope="session")
def iea15():
    return load_turbine("IEA-15-240-RWT")


@pytest.fixture(scope="session")
def iea15_windio():
    return load_turbine("IEA-15-240-RWT-windio")


@pytest.fixture(scope="session")
def rosco_table():
    from fowtsim.io.rosco_tables import read_rotor_performance

    return read_rotor_performance(rosco_performance_table())


@pytest.fixture(scope="session")
def volturn():
    from fowtsim.io.platforms import load_platform

    return load_platform("VolturnUS-S")
