"""The standard atmosphere behind Fig. 4.5 (report §4.5: JIS W 0201, sea level 288.15 K,
which is the ICAO/ISA 1976 atmosphere below 32 km).

Layers (geopotential altitude): 0-11 km lapse -6.5 K/km, 11-20 km isothermal,
20-32 km +1.0 K/km. `standard` is one altitude's, compiled (the airframe's kernel calls it);
`atmosphere` takes an array and raises AtmosphereError outside -500 m .. 32 km.
"""
from __future__ import annotations

import math

import numpy as np

from fspk_core.numerics.compiled import compiled
from fspk_core.numerics.units import G0

T0, P0, RHO0 = 288.15, 101325.0, 1.225
R_AIR, GAMMA = 287.05287, 1.4
R_EARTH = 6356766.0
H_MIN, H_MAX = -500.0, 32000.0
# layer bases: geopotential altitude [m], temperature [K], lapse [K/m]
_BASES = ((0.0, 288.15, -0.0065), (11000.0, 216.65, 0.0), (20000.0, 216.65, 0.001))


class AtmosphereError(ValueError):
    pass


def _layer_pressures():
    p = [P0]
    for (h0, t0, lam), (h1, _, _) in zip(_BASES, _BASES[1:]):
        if lam == 0.0:
            p.append(p[-1] * np.exp(-G0 * (h1 - h0) / (R_AIR * t0)))
        else:
            t1 = t0 + lam * (h1 - h0)
            p.append(p[-1] * (t1 / t0) ** (-G0 / (lam * R_AIR)))
    return p


_P_BASES = _layer_pressures()
# the layers as the compiled function reads them (plain floats)
(_Z1, _T1, _L1), (_Z2, _T2, _L2), (_Z3, _T3, _L3) = _BASES
_P1, _P2, _P3 = (float(p) for p in _P_BASES)


@compiled
def standard(h):
    """(T [K], p [Pa], rho [kg/m^3], a [m/s]) at geometric altitude h [m] (in range: the
    caller checks it; a NaN gives NaN)."""
    z = R_EARTH * h / (R_EARTH + h)                # geopotential altitude
    if z < _Z2:
        t = _T1 + _L1 * (z - _Z1)
        p = _P1 * math.pow(t / _T1, -G0 / (_L1 * R_AIR))
    elif z < _Z3:
        t = _T2
        p = _P2 * math.exp(-G0 * (z - _Z2) / (R_AIR * _T2))
    elif z >= _Z3:
        t = _T3 + _L3 * (z - _Z3)
        p = _P3 * math.pow(t / _T3, -G0 / (_L3 * R_AIR))
    else:
        t = p = math.nan
    rho = p / (R_AIR * t)
    a = math.sqrt(GAMMA * R_AIR * t)
    return t, p, rho, a


_standard = np.vectorize(standard, otypes=[float] * 4)


def atmosphere(h):
    """(T [K], p [Pa], rho [kg/m^3], a [m/s]) at geometric altitudes h [m] (an array)."""
    h = np.asarray(h, dtype=float)
    if not ((h >= H_MIN) & (h <= H_MAX)).all():     # NaN and infinities fail it too
        bad = h[(h < H_MIN) | (h > H_MAX) | ~np.isfinite(h)].ravel()[0]
        raise AtmosphereError(out_of_range(bad))
    return _standard(h)


def out_of_range(h: float) -> str:
    return f"altitude {h:g} m outside the standard atmosphere's {H_MIN:g} .. {H_MAX:g} m"
