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
(classic Runge-Kutta), compiled: the instruments' kernel advances the indicator of every
member with `advance`, `turn_entry` flies the paper's case with the same step.
"""
from __future__ import annotations

import math

import numpy as np

from fspk_core.numerics.compiled import BOOL, FLOAT, clamp, compiled, kernel
from fspk_core.numerics.units import G0, KMH

EPS_DEFAULT = 1.0 / 12.0        # s^-1: erection from 30 deg in 2 minutes (the paper)
A_DEFAULT = math.radians(3.0)   # rad: full-open angle; eps a = 0.00436 rad/s is the slope
                                # of Table 2's x in regime IV
REGIMES = ("I", "II", "III", "IV")


@compiled
def regime(theta, x, y, a, theta_y):
    """Table 1, as an index of REGIMES: I (neither saturated), II (y only), III (both), IV (x
    only)."""
    sx = abs(theta - x) >= a
    sy = abs(y - theta_y) >= a
    if sx:
        return 2 if sy else 3
    return 1 if sy else 0


@compiled
def derivatives(x, y, theta, theta_y, mu_dot, eps, a):
    xd = eps * clamp(theta - x, -a, a) - mu_dot * y
    yd = -eps * clamp(y - theta_y, -a, a) + mu_dot * x
    return xd, yd


@compiled
def rk4_step(x, y, h, theta, theta_y, mu_dot, eps, a):
    """One classic Runge-Kutta step; theta and mu_dot: (at the step's start, middle, end)."""
    k1 = derivatives(x, y, theta[0], theta_y, mu_dot[0], eps, a)
    k2 = derivatives(x + 0.5 * h * k1[0], y + 0.5 * h * k1[1], theta[1], theta_y, mu_dot[1],
                     eps, a)
    k3 = derivatives(x + 0.5 * h * k2[0], y + 0.5 * h * k2[1], theta[1], theta_y, mu_dot[1],
                     eps, a)
    k4 = derivatives(x + h * k3[0], y + h * k3[1], theta[2], theta_y, mu_dot[2], eps, a)
    return (x + h / 6.0 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
            y + h / 6.0 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]))


@compiled
def advance(x, y, dt, substeps, theta, theta_y, mu_dot, eps, a):
    """A frame of the indicator: `substeps` steps, the inputs held through the frame."""
    h = dt / substeps
    for _ in range(substeps):
        x, y = rk4_step(x, y, h, (theta, theta, theta), theta_y, (mu_dot, mu_dot, mu_dot),
                        eps, a)
    return x, y


class GyroHorizon:
    """The indicator's state for a batch of aircraft (the tilt x, y of each member), which
    the instruments' kernel advances frame by frame (`advance`)."""

    def __init__(self, n: int, eps: float = EPS_DEFAULT, a: float = A_DEFAULT,
                 substeps: int = 4):
        self.x = np.zeros(n)
        self.y = np.zeros(n)
        self.eps, self.a, self.substeps = eps, a, substeps


@compiled
def _bank(t, beta, constant_aoa):
    return beta * t if constant_aoa else math.atan(beta * t)


@kernel(FLOAT, BOOL, FLOAT, FLOAT, FLOAT, FLOAT, FLOAT)
def _turn_entry(c, constant_aoa, t_end, beta, eps, a, step):
    """turn_entry's flight: (x, y, the times and REGIMES indices where the regime changes)."""
    x = y = t = 0.0
    times, regimes = [0.0], [0]
    n = max(1, int(math.ceil(t_end / step)))
    h = t_end / n
    for _ in range(n):
        t_half, t_end_of_step = t + h / 2, t + h
        x, y = rk4_step(x, y, h, (_bank(t, beta, constant_aoa),
                                  _bank(t_half, beta, constant_aoa),
                                  _bank(t_end_of_step, beta, constant_aoa)),
                        0.0, (c * t, c * t_half, c * t_end_of_step), eps, a)
        t += h
        r = regime(_bank(t, beta, constant_aoa), x, y, a, 0.0)
        if r != regimes[-1]:
            times.append(t)
            regimes.append(r)
    return x, y, times, regimes


def turn_entry(c: float, case: str, t_end: float, v_kmh: float = 300.0,
               eps: float = EPS_DEFAULT, a: float = A_DEFAULT, step: float = 1e-4):
    """The paper's turn entry: mu' = c t; bank Theta = beta t (constant angle of attack) or
    atan(beta t) (constant speed), beta = V c / g. Returns (x, y, [(t, regime) changes])."""
    if case not in ("constant-aoa", "constant-speed"):
        raise ValueError(f"case must be constant-aoa or constant-speed, got {case!r}")
    beta = v_kmh * KMH * c / G0
    x, y, times, regimes = _turn_entry(float(c), case == "constant-aoa", float(t_end),
                                       float(beta), float(eps), float(a), float(step))
    return x, y, [(t, REGIMES[r]) for t, r in zip(times, regimes)]
