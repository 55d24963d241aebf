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
from fspk_core.numerics.compiled import floats

from . import pilot_kernel as kernel
from .pilot_kernel import SIGNALS

# the rotation's column per degree of pitch error and per deg/s of pitch rate (normalised
# column: 1 is full aft)
ROTATE_DEFAULTS = {"vr_kt": None, "pitch_deg": None, "gain_per_deg": 0.08,
                   "rate_gain_per_deg_s": 0.0}
UNUSED = np.zeros(0)      # the kernel's argument for the fields of a task that is off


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
        self._pack()

    def _pack(self):
        """The script as the kernel takes it (fspk_autopilot.pilot_kernel: its scalars by
        name, each time history's target row and its points)."""
        c = self.c
        rot = self.rotate or {k: 0.0 for k in ROTATE_DEFAULTS}      # (no rotation: unused)
        scalars = {kernel.DT_MIN: c["DT:MIN"], kernel.DT_MAX: c["DT:MAX"],
                   kernel.USB80: c["USB80"], kernel.DS_MAX: c["DS:MAX"],
                   kernel.VR_KT: rot["vr_kt"], kernel.PITCH_DEG: rot["pitch_deg"],
                   kernel.GAIN_PER_DEG: rot["gain_per_deg"],
                   kernel.RATE_GAIN_PER_DEG_S: rot["rate_gain_per_deg_s"],
                   kernel.BRAKE_DELAY: self.brake_delay or 0.0}       # (None: unused)
        self._scalars = np.zeros(kernel.SCALARS)
        for k, v in scalars.items():
            self._scalars[k] = v
        self._scalars[kernel.STEER_PER_DEG:kernel.STEER_MAX + 1] = self.k_steer
        names = list(self.history)
        self._rows = np.array([kernel.BRAKES if k == "brakes" else SIGNALS.index(k)
                               for k in names], dtype=np.int64)
        counts = [len(self.history[k]) for k in names]
        self._counts = np.array(counts, dtype=np.int64)
        self._starts = np.cumsum([0] + counts, dtype=np.int64)[:-1]
        points = np.concatenate([self.history[k] for k in names] + [np.zeros((0, 2))])
        self._times = np.ascontiguousarray(points[:, 0])
        self._values = np.ascontiguousarray(points[:, 1])

    def step(self, frame: FrameInfo, inputs):
        """The pilot's frame (fspk_autopilot.pilot_kernel) in one compiled call; a task off
        reads none of its fields."""
        trim, st, gear = inputs["trim"], inputs["state"], inputs["gear"]
        n = self.n
        out = np.zeros((len(SIGNALS), n))
        brakes = np.empty(n, dtype=bool)
        hold, rotate, steer = bool(self.hold_trim), self.rotate is not None, bool(self.steer)
        levers = ([floats(trim[k]) for k in ("throttle_pct", "flap", "spoiler")] if hold
                  else [UNUSED] * 3)
        attitude = ([floats(st["theta"]), floats(st["q"]), floats(inputs["air"]["eas"])]
                    if rotate else [UNUSED] * 3)
        track = [floats(st[k]) for k in ("psi", "y_e", "y_e_dot")] if steer else [UNUSED] * 3
        on_ground = (np.zeros((n, 3), dtype=bool) if gear is None
                     else np.ascontiguousarray(gear["on_ground"], dtype=bool))
        kernel.step(self._scalars, hold, rotate, self.brake_delay is not None, steer,
                    gear is not None, frame.drive, frame.run_frame * frame.dt, frame.dt,
                    self._rows, self._starts, self._counts, self._times, self._values,
                    *levers, *attitude, *track, on_ground, self.rotating, self.ground_time,
                    out, brakes)
        return {"cockpit/pilot": {**dict(zip(SIGNALS, out)), "brake_left": brakes,
                                  "brake_right": brakes}}
