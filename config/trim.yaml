# TASK TRIM:SET feedback gains (report §4.9; Fig. 4.7, the trim flow chart, is not in the
# text). Each INIT frame moves the trim variables against the residuals of the frame before
# (docs/report-gaps.md, "trim feedback law"):
#   W0   += K_wO * a_zw / g        (normal acceleration in wind axes; alpha = atan(W0/U0))
#   d_th -= K_dT * a_xw / g        (a_xw / g is the flight-path-angle error in rad)
#   d_e  += K_cm * C_m residual    (C_m = q_dot Iy / (q S c); delta_H when T:MODE = 1)
K_wO: 6.0          # m/s per g
K_dT: 100.0        # % per rad
K_cm: 15.0         # deg per unit C_m
# converged when, for `settle_frames` frames in a row, |a_xw|, |a_zw| < tol_acc and
# |q_dot| < tol_qdot
tol_acc: 2.0e-4    # m/s^2
tol_qdot: 2.0e-5   # rad/s^2
settle_frames: 10
alpha_limits_deg: [-10.0, 30.0]
# A ground start (TAS below 30 kt) is trimmed too: its CG height and attitude move until the
# gear carries the weight and no pitching moment is left (the report sets U0 and puts the
# aircraft at H:MIN; that height is only a start, where the gear carried 1.045 W):
#   Z0    += K_zg * w_dot       (accelerating down: too little gear force, lower it)
#   THETA0 += K_thg * q_dot     (nose-up acceleration: the nose wheel presses too hard)
K_zg: 0.01         # s^2  (about mass / total gear stiffness, under-relaxed)
K_thg: 0.01        # s^2  (about I_y / rotational gear stiffness, under-relaxed)
# With fixed-point emulation the residuals cannot go below the pool's resolution (X, Z are
# words of 8 and 32 kgf, C_m of 2^-13): the tolerances become
fixed_point_tol_acc: 5.0e-3   # m/s^2
fixed_point_tol_qdot: 2.0e-4  # rad/s^2
