"""SCAS dampers and DCS couplers for the qstol steep approach (docs/autopilot.md).

Conventions (docs/report-gaps.md): delta_e > 0 trailing edge down (nose down), delta_a > 0
rolls right, delta_r > 0 yaws left; throttle in %. Everything here sees only what an
autopilot computer would: airframe state and air data, instruments, gear contact.
"""
from __future__ import annotations

import inspect

import numpy as np

from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import DEG, G0, KT, NM
from fspk_core.numerics.limits import clamp

ZERO = ("wheel_deg", "throttle_pct", "flap", "spoiler", "stabilizer", "elevator", "aileron",
        "rudder")


# The DCS's fixed shapes: the authority of its outputs and integrators, the beam's fade, the
# flare's entry, the approach's attitude terms, the roll-out's gains (docs/autopilot.md has
# how they were chosen). Not options: they bound the loops rather than tune them.
LIMITS = dict(
    throttle_pct=(-60.0, 40.0),           # about the trim's throttle
    throttle_stop_pct=39.0,               # at the stop: the speed gives way, the DLC stows
    i_gamma_pct=40.0, i_theta_deg=10.0, i_y_m_s=200.0, i_phi_deg=60.0, i_beta_deg=20.0,
    elevator_deg=(-25.0, 15.0),           # DE:MIN -25
    wheel_deg=90.0, rudder_deg=25.0,
    fade_top_m=30.0,                      # the beam fades out from here to the flare height
    flare_entry_margin_m=2.0, flare_entry_max_m=20.0,
    beam_correction_deg=3.0, beam_speed_floor_m_s=20.0,
    aim_path_min_deg=4.0, aim_above_beam_deg=0.5,
    speed_give_kt=8.0, speed_term_deg=(-2.0, 4.0), path_term_deg=(-2.0, 3.0),
    flare_sink_term_deg=4.0,
    bank_floor_deg=5.0, bank_height_m=(10.0, 60.0),    # bank_max * (h + 10) / 60 near the ground
    derotation_floor_deg=-1.0,
    rollout_k_bank=4.0, rollout_k_psi=3.0, rollout_k_y=0.2, rollout_k_y_dot=1.0)
L = LIMITS


def _zero(n):
    return {k: np.zeros(n) for k in ZERO}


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
        s = inputs["state"]
        a = 1 - np.exp(-frame.dt / self.washout_s)
        self.r_low = s["r"] if frame.init else self.r_low + a * (s["r"] - self.r_low)
        out = _zero(self.n)
        out["elevator"] = self.k_q * s["q"]              # nose-up rate -> trailing edge down
        out["wheel_deg"] = -self.k_p * s["p"] / DEG       # right roll rate -> roll left
        out["rudder"] = self.k_r * (s["r"] - self.r_low)  # right yaw rate -> yaw left
        return {"autopilot/scas": out}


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

    # every option of the DCS with its default, by its declared name: its node's ROS
    # parameters, all of them tunable during a run (set_option) and kept in the checkpoint
    OPTIONS = dict(
        # the approach: beam, aim point past the antenna, the flare and the touchdown
        glide_slope_deg=6.0, flare_height_m=8.0, flare_sink_m_s=0.9, flare_tau_s=2.2,
        flare_entry_s=3.0, beam_tau_s=6.0, aim_past_antenna_m=30.0, touchdown_pitch_deg=5.0,
        main_gear_height_m=3.0,
        # path (throttle) and attitude (elevator) loops
        k_gamma=12.0, ki_gamma=4.0, k_speed=0.05, k_theta=1.5, ki_theta=0.4,
        k_theta_flare=4.0, k_path=1.0, k_sink=1.0,
        # track (bank), roll, sideslip and heading loops
        track_omega=0.2, track_zeta=1.0, ki_y=0.004, bank_max_deg=12.0, k_phi=15.0,
        ki_phi=0.5, k_beta=0.5, ki_beta=0.0, k_psi=1.0, k_dlc=30.0,
        # the roll-out, and an engine out's feed-forward
        lift_dump_deg=60.0, derotation_deg_s=1.5, k_asym_wheel=120.0, k_asym_rudder=25.0,
        flare_bank_max_deg=4.5, k_wing_low=0.3, idle_ramp_s=2.0)
    state_attrs = ("g", "i_gamma", "i_theta", "i_phi", "i_beta", "i_y", "v_ref", "theta_ref",
                   "theta_flare0", "h_flare0", "flaring", "touched", "theta_touch", "ground_s",
                   "nose_s")

    def __init__(self, n=1, **options):
        unknown = sorted(set(options) - set(self.OPTIONS))
        if unknown:
            raise TypeError(f"unknown option(s) {', '.join(unknown)}")
        self.n = n
        self.g = {**self.OPTIONS, **options}
        z = np.zeros(n)
        self.i_gamma, self.i_theta, self.i_phi, self.i_beta, self.i_y = (z.copy() for _ in range(5))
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

    def step(self, frame: FrameInfo, inputs):
        s, air, trim = inputs["state"], inputs["air"], inputs["trim"]
        out = _zero(self.n)
        if frame.init or self.v_ref is None:
            self.v_ref = air["tas"].copy()
            self.theta_ref = trim["theta0"].copy()
            self.theta_flare0 = trim["theta0"].copy()
            self.h_flare0 = np.full(self.n, self.g["flare_height_m"])
            return {"autopilot/dcs": out}
        h_wheel = s["h"] - self.g["main_gear_height_m"]
        fade = self._phases(s, inputs["gear"], h_wheel, frame.dt)
        gamma_cmd, sink_cmd = self._path_command(s, air, inputs["instruments"], h_wheel, fade)
        e_gamma = (gamma_cmd - inputs["instruments"]["gamma"]) / DEG
        asym = _thrust_asymmetry(inputs["engine"])
        throttle = self._throttle(trim, inputs["engine"], e_gamma, frame.dt)
        saturated = throttle >= L["throttle_stop_pct"]
        elevator = self._pitch(s, air, inputs["instruments"], h_wheel, fade, gamma_cmd,
                               sink_cmd, saturated, frame.dt)
        wheel = self._roll(s, air, h_wheel, asym, frame.dt)
        rudder = self._yaw(s, air, asym, frame.dt)
        # -- direct lift: the spoilers about the trim's bias (the scenario's spoiler_deg)
        # answer the path error at once, where the engines take 1.5 s; with the throttle at
        # its stop they are stowed, for the lift and the drag they cost
        bias = trim["spoiler"]
        dlc = np.where(saturated, -bias, clamp(-self.g["k_dlc"] * e_gamma * DEG, -bias, bias))
        out.update(throttle_pct=throttle, spoiler=dlc, elevator=elevator, wheel_deg=wheel,
                   rudder=rudder)
        self._rollout(out, s, trim, inputs["gear"], frame.dt)
        return {"autopilot/dcs": out}

    # ---- the phases: touchdown, flare -------------------------------------------------
    def _phases(self, s, gear, h_wheel, dt):
        """Touchdown and flare entry latched; returns the beam's fade: from 1 at 30 m of
        wheel height to 0 at the flare (near the antenna the beam grows too sensitive to
        follow, and the path is held instead)."""
        g = self.g
        on_ground = np.asarray(gear["on_ground"])[:, 1:].any(axis=1)
        # the pitch attitude the nose is lowered from at the touchdown, and how far since
        self.theta_touch = np.where(on_ground & ~self.touched, s["theta"], self.theta_touch)
        self.ground_s = np.where(self.touched, self.ground_s + dt, 0.0)
        self.touched |= on_ground
        # the flare begins at a height of flare_entry_s seconds of the sink rate (at least
        # flare_height_m), and once begun it goes on
        entry = ~self.flaring & (h_wheel < clamp(
            g["flare_entry_s"] * s["z_e_dot"] + L["flare_entry_margin_m"], g["flare_height_m"],
            L["flare_entry_max_m"]))
        self.h_flare0 = np.where(entry, h_wheel, self.h_flare0)
        self.theta_flare0 = np.where(entry, s["theta"], self.theta_flare0)
        self.flaring |= entry
        return clamp((h_wheel - g["flare_height_m"]) / (L["fade_top_m"] - g["flare_height_m"]),
                     0.0, 1.0)

    # ---- flight path through the throttle: the beam, then an exponential flare ----------
    def _path_command(self, s, air, ins, h_wheel, fade):
        """(the path angle commanded, the flare's sink rate commanded)."""
        g = self.g
        gs = g["glide_slope_deg"] * DEG
        v = air["tas"]
        # the beam error as a height (the DME range times the angle), corrected in
        # beam_tau_s: the same response at 500 ft and at 100 ft
        e_h = ins["distance_nm"] * NM * np.tan(ins["gs_error_deg"] * DEG)
        most = L["beam_correction_deg"] * DEG
        gamma_cmd = -gs - fade * clamp(
            e_h / (np.maximum(v, L["beam_speed_floor_m_s"]) * g["beam_tau_s"]), -most, most)
        # below the beam: the wheels' path to an aim point past the antenna (where the DME
        # range (9.2.2) says the antenna is), between 4 deg and the beam's angle + 0.5 deg
        range_m = ins["distance_nm"] * NM
        antenna_x = s["x_e"] + np.sqrt(np.maximum(range_m ** 2 - s["y_e"] ** 2
                                                  - s["h"] ** 2, 0.0))
        to_aim = np.maximum(antenna_x + g["aim_past_antenna_m"] - s["x_e"], 1.0)
        gamma_aim = -clamp(np.arctan2(np.maximum(h_wheel, 0.0), to_aim),
                           L["aim_path_min_deg"] * DEG, gs + L["aim_above_beam_deg"] * DEG)
        gamma_cmd = fade * gamma_cmd + (1.0 - fade) * gamma_aim
        sink_cmd = np.maximum(g["flare_sink_m_s"], np.maximum(h_wheel, 0.0) / g["flare_tau_s"])
        gamma_cmd = np.where(self.flaring, np.maximum(gamma_cmd, -np.arcsin(
            clamp(sink_cmd / np.maximum(v, 1.0), 0, 1))), gamma_cmd)
        return gamma_cmd, sink_cmd

    def _throttle(self, trim, eng, e_gamma, dt):
        """The path error through the throttle [%], with the autothrottle's feed-forward:
        an engine that stops hands its share of the trim thrust to the running ones at once
        (the path error would find it seconds later)."""
        g = self.g
        n_eng = np.maximum(np.asarray(eng["n_engines"], dtype=float), 1.0)
        running = np.maximum(np.asarray(eng["running"])[:, :4].sum(axis=1), 1.0)
        ff = trim["throttle_pct"] * (n_eng / np.minimum(running, n_eng) - 1.0)
        demand = ff + g["k_gamma"] * e_gamma + self.i_gamma
        lo, hi = L["throttle_pct"]
        throttle = clamp(demand, lo, hi)
        # anti-windup: the integral holds while the throttle is at the stop it pushes against
        # (an engine out at full power), so it does not overshoot the path once it is back
        pushing = ((demand >= hi) & (e_gamma > 0)) | ((demand <= lo) & (e_gamma < 0))
        most = L["i_gamma_pct"]
        self.i_gamma = np.where(pushing, self.i_gamma, clamp(
            self.i_gamma + g["ki_gamma"] * e_gamma * dt, -most, most))
        return throttle

    # ---- pitch: the trim attitude, the speed and the path; the flare's rotation ---------
    def _pitch(self, s, air, ins, h_wheel, fade, gamma_cmd, sink_cmd, saturated, dt):
        """The elevator: on the approach the trim attitude with a weak speed term (faster ->
        nose up; with the throttle at its stop the speed gives way by up to 8 kt; a stiffer
        speed hold fights the path loops in turbulence, docs/autopilot.md), within -2..+4
        deg, and the path error through the attitude (the throttle may be at its stop, one
        engine out); in the flare the attitude rises from where the flare began to the
        touchdown pitch at 1 m, and more while the sink is above its schedule."""
        g = self.g
        v = air["tas"]
        v_ref = np.where(saturated, np.maximum(self.v_ref - L["speed_give_kt"] * KT, v),
                         self.v_ref)
        lo, hi = L["speed_term_deg"]
        speed_term = clamp(g["k_speed"] * DEG * (v - v_ref) / KT, lo * DEG, hi * DEG)
        lo, hi = L["path_term_deg"]
        path_term = clamp(g["k_path"] * (gamma_cmd - ins["gamma"]), lo * DEG, hi * DEG)
        theta_approach = self.theta_ref + fade * speed_term + path_term
        progress = clamp((self.h_flare0 - h_wheel) / np.maximum(self.h_flare0 - 1.0, 1.0),
                         0.0, 1.0)
        theta_td = g["touchdown_pitch_deg"] * DEG
        theta_flare = self.theta_flare0 + progress * (
            np.maximum(theta_td, self.theta_flare0) - self.theta_flare0) + clamp(
            g["k_sink"] * DEG * (s["z_e_dot"] - sink_cmd), 0.0, L["flare_sink_term_deg"] * DEG)
        theta_cmd = np.where(self.flaring, theta_flare, theta_approach)
        e_theta = (s["theta"] - theta_cmd) / DEG
        most = L["i_theta_deg"]
        self.i_theta = clamp(self.i_theta + g["ki_theta"] * e_theta * dt, -most, most)
        k_theta = np.where(self.flaring, g["k_theta_flare"], g["k_theta"])  # the flare is short
        lo, hi = L["elevator_deg"]
        return clamp(k_theta * e_theta + self.i_theta, lo, hi) * DEG

    # ---- track and roll: bank toward the centre line ------------------------------------
    def _roll(self, s, air, h_wheel, asym, dt):
        """The wheel [deg]: a damped second-order loop on the offset (y'' = g tan phi):
        phi = -(w^2 y + 2 zeta w y' + ki int y) / g, less bank near the ground, and in the
        flare at most flare_bank_max_deg (3 deg let gusts drift it 6 m); an engine out's
        thrust asymmetry fed forward."""
        g = self.g
        omega = g["track_omega"]
        most = L["i_y_m_s"]
        self.i_y = clamp(self.i_y + s["y_e"] * dt, -most, most)
        bank_max = g["bank_max_deg"] * DEG
        h0, h1 = L["bank_height_m"]
        bank_max = np.where(self.flaring, g["flare_bank_max_deg"] * DEG,
                            clamp(bank_max * (h_wheel + h0) / h1, L["bank_floor_deg"] * DEG,
                                  bank_max))
        # in the flare, wing low into the sideslip the decrab leaves (a crosswind from the
        # left: beta < 0, bank left), or the side force drifts it downwind
        phi_cmd = clamp(-(omega ** 2 * s["y_e"] + 2 * g["track_zeta"] * omega * s["y_e_dot"]
                          + g["ki_y"] * self.i_y) / G0
                        + np.where(self.flaring, g["k_wing_low"] * air["beta_body"], 0.0),
                        -bank_max, bank_max)
        e_phi = (phi_cmd - s["phi"]) / DEG
        most = L["i_phi_deg"]
        self.i_phi = clamp(self.i_phi + g["ki_phi"] * e_phi * dt, -most, most)
        # roll through the wheel channel, so that the roll spoilers join the ailerons
        most = L["wheel_deg"]
        return clamp(g["k_phi"] * e_phi + self.i_phi - g["k_asym_wheel"] * asym, -most, most)

    def _yaw(self, s, air, asym, dt):
        """The rudder: sideslip to the right (beta > 0) is removed by yawing right
        (delta_r < 0); in the flare the nose is brought to the runway heading (decrab). No
        integral by default (ki_beta 0): nulling every gust's sideslip turns the aircraft
        into each side gust, and it drifts with the air mass (centre line at first contact:
        90 -> 95/100)."""
        g = self.g
        beta = air["beta_body"] / DEG
        most = L["i_beta_deg"]
        self.i_beta = clamp(self.i_beta + g["ki_beta"] * beta * dt, -most, most)
        most = L["rudder_deg"]
        return clamp(-(g["k_beta"] * beta + self.i_beta) + g["k_asym_rudder"] * asym
                     + np.where(self.flaring, g["k_psi"] * s["psi"] / DEG, 0.0),
                     -most, most) * DEG

    # ---- after touchdown ------------------------------------------------------------------
    def _rollout(self, out, s, trim, gear, dt):
        """After touchdown: spoilers up, the nose lowered gently, then idle; wings level,
        keep straight. The trim's power stays until the nose wheel is down, then goes to
        idle over idle_ramp_s: cut at the touchdown the powered lift goes with it and the
        nose falls faster than the elevator can hold; cut when the nose wheel touches, the
        weight the lift let go of lands on the nose leg (above its limit load in 28 of 100
        crosswind landings, 6 with the ramp)."""
        g = self.g
        after = self.touched
        nose_down = np.asarray(gear["on_ground"])[:, 0]
        self.nose_s = np.where(after & (nose_down | (self.nose_s > 0)), self.nose_s + dt, 0.0)
        to_idle = clamp(self.nose_s / max(g["idle_ramp_s"], dt), 0.0, 1.0)
        out["throttle_pct"] = np.where(after, -trim["throttle_pct"] * to_idle,
                                       out["throttle_pct"])
        out["spoiler"] = np.where(after, g["lift_dump_deg"] * DEG - trim["spoiler"],
                                  out["spoiler"])                        # lift dump
        # the nose lowered at derotation_deg_s from the touchdown attitude, the elevator
        # holding it there (a nose wheel dropped from 5-6 deg breaks its leg)
        lowered = np.maximum(self.theta_touch - g["derotation_deg_s"] * DEG * self.ground_s,
                             L["derotation_floor_deg"] * DEG)
        lo, hi = L["elevator_deg"]
        derotate = clamp(g["k_theta_flare"] * (s["theta"] - lowered) / DEG, lo, hi) * DEG
        out["elevator"] = np.where(after, derotate, out["elevator"])
        out["wheel_deg"] = np.where(after, -L["rollout_k_bank"] * s["phi"] / DEG,
                                    out["wheel_deg"])
        most = L["rudder_deg"]
        out["rudder"] = np.where(after, clamp(
            L["rollout_k_psi"] * s["psi"] / DEG + L["rollout_k_y"] * s["y_e"]
            + L["rollout_k_y_dot"] * s["y_e_dot"], -most, most) * DEG, out["rudder"])


def _thrust_asymmetry(eng):
    """Left minus right thrust over the total (1/3 with an outboard engine out): fed
    forward to the wheel and the rudder at once, as the autothrottle's (the loops'
    integrals would take seconds, and drift the track)."""
    t_eng = np.asarray(eng["thrust_engine"], dtype=float)[:, :4]
    half = t_eng.shape[1] // 2
    return (t_eng[:, :half].sum(axis=1) - t_eng[:, half:].sum(axis=1)) / np.maximum(
        t_eng.sum(axis=1), 1.0)
