"""Waves: JONSWAP spectra, seeded realisations (regular and irregular), linear
kinematics and finite-depth dispersion."""

from fowtsim.waves.realisation import WaveInputError, WaveRealisation, jonswap, wave_number

__all__ = ["WaveInputError", "WaveRealisation", "jonswap", "wave_number"]
