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
from fspk_core.numerics.limits import clamp
from fspk_core.numerics.stacking import columns

SUBSTEPS = 8
LEGS = ("N", "L", "R")
ULTIMATE_FACTOR = 1.5      # FAR 25.303: ultimate load = 1.5 x limit load; past it a leg fails


class GearModel(SectionModel):
    name = "gear"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("cockpit", "cockpit/controls", 0))
    outputs = ("gear/loads",)
    state_attrs = ("x", "xdot", "grip", "touched", "struck", "over_load", "collapsed",
                   "off_runway")

    # (over 60 lines: one statement a quantity of the gear's data, in the order of §5)
    def __init__(self, constants: Constants, n: int = 1, tables=None, runway: dict | None = None):
        c = self.c = constants
        self.n = n
        t = tables or load_tables(constants.directory, "gear.json")
        t.require({"TIRE_NOSE": ("tire",), "TIRE_MAIN": ("tire",), "OLEO_NOSE": ("oleo",),
                   "OLEO_MAIN": ("oleo",), "MU1_NOSE": ("oleo",), "MU1_MAIN": ("oleo",),
                   "MU2_NOSE": ("oleo",), "MU2_MAIN": ("oleo",), "MU_SIDE": ("cornering",)})
        self.t = t
        self.mu0 = t.scalar("MU0")
        # The report ignores tire damping (§5, 5)); at a 50 Hz frame the airframe's AB2 then
        # meets an undamped tire spring it cannot integrate stably, so a damping ratio
        # TIRE_DAMPING of the static leg load's critical value is added (0 = the report).
        self.zeta_tire = t.scalar("TIRE_DAMPING")
        w = c["WEIT"]
        share = np.array([-c["LXGL"], c["LXGN"] / 2, c["LXGN"] / 2]) / (c["LXGN"] - c["LXGL"])
        self.leg_mass = share * w / G0                   # each leg's static share of the mass
        k_static = np.array([self._slope(t["TIRE_NOSE"], 0.04), self._slope(t["TIRE_MAIN"], 0.05),
                             self._slope(t["TIRE_MAIN"], 0.05)])
        self.c_tire = 2.0 * self.zeta_tire * np.sqrt(k_static * self.leg_mass)
        self.lx = np.array([c["LXGN"], c["LXGL"], c["LXGR"]])
        self.ly = np.array([0.0, c["LYGL"], c["LYGR"]])
        self.lz = np.array([c["LZGN"], c["LZGL"], c["LZGR"]])
        self.oleo_max = np.array([c["O:NOSE"], c["O:MAIN"], c["O:MAIN"]])
        self.tire_max = np.array([c["T:NOSE"], c["T:MAIN"], c["T:MAIN"]])
        self.x = np.zeros((n, 3))                    # oleo strokes
        self.xdot = np.zeros((n, 3))
        # Past T:MAX the tire goes on with the slope it has at T:MAX, and the structure's
        # bottoming stop (rim, axle) adds a damper only: it can take energy, never give any
        # back (docs/gear.md, docs/report-gaps.md). Its coefficient is half of what arrests
        # the leg's share of the mass in one frame (lambda dt = -0.5 for the frame's AB2).
        self._k_past_max = np.array([self._slope(t["TIRE_NOSE"], c["T:NOSE"]),
                                     self._slope(t["TIRE_MAIN"], c["T:MAIN"]),
                                     self._slope(t["TIRE_MAIN"], c["T:MAIN"])])
        # The tire's grip on the runway (GEAR, docs/gear.md): a horizontal spring-damper
        # anchored at the contact patch that slides once its force reaches the friction limit
        # (elasto-plastic). Stiffness TIRE_GRIP_STIFFNESS of the vertical one at the static
        # deflection, damping TIRE_GRIP_DAMPING of the leg's critical value.
        self.k_grip = t.scalar("TIRE_GRIP_STIFFNESS") * k_static
        self.c_grip = 2.0 * t.scalar("TIRE_GRIP_DAMPING") * np.sqrt(self.k_grip * self.leg_mass)
        self.mu_side_max = float(np.max(np.abs(t["MU_SIDE"](np.array([np.pi / 2])))))
        self.cornering_speed = t.scalar("CORNERING_SPEED")
        # the strut's friction (not in the report's law): OLEO_FRICTION of the static leg load
        self.oleo_friction = t.scalar("OLEO_FRICTION") * self.leg_mass * G0
        # the recoil's laminar term (not in the report's law): extending, a damping linear in
        # the stroke rate, OLEO_RECOIL_LINEAR static leg loads per m/s, beside mu2's
        # velocity-squared one, which vanishes at the slow extension after a light touchdown
        # (JSBSim's struts have a linear rebound coefficient likewise; docs/gear.md)
        self.c_recoil = t.scalar("OLEO_RECOIL_LINEAR") * self.leg_mass * G0
        self.grip = np.zeros((n, 2, 3))              # contact-patch deflections (x, y) per leg
        # What the ground must not touch (gear.json points, moved to the CG as the legs are
        # by AIRPLANE) and the runway the wheels must stay on (x from the threshold, |y|)
        self.point_names = tuple(t.points)
        self.points = (np.array([t.points[k] for k in self.point_names]).reshape(-1, 3)
                       + np.array([c["XCG"], 0.0, c["ZCG"]]))
        self.runway = runway
        self.limit_sink = t.scalar("LIMIT_SINK")
        self.limit_load = np.array([t.scalar("LIMIT_LOAD_NOSE"), t.scalar("LIMIT_LOAD_MAIN"),
                                    t.scalar("LIMIT_LOAD_MAIN")])
        self.ultimate_load = ULTIMATE_FACTOR * self.limit_load
        self.struck = np.zeros((n, len(self.point_names)), dtype=bool)
        self.over_load = np.zeros((n, 3), dtype=bool)        # a leg above its limit load now
        self.collapsed = np.zeros((n, 3), dtype=bool)
        self.touched = np.ones((n, 3), dtype=bool)           # since the aircraft was airborne
        self.off_runway = np.zeros(n, dtype=bool)

    @staticmethod
    def _slope(f, y, d=1e-3):
        return float(np.ravel((f(np.array([y])) - f(np.array([y - d]))) / d)[0])

    def _per_leg(self, nose, main, x):
        if x.shape[0] == 1:             # one aircraft: the tables' point path on its floats
            a, b, c = x[0].tolist()     # (up to 144 lookups a frame on the ground)
            return np.array([[nose.point(a), main.point(b), main.point(c)]])
        return columns([nose(x[:, 0]), main(x[:, 1]), main(x[:, 2])])

    def tire_force(self, y):
        """(5.2.4)-(5.2.6); zero off the ground; past T:MAX on the slope at T:MAX (the
        bottoming stop's damping is added in step, where the deflection rate is known)."""
        yc = clamp(y, 0.0, self.tire_max)
        f = self._per_leg(self.t["TIRE_NOSE"], self.t["TIRE_MAIN"], yc)
        f = f + self._k_past_max * np.maximum(y - self.tire_max, 0.0)
        return np.where(y > 0.0, f, 0.0)

    def oleo_force(self, x):
        """(5.2.7)-(5.2.9)."""
        return self._per_leg(self.t["OLEO_NOSE"], self.t["OLEO_MAIN"], x)

    def _damping(self, y, dt):
        """The damper in series with the oleo where the tire touches: the tire's own
        (TIRE_DAMPING) and, past T:MAX, the bottoming stop's."""
        c_stop = 0.5 * self.leg_mass / dt
        return np.where(y > 0.0, self.c_tire + np.where(y > self.tire_max, c_stop, 0.0), 0.0)

    def _oleo_step(self, dx, dx_rate, h, dt):
        """One backward-Euler step of (5.2.16)-(5.2.21), the tire's damper in series: the
        force through the tire F_V(dx - x) + c (dx_rate - v) meets F_S(x) + mu v|v|, so
        mu v|v| + (K h + c) v = F_V - F_S + c dx_rate. A tire that would pull unloads: the
        oleo then extends on its air spring alone."""
        x = self.x
        d = 1e-4
        y = dx - x
        fv = self.tire_force(y)
        fs = self.oleo_force(x)
        k_tire = (fv - self.tire_force(y - d)) / d
        k_oleo = np.maximum((self.oleo_force(x + d) - fs) / d, 0.0)
        c = self._damping(y, dt)
        v = self._oleo_rate(fv - fs + c * dx_rate, np.maximum(k_tire + k_oleo, 0.0) * h + c, x)
        unloads = (y > 0.0) & (fv + c * (dx_rate - v) < 0.0)
        if unloads.any():
            v = np.where(unloads, self._oleo_rate(-fs, k_oleo * h, x), v)
        self.x = clamp(x + v * h, 0.0, self.oleo_max)     # O:NOSE / O:MAX: a rigid stop
        self.xdot = (self.x - x) / h

    def _oleo_rate(self, e, linear, x):
        """The root v of mu v|v| + linear v + F_f sign(v) = e, mu by the sign of e; the
        strut's seal and bearing friction F_f holds it while |e| <= F_f; extending, the
        recoil's laminar damping adds to the linear term."""
        comp = e >= 0.0
        e = np.maximum(np.abs(e) - self.oleo_friction, 0.0)
        linear = np.where(comp, linear, linear + self.c_recoil)
        mu = np.where(comp, self._per_leg(self.t["MU1_NOSE"], self.t["MU1_MAIN"], x),   # (5.2.10)-(5.2.12)
                      self._per_leg(self.t["MU2_NOSE"], self.t["MU2_MAIN"], x))       # (5.2.13)-(5.2.15)
        speed = (-linear + np.sqrt(linear * linear + 4.0 * mu * e)) / (2.0 * mu)
        return np.where(comp, speed, -speed)                                        # (5.2.16)-(5.2.21)

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        s, ck = inputs["state"], inputs["cockpit"]
        hg, dx, dx_rate, ug, vg, phi_c = self._motion_g(s, ck)
        y, fv, loaded, fs = self._oleotire(frame, dx, dx_rate)
        loads = self._gear(s, ck, ug, vg, phi_c, fv, frame)
        if frame.drive:
            self._watch(s, s["h"], loaded, -loads["rz"])
        return {"gear/loads": dict(
            loads, hga=s["h"], wheel_height=hg, deflection=dx, cornering=phi_c,
            oleo=self.x.copy(), oleo_rate=self.xdot.copy(), tire=np.maximum(y, 0.0),
            tire_force=fv, oleo_force=fs, on_ground=loaded)}

    def _motion_g(self, s, ck):
        """MOTION:G (5.1.1)-(5.1.17): each wheel's height, the legs' deflections and their
        rates, the wheels' velocities along and across their heading, the cornering angle."""
        n1, n2, n3 = s["n1"][:, None], s["n2"][:, None], s["n3"][:, None]
        h_a = s["h"][:, None]
        lx, ly, lz = self.lx, self.ly, self.lz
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
        # (5.1.15)-(5.1.17): phi_C = V_G / U_G, taken as atan2(V_G, |U_G|) so it is finite at
        # rest and V/U for the small angles the report means
        phi_c = np.arctan2(vg, np.abs(ug))
        # the legs' deflection rates from the wheels' earth-vertical velocities (5.1.4)-(5.1.6)
        wheel_down = (n1 * (u + lz * q - ly * r) + n2 * (v + lx * r - lz * p)
                      + n3 * (s["w"][:, None] + ly * p - lx * q))
        dx_rate = np.where(hg < 0.0, wheel_down / n3, 0.0)
        return hg, dx, dx_rate, ug, vg, phi_c

    def _oleotire(self, frame, dx, dx_rate):
        """OLEOTIRE (5.2.1)-(5.2.21): oleo and tire in series, sub-stepped; (the tire's
        deflection, its force, the wheels loaded, the oleo's force)."""
        if frame.drive == 0 and frame.init:
            self._settle(dx)
        elif frame.drive and ((dx > 0.0).any() or (self.x > 0.0).any()):
            # The deflection moves at its rate through the sub-steps and reaches this
            # frame's value at the last one, so the oleo and the tire's damper see one history
            h = frame.dt / SUBSTEPS        # (airborne and extended: nothing moves)
            for j in range(1, SUBSTEPS + 1):
                dx_j = np.where(dx > 0.0, dx - dx_rate * (frame.dt - j * h), 0.0)
                self._oleo_step(dx_j, dx_rate, h, frame.dt)
        y = dx - self.x                                                 # (5.2.1)-(5.2.3)
        fv = self.tire_force(y)                                         # (5.2.4)-(5.2.6)
        if frame.drive:                                 # with the damper in series (above)
            fv = np.maximum(fv + self._damping(y, frame.dt) * (dx_rate - self.xdot), 0.0)
        loaded = fv > 0.0
        fs = np.where(loaded | (self.x > 0), self.oleo_force(self.x), 0.0)   # (5.2.7)-(5.2.9)
        return y, fv, loaded, fs

    def _gear(self, s, ck, ug, vg, phi_c, fv, frame) -> dict:
        """GEAR (5.3.1)-(5.3.36): the wheels' reactions with rolling, braking and side
        friction, and their forces and moments about the CG."""
        lx, ly, lz = self.lx, self.ly, self.lz
        brakes = columns([0.0, ck["brake_left"], ck["brake_right"]])
        theta, phi = s["theta"][:, None], s["phi"][:, None]
        ct, st, cp, sp = np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
        # The reactions in the heading-aligned earth axes of (5.3.13)-(5.3.21) (theta and phi
        # only). The report writes the strut's share as -F_V (n1, n2, n3) and turns R back
        # to body axes with the body-to-earth matrix again; for the strut the two slips
        # cancel, for the friction they do not. Here the strut acts along the leg (body z,
        # whose earth components are the matrix's third column) and R goes back through the
        # transpose (docs/report-gaps.md).
        leg_x, leg_y, leg_z = st * cp, -sp, ct * cp
        rz = -fv * leg_z                                                # (5.3.3), (5.3.6), (5.3.9)
        load = -rz
        fx, fy = self._grip(ug, vg, load, (self.mu0 + brakes) * load,
                            self.mu_side_max * load, frame)
        # Rolling and braking friction (mu_0 + C_B) R_z against U_G is the grip's limit. The
        # side force is the report's MU_SIDE(phi_C) R_z from CORNERING_SPEED V_C up; below,
        # it blends into the grip with the weight |U_G| / V_C, which also bounds the report's
        # law: its slip damping MU_SIDE'(0) R_z / |U_G| grows without limit as the wheel stops
        # and turns the side friction on/off at 50 Hz (docs/gear.md)
        w = np.minimum(np.abs(ug) / self.cornering_speed, 1.0)
        mu_side = self.t["MU_SIDE"](phi_c)                              # (5.3.10)-(5.3.12)
        rx = -fv * leg_x + fx                                           # (5.3.1), (5.3.4), (5.3.7)
        ry = -fv * leg_y + w * mu_side * rz + (1.0 - w) * fy            # (5.3.2), (5.3.5), (5.3.8)
        xg = rx * ct - rz * st                                          # (5.3.13), (5.3.16), (5.3.19)
        yg = rx * st * sp + ry * cp + rz * ct * sp                      # (5.3.14), (5.3.17), (5.3.20)
        zg = rx * st * cp - ry * sp + rz * ct * cp                      # (5.3.15), (5.3.18), (5.3.21)
        lg = ly * zg - lz * yg                                          # (5.3.22), (5.3.25), (5.3.28)
        mg = lz * xg - lx * zg                                          # (5.3.23), (5.3.26), (5.3.29)
        ng = lx * yg - ly * xg                                          # (5.3.24), (5.3.27), (5.3.30)
        return dict(x_g=xg.sum(1), y_g=yg.sum(1), z_g=zg.sum(1),           # (5.3.31)-(5.3.33)
                    l_g=lg.sum(1), m_g=mg.sum(1), n_g=ng.sum(1),           # (5.3.34)-(5.3.36)
                    rx=rx, ry=ry, rz=rz)

    def _watch(self, s, h, loaded, load):
        """Crashes and limits of this frame as events: a structure point below the ground,
        a wheel on the ground off the runway, a leg past its ultimate load (crash: the run
        ends); a touchdown above the limit sink rate, the nose wheel down before both mains,
        a leg past its limit load (limit). Each is named once, when it begins."""
        n1, n2, n3 = s["n1"][:, None], s["n2"][:, None], s["n3"][:, None]
        px, py, pz = self.points[:, 0], self.points[:, 1], self.points[:, 2]
        depth = h[:, None] - px * n1 - py * n2 - pz * n3        # (5.1.1)'s height of a point
        where = {"x_m": s["x_e"], "y_m": s["y_e"], "h_m": h, "sink_m_s": s["z_e_dot"]}

        def report(kind, what, members, **values):
            for i in np.flatnonzero(members):
                args = {"what": what, "member": int(i),
                        **{k: round(float(v[i]), 4) for k, v in {**where, **values}.items()}}
                self.events.append((kind, args))

        # each kind's points or legs looked at one by one only when one of them has it (the
        # usual frame has none: 18 searches of empty masks cost a tenth of the step)
        below = depth < 0.0
        hit = below & ~self.struck
        if hit.any():
            for j, name in enumerate(self.point_names):
                report("crash", f"{name} strike", hit[:, j])
        self.struck |= below
        collapse = (load > self.ultimate_load) & ~self.collapsed
        if collapse.any():
            for j, leg in enumerate(LEGS):
                report("crash", f"gear {leg} collapse (load above 1.5 x limit)", collapse[:, j],
                       load_n=load[:, j])
        self.collapsed |= collapse
        over = load > self.limit_load
        fresh = over & ~self.over_load
        if fresh.any():
            for j, leg in enumerate(LEGS):
                report("limit", f"gear {leg} load above its limit", fresh[:, j],
                       load_n=load[:, j])
        self.over_load = over
        if self.runway is not None:
            wx = s["x_e"][:, None] + s["l1"][:, None] * self.lx + s["l2"][:, None] * self.ly \
                + s["l3"][:, None] * self.lz
            wy = s["y_e"][:, None] + s["m1"][:, None] * self.lx + s["m2"][:, None] * self.ly \
                + s["m3"][:, None] * self.lz
            off = loaded & ((wx < 0.0) | (wx > self.runway["length_m"])
                            | (np.abs(wy) > self.runway["half_width_m"]))
            excursion = off.any(axis=1)
            report("crash", "runway excursion", excursion & ~self.off_runway)
            self.off_runway |= excursion
        down = loaded.any(axis=1)
        touchdown = down & ~self.touched.any(axis=1)      # first contact after being airborne
        report("limit", "touchdown sink above the limit sink rate",
               touchdown & (s["z_e_dot"] > self.limit_sink), limit_m_s=np.full(self.n, self.limit_sink))
        now = self.touched | loaded
        report("limit", "nose wheel down before both mains",
               loaded[:, 0] & ~self.touched[:, 0] & ~(now[:, 1] & now[:, 2]))
        self.touched = np.where(down[:, None], self.touched | loaded, False)

    def _grip(self, ug, vg, load, fx_max, fy_max, frame: FrameInfo):
        """The contact patch's horizontal forces (x along the wheel, y across): a spring on
        the patch's deflection and a damper on the slip velocity, each limited to its
        friction; past the limit the patch slides (its deflection held at the limit), so a
        stopped aircraft is held, a rolling one feels the friction. Unloaded: no deflection."""
        d = self.grip
        if frame.drive:
            d = d + np.stack([ug, vg], axis=1) * frame.dt
        limit = np.stack([fx_max, fy_max], axis=1)
        d = clamp(d, -limit / self.k_grip, limit / self.k_grip)
        d = np.where((load > 0.0)[:, None, :], d, 0.0)
        self.grip = d
        f = clamp(-(self.k_grip * d + self.c_grip * np.stack([ug, vg], axis=1)), -limit, limit)
        return f[:, 0], f[:, 1]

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
