"""脚運動計算部 (report §5): MOTION:G (5.1), OLEOTIRE (5.2), GEAR (5.3) for the nose and
two main legs ([nose, left, right] on the last axis).

The oleo's equation of motion (5.2.16)-(5.2.21) is a first-order law x_dot =
sign(e) sqrt(|e| / mu), e = F_V(dx - x) - F_S(x): stiff near e = 0 (its slope is infinite
there), so it is integrated on its own as the report says, with backward-Euler sub-steps that
linearise F_V and F_S about the current stroke: mu v|v| + K h v = e has the closed-form
root used below, stable for any step. Its error is first order in the sub-step: `SUBSTEPS`
= 8 keeps a 3 m/s touchdown's stroke history within 5 % (of the peak stroke) of a
40-sub-step reference at 50 Hz (4 sub-steps: 9 %, 2: 18 %; docs/gear.md).
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.aircraft import Constants, load_tables
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import G0

SUBSTEPS = 8
LEGS = ("N", "L", "R")


class GearModel(SectionModel):
    name = "gear"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("cockpit", "cockpit/controls", 0))
    outputs = ("gear/loads",)

    def __init__(self, constants: Constants, n: int = 1, tables=None):
        c = self.c = constants
        self.n = n
        t = tables or load_tables(constants.directory, "gear.json")
        t.require({"TIRE_NOSE": ("tire",), "TIRE_MAIN": ("tire",), "OLEO_NOSE": ("oleo",),
                   "OLEO_MAIN": ("oleo",), "MU1_NOSE": ("oleo",), "MU1_MAIN": ("oleo",),
                   "MU2_NOSE": ("oleo",), "MU2_MAIN": ("oleo",), "MU_SIDE": ("cornering",)})
        self.t = t
        self.mu0 = t.scalar("MU0")
        self.roll_speed = t.scalar("ROLL_SPEED")
        # The report ignores tire damping (§5, 5)); at a 50 Hz frame the airframe's AB2 then
        # meets an undamped tire spring it cannot integrate stably, so a damping ratio
        # TIRE_DAMPING of the static leg load's critical value is added (0 = the report).
        self.zeta_tire = t.scalar("TIRE_DAMPING")
        w = c["WEIT"]
        share = np.array([-c["LXGL"], c["LXGN"] / 2, c["LXGN"] / 2]) / (c["LXGN"] - c["LXGL"])
        k_static = np.array([self._slope(t["TIRE_NOSE"], 0.04), self._slope(t["TIRE_MAIN"], 0.05),
                             self._slope(t["TIRE_MAIN"], 0.05)])
        self.c_tire = 2.0 * self.zeta_tire * np.sqrt(k_static * share * w / G0)
        self.dx_prev = None
        self.lx = np.array([c["LXGN"], c["LXGL"], c["LXGR"]])
        self.ly = np.array([0.0, c["LYGL"], c["LYGR"]])
        self.lz = np.array([c["LZGN"], c["LZGL"], c["LZGR"]])
        self.oleo_max = np.array([c["O:NOSE"], c["O:MAIN"], c["O:MAIN"]])
        self.tire_max = np.array([c["T:NOSE"], c["T:MAIN"], c["T:MAIN"]])
        self.x = np.zeros((n, 3))                    # oleo strokes
        self.xdot = np.zeros((n, 3))
        self._kbottom = np.array([self._slope(t["TIRE_NOSE"], c["T:NOSE"]),
                                  self._slope(t["TIRE_MAIN"], c["T:MAIN"]),
                                  self._slope(t["TIRE_MAIN"], c["T:MAIN"])]) * 10.0

    @staticmethod
    def _slope(f, y, d=1e-3):
        return float(np.ravel((f(np.array([y])) - f(np.array([y - d]))) / d)[0])

    def _per_leg(self, nose, main, x):
        out = np.empty_like(x)          # (filling columns: np.stack costs 3x as much at N = 1)
        out[:, 0], out[:, 1], out[:, 2] = nose(x[:, 0]), main(x[:, 1]), main(x[:, 2])
        return out

    def tire_force(self, y):
        """(5.2.4)-(5.2.6); zero off the ground; stiff past T:MAX (the tire bottoms)."""
        yc = np.clip(y, 0.0, self.tire_max)
        f = self._per_leg(self.t["TIRE_NOSE"], self.t["TIRE_MAIN"], yc)
        f = f + self._kbottom * np.maximum(y - self.tire_max, 0.0)
        return np.where(y > 0.0, f, 0.0)

    def oleo_force(self, x):
        """(5.2.7)-(5.2.9)."""
        return self._per_leg(self.t["OLEO_NOSE"], self.t["OLEO_MAIN"], x)

    def _oleo_step(self, dx, h):
        """One backward-Euler step of (5.2.16)-(5.2.21)."""
        x = self.x
        d = 1e-4
        fv = self.tire_force(dx - x)
        fs = self.oleo_force(x)
        k = (fv - self.tire_force(dx - x - d)) / d + (self.oleo_force(x + d) - fs) / d
        k = np.maximum(k, 0.0)
        e = fv - fs
        comp = e >= 0.0
        mu = np.where(comp, self._per_leg(self.t["MU1_NOSE"], self.t["MU1_MAIN"], x),   # (5.2.10)-(5.2.12)
                      self._per_leg(self.t["MU2_NOSE"], self.t["MU2_MAIN"], x))       # (5.2.13)-(5.2.15)
        kh = k * h
        speed = (-kh + np.sqrt(kh * kh + 4.0 * mu * np.abs(e))) / (2.0 * mu)
        v = np.where(comp, speed, -speed)                   # (5.2.16)-(5.2.21)
        self.x = np.clip(x + v * h, 0.0, self.oleo_max)     # O:NOSE / O:MAIN
        self.xdot = (self.x - x) / h

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        s, ck = inputs["state"], inputs["cockpit"]
        n1, n2, n3 = s["n1"][:, None], s["n2"][:, None], s["n3"][:, None]
        h_a = s["h"][:, None]
        lx, ly, lz = self.lx, self.ly, self.lz
        # MOTION:G
        hg = h_a - lx * n1 - ly * n2 - lz * n3                          # (5.1.1)-(5.1.3)
        dx = np.where(hg < 0.0, -hg / n3, 0.0)                          # (5.1.4)-(5.1.6)
        u, v = s["u"][:, None], s["v"][:, None]
        p, q, r = s["p"][:, None], s["q"][:, None], s["r"][:, None]
        gs = ck["steering"][:, None]
        ug_ = u + lz[0] * q                                             # (5.1.13)
        vg_ = v - lz[0] * p + lx[0] * r                                 # (5.1.14)
        ug = np.concatenate([ug_ + vg_ * gs,                            # (5.1.7)
                             (u - ly * r + lz * q)[:, 1:]], axis=1)     # (5.1.8)-(5.1.9)
        vg = np.concatenate([vg_ - ug_ * gs,                            # (5.1.10)
                             (v + lx * r - lz * p)[:, 1:]], axis=1)     # (5.1.11)-(5.1.12)
        # (5.1.15)-(5.1.17): phi_C = V_G / U_G, taken as atan2(V_G, |U_G|) so it stays finite
        # at rest and equals V/U for the small angles the report means
        phi_c = np.arctan2(vg, np.abs(ug))
        # OLEOTIRE
        if frame.drive == 0 and frame.init:
            self._settle(dx)
        elif frame.drive and (np.any(dx > 0.0) or np.any(self.x > 0.0)):
            h = frame.dt / SUBSTEPS        # (airborne and extended: nothing moves)
            for _ in range(SUBSTEPS):
                self._oleo_step(dx, h)
        y = dx - self.x                                                 # (5.2.1)-(5.2.3)
        fv = self.tire_force(y)                                         # (5.2.4)-(5.2.6)
        if self.dx_prev is not None and frame.drive:                    # tire damping
            ydot = (dx - self.dx_prev) / frame.dt - self.xdot
            fv = np.where(fv > 0.0, np.maximum(fv + self.c_tire * ydot, 0.0), 0.0)
        self.dx_prev = dx
        loaded = fv > 0.0
        fs = np.where(loaded | (self.x > 0), self.oleo_force(self.x), 0.0)   # (5.2.7)-(5.2.9)
        # GEAR
        direction = np.tanh(ug / self.roll_speed)                       # friction opposes rolling
        brakes = np.stack([np.zeros_like(ck["brake_left"]), ck["brake_left"],
                           ck["brake_right"]], axis=1)
        rz = -fv * n3                                                   # (5.3.3), (5.3.6), (5.3.9)
        rx = -fv * n1 + (self.mu0 + brakes) * direction * rz            # (5.3.1), (5.3.4), (5.3.7)
        mu_side = self.t["MU_SIDE"](phi_c)                              # (5.3.10)-(5.3.12)
        ry = -fv * n2 + mu_side * rz                                    # (5.3.2), (5.3.5), (5.3.8)
        theta, phi = s["theta"][:, None], s["phi"][:, None]
        ct, st, cp, sp = np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
        xg = rx * ct + ry * st * sp + rz * st * cp                      # (5.3.13), (5.3.16), (5.3.19)
        yg = ry * cp - rz * sp                                          # (5.3.14), (5.3.17), (5.3.20)
        zg = rx * n1 + ry * n2 + rz * n3                                # (5.3.15), (5.3.18), (5.3.21)
        lg = ly * zg - lz * yg                                          # (5.3.22), (5.3.25), (5.3.28)
        mg = lz * xg - lx * zg                                          # (5.3.23), (5.3.26), (5.3.29)
        ng = lx * yg - ly * xg                                          # (5.3.24), (5.3.27), (5.3.30)
        return {"gear/loads": dict(
            x_g=xg.sum(1), y_g=yg.sum(1), z_g=zg.sum(1),                # (5.3.31)-(5.3.33)
            l_g=lg.sum(1), m_g=mg.sum(1), n_g=ng.sum(1),                # (5.3.34)-(5.3.36)
            hga=h_a[:, 0], wheel_height=hg, deflection=dx, cornering=phi_c, oleo=self.x.copy(),
            oleo_rate=self.xdot.copy(), tire=np.maximum(y, 0.0), tire_force=fv, oleo_force=fs,
            rx=rx, ry=ry, rz=rz, on_ground=loaded)}

    def _settle(self, dx):
        """INIT (DRIVE = 0): the oleo at its static stroke for the current deflection
        (F_V(dx - x) = F_S(x)), found by bisection, so a ground start begins at rest."""
        lo = np.zeros_like(dx)
        hi = np.minimum(dx, self.oleo_max)
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            e = self.tire_force(dx - mid) - self.oleo_force(mid)
            lo = np.where(e > 0, mid, lo)
            hi = np.where(e > 0, hi, mid)
        self.x = np.where(dx > 0, 0.5 * (lo + hi), 0.0)
        self.xdot = np.zeros_like(self.x)
