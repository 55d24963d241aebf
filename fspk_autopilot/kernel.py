"""The shipped control laws compiled (docs/autopilot.md): the SCAS dampers and the DCS
couplers, one frame for every member in one call each (fspk_autopilot.laws holds their
options and state and calls them).

Each member is computed on its own, in the order of operations of the numpy laws these
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. A numpy `np.where(flaring, x, 0.0)` added to a sum is written `x if flaring else 0.0`
and still added: + 0.0 turns a -0.0 into +0.0 as the numpy law did.

The DCS reads its options from a record of the declared names (`OPTIONS`, one field a name,
`g["name"]` as in a dict), which the model keeps up to date as the options are tuned.
"""
from __future__ import annotations

import math
from collections import namedtuple

import numba
import numpy as np

from fspk_core.numerics.compiled import (B1, B2, BOOL, F1, F2, FLOAT, clamp, compiled, kernel,
                                         maximum, minimum)
from fspk_core.numerics.units import DEG, G0, KT, NM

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
# the options as the kernel reads them: a record, one float field a name
OPTIONS_DTYPE = np.dtype([(name, float) for name in OPTIONS])
OPTION_RECORD = numba.from_dtype(OPTIONS_DTYPE)[::1]

# The DCS's fixed shapes: the authority of its outputs and integrators, the beam's fade, the
# flare's entry, the approach's attitude terms, the roll-out's gains (docs/autopilot.md has
# how they were chosen). Not options: they bound the loops rather than tune them (constants
# of the compiled law: `L.name`).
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
L = namedtuple("Limits", LIMITS)(**LIMITS)

# the channels of autopilot/scas and autopilot/dcs (Table 8.4), the rows of `out`
CHANNELS = ("wheel_deg", "throttle_pct", "flap", "spoiler", "stabilizer", "elevator",
            "aileron", "rudder")
WHEEL, THROTTLE, FLAP, SPOILER, STABILIZER, ELEVATOR, AILERON, RUDDER = range(len(CHANNELS))


# ---- SCAS ---------------------------------------------------------------------------------
@kernel(FLOAT, FLOAT, FLOAT, FLOAT, FLOAT, BOOL, F1, F1, F1, F1, F2)
def scas_step(k_q, k_p, k_r, washout_s, dt, init, p, q, r, r_low, out):
    """Pitch, roll and yaw dampers: delta = -K x rate (yaw through a washout, r_low its
    low-pass, updated); out: the channels' rows, zero but the three written."""
    a = 1 - math.exp(-dt / washout_s)
    for i in range(r.shape[0]):
        r_low[i] = r[i] if init else r_low[i] + a * (r[i] - r_low[i])
        out[ELEVATOR, i] = k_q * q[i]                # nose-up rate -> trailing edge down
        out[WHEEL, i] = -k_p * p[i] / DEG            # right roll rate -> roll left
        out[RUDDER, i] = k_r * (r[i] - r_low[i])     # right yaw rate -> yaw left


# ---- DCS: the phases: touchdown, flare ----------------------------------------------------
@compiled
def phases(g, dt, i, h_wheel, theta, z_e_dot, mains_down, touched, flaring, theta_touch,
           ground_s, h_flare0, theta_flare0):
    """Touchdown and flare entry latched; returns the beam's fade: from 1 at 30 m of
    wheel height to 0 at the flare (near the antenna the beam grows too sensitive to
    follow, and the path is held instead)."""
    # the pitch attitude the nose is lowered from at the touchdown, and how far since
    if mains_down and not touched[i]:
        theta_touch[i] = theta
    ground_s[i] = ground_s[i] + dt if touched[i] else 0.0
    touched[i] = touched[i] or mains_down
    # the flare begins at a height of flare_entry_s seconds of the sink rate (at least
    # flare_height_m), and once begun it goes on
    entry = not flaring[i] and h_wheel < clamp(
        g["flare_entry_s"] * z_e_dot + L.flare_entry_margin_m, g["flare_height_m"],
        L.flare_entry_max_m)
    if entry:
        h_flare0[i] = h_wheel
        theta_flare0[i] = theta
    flaring[i] = flaring[i] or entry
    return clamp((h_wheel - g["flare_height_m"]) / (L.fade_top_m - g["flare_height_m"]),
                 0.0, 1.0)


# ---- flight path through the throttle: the beam, then an exponential flare --------------
@compiled
def path_command(g, v, distance_nm, gs_error_deg, x_e, y_e, h, h_wheel, fade, flaring):
    """(the path angle commanded, the flare's sink rate commanded)."""
    gs = g["glide_slope_deg"] * DEG
    # the beam error as a height (the DME range times the angle), corrected in
    # beam_tau_s: the same response at 500 ft and at 100 ft
    e_h = distance_nm * NM * math.tan(gs_error_deg * DEG)
    most = L.beam_correction_deg * DEG
    gamma_cmd = -gs - fade * clamp(
        e_h / (maximum(v, L.beam_speed_floor_m_s) * g["beam_tau_s"]), -most, most)
    # below the beam: the wheels' path to an aim point past the antenna (where the DME
    # range (9.2.2) says the antenna is), between 4 deg and the beam's angle + 0.5 deg
    range_m = distance_nm * NM
    antenna_x = x_e + math.sqrt(maximum(range_m * range_m - y_e * y_e - h * h, 0.0))
    to_aim = maximum(antenna_x + g["aim_past_antenna_m"] - x_e, 1.0)
    gamma_aim = -clamp(math.atan2(maximum(h_wheel, 0.0), to_aim),
                       L.aim_path_min_deg * DEG, gs + L.aim_above_beam_deg * DEG)
    gamma_cmd = fade * gamma_cmd + (1.0 - fade) * gamma_aim
    sink_cmd = maximum(g["flare_sink_m_s"], maximum(h_wheel, 0.0) / g["flare_tau_s"])
    if flaring:
        gamma_cmd = maximum(gamma_cmd, -math.asin(clamp(sink_cmd / maximum(v, 1.0), 0.0, 1.0)))
    return gamma_cmd, sink_cmd


@compiled
def throttle(g, dt, i, trim_throttle, n_engines, running, e_gamma, i_gamma):
    """The path error through the throttle [%], with the autothrottle's feed-forward:
    an engine that stops hands its share of the trim thrust to the running ones at once
    (the path error would find it seconds later)."""
    n_eng = maximum(n_engines, 1.0)
    n_running = 0.0
    for j in range(4):                          # the message's four engine slots
        n_running += running[i, j]
    ff = trim_throttle * (n_eng / minimum(maximum(n_running, 1.0), n_eng) - 1.0)
    demand = ff + g["k_gamma"] * e_gamma + i_gamma[i]
    lo, hi = L.throttle_pct
    # anti-windup: the integral holds while the throttle is at the stop it pushes against
    # (an engine out at full power), so it does not overshoot the path once it is back
    pushing = (demand >= hi and e_gamma > 0) or (demand <= lo and e_gamma < 0)
    most = L.i_gamma_pct
    if not pushing:
        i_gamma[i] = clamp(i_gamma[i] + g["ki_gamma"] * e_gamma * dt, -most, most)
    return clamp(demand, lo, hi)


# ---- pitch: the trim attitude, the speed and the path; the flare's rotation -------------
@compiled
def pitch(g, dt, i, v, gamma, theta, z_e_dot, h_wheel, fade, gamma_cmd, sink_cmd, saturated,
          flaring, v_ref, theta_ref, h_flare0, theta_flare0, i_theta):
    """The elevator: on the approach the trim attitude with a weak speed term (faster ->
    nose up; with the throttle at its stop the speed gives way by up to 8 kt; a stiffer
    speed hold fights the path loops in turbulence, docs/autopilot.md), within -2..+4
    deg, and the path error through the attitude (the throttle may be at its stop, one
    engine out); in the flare the attitude rises from where the flare began to the
    touchdown pitch at 1 m, and more while the sink is above its schedule."""
    ref = maximum(v_ref[i] - L.speed_give_kt * KT, v) if saturated else v_ref[i]
    lo, hi = L.speed_term_deg
    speed_term = clamp(g["k_speed"] * DEG * (v - ref) / KT, lo * DEG, hi * DEG)
    lo, hi = L.path_term_deg
    path_term = clamp(g["k_path"] * (gamma_cmd - gamma), lo * DEG, hi * DEG)
    theta_approach = theta_ref[i] + fade * speed_term + path_term
    progress = clamp((h_flare0[i] - h_wheel) / maximum(h_flare0[i] - 1.0, 1.0), 0.0, 1.0)
    theta_td = g["touchdown_pitch_deg"] * DEG
    theta_flare = theta_flare0[i] + progress * (
        maximum(theta_td, theta_flare0[i]) - theta_flare0[i]) + clamp(
        g["k_sink"] * DEG * (z_e_dot - sink_cmd), 0.0, L.flare_sink_term_deg * DEG)
    theta_cmd = theta_flare if flaring else theta_approach
    e_theta = (theta - theta_cmd) / DEG
    most = L.i_theta_deg
    i_theta[i] = clamp(i_theta[i] + g["ki_theta"] * e_theta * dt, -most, most)
    k_theta = g["k_theta_flare"] if flaring else g["k_theta"]     # the flare is short
    lo, hi = L.elevator_deg
    return clamp(k_theta * e_theta + i_theta[i], lo, hi) * DEG


# ---- track and roll: bank toward the centre line ------------------------------------------
@compiled
def roll(g, dt, i, y_e, y_e_dot, phi, beta_body, h_wheel, asym, flaring, i_y, i_phi):
    """The wheel [deg]: a damped second-order loop on the offset (y'' = g tan phi):
    phi = -(w^2 y + 2 zeta w y' + ki int y) / g, less bank near the ground, and in the
    flare at most flare_bank_max_deg (3 deg let gusts drift it 6 m); an engine out's
    thrust asymmetry fed forward."""
    omega = g["track_omega"]
    most = L.i_y_m_s
    i_y[i] = clamp(i_y[i] + y_e * dt, -most, most)
    bank_max = g["bank_max_deg"] * DEG
    h0, h1 = L.bank_height_m
    if flaring:
        bank_max = g["flare_bank_max_deg"] * DEG
    else:
        bank_max = clamp(bank_max * (h_wheel + h0) / h1, L.bank_floor_deg * DEG, bank_max)
    # in the flare, wing low into the sideslip the decrab leaves (a crosswind from the
    # left: beta < 0, bank left), or the side force drifts it downwind. (w^2 as w w: the
    # numpy law's Python w ** 2 was libm's pow, which can differ in the last bit.)
    phi_cmd = clamp(-(omega * omega * y_e + 2 * g["track_zeta"] * omega * y_e_dot
                      + g["ki_y"] * i_y[i]) / G0
                    + (g["k_wing_low"] * beta_body if flaring else 0.0),
                    -bank_max, bank_max)
    e_phi = (phi_cmd - phi) / DEG
    most = L.i_phi_deg
    i_phi[i] = clamp(i_phi[i] + g["ki_phi"] * e_phi * dt, -most, most)
    # roll through the wheel channel, so that the roll spoilers join the ailerons
    most = L.wheel_deg
    return clamp(g["k_phi"] * e_phi + i_phi[i] - g["k_asym_wheel"] * asym, -most, most)


@compiled
def yaw(g, dt, i, beta_body, psi, asym, flaring, i_beta):
    """The rudder: sideslip to the right (beta > 0) is removed by yawing right
    (delta_r < 0); in the flare the nose is brought to the runway heading (decrab). No
    integral by default (ki_beta 0): nulling every gust's sideslip turns the aircraft
    into each side gust, and it drifts with the air mass (centre line at first contact:
    90 -> 95/100)."""
    beta = beta_body / DEG
    most = L.i_beta_deg
    i_beta[i] = clamp(i_beta[i] + g["ki_beta"] * beta * dt, -most, most)
    most = L.rudder_deg
    return clamp(-(g["k_beta"] * beta + i_beta[i]) + g["k_asym_rudder"] * asym
                 + (g["k_psi"] * psi / DEG if flaring else 0.0), -most, most) * DEG


# ---- after touchdown ----------------------------------------------------------------------
@compiled
def rollout(g, dt, i, theta, phi, psi, y_e, y_e_dot, trim_throttle, trim_spoiler, nose_down,
            touched, theta_touch, ground_s, nose_s, out):
    """After touchdown: spoilers up, the nose lowered gently, then idle; wings level,
    keep straight. The trim's power stays until the nose wheel is down, then goes to
    idle over idle_ramp_s: cut at the touchdown the powered lift goes with it and the
    nose falls faster than the elevator can hold; cut when the nose wheel touches, the
    weight the lift let go of lands on the nose leg (above its limit load in 28 of 100
    crosswind landings, 6 with the ramp)."""
    nose_s[i] = nose_s[i] + dt if touched[i] and (nose_down or nose_s[i] > 0) else 0.0
    if not touched[i]:
        return
    ramp = g["idle_ramp_s"]
    ramp = dt if dt > ramp else ramp                 # Python's max(idle_ramp_s, dt)
    to_idle = clamp(nose_s[i] / ramp, 0.0, 1.0)
    out[THROTTLE, i] = -trim_throttle * to_idle
    out[SPOILER, i] = g["lift_dump_deg"] * DEG - trim_spoiler            # lift dump
    # the nose lowered at derotation_deg_s from the touchdown attitude, the elevator
    # holding it there (a nose wheel dropped from 5-6 deg breaks its leg)
    lowered = maximum(theta_touch[i] - g["derotation_deg_s"] * DEG * ground_s[i],
                      L.derotation_floor_deg * DEG)
    lo, hi = L.elevator_deg
    out[ELEVATOR, i] = clamp(g["k_theta_flare"] * (theta - lowered) / DEG, lo, hi) * DEG
    out[WHEEL, i] = -L.rollout_k_bank * phi / DEG
    most = L.rudder_deg
    out[RUDDER, i] = clamp(L.rollout_k_psi * psi / DEG + L.rollout_k_y * y_e
                           + L.rollout_k_y_dot * y_e_dot, -most, most) * DEG


@compiled
def thrust_asymmetry(thrust_engine, i):
    """Left minus right thrust over the total (1/3 with an outboard engine out): fed
    forward to the wheel and the rudder at once, as the autothrottle's (the loops'
    integrals would take seconds, and drift the track)."""
    left = 0.0
    right = 0.0
    total = 0.0
    for j in range(4):                          # engines 1, 2 on the left wing, 3, 4 right
        if j < 2:
            left += thrust_engine[i, j]
        else:
            right += thrust_engine[i, j]
        total += thrust_engine[i, j]
    return (left - right) / maximum(total, 1.0)


@compiled
def each(field, i):
    """Member i's value of a field that a sender may give once for every member (the
    engine count: a number, not one a member)."""
    return field[i] if field.shape[0] > 1 else field[0]


@kernel(OPTION_RECORD, FLOAT, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, B2,
        F1, B2, F2, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, B1, B1, F2)
def dcs_step(options, dt, h, theta, psi, phi, x_e, y_e, y_e_dot, z_e_dot, tas, beta_body,
             trim_throttle, trim_spoiler, gamma, distance_nm, gs_error_deg, on_ground,
             n_engines, running, thrust_engine, i_gamma, i_theta, i_phi, i_beta, i_y, v_ref,
             theta_ref, theta_flare0, h_flare0, theta_touch, ground_s, nose_s, flaring,
             touched, out):
    """One frame of the DCS (not its first: fspk_autopilot.laws sets the references) for
    every member: its state updated in place, the channels written (out: CHANNELS x
    members, zero where the DCS does not act)."""
    g = options[0]
    for i in range(out.shape[1]):
        h_wheel = h[i] - g["main_gear_height_m"]
        fade = phases(g, dt, i, h_wheel, theta[i], z_e_dot[i],
                      on_ground[i, 1] or on_ground[i, 2], touched, flaring, theta_touch,
                      ground_s, h_flare0, theta_flare0)
        gamma_cmd, sink_cmd = path_command(g, tas[i], distance_nm[i], gs_error_deg[i],
                                           x_e[i], y_e[i], h[i], h_wheel, fade, flaring[i])
        e_gamma = (gamma_cmd - gamma[i]) / DEG
        asym = thrust_asymmetry(thrust_engine, i)
        throttle_pct = throttle(g, dt, i, trim_throttle[i], each(n_engines, i), running,
                                e_gamma, i_gamma)
        saturated = throttle_pct >= L.throttle_stop_pct
        elevator = pitch(g, dt, i, tas[i], gamma[i], theta[i], z_e_dot[i], h_wheel, fade,
                         gamma_cmd, sink_cmd, saturated, flaring[i], v_ref, theta_ref,
                         h_flare0, theta_flare0, i_theta)
        wheel = roll(g, dt, i, y_e[i], y_e_dot[i], phi[i], beta_body[i], h_wheel, asym,
                     flaring[i], i_y, i_phi)
        rudder = yaw(g, dt, i, beta_body[i], psi[i], asym, flaring[i], i_beta)
        # -- direct lift: the spoilers about the trim's bias (the scenario's spoiler_deg)
        # answer the path error at once, where the engines take 1.5 s; with the throttle at
        # its stop they are stowed, for the lift and the drag they cost
        bias = trim_spoiler[i]
        dlc = -bias if saturated else clamp(-g["k_dlc"] * e_gamma * DEG, -bias, bias)
        out[THROTTLE, i] = throttle_pct
        out[SPOILER, i] = dlc
        out[ELEVATOR, i] = elevator
        out[WHEEL, i] = wheel
        out[RUDDER, i] = rudder
        rollout(g, dt, i, theta[i], phi[i], psi[i], y_e[i], y_e_dot[i], trim_throttle[i],
                bias, on_ground[i, 0], touched, theta_touch, ground_s, nose_s, out)
