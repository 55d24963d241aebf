"""模擬視界信号発生部 (report §10) compiled: one frame of EYEPOINT (10.2.1)-(10.2.6) and
VISUAL (§10.1) for every member in one call (fspk_visual.model holds the settings and the
filters' state, and calls it).

Each member is computed on its own, in the order of operations of the numpy model this
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. The filters' common gain 1 - exp(-dt / tau) comes computed (the model's, by numpy, once
a frame length); pitch's, from V_EAS, is the kernel's (libm's exp).
"""
from __future__ import annotations

import math

from fspk_core.numerics.compiled import (BOOL, F1, F2, FLOAT, clamp, compiled, fields, interp,
                                         kernel)
from fspk_core.numerics.units import KT, RAD2DEG

# the airframe state's fields the kernel reads, in the order it takes them (a tuple)
STATE_FIELDS = ("x_e", "y_e", "z_e", "l1", "l2", "l3", "m1", "m2", "m3", "n1", "n2", "n3",
                "phi", "theta", "psi")
# the filtered channels (config/visual.yaml's full_scale), rows of the filters' state
CHANNELS = ("x", "y", "z", "theta", "phi", "psi")
THETA = 3
# the eyepoint's fields, rows of `out`
OUTPUTS = ("x_eye", "y_eye", "z_eye", "theta_eye", "phi_eye", "psi_eye", "x_vd", "y_vd", "z_vd",
           "theta_vd", "phi_vd", "psi_vd")
VD = 6                          # the first drive signal (x_vd): CHANNELS' order


@compiled
def eyepoint(eye, i, s, out):
    """EYEPOINT: the eye point moved by the body-to-earth rotation, consistent with
    (4.4.1)-(4.4.3) (as printed, (10.2.1)-(10.2.3) take the transposed elements)."""
    xcp, ycp, zcp = eye[0], eye[1], eye[2]
    out[0, i] = s[0][i] + s[3][i] * xcp + s[4][i] * ycp + s[5][i] * zcp       # (10.2.1)
    out[1, i] = s[1][i] + s[6][i] * xcp + s[7][i] * ycp + s[8][i] * zcp       # (10.2.2)
    out[2, i] = s[2][i] + s[9][i] * xcp + s[10][i] * ycp + s[11][i] * zcp     # (10.2.3)
    out[3, i], out[4, i], out[5, i] = s[13][i], s[12][i], s[14][i]             # (10.2.4)-(10.2.6)


@compiled
def visual(gain, dt, scales, pitch_eas, pitch_tau, start, i, eas, filt, out):
    """VISUAL: 0.5 s filters, pitch's from V_EAS (Fig. 10.1 in config/visual.yaml), and the
    camera drive's signals (value / full scale, clipped)."""
    tau_pitch = interp(eas[i] / KT, pitch_eas, pitch_tau, 0, pitch_eas.size)
    for k in range(len(CHANNELS)):
        # x, y, z as they are, the angles in degrees (theta, phi, psi: out's rows 3-5)
        v = out[k, i] if k < 3 else out[k, i] * RAD2DEG
        if start:
            filt[k, i] = v
        else:
            a = 1 - math.exp(-dt / tau_pitch) if k == THETA else gain
            filt[k, i] = filt[k, i] + a * (v - filt[k, i])
        out[VD + k, i] = clamp(filt[k, i] / scales[k], -1.0, 1.0)


@kernel(F1, FLOAT, FLOAT, F1, F1, F1, BOOL, fields(len(STATE_FIELDS)), F1, F2, F2)
def step(eye, gain, dt, scales, pitch_eas, pitch_tau, start, s, eas, filt, out):
    """One frame of the eyepoint for every member: the filters (filt: CHANNELS x members)
    updated in place (start: they take their inputs), the outputs written (out: OUTPUTS x
    members). gain: 1 - exp(-dt / tau) of every filter but pitch's."""
    for i in range(out.shape[1]):
        eyepoint(eye, i, s, out)
        visual(gain, dt, scales, pitch_eas, pitch_tau, start, i, eas, filt, out)
