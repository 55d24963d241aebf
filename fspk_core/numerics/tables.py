"""Function tables: N-D linear interpolation, clamped at the table limits (report §6, 3)).

A table holds breakpoints per axis (strictly increasing) and values of shape
(len(axis_0), ..., len(axis_n-1)). Lookups take one array per axis, all broadcast to a common
batch shape, and return that shape: the same call serves one aircraft or ten thousand.
"""
from __future__ import annotations

from dataclasses import dataclass

from bisect import bisect_right
from functools import lru_cache

import numpy as np


class TableError(ValueError):
    pass


@dataclass(frozen=True)
class Table:
    name: str
    axes: tuple[np.ndarray, ...]
    values: np.ndarray
    axis_names: tuple[str, ...] = ()

    def __post_init__(self):
        axes = tuple(np.ascontiguousarray(a, dtype=float) for a in self.axes)
        values = np.ascontiguousarray(self.values, dtype=float)
        object.__setattr__(self, "axes", axes)
        object.__setattr__(self, "values", values)
        names = self.axis_names or tuple(f"axis{i}" for i in range(len(axes)))
        object.__setattr__(self, "axis_names", tuple(names))
        if values.shape != tuple(len(a) for a in axes):
            raise TableError(f"table {self.name}: values have shape {values.shape}, axes "
                             f"{dict(zip(names, (len(a) for a in axes)))}")
        for name, a in zip(names, axes):
            if a.ndim != 1 or len(a) < 1:
                raise TableError(f"table {self.name}, axis {name}: needs at least 1 breakpoint")
            if len(a) > 1 and not np.all(np.diff(a) > 0):
                raise TableError(f"table {self.name}, axis {name}: breakpoints must be "
                                 f"strictly increasing, got {a.tolist()}")
            if not np.all(np.isfinite(a)):
                raise TableError(f"table {self.name}, axis {name}: non-finite breakpoint")
        if not np.all(np.isfinite(values)):
            raise TableError(f"table {self.name}: non-finite value")
        object.__setattr__(self, "_grid", _Grid(axes, values))

    def __call__(self, *x):
        if len(x) != len(self.axes):
            raise TableError(f"table {self.name}: {len(self.axes)} arguments "
                             f"({', '.join(self.axis_names)}), got {len(x)}")
        return self._grid(x)


class _Grid:
    """Multilinear interpolation, worked out once per table: strides and the flat offsets
    of a cell's 2^n corners (corner c has bit d set for the upper neighbour on axis d).

    The corner values are collapsed one axis at a time, v0 (1 - t) + v1 t, in the same
    order for one point (plain floats: the graph's nodes look up one aircraft at a time)
    and for a batch (arrays), so both give the same bits for the same point.
    """

    def __init__(self, axes, values):
        self.axes = axes
        self.flat = values.ravel()
        self.flat_list = self.flat.tolist()
        shape = values.shape
        n = len(shape)
        self.strides = [int(np.prod(shape[d + 1:])) for d in range(n)]
        self.single = [len(a) == 1 for a in axes]
        step = [0 if one else st for one, st in zip(self.single, self.strides)]
        self.offsets = [sum(step[d] for d in range(n) if (c >> d) & 1) for c in range(1 << n)]
        self.offsets_arr = np.array(self.offsets, dtype=np.intp)
        self.locate = [_zero if one else _locator(tuple(a.tolist()))
                       for one, a in zip(self.single, axes)]
        self.locate_many = [None if one else _batch_locator(tuple(a.tolist()))
                            for one, a in zip(self.single, axes)]
        self.collapse = _COLLAPSE.get(n, _collapse_generic)

    def __call__(self, x, in_scale=None, out_scale=1.0):
        """One point (scalars or arrays of one element: the result has the largest of their
        shapes) or a batch. Arguments are divided by `in_scale`, the result multiplied by
        `out_scale` (unit conversion), on either path in the same order."""
        xs, shape = _point_args(x, in_scale)
        if xs is None:
            return self.batch(x, in_scale, out_scale)
        return _shaped(self.value(xs, out_scale), shape)

    def value(self, xs, out_scale=1.0) -> float:
        """The value at one point, its coordinates floats (already divided by in_scale)."""
        base, ts = self.cell(xs)
        out = self.collapse(self.flat_list, self.offsets, base, ts)
        return out * out_scale if out_scale != 1.0 else out

    def cell(self, xs):
        """A point's cell: (flat offset of its lower corner, the fraction along each axis)."""
        base = 0
        ts = []
        for d, loc in enumerate(self.locate):
            i, t = loc(xs[d])
            ts.append(t)
            base += i * self.strides[d]
        return base, ts

    def cells(self, x, in_scale):
        """The batch form of `cell`: (lower corners' flat offsets, fractions, batch shape)."""
        xs = [np.asarray(v, dtype=float) for v in x]
        if in_scale is not None:
            xs = scaled(xs, in_scale)
        shape = xs[0].shape
        if any(v.shape != shape for v in xs):
            xs = np.broadcast_arrays(*xs)
            shape = xs[0].shape
        base = np.zeros(shape, dtype=np.intp)
        ts = []
        for d, locate in enumerate(self.locate_many):
            if locate is None:
                ts.append(np.zeros(shape))
                continue
            i, t = locate(xs[d])
            ts.append(t)
            base = base + i * self.strides[d]
        return base, ts, shape

    def batch(self, x, in_scale=None, out_scale=1.0):
        base, ts, shape = self.cells(x, in_scale)
        return self.gather(self.flat, self.corners(base, shape), ts, out_scale)

    def corners(self, base, shape):
        """The flat indices of the cells' 2^n corners, (corner, *shape)."""
        return base[None] + self.offsets_arr.reshape((-1,) + (1,) * len(shape))

    @staticmethod
    def gather(flat, corners, ts, out_scale=1.0):
        """A batch's values: its cells' corners collapsed one axis at a time."""
        vals = flat[corners]
        shape = corners.shape[1:]
        for t in ts:
            pairs = vals.reshape((-1, 2) + shape)
            vals = pairs[:, 0] * (1.0 - t) + pairs[:, 1] * t
        return vals[0] if out_scale == 1.0 else vals[0] * out_scale


def _point_args(x, in_scale):
    """(the arguments as floats, divided by in_scale; the largest of their shapes), or
    (None, None) when one is an array of more than one element (a batch)."""
    xs = []
    shape = ()
    for v in x:
        if v.__class__ is np.ndarray:
            if v.size != 1:
                return None, None
            if v.ndim > len(shape):
                shape = v.shape
            xs.append(v.item())
        else:
            xs.append(float(v))
    return (xs if in_scale is None else scaled(xs, in_scale)), shape


def scaled(xs, in_scale):
    """Coordinates (floats or arrays) divided by their units' factors (1.0: left as they
    are)."""
    return [v if s == 1.0 else v / s for v, s in zip(xs, in_scale)]


def _shaped(out: float, shape):
    if shape == (1,):
        return np.array([out])
    return np.full(shape, out) if shape else np.float64(out)


def _zero(x):
    return 0, 0.0


@lru_cache(maxsize=None)
def _locator(bp: tuple[float, ...]):
    """x -> (cell index, fraction in the cell), x clamped to the breakpoints. One locator
    per distinct breakpoint list, shared by every table on it, keeping its last answer: a
    section looks its tables up at the same inputs on the same axes (the aero section 77
    lookups a frame, most at flap, C_J and alpha), so most calls are one comparison. A zero
    is always worked out (its sign can change the fraction's); NaN never equals the last x."""
    inner, first, last = list(bp[1:-1]), bp[0], bp[-1]
    memo = [None, None]

    def locate(x):
        if x == memo[0] and x != 0.0:
            return memo[1]
        xc = min(max(x, first), last)
        i = bisect_right(inner, xc)
        lo = bp[i]
        out = i, (xc - lo) / (bp[i + 1] - lo)
        memo[0], memo[1] = x, out
        return out
    return locate


@lru_cache(maxsize=None)
def _batch_locator(bp: tuple[float, ...]):
    """The batch form of _locator: x (an array) -> (cell indices, fractions), shared by the
    tables on these breakpoints and keeping its last answer, reused when x has the last
    x's bits exactly (NaN, a zero's sign and all: the same arithmetic would give the same
    bits). The answer's arrays are shared: read, never written."""
    axis = np.array(bp)
    inner, first, last = axis[1:-1], axis[0], axis[-1]
    memo = [None, None]

    def locate(x):
        seen = memo[0]
        if seen is not None and seen.shape == x.shape and np.array_equal(
                seen.view(np.int64), x.view(np.int64)):
            return memo[1]
        xc = np.minimum(np.maximum(x, first), last)
        i = np.searchsorted(inner, xc, side="right")
        lo = axis[i]
        out = i, (xc - lo) / (axis[i + 1] - lo)
        memo[0], memo[1] = x.copy(), out
        return out
    return locate


def _collapse_generic(f, o, base, ts):
    vals = [f[base + c] for c in o]
    for t in ts:
        u = 1.0 - t
        vals = [vals[j] * u + vals[j + 1] * t for j in range(0, len(vals), 2)]
    return vals[0]


def _collapse_1(f, o, b, ts):
    t, = ts
    return f[b + o[0]] * (1.0 - t) + f[b + o[1]] * t


def _collapse_2(f, o, b, ts):
    t, r = ts
    u = 1.0 - t
    a0 = f[b + o[0]] * u + f[b + o[1]] * t
    a1 = f[b + o[2]] * u + f[b + o[3]] * t
    return a0 * (1.0 - r) + a1 * r


def _collapse_3(f, o, b, ts):
    t, r, q = ts
    u = 1.0 - t
    a0 = f[b + o[0]] * u + f[b + o[1]] * t
    a1 = f[b + o[2]] * u + f[b + o[3]] * t
    a2 = f[b + o[4]] * u + f[b + o[5]] * t
    a3 = f[b + o[6]] * u + f[b + o[7]] * t
    v = 1.0 - r
    c0 = a0 * v + a1 * r
    c1 = a2 * v + a3 * r
    return c0 * (1.0 - q) + c1 * q


def _collapse_4(f, o, b, ts):
    t, r, q, p = ts
    u = 1.0 - t
    a0 = f[b + o[0]] * u + f[b + o[1]] * t
    a1 = f[b + o[2]] * u + f[b + o[3]] * t
    a2 = f[b + o[4]] * u + f[b + o[5]] * t
    a3 = f[b + o[6]] * u + f[b + o[7]] * t
    a4 = f[b + o[8]] * u + f[b + o[9]] * t
    a5 = f[b + o[10]] * u + f[b + o[11]] * t
    a6 = f[b + o[12]] * u + f[b + o[13]] * t
    a7 = f[b + o[14]] * u + f[b + o[15]] * t
    v = 1.0 - r
    c0 = a0 * v + a1 * r
    c1 = a2 * v + a3 * r
    c2 = a4 * v + a5 * r
    c3 = a6 * v + a7 * r
    w = 1.0 - q
    d0 = c0 * w + c1 * q
    d1 = c2 * w + c3 * q
    return d0 * (1.0 - p) + d1 * p


# The corner values of a point collapsed one axis at a time, written out for 1-4 axes (the
# generic loop's arithmetic in its order, so the bits stay the batch path's, 2-4x faster).
_COLLAPSE = {1: _collapse_1, 2: _collapse_2, 3: _collapse_3, 4: _collapse_4}
