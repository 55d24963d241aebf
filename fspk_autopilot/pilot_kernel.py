"""The scripted pilot compiled: one frame of cockpit/pilot for every member in one call
(fspk_autopilot.pilot holds its script and state and calls it).

Each member is computed on its own, in the order of operations of the numpy pilot this
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. A time history is numpy's `np.interp` at the frame's time (`interp`), the same for
every member.
"""
from __future__ import annotations

import numba

from fspk_core.numerics.compiled import B1, B2, BOOL, F1, F2, FLOAT, INT, clamp, interp, kernel
from fspk_core.numerics.units import KT, RAD2DEG

# the normalised analog inputs of PilotInputs (Table 8.1), the rows of `out`
SIGNALS = ("column", "wheel", "pedal", "throttle", "fpc", "flap_lever", "speedbrake",
           "aileron_trim", "rudder_trim", "steering")
COLUMN, THROTTLE, FLAP_LEVER, SPEEDBRAKE, STEERING = 0, 3, 5, 6, 9
BRAKES = len(SIGNALS)          # a time history's target: the brakes (on above 0.5)
# `scalars`: the levers' ranges, the rotation, the brakes' delay, the tiller's gains
(DT_MIN, DT_MAX, USB80, DS_MAX, VR_KT, PITCH_DEG, GAIN_PER_DEG, RATE_GAIN_PER_DEG_S,
 BRAKE_DELAY, STEER_PER_DEG, STEER_PER_M, STEER_PER_M_S, STEER_MAX) = range(13)
SCALARS = 13

I1 = numba.int64[::1]


@kernel(F1, BOOL, BOOL, BOOL, BOOL, BOOL, INT, FLOAT, FLOAT, I1, I1, I1, F1, F1, F1, F1, F1,
        F1, F1, F1, F1, F1, F1, B2, B1, F1, F2, B1)
def step(scalars, hold_trim, rotate, brake_delay, steer, has_gear, drive, t, dt, rows,
         starts, counts, times, values, trim_throttle, trim_flap, trim_spoiler, theta, q, eas,
         psi, y_e, y_e_dot, on_ground, rotating, ground_time, out, brakes):
    """One frame of the pilot for every member: the levers held at the trim, the time
    histories (rows: each one's signal or BRAKES, its points from starts over counts), the
    rotation, the brakes after touchdown, the tiller; rotating and ground_time updated,
    out (SIGNALS x members, zero where nothing moves a signal) and brakes written."""
    c = scalars
    for i in range(out.shape[1]):
        if hold_trim:
            out[THROTTLE, i] = (trim_throttle[i] - c[DT_MIN]) / (c[DT_MAX] - c[DT_MIN])
            out[FLAP_LEVER, i] = trim_flap[i] / c[USB80]
            out[SPEEDBRAKE, i] = trim_spoiler[i] / c[DS_MAX]
        brakes[i] = False
        for k in range(rows.shape[0]):
            v = interp(t, times, values, starts[k], counts[k]) + 0.0
            if rows[k] == BRAKES:
                brakes[i] = v > 0.5
            else:
                out[rows[k], i] = v
        if rotate and drive:
            # from V_R the pilot pulls toward the take-off attitude and holds it, easing off
            # with the pitch rate so the attitude is reached without overshoot
            vr = c[VR_KT] * KT
            pull = clamp(c[GAIN_PER_DEG] * (c[PITCH_DEG] - theta[i] * RAD2DEG)
                         - c[RATE_GAIN_PER_DEG_S] * q[i] * RAD2DEG, -1.0, 1.0)
            rotating[i] = rotating[i] or eas[i] >= vr
            if rotating[i]:
                out[COLUMN, i] = pull
        mains = has_gear and on_ground[i, 1] and on_ground[i, 2]
        if brake_delay:
            ground_time[i] = ground_time[i] + dt if mains else 0.0
            brakes[i] = brakes[i] or ground_time[i] > c[BRAKE_DELAY]
        if steer and mains:
            # the tiller (+ turns right) against heading, offset and drift: the rudder loses
            # its grip as the aircraft slows and a crosswind weathervanes it
            tiller = -(c[STEER_PER_DEG] * psi[i] * RAD2DEG + c[STEER_PER_M] * y_e[i]
                       + c[STEER_PER_M_S] * y_e_dot[i])
            out[STEERING, i] = clamp(tiller, -c[STEER_MAX], c[STEER_MAX])
