"""Adams-Bashforth 2, the report's integrator (AB2J / AB2K of Table 3.1(a)).

x_k = x_{k-1} + dt * (3/2 f_{k-1} - 1/2 f_{k-2}). With DRIVE = 0 (INIT) the state holds and
the history is cleared, so the first RUN step has no f_{k-2}: it is taken as Euler
(f_{k-2} = f_{k-1}), the usual start of a two-step method.
"""
from __future__ import annotations

import numpy as np


class AB2:
    """One AB2 integrator over an array state of any shape (batch axis first)."""

    def __init__(self):
        self.previous = None   # f_{k-2}

    def reset(self):
        self.previous = None

    def step(self, x, f, dt):
        f = np.asarray(f, dtype=float)
        prev = f if self.previous is None else self.previous
        self.previous = f
        return x + dt * (1.5 * f - 0.5 * prev)
