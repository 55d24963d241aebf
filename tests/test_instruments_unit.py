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


def instrument_inputs(n, state, ay=0.0, az=-9.80665):
    """The instruments' inputs at N = n: the state's fields given, the rest zero."""
    return dict(
        state=normalize("airframe/state", state, n),
        air=normalize("airframe/air", dict(tas=40.0, mach=0.12, pressure=101325.0), n),
        gear=normalize("gear/loads", {}, n),
        aero=normalize("aero/coefficients", dict(alpha_max_deg=14.0), n),
        engine=normalize("engine/outputs", dict(n_engines=4), n),
        cockpit=normalize("cockpit/controls", {}, n),
        flags={"names": ["INSTSW", "STALL"], "values": np.array([[1, 1]])},
        forces=normalize("airframe/forces", dict(a_y=ay, a_z=az), n))


def run_instruments(x_e, y_e, z_e, ay=0.0, az=-9.80665, psi_dot=0.0, phi=0.0):
    m = InstrumentsModel(QSTOL)
    out = m.step(FrameInfo(k=0, t=0, dt=0.02, mode=0), instrument_inputs(
        1, dict(x_e=x_e, y_e=y_e, z_e=z_e, x_e_dot=40.0, z_e_dot=4.0, h=-z_e, n3=1.0,
                psi_dot=psi_dot, phi=phi), ay, az))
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
    """LAG:1, exact for the frame: the rate of climb's (tau 1.5 s) 63.2 % of a step 1.5 s
    after it."""
    m = InstrumentsModel(QSTOL)
    inputs = instrument_inputs(1, dict(x_e=-1000.0, z_e=-100.0, h=100.0, n3=1.0))
    m.step(FrameInfo(k=0, t=0, dt=0.02, mode=0), inputs)                # INIT: reads 0
    inputs["state"]["z_e_dot"][:] = -100.0 * 0.3048 / 60.0             # 100 ft/min up
    for k in range(1, 76):                                              # 1.5 s
        out = m.step(FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=1), inputs)
    assert out["instruments/signals"]["roc_ft_min"][0] == pytest.approx(63.2, abs=0.1)


def member_inputs(i):
    """Member i's inputs, each member in a different flight (the gyro horizon erected)."""
    state = dict(x_e=-1000.0 - 300.0 * i, y_e=20.0 * i - 15.0, z_e=-120.0 + 10.0 * i,
                 h=120.0 - 10.0 * i, x_e_dot=40.0 + i, y_e_dot=1.0 - i, z_e_dot=2.0 - i,
                 u=40.0 + i, phi=0.1 * i - 0.05, theta=0.05 + 0.01 * i, psi=0.2 * i,
                 p=0.01 * i, q=-0.02, r=0.03 * i, psi_dot=0.02 * i, n3=1.0)
    inputs = instrument_inputs(1, state, ay=0.3 * i - 0.2, az=-9.80665 - i)
    inputs["forces"]["a_x"][:] = 0.5 - 0.4 * i
    inputs["air"]["u_rms"][:] = 1.0 + i
    inputs["gear"]["tire_force"][:] = [[0.0, 100.0 * i, 0.0]]
    inputs["engine"]["thrust_level"][:] = 0.1 * i + np.arange(4) / 10.0
    return inputs


def assert_same_bits(got, want, i, k):
    """Member i of the outputs `got` has the bits of `want` (one member) in every field."""
    for topic, values in want.items():
        for name, v in values.items():
            if isinstance(v, np.ndarray):
                assert got[topic][name][i:i + 1].tobytes() == v.tobytes(), (k, name)


def test_a_batch_member_gives_the_bits_of_the_aircraft_alone():
    """Each member is computed on its own: in a batch of 3 flying different inputs (the
    gyro horizon on), each member's outputs are those of the same aircraft flown alone,
    bit for bit."""
    from fspk_instruments.model import load_settings
    settings = {**load_settings(), "gyro_horizon": True}
    members = [member_inputs(i) for i in range(3)]
    batch_inputs = {topic: {k: np.concatenate([m[topic][k] for m in members])
                            for k in members[0][topic]} for topic in members[0]
                    if topic != "flags"}
    batch_inputs["flags"] = members[0]["flags"]
    batch = InstrumentsModel(QSTOL, 3, settings)
    alone = [InstrumentsModel(QSTOL, 1, settings) for _ in range(3)]
    for k in range(25):
        frame = FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=0 if k == 0 else 1)
        got = batch.step(frame, batch_inputs)
        for i, m in enumerate(alone):
            assert_same_bits(got, m.step(frame, members[i]), i, k)


def test_the_snapshot_continues_the_flight_bit_for_bit():
    """The display lags and the gyro horizon are the state: a model restored from a
    snapshot flies on as the one it was taken from."""
    from fspk_instruments.model import load_settings
    settings = {**load_settings(), "gyro_horizon": True}
    inputs = member_inputs(2)
    flown, restored = InstrumentsModel(QSTOL, 1, settings), InstrumentsModel(QSTOL, 1, settings)
    for k in range(30):
        frame = FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=0 if k == 0 else 1)
        if k == 10:
            restored.restore(flown.snapshot())
        out = flown.step(frame, inputs)
        if k >= 10:
            assert_same_bits(restored.step(frame, inputs), out, 0, k)


def visual_inputs(i):
    """The visual's inputs for member i, each member in a different flight (the pitch
    filter's tau from V_EAS: taxi speeds to cruise)."""
    th, ph, ps = 0.02 + 0.03 * i, 0.1 * i - 0.05, 0.3 * i
    state = dict(x_e=-2000.0 + 500.0 * i, y_e=10.0 * i - 5.0, z_e=-80.0 - 20.0 * i, theta=th,
                 phi=ph, psi=ps, l1=math.cos(th) * math.cos(ps), l2=0.01 * i, l3=math.sin(th),
                 m1=-0.02 * i, m2=math.cos(ph), m3=-math.sin(ph), n1=-math.sin(th),
                 n2=math.sin(ph), n3=math.cos(th) * math.cos(ph))
    return dict(state=normalize("airframe/state", state, 1),
                air=normalize("airframe/air", dict(eas=4.0 + 15.0 * i), 1), instruments=None)


def fly_visual(members, frames=40, model=None, first=0):
    """The eyepoint of `members` flown together from frame `first` (INIT at 0), the state's
    angles and position moving each frame; the frames' outputs."""
    n = len(members)
    inputs = {t: {k: np.concatenate([m[t][k] for m in members]) for k in members[0][t]}
              for t in ("state", "air")}
    inputs["instruments"] = None
    start = {f: inputs["state"][f].copy() for f in ("theta", "phi", "psi", "x_e", "z_e")}
    m = model or VisualModel(QSTOL, n)
    outs = []
    for k in range(first, first + frames):
        frame = FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=0 if k == 0 else 1)
        for f, v in start.items():
            inputs["state"][f][:] = v + 0.01 * k
        outs.append(m.step(frame, inputs))
    return outs


def test_visual_pitch_filter_slower_at_taxi_speeds():
    """VISUAL: the pitch channel's tau from V_EAS (Fig. 10.1, config/visual.yaml: 2 s at
    rest, 0.5 s from 40 kt up), the others' 0.5 s: one frame after a pitch step."""
    m = VisualModel(QSTOL)
    inputs = visual_inputs(0)
    inputs["state"]["theta"][:] = 0.0
    inputs["air"]["eas"][:] = 0.0
    m.step(FrameInfo(k=0, t=0, dt=0.02, mode=0), inputs)
    inputs["state"]["theta"][:] = math.radians(9.0)
    out = m.step(FrameInfo(k=1, t=0.02, dt=0.02, mode=1), inputs)["visual/eyepoint"]
    assert out["theta_vd"][0] == pytest.approx(9.0 * (1 - math.exp(-0.02 / 2.0)) / 90.0)
    assert out["theta_eye"][0] == math.radians(9.0)


def test_a_visual_batch_member_gives_the_bits_of_the_aircraft_alone():
    """Each member of the eyepoint's batch (taxi to cruise: the pitch filter's tau from
    V_EAS differs) has the bits of the same aircraft flown alone."""
    members = [visual_inputs(i) for i in range(3)]
    batch = fly_visual(members)
    for i in range(3):
        for k, (got, want) in enumerate(zip(batch, fly_visual([members[i]]))):
            assert_same_bits(got, want, i, k)


def test_the_visual_snapshot_continues_the_flight_bit_for_bit():
    """The filters are the eyepoint's state: a model restored from a snapshot at frame 10
    flies on as the one it was taken from."""
    flown = VisualModel(QSTOL)
    fly_visual([visual_inputs(1)], 10, flown)
    restored = VisualModel(QSTOL)
    restored.restore(flown.snapshot())
    for k, (got, want) in enumerate(zip(fly_visual([visual_inputs(1)], 20, restored, 10),
                                        fly_visual([visual_inputs(1)], 20, flown, 10))):
        assert_same_bits(got, want, 0, k)
