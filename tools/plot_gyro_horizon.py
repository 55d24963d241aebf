"""The docs' figure: indicated vs true bank of the 1942 gyro-horizon model through a turn
entry (mu' = c t until 30 deg of bank, constant angle of attack) and the steady turn after.

    .venv/bin/python tools/plot_gyro_horizon.py     # writes docs/img/gyro_horizon.png
"""
from pathlib import Path

import numpy as np

from fspk_core.numerics.units import G0 as G, KMH
from fspk_instruments.gyro_horizon import A_DEFAULT, EPS_DEFAULT, rk4_step

OUT = Path(__file__).resolve().parent.parent / "docs" / "img" / "gyro_horizon.png"


def main(c=0.04, v_kmh=300.0, bank_deg=30.0, t_end=120.0, dt=0.01):
    v = v_kmh * KMH
    beta = v * c / G
    t_full = np.radians(bank_deg) / beta
    ts, true, ind, err = [], [], [], []
    x = y = 0.0
    for k in range(int(t_end / dt)):
        t = k * dt
        theta = min(beta * t, np.radians(bank_deg))
        mu_dot = c * t if t < t_full else G * np.tan(theta) / v
        x, y = rk4_step(x, y, dt, (theta,) * 3, 0.0, (mu_dot,) * 3, EPS_DEFAULT, A_DEFAULT)
        ts.append(t)
        true.append(np.degrees(theta))
        ind.append(np.degrees(theta - x))
        err.append(np.degrees(np.hypot(x, y)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    a.plot(ts, true, label="true bank")
    a.plot(ts, ind, label="indicated bank (gyro horizon)")
    a.set_ylabel("bank [deg]")
    a.legend(fontsize=8)
    a.grid(lw=0.3)
    b.plot(ts, err)
    b.set_ylabel("error sqrt(x^2+y^2) [deg]")
    b.set_xlabel(f"time from the turn entry [s] (c = {c} rad/s^2, {v_kmh:g} km/h)")
    b.grid(lw=0.3)
    fig.suptitle("Sperry air-driven gyro horizon: turn entry and steady turn (1942 model)",
                 fontsize=9)
    fig.tight_layout()
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=90)
    print(OUT)


if __name__ == "__main__":
    main()
