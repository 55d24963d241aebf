"""機体運動計算部 (report §4) compiled: one frame of the airframe for every member in one call
(fspk_airframe.model holds the data and the state, draws the turbulence's noise, names the
trim's statuses and calls it).

Frame k (DESIGN §2): the forces at state k-1 from the inputs of frame k-1 (AIRFORCE, FORCE,
MOTION); in INIT frames TRIM:SET's feedback and the state at the trim point, else Adams-
Bashforth 2 to state k (MOTION, EULER or the attitude quaternion, EARTH); then DCOSINE, WIND,
AIRFLOW, FLOWANGL, EULER and EARTH describe frame k. Each member is computed on its own, in
the order of operations of the numpy model this replaced, so one aircraft in the graph and
the same aircraft as a batch member give the same bits.
"""
from __future__ import annotations

import math

from fspk_core.numerics.compiled import (B1, B2, BOOL, F1, F2, F3, FLOAT, INT, clamp, compiled,
                                         fields, kernel, minimum)
from fspk_core.numerics.units import DEG

from . import trim, wind
from .atmosphere import H_MAX, H_MIN, RHO0, standard
from .tasks import (AIR_FORCES, ANGLES, MOTION, STATE_KEYS, airforce, dcosine, earth, euler,
                    flowangl, motion, normalized, quaternion, quaternion_dcosine,
                    quaternion_rate, turn)

# `consts`: the aircraft's constants the tasks read
CONSTANTS = ("MASS", "IX", "IY", "IZ", "IXZ", "S", "SPAN", "MAC", "XCG", "ZCG")
MASS, IX, IY, IZ, IXZ, S, SPAN, MAC, XCG, ZCG = range(len(CONSTANTS))
# the state's fields (STATE_KEYS) as `step` takes them
U, V, W, P, Q, R, PHI, THETA, PSI, X_E, Y_E, Z_E = range(len(STATE_KEYS))
# the inputs of frame k-1 the forces take, (input, field) as `step` takes them
FORCE_INPUTS = tuple((topic, field) for topic, names in (
    ("aero", ("c_l", "c_d", "c_m", "c_y", "c_roll", "c_n")),
    ("gear", ("x_g", "y_g", "z_g", "l_g", "m_g", "n_g")), ("engine", ("x_t", "z_t")))
    for field in names)
CL, CD, CM, CY, CROLL, CN, XG, YG, ZG, LG, MG, NG, XT, ZT = range(len(FORCE_INPUTS))
# the air data of frame k-1 the forces take, and the cockpit's fields TRIM:SET reads
AIR_BEFORE = ("qbar_s", "cos_alpha", "sin_alpha")
COCKPIT = ("autopilot_flap", "autopilot_spoiler", "flap_cp_deg", "speedbrake_cp_deg")
# rows of the integrators' history `ab` (f_{k-2} of AB2) and their flags in `primed`
AB_MOTION, AB_EULER, AB_EARTH, AB_ATTITUDE = 0, 6, 9, 12
AB_ROWS = 16
MOTION_AB2, EULER_AB2, EARTH_AB2, ATTITUDE_AB2 = range(4)

# the outputs, by topic, as rows of `out`
STATE_OUT = STATE_KEYS + ("l1", "l2", "l3", "m1", "m2", "m3", "n1", "n2", "n3", "phi_dot",
                          "theta_dot", "psi_dot", "x_e_dot", "y_e_dot", "z_e_dot", "h", "hg")
AIR_OUT = ("rho", "temperature", "pressure", "sound_speed", "u_a", "v_a", "w_a", "p_a", "q_a",
           "r_a", "tas", "eas", "mach", "qbar", "qbar_s") + ANGLES + wind.FIELDS
TRIM_OUT = ("u0", "w0", "theta0", "x0", "y0", "z0", "throttle_pct", "elevator", "stabilizer",
            "flap", "spoiler", "residual_u_dot", "residual_w_dot", "residual_q_dot",
            "residual_gamma")
FORCES_OUT = AIR_FORCES + ("x", "y", "z", "l", "m", "n") + MOTION
STATE_ROW = 0
AIR_ROW = STATE_ROW + len(STATE_OUT)
TRIM_ROW = AIR_ROW + len(AIR_OUT)
FORCES_ROW = TRIM_ROW + len(TRIM_OUT)
ROWS = FORCES_ROW + len(FORCES_OUT)
N_STATE, N_WIND, N_FORCES = len(STATE_KEYS), len(wind.FIELDS), len(FORCES_OUT)
H_ROW = STATE_OUT.index("h")
# `flags`: converged, on_ground
CONVERGED, ON_GROUND = 0, 1
# the trim's rows its output copies (x0 .. spoiler, the residuals), in TRIM_OUT's order
TRIM_COPIED = (trim.X0, trim.Y0, trim.Z0, trim.THROTTLE, trim.ELEVATOR, trim.STABILIZER,
               trim.FLAP, trim.SPOILER, trim.RESIDUAL, trim.RESIDUAL + 1, trim.RESIDUAL + 2,
               trim.RESIDUAL + 3)
N_COPIED = len(TRIM_COPIED)


@compiled
def cosines(s, quat, i, principal):
    """DCOSINE of member i: from its Euler angles in the fixed-point frame, else from its
    quaternion (tasks.COSINES, then the Euler angles the quaternion gives)."""
    if principal:
        return dcosine(s[PHI][i], s[THETA][i], s[PSI][i], True) + (s[PHI][i], s[THETA][i],
                                                                    s[PSI][i])
    return quaternion_dcosine(quat[0, i], quat[1, i], quat[2, i], quat[3, i])


@compiled
def derivatives(c, s, i, d, f, before, out):
    """AIRFORCE (4.7), FORCE (4.8) and MOTION (4.1) of member i at state k-1 (d: its
    cosines; f: the inputs of frame k-1, FORCE_INPUTS; before: AIR_BEFORE of frame k-1), written
    to out's FORCES_OUT; returns MOTION's derivatives."""
    fa = airforce(f[CL][i], f[CD][i], f[CM][i], f[CY][i], f[CROLL][i], f[CN][i], before[0][i],
                  before[1][i], before[2][i], c[SPAN], c[MAC])
    ft = (fa[0] + f[XG][i] + f[XT][i],                                  # (4.8.1)
          fa[1] + f[YG][i],                                             # (4.8.2)
          fa[2] + f[ZG][i] + f[ZT][i],                                  # (4.8.3)
          fa[3] + f[LG][i],                                             # (4.8.4)
          fa[4] + f[MG][i],                                             # (4.8.5)
          fa[5] + f[NG][i])                                             # (4.8.6)
    der = motion(ft[0], ft[1], ft[2], ft[3], ft[4], ft[5], s[U][i], s[V][i], s[W][i], s[P][i],
                 s[Q][i], s[R][i], d[6], d[7], d[8], c[MASS], c[IX], c[IY], c[IZ], c[IXZ])
    values = fa + ft + der
    for k in range(N_FORCES):
        out[FORCES_ROW + k, i] = values[k]
    return der


@compiled
def ab2(x, f, ab, row, i, primed, dt):
    """AB2J / AB2K (fspk_core.numerics.integrators.AB2) of one element: x + dt (3/2 f_{k-1}
    - 1/2 f_{k-2}), the first step Euler's (f_{k-2} = f_{k-1}); f kept in ab for the next."""
    prev = ab[row, i] if primed else f
    ab[row, i] = f
    return x + dt * (1.5 * f - 0.5 * prev)


# (over 60 lines: the three integrators of §4 on one member's state, one statement each)
@compiled
def integrate(s, quat, ab, primed, i, d, der, dt, principal, view):
    """Member i from state k-1 to state k (d: its cosines at k-1; der: MOTION's
    derivatives there): MOTION and EARTH by AB2; EULER by AB2 in the fixed-point frame, else
    the same step on the attitude quaternion, whose Euler angles become the state's."""
    u, v, w, p, q, r = s[U][i], s[V][i], s[W][i], s[P][i], s[Q][i], s[R][i]
    phi, theta, psi = s[PHI][i], s[THETA][i], s[PSI][i]
    fe = euler(p, q, r, d[9], d[10], d[11], d[12])
    fx, fy, fz = earth(u, v, w, d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8])
    if not view:                   # VIEW = 0: the forward motion (X_E, Y_E) waits
        fx, fy = 0.0, 0.0
    m = primed[MOTION_AB2]                                      # MOTION, AB2J
    s[U][i] = ab2(u, der[3], ab, AB_MOTION, i, m, dt)
    s[V][i] = ab2(v, der[4], ab, AB_MOTION + 1, i, m, dt)
    s[W][i] = ab2(w, der[5], ab, AB_MOTION + 2, i, m, dt)
    s[P][i] = ab2(p, der[6], ab, AB_MOTION + 3, i, m, dt)
    s[Q][i] = ab2(q, der[7], ab, AB_MOTION + 4, i, m, dt)
    s[R][i] = ab2(r, der[8], ab, AB_MOTION + 5, i, m, dt)
    if principal:                                               # EULER, AB2J
        e = primed[EULER_AB2]
        s[PHI][i] = ab2(phi, fe[0], ab, AB_EULER, i, e, dt)
        s[THETA][i] = ab2(theta, fe[1], ab, AB_EULER + 1, i, e, dt)
        s[PSI][i] = ab2(psi, fe[2], ab, AB_EULER + 2, i, e, dt)
    else:                                                       # the same step on the quaternion
        a = primed[ATTITUDE_AB2]
        fq = quaternion_rate(quat[0, i], quat[1, i], quat[2, i], quat[3, i], p, q, r)
        q0 = ab2(quat[0, i], fq[0], ab, AB_ATTITUDE, i, a, dt)
        q1 = ab2(quat[1, i], fq[1], ab, AB_ATTITUDE + 1, i, a, dt)
        q2 = ab2(quat[2, i], fq[2], ab, AB_ATTITUDE + 2, i, a, dt)
        q3 = ab2(quat[3, i], fq[3], ab, AB_ATTITUDE + 3, i, a, dt)
        quat[0, i], quat[1, i], quat[2, i], quat[3, i] = normalized(q0, q1, q2, q3)
        dq = quaternion_dcosine(quat[0, i], quat[1, i], quat[2, i], quat[3, i])
        s[PHI][i], s[THETA][i] = dq[15], dq[16]
        # heading stays continuous (unlimited, as EULER's): the turn since the last frame
        s[PSI][i] = psi + turn(psi, dq[17])
    e = primed[EARTH_AB2]                                       # EARTH, AB2K
    s[X_E][i] = ab2(s[X_E][i], fx, ab, AB_EARTH, i, e, dt)
    s[Y_E][i] = ab2(s[Y_E][i], fy, ab, AB_EARTH + 1, i, e, dt)
    s[Z_E][i] = ab2(s[Z_E][i], fz, ab, AB_EARTH + 2, i, e, dt)


@compiled
def trim_state(s, quat, t, given, i, kind, xw, yw, zw):
    """INIT: member i at its trim point (or its given state), its quaternion from there."""
    if kind == trim.GIVEN:
        for k in range(N_STATE):
            s[k][i] = given[k, i]
    else:
        s[U][i], s[V][i], s[W][i], s[THETA][i], s[PSI][i] = trim.point(t, i, kind, xw, yw, zw)
        s[P][i] = s[Q][i] = s[R][i] = s[PHI][i] = 0.0
        s[X_E][i], s[Y_E][i], s[Z_E][i] = t[trim.X0, i], t[trim.Y0, i], t[trim.Z0, i]
    attitude_of(s, quat, i)


@compiled
def attitude_of(s, quat, i):
    """The attitude quaternion of member i from its Euler angles (the integrators begin
    anew)."""
    quat[0, i], quat[1, i], quat[2, i], quat[3, i] = quaternion(s[PHI][i], s[THETA][i],
                                                                s[PSI][i])


@compiled
def configure(t, i, how, ck):
    """DF:TRM, DS:TRM of member i (Table 3.1): the cockpit's levers DF:CP, DS:CP when the
    initial values come from the cockpit (LEVERS); otherwise the request less what the
    engaged SCAS and DCS command on the flap and the spoiler (DFSCAS + DFDCS, DSSCAS +
    DSDCS: CONNECTOR sums them in, so the surfaces are at the requested configuration)."""
    if how == trim.LEVERS:
        t[trim.FLAP, i] = ck[2][i] * DEG
        t[trim.SPOILER, i] = ck[3][i] * DEG
    elif how == trim.REQUEST:
        t[trim.FLAP, i] = t[trim.REQ_FLAP, i] - ck[0][i]
        t[trim.SPOILER, i] = t[trim.REQ_SPOILER, i] - ck[1][i]


# (over 60 lines: AIRFLOW's and the outputs' statements, one a quantity, in the report's order)
@compiled
def describe(c, s, i, d, air, strict, first, dt, alpha_prev, beta_prev, out):
    """AIRFLOW (4.5.1)-(4.5.10) with the standard atmosphere (Fig. 4.5), FLOWANGL (4.6), EULER
    (4.2) and EARTH (4.4) of member i at state k (d: its cosines; air: WIND's outputs,
    wind.FIELDS), written to out's STATE_OUT and AIR_OUT. Not strict (batch runs): an
    aircraft that left the atmosphere's range sees its nearest edge, so one diverging
    member does not stop the others. Returns whether its altitude is out of range."""
    u, v, w, p, q, r = s[U][i], s[V][i], s[W][i], s[P][i], s[Q][i], s[R][i]
    ua, va, wa = u - air[0], v - air[1], w - air[2]
    pa, qa, ra = p - air[3], q - air[4], r - air[5]
    h = -s[Z_E][i]
    outside = not (h >= H_MIN and h <= H_MAX)          # NaN and infinities fail it too
    hh = h
    if not strict:
        hh = clamp(0.0 if h != h else h, H_MIN, H_MAX)  # NaN -> 0, +-inf clamped
    t, pressure, rho, cs = standard(hh)
    tas = math.sqrt(ua * ua + va * va + wa * wa)                        # (4.5.7)
    eas = math.sqrt(rho / RHO0) * tas                                   # (4.5.8)
    mach = tas / cs                                                     # (4.5.9)
    qq = 0.5 * rho * tas * tas                                          # (4.5.10)
    flow = flowangl(ua, va, wa, pa, qa, ra, tas, c[XCG], c[ZCG], c[SPAN], c[MAC],
                    alpha_prev[i], beta_prev[i], dt, first)
    alpha_prev[i], beta_prev[i] = flow[13], flow[14]
    values = (rho, t, pressure, cs, ua, va, wa, pa, qa, ra, tas, eas, mach, qq, qq * c[S])
    for k in range(15):
        out[AIR_ROW + k, i] = values[k]
    for k in range(13):
        out[AIR_ROW + 15 + k, i] = flow[k]
    for k in range(N_WIND):
        out[AIR_ROW + 28 + k, i] = air[k]
    for k in range(N_STATE):
        out[STATE_ROW + k, i] = s[k][i]
    for k in range(9):
        out[STATE_ROW + 12 + k, i] = d[k]
    rates = (euler(p, q, r, d[9], d[10], d[11], d[12])
             + earth(u, v, w, d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8]))
    for k in range(6):
        out[STATE_ROW + 21 + k, i] = rates[k]
    out[STATE_ROW + 27, i] = h
    out[STATE_ROW + 28, i] = minimum(h, 30.0)
    return outside


@compiled
def trim_out(t, given, g, i, kind, xw, yw, zw, out, flags):
    """TRIM:SET's outputs of member i (TRIM_OUT; flags: converged, on the ground)."""
    if kind == trim.GIVEN:
        u0, w0, theta0 = given[U, i], given[W, i], given[THETA, i]
    else:
        u0, _, w0, theta0, _ = trim.point(t, i, kind, xw, yw, zw)
    out[TRIM_ROW, i], out[TRIM_ROW + 1, i], out[TRIM_ROW + 2, i] = u0, w0, theta0
    for k in range(N_COPIED):
        out[TRIM_ROW + 3 + k, i] = t[TRIM_COPIED[k], i]
    flags[CONVERGED, i] = t[trim.SETTLED, i] >= g[trim.SETTLE]
    flags[ON_GROUND, i] = kind == trim.GROUND


# (over 60 lines: the frame's phases in the order of §4's tasks, each a call)
@kernel(F1, F1, FLOAT, BOOL, BOOL, BOOL, BOOL, BOOL, BOOL, BOOL, BOOL, INT, INT, FLOAT, FLOAT,
        FLOAT, fields(len(STATE_KEYS)), F2, F2, B1, F2, F2, F1, F2, F3, F1, BOOL, FLOAT, FLOAT,
        FLOAT, FLOAT, FLOAT, FLOAT, F1, fields(len(AIR_BEFORE)), F1, F1,
        fields(len(FORCE_INPUTS)), F1,
        fields(len(COCKPIT)), F2, B2)
def step(c, g, dt, init, advance, principal, have_prev, was_run, view, strict, first, kind,
         how, xw, yw, zw, s, quat, ab, primed, t, given, codes, f, noise, sigma, turb, wind_x,
         wind_y, wind_z, udg, wdg, count, tas_before, before, alpha_prev, beta_prev, inputs,
         alpha_max_deg, ck, out, flags):
    """One frame of the airframe for every member: the state (s, quat, ab, primed, the trim's
    rows t, the wind's filters f, alpha_prev, beta_prev) updated in place, the outputs
    written (out: rows of STATE_OUT, AIR_OUT, TRIM_OUT, FORCES_OUT; flags); xw, yw, zw: the
    steady wind the trim was set in, wind_x, wind_y, wind_z: the wind's now, udg, wdg: the
    step gusts; codes: the trim feedback's status codes (trim.UNCHANGED where none ran).
    Returns the first member whose altitude is outside the atmosphere when `strict`, else
    -1."""
    n = quat.shape[1]
    if init or (have_prev and not was_run):     # the integrators begin anew
        for k in range(4):
            primed[k] = False
    bad = -1
    for i in range(n):
        codes[i] = trim.UNCHANGED
        d = cosines(s, quat, i, principal)           # at state k-1
        der = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        if have_prev:
            der = derivatives(c, s, i, d, inputs, before, out)
        if init:
            if have_prev and kind == trim.AIR:
                alpha_max = alpha_max_deg[min(i, alpha_max_deg.size - 1)] * DEG
                codes[i] = trim.feedback(t, i, g, der[3], der[5], der[7], before[0][i],
                                         principal, alpha_max)
            elif have_prev and kind == trim.GROUND:
                codes[i] = trim.ground_feedback(t, i, g, der[3], der[5], der[7], principal)
            configure(t, i, how, ck)
            trim_state(s, quat, t, given, i, kind, xw, yw, zw)
        elif have_prev:
            if not was_run:
                attitude_of(s, quat, i)
            integrate(s, quat, ab, primed, i, d, der, dt, principal, view)
        d = cosines(s, quat, i, principal)           # at state k
        # WIND runs before AIRFLOW (Table 3.2): its V_TAS is the frame before's
        # (4.10.1)-(4.10.6)
        air = wind.member(f, i, noise, dt, tas_before[i], -s[Z_E][i], c[SPAN], sigma[i],
                          advance, turb, wind_x, wind_y, wind_z, udg, wdg, count, d[0], d[1],
                          d[2], d[3], d[4], d[5], d[6], d[7], d[8])
        if describe(c, s, i, d, air, strict, first, dt, alpha_prev, beta_prev, out):
            if strict and bad < 0:
                bad = i
        trim_out(t, given, g, i, kind, xw, yw, zw, out, flags)
    if have_prev and not init:
        primed[MOTION_AB2] = primed[EARTH_AB2] = True
        primed[EULER_AB2 if principal else ATTITUDE_AB2] = True
    return bad


@kernel(fields(len(STATE_KEYS)), F2)
def attitude(s, quat):
    """The attitude quaternion of every member from its Euler angles (the state set anew)."""
    for i in range(quat.shape[1]):
        attitude_of(s, quat, i)
