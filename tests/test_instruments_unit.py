"""Instruments (report §9), the 1942 gyro horizon, the visual eye point (§10)."""
import math

import numpy as np
import pytest

from fspk_core.runtime.core import normalize
from fspk_core.contract.model import FrameInfo
from fspk_instruments.gyro_horizon import turn_entry
from fspk_instruments.model import InstrumentsModel
from fspk_visual.model import VisualModel

from .helpers import QSTOL

pytestmark = pytest.mark.unit

TABLE_2 = [(0.05, 0.000036), (0.10, 0.000141), (0.15, 0.000317), (0.165, 0.000382),
           (0.255, 0.000775), (0.355, 0.001211), (0.475, 0.001734), (0.555, 0.002083),
           (0.675, 0.002606), (0.755, 0.002955), (0.875, 0.003478), (0.955, 0.003827),
           (1.035, 0.004176)]


@pytest.mark.parametrize("t, x", TABLE_2)
def test_gyro_horizon_reproduces_table_2(t, x):
    got, _, _ = turn_entry(0.04, "constant-aoa", t)
    assert got == pytest.approx(x, rel=0.03)


def test_gyro_horizon_one_second_error_and_regime_change():
    x, y, changes = turn_entry(0.04, "constant-aoa", 1.0)
    assert math.hypot(x, y) == pytest.approx(4.022e-3, rel=0.01)
    assert [r for _, r in changes] == ["I", "IV"]
    assert 0.15 <= changes[1][0] <= 0.17                 # the table switches at 0.165 s
    xs, _, _ = turn_entry(0.04, "constant-speed", 1.0)   # (11): no visible difference
    assert xs == pytest.approx(x, rel=0.01)


def run_instruments(x_e, y_e, z_e, ay=0.0, az=-9.80665, psi_dot=0.0, phi=0.0):
    m = InstrumentsModel(QSTOL)
    st = normalize("airframe/state", dict(x_e=x_e, y_e=y_e, z_e=z_e, x_e_dot=40.0, z_e_dot=4.0,
                                          h=-z_e, n3=1.0, psi_dot=psi_dot, phi=phi), 1)
    air = normalize("airframe/air", dict(tas=40.0, mach=0.12, pressure=101325.0), 1)
    forces = normalize("airframe/forces", dict(a_y=ay, a_z=az), 1)
    eng = normalize("engine/outputs", dict(n_engines=4), 1)
    flags = {"names": ["INSTSW", "STALL"], "values": np.array([[1, 1]])}
    out = m.step(FrameInfo(k=0, t=0, dt=0.02, mode=0), dict(
        state=st, air=air, gear=normalize("gear/loads", {}, 1),
        aero=normalize("aero/coefficients", dict(alpha_max_deg=14.0), 1), engine=eng,
        cockpit=normalize("cockpit/controls", {}, 1), flags=flags, forces=forces))
    return {k: v for k, v in out["instruments/signals"].items()}


def test_beam_errors_at_hand_computed_positions():
    # (9.2.4) and (9.2.5) as receivers: the angles seen from the antennas (glide slope at the
    # threshold, localizer 3652 m beyond it); 0.5 deg a glide-slope dot, 1 deg a localizer dot
    x = -1000.0
    tan = lambda deg: math.tan(math.radians(deg))   # noqa: E731
    z_on = x * tan(6.0)
    on = run_instruments(x, 0.0, z_on)
    assert on["gs_dots"][0] == pytest.approx(0.0, abs=1e-9) and on["gs_valid"][0]
    high = run_instruments(x, 0.0, x * tan(6.5))
    assert high["gs_dots"][0] == pytest.approx(1.0, rel=1e-6)  # 0.5 deg above: 1 dot
    left = run_instruments(x, -(3652.0 - x) * tan(1.0), z_on)
    assert left["loc_dots"][0] == pytest.approx(-1.0, rel=1e-6)   # 1 deg left: -1 dot
    assert left["loc_valid"][0]


def test_receivers_saturate_at_full_scale_and_flag_outside_their_coverage():
    """Needles peg at 2.5 dots; no spike at the antenna (the small-angle ratio gave 194 dots
    there); the flags drop behind the glide-slope antenna, below 0.45 of the path angle,
    beyond 8 deg (glide slope) or 35 deg (localizer) off the course and past 10 n.m."""
    tan = lambda deg: math.tan(math.radians(deg))   # noqa: E731
    far_high = run_instruments(-2000.0, 0.0, -2000.0 * tan(9.0))
    assert far_high["gs_dots"][0] == 2.5 and far_high["gs_valid"][0]      # 3 deg high: pegged
    near = run_instruments(-5.0, 0.0, -3.0)                                # 5 m before it
    assert abs(near["gs_dots"][0]) <= 2.5 and not near["gs_valid"][0]
    behind = run_instruments(200.0, 0.0, -3.0)
    assert not behind["gs_valid"][0] and behind["loc_valid"][0]
    low = run_instruments(-2000.0, 0.0, -2000.0 * tan(2.0))
    assert not low["gs_valid"][0] and low["gs_dots"][0] == -2.5
    wide = run_instruments(-1000.0, 1000.0 * tan(10.0), -1000.0 * tan(6.0))
    assert not wide["gs_valid"][0] and wide["loc_valid"][0]
    aside = run_instruments(-1000.0, 4652.0 * tan(40.0), -100.0)
    assert not aside["loc_valid"][0] and aside["loc_dots"][0] == 2.5
    beyond = run_instruments(-25000.0, 0.0, -25000.0 * tan(6.0))
    assert not beyond["gs_valid"][0] and not beyond["loc_valid"][0]


def test_ball_centred_in_a_coordinated_turn_deflected_in_sideslip():
    coordinated = run_instruments(-1000.0, 0.0, -100.0, ay=0.0, az=-9.80665 / math.cos(0.3),
                                  psi_dot=0.05, phi=0.3)
    assert coordinated["ball_angle"][0] == pytest.approx(0.0, abs=1e-12)
    assert coordinated["n_z"][0] == pytest.approx(1 / math.cos(0.3))
    slip = run_instruments(-1000.0, 0.0, -100.0, ay=1.0)
    assert slip["ball_angle"][0] == pytest.approx(math.atan(1.0 / 9.80665), rel=1e-6)


def test_eye_point_by_hand():
    m = VisualModel(QSTOL)
    th = 0.1
    st = normalize("airframe/state", dict(x_e=100.0, y_e=5.0, z_e=-50.0, theta=th,
                                          l1=math.cos(th), l3=math.sin(th), m2=1.0,
                                          n1=-math.sin(th), n3=math.cos(th)), 1)
    air = normalize("airframe/air", dict(eas=40.0), 1)
    out = m.step(FrameInfo(k=0, t=0, dt=0.02, mode=0),
                 dict(state=st, air=air, instruments=None))["visual/eyepoint"]
    xcp, ycp, zcp = QSTOL["X:CP"], QSTOL["Y:CP"], QSTOL["Z:CP"]
    assert out["x_eye"][0] == pytest.approx(100 + math.cos(th) * xcp + math.sin(th) * zcp)
    assert out["y_eye"][0] == pytest.approx(5 + ycp)
    assert out["z_eye"][0] == pytest.approx(-50 - math.sin(th) * xcp + math.cos(th) * zcp)


def test_unit_conversions():
    out = run_instruments(-1000.0, 0.0, -304.8)
    assert out["alt_ft"][0] == pytest.approx(1000.0)
    assert out["tas_kt"][0] == pytest.approx(40.0 / 0.514444, rel=1e-5)
    assert out["gamma_deg"][0] == pytest.approx(math.degrees(math.atan2(-4.0, 40.0)))


def test_first_order_filters_reach_63_percent_at_tau():
    from fspk_instruments.model import Lag
    lag = Lag({"roc": 1.5})
    lag("roc", np.array([0.0]), 0.02, True)
    for _ in range(75):                                  # 1.5 s
        y = lag("roc", np.array([100.0]), 0.02, False)
    assert y[0] == pytest.approx(63.2, abs=0.1)
