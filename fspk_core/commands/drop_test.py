"""`fspk drop-test`: a certification-style free drop of the aircraft onto its gear.

FAR 25.723's idea: the aircraft falls at a given sink rate with a lift equal to its weight, so
the gear alone absorbs the vertical energy. The drop flies the graph's own airframe and gear
models through the in-process core loop; a rig model stands in for the sections a drop does
not need: zero aerodynamic coefficients, neutral controls, and the lift as a force through the
CG that enters TASK FORCE (4.8.1), (4.8.3) on the engine's X_T, Z_T (the airframe's equations
are unchanged). Metrics per sink rate are defined in docs/gear.md.
"""
from __future__ import annotations

import numpy as np

from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.data.aircraft import Constants, load_constants
from fspk_core.numerics.units import DEG, G0
from fspk_core.runtime.core import CoreLoop

CLEARANCE_M = 0.02     # the lowest wheel's height when the drop starts
DURATION_S = 3.0       # long enough for the first bounce and its return


class DropRig(SectionModel):
    """Lift = weight through the CG; no aerodynamics; controls neutral, brakes off."""
    name = "drop_rig"
    inputs = (InputSpec("state", "airframe/state", 0),)
    outputs = ("aero/coefficients", "engine/outputs", "cockpit/controls")

    def __init__(self, weight_n: float, n: int = 1):
        self.weight, self.n = weight_n, n

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        s = inputs["state"]
        zero = np.zeros(self.n)
        # an earth-vertical force -W (up) in body axes: -W (n1, n2, n3); wings are level
        lift = {"x_t": -self.weight * s["n1"], "z_t": -self.weight * s["n3"]}
        return {"aero/coefficients": {}, "engine/outputs": lift,
                "cockpit/controls": {"steering": zero, "brake_left": zero, "brake_right": zero}}


def drop(constants: Constants, sink_m_s: float, pitch_deg: float = 0.0, dt: float = 0.02,
         duration_s: float = DURATION_S) -> dict:
    """One drop; the row of docs/gear.md's table."""
    from fspk_airframe.trim import InitialValues
    from fspk_core.assembly.sections import build
    from fspk_gear.model import LEGS
    c = constants
    airframe = build("airframe", c, {"initial": InitialValues(tas_kt=0.0)})
    gear = build("gear", c)
    loop = CoreLoop([airframe, gear, DropRig(c["MASS"] * G0)], dt=dt)
    theta = pitch_deg * DEG
    lowest = gear.lz * np.cos(theta) - gear.lx * np.sin(theta)       # wheel depth below CG
    h0 = float(np.max(lowest)) + CLEARANCE_M
    z = np.zeros(1)
    airframe.set_state(dict(u=-sink_m_s * np.sin(theta) + z, v=z.copy(),
                          w=sink_m_s * np.cos(theta) + z, p=z.copy(), q=z.copy(), r=z.copy(),
                          phi=z.copy(), theta=theta + z, psi=z.copy(), x_e=z.copy(),
                          y_e=z.copy(), z_e=-h0 + z))
    weight = c["MASS"] * G0
    peak_leg = np.zeros(3)
    stroke = np.zeros(3)
    tire = np.zeros(3)
    peak_n, v_up, touched = 0.0, 0.0, False
    for _ in range(int(round(duration_s / dt))):
        k = loop.frame()
        g = loop.get("gear/loads", k)
        st = loop.get("airframe/state", k)
        up = -g["rz"][0]                                   # earth-vertical reaction, up > 0
        peak_leg = np.maximum(peak_leg, up)
        peak_n = max(peak_n, float(up.sum()) / weight)
        stroke = np.maximum(stroke, g["oleo"][0])
        tire = np.maximum(tire, g["tire"][0])
        touched = touched or bool(g["on_ground"][0].any())
        if touched:
            v_up = max(v_up, float(-st["z_e_dot"][0]))
    limit_sink = gear.limit_sink
    limit_load = gear.limit_load
    legs = {leg: {"peak_force_n": float(peak_leg[i]), "stroke_used": float(stroke[i] / gear.oleo_max[i]),
                  "tire_used": float(tire[i] / gear.tire_max[i]),
                  "over_limit_load": bool(peak_leg[i] > limit_load[i])}
            for i, leg in enumerate(LEGS)}
    return {"sink_m_s": float(sink_m_s), "peak_load_factor": peak_n,
            "rebound_ratio": v_up / sink_m_s if sink_m_s > 0 else 0.0,
            "energy_absorbed_j": 0.5 * c["MASS"] * (sink_m_s ** 2 - v_up ** 2),
            "legs": legs,
            "structural_limit_exceeded": bool(sink_m_s > limit_sink
                                              or any(v["over_limit_load"] for v in legs.values()))}


def sink_rates(spec: str) -> np.ndarray:
    """'LO:HI:STEP' (m/s) -> the sink rates; ValueError naming what is wrong."""
    try:
        lo, hi, step = (float(x) for x in spec.split(":"))
    except ValueError:
        raise ValueError(f"--sink-m-s {spec!r}: expected LO:HI:STEP in m/s") from None
    if not (np.isfinite([lo, hi, step]).all() and 0.0 < lo <= hi <= 20.0 and step > 0.0):
        raise ValueError(f"--sink-m-s {spec!r}: needs 0 < LO <= HI <= 20 and STEP > 0")
    return np.round(np.arange(lo, hi + step / 2, step), 6)


def drop_test(aircraft: str, sinks, mass_kg: float | None = None, pitch_deg: float = 0.0) -> dict:
    if mass_kg is not None and not (np.isfinite(mass_kg) and mass_kg > 0):
        raise ValueError(f"--mass-kg {mass_kg}: a positive mass")
    if not (np.isfinite(pitch_deg) and -15.0 <= pitch_deg <= 20.0):
        raise ValueError(f"--pitch-deg {pitch_deg}: within -15..20 deg")
    # the mass as a loading: within the aircraft's weight limits (kgf = kg of mass)
    c = load_constants(aircraft, None if mass_kg is None else {"weight_kgf": mass_kg})
    return {"aircraft": c.aircraft, "mass_kg": c["MASS"], "pitch_deg": pitch_deg,
            "rows": [drop(c, s, pitch_deg) for s in sinks]}


def plot(result: dict, out_dir) -> Path:
    """The drop-test sheet: load factor, rebound ratio and per-leg peak force vs sink rate."""
    from pathlib import Path
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from fspk_gear.model import LEGS
    rows = result["rows"]
    sink = [r["sink_m_s"] for r in rows]
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    axes[0].plot(sink, [r["peak_load_factor"] for r in rows], "o-")
    axes[0].set_ylabel("peak vertical load factor")
    axes[1].plot(sink, [r["rebound_ratio"] for r in rows], "o-")
    axes[1].axhline(0.4, color="k", lw=0.8, ls="--", label="0.4")
    axes[1].set_ylabel("rebound ratio")
    axes[1].legend(fontsize=7)
    for leg in LEGS:
        axes[2].plot(sink, [r["legs"][leg]["peak_force_n"] / 1e3 for r in rows], "o-",
                     label=leg)
    axes[2].set_ylabel("peak vertical force [kN]")
    axes[2].set_xlabel("sink rate [m/s]")
    axes[2].legend(fontsize=7)
    for ax in axes:
        ax.grid(True, lw=0.3)
    fig.suptitle(f"drop test: {result['aircraft']}, {result['mass_kg']:.0f} kg, "
                 f"pitch {result['pitch_deg']:g} deg, lift = weight")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "drop_test.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
