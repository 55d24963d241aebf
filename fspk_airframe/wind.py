"""TASK WIND (report §4.10): Dryden turbulence, steady wind, step gusts.

White noise as the report builds it (§4.10 (ii)): a congruential uniform generator per
channel, started at 7 (u), 5 (v), 3 (w), 1 (p); twelve uniforms summed (central limit
theorem); the report then scales 3 sigma to +-1 for its fixed-point words, which in floating
point is the identity on the unit-variance sample used here.

The shaping filters (4.10.1)-(4.10.3) are discretised exactly for the frame: for white noise
held over no interval (a continuous process of unit one-sided spectral density, the
convention under which (4.10.1) gives variance sigma_u^2), each filter's state is advanced by
its transition matrix and driven by a Gaussian vector with the exact discrete covariance.
p_g (4.10.4) likewise; q_g and r_g (4.10.5)-(4.10.6) are the high-pass of the exactly
simulated w_g and v_g through a first-order lag advanced by its exact exponential.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from fspk_core.numerics.compiled import BOOL, F1, F2, F3, FLOAT, compiled, fields, kernel, maximum
from fspk_core.numerics.units import KT

SEEDS = (7, 5, 3, 1)              # u, v, w, p (§4.10 (ii))
LCG_A, LCG_C, LCG_M = 1103515245, 12345, 2 ** 31   # ANSI C rand(); the report gives none
H_SCALE = 533.4                   # m: (4.10.8)-(4.10.9), MIL-F-8785B 1750 ft
Q_WHITE = np.pi                   # two-sided intensity giving unit one-sided PSD
SQRT3 = math.sqrt(3.0)


class NoiseGenerators:
    """Four independent Gaussian generators per aircraft (batch axis first)."""

    def __init__(self, n: int, seeds=SEEDS):
        seeds = np.asarray(seeds, dtype=np.uint64)
        if seeds.ndim == 1:
            seeds = np.broadcast_to(seeds, (n, 4))
        self.state = np.array(seeds, dtype=np.uint64)

    def normal(self) -> np.ndarray:
        """One unit-variance sample per channel and aircraft, shape (n, 4)."""
        return self.normals(1)[0]

    def normals(self, count: int) -> np.ndarray:
        """`count` samples one after another, shape (count, n, 4): the generator's next
        12 count states at once, s_j = A_j s + C_j (the jump coefficients below, exact in
        uint64: s, A_j < 2^31), each twelve's 15-bit uniforms summed as integers and scaled
        once (multiples of 2^-15 below 12: exact, so the bits of twelve steps one after the
        other)."""
        a, c = _jump_coefficients(12 * count)
        states = (a * self.state + c) & _MASK
        self.state = states[-1]
        uniforms = (states >> _SHIFT).reshape(count, 12, *self.state.shape)  # 15 bits: s < 2^31
        return uniforms.sum(axis=1) / 32768.0 - 6.0


_MASK, _SHIFT = np.uint64(LCG_M - 1), np.uint64(16)


@lru_cache(maxsize=None)
def _jump_coefficients(steps: int):
    """(A_j, C_j), j = 1..steps, of s_j = (A_j s_0 + C_j) mod M, shaped to broadcast
    over (n, 4) states."""
    a, c, out_a, out_c = 1, 0, [], []
    for _ in range(steps):
        a, c = (a * LCG_A) % LCG_M, (c * LCG_A + LCG_C) % LCG_M
        out_a.append(a)
        out_c.append(c)
    shape = (steps, 1, 1)
    return (np.array(out_a, dtype=np.uint64).reshape(shape),
            np.array(out_c, dtype=np.uint64).reshape(shape))


# TASK WIND's state per member: rows of Wind.filters (the shaping filters' states, their
# last outputs, held while the aircraft stands still in the air, and the sum of u_g^2)
U, V1, V2, W1, W2, P, LAG_Q, LAG_R, UG, VG, WG, PG, QG, RG, SUM_U2 = range(15)
FILTER_ROWS = 15
# the outputs of `components`, in order
FIELDS = ("u_wind", "v_wind", "w_wind", "p_wind", "q_wind", "r_wind", "x_wind", "y_wind",
          "z_wind", "u_rms")
N_FIELDS = len(FIELDS)
# the noise a frame that does not advance the filters passes (never read)
NO_NOISE = np.zeros((2, 1, 4))


@compiled
def scale_lengths(h):
    """(L_u, L_v, L_w) [m] from (4.10.8)-(4.10.9); h floored at 3 m (L_w = h -> 0)."""
    h = maximum(h, 3.0)
    low = h < H_SCALE
    luv = 65.77 * np.cbrt(h) if low else H_SCALE
    lw = h if low else H_SCALE
    return luv, luv, lw


@compiled
def intensities(sigma_u, lu, lv, lw):
    """(4.10.7): sigma^2 / L equal on the three axes."""
    return sigma_u, sigma_u * math.sqrt(lv / lu), sigma_u * math.sqrt(lw / lu)


@compiled
def _first_order(y, n, lam, gain, dt):
    """y' = -lam y + gain lam w, exact over dt (w white, intensity Q_WHITE)."""
    a = math.exp(-lam * dt)
    sd = gain * lam * math.sqrt(Q_WHITE * (1.0 - a * a) / (2.0 * lam))
    return a * y + sd * n


@compiled
def _second_order(x1, x2, n1, n2, lam, dt):
    """The Jordan pair x2' = -lam x2 + w, x1' = -lam x1 + x2, exact over dt."""
    e = math.exp(-lam * dt)
    e2 = e * e
    ld = lam * dt
    i0 = (1.0 - e2) / (2.0 * lam)
    i1 = (1.0 - e2 * (1.0 + 2.0 * ld)) / (4.0 * (lam * lam))
    i2 = (2.0 - e2 * (2.0 + 4.0 * ld + 4.0 * ld * ld)) / (8.0 * math.pow(lam, 3.0))
    q11, q12, q22 = Q_WHITE * i2, Q_WHITE * i1, Q_WHITE * i0
    # Cholesky of [[q11, q12], [q12, q22]]
    c11 = math.sqrt(q11)
    c21 = q12 / c11
    c22 = math.sqrt(maximum(q22 - c21 * c21, 0.0))
    x1n = e * (x1 + dt * x2) + c11 * n1
    x2n = e * x2 + c21 * n1 + c22 * n2
    return x1n, x2n


@compiled
def _second_order_output(x1, x2, lam, sigma, length, v):
    """(4.10.2)/(4.10.3): sigma sqrt(L/(pi V)) (1 + sqrt3 tau s) / (1 + tau s)^2."""
    k = sigma * math.sqrt(length / (math.pi * v)) * (lam * lam)
    return k * ((1.0 - SQRT3) * x1 + SQRT3 / lam * x2)


FROZEN_TAS = 1.0      # m/s: below it the aircraft no longer moves through the gust field


@dataclass
class WindSettings:
    north: float = 0.0     # G:NRTH, earth x [m/s]
    west: float = 0.0      # G:WEST, earth y [m/s]
    down: float = 0.0      # G:DOWN, earth z [m/s]
    gust: float = 0.0      # G:LVL step gust [m/s]
    sigma_u: float = 0.0   # G:VOL turbulence intensity sigma_u [m/s]
    gust_x: bool = False   # GUST:X step gust along body x
    gust_y: bool = False   # GUST:Y step gust along body z (vertical)
    gust_z: bool = False   # GUST:Z steady wind and turbulence on


def wind_settings(args: dict) -> WindSettings:
    """TASK WIND's settings from a wind command (a scenario's `wind:`, the airframe/wind
    service): speeds in kt, sigma_u in m/s (one per member in a batch that spreads it)."""
    return WindSettings(
        north=args.get("north_kt", 0.0) * KT, west=args.get("west_kt", 0.0) * KT,
        down=args.get("down_kt", 0.0) * KT, gust=args.get("gust_kt", 0.0) * KT,
        sigma_u=args.get("sigma_u", 0.0), gust_x=bool(args.get("gust_x")),
        gust_y=bool(args.get("gust_y")), gust_z=bool(args.get("gust_z")))


class Wind:
    """The WIND task's state for a batch of aircraft: the filters (`filters`, rows U..SUM_U2)
    and the frames they were advanced (`count`, the rms's denominator)."""

    def __init__(self, n: int, seeds=SEEDS):
        self.n = n
        self.noise = NoiseGenerators(n, seeds)
        self.settings = WindSettings()
        self.filters = np.zeros((FILTER_ROWS, n))
        self.count = 0

    def steady(self) -> tuple[float, float, float]:
        """The steady wind (G:NRTH, G:WEST, G:DOWN) in earth axes while GUST:Z is on [m/s]."""
        s = self.settings
        return (s.north, s.west, s.down) if s.gust_z else (0.0, 0.0, 0.0)

    def inputs(self, advance: bool):
        """This frame's inputs of `member`: (turbulence on, sigma_u per member, the noise,
        the rms's denominator); the noise drawn (and the frame counted) when the filters
        advance."""
        s = self.settings
        sigma = s.sigma_u
        # sigma_u may be one per member (a batch spreading it): their filters scale with it
        turb = bool(s.gust_z and (sigma > 0.0 if isinstance(sigma, float)
                                  else (np.asarray(sigma) > 0).any()))
        noise = NO_NOISE
        if advance and turb:
            noise = self.noise.normals(2)     # the second draw feeds the second filter states
            self.count += 1
        return turb, np.full(self.n, sigma, dtype=float), noise, float(max(self.count, 1))

    def gusts(self) -> tuple[float, float]:
        """The step gusts G:LVL along body x (GUST:X) and body z (GUST:Y) [m/s]."""
        s = self.settings
        return s.gust if s.gust_x else 0.0, s.gust if s.gust_y else 0.0

    def step(self, dt, tas, h, span, dcm, advance: bool):
        """Advance the turbulence one frame (when `advance`) and return the six body-axis
        wind components (4.10.13)-(4.10.18) and the earth-axis ones (4.10.19)-(4.10.21):
        `member` for every aircraft (the airframe's kernel calls it within its step)."""
        n = self.n
        turb, sigma, noise, count = self.inputs(advance)
        out = np.empty((N_FIELDS, n))
        _step(self.filters, noise, dt, _column(tas, n), _column(h, n), span, sigma, advance,
              turb, np.array([*self.steady(), *self.gusts()]), count,
              tuple(_column(x, n) for x in dcm), out)
        return dict(zip(FIELDS, out))


def _column(x, n):
    """x (a number or one a member) as a kernel's array of n."""
    return np.full(n, x, dtype=float)


@compiled
def turbulence(f, i, noise, dt, tas, h, span, sigma_u):
    """(4.10.1)-(4.10.6): member i's filters (rows of f) advanced one frame by its noise
    (noise[0, i], noise[1, i]: the frame's two draws)."""
    v = maximum(tas, 1.0)
    lu, lv, lw = scale_lengths(h)
    su, sv, sw = intensities(sigma_u, lu, lv, lw)
    lam_u, lam_v, lam_w = v / lu, v / lv, v / lw
    u = _first_order(f[U, i], noise[0, i, 0], lam_u,
                     su * math.sqrt(2 * lu / (math.pi * v)), dt)
    v1, v2 = _second_order(f[V1, i], f[V2, i], noise[0, i, 1], noise[1, i, 1], lam_v, dt)
    w1, w2 = _second_order(f[W1, i], f[W2, i], noise[0, i, 2], noise[1, i, 2], lam_w, dt)
    lam_p = math.pi * v / (4.0 * span)
    k_p = (sw * math.sqrt(1.0 / (lw * v))
           * math.sqrt(0.8 * math.pow(math.pi * lw / (4 * span), 1 / 3)))
    p = _first_order(f[P, i], noise[0, i, 3], lam_p, k_p, dt)
    vg = _second_order_output(v1, v2, lam_v, sv, lv, v)
    wg = _second_order_output(w1, w2, lam_w, sw, lw, v)
    # (4.10.5)-(4.10.6): s / (V (1 + tau s)) = (1 - lag) / (V tau)
    tq, tr = 4.0 * span / (math.pi * v), 3.0 * span / (math.pi * v)
    aq, ar = math.exp(-dt / tq), math.exp(-dt / tr)
    lag_q = aq * f[LAG_Q, i] + (1.0 - aq) * wg
    lag_r = ar * f[LAG_R, i] + (1.0 - ar) * vg
    qg = (wg - lag_q) / (v * tq)
    rg = (vg - lag_r) / (v * tr)
    # Taylor's frozen turbulence: the aircraft sees the field change as it moves through
    # it; one that stands still in the air sees it hold (the filters' time constants L/V
    # grow without bound), so its state holds below FROZEN_TAS
    if tas > FROZEN_TAS:
        f[U, i], f[V1, i], f[V2, i], f[W1, i], f[W2, i], f[P, i] = u, v1, v2, w1, w2, p
        f[LAG_Q, i], f[LAG_R, i] = lag_q, lag_r
        f[UG, i], f[VG, i], f[WG, i], f[PG, i], f[QG, i], f[RG, i] = u, vg, wg, p, qg, rg
    f[SUM_U2, i] = f[SUM_U2, i] + f[UG, i] * f[UG, i]


@compiled
def member(f, i, noise, dt, tas, h, span, sigma_u, advance, turb, xw, yw, zw, udg, wdg, count,
           l1, l2, l3, m1, m2, m3, n1, n2, n3):
    """TASK WIND of member i (4.10.1)-(4.10.21): the filters advanced when `advance` (a RUN
    frame) with the turbulence on, their outputs zero with it off; with the steady wind
    (xw, yw, zw: earth axes) and the step gusts (udg, wdg) the body-axis components
    (4.10.13)-(4.10.18), the earth-axis ones (4.10.19)-(4.10.21) and u_g's rms (FIELDS)."""
    if advance and turb:
        turbulence(f, i, noise, dt, tas, h, span, sigma_u)
    elif not turb:
        for row in range(UG, RG + 1):
            f[row, i] = 0.0
    uw = xw * l1 + yw * m1 + zw * n1                        # (4.10.10)
    vw = xw * l2 + yw * m2 + zw * n2                        # (4.10.11)
    ww = xw * l3 + yw * m3 + zw * n3                        # (4.10.12)
    ug = f[UG, i] + uw + udg                                # (4.10.13)
    vg = f[VG, i] + vw                                      # (4.10.14)
    wg = f[WG, i] + ww + wdg                                # (4.10.15)
    pg, qg, rg = f[PG, i], f[QG, i], f[RG, i]               # (4.10.16)-(4.10.18)
    xg = ug * l1 + vg * l2 + wg * l3                        # (4.10.19)
    yg = ug * m1 + vg * m2 + wg * m3                        # (4.10.20)
    zg = ug * n1 + vg * n2 + wg * n3                        # (4.10.21)
    return ug, vg, wg, pg, qg, rg, xg, yg, zg, f[SUM_U2, i] / count


@kernel(F2, F3, FLOAT, F1, F1, FLOAT, F1, BOOL, BOOL, F1, FLOAT, fields(9), F2)
def _step(f, noise, dt, tas, h, span, sigma, advance, turb, winds, count, dcm, out):
    """Wind.step's arithmetic: `member` for every member (winds: X_W, Y_W, Z_W, U_DG, W_DG;
    out: FIELDS by row)."""
    l1, l2, l3, m1, m2, m3, n1, n2, n3 = dcm
    xw, yw, zw, udg, wdg = winds[0], winds[1], winds[2], winds[3], winds[4]
    for i in range(f.shape[1]):
        values = member(f, i, noise, dt, tas[i], h[i], span, sigma[i], advance, turb, xw, yw,
                        zw, udg, wdg, count, l1[i], l2[i], l3[i], m1[i], m2[i], m3[i], n1[i],
                        n2[i], n3[i])
        for k in range(N_FIELDS):
            out[k, i] = values[k]
