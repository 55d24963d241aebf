"""Function tables packed into arrays for compiled kernels (report §6, 3)): the lookup of
fspk_core.numerics.tables, the same bits, inside a kernel.

A pack holds some tables of an aircraft: their breakpoints and values concatenated, and per
table its number of axes, where its values and each axis's breakpoints start, each axis's
stride and unit factor. `lookupN(index, breakpoints, values, scales, t, x0, ..)` is table t's
value at a point in SI, for a table of N axes: a kernel knows its tables' axes (a dispatcher on
the pack's count of axes cost ~100 ns a lookup more, its calls not inlined: numba 0.68). The arithmetic is the point path's of tables._Grid: the
coordinate divided by its unit's factor, clamped to the breakpoints (Python's max/min, so a
zero keeps its sign as there), the cell by bisection, the fraction (x - lo) / (hi - lo), the
corners collapsed one axis at a time as v0 (1 - t) + v1 t, the result times the output unit's
factor. Dividing and multiplying by a factor of 1.0 changes no bits, so it is done always.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

import numba

from fspk_core.numerics.compiled import compiled, inlined

MAX_AXES = 4
# per table: axes, first value, then (first breakpoint, breakpoints, stride) per axis
AXES, VALUES, AXIS0 = 0, 1, 2
PER_AXIS = 3


class TablePack(NamedTuple):
    """Tables as arrays a kernel takes: `index` (tables, 2 + 3 x MAX_AXES) of int64,
    `breakpoints` and `values` (float64, concatenated), `scales` (tables, MAX_AXES + 1): each
    axis's unit factor and the output's."""
    index: np.ndarray
    breakpoints: np.ndarray
    values: np.ndarray
    scales: np.ndarray


def pack(tables) -> TablePack:
    """UnitTables (fspk_core.data.aircraft), in the order a kernel indexes them."""
    index = np.zeros((len(tables), AXIS0 + PER_AXIS * MAX_AXES), dtype=np.int64)
    scales = np.ones((len(tables), MAX_AXES + 1))
    bps, vals = [], []
    n_bp = n_val = 0
    for k, unit_table in enumerate(tables):
        table = unit_table.table
        if len(table.axes) > MAX_AXES:
            raise ValueError(f"table {table.name}: {len(table.axes)} axes, a kernel takes at "
                             f"most {MAX_AXES}")
        index[k, AXES] = len(table.axes)
        index[k, VALUES] = n_val
        strides = table._grid.strides
        for d, axis in enumerate(table.axes):
            col = AXIS0 + PER_AXIS * d
            index[k, col:col + PER_AXIS] = (n_bp, len(axis), strides[d])
            bps.append(axis)
            n_bp += len(axis)
        vals.append(table.values.ravel())
        n_val += table.values.size
        scales[k, :len(table.axes)] = unit_table.in_scale
        scales[k, MAX_AXES] = unit_table.out_scale
    return TablePack(index, np.concatenate(bps), np.concatenate(vals), scales)


# a pack's type, as a kernel declares it, and its arrays' types as a kernel's arguments (a
# named tuple argument costs the call some 1.2 us more than its arrays do: numba types it
# in Python)
TABLES = numba.typeof(TablePack(np.zeros((1, AXIS0 + PER_AXIS * MAX_AXES), dtype=np.int64),
                                np.zeros(1), np.zeros(1), np.zeros((1, MAX_AXES + 1))))
TABLE_ARRAYS = (numba.int64[:, ::1], numba.float64[::1], numba.float64[::1],
                numba.float64[:, ::1])


@compiled
def _locate(bp, first, count, x):
    """(cell index, fraction) of x on breakpoints bp[first:first + count]: x clamped as
    Python's min(max(x, lo), hi) does, the cell as bisect_right on the inner breakpoints."""
    lo_bp = bp[first]
    hi_bp = bp[first + count - 1]
    xc = lo_bp if lo_bp > x else x
    xc = hi_bp if hi_bp < xc else xc
    lo, hi = 0, count - 2
    while lo < hi:
        mid = (lo + hi) // 2
        if xc < bp[first + 1 + mid]:
            hi = mid
        else:
            lo = mid + 1
    left = bp[first + lo]
    return lo, (xc - left) / (bp[first + lo + 1] - left)


@compiled
def _axis(index, bp, scales, t, d, x):
    """Axis d of table t at x: (the cell's lower corner's offset, the fraction, the step to
    the upper neighbour); one breakpoint: (0, 0.0, 0), both corners the same value."""
    col = AXIS0 + PER_AXIS * d
    count = index[t, col + 1]
    scale = scales[t, d]
    if count == 1:
        return 0, 0.0, 0
    i, f = _locate(bp, index[t, col], count, x / scale)
    stride = index[t, col + 2]
    return i * stride, f, stride


@compiled
def _pair(v, b, step, f):
    """Two corners along one axis collapsed: v0 (1 - f) + v1 f."""
    return v[b] * (1.0 - f) + v[b + step] * f


@inlined
def lookup1(index, bp, values, scales, t, x0):
    """A one-axis table t of a pack at x0 (SI)."""
    out_scale = scales[t, MAX_AXES]
    o, f0, s0 = _axis(index, bp, scales, t, 0, x0)
    return _pair(values, index[t, VALUES] + o, s0, f0) * out_scale


@inlined
def lookup2(index, bp, values, scales, t, x0, x1):
    """A two-axis table t at (x0, x1): tables._collapse_2's order."""
    out_scale = scales[t, MAX_AXES]
    o0, f0, s0 = _axis(index, bp, scales, t, 0, x0)
    o1, f1, s1 = _axis(index, bp, scales, t, 1, x1)
    v, b = values, index[t, VALUES] + o0 + o1
    a0, a1 = _pair(v, b, s0, f0), _pair(v, b + s1, s0, f0)
    return (a0 * (1.0 - f1) + a1 * f1) * out_scale


@inlined
def lookup3(index, bp, values, scales, t, x0, x1, x2):
    """A three-axis table t at (x0, x1, x2): tables._collapse_3's order."""
    out_scale = scales[t, MAX_AXES]
    o0, f0, s0 = _axis(index, bp, scales, t, 0, x0)
    o1, f1, s1 = _axis(index, bp, scales, t, 1, x1)
    o2, f2, s2 = _axis(index, bp, scales, t, 2, x2)
    v, b = values, index[t, VALUES] + o0 + o1 + o2
    a0, a1 = _pair(v, b, s0, f0), _pair(v, b + s1, s0, f0)
    a2, a3 = _pair(v, b + s2, s0, f0), _pair(v, b + s2 + s1, s0, f0)
    c0, c1 = a0 * (1.0 - f1) + a1 * f1, a2 * (1.0 - f1) + a3 * f1
    return (c0 * (1.0 - f2) + c1 * f2) * out_scale


@inlined
def lookup4(index, bp, values, scales, t, x0, x1, x2, x3):
    """A four-axis table t at (x0, x1, x2, x3): tables._collapse_4's order."""
    out_scale = scales[t, MAX_AXES]
    o0, f0, s0 = _axis(index, bp, scales, t, 0, x0)
    o1, f1, s1 = _axis(index, bp, scales, t, 1, x1)
    o2, f2, s2 = _axis(index, bp, scales, t, 2, x2)
    o3, f3, s3 = _axis(index, bp, scales, t, 3, x3)
    v, b = values, index[t, VALUES] + o0 + o1 + o2 + o3
    a0, a1 = _pair(v, b, s0, f0), _pair(v, b + s1, s0, f0)
    a2, a3 = _pair(v, b + s2, s0, f0), _pair(v, b + s2 + s1, s0, f0)
    a4, a5 = _pair(v, b + s3, s0, f0), _pair(v, b + s3 + s1, s0, f0)
    a6, a7 = _pair(v, b + s3 + s2, s0, f0), _pair(v, b + s3 + s2 + s1, s0, f0)
    c0, c1 = a0 * (1.0 - f1) + a1 * f1, a2 * (1.0 - f1) + a3 * f1
    c2, c3 = a4 * (1.0 - f1) + a5 * f1, a6 * (1.0 - f1) + a7 * f1
    d0, d1 = c0 * (1.0 - f2) + c1 * f2, c2 * (1.0 - f2) + c3 * f2
    return (d0 * (1.0 - f3) + d1 * f3) * out_scale
