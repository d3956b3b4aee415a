"""Hydrodynamics (paper Eq. 2): hydrostatics and weight, Cummins radiation memory,
excitation at the instantaneous position, Morison drag; Capytaine bridge."""
