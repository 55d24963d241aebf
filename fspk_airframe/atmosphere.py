"""The standard atmosphere behind Fig. 4.5 (report §4.5: JIS W 0201, sea level 288.15 K,
which is the ICAO/ISA 1976 atmosphere below 32 km).

Layers (geopotential altitude): 0-11 km lapse -6.5 K/km, 11-20 km isothermal,
20-32 km +1.0 K/km. Vectorised; raises AtmosphereError outside -500 m .. 32 km.
"""
from __future__ import annotations

import numpy as np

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


def atmosphere(h):
    """(T [K], p [Pa], rho [kg/m^3], a [m/s]) at geometric altitude h [m]."""
    h = np.asarray(h, dtype=float)
    if not ((h >= H_MIN) & (h <= H_MAX)).all():     # NaN and infinities fail it too
        bad = h[(h < H_MIN) | (h > H_MAX) | ~np.isfinite(h)].ravel()[0]
        raise AtmosphereError(f"altitude {bad:g} m outside the standard atmosphere's "
                              f"{H_MIN:g} .. {H_MAX:g} m")
    z = R_EARTH * h / (R_EARTH + h)                # geopotential altitude
    t = np.empty_like(z)
    p = np.empty_like(z)
    for i, (h0, t0, lam) in enumerate(_BASES):
        top = _BASES[i + 1][0] if i + 1 < len(_BASES) else np.inf
        sel = (z < top) if i == 0 else ((z >= h0) & (z < top))
        if not sel.any():
            continue
        dz = z[sel] - h0
        if lam == 0.0:
            t[sel] = t0
            p[sel] = _P_BASES[i] * np.exp(-G0 * dz / (R_AIR * t0))
        else:
            t[sel] = t0 + lam * dz
            p[sel] = _P_BASES[i] * (t[sel] / t0) ** (-G0 / (lam * R_AIR))
    rho = p / (R_AIR * t)
    a = np.sqrt(GAMMA * R_AIR * t)
    return t, p, rho, a
