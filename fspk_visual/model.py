"""模擬視界信号発生部 (report §10): EYEPOINT (10.2.1-10.2.6) and VISUAL (§10.1).

The arithmetic of a frame is one compiled call (fspk_visual.kernel); this class holds the
settings and the filters' state.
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


class VisualModel(SectionModel):
    name = "visual"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("instruments", "instruments/signals", 0))
    outputs = ("visual/eyepoint",)
    state_attrs = ("filt",)         # the filters by kernel.CHANNELS (None before a frame)

    _state = itemgetter(*kernel.STATE_FIELDS)

    def __init__(self, constants: Constants, n: int = 1, settings: dict | None = None):
        self.c = constants
        self.n = n
        self.s = settings or read_document(CONFIG / "visual.yaml", DataError)
        self.filt = None
        self._pack()

    def _pack(self):
        """The settings as the kernel takes them."""
        c, s = self.c, self.s
        self._eye = np.array([c["X:CP"], c["Y:CP"], c["Z:CP"]], dtype=float)
        self._scales = np.array([s["full_scale"][k] for k in kernel.CHANNELS], dtype=float)
        pt = s["pitch_tau"]
        self._pitch_eas = np.array(pt["eas_kt"], dtype=float)
        self._pitch_tau = np.array(pt["tau_s"], dtype=float)
        self._gains = LagGains()            # the filters' but pitch's

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        """EYEPOINT and VISUAL (report §10) in one compiled call (fspk_visual.kernel)."""
        start = self.filt is None or frame.init
        if self.filt is None:
            self.filt = np.empty((len(kernel.CHANNELS), self.n))
        out = np.empty((len(kernel.OUTPUTS), self.n))
        gain = float(self._gains(frame.dt, (self.s["tau_s"],))[0])
        kernel.step(self._eye, gain, frame.dt, self._scales,
                    self._pitch_eas, self._pitch_tau, start, self._state(inputs["state"]),
                    inputs["air"]["eas"], self.filt, out)
        return {"visual/eyepoint": dict(zip(kernel.OUTPUTS, out))}
