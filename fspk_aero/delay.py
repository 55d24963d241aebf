"""Transport delay of the flow from the wing to the tails (Delta T_H (6.5.5), Delta T_V
(6.6.4)): a ring of past frame values read with linear interpolation between frames.

The ring is the model's state (DelayLine: its rows and head, a plain float64 array and an
int the aero kernel takes); the kernel writes a frame's value (`store`) and reads the value
a delay ago (`value_at`) member by member with the compiled functions below.
"""
from __future__ import annotations

import math

import numpy as np

from fspk_core.numerics.compiled import clamp, compiled


class DelayLine:
    def __init__(self, dt: float, max_delay_s: float, n: int):
        self.dt = dt
        self.size = int(np.ceil(max_delay_s / dt)) + 2
        # a ring: the value j frames older than the newest is row (head + j) % size; a push
        # moves head back one row (np.roll copied the whole ring every frame). Every row is
        # the first value stored (`store` with fill: the kernel's first frame of the line)
        self.buf = np.zeros((self.size, n))
        self.head = 0

    def advance(self):
        """A push's move of the head: the row the kernel then stores the newest value in."""
        self.head = (self.head - 1) % self.size

    def as_if_changing(self, rate):
        """The past values moved along a steady ramp of `rate` per second (per aircraft):
        the history a value changing at that rate leaves, up to the frame the next push is
        for (the newest value held is one frame older than that)."""
        age = (np.arange(self.size) - self.head) % self.size + 1.0
        self.buf = self.buf - (age * self.dt)[:, None] * np.asarray(rate, dtype=float)[None, :]


@compiled
def store(buf, head, i, value, fill):
    """Member i's newest value into row head; fill: into every row (a line started at it,
    a steady history)."""
    if fill:
        for row in range(buf.shape[0]):
            buf[row, i] = value
    else:
        buf[head, i] = value


@compiled
def value_at(buf, head, dt, i, delay_s):
    """Member i's value delay_s ago, clamped to what the ring holds."""
    size = buf.shape[0]
    lag = delay_s / dt
    # a diverged member (NaN) reads the newest value rather than no row at all
    lag = clamp(0.0 if math.isnan(lag) else lag, 0.0, size - 1.001)     # inf clamped
    j = int(math.floor(lag))
    w = lag - j
    return (1 - w) * buf[(head + j) % size, i] + w * buf[(head + j + 1) % size, i]
