"""機体運動計算部 as a SectionModel: the tasks of tasks.py and wind.py in the frame schedule,
one compiled call a frame (fspk_airframe.kernel).

Frame k (DESIGN §2): the aero coefficients, gear loads and engine X_T, Z_T of frame k-1 give
the forces at state k-1 (AIRFORCE, FORCE) and its derivatives (MOTION, EULER, EARTH);
Adams-Bashforth 2 advances to state k; DCOSINE, WIND, AIRFLOW and FLOWANGL then describe
frame k. The forces of k-1 are published stamped k-1. INIT frames (DRIVE = 0) hold the
aircraft at its trim point while TRIM:SET adjusts it (trim.py); HOLD is handled by the node.
The turbulence's noise is drawn here, the trim's statuses and an altitude outside the
atmosphere named here; the arithmetic is the kernel's.
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.aircraft import Constants
from fspk_core.contract.model import (FrameInfo, SectionModel, ServiceSpec, flag_values, number,
                                      switch)
from fspk_core.contract.protocol import InputSpec

from . import kernel, trim
from .atmosphere import AtmosphereError, out_of_range
from .tasks import STATE_KEYS
from .trim import InitialValues, TrimSet, load_trim_gains
from .wind import SEEDS, Wind, WindSettings, wind_settings

# an input a frame does not read (no frame before, not an INIT frame): never indexed
_UNREAD = np.zeros(1)
_UNREAD_ROWS = np.zeros((1, 1))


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
    state_attrs = ("trim", "wind", "ab", "primed", "state", "quat", "principal", "prev_air",
                   "view", "prev_alpha", "prev_beta", "was_run")

    def __init__(self, constants: Constants, initial: InitialValues, n: int = 1,
                 seeds=SEEDS, wind: WindSettings | None = None, gains: dict | None = None,
                 strict: bool = True):
        self.c = constants
        self.n = n
        self.trim = TrimSet(constants, initial, n, gains or load_trim_gains())
        self.wind = Wind(n, seeds)
        if wind is not None:
            self.wind.settings = wind
        # the integrators' f_{k-2} (kernel.AB_*) and whether each has one (AB2's history)
        self.ab = np.zeros((kernel.AB_ROWS, n))
        self.primed = np.zeros(4, dtype=bool)
        self.state = self.trim.state()
        self.quat = np.zeros((4, n))
        self._reset_integrators()
        self.principal = False     # DCOSINE's principal values: the fixed-point frame only
        self.prev_air = None
        self.view = True
        self.prev_alpha = self.prev_beta = None
        self.was_run = False
        self.strict = strict   # False in a batch: a member's bad value is its own (describe)
        self._constants = np.array([constants[k] for k in kernel.CONSTANTS], dtype=float)
        self._trim_constants = trim.constants(constants, self.trim.g)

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
    # (over 60 lines: the kernel's arguments gathered from the inputs, one group a line)
    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        aero = inputs["aero"]
        self.principal = frame.fixed_point
        flags = {}
        if inputs["flags"] is not None:      # TASK WIND's switches (Table 3.4)
            flags = flag_values(inputs["flags"])
            ws = self.wind.settings
            ws.gust_x, ws.gust_y, ws.gust_z = (flags.get(k, 0) == 1
                                               for k in ("GUST:X", "GUST:Y", "GUST:Z"))
            self.view = flags.get("VIEW", 1) == 1       # EARTH's forward-motion start
        have_prev = aero is not None and self.prev_air is not None
        n, tr, before = self.n, self.trim, self.prev_air
        if frame.init:
            if self.was_run:
                tr.restart(tr.initials)
            tr.steady_wind = self.wind.steady()
            lacking = [] if tr.kind == trim.GIVEN else trim.missing(
                self.c, tr.g, tr.kind, frame.fixed_point)
            if lacking:
                raise ValueError(f"TRIM:SET (§4.9) reads {', '.join(lacking)}: not given")
        forces = (_UNREAD,) * len(kernel.FORCE_INPUTS)
        air_before = (_UNREAD,) * len(kernel.AIR_BEFORE)
        if have_prev:
            forces = tuple([inputs[topic][k] for topic, k in kernel.FORCE_INPUTS])
            air_before = tuple([before[k] for k in kernel.AIR_BEFORE])
        alpha_max, how, cockpit = self._trim_inputs(frame, inputs, flags, have_prev)
        turb, sigma, noise, count = self.wind.inputs(frame.drive == 1)
        (wind_x, wind_y, wind_z), (udg, wdg) = self.wind.steady(), self.wind.gusts()
        xw, yw, zw = tr.steady_wind
        first = frame.init or self.prev_alpha is None
        if self.prev_alpha is None:
            self.prev_alpha, self.prev_beta = np.zeros(n), np.zeros(n)
        st = self.state
        out = np.empty((kernel.ROWS, n))
        out_flags = np.empty((2, n), dtype=bool)
        codes = np.empty(n)
        bad = kernel.step(
            self._constants, self._trim_constants, frame.dt, frame.init, frame.drive == 1,
            frame.fixed_point, have_prev, self.was_run, self.view, self.strict, first, tr.kind,
            how, xw, yw, zw, (st["u"], st["v"], st["w"], st["p"], st["q"], st["r"], st["phi"],
                              st["theta"], st["psi"], st["x_e"], st["y_e"], st["z_e"]),
            self.quat, self.ab, self.primed,
            tr.rows, _UNREAD_ROWS if tr.given is None else tr.given, codes, self.wind.filters,
            noise, sigma, turb, wind_x, wind_y, wind_z, udg, wdg, count,
            tr.v if before is None else before["tas"],
            air_before, self.prev_alpha, self.prev_beta, forces, alpha_max, cockpit, out,
            out_flags)
        if bad >= 0:
            raise AtmosphereError(out_of_range(out[kernel.H_ROW, bad]))
        if frame.init:
            if have_prev and tr.kind != trim.GIVEN:
                tr.name(codes, alpha_max)
            self.was_run = False
        elif have_prev:
            self.was_run = True
        air = dict(zip(kernel.AIR_OUT, out[kernel.AIR_ROW:kernel.TRIM_ROW]))
        self.prev_air = air
        trim_values = dict(zip(kernel.TRIM_OUT, out[kernel.TRIM_ROW:kernel.FORCES_ROW]))
        trim_values.update(converged=out_flags[kernel.CONVERGED],
                           on_ground=out_flags[kernel.ON_GROUND], status=tr.status[0])
        result = {"airframe/state": dict(zip(kernel.STATE_OUT, out[:kernel.AIR_ROW])),
                  "airframe/air": air, "airframe/trim": trim_values}
        if have_prev:
            result["airframe/forces"] = dict(zip(kernel.FORCES_OUT, out[kernel.FORCES_ROW:]))
        return result

    def _trim_inputs(self, frame, inputs, flags, have_prev):
        """TRIM:SET's inputs of an INIT frame: the aero section's alpha_max (for the
        feedback's status), how it takes the flap and spoiler (trim.KEEP, LEVERS, REQUEST),
        and the cockpit's fields it reads (kernel.COCKPIT): DF:CP and DS:CP when the initial
        values come from the cockpit (`from_cockpit`, MASTER = 1), else what the cockpit
        summed in from the engaged autopilots (none without a cockpit)."""
        tr = self.trim
        if not frame.init or tr.kind == trim.GIVEN:
            return _UNREAD, trim.KEEP, (_UNREAD,) * 4
        alpha_max = (inputs["aero"]["alpha_max_deg"] if have_prev and tr.kind == trim.AIR
                     else _UNREAD)
        ck = inputs.get("cockpit")
        if tr.initial.from_cockpit and flags.get("MASTER", 1) == 1 and ck is not None:
            return alpha_max, trim.LEVERS, (_UNREAD, _UNREAD, *(
                np.broadcast_to(np.asarray(ck[k], dtype=float), (self.n,)).copy()
                for k in ("flap_cp_deg", "speedbrake_cp_deg")))
        z = np.zeros(self.n)
        if ck is None:
            return alpha_max, trim.REQUEST, (z, z, _UNREAD, _UNREAD)
        return alpha_max, trim.REQUEST, (ck["autopilot_flap"], ck["autopilot_spoiler"],
                                         _UNREAD, _UNREAD)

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

    def _reset_integrators(self):
        self.primed[:] = False
        kernel.attitude(tuple(self.state[k] for k in STATE_KEYS), self.quat)
