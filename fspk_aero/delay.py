"""Transport delay of the flow from the wing to the tails (Delta T_H (6.5.5), Delta T_V
(6.6.4)): a ring of past frame values read with linear interpolation between frames."""
from __future__ import annotations

import numpy as np
from fspk_core.numerics.limits import clamp


class DelayLine:
    def __init__(self, dt: float, max_delay_s: float, initial):
        self.dt = dt
        self.size = int(np.ceil(max_delay_s / dt)) + 2
        initial = np.asarray(initial, dtype=float)
        self.buf = np.repeat(initial[None], self.size, axis=0)   # buf[0] = newest
        self.n = initial.shape

    def push(self, value):
        self.buf = np.roll(self.buf, 1, axis=0)
        self.buf[0] = value

    def as_if_changing(self, rate):
        """The past values moved along a steady ramp of `rate` per second (per aircraft):
        the history a value changing at that rate leaves, up to the frame the next push is
        for (the newest value held is one frame older than that)."""
        ages = (np.arange(self.size) + 1.0)[:, None] * self.dt
        self.buf = self.buf - ages * np.asarray(rate, dtype=float)[None, :]

    def at(self, delay_s):
        """The value delay_s ago (per aircraft), clamped to what the ring holds."""
        # a diverged batch member (NaN) reads the newest value rather than no index at all
        lag = clamp(np.nan_to_num(np.asarray(delay_s, dtype=float) / self.dt), 0.0,
                    self.size - 1.001)
        i = np.floor(lag).astype(int)
        w = lag - i
        cols = np.arange(self.buf.shape[1])
        return (1 - w) * self.buf[i, cols] + w * self.buf[i + 1, cols]
