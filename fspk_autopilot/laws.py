"""SCAS dampers and DCS couplers for the qstol steep approach (docs/autopilot.md).

Conventions (docs/report-gaps.md): delta_e > 0 trailing edge down (nose down), delta_a > 0
rolls right, delta_r > 0 yaws left; throttle in %. Everything here sees only what an
autopilot computer would: airframe state and air data, instruments, gear contact.
"""
from __future__ import annotations

import numpy as np

from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import DEG, KT

ZERO = ("wheel_deg", "throttle_pct", "flap", "spoiler", "stabilizer", "elevator", "aileron",
        "rudder")


def _zero(n):
    return {k: np.zeros(n) for k in ZERO}


class ScasModel(SectionModel):
    """Pitch, roll and yaw dampers: delta = -K x rate (yaw through a 2 s washout); roll
    through the wheel channel (ailerons and roll spoilers)."""
    name = "scas"
    inputs = (InputSpec("state", "airframe/state", 0),)
    outputs = ("autopilot/scas",)

    def __init__(self, n=1, k_q=0.6, k_p=1.5, k_r=3.0, washout_s=2.0):
        self.n, self.k_q, self.k_p, self.k_r, self.tau = n, k_q, k_p, k_r, washout_s
        self.r_low = np.zeros(n)

    def step(self, frame: FrameInfo, inputs):
        s = inputs["state"]
        a = 1 - np.exp(-frame.dt / self.tau)
        self.r_low = s["r"] if frame.init else self.r_low + a * (s["r"] - self.r_low)
        out = _zero(self.n)
        out["elevator"] = self.k_q * s["q"]              # nose-up rate -> trailing edge down
        out["wheel_deg"] = -self.k_p * s["p"] / DEG       # right roll rate -> roll left
        out["rudder"] = self.k_r * (s["r"] - self.r_low)  # right yaw rate -> yaw left
        return {"autopilot/scas": out}


class DcsModel(SectionModel):
    """Glide-slope and localizer couplers, speed hold, flare, decrab, rollout.

    STOL 'backside' technique: the throttle holds the flight path (powered lift answers it
    directly), the elevator holds the speed through the pitch attitude. Engine-out is caught
    by integrators on bank (aileron) and sideslip (rudder).
    """
    name = "dcs"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("trim", "airframe/trim", 0),
              InputSpec("instruments", "instruments/signals", 0),
              InputSpec("gear", "gear/loads", 0))
    outputs = ("autopilot/dcs",)

    def __init__(self, n=1, glide_slope_deg=6.0, flare_height_m=9.0, flare_sink_m_s=1.2,
                 main_gear_height_m=3.0, k_gamma=12.0, ki_gamma=4.0, k_speed=0.6,
                 k_theta=1.5, ki_theta=0.4, k_y=0.04, k_ydot=0.8, k_head=0.8, k_phi=3.0,
                 ki_phi=1.0, k_beta=2.0, ki_beta=1.0, k_psi=1.0):
        self.n = n
        self.gs = glide_slope_deg * DEG
        self.flare_h, self.flare_sink, self.wheel = flare_height_m, flare_sink_m_s, \
            main_gear_height_m
        self.k = dict(k_gamma=k_gamma, ki_gamma=ki_gamma, k_speed=k_speed, k_theta=k_theta,
                      ki_theta=ki_theta, k_y=k_y, k_ydot=k_ydot, k_head=k_head, k_phi=k_phi,
                      ki_phi=ki_phi,
                      k_beta=k_beta, ki_beta=ki_beta, k_psi=k_psi)
        z = np.zeros(n)
        self.i_gamma, self.i_theta, self.i_phi, self.i_beta = z.copy(), z.copy(), z.copy(), \
            z.copy()
        self.v_ref = None
        self.theta_ref = None
        self.touched = np.zeros(n, dtype=bool)

    def step(self, frame: FrameInfo, inputs):
        s, air, trim = inputs["state"], inputs["air"], inputs["trim"]
        ins, gear = inputs["instruments"], inputs["gear"]
        k, dt = self.k, frame.dt
        out = _zero(self.n)
        if frame.init or self.v_ref is None:
            self.v_ref = air["tas"].copy()
            self.theta_ref = trim["theta0"].copy()
            return {"autopilot/dcs": out}
        on_ground = np.asarray(gear["on_ground"])[:, 1:].any(axis=1)
        self.touched |= on_ground
        h_wheel = s["h"] - self.wheel
        v = air["tas"]
        gamma = ins["gamma"]
        # glide slope: flight-path command from the beam error, then the flare
        gamma_cmd = -self.gs - np.clip(1.5 * ins["gs_error_deg"] * DEG, -3 * DEG, 3 * DEG)
        flaring = h_wheel < self.flare_h
        sink_cmd = np.maximum(self.flare_sink, h_wheel / 2.5)
        gamma_cmd = np.where(flaring, np.maximum(gamma_cmd, -np.arcsin(
            np.clip(sink_cmd / np.maximum(v, 1.0), 0, 1))), gamma_cmd)
        e_gamma = (gamma_cmd - gamma) / DEG
        self.i_gamma = np.clip(self.i_gamma + k["ki_gamma"] * e_gamma * dt, -40, 40)
        throttle = np.clip(k["k_gamma"] * e_gamma + self.i_gamma, -60, 40)
        # speed hold through pitch attitude (faster -> nose up); with the throttle at its
        # stop the path comes first: the speed target gives way by up to 8 kt
        saturated = throttle >= 39.0
        self.v_ref_eff = np.where(saturated, np.maximum(self.v_ref - 8 * KT, v), self.v_ref)
        theta_cmd = self.theta_ref + k["k_speed"] * DEG * (v - self.v_ref_eff) / KT
        e_theta = (s["theta"] - theta_cmd) / DEG
        self.i_theta = np.clip(self.i_theta + k["ki_theta"] * e_theta * dt, -10, 10)
        elevator = np.clip(k["k_theta"] * e_theta + self.i_theta, -15, 15) * DEG
        # localizer: a heading command from the lateral offset and its rate, a bank command
        # from the heading error; wings level and decrab in the flare
        psi_cmd = np.clip(-(k["k_y"] * s["y_e"] + k["k_ydot"] * s["y_e_dot"]), -20, 20) * DEG
        phi_cmd = np.clip(k["k_head"] * (psi_cmd - s["psi"]), -15 * DEG, 15 * DEG)
        phi_cmd = np.where(flaring, 0.0, phi_cmd)
        e_phi = (phi_cmd - s["phi"]) / DEG
        self.i_phi = np.clip(self.i_phi + k["ki_phi"] * e_phi * dt, -60, 60)
        # roll through the wheel channel, so that the roll spoilers join the ailerons
        wheel = np.clip(k["k_phi"] * e_phi + self.i_phi, -90, 90)
        beta = air["beta_body"] / DEG
        self.i_beta = np.clip(self.i_beta + k["ki_beta"] * beta * dt, -20, 20)
        # sideslip to the right (beta > 0) is removed by yawing right: delta_r < 0
        rudder = np.clip(-(k["k_beta"] * beta + self.i_beta)
                         + np.where(flaring, k["k_psi"] * s["psi"] / DEG, 0.0), -25, 25) * DEG
        # after touchdown: idle, nose down gently, wings level, keep straight
        after = self.touched
        out["throttle_pct"] = np.where(after, -trim["throttle_pct"], throttle)
        out["elevator"] = np.where(after, 3.0 * DEG, elevator)
        out["wheel_deg"] = np.where(after, -4.0 * s["phi"] / DEG, wheel)
        out["rudder"] = np.where(after, np.clip(3.0 * s["psi"] / DEG + 0.2 * s["y_e"], -25,
                                                25) * DEG, rudder)
        return {"autopilot/dcs": out}
