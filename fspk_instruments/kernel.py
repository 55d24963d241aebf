"""計器信号発生部 (report §9) compiled: one frame of UNIT:CNV (§9.1), ADI:HSI (9.2.1)-(9.2.9),
FLOW:IND (§9.3), TRIM:IND (§9.4), the analog panel (INSTSW) and the IMU for every member in
one call (fspk_instruments.model holds the settings, the filters' and the gyro horizon's
state, reads the cockpit's flags and calls it).

Each member is computed on its own, in the order of operations of the numpy model this
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. The display lags' gains 1 - exp(-dt / tau) come computed (the model's, by numpy, once a
frame length).
"""
from __future__ import annotations

import math

import numba
import numpy as np

from fspk_core.numerics.compiled import (B2, BOOL, F1, F2, FLOAT, INT, clamp, compiled, fields,
                                         kernel, maximum)
from fspk_core.numerics.units import FT, G0, KT, NM, RAD2DEG

from .gyro_horizon import advance

P0, A0 = 101325.0, 340.294     # sea-level pressure [Pa], speed of sound [m/s]

# the input messages' fields the kernel reads, in the order it takes them (a tuple each)
STATE_FIELDS = ("x_e", "y_e", "z_e", "x_e_dot", "y_e_dot", "z_e_dot", "p", "q", "r", "phi",
                "theta", "psi", "psi_dot", "n3", "u")
AIR_FIELDS = ("tas", "eas", "alpha_body", "beta_body", "pressure", "mach", "alpha_ref_deg",
              "u_rms")
FORCES_FIELDS = ("a_x", "a_y", "a_z", "q_dot", "r_dot")
COCKPIT_FIELDS = ("throttle_cp_pct", "elevator_cp_deg", "stabilizer_cp_deg", "flap_cp_deg",
                  "elevator", "stabilizer", "flap", "speedbrake_deg")

# rows of `settings`
(GS_X, LOC_X, GS_DEG, GS_MIN, RANGE, GS_AZIMUTH, GS_ELEVATION_LO, GS_ELEVATION_HI, LOC_AZIMUTH,
 FULL_DOTS, STALL_MARGIN, X_CP) = range(12)
SETTINGS = 12
# the display lags (LAG:1), rows of the filters' state and of `gains`
LAGS = ("beam", "ball", "n_z", "turn_needle", "adi", "ias", "roc", "alt", "alpha", "alpha_max",
        "beta", "gamma")
(L_BEAM, L_BALL, L_NZ, L_NEEDLE, L_ADI, L_IAS, L_ROC, L_ALT, L_ALPHA, L_ALPHA_MAX, L_BETA,
 L_GAMMA) = range(len(LAGS))
# the signals' float fields, rows of `out`
SIGNALS = ("tas_kt", "eas_kt", "alt_ft", "gamma_deg", "alpha_deg", "beta_deg", "p_deg_s",
           "q_deg_s", "r_deg_s", "phi_deg", "theta_deg", "psi_deg", "gamma", "distance_nm",
           "glide_slope_deg", "gs_error_deg", "loc_error_deg", "gs_dots", "loc_dots",
           "ball_angle", "n_z", "turn_needle", "sin_psi", "cos_psi", "adi_pitch_deg",
           "adi_bank_deg", "ias_kt", "roc_ft_min", "alt_ind_ft", "alpha_ind_deg",
           "alpha_max_ind_deg", "beta_ind_deg", "gamma_ind_deg", "power_left", "power_right",
           "elevator_deg", "stabilizer_deg", "flap_deg", "spoiler_deg", "led_ao")
(TAS_KT, EAS_KT, ALT_FT, GAMMA_DEG, ALPHA_DEG, BETA_DEG, P_DEG_S, Q_DEG_S, R_DEG_S, PHI_DEG,
 THETA_DEG, PSI_DEG, GAMMA, DISTANCE_NM, GLIDE_SLOPE_DEG, GS_ERROR_DEG, LOC_ERROR_DEG, GS_DOTS,
 LOC_DOTS, BALL_ANGLE, N_Z, TURN_NEEDLE, SIN_PSI, COS_PSI, ADI_PITCH_DEG, ADI_BANK_DEG, IAS_KT,
 ROC_FT_MIN, ALT_IND_FT, ALPHA_IND_DEG, ALPHA_MAX_IND_DEG, BETA_IND_DEG, GAMMA_IND_DEG,
 POWER_LEFT, POWER_RIGHT, ELEVATOR_DEG, STABILIZER_DEG, FLAP_DEG, SPOILER_DEG,
 LED_AO) = range(len(SIGNALS))
# the signals' bool fields, rows of `valid`
SWITCHES = ("gs_valid", "loc_valid", "stall_warning", "ground")
GS_VALID, LOC_VALID, STALL_WARNING, GROUND = range(len(SWITCHES))
# the normalised analog outputs (config/instruments.yaml's full_scale), columns of `analog`:
# the rows of `out` they show
ANALOG = ("THEADI", "PHIADI", "DEV:GS", "DEV:LC", "DME:AO", "BALLIN", "NEEDLE", "NZ:AO",
          "IAS:IN", "ROC:IN", "ALT:IN", "ALP:IN", "AMX:IN", "BET:IN", "GAM:IN", "PWR:LH",
          "PWR:RH", "ELV:AO", "STB:AO", "USB:AO", "SPB:AO", "LED:AO")
ANALOG_ROWS = np.array([ADI_PITCH_DEG, ADI_BANK_DEG, GS_DOTS, LOC_DOTS, DISTANCE_NM, BALL_ANGLE,
                        TURN_NEEDLE, N_Z, IAS_KT, ROC_FT_MIN, ALT_IND_FT, ALPHA_IND_DEG,
                        ALPHA_MAX_IND_DEG, BETA_IND_DEG, GAMMA_IND_DEG, POWER_LEFT, POWER_RIGHT,
                        ELEVATOR_DEG, STABILIZER_DEG, FLAP_DEG, SPOILER_DEG, LED_AO])

I1 = numba.int64[::1]


@compiled
def calibrated_airspeed(p, mach):
    """F:VIAS: the airspeed a pitot-static indicator shows (subsonic, from impact pressure)."""
    qc = p * ((1.0 + 0.2 * mach * mach) ** 3.5 - 1.0)
    return A0 * math.sqrt(5.0 * ((qc / P0 + 1.0) ** (2.0 / 7.0) - 1.0))


@compiled
def lag(state, gains, k, i, x, start):
    """First-order filter (LAG:1) k of member i, exact for the frame (gains[k] =
    1 - exp(-dt / tau_k)); at the start it takes the input."""
    if start:
        state[k, i] = x
    else:
        state[k, i] = state[k, i] + gains[k] * (x - state[k, i])
    return state[k, i]


@compiled
def unit_cnv(i, xed, yed, zed, z_e, p, q, r, phi, theta, psi, tas, eas, alpha_body, beta_body,
             out):
    """UNIT:CNV (§9.1): the state in the cockpit's units, and the path angle (9.2.1)."""
    gamma = math.atan2(-zed[i], math.sqrt(xed[i] * xed[i] + yed[i] * yed[i]))   # (9.2.1)
    out[TAS_KT, i] = tas[i] / KT
    out[EAS_KT, i] = eas[i] / KT
    out[ALT_FT, i] = -z_e[i] / FT
    out[GAMMA_DEG, i] = gamma * RAD2DEG
    out[ALPHA_DEG, i] = alpha_body[i] * RAD2DEG
    out[BETA_DEG, i] = beta_body[i] * RAD2DEG
    out[P_DEG_S, i] = p[i] * RAD2DEG
    out[Q_DEG_S, i] = q[i] * RAD2DEG
    out[R_DEG_S, i] = r[i] * RAD2DEG
    out[PHI_DEG, i] = phi[i] * RAD2DEG
    out[THETA_DEG, i] = theta[i] * RAD2DEG
    out[PSI_DEG, i] = psi[i] * RAD2DEG
    out[GAMMA, i] = gamma


@compiled
def adi_hsi(settings, gains, start, init, dt, has_forces, has_gyro, eps, a, substeps, i, s,
            accel, lags, gx, gy, out, valid):
    """ADI:HSI (9.2.1)-(9.2.9): the ILS and DME, the ball, the load factor, the turn needle
    and the attitude indicator (the 1942 gyro horizon, if chosen)."""
    x, y, ze = s[0][i], s[1][i], s[2][i]
    p, q, r = s[6][i], s[7][i], s[8][i]
    gs = settings[GS_DEG]
    d = x - settings[GS_X]
    out[DISTANCE_NM, i] = math.sqrt(d * d + y * y + ze * ze) / NM               # (9.2.2)
    # (9.2.4), (9.2.5) as receivers: the angles seen from the antennas (the report's ratios
    # z/(x - x_GS), y/(x_LC - x) are their small-angle forms, which grow without bound at the
    # antenna), valid inside the standard coverage (docs/report-gaps.md)
    to_gs, to_loc = settings[GS_X] - x, settings[LOC_X] - x
    elevation = RAD2DEG * math.atan2(-ze, maximum(to_gs, 1e-6))
    d_gs = elevation - gs                                                       # (9.2.4)
    d_loc = RAD2DEG * math.atan2(y, maximum(to_loc, 1e-6))                      # (9.2.5)
    gs_azimuth = RAD2DEG * math.atan2(abs(y), maximum(to_gs, 1e-6))
    valid[GS_VALID, i] = (to_gs > settings[GS_MIN] and to_gs < settings[RANGE]
                          and gs_azimuth <= settings[GS_AZIMUTH]
                          and elevation >= settings[GS_ELEVATION_LO]
                          and elevation <= settings[GS_ELEVATION_HI])
    valid[LOC_VALID, i] = (to_loc > 0.0 and to_loc < settings[RANGE]
                           and abs(d_loc) <= settings[LOC_AZIMUTH])
    full = settings[FULL_DOTS]
    out[GS_DOTS, i] = clamp(lag(lags, gains, L_BEAM, i, d_gs / 0.5, start), -full, full)  # (9.2.6)
    out[LOC_DOTS, i] = clamp(d_loc / 1.0, -full, full)                                    # (9.2.7)
    xcp = settings[X_CP]
    ax, ay, az, qd, rd = accel
    # (9.2.8), (9.2.9) at the cockpit X_C/P ahead of the CG: a = a_CG + w' x r + w x (w x r)
    # gives a_z - (Q' - P R) X_C/P; the report prints (Q' - R Q), a slip (docs/report-gaps.md)
    az_cp = az - (qd - p * r) * xcp
    ball = math.atan((ay + (rd + p * q) * xcp) / maximum(abs(az_cp), 1e-6))    # (9.2.8)
    # (9.2.9), sign turned so that level flight reads +1 g (the report's z is down)
    nz = -az_cp / G0
    out[BALL_ANGLE, i] = lag(lags, gains, L_BALL, i, ball, start)
    out[N_Z, i] = lag(lags, gains, L_NZ, i, nz, start)
    # the turn needle's rate gyro senses the body yaw rate R (ADI:HSI reads P, Q, R, QD, RD;
    # no Euler rate): R = Omega cos(phi) cos(theta) in a steady turn
    out[TURN_NEEDLE, i] = lag(lags, gains, L_NEEDLE, i, r, start)
    pitch, bank = s[10][i], s[9][i]
    if has_gyro:
        # the spin axis erects toward the apparent vertical: its lateral tilt from the
        # specific force in the turning horizontal frame, the turn rate couples x and y
        app_lat = bank + math.atan2(ay, maximum(-az, 1e-6))
        app_lon = math.atan2(ax, maximum(-az, 1e-6)) if has_forces else 0.0
        if init:
            gx[i], gy[i] = app_lat - bank, 0.0 + app_lon
        gx[i], gy[i] = advance(gx[i], gy[i], dt, substeps, app_lat, app_lon, s[12][i], eps, a)
        bank, pitch = bank - gx[i], pitch - gy[i]
    psi = s[11][i]
    out[GLIDE_SLOPE_DEG, i] = 0.0 + gs                                          # (9.2.3)
    out[GS_ERROR_DEG, i] = d_gs
    out[LOC_ERROR_DEG, i] = d_loc
    out[SIN_PSI, i] = math.sin(psi)
    out[COS_PSI, i] = math.cos(psi)
    out[ADI_PITCH_DEG, i] = lag(lags, gains, L_ADI, i, pitch, start) * RAD2DEG
    out[ADI_BANK_DEG, i] = bank * RAD2DEG


@compiled
def flow_ind(settings, gains, start, stall_on, i, z_e, zed, pressure, mach, alpha_ref,
             alpha_max, lags, out, valid, ias_digital):
    """FLOW:IND (§9.3): airspeed, climb rate, altitude, angle of attack against its maximum
    (the stall warning), sideslip and path angle, each through its lag."""
    ias = calibrated_airspeed(pressure[i], mach[i]) / KT
    ias_f = lag(lags, gains, L_IAS, i, ias, start)
    out[IAS_KT, i] = ias_f
    out[ROC_FT_MIN, i] = lag(lags, gains, L_ROC, i, -zed[i] / FT * 60.0, start)
    # ZO, UO (TRIM:SET's): in INIT the state is the trim point (X0, Y0, Z0, U0, W0), so the
    # altimeter's filter starts at -Z_E = -Z0 and the trim panel reads U0 as u
    alpha_ind = lag(lags, gains, L_ALPHA, i, alpha_ref[i], start)              # ALPR
    amax = lag(lags, gains, L_ALPHA_MAX, i, alpha_max[i], start)               # ALPMX, filtered
    valid[STALL_WARNING, i] = stall_on and alpha_ind >= amax - settings[STALL_MARGIN]
    ias_digital[i] = int(np.rint(ias_f))
    out[ALT_IND_FT, i] = lag(lags, gains, L_ALT, i, -z_e[i] / FT, start)
    out[ALPHA_IND_DEG, i] = alpha_ind
    out[ALPHA_MAX_IND_DEG, i] = amax
    # BET:DG: the sideslip at the CG (UNIT:CNV's BETA), as Table 3.1 says
    out[BETA_IND_DEG, i] = lag(lags, gains, L_BETA, i, out[BETA_DEG, i], start)
    out[GAMMA_IND_DEG, i] = lag(lags, gains, L_GAMMA, i, out[GAMMA, i] * RAD2DEG, start)


@compiled
def mean(level, i, first, end):
    """np.mean of level[i, first:end]: numpy's sum (from the first element) over the count."""
    total = level[i, first]
    for j in range(first + 1, end):
        total += level[i, j]
    return total / (end - first)


@compiled
def trim_ind(run, levers, n_e, i, u, u_rms, level, tire_force, ck, out, valid, lamps):
    """TRIM:IND (§9.4; Fig. 9.5's logic and F:LED are not in the text: docs/report-gaps.md):
    the power, surface and flap pointers, the gear lamps and the digital readout."""
    half = max(n_e // 2, 1)
    ground = False
    for j in range(3):                                          # GLMP:N, GLMP:L, GLMP:R
        lamps[i, j] = tire_force[i, j] > 0.0
        ground = ground or lamps[i, j]
    if levers:
        # INIT with the cockpit connected: the pointers show the cockpit's levers (DT:CP,
        # DE:CP, DF:CP, DH:CP), which the pilot brings to the trim before DRIVE
        lever = ck[0][i] / 100.0
        power_l = power_r = lever
        elv, stb, flp = ck[1][i], ck[2][i], ck[3][i]
    else:
        power_l = mean(level, i, 0, half)
        power_r = mean(level, i, n_e - half, n_e)
        elv, stb, flp = ck[4][i] * RAD2DEG, ck[5][i] * RAD2DEG, ck[6][i] * RAD2DEG
    # LED:AO, the trim panel's digital readout: the trim speed UO [kt] in INIT, the
    # turbulence's RMS sqrt(U:RMS) [m/s] in RUN
    if run:
        led = math.sqrt(maximum(u_rms[i], 0.0))
    else:
        led = u[i] / KT
    out[POWER_LEFT, i] = power_l
    out[POWER_RIGHT, i] = power_r
    out[ELEVATOR_DEG, i] = elv
    out[STABILIZER_DEG, i] = stb
    out[FLAP_DEG, i] = flp
    out[SPOILER_DEG, i] = ck[7][i]
    out[LED_AO, i] = 0.0 + led
    valid[GROUND, i] = ground


@compiled
def panel_analog(scales, panel, i, out, analog):
    """The normalised analog signals of the instrument panel; INSTSW = 0 cuts them off (§9)."""
    on = 1.0 if panel else 0.0
    for j in range(ANALOG_ROWS.size):
        analog[i, j] = clamp(out[ANALOG_ROWS[j], i] / scales[j], -1.0, 1.0) * on


@compiled
def imu(i, s, accel, orientation, rates, acceleration):
    """sensor_msgs/Imu for ecosystem tools: body rates and specific force at the CG."""
    phi, theta, psi = s[9][i], s[10][i], s[11][i]
    cr, sr = math.cos(phi / 2), math.sin(phi / 2)
    cp, sp = math.cos(theta / 2), math.sin(theta / 2)
    cy, sy = math.cos(psi / 2), math.sin(psi / 2)
    orientation[i, 0] = sr * cp * cy - cr * sp * sy
    orientation[i, 1] = cr * sp * cy + sr * cp * sy
    orientation[i, 2] = cr * cp * sy - sr * sp * cy
    orientation[i, 3] = cr * cp * cy + sr * sp * sy
    rates[i, 0], rates[i, 1], rates[i, 2] = s[6][i], s[7][i], s[8][i]
    acceleration[i, 0], acceleration[i, 1], acceleration[i, 2] = accel[0], accel[1], accel[2]


@kernel(F1, F1, F1, BOOL, BOOL, BOOL, BOOL, BOOL, BOOL, BOOL, BOOL, FLOAT, FLOAT, FLOAT, INT,
        INT, fields(len(STATE_FIELDS)), fields(len(AIR_FIELDS)), fields(len(FORCES_FIELDS)), F1,
        F2, F2, fields(len(COCKPIT_FIELDS)), F2, F1, F1, F2, B2, B2, I1, F2, F2, F2, F2)
def step(settings, gains, scales, start, init, run, levers, has_forces, stall_on, panel,
         has_gyro, dt, eps, a, substeps, n_e, s, air, forces, alpha_max, thrust_level,
         tire_force, ck, lags, gx, gy, out, valid, lamps, ias_digital, analog, orientation,
         rates, acceleration):
    """One frame of the instruments for every member: the filters (lags: LAGS x members) and
    the gyro horizon's tilts (gx, gy) updated in place, the outputs written (out: SIGNALS x
    members, valid: SWITCHES x members, analog: members x ANALOG, the IMU's members x 4, 3,
    3). start: the filters take their inputs (INIT, or the first frame); init: INIT (the
    gyro horizon erected); run: DRIVE = 1; levers: INIT with MASTER on."""
    for i in range(out.shape[1]):
        # the specific force and angular accelerations of frame k-1 (the airframe's forces,
        # lagged); before the first, 1 g along the body's vertical
        if has_forces:
            accel = (forces[0][i], forces[1][i], forces[2][i], forces[3][i], forces[4][i])
        else:
            accel = (0.0, 0.0, -G0 * s[13][i], 0.0, 0.0)
        unit_cnv(i, s[3], s[4], s[5], s[2], s[6], s[7], s[8], s[9], s[10], s[11], air[0],
                 air[1], air[2], air[3], out)
        adi_hsi(settings, gains, start, init, dt, has_forces, has_gyro, eps, a, substeps, i, s,
                accel, lags, gx, gy, out, valid)
        flow_ind(settings, gains, start, stall_on, i, s[2], s[5], air[4], air[5], air[6],
                 alpha_max, lags, out, valid, ias_digital)
        trim_ind(run, levers, n_e, i, s[14], air[7], thrust_level, tire_force, ck, out, valid,
                 lamps)
        panel_analog(scales, panel, i, out, analog)
        imu(i, s, accel, orientation, rates, acceleration)
