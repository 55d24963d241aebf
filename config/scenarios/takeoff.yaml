# Ground start on the runway, brakes released, take-off thrust, rotation at V_R, lift-off
# and climb-out (flaps 20, pilot connected, no autopilot).
name: takeoff
description: Ground start, take-off thrust, rotation at 62 kt, lift-off, climb-out
aircraft: qstol
dt: 0.02
duration_s: 40.0
initial:                       # TAS < 30 kt: a ground start at H:MIN (§4.9)
  tas_kt: 0.0
  x0_nm: 0.011                # CG 20 m past the threshold: every wheel on the runway
  y0_m: 0.0
  h0_ft: 0.0
  flap_deg: 20.0
flags: {MASTER: 1}
pilot:
  hold_trim: true
  inputs:
    throttle: [[0.0, 0.0], [2.0, 1.0], [40.0, 1.0]]
    flap_lever: [[0.0, 0.25], [40.0, 0.25]]
  rotate: {vr_kt: 62.0, pitch_deg: 10.0}      # pull toward 10 deg from V_R
runway: {length_m: 1500.0, half_width_m: 22.5}
checks:
  - {name: lifts off, metric: lifted_off, equals: true}
  - {name: climbs above 30 m, metric: max_height_m, min: 30.0}
  - {name: wings stay level, metric: max_abs_bank_deg, max: 10.0}
