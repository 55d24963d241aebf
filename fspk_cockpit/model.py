"""コクピット信号処理部 (report §8): COCKPIT, STABIL, SERVO, PULSE, CONNECTOR, SWITCH.

Signal path of a frame: SWITCH flags -> COCKPIT (pilot signals: noise filter, physical units,
dead band, limiter, gear ratios vs V_EAS, flap lever) -> STABIL (trim motor) -> PULSE ->
CONNECTOR (cut-off per Table 8.3, fly-by-wire, SCAS + DCS of Table 8.4 when engaged, input
limits, spoiler mixing, trim-set lamps) -> SERVO (rate then position limits, §8.3).
Angles are SI (rad) inside; levers keep the report's % and cm.
"""
from __future__ import annotations

import operator

import numpy as np

from fspk_core.data.aircraft import Constants, load_tables
from fspk_core.contract.model import (CommandError, FrameInfo, SectionModel, ServiceSpec, number,
                                      switch)
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.packed_tables import pack
from fspk_core.numerics.units import DEG
from fspk_core.numerics.lags import LagGains

from . import kernel
from .kernel import CHANNELS, PILOT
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
PULSE_INDEX = {name: kernel.PULSES.index(name) for name in PULSE_KINDS.values()}  # its rows
# the fields of the inputs the kernel takes, as they come
PILOT_FIELDS = operator.itemgetter(*PILOT)
TRIM_FIELDS = operator.itemgetter(*kernel.TRIM_FIELDS)
CHANNEL_FIELDS = operator.itemgetter(*CHANNELS)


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
        self.filtered = np.zeros((len(PILOT), n))            # LAG:1's outputs, PILOT's order
        # set by the first frame (_start): the flap command, the stabilizer, the feel-trim
        # motor's column neutral [rad of column], the servos' positions (kernel.SURFACES)
        self.flap_cmd = None
        self.stab = None
        self.feel = None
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
        self._gains = LagGains()
        self._pack()

    def _pack(self):
        """The data as the kernel takes it (fspk_cockpit.kernel: its rows and tables by
        name), and the arguments it takes where an input or a pulse is absent."""
        c, t, n = self.c, self.t, self.n
        self._k = np.zeros(kernel.K_ROWS)
        self._k[:len(kernel.CONSTANTS)] = [c[name] for name in kernel.CONSTANTS]
        for row, value in ((kernel.STEER_MAX, self.steer_max), (kernel.BRAKE_MAX, self.brake_max),
                           (kernel.TRIM_RATE, self.trim_rate), (kernel.FEEL_RATE, self.feel_rate)):
            self._k[row] = value
        self._k[kernel.CHANNEL_LIMIT:] = [self.channel_limit[ch] for ch in CHANNELS]
        # TASK SERVO (§8.3): each surface's rate, lowest and highest position (kernel.SURFACES)
        self._servo = np.array([(c["R:USB"], c["DF:MIN"], c["DF:MAX"]),
                                (c["R:SPL"], c["DS:MIN"], c["DS:MAX"]),
                                (c["R:SPL"], c["DS:MIN"], c["DS:MAX"]),
                                (c["R:ELV"], c["DE:MIN"], c["DE:MAX"]),
                                (c["R:AIL"], -c["DA:MAX"], c["DA:MAX"]),
                                (c["R:RUD"], -c["DR:MAX"], c["DR:MAX"])], dtype=float)
        self._tables = pack([t["DE_GR"], t["DA_GR"], t["DR_GR"], t["FLAP_LEVER"],
                             t["SPOILER_MIX"]])
        self._no_pilot = (tuple(np.zeros(n) for _ in PILOT), np.zeros(n, dtype=bool),
                          np.zeros(n, dtype=bool))
        self._no_command = tuple(np.zeros(n) for _ in CHANNELS)
        self._no_pulse = np.zeros(len(kernel.PULSES))
        # the kernel's: by source (SCAS, DCS) the channels it clamped this frame
        self._clamped_now = np.zeros((2, len(CHANNELS)), dtype=bool)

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

    # ---- the frame ------------------------------------------------------------------
    def pulse_signals(self, t):
        """TASK PULSE (Table 8.2): amplitude A:PLS for T:PLS seconds from KICK; a step when
        T:PLS > 10 s. The signals by kind (K:PLS - 1), zero but the pulse's."""
        if self.pulse is None:
            return self._no_pulse
        name, amp, width, start = self.pulse
        if start is None:
            start = t
            self.pulse = (name, amp, width, start)
            self.flags.set(["KICK"], [0])
        sig = np.zeros(len(kernel.PULSES))
        if width > STEP_WIDTH_S or t - start < width - 1e-9:
            sig[PULSE_INDEX[name]] = amp
        return sig

    def _feel_motor(self, start: bool) -> float:
        """TASK STABIL's feel-trim motor's flags (Fig. 8.3, not in the text;
        docs/report-gaps.md): in RUN, FELUP / FELDN ask for its lock to be released (TMULK)
        while the cockpit is connected, it runs (TMON, TMFWD forward = nose down) once the
        cockpit answers TMRET, and locks again; at the start all off. Returns the way it
        drives the column neutral: +1 FELUP (aft: nose up), -1 FELDN, 0 still."""
        fl = self.flags.values
        if start:
            fl["TMULK"] = fl["TMON"] = fl["TMFWD"] = 0
            return 0.0
        asked = (fl["FELUP"] - fl["FELDN"]) if fl["MASTER"] == 1 else 0
        runs = asked != 0 and fl["TMRET"] == 1
        fl["TMULK"], fl["TMON"], fl["TMFWD"] = int(asked != 0), int(runs), int(runs and asked < 0)
        return float(asked) if runs else 0.0

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        """COCKPIT, STABIL, CONNECTOR and SERVO (report §8) in one compiled call
        (fspk_cockpit.kernel), after SWITCH, the motors' flags and PULSE's signals here:
        the flags say what each task does this frame. Cut off (MASTER = 0, Table 8.3) the
        stabilizer takes the trim; connected the trim motor moves it at TRIM_RATE while
        BEPUP or BEPDN is on. The SCAS's and DCS's commands count when engaged and there."""
        init, dt, fl = frame.init, frame.dt, self.flags.values
        fl["DRIVE"] = frame.drive
        pilot, scas, dcs = inputs["pilot"], inputs["scas"], inputs["dcs"]
        self._switch(pilot, inputs.get("engine"))
        if self.positions is None:
            self._start()
            start = True
        else:
            start = init
        feel_drive = self._feel_motor(start)
        pulse = self._no_pulse if init else self.pulse_signals(frame.t)
        connected = fl["MASTER"] == 1
        scas_engaged, dcs_engaged = fl["SCAS"] == 1, fl["DCS"] == 1
        scas_on = scas_engaged and scas is not None
        dcs_on = dcs_engaged and dcs is not None
        signals = self._no_pilot if pilot is None else (
            PILOT_FIELDS(pilot), pilot["brake_left"], pilot["brake_right"])
        fields = (*signals, TRIM_FIELDS(inputs["trim"]), inputs["air"]["eas"],
                  CHANNEL_FIELDS(scas) if scas_on else self._no_command,
                  CHANNEL_FIELDS(dcs) if dcs_on else self._no_command)
        n = self.n
        out = np.empty((len(kernel.OUTPUTS), n))
        engines = np.empty((n, kernel.ENGINES))
        lamps = np.empty((3, n), dtype=bool)
        lamp_a = np.empty(n, dtype=np.int64)
        gain = float(self._gains(dt, (self.tau,))[0])
        head = (self._k, self._servo, *self._tables, init, start, dt, gain, connected,
                connected and fl["FBWSW"] == 1, scas_engaged, scas_on, dcs_on,
                float(fl["BEPDN"]) - float(fl["BEPUP"]), feel_drive, pulse)
        tail = (self.filtered, self.flap_cmd, self.stab, self.feel, self.positions, out,
                engines, lamps, lamp_a, self._clamped_now)
        # the fields as their messages carry them (float64 or bool, C-contiguous: the CDR
        # decoder's and the core loop's normalized_outputs), as every section's kernel
        count = kernel.step(*head, *fields, *tail)
        if count:
            self._clamped(scas, dcs)
        controls = dict(zip(kernel.OUTPUTS, out), throttle_engine_pct=engines,
                        lamp_throttle=lamps[kernel.LAMP_T], lamp_elevator=lamps[kernel.LAMP_E],
                        lamp_stabilizer=lamps[kernel.LAMP_H], scas_engaged=scas_engaged,
                        dcs_engaged=dcs_engaged, rejected_inputs=self.clamped)
        names, values, bits = self.flags.message()
        # LAMP:A of each member (kernel.step: the trim-set lamps and SCASOFF)
        return {"cockpit/controls": controls,
                "cockpit/flags": dict(names=names, values=values, bits=bits, lamp_a=lamp_a,
                                      lamp_b=0)}

    def _start(self):
        """The state the first frame sets (as INIT does): the flap command, the stabilizer,
        the feel-trim neutral, the servos' positions."""
        n = self.n
        self.flap_cmd, self.stab, self.feel = np.zeros(n), np.zeros(n), np.zeros(n)
        self.positions = np.zeros((len(kernel.SURFACES), n))

    def _clamped(self, scas, dcs):
        """(iii) the autopilot's channels clamped to what the surface or lever can do this
        frame, each counted and named (SCAS's, then DCS's, in CHANNELS' order)."""
        clamped = self._clamped_now
        for source, cmd, row in (("autopilot/scas", scas, clamped[0]),
                                 ("autopilot/dcs", dcs, clamped[1])):
            for ch, was in zip(CHANNELS, row):
                if was:
                    self.clamped += 1
                    self.warnings.append((source, ch, float(np.ravel(cmd[ch])[0]),
                                          f"out of range +-{self.channel_limit[ch]:g}, "
                                          f"clamped"))

    def _switch(self, pilot, engine):
        """TASK SWITCH's inputs: a panel's bit words (SWITCH:0..2, when the pilot's message
        says it has a panel) set the writable flags; EGSG reports the engine section's state
        of the frame before (every engine running: 1)."""
        if pilot is not None and np.asarray(pilot.get("panel", False)).item(0):
            words = [int(w) for w in np.ravel(pilot["switch_words"])]
            got = self.flags.unpack(words)
            self.flags.set(list(got), list(got.values()))
        if engine is not None:
            in_use = int(np.asarray(engine["n_engines"]).item(0))
            running = np.asarray(engine["running"]).reshape(self.n, -1)[:, :in_use]
            # all of them (count_nonzero: a fifth of all()'s cost on a few values)
            self.flags.values["EGSG"] = int(np.count_nonzero(running) == running.size)
