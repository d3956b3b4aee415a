"""Wind inflow: full-field wind on a y-z grid in time, steady and sheared fields, and the
hub-height and rotor-disk-averaged wind of the paper (Section 2.4, Eqs. 32-33)."""
