"""模擬視界信号発生部 (report §10): EYEPOINT (10.2.1-10.2.6) and VISUAL (§10.1)."""
from __future__ import annotations

import numpy as np

from fspk_core.data.files import read_document
from fspk_core.data.aircraft import Constants, DataError
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.paths import CONFIG
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import KT, RAD2DEG
from fspk_core.numerics.limits import clamp


class VisualModel(SectionModel):
    name = "visual"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("instruments", "instruments/signals", 0))
    outputs = ("visual/eyepoint",)
    state_attrs = ("filt",)

    def __init__(self, constants: Constants, n: int = 1, settings: dict | None = None):
        self.c = constants
        self.n = n
        self.s = settings or read_document(CONFIG / "visual.yaml", DataError)
        self.filt = None

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        s, c = inputs["state"], self.c
        xcp, ycp, zcp = c["X:CP"], c["Y:CP"], c["Z:CP"]
        # EYEPOINT: the eye point moved by the body-to-earth rotation, consistent with
        # (4.4.1)-(4.4.3) (as printed, (10.2.1)-(10.2.3) take the transposed elements)
        x = s["x_e"] + s["l1"] * xcp + s["l2"] * ycp + s["l3"] * zcp        # (10.2.1)
        y = s["y_e"] + s["m1"] * xcp + s["m2"] * ycp + s["m3"] * zcp        # (10.2.2)
        z = s["z_e"] + s["n1"] * xcp + s["n2"] * ycp + s["n3"] * zcp        # (10.2.3)
        phi, theta, psi = s["phi"], s["theta"], s["psi"]                    # (10.2.4)-(10.2.6)
        # VISUAL: 0.5 s filters, pitch's from V_EAS (Fig. 10.1 in config/visual.yaml)
        raw = {"x": x, "y": y, "z": z, "theta": theta * RAD2DEG, "phi": phi * RAD2DEG,
               "psi": psi * RAD2DEG}
        pt = self.s["pitch_tau"]
        tau_pitch = np.interp(inputs["air"]["eas"] / KT, pt["eas_kt"], pt["tau_s"])
        if self.filt is None or frame.init:
            self.filt = {k: np.array(v, dtype=float) for k, v in raw.items()}
        else:
            for k, v in raw.items():
                tau = tau_pitch if k == "theta" else self.s["tau_s"]
                self.filt[k] = self.filt[k] + (1 - np.exp(-frame.dt / tau)) * (v - self.filt[k])
        fs = self.s["full_scale"]
        vd = {k: clamp(self.filt[k] / fs[k], -1.0, 1.0) for k in raw}
        return {"visual/eyepoint": dict(
            x_eye=x, y_eye=y, z_eye=z, theta_eye=theta, phi_eye=phi, psi_eye=psi,
            x_vd=vd["x"], y_vd=vd["y"], z_vd=vd["z"], theta_vd=vd["theta"], phi_vd=vd["phi"],
            psi_vd=vd["psi"])}
