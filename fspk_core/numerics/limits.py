"""Limiters of the models (the report's LIMIT blocks).

`clamp` is np.clip's value — NaN stays NaN; only a zero's sign can differ (clamp(-0.0, 0, 1)
is +0.0) — at under half its cost on the one-element arrays a single aircraft computes with
(np.clip dispatches through three Python layers: 1.8 us a call against 0.8 us, and a frame
limits some 130 values; docs/performance.md).
"""
from __future__ import annotations

import numpy as np


def clamp(x, lo, hi):
    """x limited to [lo, hi], element-wise (lo, hi broadcast)."""
    return np.minimum(np.maximum(x, lo), hi)
