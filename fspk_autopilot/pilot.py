"""A scripted pilot (cockpit/pilot): levers held at the trim positions, time histories of
any of the 12 signals of Table 8.1, rotation at V_R to a pitch attitude, brakes after
touchdown, nose-wheel steering to the centre line on the roll-out.

Signals are the normalised analog inputs of PilotInputs (-1..1, 0..1). Time is measured
from the first RUN frame. The pilot reads the gear with lag 1 (what it felt last frame).
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.aircraft import Constants
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import KT, RAD2DEG
from fspk_core.numerics.limits import clamp

# the rotation's column per degree of pitch error and per deg/s of pitch rate (normalised
# column: 1 is full aft)
ROTATE_DEFAULTS = {"vr_kt": None, "pitch_deg": None, "gain_per_deg": 0.08,
                   "rate_gain_per_deg_s": 0.0}
SIGNALS = ("column", "wheel", "pedal", "throttle", "fpc", "flap_lever", "speedbrake",
           "aileron_trim", "rudder_trim", "steering")


class PilotModel(SectionModel):
    name = "pilot"
    inputs = (InputSpec("trim", "airframe/trim", 0),
              InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("gear", "gear/loads", 1))
    outputs = ("cockpit/pilot",)
    state_attrs = ("rotating", "ground_time", "hold_trim")   # (hold_trim: a run may change it)

    def __init__(self, constants: Constants, n: int = 1, hold_trim: bool = True,
                 inputs: dict | None = None, brakes_after_touchdown_s: float | None = None,
                 rotate: dict | None = None, steer_after_touchdown: bool = False,
                 steer_per_deg: float = 0.02, steer_per_m: float = 0.01,
                 steer_per_m_s: float = 0.04, steer_max: float = 0.15):
        self.c, self.n = constants, n
        self.rotating = np.zeros(n, dtype=bool)        # past V_R (rotate: pulling up)
        self.hold_trim = hold_trim
        self.history = {}
        for name, points in (inputs or {}).items():
            if name not in SIGNALS + ("brakes",):
                raise ValueError(f"pilot input {name!r}: known are {', '.join(SIGNALS)}, brakes")
            pts = np.asarray(points, dtype=float)
            if pts.ndim != 2 or pts.shape[1] != 2 or np.any(np.diff(pts[:, 0]) < 0):
                raise ValueError(f"pilot input {name!r}: needs [[t, value], ...] in time order")
            self.history[name] = pts
        self.brake_delay = brakes_after_touchdown_s
        if rotate is not None:
            rotate = {**ROTATE_DEFAULTS, **rotate}
            unknown = set(rotate) - set(ROTATE_DEFAULTS)
            if unknown or rotate["vr_kt"] is None or rotate["pitch_deg"] is None:
                raise ValueError(f"pilot rotate: keys {', '.join(ROTATE_DEFAULTS)} (vr_kt and "
                                 f"pitch_deg required); got {', '.join(sorted(rotate))}")
            for key, v in rotate.items():
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) \
                        or v < 0:
                    raise ValueError(f"pilot rotate: {key}: a finite number >= 0, got {v!r}")
        self.rotate = rotate
        self.ground_time = np.zeros(n)
        self.steer = steer_after_touchdown
        self.k_steer = (steer_per_deg, steer_per_m, steer_per_m_s, steer_max)

    def step(self, frame: FrameInfo, inputs):
        c, trim = self.c, inputs["trim"]
        t = frame.run_frame * frame.dt
        out = {k: np.zeros(self.n) for k in SIGNALS}
        if self.hold_trim:
            out["throttle"] = (trim["throttle_pct"] - c["DT:MIN"]) / (c["DT:MAX"] - c["DT:MIN"])
            out["flap_lever"] = trim["flap"] / c["USB80"]
            out["speedbrake"] = trim["spoiler"] / c["DS:MAX"]
        brakes = np.zeros(self.n, dtype=bool)
        for name, pts in self.history.items():
            v = np.interp(t, pts[:, 0], pts[:, 1]) + np.zeros(self.n)
            if name == "brakes":
                brakes = v > 0.5
            else:
                out[name] = v
        if self.rotate and frame.drive:
            # from V_R the pilot pulls toward the take-off attitude and holds it, easing off
            # with the pitch rate so the attitude is reached without overshoot
            rot, st = self.rotate, inputs["state"]
            vr = rot["vr_kt"] * KT
            pull = clamp(rot["gain_per_deg"] * (rot["pitch_deg"] - st["theta"] * RAD2DEG)
                         - rot["rate_gain_per_deg_s"] * st["q"] * RAD2DEG, -1.0, 1.0)
            self.rotating = self.rotating | (inputs["air"]["eas"] >= vr)
            out["column"] = np.where(self.rotating, pull, out["column"])
        gear = inputs["gear"]
        mains = (np.zeros(self.n, dtype=bool) if gear is None
                 else np.asarray(gear["on_ground"])[:, 1:].all(axis=1))
        if self.brake_delay is not None:
            self.ground_time = np.where(mains, self.ground_time + frame.dt, 0.0)
            brakes = brakes | (self.ground_time > self.brake_delay)
        if self.steer:
            # the tiller (+ turns right) against heading, offset and drift: the rudder loses
            # its grip as the aircraft slows and a crosswind weathervanes it
            k_psi, k_y, k_ydot, most = self.k_steer
            st = inputs["state"]
            tiller = -(k_psi * st["psi"] * RAD2DEG + k_y * st["y_e"] + k_ydot * st["y_e_dot"])
            out["steering"] = np.where(mains, clamp(tiller, -most, most), out["steering"])
        out["brake_left"] = brakes
        out["brake_right"] = brakes
        return {"cockpit/pilot": out}
