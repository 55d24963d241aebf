"""計器信号発生部 (report §9): UNIT:CNV, ADI:HSI, FLOW:IND, TRIM:IND, switched by INSTSW.

Accelerations (a_y, a_z, Q-dot, R-dot) are those MOTION evaluated at state k-1, published
in frame k (airframe/forces stamped k-1): the latest the report's program would hold too.
The arithmetic of a frame is one compiled call (fspk_instruments.kernel); this class holds
the settings, the filters' and the gyro horizon's state, and reads the cockpit's flags.
"""
from __future__ import annotations

from operator import itemgetter

import numpy as np

from fspk_core.data.files import read_document
from fspk_core.data.aircraft import Constants, DataError
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.paths import CONFIG
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.lags import LagGains

from . import kernel
from .gyro_horizon import GyroHorizon


def load_settings(path=CONFIG / "instruments.yaml") -> dict:
    doc = read_document(path, DataError)
    if doc.get("glide_slope_deg") not in (2.5, 6.0, 10.0):
        raise ValueError(f"{path}: glide_slope_deg must be 2.5, 6.0 or 10.0 (9.2.3)")
    return doc


class InstrumentsModel(SectionModel):
    name = "instruments"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("gear", "gear/loads", 0),
              InputSpec("aero", "aero/coefficients", 0),
              InputSpec("engine", "engine/outputs", 0),
              InputSpec("cockpit", "cockpit/controls", 0),
              InputSpec("flags", "cockpit/flags", 0),
              InputSpec("forces", "airframe/forces", 1))
    outputs = ("instruments/signals", "instruments/imu")
    # the display lags (None before the first frame), the gyro horizon
    state_attrs = ("lag", "gyro")

    _state = itemgetter(*kernel.STATE_FIELDS)
    _air = itemgetter(*kernel.AIR_FIELDS)
    _forces = itemgetter(*kernel.FORCES_FIELDS)
    _cockpit = itemgetter(*kernel.COCKPIT_FIELDS)

    def __init__(self, constants: Constants, n: int = 1, settings: dict | None = None):
        self.c = constants
        self.n = n
        self.s = settings or load_settings()
        self.lag = None
        self.gyro = GyroHorizon(n) if self.s.get("gyro_horizon") else None
        self._flag_names = self._flag_count = self._flag_at = None
        self._pack()

    def _pack(self):
        """The settings as the kernel takes them (fspk_instruments.kernel: rows by name)."""
        s, cov = self.s, self.s["coverage"]
        gs = float(s["glide_slope_deg"])
        rows = {kernel.GS_X: s["glide_slope_x_m"], kernel.LOC_X: s["localizer_x_m"],
                kernel.GS_DEG: gs, kernel.GS_MIN: cov["gs_min_m"],
                kernel.RANGE: cov["range_nm"] * kernel.NM,
                kernel.GS_AZIMUTH: cov["gs_azimuth_deg"],
                kernel.GS_ELEVATION_LO: cov["gs_elevation"][0] * gs,
                kernel.GS_ELEVATION_HI: cov["gs_elevation"][1] * gs,
                kernel.LOC_AZIMUTH: cov["loc_azimuth_deg"],
                kernel.FULL_DOTS: cov["full_scale_dots"],
                kernel.STALL_MARGIN: s["stall_margin_deg"], kernel.X_CP: self.c["X:CP"]}
        self._settings = np.zeros(kernel.SETTINGS)
        for row, value in rows.items():
            self._settings[row] = value
        self._taus = [s["tau"][k] for k in kernel.LAGS]
        self._gains = LagGains()            # LAG:1's, by kernel.LAGS
        self._scales = np.array([s["full_scale"][k] for k in kernel.ANALOG], dtype=float)
        self._zeros = np.zeros(self.n)
        self._no_forces = (self._zeros,) * len(kernel.FORCES_FIELDS)     # (not read)

    def _flags(self, flags) -> tuple[bool, bool, bool]:
        """MASTER, STALL and INSTSW of the cockpit's flags as flag_values reads them
        (fspk_core.contract.model; on where absent), their places found again only when the
        names change."""
        if flags is None:
            return True, True, True
        names, values = flags["names"], flags["values"].ravel()
        if names != self._flag_names or values.size != self._flag_count:
            at = dict(zip(names, range(values.size)))
            self._flag_names, self._flag_count = list(names), values.size
            self._flag_at = tuple(at.get(k) for k in ("MASTER", "STALL", "INSTSW"))
        master, stall, panel = self._flag_at
        return (master is None or int(values.item(master)) == 1,
                stall is None or int(values.item(stall)) == 1,
                panel is None or int(values.item(panel)) == 1)

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        """UNIT:CNV, ADI:HSI, FLOW:IND, TRIM:IND and the analog panel (report §9) in one
        compiled call (fspk_instruments.kernel)."""
        forces, eng = inputs["forces"], inputs["engine"]
        n = self.n
        master, stall, panel = self._flags(inputs["flags"])
        start = self.lag is None or frame.init
        if self.lag is None:
            self.lag = np.empty((len(kernel.LAGS), n))
        g = self.gyro
        gyro = (g.eps, g.a, g.substeps, g.x, g.y) if g is not None else \
            (0.0, 0.0, 0, self._zeros, self._zeros)
        drive = frame.drive
        out = np.empty((len(kernel.SIGNALS), n))
        valid = np.empty((len(kernel.SWITCHES), n), dtype=bool)
        lamps = np.empty((n, 3), dtype=bool)
        ias_digital = np.empty(n, dtype=np.int64)
        analog = np.empty((n, len(kernel.ANALOG)))
        orientation, rates, acceleration = np.empty((n, 4)), np.empty((n, 3)), np.empty((n, 3))
        gains = self._gains(frame.dt, self._taus)
        kernel.step(self._settings, gains, self._scales, start, frame.init,
                    drive == 1, drive == 0 and master, forces is not None, stall, panel,
                    g is not None, frame.dt, *gyro[:3], int(np.ravel(eng["n_engines"])[0]),
                    self._state(inputs["state"]), self._air(inputs["air"]),
                    self._forces(forces) if forces is not None else self._no_forces,
                    inputs["aero"]["alpha_max_deg"], eng["thrust_level"],
                    inputs["gear"]["tire_force"], self._cockpit(inputs["cockpit"]), self.lag,
                    *gyro[3:], out, valid, lamps, ias_digital, analog, orientation, rates,
                    acceleration)
        signals = dict(zip(kernel.SIGNALS, out))
        signals.update(zip(kernel.SWITCHES, valid))
        signals.update(ias_digital_kt=ias_digital, gear_lamp=lamps,
                       analog_names=list(kernel.ANALOG), analog=analog)
        return {"instruments/signals": signals,
                "instruments/imu": {"orientation": orientation, "angular_velocity": rates,
                                    "linear_acceleration": acceleration}}
