"""コクピット信号処理部 (report §8): COCKPIT, STABIL, SERVO, PULSE, CONNECTOR, SWITCH.

Signal path of a frame: SWITCH flags -> COCKPIT (pilot signals: noise filter, physical units,
dead band, limiter, gear ratios vs V_EAS, flap lever) -> STABIL (trim motor) -> PULSE ->
CONNECTOR (cut-off per Table 8.3, fly-by-wire, SCAS + DCS of Table 8.4 when engaged, input
limits, spoiler mixing, trim-set lamps) -> SERVO (rate then position limits, §8.3).
Angles are SI (rad) inside; levers keep the report's % and cm.
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.aircraft import Constants, load_tables
from fspk_core.contract.model import (CommandError, FrameInfo, SectionModel, ServiceSpec, number,
                                      switch)
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import DEG

from .switch import FlagSet

PULSE_KINDS = {1: "column", 2: "wheel", 3: "pedal", 4: "throttle", 5: "fpc", 6: "speedbrake",
               7: "flap", 8: "stabilizer", 9: "elevator", 10: "aileron", 11: "rudder"}
PULSE_UNITS = {"column": "deg", "wheel": "deg", "pedal": "cm", "throttle": "%", "fpc": "deg",
               "speedbrake": "deg", "flap": "deg", "stabilizer": "deg", "elevator": "deg",
               "aileron": "deg", "rudder": "deg"}
STEP_WIDTH_S = 10.0               # T:PLS above this makes a step (§8.4)
# the largest pulse a command may ask for, by unit (a full control travel and more)
PULSE_LIMITS = {"deg": 90.0, "cm": 20.0, "%": 100.0}
PULSE_MAX_WIDTH_S = 600.0
LAMP_THROTTLE_PCT, LAMP_ELEVATOR, LAMP_STABILIZER = 2.0, 0.5 * DEG, 0.2 * DEG  # (§8.5 (vi))
CHANNELS = ("wheel_deg", "throttle_pct", "flap", "spoiler", "stabilizer", "elevator",
            "aileron", "rudder")
PILOT = ("column", "wheel", "pedal", "throttle", "fpc", "flap_lever", "speedbrake",
         "aileron_trim", "rudder_trim", "steering")


class CockpitModel(SectionModel):
    name = "cockpit"
    inputs = (InputSpec("air", "airframe/air", 0),
              InputSpec("trim", "airframe/trim", 0),
              InputSpec("pilot", "cockpit/pilot", 0, optional=True, untrusted=True),
              InputSpec("scas", "autopilot/scas", 1, optional=True, untrusted=True),
              InputSpec("dcs", "autopilot/dcs", 1, optional=True, untrusted=True))
    outputs = ("cockpit/controls", "cockpit/flags")
    commands = ("flags", "pulse", "engage")
    services = (ServiceSpec("cockpit/set_flags", "fspk_msgs/srv/SetFlags", "flags"),
                ServiceSpec("cockpit/pulse", "fspk_msgs/srv/Pulse", "pulse"),
                ServiceSpec("cockpit/engage", "fspk_msgs/srv/Engage", "engage"))

    def __init__(self, constants: Constants, n: int = 1, tables=None, flags: FlagSet | None = None):
        self.c = constants
        self.n = n
        t = self.t = tables or load_tables(constants.directory, "cockpit.json")
        t.require({"DE_GR": ("eas",), "DA_GR": ("eas",), "DR_GR": ("eas",),
                   "FLAP_LEVER": ("lever",), "SPOILER_MIX": ("wheel",)})
        self.flags = flags or FlagSet.load()
        self.tau = t.scalar("NOISE_TAU")
        self.trim_rate = t.scalar("TRIM_RATE")
        self.brake_max = t.scalar("BRAKE_MAX")
        self.steer_max = t.scalar("STEER_MAX")
        self.fpc_gain = t.scalar("FPC_GAIN")
        z = np.zeros(n)
        self.filtered = {k: z.copy() for k in PILOT}
        self.flap_cmd = None
        self.stab = None
        self.positions = None
        self.pulse = None              # (kind name, amplitude SI, width s, start t)
        self.clamped = 0
        self.warnings = []

    # ---- commands -------------------------------------------------------------------
    def check_command(self, kind, args):
        super().check_command(kind, args)
        if kind == "flags":
            names, values = args.get("names", []), args.get("values", [])
            if not isinstance(names, (list, tuple)) or not isinstance(values, (list, tuple)) \
                    or not all(isinstance(n, str) for n in names):
                raise CommandError(f"flags: names (text) and values: two lists, got {names!r}, "
                                   f"{values!r}")
            self.flags.check(list(names), list(values))
        elif kind == "pulse":
            k = args.get("kind")
            if isinstance(k, bool) or not isinstance(k, int) or k not in PULSE_KINDS:
                raise CommandError(f"pulse: kind (K:PLS) must be 1..11 {PULSE_KINDS}, got {k!r}")
            unit = PULSE_UNITS[PULSE_KINDS[k]]
            limit = PULSE_LIMITS[unit]
            number(f"pulse: amplitude [{unit}] for kind {k} ({PULSE_KINDS[k]})",
                   args.get("amplitude"), -limit, limit)
            w = number("pulse: width_s", args.get("width_s"), 0.0, PULSE_MAX_WIDTH_S)
            if w <= 0:
                raise CommandError(f"pulse: width_s must be > 0, got {w!r}")
        elif kind == "engage":
            for key in ("scas", "dcs"):
                switch(f"engage: {key}", args.get(key, False))

    def apply_command(self, kind, args):
        if kind == "flags":
            self.flags.set(list(args["names"]), list(args["values"]))
        elif kind == "pulse":
            name = PULSE_KINDS[int(args["kind"])]
            unit = PULSE_UNITS[name]
            amp = args["amplitude"] * (DEG if unit == "deg" else 1.0)
            self.pulse = (name, amp, float(args["width_s"]), None)
            self.flags.set(["K:PLS", "KICK"], [int(args["kind"]), 1])
        elif kind == "engage":
            self.flags.set(["SCAS", "DCS"], [int(bool(args["scas"])), int(bool(args["dcs"]))])

    # ---- tasks ----------------------------------------------------------------------
    def cockpit(self, pilot, eas, dt, init):
        """TASK COCKPIT (Table 8.1, Fig. 8.1): the 12 pilot signals to physical units."""
        c = self.c
        raw = {k: np.zeros(self.n) for k in PILOT}
        brakes = (np.zeros(self.n), np.zeros(self.n))
        if pilot is not None:
            for k in PILOT:
                raw[k] = np.clip(pilot[k], -1.0, 1.0)
            brakes = (pilot["brake_left"].astype(float), pilot["brake_right"].astype(float))
        a = 1.0 - np.exp(-dt / self.tau)                  # LAG:1 noise filter
        for k in PILOT:
            self.filtered[k] = raw[k] if init else self.filtered[k] + a * (raw[k] - self.filtered[k])
        f = self.filtered

        def two_sided(x, hi, lo):
            return np.where(x >= 0, x * hi, -x * lo)

        def dband(x, db):                                  # DBND
            return np.sign(x) * np.maximum(np.abs(x) - db, 0.0)
        out = dict(
            column=dband(two_sided(f["column"], c["DC:MAX"], c["DC:MIN"]), c["DC:DB"]),
            wheel=dband(f["wheel"] * c["DW:MAX"], c["DW:DB"]),
            pedal=dband(two_sided(f["pedal"], c["DP:MAX"], c["DP:MIN"]), c["DP:DB"]),
            throttle=dband(c["DT:MIN"] + np.clip(f["throttle"], 0, 1) * (c["DT:MAX"] - c["DT:MIN"])
                           - c["DT:MIN"], c["DT:DB"]) + c["DT:MIN"],
            fpc=dband(two_sided(f["fpc"], c["FP:MAX"], c["FP:MIN"]), c["FP:DB"]),
            speedbrake=dband(np.clip(f["speedbrake"], 0, 1) * c["DS:MAX"], c["DS:DB"]),
            aileron_trim=dband(f["aileron_trim"] * c["AT:MAX"], c["AT:DB"]),
            rudder_trim=dband(f["rudder_trim"] * c["RT:MAX"], c["RT:DB"]),
            steering=f["steering"] * self.steer_max,
            brake_left=brakes[0] * self.brake_max, brake_right=brakes[1] * self.brake_max)
        out["column"] = np.clip(out["column"], c["DC:MIN"], c["DC:MAX"])      # LIMIT
        out["pedal"] = np.clip(out["pedal"], c["DP:MIN"], c["DP:MAX"])
        flap_target = self.t["FLAP_LEVER"](np.clip(f["flap_lever"], 0.0, 1.0))  # F:USBCP
        if init or self.flap_cmd is None:
            self.flap_cmd = flap_target
        else:                                              # R:FLP flap setting rate
            step = c["R:FLP"] * dt
            self.flap_cmd = self.flap_cmd + np.clip(flap_target - self.flap_cmd, -step, step)
        out["flap"] = self.flap_cmd
        # F:DEGR, F:DAGR, F:DRGR: the gear ratios as functions of V_EAS
        out["gears"] = (self.t["DE_GR"](eas), self.t["DA_GR"](eas), self.t["DR_GR"](eas))
        return out

    def stabil(self, trim_value, dt, init):
        """TASK STABIL (Figs. 8.3, 8.4 not in the text): the trim motor moves the stabilizer
        at TRIM_RATE while BEPUP or BEPDN is on, within DH:MIN..DH:MAX."""
        c = self.c
        if init or self.stab is None:
            self.stab = np.array(trim_value, dtype=float)
            return self.stab
        up, dn = self.flags["BEPUP"], self.flags["BEPDN"]
        rate = self.trim_rate * (float(dn) - float(up))   # trailing edge up = leading edge down
        self.stab = np.clip(self.stab + rate * dt, c["DH:MIN"], c["DH:MAX"])
        return self.stab

    def pulse_signals(self, t):
        """TASK PULSE (Table 8.2): amplitude A:PLS for T:PLS seconds from KICK; a step when
        T:PLS > 10 s."""
        sig = {k: 0.0 for k in PULSE_KINDS.values()}
        if self.pulse is None:
            return sig
        name, amp, width, start = self.pulse
        if start is None:
            start = t
            self.pulse = (name, amp, width, start)
            self.flags.set(["KICK"], [0])
        if width > STEP_WIDTH_S or t - start < width - 1e-9:
            sig[name] = amp
        return sig

    def connector(self, pilot, pulse, trim, scas, dcs, stab):
        """TASK CONNECTOR (§8.5): levers from the pilot (connected) or from trim, pulse and
        zero signals (cut off, Table 8.3); surfaces from the levers through the gear
        ratios, plus SCAS and DCS (Table 8.4) when engaged."""
        c, fl = self.c, self.flags
        z = np.zeros(self.n)
        connected = fl["MASTER"] == 1
        fbw = connected and fl["FBWSW"] == 1
        if connected:
            hp = {k: pilot[k] for k in ("column", "wheel", "pedal", "throttle", "fpc",
                                        "speedbrake", "flap", "aileron_trim", "rudder_trim",
                                        "steering", "brake_left", "brake_right")}
            if fbw:                        # (ii) the pilot's elevator, aileron, rudder zeroed
                hp.update(column=z, wheel=z, pedal=z, aileron_trim=z, rudder_trim=z)
        else:                              # (i) cut off (Table 8.3)
            hp = dict(column=z, wheel=z, pedal=z, throttle=trim["throttle_pct"] + z, fpc=z,
                      speedbrake=trim["spoiler"] + z, flap=trim["flap"] + z, aileron_trim=z,
                      rudder_trim=z, steering=z, brake_left=z, brake_right=z)
        ap = {ch: z.copy() for ch in CHANNELS}
        for engaged, cmd, source in ((fl["SCAS"] == 1, scas, "autopilot/scas"),   # (iii)
                                     (fl["DCS"] == 1, dcs, "autopilot/dcs")):
            if engaged and cmd is not None:
                for ch in CHANNELS:
                    ap[ch] = ap[ch] + self._checked(cmd, ch, source)
        # (iv) input limits on the six levers
        column = np.clip(hp["column"] + pulse["column"], c["DC:MIN"], c["DC:MAX"])
        wheel = np.clip(hp["wheel"] + pulse["wheel"] + ap["wheel_deg"] * DEG,
                        -c["DW:MAX"], c["DW:MAX"])
        pedal = np.clip(hp["pedal"] + pulse["pedal"], c["DP:MIN"], c["DP:MAX"])
        throttle = np.clip(hp["throttle"] + pulse["throttle"] + ap["throttle_pct"],
                           c["DT:MIN"], c["DT:MAX"])
        fpc = np.clip(hp["fpc"] + pulse["fpc"], c["FP:MIN"], c["FP:MAX"])
        speedbrake = np.clip(hp["speedbrake"] + pulse["speedbrake"] + ap["spoiler"],
                             c["DS:MIN"], c["DS:MAX"])
        gr_e, gr_a, gr_r = self._gears
        mix = self.t["SPOILER_MIX"]                                      # (v) F:SPMITX
        cmd = dict(
            flap=hp["flap"] + pulse["flap"] + ap["flap"],
            stabilizer=np.clip(stab + pulse["stabilizer"] + ap["stabilizer"],
                               c["DH:MIN"], c["DH:MAX"]),
            # column aft (+) pitches up: elevator trailing edge up, delta_e negative
            elevator=trim["elevator"] - gr_e * column + pulse["elevator"] + ap["elevator"],
            aileron=gr_a * wheel + hp["aileron_trim"] + pulse["aileron"] + ap["aileron"],
            # right pedal (+) yaws right: rudder trailing edge right, delta_r negative
            rudder=-(gr_r * pedal + hp["rudder_trim"]) + pulse["rudder"] + ap["rudder"],
            spoiler_left=speedbrake + mix(np.maximum(-wheel, 0.0)),
            spoiler_right=speedbrake + mix(np.maximum(wheel, 0.0)))
        levers = dict(column=column, wheel=wheel, pedal=pedal, throttle=throttle, fpc=fpc,
                      speedbrake=speedbrake, steering=hp["steering"],
                      brake_left=hp["brake_left"], brake_right=hp["brake_right"])
        lamps = (np.abs(throttle - trim["throttle_pct"]) > LAMP_THROTTLE_PCT,   # (vi)
                 np.abs(cmd["elevator"] - trim["elevator"]) > LAMP_ELEVATOR,
                 np.abs(cmd["stabilizer"] - trim["stabilizer"]) > LAMP_STABILIZER)
        return cmd, levers, lamps

    def _checked(self, cmd, ch, source):
        """An autopilot channel, clamped to what the surface or lever can do (counted)."""
        c = self.c
        limit = {"wheel_deg": c["DW:MAX"] / DEG, "throttle_pct": c["DT:MAX"],
                 "flap": c["DF:MAX"], "spoiler": c["DS:MAX"],
                 "stabilizer": max(abs(c["DH:MAX"]), abs(c["DH:MIN"])),
                 "elevator": max(abs(c["DE:MAX"]), abs(c["DE:MIN"])), "aileron": c["DA:MAX"],
                 "rudder": c["DR:MAX"]}[ch]
        v = np.asarray(cmd[ch], dtype=float)
        out = np.clip(v, -limit, limit)
        if np.any(out != v):
            self.clamped += 1
            self.warnings.append((source, ch, float(np.ravel(v)[0]),
                                  f"out of range +-{limit:g}, clamped"))
        return out

    def servo(self, cmd, dt, init):
        """TASK SERVO (§8.3, Fig. 8.5): delta_1 = delta - rate dt, delta_2 = delta + rate dt,
        then the position limits."""
        c = self.c
        spec = {"flap": (c["R:USB"], c["DF:MIN"], c["DF:MAX"]),
                "spoiler_left": (c["R:SPL"], c["DS:MIN"], c["DS:MAX"]),
                "spoiler_right": (c["R:SPL"], c["DS:MIN"], c["DS:MAX"]),
                "elevator": (c["R:ELV"], c["DE:MIN"], c["DE:MAX"]),
                "aileron": (c["R:AIL"], -c["DA:MAX"], c["DA:MAX"]),
                "rudder": (c["R:RUD"], -c["DR:MAX"], c["DR:MAX"])}
        if init or self.positions is None:
            self.positions = {k: np.clip(cmd[k], lo, hi) for k, (_, lo, hi) in spec.items()}
            return self.positions
        for k, (rate, lo, hi) in spec.items():
            prev = self.positions[k]
            d1, d2 = prev - rate * dt, prev + rate * dt
            self.positions[k] = np.clip(np.clip(cmd[k], d1, d2), lo, hi)
        return self.positions

    # ---- the frame ------------------------------------------------------------------
    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        init = frame.init
        self.flags.values["DRIVE"] = frame.drive
        trim = inputs["trim"]
        pilot = self.cockpit(inputs["pilot"], inputs["air"]["eas"], frame.dt, init)
        self._gears = pilot["gears"]
        trim_stab = trim["stabilizer"]
        stab = self.stabil(trim_stab, frame.dt, init)
        pulse = {k: 0.0 for k in PULSE_KINDS.values()} if init else self.pulse_signals(frame.t)
        cmd, levers, lamps = self.connector(pilot, pulse, trim, inputs["scas"], inputs["dcs"],
                                            stab)
        surf = self.servo(cmd, frame.dt, init)
        thr = levers["throttle"] + self.fpc_gain * levers["fpc"] / DEG
        thr = np.clip(thr, self.c["DT:MIN"], self.c["DT:MAX"])
        gr_e, gr_a, gr_r = self._gears
        controls = dict(
            flap=surf["flap"], elevator=surf["elevator"], aileron=surf["aileron"],
            rudder=surf["rudder"], spoiler_left=surf["spoiler_left"],
            spoiler_right=surf["spoiler_right"], stabilizer=cmd["stabilizer"],
            throttle_pct=levers["throttle"], throttle_engine_pct=np.repeat(thr[:, None], 4, 1),
            fpc_deg=levers["fpc"] / DEG, speedbrake_deg=levers["speedbrake"] / DEG,
            steering=levers["steering"], brake_left=levers["brake_left"],
            brake_right=levers["brake_right"], column_deg=levers["column"] / DEG,
            wheel_deg=levers["wheel"] / DEG, pedal_cm=levers["pedal"],
            elevator_gear=gr_e, aileron_gear=gr_a, rudder_gear=gr_r,
            column_cp_deg=pilot["column"] / DEG, wheel_cp_deg=pilot["wheel"] / DEG,
            pedal_cp_cm=pilot["pedal"], throttle_cp_pct=pilot["throttle"],
            flap_cp_deg=pilot["flap"] / DEG, speedbrake_cp_deg=pilot["speedbrake"] / DEG,
            stabilizer_cp_deg=stab / DEG, lamp_throttle=lamps[0], lamp_elevator=lamps[1],
            lamp_stabilizer=lamps[2], scas_engaged=self.flags["SCAS"] == 1,
            dcs_engaged=self.flags["DCS"] == 1, rejected_inputs=self.clamped)
        names, values = self.flags.as_lists()
        return {"cockpit/controls": controls,
                "cockpit/flags": dict(names=names, values=values, bits=self.flags.bits())}
