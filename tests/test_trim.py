"""TRIM:SET (§4.9): the INIT-frame trim, the offline solver, and what trimmed flight does."""
import numpy as np
import pytest

from fspk_airframe.trim import InitialValues
from fspk_core.runtime.core import MODE_RUN
from fspk_core.commands.offline_trim import solve_trim
from fspk_core.numerics.units import KT

from .helpers import APPROACH, CRUISE, deg, trimmed_loop

pytestmark = pytest.mark.unit


@pytest.mark.parametrize("iv", [APPROACH, CRUISE], ids=["approach", "cruise"])
def test_init_frames_and_offline_solver_agree(iv):
    loop = trimmed_loop(iv)
    tr = loop.get("airframe/trim")
    assert tr["converged"][0] and tr["status"] == "converged"
    off = solve_trim("qstol", iv)
    assert off["converged"], off["status"]
    assert deg(np.arctan2(tr["w0"], tr["u0"])) == pytest.approx(off["alpha_deg"], abs=0.01)
    assert tr["throttle_pct"][0] == pytest.approx(off["throttle"], abs=0.1)
    assert deg(tr["elevator"]) == pytest.approx(np.degrees(off["elevator"]), abs=0.02)
    for k in ("u_dot", "w_dot", "q_dot"):
        assert abs(off["residuals"][k]) < 1e-4


def test_hands_off_after_trim_holds_the_flight_condition():
    loop = trimmed_loop(CRUISE)
    s0 = loop.get("airframe/state")
    v0 = loop.get("airframe/air")["tas"][0]
    g0 = np.arctan2(-s0["z_e_dot"], s0["x_e_dot"])[0]
    worst_q = 0.0
    for _ in range(1500):                    # 30 s, turbulence off
        loop.frame(MODE_RUN)
        worst_q = max(worst_q, abs(deg(loop.get("airframe/state")["q"])))
    s = loop.get("airframe/state")
    assert abs(loop.get("airframe/air")["tas"][0] - v0) / KT < 0.5
    assert abs(np.degrees(np.arctan2(-s["z_e_dot"], s["x_e_dot"])[0] - g0)) < 0.1
    assert worst_q < 0.01


def test_untrimmable_requests_fail_with_the_reason():
    slow = solve_trim("qstol", InitialValues(tas_kt=60.0, gamma_deg=0.0, h0_ft=1000.0))
    assert not slow["converged"] and ("stall" in slow["status"] or "thrust" in slow["status"])
    climb = solve_trim("qstol", InitialValues(tas_kt=200.0, gamma_deg=15.0, h0_ft=30000.0))
    assert not climb["converged"] and "thrust" in climb["status"]


def test_ground_start_below_30_kt():
    loop = trimmed_loop(InitialValues(tas_kt=10.0, flap_deg=20.0))
    tr = loop.get("airframe/trim")
    s = loop.get("airframe/state")
    assert tr["on_ground"][0] and tr["converged"][0]
    # U0 is the airspeed (the report); the height and attitude are trimmed on the gear from
    # H:MIN and level (tests/test_report_tasks_unit.py)
    assert s["u"][0] == pytest.approx(10.0 * KT) and abs(np.degrees(s["theta"][0])) < 1.0
    assert s["h"][0] == pytest.approx(loop.by_name["airframe"].c["H:MIN"], abs=0.05)
