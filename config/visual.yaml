# 模擬視界信号発生部 settings where the report is silent (docs/report-gaps.md).
tau_s: 0.5                     # (§10.1) every filter but pitch
# Fig. 10.1 (pitch filter time constant vs V_EAS) is not in the text: long at taxi speeds to
# hide the gear's small oscillations, the common 0.5 s from 40 kt up
pitch_tau:
  eas_kt: [0.0, 20.0, 40.0, 400.0]
  tau_s: [2.0, 1.0, 0.5, 0.5]
# Fig. 10.2 camera-drive scaling is not in the text: value / full scale, clipped to +-1
full_scale: {x: 20000.0, y: 2000.0, z: 2000.0, theta: 90.0, phi: 90.0, psi: 180.0}  # m, deg
