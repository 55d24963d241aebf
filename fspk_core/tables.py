"""Function tables: N-D linear interpolation, clamped at the table limits (report §6, 3)).

A table holds breakpoints per axis (strictly increasing) and values of shape
(len(axis_0), ..., len(axis_n-1)). Lookups take one array per axis, all broadcast to a common
batch shape, and return that shape: the same call serves one aircraft or ten thousand.
"""
from __future__ import annotations

from dataclasses import dataclass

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
    """Multilinear interpolation over a regular-by-axis grid, with what each lookup needs
    worked out once: corner bit patterns, flat-index strides and offsets."""

    def __init__(self, axes, values):
        self.axes = axes
        self.flat = values.ravel()
        shape = values.shape
        n = len(shape)
        self.strides = [int(np.prod(shape[d + 1:])) for d in range(n)]
        bits = (np.arange(1 << n)[:, None] >> np.arange(n)[None, :]) & 1
        # A single-breakpoint axis has no upper neighbour: its weight is 0, its offset 0.
        step = np.array([s if len(a) > 1 else 0 for s, a in zip(self.strides, axes)],
                        dtype=np.intp)
        self.bits = bits.astype(bool)
        self.offsets = bits @ step
        self.lo = [a[0] for a in axes]
        self.hi = [a[-1] for a in axes]
        self.inner = [a[1:-1] for a in axes]   # searchsorted on these gives the cell

    def __call__(self, x):
        xs = [np.asarray(v, dtype=float) for v in x]
        shape = xs[0].shape
        if any(v.shape != shape for v in xs):
            xs = np.broadcast_arrays(*xs)
            shape = xs[0].shape
        base = 0
        w = np.empty((len(self.axes),) + shape)
        for d, axis in enumerate(self.axes):
            if len(axis) == 1:
                w[d] = 0.0
                continue
            xc = np.minimum(np.maximum(xs[d], self.lo[d]), self.hi[d])
            i = np.searchsorted(self.inner[d], xc, side="right")
            lo = axis[i]
            w[d] = (xc - lo) / (axis[i + 1] - lo)
            base = base + i * self.strides[d]
        tail = (1,) * len(shape)
        bits = self.bits.reshape(self.bits.shape + tail)
        weight = np.where(bits, w[None], 1.0 - w[None]).prod(axis=1)
        corner = self.flat[base + self.offsets.reshape((-1,) + tail)]
        return (weight * corner).sum(axis=0)
