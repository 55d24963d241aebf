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

from dataclasses import dataclass

import numpy as np

from fspk_core.numerics.units import KT

SEEDS = (7, 5, 3, 1)              # u, v, w, p (§4.10 (ii))
LCG_A, LCG_C, LCG_M = 1103515245, 12345, 2 ** 31   # ANSI C rand(); the report gives none
H_SCALE = 533.4                   # m: (4.10.8)-(4.10.9), MIL-F-8785B 1750 ft
Q_WHITE = np.pi                   # two-sided intensity giving unit one-sided PSD


class NoiseGenerators:
    """Four independent Gaussian generators per aircraft (batch axis first)."""

    def __init__(self, n: int, seeds=SEEDS):
        seeds = np.asarray(seeds, dtype=np.uint64)
        if seeds.ndim == 1:
            seeds = np.broadcast_to(seeds, (n, 4))
        self.state = np.array(seeds, dtype=np.uint64)

    def normal(self) -> np.ndarray:
        """One unit-variance sample per channel and aircraft, shape (n, 4): the generator's
        next twelve states at once, s_j = A_j s + C_j (the jump coefficients below, exact in
        uint64: s, A_j < 2^31), their uniforms summed (multiples of 2^-15 below 12: exact in
        any order, so the bits of twelve steps one after the other)."""
        states = (_JUMP_A * self.state + _JUMP_C) & np.uint64(LCG_M - 1)
        self.state = states[-1]
        uniforms = ((states >> np.uint64(16)) & np.uint64(0x7FFF)).astype(float) / 32768.0
        return uniforms.sum(axis=0) - 6.0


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


_JUMP_A, _JUMP_C = _jump_coefficients(12)


def scale_lengths(h):
    """(L_u, L_v, L_w) [m] from (4.10.8)-(4.10.9); h floored at 3 m (L_w = h -> 0)."""
    h = np.maximum(np.asarray(h, dtype=float), 3.0)
    low = h < H_SCALE
    luv = np.where(low, 65.77 * np.cbrt(h), H_SCALE)
    lw = np.where(low, h, H_SCALE)
    return luv, luv, lw


def intensities(sigma_u, lu, lv, lw):
    """(4.10.7): sigma^2 / L equal on the three axes."""
    return sigma_u, sigma_u * np.sqrt(lv / lu), sigma_u * np.sqrt(lw / lu)


def _first_order(y, n, lam, gain, dt):
    """y' = -lam y + gain lam w, exact over dt (w white, intensity Q_WHITE)."""
    a = np.exp(-lam * dt)
    sd = gain * lam * np.sqrt(Q_WHITE * (1.0 - a * a) / (2.0 * lam))
    return a * y + sd * n


def _second_order(x1, x2, n1, n2, lam, dt):
    """The Jordan pair x2' = -lam x2 + w, x1' = -lam x1 + x2, exact over dt."""
    e = np.exp(-lam * dt)
    e2 = e * e
    ld = lam * dt
    i0 = (1.0 - e2) / (2.0 * lam)
    i1 = (1.0 - e2 * (1.0 + 2.0 * ld)) / (4.0 * lam ** 2)
    i2 = (2.0 - e2 * (2.0 + 4.0 * ld + 4.0 * ld * ld)) / (8.0 * lam ** 3)
    q11, q12, q22 = Q_WHITE * i2, Q_WHITE * i1, Q_WHITE * i0
    # Cholesky of [[q11, q12], [q12, q22]]
    c11 = np.sqrt(q11)
    c21 = q12 / c11
    c22 = np.sqrt(np.maximum(q22 - c21 * c21, 0.0))
    x1n = e * (x1 + dt * x2) + c11 * n1
    x2n = e * x2 + c21 * n1 + c22 * n2
    return x1n, x2n


def _second_order_output(x1, x2, lam, sigma, length, v):
    """(4.10.2)/(4.10.3): sigma sqrt(L/(pi V)) (1 + sqrt3 tau s) / (1 + tau s)^2."""
    k = sigma * np.sqrt(length / (np.pi * v)) * lam ** 2
    return k * ((1.0 - np.sqrt(3.0)) * x1 + np.sqrt(3.0) / lam * x2)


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
    """The WIND task's state for a batch of aircraft."""

    def __init__(self, n: int, seeds=SEEDS):
        self.n = n
        self.noise = NoiseGenerators(n, seeds)
        self.settings = WindSettings()
        z = np.zeros(n)
        self.u = z.copy()
        self.v1, self.v2 = z.copy(), z.copy()
        self.w1, self.w2 = z.copy(), z.copy()
        self.p = z.copy()
        self.lag_q, self.lag_r = z.copy(), z.copy()
        self.sum_u2, self.count = z.copy(), 0
        self.out = {k: z.copy() for k in ("ug", "vg", "wg", "pg", "qg", "rg")}

    def steady(self) -> tuple[float, float, float]:
        """The steady wind (G:NRTH, G:WEST, G:DOWN) in earth axes while GUST:Z is on [m/s]."""
        s = self.settings
        return (s.north, s.west, s.down) if s.gust_z else (0.0, 0.0, 0.0)

    # (over 60 lines: TASK WIND's equations (4.10.1)-(4.10.21) in the report's order, read
    # against it line by line; each part would need most of its inputs)
    def step(self, dt, tas, h, span, dcm, advance: bool):
        """Advance the turbulence one frame (when `advance`) and return the six body-axis
        wind components (4.10.13)-(4.10.18) and the earth-axis ones (4.10.19)-(4.10.21)."""
        s = self.settings
        v = np.maximum(tas, 1.0)
        lu, lv, lw = scale_lengths(h)
        su, sv, sw = intensities(s.sigma_u, lu, lv, lw)
        # sigma_u may be one per member (a batch spreading it): their filters scale with it
        turb = bool(s.gust_z and (np.asarray(s.sigma_u) > 0).any())
        if advance and turb:
            # Taylor's frozen turbulence: the aircraft sees the field change as it moves
            # through it; one that stands still in the air sees it hold (the filters' time
            # constants L/V grow without bound), so its state holds below FROZEN_TAS
            moving = tas > FROZEN_TAS
            before = (self.u, self.v1, self.v2, self.w1, self.w2, self.p, self.lag_q,
                      self.lag_r, self.out)
            n = self.noise.normal()
            n2 = self.noise.normal()          # second draw feeds the second filter states
            lam_u, lam_v, lam_w = v / lu, v / lv, v / lw
            self.u = _first_order(self.u, n[:, 0], lam_u, su * np.sqrt(2 * lu / (np.pi * v)),
                                  dt)
            self.v1, self.v2 = _second_order(self.v1, self.v2, n[:, 1], n2[:, 1], lam_v, dt)
            self.w1, self.w2 = _second_order(self.w1, self.w2, n[:, 2], n2[:, 2], lam_w, dt)
            lam_p = np.pi * v / (4.0 * span)
            k_p = sw * np.sqrt(1.0 / (lw * v)) * np.sqrt(0.8 * (np.pi * lw / (4 * span)) ** (1 / 3))
            self.p = _first_order(self.p, n[:, 3], lam_p, k_p, dt)
            ug = self.u
            vg = _second_order_output(self.v1, self.v2, lam_v, sv, lv, v)
            wg = _second_order_output(self.w1, self.w2, lam_w, sw, lw, v)
            # (4.10.5)-(4.10.6): s / (V (1 + tau s)) = (1 - lag) / (V tau)
            tq, tr = 4.0 * span / (np.pi * v), 3.0 * span / (np.pi * v)
            aq, ar = np.exp(-dt / tq), np.exp(-dt / tr)
            self.lag_q = aq * self.lag_q + (1.0 - aq) * wg
            self.lag_r = ar * self.lag_r + (1.0 - ar) * vg
            qg = (wg - self.lag_q) / (v * tq)
            rg = (vg - self.lag_r) / (v * tr)
            self.out = {"ug": ug, "vg": vg, "wg": wg, "pg": self.p, "qg": qg, "rg": rg}
            if not moving.all():
                (self.u, self.v1, self.v2, self.w1, self.w2, self.p, self.lag_q,
                 self.lag_r) = (np.where(moving, new, old) for new, old in zip(
                    (self.u, self.v1, self.v2, self.w1, self.w2, self.p, self.lag_q,
                     self.lag_r), before[:8]))
                self.out = {k: np.where(moving, v_, before[8][k]) for k, v_ in self.out.items()}
                ug = self.out["ug"]
            self.sum_u2 = self.sum_u2 + ug * ug
            self.count += 1
        elif not turb:
            z = np.zeros(self.n)
            self.out = {k: z for k in self.out}
        o = self.out
        l1, l2, l3, m1, m2, m3, n1, n2, n3 = dcm
        xw, yw, zw = self.steady()
        uw = xw * l1 + yw * m1 + zw * n1                        # (4.10.10)
        vw = xw * l2 + yw * m2 + zw * n2                        # (4.10.11)
        ww = xw * l3 + yw * m3 + zw * n3                        # (4.10.12)
        udg = s.gust if s.gust_x else 0.0
        wdg = s.gust if s.gust_y else 0.0
        ug = o["ug"] + uw + udg                                 # (4.10.13)
        vg = o["vg"] + vw                                       # (4.10.14)
        wg = o["wg"] + ww + wdg                                 # (4.10.15)
        pg, qg, rg = o["pg"], o["qg"], o["rg"]                  # (4.10.16)-(4.10.18)
        xg = ug * l1 + vg * l2 + wg * l3                        # (4.10.19)
        yg = ug * m1 + vg * m2 + wg * m3                        # (4.10.20)
        zg = ug * n1 + vg * n2 + wg * n3                        # (4.10.21)
        u_rms = self.sum_u2 / max(self.count, 1)
        return dict(u_wind=ug, v_wind=vg, w_wind=wg, p_wind=pg, q_wind=qg, r_wind=rg,
                    x_wind=xg, y_wind=yg, z_wind=zg, u_rms=u_rms)
