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
        # a ring: the value j frames older than the newest is row (head + j) % size; a push
        # moves head back one row (np.roll copied the whole ring every frame)
        self.buf = np.repeat(initial[None], self.size, axis=0)
        self.head = 0
        self.n = initial.shape

    def push(self, value):
        self.head = (self.head - 1) % self.size
        self.buf[self.head] = value

    def as_if_changing(self, rate):
        """The past values moved along a steady ramp of `rate` per second (per aircraft):
        the history a value changing at that rate leaves, up to the frame the next push is
        for (the newest value held is one frame older than that)."""
        age = (np.arange(self.size) - self.head) % self.size + 1.0
        self.buf = self.buf - (age * self.dt)[:, None] * np.asarray(rate, dtype=float)[None, :]

    def at(self, delay_s):
        """The value delay_s ago (per aircraft), clamped to what the ring holds."""
        # a diverged batch member (NaN) reads the newest value rather than no index at all
        lag = np.asarray(delay_s, dtype=float) / self.dt
        lag = clamp(np.where(np.isnan(lag), 0.0, lag), 0.0, self.size - 1.001)   # inf clamped
        i = np.floor(lag).astype(int)
        w = lag - i
        cols = np.arange(self.buf.shape[1])
        newer, older = (self.head + i) % self.size, (self.head + i + 1) % self.size
        return (1 - w) * self.buf[newer, cols] + w * self.buf[older, cols]
