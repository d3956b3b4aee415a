"""The turbine structure: rigid-body load channels (tower, yaw bearing, shaft) and fatigue."""
