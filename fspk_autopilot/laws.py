"""SCAS dampers and DCS couplers for the qstol steep approach (docs/autopilot.md).

Conventions (docs/report-gaps.md): delta_e > 0 trailing edge down (nose down), delta_a > 0
rolls right, delta_r > 0 yaws left; throttle in %. Everything here sees only what an
autopilot computer would: airframe state and air data, instruments, gear contact.

The laws' arithmetic is compiled (fspk_autopilot.kernel: the equations, the DCS's options
table OPTIONS and its fixed shapes LIMITS); the models here keep their options and state and
call it once a frame. examples/wing_leveler.py is a law in plain numpy, as a plug-in of
your own would be written (docs/write-your-own-control-law.md).
"""
from __future__ import annotations

import inspect

import numpy as np

from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.compiled import floats

from . import kernel
from .kernel import CHANNELS


def _channels(out: np.ndarray) -> dict:
    """The rows of a law's output block as its message's fields."""
    return dict(zip(CHANNELS, out))


def _bools(values) -> np.ndarray:
    """A flag field as a kernel takes it: bool, C-contiguous."""
    return np.ascontiguousarray(values, dtype=bool)


class ScasModel(SectionModel):
    """Pitch, roll and yaw dampers: delta = -K x rate (yaw through a 2 s washout); roll
    through the wheel channel (ailerons and roll spoilers)."""
    name = "scas"
    inputs = (InputSpec("state", "airframe/state", 0),)
    outputs = ("autopilot/scas",)

    state_attrs = ("r_low", "k_q", "k_p", "k_r", "washout_s")   # (the options: tunable)

    def __init__(self, n=1, k_q=0.6, k_p=1.5, k_r=3.0, washout_s=2.0):
        self.n, self.k_q, self.k_p, self.k_r, self.washout_s = n, k_q, k_p, k_r, washout_s
        self.r_low = np.zeros(n)

    def step(self, frame: FrameInfo, inputs):
        """The dampers (fspk_autopilot.kernel.scas_step) in one compiled call."""
        s = inputs["state"]
        out = np.zeros((len(CHANNELS), self.n))
        kernel.scas_step(float(self.k_q), float(self.k_p), float(self.k_r),
                         float(self.washout_s), frame.dt, frame.init, floats(s["p"]),
                         floats(s["q"]), floats(s["r"]), self.r_low, out)
        return {"autopilot/scas": _channels(out)}


class DcsModel(SectionModel):
    """Glide-slope and track couplers, speed hold, flare, decrab, rollout (docs/autopilot.md).

    STOL 'backside' technique on the approach: the throttle holds the flight path (powered
    lift answers it directly) and biased spoilers give it direct lift at once; the elevator
    holds the pitch attitude, with a weak speed term, and helps the path. The
    track coupler banks toward the centre line as a damped second-order loop on the lateral
    offset (bank from offset and track rate); the rudder holds zero sideslip, which is what
    catches an engine failure's yaw. The flare rotates to a touchdown attitude with the
    elevator while the throttle brings the sink down, so the mains touch first.
    """
    name = "dcs"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("trim", "airframe/trim", 0),
              InputSpec("instruments", "instruments/signals", 0),
              InputSpec("gear", "gear/loads", 0),
              InputSpec("engine", "engine/outputs", 0))
    outputs = ("autopilot/dcs",)

    # every option of the DCS with its default, by its declared name (the table is
    # fspk_autopilot.kernel.OPTIONS, which the compiled law reads by these names)
    OPTIONS = kernel.OPTIONS
    state_attrs = ("g", "i_gamma", "i_theta", "i_phi", "i_beta", "i_y", "v_ref", "theta_ref",
                   "theta_flare0", "h_flare0", "flaring", "touched", "theta_touch", "ground_s",
                   "nose_s")

    def __init__(self, n=1, **options):
        unknown = sorted(set(options) - set(self.OPTIONS))
        if unknown:
            raise TypeError(f"unknown option(s) {', '.join(unknown)}")
        self.n = n
        self.g = {**self.OPTIONS, **options}
        self._options = np.zeros(1, kernel.OPTIONS_DTYPE)     # g as the kernel reads it
        self._pack_options()
        z = np.zeros(n)
        self.i_gamma, self.i_theta, self.i_phi, self.i_beta, self.i_y = (z.copy()
                                                                          for _ in range(5))
        self.v_ref = None
        self.theta_ref = None
        self.theta_flare0 = None        # pitch attitude where the flare began
        self.h_flare0 = None            # and its wheel height
        self.flaring = np.zeros(n, dtype=bool)
        self.touched = np.zeros(n, dtype=bool)
        self.theta_touch, self.ground_s = np.zeros(n), np.zeros(n)
        self.nose_s = np.zeros(n)       # since the nose wheel came down

    # (the options as keyword arguments: what the registry reads as the plug-in's options)
    __init__.__signature__ = inspect.Signature(
        [inspect.Parameter("self", inspect.Parameter.POSITIONAL_OR_KEYWORD),
         inspect.Parameter("n", inspect.Parameter.POSITIONAL_OR_KEYWORD, default=1)]
        + [inspect.Parameter(k, inspect.Parameter.KEYWORD_ONLY, default=v)
           for k, v in OPTIONS.items()])

    def tunable_options(self, options: dict) -> set[str]:
        return {name for name in options if name in self.g}

    def set_option(self, name: str, value) -> None:
        self.g[name] = value
        self._options[name] = value

    def restore(self, snapshot: bytes) -> None:
        super().restore(snapshot)
        self._pack_options()

    def _pack_options(self):
        """The options (g) into the record the compiled law reads, by name."""
        for name, value in self.g.items():
            self._options[name] = value

    def step(self, frame: FrameInfo, inputs):
        """The couplers (fspk_autopilot.kernel.dcs_step) in one compiled call; the first
        frame (INIT) takes the references: the trim's speed and attitude."""
        s, air, trim = inputs["state"], inputs["air"], inputs["trim"]
        out = np.zeros((len(CHANNELS), self.n))
        if frame.init or self.v_ref is None:
            self.v_ref = np.array(air["tas"], dtype=float)
            self.theta_ref = np.array(trim["theta0"], dtype=float)
            self.theta_flare0 = np.array(trim["theta0"], dtype=float)
            self.h_flare0 = np.full(self.n, float(self.g["flare_height_m"]))
            return {"autopilot/dcs": _channels(out)}
        ins, eng = inputs["instruments"], inputs["engine"]
        kernel.dcs_step(
            self._options, frame.dt, floats(s["h"]), floats(s["theta"]), floats(s["psi"]),
            floats(s["phi"]), floats(s["x_e"]), floats(s["y_e"]), floats(s["y_e_dot"]),
            floats(s["z_e_dot"]), floats(air["tas"]), floats(air["beta_body"]),
            floats(trim["throttle_pct"]), floats(trim["spoiler"]), floats(ins["gamma"]),
            floats(ins["distance_nm"]), floats(ins["gs_error_deg"]),
            _bools(inputs["gear"]["on_ground"]), floats(eng["n_engines"]),
            _bools(eng["running"]), floats(eng["thrust_engine"]), self.i_gamma, self.i_theta,
            self.i_phi, self.i_beta, self.i_y, self.v_ref, self.theta_ref, self.theta_flare0,
            self.h_flare0, self.theta_touch, self.ground_s, self.nose_s, self.flaring,
            self.touched, out)
        return {"autopilot/dcs": _channels(out)}
