"""Rotor control (paper Section 2.3): the schedule and gains, the compiled controller
step, the named strategies and the controller interface."""
