# level_pulse.yaml with the wing leveler as a scenario plug-in, by its import path (looked up
# beside this file). Run: fspk run examples/level_pulse_plugin.yaml
name: level_pulse_plugin
description: level_pulse with examples/wing_leveler.py as a plug-in
aircraft: qstol
dt: 0.02
duration_s: 8.0
initial: {tas_kt: 140.0, gamma_deg: 0.0, x0_nm: -10.0, h0_ft: 3000.0, flap_deg: 0.0}
flags: {MASTER: 0}
plugins:
  - {kind: "wing_leveler:WingLeveler", options: {k_phi: 6.0}}
events:
  - {t: 0.0, engage: {scas: true}}
  - {t: 1.0, pulse: {kind: 10, amplitude: 5.0, width_s: 1.0}}    # aileron, deg
checks:
  - {name: bank held within 3 deg, metric: max_abs_bank_deg, max: 3.0}
