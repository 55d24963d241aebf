# 計器信号発生部 settings where the report is silent (docs/report-gaps.md).
# Beam transmitters (runway frame, m): (9.2.4) puts the glide-slope origin at the threshold
# and (9.2.5) the localizer 3652 m beyond it.
glide_slope_x_m: 0.0
localizer_x_m: 3652.0
glide_slope_deg: 6.0          # (9.2.3) selectable: 2.5, 6.0, 10.0
# receiver coverage (ICAO Annex 10's ILS sectors) and needle full scale
coverage:
  range_nm: 10.0              # both beams
  gs_azimuth_deg: 8.0         # glide slope: +-8 deg either side of the course
  gs_elevation: [0.45, 1.75]  # ... between 0.45 and 1.75 of the path angle
  gs_min_m: 30.0              # in front of the antenna (behind it there is no beam)
  loc_azimuth_deg: 35.0       # localizer: +-35 deg of the course, in front of the antenna
  full_scale_dots: 2.5        # the needles peg here
# first-order filter time constants [s] (Fig. 9.1 / 9.3: values not in the text)
tau:
  ball: 0.6                   # the inclinometer's liquid (9.2 text)
  n_z: 0.05
  turn_needle: 0.3
  adi: 0.05
  beam: 0.1
  ias: 0.1
  roc: 1.5                    # static-pressure lag of the rate-of-climb indicator
  alt: 0.1
  alpha: 0.1
  alpha_max: 0.1             # AMX:IN (all seven FLOW:IND signals are filtered, §9.3)
  beta: 0.1
  gamma: 0.1
stall_margin_deg: 1.0         # stall warning at alpha_max - margin (STALL flag on)
gyro_horizon: false           # ADI from the 1942 gyro-horizon model (fspk_instruments)
# normalised analog outputs (Figs. 9.2, 9.4, 9.5 not in the text): value / full scale,
# clipped to +-1 (a +-10 V instrument drive)
full_scale:
  THEADI: 90.0                # deg
  PHIADI: 90.0                # deg
  DEV:GS: 2.5                 # dots
  DEV:LC: 2.5                 # dots
  DME:AO: 20.0                # n.m.
  BALLIN: 0.35                # rad
  NEEDLE: 0.1                 # rad/s
  NZ:AO: 4.0                  # g
  IAS:IN: 200.0               # kt
  ROC:IN: 4000.0              # ft/min
  ALT:IN: 10000.0             # ft
  ALP:IN: 40.0                # deg
  AMX:IN: 40.0                # deg
  BET:IN: 30.0                # deg
  GAM:IN: 30.0                # deg
  PWR:LH: 1.0
  PWR:RH: 1.0
  ELV:AO: 25.0                # deg
  STB:AO: 10.0                # deg
  USB:AO: 80.0                # deg
  SPB:AO: 60.0                # deg
  LED:AO: 200.0               # kt (INIT) or m/s (RUN): the readout's range
