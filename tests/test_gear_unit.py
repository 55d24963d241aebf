"""The landing gear (report §5) coupled with the airframe, without ROS."""
import numpy as np
import pytest

from fspk_airframe.trim import InitialValues
from fspk_core.runtime.core import MODE_RUN
from fspk_core.numerics.units import G0

from .helpers import QSTOL, trimmed_loop

pytestmark = pytest.mark.unit


def test_ground_start_settles_with_the_weight_shared_by_the_geometry():
    loop = trimmed_loop(InitialValues(tas_kt=0.0, flap_deg=20.0))
    loads, heave = [], []
    for _ in range(1500):                                  # 30 s at rest, idle
        loop.frame(MODE_RUN)
        loads.append(loop.get("gear/loads")["tire_force"][0].copy())
        heave.append(loop.get("airframe/state")["h"][0])
    loads, heave = np.array(loads), np.array(heave)
    w = QSTOL["WEIT"]
    last = loads[-500:]
    assert last.sum(axis=1).mean() == pytest.approx(w, rel=0.01)
    lx_n, lx_m = QSTOL["LXGN"], QSTOL["LXGL"]
    nose_share = -lx_m / (lx_n - lx_m)                    # moments about the CG
    assert last[:, 0].mean() / last.sum(axis=1).mean() == pytest.approx(nose_share, abs=0.01)
    assert np.allclose(last[:, 1], last[:, 2])
    # velocity-squared oleo damping makes small oscillations die slowly, but they die
    assert np.ptp(heave[-250:]) < np.ptp(heave[:250])


def test_airborne_gear_outputs_are_exactly_zero():
    loop = trimmed_loop(InitialValues(tas_kt=140.0, h0_ft=3000.0))
    loop.frame(MODE_RUN)
    g = loop.get("gear/loads")
    for k in ("x_g", "y_g", "z_g", "l_g", "m_g", "n_g", "deflection", "oleo", "tire",
              "tire_force", "oleo_force", "rx", "ry", "rz"):
        assert np.all(g[k] == 0.0), k
    assert not g["on_ground"].any()


def test_sink_rate_touchdown_stays_in_the_strokes():
    """A 3 m/s touchdown on the mains at approach speed (lift about the weight), in the
    flare attitude (+4 deg), hands off."""
    from .helpers import APPROACH
    loop = trimmed_loop(APPROACH)
    st = loop.by_name["airframe"].state
    theta = np.radians(4.0)
    st["theta"] = np.array([theta])
    main_h = QSTOL["LZGL"] * np.cos(theta) - QSTOL["LXGL"] * np.sin(theta)
    st["z_e"] = np.array([-(main_h + 0.3)])                # main wheels 0.3 m up
    v = np.hypot(st["u"], st["w"])
    gamma = -np.arcsin(3.0 / v)                             # 3 m/s of sink
    st["u"], st["w"] = v * np.cos(theta - gamma), v * np.sin(theta - gamma)
    peak_nz, worst_oleo, worst_tire = 0.0, 0.0, 0.0
    for _ in range(150):
        loop.frame(MODE_RUN)
        g = loop.get("gear/loads")
        peak_nz = max(peak_nz, float(-g["z_g"][0] / QSTOL["WEIT"]))
        worst_oleo = max(worst_oleo, float(g["oleo"][0][1:].max()))
        worst_tire = max(worst_tire, float(g["tire"][0][1:].max()))
        assert np.all(np.isfinite(g["tire_force"]))
    assert worst_oleo <= QSTOL["O:MAIN"] + 1e-9
    assert worst_tire <= QSTOL["T:MAIN"] * 1.5
    assert 0.5 < peak_nz < 4.0
    print(f"peak gear load factor {peak_nz:.2f} g, main stroke {worst_oleo:.3f} m")


def test_braking_decelerates_as_the_brake_coefficient_says():
    from fspk_autopilot.pilot import PilotModel
    pilot = PilotModel(QSTOL, hold_trim=False, inputs={"brakes": [[0.0, 1.0], [60.0, 1.0]]})
    loop = trimmed_loop(InitialValues(tas_kt=29.0, flap_deg=0.0), flags={"MASTER": 1},
                        extra=[pilot])
    v0 = loop.get("airframe/state")["u"][0]
    for _ in range(100):
        loop.frame(MODE_RUN)
    v1 = loop.get("airframe/state")["u"][0]
    decel = (v0 - v1) / 2.0
    f = loop.get("gear/loads")["tire_force"][0]
    mu_b = 0.35 * (f[1] + f[2]) / f.sum()                  # brakes on the mains only
    assert decel == pytest.approx((mu_b + 0.02) * G0, rel=0.25)


def test_steered_taxi_turns_on_the_geometric_radius():
    from fspk_autopilot.pilot import PilotModel
    steer = 15.0 / 60.0                                    # 15 deg of the 60 deg tiller
    pilot = PilotModel(QSTOL, hold_trim=False, inputs={
        "throttle": [[0.0, 0.04], [60.0, 0.04]], "steering": [[0.0, steer], [60.0, steer]]})
    loop = trimmed_loop(InitialValues(tas_kt=10.0, flap_deg=0.0), flags={"MASTER": 1},
                        extra=[pilot])
    psi, speed = [], []
    for _ in range(1500):
        loop.frame(MODE_RUN)
        s = loop.get("airframe/state")
        psi.append(s["psi"][0])
        speed.append(np.hypot(s["x_e_dot"][0], s["y_e_dot"][0]))
    rate = (psi[-1] - psi[-500]) / (499 * 0.02)
    radius = np.mean(speed[-500:]) / abs(rate)
    wheelbase = QSTOL["LXGN"] - QSTOL["LXGL"]
    geometric = wheelbase / np.tan(np.radians(15.0))
    assert 2.0 < np.mean(speed[-500:]) < 10.0             # taxi speed
    assert radius == pytest.approx(geometric, rel=0.10)


def test_oleo_substeps_meet_their_criterion(monkeypatch):
    """8 sub-steps stay within 5 % of the peak stroke of a 40-sub-step reference."""
    import fspk_gear.model as gm

    from .helpers import APPROACH

    def touchdown(substeps):
        monkeypatch.setattr(gm, "SUBSTEPS", substeps)
        loop = trimmed_loop(APPROACH)
        st = loop.by_name["airframe"].state
        theta = np.radians(4.0)
        st["theta"] = np.array([theta])
        st["z_e"] = np.array([-(QSTOL["LZGL"] * np.cos(theta) - QSTOL["LXGL"] * np.sin(theta)
                                + 0.3)])
        v = np.hypot(st["u"], st["w"])
        gamma = -np.arcsin(3.0 / v)
        st["u"], st["w"] = v * np.cos(theta - gamma), v * np.sin(theta - gamma)
        strokes = []
        for _ in range(100):
            loop.frame(MODE_RUN)
            strokes.append(loop.get("gear/loads")["oleo"][0][1])
        return np.array(strokes)
    default = gm.SUBSTEPS
    ref = touchdown(40)
    assert np.max(np.abs(touchdown(default) - ref)) < 0.05 * ref.max()
