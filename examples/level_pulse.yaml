# Level flight, an aileron pulse, SCAS engaged: what a wing leveler on autopilot/scas flies.
# Without a law the pulse leaves the aircraft banked 6.3 deg; the checks want it back level.
name: level_pulse
description: Trimmed level flight at 140 kt, an aileron pulse at 1 s, SCAS engaged
aircraft: qstol
dt: 0.02
duration_s: 8.0
initial: {tas_kt: 140.0, gamma_deg: 0.0, x0_nm: -10.0, h0_ft: 3000.0, flap_deg: 0.0}
flags: {MASTER: 0}
events:
  - {t: 0.0, engage: {scas: true}}
  - {t: 1.0, pulse: {kind: 10, amplitude: 5.0, width_s: 1.0}}    # aileron, deg
checks:
  - {name: bank held within 3 deg, metric: max_abs_bank_deg, max: 3.0}
