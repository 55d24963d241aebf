"""脚運動計算部 (report §5) compiled: one frame of MOTION:G (5.1), OLEOTIRE (5.2) and GEAR
(5.3) for every member, leg by leg ([nose, left, right]), in one call (fspk_gear.model holds
the data and calls it; docs/gear.md has the laws and their reasons).

Each member is computed on its own, in the order of operations of the numpy model this
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. `legs` holds the gear's per-leg constants by row (the names below).
"""
from __future__ import annotations

import math

import numpy as np

from fspk_core.numerics.compiled import (B1, B2, BOOL, F1, F2, F3, FLOAT, INT, clamp, compiled,
                                         fields, kernel, maximum, minimum)
from fspk_core.numerics.packed_tables import TABLES, lookup1

# rows of `legs`
(LX, LY, LZ, OLEO_MAX, TIRE_MAX, K_PAST_MAX, C_TIRE, LEG_MASS, K_GRIP, C_GRIP, FRICTION,
 C_RECOIL, LIMIT_LOAD, ULTIMATE_LOAD) = range(14)
LEG_ROWS = 14
# tables of the pack, nose then main
TIRE, OLEO, MU1, MU2, MU_SIDE = 0, 2, 4, 6, 8
# `scalars`
MU0, MU_SIDE_MAX, CORNERING_SPEED, LIMIT_SINK, RUNWAY_LENGTH, RUNWAY_HALF_WIDTH = range(6)
# event flags of a member (columns of `events` after the points' strikes)
COLLAPSE, OVER_LIMIT, EXCURSION, SINK, NOSE_FIRST = 0, 3, 6, 7, 8
EVENT_COLUMNS = 9


@compiled
def _table(tables, k, j, x):
    """Table k (nose) or k + 1 (main) for leg j at x."""
    index, bp, values, scales = tables
    return lookup1(index, bp, values, scales, k if j == 0 else k + 1, x)


@compiled
def tire_force(legs, tables, j, y):
    """(5.2.4)-(5.2.6); zero off the ground; past T:MAX on the slope at T:MAX (the bottoming
    stop's damping is added where the deflection rate is known)."""
    yc = clamp(y, 0.0, legs[TIRE_MAX, j])
    f = _table(tables, TIRE, j, yc)
    f = f + legs[K_PAST_MAX, j] * maximum(y - legs[TIRE_MAX, j], 0.0)
    return f if y > 0.0 else 0.0


@compiled
def oleo_force(tables, j, x):
    """(5.2.7)-(5.2.9)."""
    return _table(tables, OLEO, j, x)


@compiled
def damping(legs, j, y, dt):
    """The damper in series with the oleo where the tire touches: the tire's own
    (TIRE_DAMPING) and, past T:MAX, the bottoming stop's."""
    c_stop = 0.5 * legs[LEG_MASS, j] / dt
    return legs[C_TIRE, j] + (c_stop if y > legs[TIRE_MAX, j] else 0.0) if y > 0.0 else 0.0


@compiled
def oleo_rate(legs, tables, j, e, linear, x):
    """The root v of mu v|v| + linear v + F_f sign(v) = e, mu by the sign of e; the strut's
    seal and bearing friction F_f holds it while |e| <= F_f; extending, the recoil's laminar
    damping adds to the linear term."""
    comp = e >= 0.0
    e = maximum(abs(e) - legs[FRICTION, j], 0.0)
    linear = linear if comp else linear + legs[C_RECOIL, j]
    mu1 = _table(tables, MU1, j, x)                                     # (5.2.10)-(5.2.12)
    mu2 = _table(tables, MU2, j, x)                                     # (5.2.13)-(5.2.15)
    mu = mu1 if comp else mu2
    speed = (-linear + math.sqrt(linear * linear + 4.0 * mu * e)) / (2.0 * mu)
    return speed if comp else -speed                                    # (5.2.16)-(5.2.21)


@compiled
def oleo_step(legs, tables, j, x, dx, dx_rate, h, dt):
    """One backward-Euler step of (5.2.16)-(5.2.21), the tire's damper in series: the force
    through the tire F_V(dx - x) + c (dx_rate - v) meets F_S(x) + mu v|v|, so
    mu v|v| + (K h + c) v = F_V - F_S + c dx_rate. A tire that would pull unloads: the oleo
    then extends on its air spring alone. Returns the stroke and its rate."""
    d = 1e-4
    y = dx - x
    fv = tire_force(legs, tables, j, y)
    fs = oleo_force(tables, j, x)
    k_tire = (fv - tire_force(legs, tables, j, y - d)) / d
    k_oleo = maximum((oleo_force(tables, j, x + d) - fs) / d, 0.0)
    c = damping(legs, j, y, dt)
    v = oleo_rate(legs, tables, j, fv - fs + c * dx_rate,
                  maximum(k_tire + k_oleo, 0.0) * h + c, x)
    if y > 0.0 and fv + c * (dx_rate - v) < 0.0:
        v = oleo_rate(legs, tables, j, -fs, k_oleo * h, x)
    x_new = clamp(x + v * h, 0.0, legs[OLEO_MAX, j])      # O:NOSE / O:MAX: a rigid stop
    return x_new, (x_new - x) / h


@compiled
def settle(legs, tables, j, dx):
    """INIT (DRIVE = 0): the oleo at its static stroke for the leg's deflection
    (F_V(dx - x) = F_S(x)), found by bisection, so a ground start begins at rest."""
    lo = 0.0
    hi = minimum(dx, legs[OLEO_MAX, j])
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        e = tire_force(legs, tables, j, dx - mid) - oleo_force(tables, j, mid)
        if e > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi) if dx > 0 else 0.0


@compiled
def motion_g(legs, i, s, steering, out_hg, out_dx, out_rate, out_ug, out_vg, out_phi):
    """MOTION:G (5.1.1)-(5.1.17) of member i: each wheel's height, the legs' deflections
    and their rates, the wheels' velocities along and across their heading, the cornering
    angle. s: the airframe state's fields (STATE_FIELDS)."""
    n1, n2, n3, h_a = s[N1][i], s[N2][i], s[N3][i], s[H][i]
    u, v, w = s[U][i], s[V][i], s[W][i]
    p, q, r = s[P][i], s[Q][i], s[R][i]
    gs = steering[i]
    lx0, lz0 = legs[LX, 0], legs[LZ, 0]
    ug_ = u + lz0 * q                                                   # (5.1.13)
    vg_ = v - lz0 * p + lx0 * r                                         # (5.1.14)
    for j in range(3):
        lx, ly, lz = legs[LX, j], legs[LY, j], legs[LZ, j]
        hg = h_a - lx * n1 - ly * n2 - lz * n3                          # (5.1.1)-(5.1.3)
        out_hg[i, j] = hg
        out_dx[i, j] = -hg / n3 if hg < 0.0 else 0.0                    # (5.1.4)-(5.1.6)
        if j == 0:
            ug = ug_ + vg_ * gs                                         # (5.1.7)
            vg = vg_ - ug_ * gs                                         # (5.1.10)
        else:
            ug = u - ly * r + lz * q                                    # (5.1.8)-(5.1.9)
            vg = v + lx * r - lz * p                                    # (5.1.11)-(5.1.12)
        out_ug[i, j] = ug
        out_vg[i, j] = vg
        # (5.1.15)-(5.1.17): phi_C = V_G / U_G, taken as atan2(V_G, |U_G|) so it is finite
        # at rest and V/U for the small angles the report means
        out_phi[i, j] = math.atan2(vg, abs(ug))
        # the legs' deflection rates from the wheels' earth-vertical velocities (5.1.4)-(5.1.6)
        wheel_down = (n1 * (u + lz * q - ly * r) + n2 * (v + lx * r - lz * p)
                      + n3 * (w + ly * p - lx * q))
        out_rate[i, j] = wheel_down / n3 if hg < 0.0 else 0.0


@compiled
def oleotire(legs, tables, i, init, drive, dt, substeps, x, xdot, dx, dx_rate, out_tire,
             out_fv, out_loaded, out_fs):
    """OLEOTIRE (5.2.1)-(5.2.21) of member i: oleo and tire in series, `substeps` a frame;
    the tire's deflection (none off the ground), its force, the wheels loaded, the oleo's
    force."""
    if not drive and init:
        for j in range(3):
            x[i, j] = settle(legs, tables, j, dx[i, j])
            xdot[i, j] = 0.0
    elif drive and (dx[i, 0] > 0.0 or dx[i, 1] > 0.0 or dx[i, 2] > 0.0 or x[i, 0] > 0.0
                    or x[i, 1] > 0.0 or x[i, 2] > 0.0):
        # The deflection moves at its rate through the sub-steps and reaches this frame's
        # value at the last one, so the oleo and the tire's damper see one history
        h = dt / substeps               # (airborne and extended: nothing moves)
        for j in range(3):
            for k in range(1, substeps + 1):
                dx_k = dx[i, j] - dx_rate[i, j] * (dt - k * h) if dx[i, j] > 0.0 else 0.0
                x[i, j], xdot[i, j] = oleo_step(legs, tables, j, x[i, j], dx_k,
                                                dx_rate[i, j], h, dt)
    for j in range(3):
        y = dx[i, j] - x[i, j]                                          # (5.2.1)-(5.2.3)
        fv = tire_force(legs, tables, j, y)                             # (5.2.4)-(5.2.6)
        if drive:                                   # with the damper in series (above)
            fv = maximum(fv + damping(legs, j, y, dt) * (dx_rate[i, j] - xdot[i, j]), 0.0)
        loaded = fv > 0.0
        out_tire[i, j] = maximum(y, 0.0)
        out_fv[i, j] = fv
        out_loaded[i, j] = loaded
        out_fs[i, j] = (oleo_force(tables, j, x[i, j]) if loaded or x[i, j] > 0
                        else 0.0)                                   # (5.2.7)-(5.2.9)


@compiled
def grip(legs, i, j, d, ug, vg, load, fx_max, fy_max, drive, dt):
    """The contact patch's horizontal forces (x along the wheel, y across): a spring on the
    patch's deflection and a damper on the slip velocity, each limited to its friction;
    past the limit the patch slides (its deflection held at the limit), so a stopped
    aircraft is held, a rolling one feels the friction. Unloaded: no deflection. d: the
    deflections (member, x/y, leg), updated."""
    k, c = legs[K_GRIP, j], legs[C_GRIP, j]
    dx_, dy_ = d[i, 0, j], d[i, 1, j]
    if drive:
        dx_ = dx_ + ug * dt
        dy_ = dy_ + vg * dt
    dx_ = clamp(dx_, -fx_max / k, fx_max / k)
    dy_ = clamp(dy_, -fy_max / k, fy_max / k)
    if not load > 0.0:
        dx_ = 0.0
        dy_ = 0.0
    d[i, 0, j] = dx_
    d[i, 1, j] = dy_
    fx = clamp(-(k * dx_ + c * ug), -fx_max, fx_max)
    fy = clamp(-(k * dy_ + c * vg), -fy_max, fy_max)
    return fx, fy


@compiled
def gear(legs, scalars, tables, i, s, brake_left, brake_right, ug, vg, phi_c, fv, drive, dt,
         d, out_r, out_sums):
    """GEAR (5.3.1)-(5.3.36) of member i: the wheels' reactions with rolling, braking and
    side friction (out_r: rx/ry/rz, member, leg), and their forces and moments about the CG
    (out_sums: x_g, y_g, z_g, l_g, m_g, n_g)."""
    theta, phi = s[THETA][i], s[PHI][i]
    ct, st, cp, sp = math.cos(theta), math.sin(theta), math.cos(phi), math.sin(phi)
    # The reactions in the heading-aligned earth axes of (5.3.13)-(5.3.21) (theta and phi
    # only). The report writes the strut's share as -F_V (n1, n2, n3) and turns R back to
    # body axes with the body-to-earth matrix again; for the strut the two slips cancel,
    # for the friction they do not. Here the strut acts along the leg (body z, whose earth
    # components are the matrix's third column) and R goes back through the transpose
    # (docs/report-gaps.md).
    leg_x, leg_y, leg_z = st * cp, -sp, ct * cp
    sums = np.zeros(6)
    for j in range(3):
        brake = 0.0 if j == 0 else (brake_left[i] if j == 1 else brake_right[i])
        f = fv[i, j]
        rz = -f * leg_z                                                 # (5.3.3), (5.3.6), (5.3.9)
        load = -rz
        fx, fy = grip(legs, i, j, d, ug[i, j], vg[i, j], load,
                      (scalars[MU0] + brake) * load, scalars[MU_SIDE_MAX] * load, drive, dt)
        # Rolling and braking friction (mu_0 + C_B) R_z against U_G is the grip's limit. The
        # side force is the report's MU_SIDE(phi_C) R_z from CORNERING_SPEED V_C up; below,
        # it blends into the grip with the weight |U_G| / V_C, which also bounds the
        # report's law: its slip damping MU_SIDE'(0) R_z / |U_G| grows without limit as the
        # wheel stops and turns the side friction on/off at 50 Hz (docs/gear.md)
        w = minimum(abs(ug[i, j]) / scalars[CORNERING_SPEED], 1.0)
        index, bp, values, scales = tables
        mu_side = lookup1(index, bp, values, scales, MU_SIDE, phi_c[i, j])  # (5.3.10)-(5.3.12)
        rx = -f * leg_x + fx                                # (5.3.1), (5.3.4), (5.3.7)
        ry = -f * leg_y + w * mu_side * rz + (1.0 - w) * fy  # (5.3.2), (5.3.5), (5.3.8)
        xg = rx * ct - rz * st                              # (5.3.13), (5.3.16), (5.3.19)
        yg = rx * st * sp + ry * cp + rz * ct * sp          # (5.3.14), (5.3.17), (5.3.20)
        zg = rx * st * cp - ry * sp + rz * ct * cp          # (5.3.15), (5.3.18), (5.3.21)
        lx, ly, lz = legs[LX, j], legs[LY, j], legs[LZ, j]
        out_r[0, i, j] = rx
        out_r[1, i, j] = ry
        out_r[2, i, j] = rz
        parts = (xg, yg, zg,
                 ly * zg - lz * yg,                         # (5.3.22), (5.3.25), (5.3.28)
                 lz * xg - lx * zg,                         # (5.3.23), (5.3.26), (5.3.29)
                 lx * yg - ly * xg)                         # (5.3.24), (5.3.27), (5.3.30)
        for k in range(6):          # numpy's sum: from +0.0, leg by leg
            sums[k] += parts[k]                                         # (5.3.31)-(5.3.36)
    for k in range(6):
        out_sums[k, i] = sums[k]


@compiled
def watch(legs, scalars, has_runway, points, i, s, loaded, rz, struck, over_load, collapsed,
          touched, off_runway, events):
    """Crashes and limits of member i this frame, as flags (events: the points' strikes,
    then COLLAPSE, OVER_LIMIT by leg, EXCURSION, SINK, NOSE_FIRST), each set once, when it
    begins: a structure point below the ground, a wheel on the ground off the runway, a leg
    past its ultimate load (crash); a touchdown above the limit sink rate, the nose wheel
    down before both mains, a leg past its limit load (limit). Returns how many are set."""
    n1, n2, n3, h = s[N1][i], s[N2][i], s[N3][i], s[H][i]
    count = 0
    n_points = points.shape[0]
    for k in range(n_points):
        depth = h - points[k, 0] * n1 - points[k, 1] * n2 - points[k, 2] * n3   # (5.1.1)
        below = depth < 0.0
        hit = below and not struck[i, k]
        events[i, k] = hit
        count += hit
        struck[i, k] = struck[i, k] or below
    for j in range(3):
        load = -rz[i, j]
        collapse = load > legs[ULTIMATE_LOAD, j] and not collapsed[i, j]
        events[i, n_points + COLLAPSE + j] = collapse
        collapsed[i, j] = collapsed[i, j] or collapse
        over = load > legs[LIMIT_LOAD, j]
        fresh = over and not over_load[i, j]
        events[i, n_points + OVER_LIMIT + j] = fresh
        over_load[i, j] = over
        count += collapse + fresh
    excursion = False
    if has_runway:
        for j in range(3):
            lx, ly, lz = legs[LX, j], legs[LY, j], legs[LZ, j]
            wx = s[X_E][i] + s[L1][i] * lx + s[L2][i] * ly + s[L3][i] * lz
            wy = s[Y_E][i] + s[M1][i] * lx + s[M2][i] * ly + s[M3][i] * lz
            if loaded[i, j] and (wx < 0.0 or wx > scalars[RUNWAY_LENGTH]
                                 or abs(wy) > scalars[RUNWAY_HALF_WIDTH]):
                excursion = True
    fresh_excursion = excursion and not off_runway[i]
    off_runway[i] = off_runway[i] or excursion
    down = loaded[i, 0] or loaded[i, 1] or loaded[i, 2]
    # first contact after being airborne
    touchdown = down and not (touched[i, 0] or touched[i, 1] or touched[i, 2])
    sink = touchdown and s[Z_E_DOT][i] > scalars[LIMIT_SINK]
    now1 = touched[i, 1] or loaded[i, 1]
    now2 = touched[i, 2] or loaded[i, 2]
    nose_first = loaded[i, 0] and not touched[i, 0] and not (now1 and now2)
    events[i, n_points + EXCURSION] = fresh_excursion
    events[i, n_points + SINK] = sink
    events[i, n_points + NOSE_FIRST] = nose_first
    for j in range(3):
        touched[i, j] = (touched[i, j] or loaded[i, j]) if down else False
    return count + fresh_excursion + sink + nose_first


# the airframe state's fields the gear reads, in the order `step` takes them
STATE_FIELDS = ("n1", "n2", "n3", "h", "u", "v", "w", "p", "q", "r", "theta", "phi", "x_e",
                "y_e", "z_e_dot", "l1", "l2", "l3", "m1", "m2", "m3")
(N1, N2, N3, H, U, V, W, P, Q, R, THETA, PHI, X_E, Y_E, Z_E_DOT, L1, L2, L3, M1, M2,
 M3) = range(len(STATE_FIELDS))


@kernel(F2, F1, TABLES, BOOL, F2, BOOL, INT, FLOAT, INT, fields(len(STATE_FIELDS)), F1, F1, F1,
        F2, F2, F3, B2, B2, B2, B2, B1, F2, F2, F2, F2, F2, F2, B2, F3, F2, B2)
def step(legs, scalars, tables, has_runway, points, init, drive, dt, substeps, s, steering,
         brake_left, brake_right, x, xdot, d, struck, over_load, collapsed, touched, off_runway,
         out_hg, out_dx, out_phi, out_tire, out_fv, out_fs, out_loaded, out_r, out_sums,
         events):
    """One frame of the gear for every member: the state (x, xdot, d and the watch's
    flags) updated in place, the outputs written; returns how many events were set."""
    n = x.shape[0]
    ug = np.empty((n, 3))
    vg = np.empty((n, 3))
    out_rate = np.empty((n, 3))
    count = 0
    for i in range(n):
        motion_g(legs, i, s, steering, out_hg, out_dx, out_rate, ug, vg, out_phi)
        oleotire(legs, tables, i, init, drive, dt, substeps, x, xdot, out_dx, out_rate,
                 out_tire, out_fv, out_loaded, out_fs)
        gear(legs, scalars, tables, i, s, brake_left, brake_right, ug, vg, out_phi, out_fv,
             drive, dt, d, out_r, out_sums)
        if drive:
            count += watch(legs, scalars, has_runway, points, i, s, out_loaded, out_r[2],
                           struck, over_load, collapsed, touched, off_runway, events)
    return count
