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
from fspk_core.numerics.limits import clamp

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
PULSE_DEFAULT = (1.0, 1.0)       # A:PLS, T:PLS before any pulse command (1 unit for 1 s)
LAMP_THROTTLE_PCT, LAMP_ELEVATOR, LAMP_STABILIZER = 2.0, 0.5 * DEG, 0.2 * DEG  # (§8.5 (vi))
CHANNELS = ("wheel_deg", "throttle_pct", "flap", "spoiler", "stabilizer", "elevator",
            "aileron", "rudder")
PILOT = ("column", "wheel", "pedal", "throttle", "fpc", "flap_lever", "speedbrake",
         "aileron_trim", "rudder_trim", "steering")


def lamp_word(lamps, scas_engaged: bool) -> int:
    """LAMP:A: the trim-set lamps LAMP:T, LAMP:H, LAMP:E (bits 0-2, §8.5 (vi)) and SCASOFF
    (bit 3), SWITCH's lamp inputs of Table 3.1 (the bit map of Fig. 8.7 is not in the text)."""
    t, e, h = (bool(np.ravel(x)[0]) for x in lamps)
    return int(t) | int(h) << 1 | int(e) << 2 | int(not scas_engaged) << 3


class CockpitModel(SectionModel):
    name = "cockpit"
    inputs = (InputSpec("air", "airframe/air", 0),
              InputSpec("trim", "airframe/trim", 0),
              InputSpec("pilot", "cockpit/pilot", 0, optional=True, untrusted=True),
              InputSpec("scas", "autopilot/scas", 1, optional=True, untrusted=True),
              InputSpec("dcs", "autopilot/dcs", 1, optional=True, untrusted=True),
              InputSpec("engine", "engine/outputs", 1, optional=True))
    outputs = ("cockpit/controls", "cockpit/flags")
    commands = ("flags", "pulse", "engage")
    services = (ServiceSpec("cockpit/set_flags", "fspk_msgs/srv/SetFlags", "flags"),
                ServiceSpec("cockpit/pulse", "fspk_msgs/srv/Pulse", "pulse"),
                ServiceSpec("cockpit/engage", "fspk_msgs/srv/Engage", "engage"))
    state_attrs = ("flags", "filtered", "flap_cmd", "stab", "feel", "positions", "pulse",
                   "pulse_amplitude", "pulse_width", "clamped")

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
        self.feel_rate = t.scalar("FEEL_TRIM_RATE")          # [rad of column / s]
        z = np.zeros(n)
        self.filtered = {k: z.copy() for k in PILOT}
        self.flap_cmd = None
        self.stab = None
        self.feel = None               # the feel-trim motor's column neutral [rad of column]
        self.positions = None
        self.pulse = None              # (kind name, amplitude SI, width s, start t)
        # A:PLS (in its kind's unit) and T:PLS [s] of the last pulse command: what KICK fires
        self.pulse_amplitude, self.pulse_width = PULSE_DEFAULT
        c = constants
        # what each autopilot channel may command: the surface's or the lever's limit
        self.channel_limit = {
            "wheel_deg": c["DW:MAX"] / DEG, "throttle_pct": c["DT:MAX"], "flap": c["DF:MAX"],
            "spoiler": c["DS:MAX"], "stabilizer": max(abs(c["DH:MAX"]), abs(c["DH:MIN"])),
            "elevator": max(abs(c["DE:MAX"]), abs(c["DE:MIN"])), "aileron": c["DA:MAX"],
            "rudder": c["DR:MAX"]}
        self.clamped = 0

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
            asked = dict(zip(names, values))
            if asked.get("KICK") == 1:
                k = asked.get("K:PLS", self.flags["K:PLS"])
                if k not in PULSE_KINDS:
                    raise CommandError(f"flags: KICK fires the pulse K:PLS, which must be "
                                       f"1..11 {PULSE_KINDS}, got {k}")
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
            if dict(zip(args["names"], args["values"])).get("KICK") == 1:
                self._kick()
        elif kind == "pulse":
            self.pulse_amplitude = float(args["amplitude"])
            self.pulse_width = float(args["width_s"])
            self.flags.set(["K:PLS", "KICK"], [int(args["kind"]), 1])
            self._kick()
        elif kind == "engage":
            self.flags.set(["SCAS", "DCS"], [int(bool(args["scas"])), int(bool(args["dcs"]))])

    def _kick(self):
        """KICK = 1: TASK PULSE fires kind K:PLS with A:PLS for T:PLS (Table 8.2)."""
        name = PULSE_KINDS[int(self.flags["K:PLS"])]
        amp = self.pulse_amplitude * (DEG if PULSE_UNITS[name] == "deg" else 1.0)
        self.pulse = (name, amp, self.pulse_width, None)

    # ---- tasks ----------------------------------------------------------------------
    def cockpit(self, pilot, eas, dt, init):
        """TASK COCKPIT (Table 8.1, Fig. 8.1): the 12 pilot signals to physical units."""
        c = self.c
        raw = {k: np.zeros(self.n) for k in PILOT}
        brakes = (np.zeros(self.n), np.zeros(self.n))
        if pilot is not None:
            for k in PILOT:
                raw[k] = clamp(pilot[k], -1.0, 1.0)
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
            throttle=dband(c["DT:MIN"] + clamp(f["throttle"], 0, 1) * (c["DT:MAX"] - c["DT:MIN"])
                           - c["DT:MIN"], c["DT:DB"]) + c["DT:MIN"],
            fpc=dband(two_sided(f["fpc"], c["FP:MAX"], c["FP:MIN"]), c["FP:DB"]),
            speedbrake=dband(clamp(f["speedbrake"], 0, 1) * c["DS:MAX"], c["DS:DB"]),
            aileron_trim=dband(f["aileron_trim"] * c["AT:MAX"], c["AT:DB"]),
            rudder_trim=dband(f["rudder_trim"] * c["RT:MAX"], c["RT:DB"]),
            steering=f["steering"] * self.steer_max,
            brake_left=brakes[0] * self.brake_max, brake_right=brakes[1] * self.brake_max)
        out["column"] = clamp(out["column"], c["DC:MIN"], c["DC:MAX"])      # LIMIT
        out["pedal"] = clamp(out["pedal"], c["DP:MIN"], c["DP:MAX"])
        flap_target = self.t["FLAP_LEVER"](clamp(f["flap_lever"], 0.0, 1.0))  # F:USBCP
        if init or self.flap_cmd is None:
            self.flap_cmd = flap_target
        else:                                              # R:FLP flap setting rate
            step = c["R:FLP"] * dt
            self.flap_cmd = self.flap_cmd + clamp(flap_target - self.flap_cmd, -step, step)
        out["flap"] = self.flap_cmd
        # F:DEGR, F:DAGR, F:DRGR: the gear ratios as functions of V_EAS
        out["gears"] = (self.t["DE_GR"](eas), self.t["DA_GR"](eas), self.t["DR_GR"](eas))
        return out

    def stabil(self, trim_value, dt, init):
        """TASK STABIL, the stabilizer drive (Fig. 8.4, not in the text): from the trim,
        the trim motor moves it at TRIM_RATE while BEPUP or BEPDN is on and the cockpit is
        connected (MASTER = 1; cut off, Table 8.3 gives it the trim and the pulse only),
        within DH:MIN..DH:MAX."""
        c = self.c
        if init or self.stab is None:
            self.stab = np.array(trim_value, dtype=float)
            return self.stab
        if self.flags["MASTER"] != 1:
            self.stab = np.broadcast_to(np.asarray(trim_value, dtype=float), (self.n,)).copy()
            return self.stab
        up, dn = self.flags["BEPUP"], self.flags["BEPDN"]
        rate = self.trim_rate * (float(dn) - float(up))   # trailing edge up = leading edge down
        self.stab = clamp(self.stab + rate * dt, c["DH:MIN"], c["DH:MAX"])
        return self.stab

    def feel_trim(self, trim_elevator, gear_e, dt, init):
        """TASK STABIL, the feel-trim motor (Fig. 8.3, not in the text; docs/report-gaps.md):
        it sets the column's neutral, the column position the elevator follows with no
        force. In INIT it is set where the column gives the trim elevator through the gear
        ratio (-DE:TRM / DE:GR). In RUN, FELUP / FELDN drive it at FEEL_TRIM_RATE within
        DC:MIN..DC:MAX: the motor asks for its lock to be released (TMULK), runs (TMON, TMFWD
        forward = nose down) once the cockpit answers TMRET, and locks again."""
        c, fl = self.c, self.flags
        target = -np.asarray(trim_elevator, dtype=float) / np.maximum(gear_e, 1e-6)
        if init or self.feel is None:
            self.feel = clamp(target, c["DC:MIN"], c["DC:MAX"])
            fl.set(["TMULK", "TMON", "TMFWD"], [0, 0, 0])
            return self.feel
        asked = (fl["FELUP"] - fl["FELDN"]) if fl["MASTER"] == 1 else 0
        runs = asked != 0 and fl["TMRET"] == 1
        if runs:                           # FELUP: neutral aft (column +) = nose up
            self.feel = clamp(self.feel + asked * self.feel_rate * dt, c["DC:MIN"], c["DC:MAX"])
        fl.set(["TMULK", "TMON", "TMFWD"], [int(asked != 0), int(runs), int(runs and asked < 0)])
        return self.feel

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

    # (over 60 lines: one task of the report, Tables 8.3 and 8.4 in their order)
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
        column = clamp(hp["column"] + pulse["column"], c["DC:MIN"], c["DC:MAX"])
        wheel = clamp(hp["wheel"] + pulse["wheel"] + ap["wheel_deg"] * DEG,
                      -c["DW:MAX"], c["DW:MAX"])
        pedal = clamp(hp["pedal"] + pulse["pedal"], c["DP:MIN"], c["DP:MAX"])
        throttle = clamp(hp["throttle"] + pulse["throttle"] + ap["throttle_pct"],
                         c["DT:MIN"], c["DT:MAX"])
        fpc = clamp(hp["fpc"] + pulse["fpc"], c["FP:MIN"], c["FP:MAX"])
        speedbrake = clamp(hp["speedbrake"] + pulse["speedbrake"] + ap["spoiler"],
                           c["DS:MIN"], c["DS:MAX"])
        gr_e, gr_a, gr_r = self._gears
        mix = self.t["SPOILER_MIX"]                                      # (v) F:SPMITX
        # column aft (+) pitches up: elevator trailing edge up, delta_e negative. Connected,
        # the elevator follows the column about the feel-trim neutral; cut off, the trim
        # (Table 8.3). (ii) fly-by-wire zeroes the deflections the pilot's column, wheel and
        # pedal (and trim wheels) give; the levers themselves, and the wheel's roll-spoiler
        # mixing, stay
        pilot_e = -gr_e * hp["column"]
        pilot_a = gr_a * hp["wheel"] + hp["aileron_trim"]
        pilot_r = -(gr_r * hp["pedal"] + hp["rudder_trim"])
        if fbw:
            pilot_e, pilot_a, pilot_r = z, z, z
        neutral = -gr_e * self.feel if connected else trim["elevator"] + z
        cmd = dict(
            flap=hp["flap"] + pulse["flap"] + ap["flap"],
            stabilizer=clamp(stab + pulse["stabilizer"] + ap["stabilizer"],
                             c["DH:MIN"], c["DH:MAX"]),
            elevator=neutral + pilot_e - gr_e * (column - hp["column"]) + pulse["elevator"]
            + ap["elevator"],
            aileron=pilot_a + gr_a * (wheel - hp["wheel"]) + pulse["aileron"] + ap["aileron"],
            rudder=pilot_r - gr_r * (pedal - hp["pedal"]) + pulse["rudder"] + ap["rudder"],
            spoiler_left=speedbrake + mix(np.maximum(-wheel, 0.0)),
            spoiler_right=speedbrake + mix(np.maximum(wheel, 0.0)))
        levers = dict(column=column, wheel=wheel, pedal=pedal, throttle=throttle, fpc=fpc,
                      speedbrake=speedbrake, steering=hp["steering"],
                      brake_left=hp["brake_left"], brake_right=hp["brake_right"])
        lamps = (np.abs(throttle - trim["throttle_pct"]) > LAMP_THROTTLE_PCT,   # (vi)
                 np.abs(cmd["elevator"] - trim["elevator"]) > LAMP_ELEVATOR,
                 np.abs(cmd["stabilizer"] - trim["stabilizer"]) > LAMP_STABILIZER)
        return cmd, levers, lamps, ap

    def _checked(self, cmd, ch, source):
        """An autopilot channel, clamped to what the surface or lever can do (counted)."""
        limit = self.channel_limit[ch]
        v = np.asarray(cmd[ch], dtype=float)
        out = clamp(v, -limit, limit)
        if (out != v).any():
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
            self.positions = {k: clamp(cmd[k], lo, hi) for k, (_, lo, hi) in spec.items()}
            return self.positions
        for k, (rate, lo, hi) in spec.items():
            prev = self.positions[k]
            d1, d2 = prev - rate * dt, prev + rate * dt
            self.positions[k] = clamp(clamp(cmd[k], d1, d2), lo, hi)
        return self.positions

    # ---- the frame ------------------------------------------------------------------
    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        init = frame.init
        self.flags.values["DRIVE"] = frame.drive
        trim = inputs["trim"]
        pilot = self.cockpit(inputs["pilot"], inputs["air"]["eas"], frame.dt, init)
        self._gears = pilot["gears"]
        self._switch(inputs["pilot"], inputs.get("engine"))
        trim_stab = trim["stabilizer"]
        stab = self.stabil(trim_stab, frame.dt, init)
        self.feel_trim(trim["elevator"], self._gears[0], frame.dt, init)
        pulse = {k: 0.0 for k in PULSE_KINDS.values()} if init else self.pulse_signals(frame.t)
        cmd, levers, lamps, ap = self.connector(pilot, pulse, trim, inputs["scas"],
                                                inputs["dcs"], stab)
        surf = self.servo(cmd, frame.dt, init)
        # ENGINE reads THRLV alone: the FPC lever (FPCLV) is an output for a control law
        thr = levers["throttle"]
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
            elevator_cp_deg=-gr_e * pilot["column"] / DEG,
            autopilot_flap=ap["flap"], autopilot_spoiler=ap["spoiler"],
            feel_trim_deg=self.feel / DEG,
            flap_cp_deg=pilot["flap"] / DEG, speedbrake_cp_deg=pilot["speedbrake"] / DEG,
            stabilizer_cp_deg=stab / DEG, lamp_throttle=lamps[0], lamp_elevator=lamps[1],
            lamp_stabilizer=lamps[2], scas_engaged=self.flags["SCAS"] == 1,
            dcs_engaged=self.flags["DCS"] == 1, rejected_inputs=self.clamped)
        names, values = self.flags.as_lists()
        return {"cockpit/controls": controls,
                "cockpit/flags": dict(names=names, values=values, bits=self.flags.bits(),
                                      lamp_a=lamp_word(lamps, self.flags["SCAS"] == 1),
                                      lamp_b=0)}

    def _switch(self, pilot, engine):
        """TASK SWITCH's inputs: a panel's bit words (SWITCH:0..2, when the pilot's message
        says it has a panel) set the writable flags; EGSG reports the engine section's state
        of the frame before (every engine running: 1)."""
        if pilot is not None and bool(np.ravel(pilot.get("panel", False))[0]):
            words = [int(w) for w in np.ravel(pilot["switch_words"])]
            got = self.flags.unpack(words)
            self.flags.set(list(got), list(got.values()))
        if engine is not None:
            running = np.asarray(engine["running"]).reshape(self.n, -1)[:, :int(np.ravel(
                engine["n_engines"])[0])]
            self.flags.values["EGSG"] = int(running.all())
