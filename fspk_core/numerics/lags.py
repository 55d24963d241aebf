"""LAG:1's gains for the kernels: 1 - exp(-dt / tau) of each first-order lag, with numpy's exp
(its bits, which the numpy models had; a kernel's libm exp differs from numpy's SVML in the
last place for ~5 % of arguments), worked out again only when dt or a time constant changes.
"""
from __future__ import annotations

import numpy as np


class LagGains:
    """The gains of lags with time constants `taus` [s] at a frame of dt [s], as an array."""

    def __init__(self):
        self._key = None
        self._gains = None

    def __call__(self, dt: float, taus) -> np.ndarray:
        key = (dt, tuple(taus))
        if key != self._key:
            self._gains = np.array([1.0 - np.exp(-dt / tau) for tau in key[1]])
            self._key = key
        return self._gains
