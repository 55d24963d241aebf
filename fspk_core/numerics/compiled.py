"""Compiled kernels: a section's arithmetic for one frame as one numba call (#35).

`kernel` compiles a function with numba's `njit` and its on-disk cache, never `fastmath` (the
bits must be IEEE's, the same as the numpy code they replace where the order is the same),
numpy's error model (a division by zero gives inf or NaN, which the runtime's finiteness check
names, instead of raising inside the kernel) and without the GIL. A kernel loops over the
members itself, so one aircraft in the graph and a batch member run the same compiled code:
the same bits by construction.

The cache lives in a directory keyed by a hash of every kernel's source and what it calls
(`KERNEL_SOURCES`, numba's and Python's versions), so it can never be stale: numba's own index
notices a change of the decorated function's file only, not of a function it calls from
another file. A missing cache costs only time: the kernel compiles at its first call.
A kernel in a user's own file (a plug-in's module outside fspk's packages) is cached apart,
under fspk's key and a hash of the Python files of its own folder, and compiling one says so
on stderr (a user waits for it once, at `fspk check` or the first run that imports it).
A kernel is compiled for its declared argument types when its module is imported, so
importing the sections compiles or loads every kernel: `make setup` does it (`fspk compile`),
and the node server imports the sections before it forks the nodes, so no node compiles or
loads one on its own.
"""
from __future__ import annotations

import hashlib
import inspect
import os
import sys
from functools import lru_cache
from pathlib import Path

import numba

import numpy as np

from fspk_core.paths import ROOT

# The packages whose Python files make up the kernels (a kernel module and everything it
# calls): any change in one of them is a new cache directory.
KERNEL_SOURCES = ("fspk_core/numerics", "fspk_aero", "fspk_airframe", "fspk_autopilot",
                  "fspk_cockpit", "fspk_engine", "fspk_gear", "fspk_instruments", "fspk_visual")
CACHE_ENV = "FSPK_KERNEL_CACHE"


@lru_cache(maxsize=None)
def source_key() -> str:
    """The hash that names the cache: the kernels' sources, numba's and Python's versions."""
    h = hashlib.sha256(f"numba {numba.__version__} python {sys.version}".encode())
    for folder in KERNEL_SOURCES:
        for path in sorted((ROOT / folder).rglob("*.py")):
            h.update(str(path.relative_to(ROOT)).encode())
            h.update(path.read_bytes())
    return h.hexdigest()[:16]


def cache_root() -> Path:
    """Where the caches are: $FSPK_KERNEL_CACHE, else beside the environment's packages
    (a venv made afresh compiles afresh)."""
    return Path(os.environ.get(CACHE_ENV) or Path(sys.prefix) / "var" / "fspk-kernels")


def cache_dir() -> Path:
    return cache_root() / source_key()


@lru_cache(maxsize=None)
def user_key(folder: Path) -> str:
    """The hash that names a user's kernels' cache beside fspk's key: the Python files of
    the folder the kernel's module is in (keep the compiled functions a kernel calls there)."""
    h = hashlib.sha256()
    for path in sorted(folder.glob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _cache_of(source: Path) -> Path:
    """The cache directory of the kernels in a file: fspk's, or a user's own (user_key)."""
    if any(source.is_relative_to(ROOT / folder) for folder in KERNEL_SOURCES):
        return cache_dir()
    return user_cache_root() / user_key(source.parent)


def user_cache_root() -> Path:
    """Where users' kernels of this fspk are cached (fspk compile removes the others')."""
    return cache_root() / "user" / source_key()


numba.config.CACHE_DIR = str(cache_dir())

_OPTIONS = dict(cache=True, error_model="numpy", nogil=True, fastmath=False)


def _njit(fn, signatures=None, **options):
    """numba's njit of fn with the kernels' options, its cache in _cache_of(fn's file)
    (numba's locator reads numba.config.CACHE_DIR when the function is decorated)."""
    source = Path(inspect.getfile(fn)).resolve()
    where = _cache_of(source)
    numba.config.CACHE_DIR = str(where)
    options = {**_OPTIONS, **options}
    try:
        dispatcher = (numba.njit(**options) if signatures is None
                      else numba.njit(signatures, **options))(fn)
    finally:
        numba.config.CACHE_DIR = str(cache_dir())
    if where != cache_dir() and signatures is not None and dispatcher.stats.cache_misses:
        print(f"fspk: compiled the kernel {fn.__module__}.{fn.__qualname__} ({source}) into "
              f"{where}; later runs load it from there", file=sys.stderr)
    return dispatcher


# argument types of kernels (C-contiguous arrays: a section's arrays are made so)
FLOAT, INT, BOOL = numba.float64, numba.int64, numba.boolean
F1, F2, F3 = numba.float64[::1], numba.float64[:, ::1], numba.float64[:, :, ::1]
B1, B2 = numba.boolean[::1], numba.boolean[:, ::1]


def fields(n: int):
    """The type of n float fields of a message, one value a member each (a tuple)."""
    return numba.types.UniTuple(F1, n)


def kernel(*argtypes):
    """A kernel called from Python, compiled for these argument types when its module is
    imported (loaded from the cache when it is there): no call ever compiles, and a call
    with other types is a TypeError naming them."""
    return lambda fn: _njit(fn, [tuple(argtypes)])


def compiled(fn):
    """A function kernels call, compiled into them for the types they call it with."""
    return _njit(fn)


def inlined(fn):
    """A function kernels call with arrays many times a member, inlined into its callers by
    numba itself: a call LLVM leaves standing increments and decrements each array
    argument's reference count (two atomic operations an array: a table lookup's four
    arrays cost it ~40 ns of its ~50)."""
    return _njit(fn, inline="always")


def floats(values) -> np.ndarray:
    """A field as a kernel takes it: float64, C-contiguous (the same array when it is)."""
    return np.ascontiguousarray(values, dtype=float)


def field_tuple(message: dict, names: tuple[str, ...]) -> tuple:
    """A message's fields `names` as a kernel's tuple argument (`fields(len(names))`)."""
    return tuple(np.ascontiguousarray(message[k], dtype=float) for k in names)


# numpy's element-wise functions where a kernel's scalar arithmetic must give their bits
@compiled
def maximum(a, b):
    """np.maximum's value: NaN from either; of two equal values (zeros of either sign) the
    second."""
    return a if (a > b or a != a) else b


@compiled
def minimum(a, b):
    """np.minimum's value."""
    return a if (a < b or a != a) else b


@compiled
def clamp(x, lo, hi):
    """fspk_core.numerics.limits.clamp's value: np.minimum(np.maximum(x, lo), hi)."""
    return minimum(maximum(x, lo), hi)


@compiled
def interp(x, xp, fp, first, count):
    """np.interp(x, xp, fp) on the points first..first + count - 1: the values at the ends
    held, a point's own value at a breakpoint (the last of equal times: a step), the
    segment's slope times the distance from its start otherwise."""
    last = first + count - 1
    if count == 1:
        return fp[first]
    if x != x:
        return x
    if x < xp[first]:
        return fp[first]
    if x >= xp[last]:
        return fp[last]
    j = first
    while xp[j + 1] <= x:                    # the last breakpoint at or before x
        j += 1
    if xp[j] == x:
        return fp[j]
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    value = slope * (x - xp[j]) + fp[j]
    if value != value:                       # a NaN one way: numpy tries the other
        value = slope * (x - xp[j + 1]) + fp[j + 1]
        if value != value and fp[j] == fp[j + 1]:
            value = fp[j]
    return value
