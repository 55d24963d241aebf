"""機体運動計算部 as a SectionModel: the tasks of tasks.py and wind.py in the frame schedule.

Frame k (DESIGN §2): the aero coefficients, gear loads and engine X_T, Z_T of frame k-1 give
the forces at state k-1 (AIRFORCE, FORCE) and its derivatives (MOTION, EULER, EARTH);
Adams-Bashforth 2 advances to state k; DCOSINE, WIND, AIRFLOW and FLOWANGL then describe
frame k. The forces of k-1 are published stamped k-1. INIT frames (DRIVE = 0) hold the
aircraft at its trim point while TRIM:SET adjusts it (trim.py); HOLD is handled by the node.
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.aircraft import Constants
from fspk_core.numerics.integrators import AB2
from fspk_core.contract.model import (FrameInfo, SectionModel, ServiceSpec, flag_values, number,
                                      switch)
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.stacking import rows

from . import tasks
from .trim import InitialValues, TrimSet, load_trim_gains
from .wind import SEEDS, Wind, WindSettings, wind_settings

STATE_KEYS = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x_e", "y_e", "z_e")


class AirframeModel(SectionModel):
    name = "airframe"
    inputs = (InputSpec("aero", "aero/coefficients", 1),
              InputSpec("gear", "gear/loads", 1),
              InputSpec("engine", "engine/outputs", 1),
              InputSpec("flags", "cockpit/flags", 1),
              # TRIM:SET's DF:CP, DS:CP and SCAS / DCS flap and spoiler (Table 3.1), read in
              # INIT: the cockpit's output carries the autopilots' share it summed in
              InputSpec("cockpit", "cockpit/controls", 1, optional=True))
    outputs = ("airframe/state", "airframe/air", "airframe/trim")
    lagged_outputs = ("airframe/forces",)
    commands = ("wind", "trim")
    services = (ServiceSpec("airframe/wind", "fspk_msgs/srv/Wind", "wind"),
                ServiceSpec("airframe/trim", "fspk_msgs/srv/Trim", "trim"))
    state_attrs = ("trim", "wind", "ab_motion", "ab_euler", "ab_earth", "ab_attitude", "state",
                   "quat", "principal", "prev_air", "view", "prev_alpha", "prev_beta", "was_run")

    def __init__(self, constants: Constants, initial: InitialValues, n: int = 1,
                 seeds=SEEDS, wind: WindSettings | None = None, gains: dict | None = None,
                 strict: bool = True):
        self.c = constants
        self.n = n
        self.trim = TrimSet(constants, initial, n, gains or load_trim_gains())
        self.wind = Wind(n, seeds)
        if wind is not None:
            self.wind.settings = wind
        self.ab_motion, self.ab_euler, self.ab_earth = AB2(), AB2(), AB2()
        self.ab_attitude = AB2()
        self.state = self.trim.state()
        self.quat = tasks.quaternion_of(self.state["phi"], self.state["theta"], self.state["psi"])
        self._quat_cosines = (None, None)   # (quaternion, its DCOSINE), computed once
        self.principal = False     # DCOSINE's principal values: the fixed-point frame only
        self.prev_air = None
        self.view = True
        self.prev_alpha = self.prev_beta = None
        self.was_run = False
        self.strict = strict         # False in a batch: a member's bad value is its own (tasks.airflow)

    # ---- commands -------------------------------------------------------------------
    def check_command(self, kind, args):
        super().check_command(kind, args)
        if kind == "wind":
            for key, most in (("north_kt", 200.0), ("west_kt", 200.0), ("down_kt", 50.0),
                              ("gust_kt", 100.0)):
                number(f"wind: {key}", args.get(key, 0.0), -most, most)
            number("wind: sigma_u [m/s]", args.get("sigma_u", 0.0), 0.0, 20.0)
            for key in ("gust_x", "gust_y", "gust_z"):
                switch(f"wind: {key}", args.get(key, False))
        elif kind == "trim":
            InitialValues.from_request(args)       # raises CommandError naming the field

    def apply_command(self, kind, args):
        if kind == "wind":
            self.wind.settings = wind_settings(args)
        elif kind == "trim":
            self.trim.restart(InitialValues.from_request(args))
        else:
            super().apply_command(kind, args)

    # ---- the frame ------------------------------------------------------------------
    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        aero, gear, engine = inputs["aero"], inputs["gear"], inputs["engine"]
        self.principal = frame.fixed_point
        flags = {}
        if inputs["flags"] is not None:      # TASK WIND's switches (Table 3.4)
            flags = flag_values(inputs["flags"])
            ws = self.wind.settings
            ws.gust_x, ws.gust_y, ws.gust_z = (flags.get(k, 0) == 1
                                               for k in ("GUST:X", "GUST:Y", "GUST:Z"))
            self.view = flags.get("VIEW", 1) == 1       # EARTH's forward-motion start
        have_prev = aero is not None and self.prev_air is not None
        out = {}
        if have_prev:
            forces, deriv = self._derivatives(aero, gear, engine)
            out["airframe/forces"] = {**forces, **deriv}
        if frame.init:
            if self.was_run:
                self.trim.restart(self.trim.initials)
            if have_prev:
                self.trim.update(deriv, self.prev_air, aero, frame.fixed_point)
            self._trim_configuration(inputs, flags)
            self.trim.steady_wind = self.wind.steady()
            self.state = self.trim.state()
            self._reset_integrators()
            self.was_run = False
        elif have_prev:
            if not self.was_run:
                self._reset_integrators()
            self._integrate(deriv, frame.dt)
            self.was_run = True
        dcm = self._cosines()
        s = {**self.state, **dcm}
        h = -s["z_e"]
        # WIND runs before AIRFLOW (Table 3.2): its V_TAS is the frame before's (4.10.1)-(4.10.6)
        tas = self.prev_air["tas"] if self.prev_air is not None else self.trim.v
        wind = self.wind.step(frame.dt, tas, h, self.c["SPAN"],
                              [dcm[k] for k in ("l1", "l2", "l3", "m1", "m2", "m3", "n1", "n2",
                                                "n3")], advance=frame.drive == 1)
        air = tasks.airflow(s, wind, self.c, self.strict)
        first = frame.init or self.prev_alpha is None
        angles, alpha, beta = tasks.flow_angles(air, self.c, self.prev_alpha, self.prev_beta,
                                                frame.dt, first)
        self.prev_alpha, self.prev_beta = alpha, beta
        air.update(angles)
        air.update(wind)
        self.prev_air = air
        phid, thed, psid = tasks.euler_rates(s)
        xed, yed, zed = tasks.earth_rates(s)
        out["airframe/state"] = {
            **{k: s[k] for k in STATE_KEYS}, **{k: dcm[k] for k in
                                              ("l1", "l2", "l3", "m1", "m2", "m3", "n1", "n2",
                                               "n3")},
            "phi_dot": phid, "theta_dot": thed, "psi_dot": psid,
            "x_e_dot": xed, "y_e_dot": yed, "z_e_dot": zed,
            "h": h, "hg": np.minimum(h, 30.0)}
        out["airframe/air"] = air
        out["airframe/trim"] = self.trim.values()
        return out

    def _trim_configuration(self, inputs, flags):
        """TRIM:SET's flap and spoiler from the cockpit or the request, less what the
        cockpit summed in from the engaged autopilots (TrimSet.configuration)."""
        ck = inputs.get("cockpit")
        z = np.zeros(self.n)
        flap, spoiler = (z, z) if ck is None else (ck["autopilot_flap"], ck["autopilot_spoiler"])
        self.trim.configuration(ck, flap, spoiler, flags.get("MASTER", 1) == 1)

    def _derivatives(self, aero, gear, engine):
        """Forces and derivatives at state k-1 from the inputs of frame k-1."""
        air = self.prev_air
        coef = (aero["c_l"], aero["c_d"], aero["c_m"], aero["c_y"], aero["c_roll"],
                aero["c_n"])
        fa = tasks.air_forces(coef, air["qbar_s"], air["cos_alpha"], air["sin_alpha"], self.c)
        ft = tasks.total_forces(fa, gear, engine)
        s = {**self.state, **self._cosines()}
        deriv = tasks.motion_derivatives(s, ft, self.c)
        self._rates = (s, deriv)
        return {**fa, **ft}, deriv

    def _integrate(self, deriv, dt):
        s, _ = self._rates
        st = self.state
        x = rows([st[k] for k in ("u", "v", "w", "p", "q", "r")])
        f = rows([deriv[k] for k in ("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")])
        e = rows([st[k] for k in ("phi", "theta", "psi")])
        fe = rows(tasks.euler_rates(s))
        p = rows([st[k] for k in ("x_e", "y_e", "z_e")])
        fp = rows(tasks.earth_rates(s))
        if not self.view:              # VIEW = 0: the forward motion (X_E, Y_E) waits
            fp[0], fp[1] = 0.0, 0.0
        x = self.ab_motion.step(x, f, dt)                 # MOTION, AB2J
        if self.principal:
            e = self.ab_euler.step(e, fe, dt)             # EULER, AB2J
        else:                                             # the same step on the quaternion
            fq = tasks.quaternion_rates(self.quat, s["p"], s["q"], s["r"])
            quat = self.ab_attitude.step(self.quat, fq, dt)
            self.quat = quat / np.sqrt((quat * quat).sum(axis=0))
            d, (phi, theta, psi) = tasks.quaternion_cosines(self.quat)
            self._quat_cosines = (self.quat, d)           # DCOSINE of this frame, once
            # heading stays continuous (unlimited, as EULER's): the turn since the last frame
            psi = e[2] + tasks.turn_between(e[2], psi)
            e = rows([phi, theta, psi])
        p = self.ab_earth.step(p, fp, dt)                 # EARTH, AB2K
        self.state = {**dict(zip(("u", "v", "w", "p", "q", "r"), x)),
                      **dict(zip(("phi", "theta", "psi"), e)),
                      **dict(zip(("x_e", "y_e", "z_e"), p))}

    def prime_alpha_rate(self, rate, dt: float):
        """The next RUN frame's FLOWANGL (4.6.8) sees alpha changing at `rate` [rad/s] per
        aircraft, the frame before's alpha moved back by rate dt: the linear model's
        alpha-dot column (fspk_core/commands/linear.py), which INIT frames cannot show."""
        self.prev_alpha = self.prev_alpha - np.asarray(rate, dtype=float) * dt

    def set_state(self, state: dict):
        """Start from this state (STATE_KEYS, arrays of n) instead of the trim point: the
        attitude quaternion and the integrators start anew from it."""
        self.state = {k: np.asarray(state[k], dtype=float).copy() for k in STATE_KEYS}
        self._reset_integrators()

    def _cosines(self) -> dict:
        """DCOSINE: from the Euler angles in the fixed-point frame, else the quaternion."""
        st = self.state
        if self.principal:
            return tasks.direction_cosines(st["phi"], st["theta"], st["psi"], principal=True)
        quat, d = self._quat_cosines
        if quat is not self.quat:      # the attitude was set anew (not integrated)
            d, _ = tasks.quaternion_cosines(self.quat)
            self._quat_cosines = (self.quat, d)
        return d

    def _reset_integrators(self):
        for ab in (self.ab_motion, self.ab_euler, self.ab_earth, self.ab_attitude):
            ab.reset()
        st = self.state
        self.quat = tasks.quaternion_of(st["phi"], st["theta"], st["psi"])
