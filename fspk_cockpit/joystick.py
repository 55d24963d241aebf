"""A joystick as the pilot: sensor_msgs/Joy mapped by config/joystick.yaml to PilotInputs,
sampled once per frame (the latest Joy message when frame k is computed) and published on
cockpit/pilot stamped k. A recording of cockpit/pilot replays it exactly."""
from __future__ import annotations

import math

import numpy as np

from fspk_core.data.aircraft import DataError
from fspk_core.data.files import read_document
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.paths import CONFIG

SIGNALS = ("column", "wheel", "pedal", "throttle", "fpc", "flap_lever", "speedbrake",
           "aileron_trim", "rudder_trim", "steering")
BUTTONS = ("brake_left", "brake_right")


class JoystickMapError(ValueError):
    pass


def load_map(path=CONFIG / "joystick.yaml") -> dict:
    doc = read_document(path, DataError) or {}
    axes, buttons = doc.get("axes", {}) or {}, doc.get("buttons", {}) or {}
    for name, spec in axes.items():
        if name not in SIGNALS:
            raise JoystickMapError(f"{path}: axes.{name}: not a pilot signal "
                                   f"({', '.join(SIGNALS)})")
        if not isinstance(spec, dict) or not isinstance(spec.get("axis"), int) \
                or spec["axis"] < 0:
            raise JoystickMapError(f"{path}: axes.{name}: needs axis: a Joy axis index >= 0")
        for key in ("scale", "offset"):
            if not isinstance(spec.get(key, 0.0), (int, float)):
                raise JoystickMapError(f"{path}: axes.{name}.{key}: a number")
    for name, index in buttons.items():
        if name not in BUTTONS or not isinstance(index, int) or index < 0:
            raise JoystickMapError(f"{path}: buttons.{name}: one of {BUTTONS} -> index >= 0")
    return {"axes": axes, "buttons": buttons}


class JoystickModel(SectionModel):
    name = "joystick"
    inputs = ()
    outputs = ("cockpit/pilot",)
    state_attrs = ("latest",)

    def __init__(self, mapping: dict | None = None):
        self.map = mapping or load_map()
        self.latest = None              # (axes, buttons) of the last Joy message

    def pilot(self, axes, buttons) -> dict:
        out = {k: 0.0 for k in SIGNALS}
        for name, spec in self.map["axes"].items():
            i = spec["axis"]
            v = float(axes[i]) if i < len(axes) and math.isfinite(axes[i]) else 0.0
            if spec.get("invert"):
                v = -v
            out[name] = float(np.clip(spec.get("offset", 0.0) + spec.get("scale", 1.0) * v,
                                      -1.0, 1.0))
        for name, i in self.map["buttons"].items():
            out[name] = bool(i < len(buttons) and buttons[i])
        for name in BUTTONS:
            out.setdefault(name, False)
        return out

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        axes, buttons = self.latest if self.latest is not None else ((), ())
        values = self.pilot(axes, buttons)
        return {"cockpit/pilot": {k: np.atleast_1d(v) for k, v in values.items()}}
