# The report's check computation (§1, feature 6): cockpit cut off (MASTER = 0), trimmed in
# level flight, elevator, aileron and rudder pulses from TASK PULSE; responses plotted.
name: checkout_pulses
description: Cockpit cut off, trimmed level flight, elevator / aileron / rudder pulses
aircraft: qstol
dt: 0.02
duration_s: 30.0
initial:
  tas_kt: 140.0
  gamma_deg: 0.0
  x0_nm: -10.0
  h0_ft: 3000.0
  flap_deg: 0.0
flags: {MASTER: 0}
events:
  - {t: 2.0, pulse: {kind: 9, amplitude: 2.0, width_s: 1.0}}     # elevator, deg
  - {t: 12.0, pulse: {kind: 10, amplitude: 5.0, width_s: 1.0}}   # aileron, deg
  - {t: 21.0, pulse: {kind: 11, amplitude: 5.0, width_s: 1.0}}   # rudder, deg
checks:
  - {name: stays airborne, metric: min_height_m, min: 700.0}
  - {name: bank stays moderate, metric: max_abs_bank_deg, max: 45.0}
  - {name: pitch rate responds, metric: max_abs_pitch_rate_deg_s, min: 0.5}
