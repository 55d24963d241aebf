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
from fspk_core.numerics.compiled import field_tuple, floats
from fspk_core.numerics.packed_tables import pack
from fspk_core.numerics.units import G0

from . import kernel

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
        self._pack()

    @staticmethod
    def _slope(f, y, d=1e-3):
        return float(np.ravel((f(np.array([y])) - f(np.array([y - d]))) / d)[0])

    def _pack(self):
        """The data as the kernel takes it (fspk_gear.kernel: its rows and tables by name)."""
        t = self.t
        rows = {kernel.LX: self.lx, kernel.LY: self.ly, kernel.LZ: self.lz,
                kernel.OLEO_MAX: self.oleo_max, kernel.TIRE_MAX: self.tire_max,
                kernel.K_PAST_MAX: self._k_past_max, kernel.C_TIRE: self.c_tire,
                kernel.LEG_MASS: self.leg_mass, kernel.K_GRIP: self.k_grip,
                kernel.C_GRIP: self.c_grip, kernel.FRICTION: self.oleo_friction,
                kernel.C_RECOIL: self.c_recoil, kernel.LIMIT_LOAD: self.limit_load,
                kernel.ULTIMATE_LOAD: self.ultimate_load}
        self._legs = np.zeros((kernel.LEG_ROWS, 3))
        for row, values in rows.items():
            self._legs[row] = values
        runway = self.runway or {}
        self._scalars = np.array([self.mu0, self.mu_side_max, self.cornering_speed,
                                  self.limit_sink, runway.get("length_m", 0.0),
                                  runway.get("half_width_m", 0.0)], dtype=float)
        self._tables = pack([t["TIRE_NOSE"], t["TIRE_MAIN"], t["OLEO_NOSE"], t["OLEO_MAIN"],
                             t["MU1_NOSE"], t["MU1_MAIN"], t["MU2_NOSE"], t["MU2_MAIN"],
                             t["MU_SIDE"]])

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        """MOTION:G, OLEOTIRE and GEAR (report §5) in one compiled call (fspk_gear.kernel);
        the crash and limit watch's events named here from its flags."""
        s, ck = inputs["state"], inputs["cockpit"]
        n = self.n
        block = np.empty((7, n, 3))
        hg, dx, phi_c, tire, fv, fs, _ = block
        r = np.empty((3, n, 3))
        sums = np.empty((6, n))
        loaded = np.empty((n, 3), dtype=bool)
        flags = np.zeros((n, len(self.point_names) + kernel.EVENT_COLUMNS), dtype=bool)
        fields = field_tuple(s, kernel.STATE_FIELDS)
        count = kernel.step(self._legs, self._scalars, self._tables, self.runway is not None,
                            self.points, frame.init, frame.drive, frame.dt, SUBSTEPS, fields,
                            floats(ck["steering"]), floats(ck["brake_left"]),
                            floats(ck["brake_right"]), self.x, self.xdot, self.grip,
                            self.struck, self.over_load, self.collapsed, self.touched,
                            self.off_runway, hg, dx, phi_c, tire, fv, fs, loaded, r, sums,
                            flags)
        if count:
            self._report(s, flags, -r[2])
        return {"gear/loads": dict(
            x_g=sums[0], y_g=sums[1], z_g=sums[2], l_g=sums[3], m_g=sums[4], n_g=sums[5],
            rx=r[0], ry=r[1], rz=r[2], hga=s["h"], wheel_height=hg, deflection=dx,
            cornering=phi_c, oleo=self.x.copy(), oleo_rate=self.xdot.copy(), tire=tire,
            tire_force=fv, oleo_force=fs, on_ground=loaded)}

    def _report(self, s, flags, load):
        """The watch's flags of this frame as events, in the order of its kinds (the points'
        strikes, the legs' collapses and limit loads, the runway excursion, the touchdown's
        sink, the nose wheel first), members in order within each."""
        where = {"x_m": s["x_e"], "y_m": s["y_e"], "h_m": s["h"], "sink_m_s": s["z_e_dot"]}

        def report(kind, what, members, **values):
            for i in np.flatnonzero(members):
                args = {"what": what, "member": int(i),
                        **{k: round(float(v[i]), 4) for k, v in {**where, **values}.items()}}
                self.events.append((kind, args))

        p = len(self.point_names)
        for j, name in enumerate(self.point_names):
            report("crash", f"{name} strike", flags[:, j])
        for j, leg in enumerate(LEGS):
            report("crash", f"gear {leg} collapse (load above 1.5 x limit)",
                   flags[:, p + kernel.COLLAPSE + j], load_n=load[:, j])
        for j, leg in enumerate(LEGS):
            report("limit", f"gear {leg} load above its limit",
                   flags[:, p + kernel.OVER_LIMIT + j], load_n=load[:, j])
        report("crash", "runway excursion", flags[:, p + kernel.EXCURSION])
        report("limit", "touchdown sink above the limit sink rate", flags[:, p + kernel.SINK],
               limit_m_s=np.full(self.n, self.limit_sink))
        report("limit", "nose wheel down before both mains", flags[:, p + kernel.NOSE_FIRST])

