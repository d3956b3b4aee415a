"""The coupling: state layout, integrators, the compiled time loops and the drivers
(simulate, free decay). Composes the physics packages; nothing below imports it."""
