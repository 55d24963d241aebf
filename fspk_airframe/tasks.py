"""The tasks of 機体運動計算部 (report §4) as plain numpy functions, batch axis first.

SI throughout: forces in N, moments in N m, mass in kg (the report's kgf and kgf s^2/m
cancel in every equation, so the equations are unchanged).
"""
from __future__ import annotations

import numpy as np

from fspk_core.numerics.units import G0, RAD2DEG
from fspk_core.numerics.limits import clamp
from fspk_core.numerics.stacking import rows

from .atmosphere import H_MAX, H_MIN, RHO0, atmosphere

HALF_PI = np.pi / 2
V_MIN = 1.0          # m/s: below this the flow angles and rates are held at zero


def turn_between(before, after):
    """The angle turned from `before` to `after` the short way round, in (-pi, pi] [rad]:
    a heading or a four-quadrant alpha is continuous through +-180 deg."""
    return np.angle(np.exp(1j * (after - before)))


def motion_derivatives(s, f, c):
    """TASK MOTION (4.1.1)-(4.1.9): accelerations and body-rate derivatives.

    s: state dict (u v w p q r, n1 n2 n3); f: total forces/moments (x y z l m n);
    c: constants (MASS, IX, IY, IZ, IXZ). (4.1.7) and (4.1.9) each contain the other's
    result; they are solved together here rather than with last frame's value.
    """
    m = c["MASS"]
    ax, ay, az = f["x"] / m, f["y"] / m, f["z"] / m                     # (4.1.1)-(4.1.3)
    u, v, w, p, q, r = s["u"], s["v"], s["w"], s["p"], s["q"], s["r"]
    ud = ax - q * w + r * v + s["n1"] * G0                              # (4.1.4)
    vd = ay - r * u + p * w + s["n2"] * G0                              # (4.1.5)
    wd = az - p * v + q * u + s["n3"] * G0                              # (4.1.6)
    ix, iy, iz, ixz = c["IX"], c["IY"], c["IZ"], c["IXZ"]
    a = (f["l"] - (iz - iy) * q * r + ixz * p * q) / ix                 # (4.1.7) less R-dot
    b = (f["n"] - (iy - ix) * p * q - ixz * q * r) / iz                 # (4.1.9) less P-dot
    pd = (a + b * ixz / ix) / (1.0 - ixz * ixz / (ix * iz))
    rd = b + pd * ixz / iz
    qd = (f["m"] - (ix - iz) * r * p + ixz * (r * r - p * p)) / iy      # (4.1.8)
    return dict(a_x=ax, a_y=ay, a_z=az, u_dot=ud, v_dot=vd, w_dot=wd, p_dot=pd, q_dot=qd,
                r_dot=rd)


def euler_rates(s):
    """TASK EULER (4.2.1)-(4.2.3)."""
    cphi, sphi, cthe, sthe = s["cphi"], s["sphi"], s["cthe"], s["sthe"]
    # at theta = +-90 deg the rates are infinite: held finite (they are outputs; the attitude
    # itself goes on through the quaternion outside the fixed-point frame)
    psid = (s["r"] * cphi + s["q"] * sphi) / np.maximum(cthe, 1e-6)     # (4.2.1)
    phid = s["p"] + psid * sthe                                        # (4.2.2)
    thed = s["q"] * cphi - s["r"] * sphi                               # (4.2.3)
    return phid, thed, psid


def direction_cosines(phi, theta, psi, principal: bool = True):
    """TASK DCOSINE (4.3.1)-(4.3.9). With `principal` (the fixed-point frame), pitch and bank
    enter the trigonometry within +-pi/2, as the report's SINO/COSO serve principal values
    only; in floating point every attitude. Heading is unlimited."""
    ph = clamp(phi, -HALF_PI, HALF_PI) if principal else phi
    th = clamp(theta, -HALF_PI, HALF_PI) if principal else theta
    cphi, sphi, cthe, sthe = np.cos(ph), np.sin(ph), np.cos(th), np.sin(th)
    cpsi, spsi = np.cos(psi), np.sin(psi)
    return dict(
        l1=cpsi * cthe,                                                # (4.3.1)
        l2=cpsi * sthe * sphi - spsi * cphi,                           # (4.3.2)
        l3=cpsi * sthe * cphi + spsi * sphi,                           # (4.3.3)
        m1=spsi * cthe,                                                # (4.3.4)
        m2=spsi * sthe * sphi + cpsi * cphi,                           # (4.3.5)
        m3=spsi * sthe * cphi - cpsi * sphi,                           # (4.3.6)
        n1=-sthe,                                                      # (4.3.7)
        n2=cthe * sphi,                                                # (4.3.8)
        n3=cthe * cphi,                                                # (4.3.9)
        cphi=cphi, sphi=sphi, cthe=cthe, sthe=sthe, cpsi=cpsi, spsi=spsi)


# ---- attitude as a quaternion (floating point; the report integrates Euler angles) -------
# EULER (4.2.1)-(4.2.3) is singular at theta = +-90 deg, and DCOSINE's principal values
# cannot represent an inverted aircraft; outside the fixed-point frame the attitude is
# propagated as the quaternion q = (q0, q1, q2, q3) of the same 3-2-1 (psi, theta, phi)
# rotation, and the report's angles and direction cosines are read from it.
def quaternion_of(phi, theta, psi):
    c1, s1 = np.cos(psi / 2), np.sin(psi / 2)
    c2, s2 = np.cos(theta / 2), np.sin(theta / 2)
    c3, s3 = np.cos(phi / 2), np.sin(phi / 2)
    return rows([c1 * c2 * c3 + s1 * s2 * s3, c1 * c2 * s3 - s1 * s2 * c3,
                 c1 * s2 * c3 + s1 * c2 * s3, s1 * c2 * c3 - c1 * s2 * s3])


def quaternion_rates(quat, p, q, r):
    """dq/dt = q (x) (0, p, q, r) / 2: the body rates of MOTION turn the attitude."""
    q0, q1, q2, q3 = quat
    return 0.5 * rows([-q1 * p - q2 * q - q3 * r, q0 * p + q2 * r - q3 * q,
                       q0 * q + q3 * p - q1 * r, q0 * r + q1 * q - q2 * p])


def quaternion_cosines(quat):
    """(4.3.1)-(4.3.9)'s direction cosines from the quaternion, and the Euler angles."""
    q0, q1, q2, q3 = quat / np.sqrt((quat * quat).sum(axis=0))
    d = dict(l1=q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, l2=2 * (q1 * q2 - q0 * q3),
             l3=2 * (q1 * q3 + q0 * q2), m1=2 * (q1 * q2 + q0 * q3),
             m2=q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, m3=2 * (q2 * q3 - q0 * q1),
             n1=2 * (q1 * q3 - q0 * q2), n2=2 * (q2 * q3 + q0 * q1),
             n3=q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3)
    phi = np.arctan2(d["n2"], d["n3"])
    theta = np.arcsin(clamp(-d["n1"], -1.0, 1.0))
    psi = np.arctan2(d["m1"], d["l1"])
    d.update(cphi=np.cos(phi), sphi=np.sin(phi), cthe=np.cos(theta), sthe=np.sin(theta),
             cpsi=np.cos(psi), spsi=np.sin(psi))
    return d, (phi, theta, psi)


def earth_rates(s):
    """TASK EARTH (4.4.1)-(4.4.3)."""
    u, v, w = s["u"], s["v"], s["w"]
    return (s["l1"] * u + s["l2"] * v + s["l3"] * w,
            s["m1"] * u + s["m2"] * v + s["m3"] * w,
            s["n1"] * u + s["n2"] * v + s["n3"] * w)


def airflow(s, wind, c, strict: bool = True):
    """TASK AIRFLOW (4.5.1)-(4.5.10) with the standard atmosphere (Fig. 4.5). Not strict
    (batch runs): an aircraft that left the atmosphere's range sees its nearest edge, so one
    diverging member does not stop the others."""
    ua, va, wa = s["u"] - wind["u_wind"], s["v"] - wind["v_wind"], s["w"] - wind["w_wind"]
    pa, qa, ra = s["p"] - wind["p_wind"], s["q"] - wind["q_wind"], s["r"] - wind["r_wind"]
    h = -s["z_e"]
    if not strict:
        h = clamp(np.where(np.isnan(h), 0.0, h), H_MIN, H_MAX)   # NaN -> 0, +-inf clamped
    t, p, rho, cs = atmosphere(h)
    tas = np.sqrt(ua * ua + va * va + wa * wa)                        # (4.5.7)
    eas = np.sqrt(rho / RHO0) * tas                                   # (4.5.8)
    mach = tas / cs                                                   # (4.5.9)
    qq = 0.5 * rho * tas * tas                                        # (4.5.10)
    return dict(rho=rho, temperature=t, pressure=p, sound_speed=cs, u_a=ua, v_a=va, w_a=wa,
                p_a=pa, q_a=qa, r_a=ra, tas=tas, eas=eas, mach=mach, qbar=qq,
                qbar_s=qq * c["S"])


def flow_angles(air, c, alpha_prev, beta_prev, dt, first: bool):
    """TASK FLOWANGL (4.6.1)-(4.6.14). alpha_prev/beta_prev: the reference-point angles of
    the frame before, for the backward differences (4.6.8)-(4.6.9); `first` (no earlier
    frame, or DRIVE = 0) gives zero rates."""
    ua, va, wa = air["u_a"], air["v_a"], air["w_a"]
    pa, qa, ra = air["p_a"], air["q_a"], air["r_a"]
    tas = air["tas"]
    moving = tas > V_MIN
    vt = np.where(moving, tas, V_MIN)
    xcg, zcg = c["XCG"], c["ZCG"]
    # (4.6.1), (4.6.3) with the four-quadrant arctangent: the report's principal value
    # tan^-1(W/U) turns alpha by 180 deg when U_a < 0 (flow from behind: a tail wind at
    # taxi, a tumble); docs/report-gaps.md
    alpha_a = np.where(moving, np.arctan2(wa, ua), 0.0)                         # (4.6.1)
    beta_a = np.where(moving, np.arcsin(clamp(va / vt, -1, 1)), 0.0)          # (4.6.2)
    alpha = np.where(moving, np.arctan2(wa - xcg * qa, ua), 0.0)                # (4.6.3)
    beta = np.where(moving, np.arcsin(clamp((va + xcg * ra - zcg * pa) / vt, -1, 1)),
                    0.0)                                                        # (4.6.4)
    ca, sa = np.cos(alpha_a), np.sin(alpha_a)
    pw = pa * ca + ra * sa                                                      # (4.6.5)
    qw = qa                                                                     # (4.6.6)
    rw = ra * ca - pa * sa                                                      # (4.6.7)
    if first:
        ad = np.zeros_like(alpha)
        bd = np.zeros_like(beta)
    else:
        # the four-quadrant alpha is continuous through +-180 deg (a tail wind): its
        # difference is taken the short way round, or a flow from behind flipping from
        # +179 to -179 deg reads as -358 deg in a frame and C_m,alpha-dot explodes
        ad = turn_between(alpha_prev, alpha) / dt                                # (4.6.8)
        bd = (beta - beta_prev) / dt                                            # (4.6.9)
    b, cbar = c["SPAN"], c["MAC"]
    # below V_MIN the non-dimensional rates are held at zero, as the flow angles are: a rate
    # over a vanishing airspeed is not a flow quantity (docs/report-gaps.md)
    k = np.where(moving, 1.0 / (2 * vt), 0.0)
    return dict(alpha_body=alpha_a, beta_body=beta_a,
                alpha_ref_deg=alpha * RAD2DEG, beta_ref_deg=beta * RAD2DEG,
                alpha_dot=ad, beta_dot=bd,
                p_hat=pw * b * k,                                               # (4.6.10)
                q_hat=qw * cbar * k,                                            # (4.6.11)
                r_hat=rw * b * k,                                               # (4.6.12)
                alpha_hat=ad * cbar * k,                                        # (4.6.13)
                beta_hat=bd * b * k,                                            # (4.6.14)
                cos_alpha=ca, sin_alpha=sa), alpha, beta


def air_forces(coef, qbar_s, cos_a, sin_a, c):
    """TASK AIRFORCE (4.7.1)-(4.7.6): wind-axis coefficients to body-axis forces."""
    cl, cd, cm, cy, croll, cn = coef
    b, cbar = c["SPAN"], c["MAC"]
    return dict(
        x_a=(-cd * cos_a + cl * sin_a) * qbar_s,                      # (4.7.1)
        y_a=cy * qbar_s,                                              # (4.7.2)
        z_a=(-cl * cos_a - cd * sin_a) * qbar_s,                      # (4.7.3)
        l_a=(croll * cos_a - cn * sin_a) * qbar_s * b,                # (4.7.4)
        m_a=cm * qbar_s * cbar,                                       # (4.7.5)
        n_a=(cn * cos_a + croll * sin_a) * qbar_s * b)                # (4.7.6)


def total_forces(aero, gear, engine):
    """TASK FORCE (4.8.1)-(4.8.6)."""
    return dict(x=aero["x_a"] + gear["x_g"] + engine["x_t"],          # (4.8.1)
                y=aero["y_a"] + gear["y_g"],                          # (4.8.2)
                z=aero["z_a"] + gear["z_g"] + engine["z_t"],          # (4.8.3)
                l=aero["l_a"] + gear["l_g"],                          # (4.8.4)
                m=aero["m_a"] + gear["m_g"],                          # (4.8.5)
                n=aero["n_a"] + gear["n_g"])                          # (4.8.6)
