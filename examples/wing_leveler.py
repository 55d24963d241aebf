"""A wing leveler on the SCAS channel, as a fspk plug-in (docs/write-your-own-control-law.md).

It lives outside fspk's packages on purpose: a control law of your own sits in your own
repository and is named by its import path, `wing_leveler:WingLeveler`.
"""
import numpy as np

from fspk_core.contract import InputSpec, SectionModel
from fspk_core.numerics.units import DEG

CHANNELS = ("wheel_deg", "throttle_pct", "flap", "spoiler", "stabilizer", "elevator",
            "aileron", "rudder")


class WingLeveler(SectionModel):
    name = "wing_leveler"
    inputs = (InputSpec("state", "airframe/state", 0),)   # lag 0: the state of frame k
    outputs = ("autopilot/scas",)
    state_attrs = ("k_phi", "k_p")    # what a restart resumes from: the gains a run may change

    def __init__(self, n=1, k_phi=6.0, k_p=3.0):
        self.n, self.k_phi, self.k_p = n, k_phi, k_p

    def step(self, frame, inputs):
        s = inputs["state"]                   # fields as arrays, batch axis first
        out = {ch: np.zeros(self.n) for ch in CHANNELS}
        # wheel [deg] > 0 rolls right: oppose the bank and the roll rate
        out["wheel_deg"] = -(self.k_phi * s["phi"] + self.k_p * s["p"]) / DEG
        return {"autopilot/scas": out}
