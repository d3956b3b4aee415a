"""Mooring: the compiled elastic catenary, the quasi-static line system and the bridge
to the dynamic lumped-mass MoorDyn."""
