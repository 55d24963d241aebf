"""エンジン・モデル部 (report §7) compiled: one frame of ENGINE (7.1.1)-(7.1.6) and
EFORCE (7.2.1)-(7.2.2) for every member, engine slot by engine slot, in one call
(fspk_engine.model holds the data and the failures, and calls it).

Each member is computed on its own, in the order of operations of the numpy model this
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. Sums over the engines start from +0.0 and go slot by slot, as numpy's sums and the
side weights' products do.
"""
from __future__ import annotations

import math

import numba

from fspk_core.numerics.compiled import (B2, BOOL, F1, F2, F3, FLOAT, INT, clamp, compiled,
                                         kernel, maximum, minimum)
from fspk_core.numerics.packed_tables import TABLE_ARRAYS, lookup1, lookup2

MAX_ENGINES = 4
CJ_CAP_FACTOR = 2.0        # C_j is capped at this times CJBND (finite at q = 0)
# tables of the pack
F_MAX, IDLE, BLEED = range(3)
# `scalars`
TAU_UP, TAU_DOWN, CJBND = range(3)
# rows of `out`, one value a member each
(K_EF, C_J, C_J_AEO, C_J_LEFT, C_J_RIGHT, THRUST, F_G_MAX, X_T, Z_T) = range(9)
OUT_ROWS = 9
# rows of `out_engine`, one value a member and engine slot each
THRUST_ENGINE, C_J_ENGINE = range(2)

I1 = numba.int64[::1]       # the failed engine of each member (1..n_e, 0 = none)


@compiled
def coef(force, cap, qs, area_share):
    """C = F / (q S_share), capped (finite at q = 0)."""
    return cap if force > cap * qs * area_share else force / maximum(qs * area_share, 1e-9)


@compiled
def engine(scalars, sides, tables, n_e, drive, dt, i, throttle_pct, mach, z_e, flap, qs,
           level, running, failed, out, out_engine, out_running):
    """ENGINE (7.1.1)-(7.1.6) of member i: the thrust levels (level, updated), the thrusts
    and thrust coefficients; returns the total gross thrust F_G. sides: the left and right
    share of each slot (fspk_engine.model.side_weights)."""
    cap = CJ_CAP_FACTOR * scalars[CJBND]
    q = qs[i]
    # the lever's travel spans idle (F:TIDL) to full thrust; a failed engine has no fuel
    index, bp, values, scales = tables
    idle = lookup1(index, bp, values, scales, IDLE, mach[i])
    k_b = lookup1(index, bp, values, scales, BLEED, flap[i])
    f_gmax = (1.0 - k_b) * lookup2(index, bp, values, scales, F_MAX, mach[i], -z_e[i])    # (7.1.3)
    f_g = 0.0
    cj_sum = 0.0
    f_left = 0.0
    f_right = 0.0
    th_failed = 0.0
    for j in range(MAX_ENGINES):
        th = 0.0
        if j < n_e:
            th = idle + (1.0 - idle) * clamp(throttle_pct[i, j] / 100.0, 0.0, 1.0)
        demand = th if running[i, j] else 0.0
        if drive == 0:
            level[i, j] = demand                      # DRIVE = 0: initial value
        else:                                         # (7.1.1)-(7.1.2), exact lag
            tau = scalars[TAU_UP] if demand > level[i, j] else scalars[TAU_DOWN]
            level[i, j] = level[i, j] + (1.0 - math.exp(-dt / tau)) * (demand - level[i, j])
        if j == failed[i] - 1:
            th_failed = th
        f_gi = f_gmax * level[i, j]                                     # (7.1.4)
        f_g += f_gi                                                     # (7.1.5)
        c_j = coef(f_gi, cap, q, 1.0)
        cj_sum += c_j
        f_left += f_gi * sides[0, j]
        f_right += f_gi * sides[1, j]
        out_engine[THRUST_ENGINE, i, j] = f_gi
        out_engine[C_J_ENGINE, i, j] = c_j
        out_running[i, j] = running[i, j] and j < n_e
    k_ef = 1.0                                                          # (7.1.6)
    m = max(failed[i] - 1, 0)
    if failed[i] > 0:
        ratio = level[i, m] / maximum(th_failed, 1e-6) if th_failed > 1e-6 else 0.0
        k_ef = clamp(ratio, 0.0, 1.0)
    cj = minimum(cj_sum, cap)
    cj_l = coef(f_left, cap, q, 0.5)                                    # per wing half
    cj_r = coef(f_right, cap, q, 0.5)
    cj_aeo = cj
    if failed[i] > 0:
        cj_aeo = cj_l if sides[1, m] > 0 else cj_r
    out[K_EF, i] = k_ef
    out[C_J, i] = cj
    out[C_J_AEO, i] = cj_aeo
    out[C_J_LEFT, i] = cj_l
    out[C_J_RIGHT, i] = cj_r
    out[THRUST, i] = f_g
    out[F_G_MAX, i] = f_gmax
    return f_g


@compiled
def eforce(scalars, has_forces, i, qs, x_a, z_a, f_g, out):
    """EFORCE (7.2.1)-(7.2.2) of member i, with X_A, Z_A of the frame before (none at the
    first frame: no correction)."""
    x_t = 0.0
    z_t = 0.0
    if has_forces:
        qs_min = f_g / scalars[CJBND]
        k_t = qs[i] / maximum(qs_min, 1e-9) if qs_min > 0 else 2.0
        if k_t <= 1.0:
            x_t = (k_t - 1.0) * (x_a[i] - f_g)
            z_t = (k_t - 1.0) * z_a[i]
    out[X_T, i] = x_t
    out[Z_T, i] = z_t


@kernel(F1, F2, *TABLE_ARRAYS, INT, INT, FLOAT, BOOL, F2, F1, F1, F1, F1, F1, F1, F2, B2, I1,
        F2, F3, B2)
def step(scalars, sides, index, bp, values, scales, n_e, drive, dt, has_forces, throttle_pct,
         mach, z_e, flap, qs, x_a, z_a, level, running, failed, out, out_engine, out_running):
    """One frame of the engines for every member: the thrust levels updated in place, the
    outputs written (out: OUT_ROWS x members, out_engine: thrust and C_j per slot)."""
    tables = (index, bp, values, scales)
    for i in range(level.shape[0]):
        f_g = engine(scalars, sides, tables, n_e, drive, dt, i, throttle_pct, mach, z_e,
                     flap, qs, level, running, failed, out, out_engine, out_running)
        eforce(scalars, has_forces, i, qs, x_a, z_a, f_g, out)
