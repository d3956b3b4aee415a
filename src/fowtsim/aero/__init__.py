"""Rotor aerodynamics: polar tables, the compiled BEMT sector kernel, the rotor disk and
steady-state performance (paper Section 2.2, Eqs. 3-8, and Section 4.1.1)."""
