"""コクピット信号処理部 (report §8) compiled: one frame of COCKPIT (Table 8.1, Fig. 8.1),
STABIL (Figs. 8.3, 8.4), CONNECTOR (§8.5, Tables 8.3 and 8.4) and SERVO (§8.3, Fig. 8.5)
for every member, in one call (fspk_cockpit.model holds the data, SWITCH's flags, PULSE's
command and the warnings, and calls it).

Each member is computed on its own, in the order of operations of the numpy model this
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. The flags are the cockpit's, one set for every member: the model reads them and hands
the kernel what each task does this frame (connected, fly-by-wire, the autopilot's channels
engaged, the trim and feel-trim motors' drive, PULSE's signals).
"""
from __future__ import annotations

import numba

import numpy as np

from fspk_core.numerics.compiled import (B1, B2, BOOL, F1, F2, FLOAT, clamp, compiled, fields,
                                         kernel, maximum)
from fspk_core.numerics.packed_tables import TABLE_ARRAYS, lookup1
from fspk_core.numerics.units import DEG

# the pilot's signals LAG:1 filters (COCKPIT's inputs but the brakes), in the rows of `filtered`
PILOT = ("column", "wheel", "pedal", "throttle", "fpc", "flap_lever", "speedbrake",
         "aileron_trim", "rudder_trim", "steering")
(COLUMN, WHEEL, PEDAL, THROTTLE, FPC, FLAP_LEVER, SPEEDBRAKE, AILERON_TRIM, RUDDER_TRIM,
 STEERING) = range(len(PILOT))
# the trim's fields CONNECTOR and STABIL read (airframe/trim), in the order `step` takes them
TRIM_FIELDS = ("throttle_pct", "elevator", "stabilizer", "flap", "spoiler")
TRIM_THROTTLE, TRIM_ELEVATOR, TRIM_STABILIZER, TRIM_FLAP, TRIM_SPOILER = range(len(TRIM_FIELDS))
# an autopilot's command channels (autopilot/scas, autopilot/dcs: Table 8.4)
CHANNELS = ("wheel_deg", "throttle_pct", "flap", "spoiler", "stabilizer", "elevator",
            "aileron", "rudder")
(AP_WHEEL, AP_THROTTLE, AP_FLAP, AP_SPOILER, AP_STABILIZER, AP_ELEVATOR, AP_AILERON,
 AP_RUDDER) = range(len(CHANNELS))
# PULSE's signals by kind, K:PLS - 1 (Table 8.2), the rows of `pulse`
PULSES = ("column", "wheel", "pedal", "throttle", "fpc", "speedbrake", "flap", "stabilizer",
          "elevator", "aileron", "rudder")
(P_COLUMN, P_WHEEL, P_PEDAL, P_THROTTLE, P_FPC, P_SPEEDBRAKE, P_FLAP, P_STABILIZER,
 P_ELEVATOR, P_AILERON, P_RUDDER) = range(len(PULSES))
# the inputs `step` takes after its flags, as the model picks them: the pilot's signals
# (PILOT) and brakes, the trim (TRIM_FIELDS), V_EAS, the SCAS's and the DCS's channels
INPUTS = ("pilot", "brake_left", "brake_right", "trim", "eas", "scas", "dcs")

# rows of `k`: the aircraft's constants by name, then the cockpit's own (cockpit.json),
# then each autopilot channel's limit (CHANNELS' order)
CONSTANTS = ("DC:MAX", "DC:MIN", "DC:DB", "DW:MAX", "DW:DB", "DP:MAX", "DP:MIN", "DP:DB",
             "DT:MAX", "DT:MIN", "DT:DB", "FP:MAX", "FP:MIN", "FP:DB", "DS:MAX", "DS:MIN",
             "DS:DB", "AT:MAX", "AT:DB", "RT:MAX", "RT:DB", "R:FLP", "DH:MAX", "DH:MIN")
(DC_MAX, DC_MIN, DC_DB, DW_MAX, DW_DB, DP_MAX, DP_MIN, DP_DB, DT_MAX, DT_MIN, DT_DB, FP_MAX,
 FP_MIN, FP_DB, DS_MAX, DS_MIN, DS_DB, AT_MAX, AT_DB, RT_MAX, RT_DB, R_FLP, DH_MAX,
 DH_MIN) = range(len(CONSTANTS))
STEER_MAX, BRAKE_MAX, TRIM_RATE, FEEL_RATE = range(len(CONSTANTS), len(CONSTANTS) + 4)
CHANNEL_LIMIT = len(CONSTANTS) + 4
K_ROWS = CHANNEL_LIMIT + len(CHANNELS)

# the servos' surfaces (TASK SERVO), the rows of `positions`; `servo`'s columns
SURFACES = ("flap", "spoiler_left", "spoiler_right", "elevator", "aileron", "rudder")
S_FLAP, S_SPOILER_LEFT, S_SPOILER_RIGHT, S_ELEVATOR, S_AILERON, S_RUDDER = range(len(SURFACES))
RATE, LOW, HIGH = range(3)
# tables of the pack
DE_GR, DA_GR, DR_GR, FLAP_TABLE, SPOILER_MIX = range(5)

# rows of `out`, one value a member each (cockpit/controls' float fields): the servos'
# positions first (SURFACES' order)
OUTPUTS = SURFACES + (
    "stabilizer", "throttle_pct", "fpc_deg", "speedbrake_deg", "steering", "brake_left",
    "brake_right", "column_deg", "wheel_deg", "pedal_cm", "elevator_gear", "aileron_gear",
    "rudder_gear", "column_cp_deg", "wheel_cp_deg", "pedal_cp_cm", "throttle_cp_pct",
    "elevator_cp_deg", "autopilot_flap", "autopilot_spoiler", "feel_trim_deg", "flap_cp_deg",
    "speedbrake_cp_deg", "stabilizer_cp_deg")
(O_FLAP, O_SPOILER_LEFT, O_SPOILER_RIGHT, O_ELEVATOR, O_AILERON, O_RUDDER, O_STABILIZER,
 O_THROTTLE, O_FPC, O_SPEEDBRAKE, O_STEERING, O_BRAKE_LEFT, O_BRAKE_RIGHT, O_COLUMN, O_WHEEL,
 O_PEDAL, O_GEAR_E, O_GEAR_A, O_GEAR_R, O_COLUMN_CP, O_WHEEL_CP, O_PEDAL_CP, O_THROTTLE_CP,
 O_ELEVATOR_CP, O_AP_FLAP, O_AP_SPOILER, O_FEEL, O_FLAP_CP, O_SPEEDBRAKE_CP,
 O_STABILIZER_CP) = range(len(OUTPUTS))
ENGINES = 4                     # throttle_engine_pct: THRLV to each engine's delta_th_i
# rows of `lamps`: the trim-set lamps (§8.5 (vi))
LAMP_T, LAMP_E, LAMP_H = range(3)
LAMP_THROTTLE_PCT, LAMP_ELEVATOR, LAMP_STABILIZER = 2.0, 0.5 * DEG, 0.2 * DEG  # (§8.5 (vi))
# the rows of `clamped`: the autopilot's sources
SCAS_SOURCE, DCS_SOURCE = range(2)

N_PILOT, N_CHANNELS, N_SURFACES = len(PILOT), len(CHANNELS), len(SURFACES)
# COCKPIT's signals of a member: PILOT's rows, then the brakes
BRAKE_L, BRAKE_R = N_PILOT, N_PILOT + 1
N_SIGNALS = N_PILOT + 2
# CONNECTOR's commands of a member: SURFACES' rows, then the stabilizer
STABILIZER_CMD = N_SURFACES
N_COMMANDS = N_SURFACES + 1

I1 = numba.int64[::1]           # the lamp word of each member


@compiled
def sign(x):
    """np.sign's value: -1.0, 1.0, +0.0 for either zero, NaN for NaN."""
    if x > 0.0:
        return 1.0
    if x < 0.0:
        return -1.0
    return 0.0 if x == 0.0 else x


@compiled
def dband(x, db):
    """DBND: the dead band db about zero."""
    return sign(x) * maximum(abs(x) - db, 0.0)


@compiled
def two_sided(x, hi, lo):
    """A signal of -1..1 to a lever's travel: x hi forward of neutral, -x lo aft."""
    return x * hi if x >= 0.0 else -x * lo


@compiled
def cockpit(k, tables, i, init, start, dt, gain, pilot, brake_left, brake_right, eas,
            filtered, flap_cmd, sig, gears):
    """TASK COCKPIT (Table 8.1, Fig. 8.1) of member i: the 12 pilot signals to physical
    units (sig: PILOT's rows, the flap lever's the flap command; then the brakes), the
    flap command (updated), the gear ratios (gears: E, A, R)."""
    for j in range(N_PILOT):
        raw = clamp(pilot[j][i], -1.0, 1.0)
        # LAG:1 noise filter, gain 1 - exp(-dt / tau)
        filtered[j, i] = raw if init else filtered[j, i] + gain * (raw - filtered[j, i])
    f = filtered
    sig[COLUMN] = dband(two_sided(f[COLUMN, i], k[DC_MAX], k[DC_MIN]), k[DC_DB])
    sig[WHEEL] = dband(f[WHEEL, i] * k[DW_MAX], k[DW_DB])
    sig[PEDAL] = dband(two_sided(f[PEDAL, i], k[DP_MAX], k[DP_MIN]), k[DP_DB])
    sig[THROTTLE] = dband(k[DT_MIN] + clamp(f[THROTTLE, i], 0.0, 1.0) * (k[DT_MAX] - k[DT_MIN])
                          - k[DT_MIN], k[DT_DB]) + k[DT_MIN]
    sig[FPC] = dband(two_sided(f[FPC, i], k[FP_MAX], k[FP_MIN]), k[FP_DB])
    sig[SPEEDBRAKE] = dband(clamp(f[SPEEDBRAKE, i], 0.0, 1.0) * k[DS_MAX], k[DS_DB])
    sig[AILERON_TRIM] = dband(f[AILERON_TRIM, i] * k[AT_MAX], k[AT_DB])
    sig[RUDDER_TRIM] = dband(f[RUDDER_TRIM, i] * k[RT_MAX], k[RT_DB])
    sig[STEERING] = f[STEERING, i] * k[STEER_MAX]
    sig[BRAKE_L] = (1.0 if brake_left[i] else 0.0) * k[BRAKE_MAX]
    sig[BRAKE_R] = (1.0 if brake_right[i] else 0.0) * k[BRAKE_MAX]
    sig[COLUMN] = clamp(sig[COLUMN], k[DC_MIN], k[DC_MAX])                  # LIMIT
    sig[PEDAL] = clamp(sig[PEDAL], k[DP_MIN], k[DP_MAX])
    index, bp, values, scales = tables
    flap_target = lookup1(index, bp, values, scales, FLAP_TABLE,            # F:USBCP
                          clamp(f[FLAP_LEVER, i], 0.0, 1.0))
    if start:
        flap_cmd[i] = flap_target
    else:                                                   # R:FLP flap setting rate
        step = k[R_FLP] * dt
        flap_cmd[i] = flap_cmd[i] + clamp(flap_target - flap_cmd[i], -step, step)
    sig[FLAP_LEVER] = flap_cmd[i]
    # F:DEGR, F:DAGR, F:DRGR: the gear ratios as functions of V_EAS
    gears[0] = lookup1(index, bp, values, scales, DE_GR, eas[i])
    gears[1] = lookup1(index, bp, values, scales, DA_GR, eas[i])
    gears[2] = lookup1(index, bp, values, scales, DR_GR, eas[i])


@compiled
def stabil(k, i, start, connected, dt, bep, feel_drive, trim, gear_e, stab, feel):
    """TASK STABIL of member i. The stabilizer drive (Fig. 8.4, not in the text): from
    the trim, the trim motor moves it at TRIM_RATE while BEPUP or BEPDN is on and the
    cockpit is connected (MASTER = 1; cut off, Table 8.3 gives it the trim and the pulse
    only), within DH:MIN..DH:MAX; bep: BEPDN - BEPUP (trailing edge up = leading edge
    down). The feel-trim motor (Fig. 8.3, not in the text; docs/report-gaps.md): it sets
    the column's neutral, the column position the elevator follows with no force. In INIT
    it is set where the column gives the trim elevator through the gear ratio
    (-DE:TRM / DE:GR); in RUN it moves at FEEL_TRIM_RATE the way the motor drives it
    (feel_drive: +1 FELUP, neutral aft (column +) = nose up; -1 FELDN; 0 still), within
    DC:MIN..DC:MAX."""
    if start or not connected:
        stab[i] = trim[TRIM_STABILIZER][i]
    else:
        rate = k[TRIM_RATE] * bep
        stab[i] = clamp(stab[i] + rate * dt, k[DH_MIN], k[DH_MAX])
    target = -trim[TRIM_ELEVATOR][i] / maximum(gear_e, 1e-6)
    if start:
        feel[i] = clamp(target, k[DC_MIN], k[DC_MAX])
    elif feel_drive != 0.0:
        feel[i] = clamp(feel[i] + feel_drive * k[FEEL_RATE] * dt, k[DC_MIN], k[DC_MAX])


@compiled
def channels(k, i, scas_on, dcs_on, scas, dcs, ap, clamped):
    """CONNECTOR (iii) of member i: the SCAS's and the DCS's commands (Table 8.4) summed
    when engaged, each channel clamped to what the surface or lever can do (clamped: by
    source and channel, whether any member's was)."""
    for c in range(N_CHANNELS):
        ap[c] = 0.0
        limit = k[CHANNEL_LIMIT + c]
        if scas_on:
            ap[c] = ap[c] + _limited(scas[c][i], limit, clamped, SCAS_SOURCE, c)
        if dcs_on:
            ap[c] = ap[c] + _limited(dcs[c][i], limit, clamped, DCS_SOURCE, c)


@compiled
def _limited(v, limit, clamped, source, c):
    """A source's command on channel c within +-limit, noting in clamped when it was not."""
    out = clamp(v, -limit, limit)
    if out != v:
        clamped[source, c] = True
    return out


# (over 60 lines: one task of the report, Tables 8.3 and 8.4 in their order)
@compiled
def connector(k, tables, i, connected, fbw, pulse, trim, sig, gears, ap, stab, feel, hp,
              levers, cmd):
    """TASK CONNECTOR (§8.5) of member i: levers from the pilot (connected) or from trim,
    pulse and zero signals (cut off, Table 8.3); surfaces from the levers through the gear
    ratios, plus SCAS and DCS (Table 8.4, ap) when engaged. hp: the levers the pilot's side
    gives (sig's rows); levers: column, wheel, pedal, throttle, fpc, speedbrake after the
    input limits; cmd: the surfaces' commands (SURFACES' rows, then the stabilizer)."""
    n_sig = N_SIGNALS
    if connected:
        for j in range(n_sig):
            hp[j] = sig[j]
    else:                                  # (i) cut off (Table 8.3)
        for j in range(n_sig):
            hp[j] = 0.0
        hp[THROTTLE] = trim[TRIM_THROTTLE][i] + 0.0
        hp[SPEEDBRAKE] = trim[TRIM_SPOILER][i] + 0.0
        hp[FLAP_LEVER] = trim[TRIM_FLAP][i] + 0.0
    # (iv) input limits on the six levers
    column = clamp(hp[COLUMN] + pulse[P_COLUMN], k[DC_MIN], k[DC_MAX])
    wheel = clamp(hp[WHEEL] + pulse[P_WHEEL] + ap[AP_WHEEL] * DEG, -k[DW_MAX], k[DW_MAX])
    pedal = clamp(hp[PEDAL] + pulse[P_PEDAL], k[DP_MIN], k[DP_MAX])
    throttle = clamp(hp[THROTTLE] + pulse[P_THROTTLE] + ap[AP_THROTTLE], k[DT_MIN], k[DT_MAX])
    fpc = clamp(hp[FPC] + pulse[P_FPC], k[FP_MIN], k[FP_MAX])
    speedbrake = clamp(hp[SPEEDBRAKE] + pulse[P_SPEEDBRAKE] + ap[AP_SPOILER], k[DS_MIN],
                       k[DS_MAX])
    gr_e, gr_a, gr_r = gears[0], gears[1], gears[2]
    # column aft (+) pitches up: elevator trailing edge up, delta_e negative. Connected,
    # the elevator follows the column about the feel-trim neutral; cut off, the trim
    # (Table 8.3). (ii) fly-by-wire zeroes the deflections the pilot's column, wheel and
    # pedal (and trim wheels) give; the levers themselves, and the wheel's roll-spoiler
    # mixing, stay
    pilot_e = -gr_e * hp[COLUMN]
    pilot_a = gr_a * hp[WHEEL] + hp[AILERON_TRIM]
    pilot_r = -(gr_r * hp[PEDAL] + hp[RUDDER_TRIM])
    if fbw:
        pilot_e, pilot_a, pilot_r = 0.0, 0.0, 0.0
    neutral = -gr_e * feel[i] if connected else trim[TRIM_ELEVATOR][i] + 0.0
    index, bp, values, scales = tables
    cmd[S_FLAP] = hp[FLAP_LEVER] + pulse[P_FLAP] + ap[AP_FLAP]
    cmd[STABILIZER_CMD] = clamp(stab[i] + pulse[P_STABILIZER] + ap[AP_STABILIZER], k[DH_MIN],
                               k[DH_MAX])
    cmd[S_ELEVATOR] = (neutral + pilot_e - gr_e * (column - hp[COLUMN]) + pulse[P_ELEVATOR]
                       + ap[AP_ELEVATOR])
    cmd[S_AILERON] = pilot_a + gr_a * (wheel - hp[WHEEL]) + pulse[P_AILERON] + ap[AP_AILERON]
    cmd[S_RUDDER] = pilot_r - gr_r * (pedal - hp[PEDAL]) + pulse[P_RUDDER] + ap[AP_RUDDER]
    cmd[S_SPOILER_LEFT] = speedbrake + lookup1(index, bp, values, scales,    # (v) F:SPMITX
                                               SPOILER_MIX, maximum(-wheel, 0.0))
    cmd[S_SPOILER_RIGHT] = speedbrake + lookup1(index, bp, values, scales, SPOILER_MIX,
                                                maximum(wheel, 0.0))
    levers[0], levers[1], levers[2] = column, wheel, pedal
    levers[3], levers[4], levers[5] = throttle, fpc, speedbrake


@compiled
def servo(servos, i, start, dt, cmd, positions):
    """TASK SERVO (§8.3, Fig. 8.5) of member i: delta_1 = delta - rate dt,
    delta_2 = delta + rate dt, then the position limits."""
    for s in range(N_SURFACES):
        rate, lo, hi = servos[s, RATE], servos[s, LOW], servos[s, HIGH]
        if start:
            positions[s, i] = clamp(cmd[s], lo, hi)
        else:
            prev = positions[s, i]
            d1, d2 = prev - rate * dt, prev + rate * dt
            positions[s, i] = clamp(clamp(cmd[s], d1, d2), lo, hi)


@compiled
def controls(i, sig, hp, gears, ap, levers, cmd, positions, stab, feel, out, engines):
    """Member i's cockpit/controls (OUTPUTS' rows of out; engines: THRLV to each engine):
    the servos' positions, the stabilizer's command, the levers, the pilot's processed
    signals (..._cp) and the gear ratios, in the message's units."""
    gr_e = gears[0]
    column, wheel, pedal = levers[0], levers[1], levers[2]
    throttle, fpc, speedbrake = levers[3], levers[4], levers[5]
    for s in range(N_SURFACES):
        out[O_FLAP + s, i] = positions[s, i]
    out[O_STABILIZER, i] = cmd[STABILIZER_CMD]
    # ENGINE reads THRLV alone: the FPC lever (FPCLV) is an output for a control law
    out[O_THROTTLE, i] = throttle
    for e in range(ENGINES):
        engines[i, e] = throttle
    out[O_FPC, i] = fpc / DEG
    out[O_SPEEDBRAKE, i] = speedbrake / DEG
    out[O_STEERING, i] = hp[STEERING]
    out[O_BRAKE_LEFT, i] = hp[BRAKE_L]
    out[O_BRAKE_RIGHT, i] = hp[BRAKE_R]
    out[O_COLUMN, i] = column / DEG
    out[O_WHEEL, i] = wheel / DEG
    out[O_PEDAL, i] = pedal
    out[O_GEAR_E, i] = gr_e
    out[O_GEAR_A, i] = gears[1]
    out[O_GEAR_R, i] = gears[2]
    out[O_COLUMN_CP, i] = sig[COLUMN] / DEG
    out[O_WHEEL_CP, i] = sig[WHEEL] / DEG
    out[O_PEDAL_CP, i] = sig[PEDAL]
    out[O_THROTTLE_CP, i] = sig[THROTTLE]
    out[O_ELEVATOR_CP, i] = -gr_e * sig[COLUMN] / DEG
    out[O_AP_FLAP, i] = ap[AP_FLAP]
    out[O_AP_SPOILER, i] = ap[AP_SPOILER]
    out[O_FEEL, i] = feel[i] / DEG
    out[O_FLAP_CP, i] = sig[FLAP_LEVER] / DEG
    out[O_SPEEDBRAKE_CP, i] = sig[SPEEDBRAKE] / DEG
    out[O_STABILIZER_CP, i] = stab[i] / DEG


@compiled
def trim_lamps(i, scas_engaged, trim, levers, cmd, lamps, lamp_a):
    """CONNECTOR (vi) of member i: the trim-set lamps LAMP:T, LAMP:E, LAMP:H (the
    throttle, the elevator's and the stabilizer's commands away from the trim), and LAMP:A:
    LAMP:T, LAMP:H, LAMP:E (bits 0-2) and SCASOFF (bit 3), SWITCH's lamp inputs of Table
    3.1 (the bit map of Fig. 8.7 is not in the text)."""
    t = abs(levers[3] - trim[TRIM_THROTTLE][i]) > LAMP_THROTTLE_PCT
    e = abs(cmd[S_ELEVATOR] - trim[TRIM_ELEVATOR][i]) > LAMP_ELEVATOR
    h = abs(cmd[STABILIZER_CMD] - trim[TRIM_STABILIZER][i]) > LAMP_STABILIZER
    lamps[LAMP_T, i], lamps[LAMP_E, i], lamps[LAMP_H, i] = t, e, h
    lamp_a[i] = int(t) | int(h) << 1 | int(e) << 2 | int(not scas_engaged) << 3


@kernel(F1, F2, *TABLE_ARRAYS, BOOL, BOOL, FLOAT, FLOAT, BOOL, BOOL, BOOL, BOOL, BOOL, FLOAT,
        FLOAT, F1, fields(N_PILOT), B1, B1, fields(len(TRIM_FIELDS)), F1,
        fields(N_CHANNELS), fields(N_CHANNELS), F2, F1, F1, F1, F2, F2, F2, B2, I1, B2)
def step(k, servos, index, bp, values, scales, init, start, dt, gain, connected, fbw,
         scas_engaged, scas_on, dcs_on, bep, feel_drive, pulse, pilot, brake_left, brake_right,
         trim, eas, scas, dcs, filtered, flap_cmd, stab, feel, positions, out, engines, lamps,
         lamp_a, clamped):
    """One frame of the cockpit for every member: the state (filtered, flap_cmd, stab,
    feel, positions) updated in place, the outputs written (out: OUTPUTS' rows, engines:
    THRLV to each engine, lamps: LAMP:T, LAMP:E, LAMP:H, lamp_a: LAMP:A); returns how many
    of the autopilot's channels were clamped (clamped: by source and channel).
    init: INIT this frame; start: the state set as INIT does (INIT, or the first frame)."""
    tables = (index, bp, values, scales)
    sig = np.empty(N_SIGNALS)
    hp = np.empty(N_SIGNALS)
    gears = np.empty(3)
    ap = np.empty(N_CHANNELS)
    levers = np.empty(6)
    cmd = np.empty(N_COMMANDS)
    for s in range(2):
        for c in range(N_CHANNELS):
            clamped[s, c] = False
    for i in range(flap_cmd.shape[0]):
        cockpit(k, tables, i, init, start, dt, gain, pilot, brake_left, brake_right, eas,
                filtered, flap_cmd, sig, gears)
        stabil(k, i, start, connected, dt, bep, feel_drive, trim, gears[0], stab, feel)
        channels(k, i, scas_on, dcs_on, scas, dcs, ap, clamped)
        connector(k, tables, i, connected, fbw, pulse, trim, sig, gears, ap, stab, feel, hp,
                  levers, cmd)
        servo(servos, i, start, dt, cmd, positions)
        controls(i, sig, hp, gears, ap, levers, cmd, positions, stab, feel, out, engines)
        trim_lamps(i, scas_engaged, trim, levers, cmd, lamps, lamp_a)
    count = 0
    for s in range(2):
        for c in range(N_CHANNELS):
            count += clamped[s, c]
    return count
