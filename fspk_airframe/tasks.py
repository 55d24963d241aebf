"""The tasks of 機体運動計算部 (report §4), compiled: one member's arithmetic each, called by
the airframe's kernel (fspk_airframe.kernel), and array forms of some for the tests and
tools that compute a task alone.

SI throughout: forces in N, moments in N m, mass in kg (the report's kgf and kgf s^2/m
cancel in every equation, so the equations are unchanged).
"""
from __future__ import annotations

import math

import numpy as np

from fspk_core.numerics.compiled import clamp, compiled, maximum
from fspk_core.numerics.units import G0, RAD2DEG

HALF_PI = np.pi / 2
V_MIN = 1.0          # m/s: below this the flow angles and rates are held at zero
# the airframe's state (its model's `state`, InitialState.state)
STATE_KEYS = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x_e", "y_e", "z_e")
# what `dcosine` and `quaternion_dcosine` give, in order (and the Euler angles after them)
COSINES = ("l1", "l2", "l3", "m1", "m2", "m3", "n1", "n2", "n3", "cphi", "sphi", "cthe", "sthe",
           "cpsi", "spsi")
MOTION = ("a_x", "a_y", "a_z", "u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")
ANGLES = ("alpha_body", "beta_body", "alpha_ref_deg", "beta_ref_deg", "alpha_dot", "beta_dot",
          "p_hat", "q_hat", "r_hat", "alpha_hat", "beta_hat", "cos_alpha", "sin_alpha")
AIR_FORCES = ("x_a", "y_a", "z_a", "l_a", "m_a", "n_a")


@compiled
def turn(before, after):
    """The angle turned from `before` to `after` the short way round, in (-pi, pi] [rad]:
    a heading or a four-quadrant alpha is continuous through +-180 deg. The angle of
    exp(i d), whose imaginary part is 0 + d (a zero's sign as numpy's 1j * d gives it)."""
    d = 0.0 + (after - before)
    return math.atan2(math.sin(d), math.cos(d))


@compiled
def motion(x, y, z, l, m, n, u, v, w, p, q, r, n1, n2, n3, mass, ix, iy, iz, ixz):
    """TASK MOTION (4.1.1)-(4.1.9): accelerations and body-rate derivatives (MOTION's
    order). (4.1.7) and (4.1.9) each contain the other's result; they are solved together
    here rather than with last frame's value."""
    ax, ay, az = x / mass, y / mass, z / mass                           # (4.1.1)-(4.1.3)
    ud = ax - q * w + r * v + n1 * G0                                   # (4.1.4)
    vd = ay - r * u + p * w + n2 * G0                                   # (4.1.5)
    wd = az - p * v + q * u + n3 * G0                                   # (4.1.6)
    a = (l - (iz - iy) * q * r + ixz * p * q) / ix                      # (4.1.7) less R-dot
    b = (n - (iy - ix) * p * q - ixz * q * r) / iz                      # (4.1.9) less P-dot
    pd = (a + b * ixz / ix) / (1.0 - ixz * ixz / (ix * iz))
    rd = b + pd * ixz / iz
    qd = (m - (ix - iz) * r * p + ixz * (r * r - p * p)) / iy           # (4.1.8)
    return ax, ay, az, ud, vd, wd, pd, qd, rd


@compiled
def euler(p, q, r, cphi, sphi, cthe, sthe):
    """TASK EULER (4.2.1)-(4.2.3): (phi-dot, theta-dot, psi-dot)."""
    # at theta = +-90 deg the rates are infinite: held finite (they are outputs; the attitude
    # itself goes on through the quaternion outside the fixed-point frame)
    psid = (r * cphi + q * sphi) / maximum(cthe, 1e-6)                  # (4.2.1)
    phid = p + psid * sthe                                              # (4.2.2)
    thed = q * cphi - r * sphi                                          # (4.2.3)
    return phid, thed, psid


@compiled
def dcosine(phi, theta, psi, principal):
    """TASK DCOSINE (4.3.1)-(4.3.9) (COSINES). With `principal` (the fixed-point frame),
    pitch and bank enter the trigonometry within +-pi/2, as the report's SINO/COSO serve
    principal values only; in floating point every attitude. Heading is unlimited."""
    ph = clamp(phi, -HALF_PI, HALF_PI) if principal else phi
    th = clamp(theta, -HALF_PI, HALF_PI) if principal else theta
    cphi, sphi, cthe, sthe = math.cos(ph), math.sin(ph), math.cos(th), math.sin(th)
    cpsi, spsi = math.cos(psi), math.sin(psi)
    return (cpsi * cthe,                                                # (4.3.1)
            cpsi * sthe * sphi - spsi * cphi,                           # (4.3.2)
            cpsi * sthe * cphi + spsi * sphi,                           # (4.3.3)
            spsi * cthe,                                                # (4.3.4)
            spsi * sthe * sphi + cpsi * cphi,                           # (4.3.5)
            spsi * sthe * cphi - cpsi * sphi,                           # (4.3.6)
            -sthe,                                                      # (4.3.7)
            cthe * sphi,                                                # (4.3.8)
            cthe * cphi,                                                # (4.3.9)
            cphi, sphi, cthe, sthe, cpsi, spsi)


# ---- attitude as a quaternion (floating point; the report integrates Euler angles) -------
# EULER (4.2.1)-(4.2.3) is singular at theta = +-90 deg, and DCOSINE's principal values
# cannot represent an inverted aircraft; outside the fixed-point frame the attitude is
# propagated as the quaternion q = (q0, q1, q2, q3) of the same 3-2-1 (psi, theta, phi)
# rotation, and the report's angles and direction cosines are read from it.
@compiled
def quaternion(phi, theta, psi):
    c1, s1 = math.cos(psi / 2), math.sin(psi / 2)
    c2, s2 = math.cos(theta / 2), math.sin(theta / 2)
    c3, s3 = math.cos(phi / 2), math.sin(phi / 2)
    return (c1 * c2 * c3 + s1 * s2 * s3, c1 * c2 * s3 - s1 * s2 * c3,
            c1 * s2 * c3 + s1 * c2 * s3, s1 * c2 * c3 - c1 * s2 * s3)


@compiled
def quaternion_rate(q0, q1, q2, q3, p, q, r):
    """dq/dt = q (x) (0, p, q, r) / 2: the body rates of MOTION turn the attitude."""
    return (0.5 * (-q1 * p - q2 * q - q3 * r), 0.5 * (q0 * p + q2 * r - q3 * q),
            0.5 * (q0 * q + q3 * p - q1 * r), 0.5 * (q0 * r + q1 * q - q2 * p))


@compiled
def normalized(q0, q1, q2, q3):
    """The quaternion over its norm (the norm summed from +0.0, as numpy's sum)."""
    norm = math.sqrt(0.0 + q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
    return q0 / norm, q1 / norm, q2 / norm, q3 / norm


@compiled
def quaternion_dcosine(q0, q1, q2, q3):
    """(4.3.1)-(4.3.9)'s direction cosines from the quaternion (COSINES), and the Euler
    angles (phi, theta, psi)."""
    q0, q1, q2, q3 = normalized(q0, q1, q2, q3)
    l1, l2 = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 - q0 * q3)
    l3, m1 = 2 * (q1 * q3 + q0 * q2), 2 * (q1 * q2 + q0 * q3)
    m2, m3 = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * (q2 * q3 - q0 * q1)
    n1, n2 = 2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1)
    n3 = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
    phi = math.atan2(n2, n3)
    theta = math.asin(clamp(-n1, -1.0, 1.0))
    psi = math.atan2(m1, l1)
    return (l1, l2, l3, m1, m2, m3, n1, n2, n3, math.cos(phi), math.sin(phi), math.cos(theta),
            math.sin(theta), math.cos(psi), math.sin(psi), phi, theta, psi)


@compiled
def earth(u, v, w, l1, l2, l3, m1, m2, m3, n1, n2, n3):
    """TASK EARTH (4.4.1)-(4.4.3)."""
    return (l1 * u + l2 * v + l3 * w,
            m1 * u + m2 * v + m3 * w,
            n1 * u + n2 * v + n3 * w)


@compiled
def flowangl(ua, va, wa, pa, qa, ra, tas, xcg, zcg, b, cbar, alpha_prev, beta_prev, dt, first):
    """TASK FLOWANGL (4.6.1)-(4.6.14) (ANGLES, then alpha and beta at the reference point).
    alpha_prev/beta_prev: the reference-point angles of the frame before, for the backward
    differences (4.6.8)-(4.6.9); `first` (no earlier frame, or DRIVE = 0) gives zero
    rates."""
    moving = tas > V_MIN
    vt = tas if moving else V_MIN
    # (4.6.1), (4.6.3) with the four-quadrant arctangent: the report's principal value
    # tan^-1(W/U) turns alpha by 180 deg when U_a < 0 (flow from behind: a tail wind at
    # taxi, a tumble); docs/report-gaps.md
    alpha_a = beta_a = alpha = beta = 0.0
    if moving:
        alpha_a = math.atan2(wa, ua)                                            # (4.6.1)
        beta_a = math.asin(clamp(va / vt, -1.0, 1.0))                           # (4.6.2)
        alpha = math.atan2(wa - xcg * qa, ua)                                   # (4.6.3)
        beta = math.asin(clamp((va + xcg * ra - zcg * pa) / vt, -1.0, 1.0))     # (4.6.4)
    ca, sa = math.cos(alpha_a), math.sin(alpha_a)
    pw = pa * ca + ra * sa                                                      # (4.6.5)
    qw = qa                                                                     # (4.6.6)
    rw = ra * ca - pa * sa                                                      # (4.6.7)
    ad = bd = 0.0
    if not first:
        # the four-quadrant alpha is continuous through +-180 deg (a tail wind): its
        # difference is taken the short way round, or a flow from behind flipping from
        # +179 to -179 deg reads as -358 deg in a frame and C_m,alpha-dot explodes
        ad = turn(alpha_prev, alpha) / dt                                       # (4.6.8)
        bd = (beta - beta_prev) / dt                                            # (4.6.9)
    # below V_MIN the non-dimensional rates are held at zero, as the flow angles are: a rate
    # over a vanishing airspeed is not a flow quantity (docs/report-gaps.md)
    k = 1.0 / (2 * vt) if moving else 0.0
    return (alpha_a, beta_a, alpha * RAD2DEG, beta * RAD2DEG, ad, bd,
            pw * b * k,                                                         # (4.6.10)
            qw * cbar * k,                                                      # (4.6.11)
            rw * b * k,                                                         # (4.6.12)
            ad * cbar * k,                                                      # (4.6.13)
            bd * b * k,                                                         # (4.6.14)
            ca, sa, alpha, beta)


@compiled
def airforce(cl, cd, cm, cy, croll, cn, qbar_s, cos_a, sin_a, b, cbar):
    """TASK AIRFORCE (4.7.1)-(4.7.6): wind-axis coefficients to body-axis forces."""
    return ((-cd * cos_a + cl * sin_a) * qbar_s,                        # (4.7.1)
            cy * qbar_s,                                                # (4.7.2)
            (-cl * cos_a - cd * sin_a) * qbar_s,                        # (4.7.3)
            (croll * cos_a - cn * sin_a) * qbar_s * b,                  # (4.7.4)
            cm * qbar_s * cbar,                                         # (4.7.5)
            (cn * cos_a + croll * sin_a) * qbar_s * b)                  # (4.7.6)


# ---- array forms: a task alone over arrays (the tests, tools), element by element --------
def direction_cosines(phi, theta, psi, principal: bool = True) -> dict:
    """DCOSINE (4.3.1)-(4.3.9) of arrays: {COSINES: arrays}."""
    return dict(zip(COSINES, _dcosine(phi, theta, psi, bool(principal))))


def motion_derivatives(s, f, c) -> dict:
    """MOTION (4.1.1)-(4.1.9) of arrays. s: state (u v w p q r, n1 n2 n3); f: total forces
    and moments (x y z l m n); c: constants (MASS, IX, IY, IZ, IXZ)."""
    return dict(zip(MOTION, _motion(
        *(f[k] for k in ("x", "y", "z", "l", "m", "n")),
        *(s[k] for k in ("u", "v", "w", "p", "q", "r", "n1", "n2", "n3")),
        *(c[k] for k in ("MASS", "IX", "IY", "IZ", "IXZ")))))


def euler_rates(s):
    """EULER (4.2.1)-(4.2.3) of arrays: (phi-dot, theta-dot, psi-dot)."""
    return _euler(*(s[k] for k in ("p", "q", "r", "cphi", "sphi", "cthe", "sthe")))


def earth_rates(s):
    """EARTH (4.4.1)-(4.4.3) of arrays."""
    return _earth(*(s[k] for k in ("u", "v", "w", "l1", "l2", "l3", "m1", "m2", "m3", "n1",
                                   "n2", "n3")))


def flow_angles(air, c, alpha_prev, beta_prev, dt, first: bool):
    """FLOWANGL (4.6.1)-(4.6.14) of arrays: ({ANGLES: arrays}, alpha, beta)."""
    *angles, alpha, beta = _flowangl(
        *(air[k] for k in ("u_a", "v_a", "w_a", "p_a", "q_a", "r_a", "tas")), c["XCG"],
        c["ZCG"], c["SPAN"], c["MAC"], alpha_prev, beta_prev, dt, bool(first))
    return dict(zip(ANGLES, angles)), alpha, beta


def air_forces(coef, qbar_s, cos_a, sin_a, c) -> dict:
    """AIRFORCE (4.7.1)-(4.7.6) of arrays (or numbers). coef: (C_L, C_D, C_m, C_Y, C_l,
    C_n)."""
    return dict(zip(AIR_FORCES, _airforce(*coef, qbar_s, cos_a, sin_a, c["SPAN"], c["MAC"])))


_dcosine = np.vectorize(dcosine, otypes=[float] * len(COSINES))
_motion = np.vectorize(motion, otypes=[float] * len(MOTION))
_euler = np.vectorize(euler, otypes=[float] * 3)
_earth = np.vectorize(earth, otypes=[float] * 3)
_flowangl = np.vectorize(flowangl, otypes=[float] * (len(ANGLES) + 2))
_airforce = np.vectorize(airforce, otypes=[float] * len(AIR_FORCES))
