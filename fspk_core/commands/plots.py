"""Time-history sheets of a run (PNG): longitudinal, lateral, engines, gear, instruments."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fspk_core.numerics.units import KT, RAD2DEG

LEG_NAMES = ("nose", "left main", "right main")


def _panel(ax, t, ys, labels, ylabel):
    for y, lab in zip(ys, labels):
        ax.plot(t, y, lw=1.0, label=lab)
    ax.set_ylabel(ylabel, fontsize=8)
    ax.grid(True, lw=0.3)
    ax.tick_params(labelsize=7)
    if len(labels) > 1 or labels[0]:
        ax.legend(fontsize=6, loc="best", ncol=min(len(labels), 4))


_DEG = RAD2DEG
# the plot sheets of a run: (file name, [(topic, its curves, their labels, y label)], title)
SHEETS = [
    ("longitudinal", [
        ("airframe/air", lambda s: [s["tas"] / KT, s["eas"] / KT], ["V_TAS", "V_EAS"], "speed [kt]"),
        ("airframe/air", lambda s: [s["alpha_ref_deg"]], [""], "alpha [deg]"),
        ("airframe/state", lambda s: [s["theta"] * _DEG], [""], "theta [deg]"),
        ("airframe/state", lambda s: [s["q"] * _DEG], [""], "q [deg/s]"),
        ("airframe/state", lambda s: [s["h"]], [""], "h [m]"),
        ("instruments/signals", lambda s: [s["gamma_deg"]], [""], "gamma [deg]"),
        ("cockpit/controls", lambda s: [s["elevator"] * _DEG, s["stabilizer"] * _DEG],
         ["delta_e", "delta_H"], "surface [deg]"),
        ("cockpit/controls", lambda s: [s["throttle_pct"], s["throttle_engine_pct"][:, 0]],
         ["throttle lever", "engine demand"], "throttle [%]"),
    ], "longitudinal"),
    ("lateral", [
        ("airframe/air", lambda s: [s["beta_ref_deg"]], [""], "beta [deg]"),
        ("airframe/state", lambda s: [s["phi"] * _DEG], [""], "phi [deg]"),
        ("airframe/state", lambda s: [s["psi"] * _DEG], [""], "psi [deg]"),
        ("airframe/state", lambda s: [s["p"] * _DEG, s["r"] * _DEG], ["p", "r"], "rate [deg/s]"),
        ("airframe/state", lambda s: [s["y_e"]], [""], "y_E [m]"),
        ("cockpit/controls", lambda s: [s["aileron"] * _DEG, s["rudder"] * _DEG],
         ["delta_a", "delta_r"], "surface [deg]"),
        ("cockpit/controls", lambda s: [s["spoiler_left"] * _DEG, s["spoiler_right"] * _DEG],
         ["left", "right"], "spoilers [deg]"),
    ], "lateral-directional"),
    ("engines", [
        ("engine/outputs", lambda s: list(s["thrust_level"].T), ["TH:1", "TH:2", "TH:3", "TH:4"],
         "thrust level [-]"),
        ("engine/outputs", lambda s: [s["c_j"], s["c_j_aeo"], s["c_j_left"], s["c_j_right"]],
         ["C_j", "C_jAEO", "C_jL", "C_jR"], "C_j [-]"),
        ("engine/outputs", lambda s: [s["k_ef"]], [""], "K_EF [-]"),
        ("engine/outputs", lambda s: [s["thrust"] / 1000.0], [""], "gross thrust [kN]"),
    ], "engines"),
    ("gear", [
        ("gear/loads", lambda s: list(s["oleo"].T), list(LEG_NAMES), "oleo stroke [m]"),
        ("gear/loads", lambda s: list(s["tire"].T), list(LEG_NAMES), "tire deflection [m]"),
        ("gear/loads", lambda s: list(s["tire_force"].T / 1000.0), list(LEG_NAMES),
         "reaction F_V [kN]"),
        ("gear/loads", lambda s: list(s["on_ground"].T.astype(float) + 0.02 * np.arange(3)[:, None]),
         list(LEG_NAMES), "on ground [0/1]"),
        ("cockpit/controls", lambda s: [s["brake_left"], s["brake_right"]], ["left", "right"],
         "brake C_B [-]"),
    ], "landing gear"),
    ("instruments", [
        ("instruments/signals", lambda s: [np.where(s["gs_valid"], s["gs_dots"], np.nan),
                                           np.where(s["loc_valid"], s["loc_dots"], np.nan)],
         ["glide slope (+ above)", "localizer (+ right)"],
         "deviation [dots] (gaps: flag, out of coverage)"),
        ("instruments/signals", lambda s: [s["n_z"]], [""], "N_z [g]"),
        ("instruments/signals", lambda s: [s["ias_kt"]], [""], "IAS [kt]"),
        ("instruments/signals", lambda s: [s["roc_ft_min"]], [""], "rate of climb [ft/min]"),
        ("instruments/signals", lambda s: [s["alpha_ind_deg"], s["alpha_max_ind_deg"]],
         ["alpha", "alpha_max"], "angle of attack [deg]"),
    ], "instruments"),
]
SHEET_NAMES = tuple(name for name, _, _ in SHEETS)      # the PNG files' names


def write_plots(series, events, out_dir: Path, title: str, dt: float, first_run_frame: int):
    """The run's sheets (SHEETS) as out_dir/NAME.png, time from the end of the trim, the
    events marked; returns their paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out_dir.mkdir(parents=True, exist_ok=True)
    marks = [((e["frame"] - first_run_frame) * dt, e["kind"].replace("_", " ") + " "
              + " ".join(f"{k}={v}" for k, v in e["detail"].items()
                         if k in ("engine", "fail", "kind", "names")))
             for e in events if e["kind"] != "reject" and e["frame"] >= first_run_frame]
    return [_sheet(plt, series, marks, out_dir / f"{name}.png", f"{title} — {sheet_title}",
                   rows, first_run_frame, dt) for name, rows, sheet_title in SHEETS]


def _sheet(plt, series, marks, path: Path, title: str, rows, first_run_frame: int, dt: float):
    fig, axes = plt.subplots(len(rows), 1, figsize=(8.27, 11.69), sharex=True)
    fig.suptitle(title, fontsize=10)
    for ax, (topic, ys, labels, ylabel) in zip(axes, rows):
        if topic not in series:
            ax.set_visible(False)
            continue
        _panel(ax, (series[topic]["frame"] - first_run_frame) * dt, ys(series[topic]), labels,
               ylabel)
        for tm, text in marks:
            ax.axvline(tm, color="red", lw=0.6, ls="--")
    for tm, text in marks:
        axes[0].annotate(text, (tm, 1.0), xycoords=("data", "axes fraction"),
                         fontsize=6, color="red", rotation=90, va="top", ha="right")
    axes[-1].set_xlabel("time from the end of the trim [s]", fontsize=8)
    # fixed margins: tight_layout drew every sheet a second time (a run's five sheets
    # 5.4 -> 2.5 s)
    fig.subplots_adjust(left=0.11, right=0.98, bottom=0.05, top=0.95, hspace=0.3)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
