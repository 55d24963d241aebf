"""The Sperry air-driven gyro horizon at the start of a turn (Sasaki, Iwana, Miyasaka,
航空研究所彙報 210, 1942; ../shared/reference/sperry_horizon_turn_entry_1942_excerpt.txt).

The spin axis' tilt (x, y) from the true vertical, in the horizontal frame that turns with
the aircraft (x to the right, y forward), obeys (the paper's first equations)
    x' = J_x/M - mu' y,      y' = -J_y/M + mu' x,
where the air jets erect it toward the apparent vertical at a rate proportional to the
error, saturating when the error reaches the port's full-open angle a:
    J_x/M = eps sat(Theta - x, a),   J_y/M = eps sat(y - Theta_y, a).
Theta is the apparent vertical's lateral tilt (the bank, in a coordinated turn), Theta_y its
longitudinal tilt (zero in the paper), mu' the turn rate. Table 1's regimes I-IV are the
four combinations of saturation. The paper's series are truncated; this integrates the ODE
(classic Runge-Kutta).
"""
from __future__ import annotations

import math

import numpy as np

from fspk_core.numerics.units import G0, KMH
from fspk_core.numerics.limits import clamp

EPS_DEFAULT = 1.0 / 12.0        # s^-1: erection from 30 deg in 2 minutes (the paper)
A_DEFAULT = math.radians(3.0)   # rad: full-open angle; eps a = 0.00436 rad/s is the slope
                                # of Table 2's x in regime IV


def sat(e, a):
    return clamp(e, -a, a)


def regime(theta, x, y, a, theta_y=0.0) -> str:
    """Table 1: I (neither saturated), II (y only), III (both), IV (x only)."""
    sx = abs(theta - x) >= a
    sy = abs(y - theta_y) >= a
    return {(False, False): "I", (False, True): "II", (True, True): "III",
            (True, False): "IV"}[(bool(sx), bool(sy))]


def derivatives(x, y, theta, theta_y, mu_dot, eps, a):
    xd = eps * sat(theta - x, a) - mu_dot * y
    yd = -eps * sat(y - theta_y, a) + mu_dot * x
    return xd, yd


class GyroHorizon:
    """The indicator's state for a batch of aircraft, advanced frame by frame."""

    def __init__(self, n: int, eps: float = EPS_DEFAULT, a: float = A_DEFAULT,
                 substeps: int = 4):
        self.x = np.zeros(n)
        self.y = np.zeros(n)
        self.eps, self.a, self.substeps = eps, a, substeps

    def step(self, dt, theta, theta_y, mu_dot):
        h = dt / self.substeps
        for _ in range(self.substeps):
            self.x, self.y = rk4(self.x, self.y, h, lambda x, y: derivatives(
                x, y, theta, theta_y, mu_dot, self.eps, self.a))
        return self.x, self.y


def rk4(x, y, h, f):
    k1 = f(x, y)
    k2 = f(x + 0.5 * h * k1[0], y + 0.5 * h * k1[1])
    k3 = f(x + 0.5 * h * k2[0], y + 0.5 * h * k2[1])
    k4 = f(x + h * k3[0], y + h * k3[1])
    return (x + h / 6.0 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
            y + h / 6.0 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]))


def turn_entry(c: float, case: str, t_end: float, v_kmh: float = 300.0,
               eps: float = EPS_DEFAULT, a: float = A_DEFAULT, step: float = 1e-4):
    """The paper's turn entry: mu' = c t; bank Theta = beta t (constant angle of attack) or
    atan(beta t) (constant speed), beta = V c / g. Returns (x, y, [(t, regime) changes])."""
    if case not in ("constant-aoa", "constant-speed"):
        raise ValueError(f"case must be constant-aoa or constant-speed, got {case!r}")
    beta = v_kmh * KMH * c / G0

    def bank(t):
        return beta * t if case == "constant-aoa" else math.atan(beta * t)
    x = y = 0.0
    t = 0.0
    changes = [(0.0, "I")]
    n = max(1, int(math.ceil(t_end / step)))
    h = t_end / n
    for _ in range(n):
        def f_t(tt):
            return lambda xx, yy: derivatives(xx, yy, bank(tt), 0.0, c * tt, eps, a)
        k1 = f_t(t)(x, y)
        k2 = f_t(t + h / 2)(x + h / 2 * k1[0], y + h / 2 * k1[1])
        k3 = f_t(t + h / 2)(x + h / 2 * k2[0], y + h / 2 * k2[1])
        k4 = f_t(t + h)(x + h * k3[0], y + h * k3[1])
        x += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        y += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        t += h
        r = regime(bank(t), x, y, a)
        if r != changes[-1][1]:
            changes.append((t, r))
    return float(x), float(y), changes
