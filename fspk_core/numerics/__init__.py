"""Numerics every layer uses: units (the one place units convert), function tables, integrators,
the fixed-point pool of Table A-1. Imports nothing of fspk but fspk_core.paths."""
