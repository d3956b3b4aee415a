"""Figures. matplotlib is imported here only, lazily, with the Agg backend."""
