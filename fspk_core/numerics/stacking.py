"""Arrays put side by side, as np.stack does, at a fraction of its cost for the few-element
arrays one aircraft computes with (np.stack checks and reshapes each input: 5-9 us for six
one-element arrays against 1-2.5 us here; a frame stacks some 25 times).
"""
from __future__ import annotations

import numpy as np


def rows(arrays) -> np.ndarray:
    """np.stack(arrays) (axis 0): arrays of one shape as the rows of a new first axis."""
    return np.array(arrays)


def columns(arrays) -> np.ndarray:
    """np.stack(np.broadcast_arrays(*arrays), axis=-1): the arrays (broadcast to a common
    shape) as the columns of a new last axis."""
    shapes = [a.shape if a.__class__ is np.ndarray else np.shape(a) for a in arrays]
    shape = shapes[0]
    if shapes.count(shape) != len(shapes):
        shape = np.broadcast_shapes(*shapes)
    out = np.empty(shape + (len(arrays),), dtype=np.result_type(*arrays))
    for j, a in enumerate(arrays):
        out[..., j] = a
    return out
