"""Function tables: N-D linear interpolation, clamped at the table limits (report §6, 3)).

A table holds breakpoints per axis (strictly increasing) and values of shape
(len(axis_0), ..., len(axis_n-1)). Lookups take one array per axis, all broadcast to a common
batch shape, and return that shape: the same call serves one aircraft or ten thousand.
"""
from __future__ import annotations

from dataclasses import dataclass

from bisect import bisect_right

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
        self.n = n
        self.strides = [int(np.prod(shape[d + 1:])) for d in range(n)]
        self.single = [len(a) == 1 for a in axes]
        step = [0 if one else st for one, st in zip(self.single, self.strides)]
        self.offsets = [sum(step[d] for d in range(n) if (c >> d) & 1) for c in range(1 << n)]
        self.offsets_arr = np.array(self.offsets, dtype=np.intp)
        self.bp = [a.tolist() for a in axes]
        self.inner = [a[1:-1] for a in axes]
        self.inner_list = [b[1:-1] for b in self.bp]

    def __call__(self, x):
        """One point (scalars or arrays of one element: the result has the largest of their
        shapes) or a batch."""
        xs = []
        shape = ()
        for v in x:
            if v.__class__ is np.ndarray:
                if v.size != 1:
                    return self.batch(x)
                if v.ndim > len(shape):
                    shape = v.shape
                xs.append(float(v.reshape(-1)[0]))
            else:
                xs.append(float(v))
        out = self.point(xs)
        if shape == (1,):
            return np.array([out])
        return np.full(shape, out) if shape else np.float64(out)

    def point(self, xs):
        base = 0
        ts = []
        for d in range(self.n):
            if self.single[d]:
                ts.append(0.0)
                continue
            bp = self.bp[d]
            xc = min(max(xs[d], bp[0]), bp[-1])
            i = bisect_right(self.inner_list[d], xc)
            lo = bp[i]
            ts.append((xc - lo) / (bp[i + 1] - lo))
            base += i * self.strides[d]
        flat = self.flat_list
        vals = [flat[base + o] for o in self.offsets]
        for t in ts:
            u = 1.0 - t
            vals = [vals[j] * u + vals[j + 1] * t for j in range(0, len(vals), 2)]
        return vals[0]

    def batch(self, x):
        xs = [np.asarray(v, dtype=float) for v in x]
        shape = xs[0].shape
        if any(v.shape != shape for v in xs):
            xs = np.broadcast_arrays(*xs)
            shape = xs[0].shape
        base = np.zeros(shape, dtype=np.intp)
        ts = []
        for d, axis in enumerate(self.axes):
            if self.single[d]:
                ts.append(np.zeros(shape))
                continue
            xc = np.minimum(np.maximum(xs[d], axis[0]), axis[-1])
            i = np.searchsorted(self.inner[d], xc, side="right")
            lo = axis[i]
            ts.append((xc - lo) / (axis[i + 1] - lo))
            base = base + i * self.strides[d]
        vals = self.flat[base[None] + self.offsets_arr.reshape((-1,) + (1,) * len(shape))]
        for t in ts:
            pairs = vals.reshape((-1, 2) + shape)
            vals = pairs[:, 0] * (1.0 - t) + pairs[:, 1] * t
        return vals[0]
