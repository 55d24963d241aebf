"""The cockpit section (report §8) without ROS."""
import numpy as np
import pytest

from fspk_cockpit.kernel import PILOT as PILOT_SIGNALS
from fspk_cockpit.model import CockpitModel
from fspk_cockpit.switch import FlagSet
from fspk_core.runtime.core import normalize
from fspk_core.contract.model import CommandError, FrameInfo
from fspk_core.numerics.units import DEG, KT

from .helpers import QSTOL

pytestmark = pytest.mark.unit


def trim(**kw):
    v = dict(throttle_pct=50.0, elevator=-2 * DEG, stabilizer=0.0, flap=40 * DEG, spoiler=0.0)
    v.update(kw)
    return normalize("airframe/trim", v, 1)


def frame(m, k, pilot=None, scas=None, dcs=None, mode=1, tr=None):
    air = normalize("airframe/air", dict(eas=60 * KT), 1)
    return m.step(FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=mode),
                  dict(air=air, trim=tr or trim(), pilot=pilot, scas=scas, dcs=dcs))


def pilot(**kw):
    return normalize("cockpit/pilot", kw, 1)


def cp(out):
    return out["cockpit/controls"]


def test_dead_band_and_limits():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 1}))
    small = cp(frame(m, 0, pilot(column=QSTOL["DC:DB"] * 0.5 / QSTOL["DC:MAX"]), mode=0))
    assert small["column_cp_deg"][0] == 0.0                          # inside the dead band
    full = cp(frame(m, 0, pilot(column=1.0), mode=0))
    assert full["column_cp_deg"][0] == pytest.approx((QSTOL["DC:MAX"] - QSTOL["DC:DB"]) / DEG)


def test_servo_rate_limit_over_frames():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 0}))
    frame(m, 0, mode=0)
    m.apply_command("pulse", {"kind": 9, "amplitude": 10.0, "width_s": 20.0})   # elevator step
    rate = QSTOL["R:ELV"] * 0.02
    prev = -2 * DEG
    for k in range(1, 8):
        e = cp(frame(m, k))["elevator"][0]
        assert e - prev == pytest.approx(min(rate, 8 * DEG - (prev + 2 * DEG) + 1e-12), abs=1e-9) \
            or e == pytest.approx(8 * DEG)
        prev = e


def test_pulse_width_and_the_10_s_step_rule():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 0}))
    frame(m, 0, mode=0)
    m.apply_command("pulse", {"kind": 11, "amplitude": 2.0, "width_s": 0.5})    # rudder
    on = [cp(frame(m, k))["rudder"][0] != 0.0 for k in range(1, 60)]
    assert sum(on[:24]) == 24 and not on[-1]
    m.apply_command("pulse", {"kind": 11, "amplitude": 2.0, "width_s": 12.0})   # a step
    outs = [cp(frame(m, k))["rudder"][0] for k in range(60, 60 + 800)]
    assert outs[-1] == pytest.approx(2 * DEG)


def test_fly_by_wire_zeroes_the_pilots_surfaces():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 1, "FBWSW": 1}))
    out = cp(frame(m, 0, pilot(column=0.5, wheel=0.5, pedal=0.5), mode=0))
    assert out["elevator"][0] == pytest.approx(-2 * DEG)                # trim only
    assert out["aileron"][0] == 0.0 and out["rudder"][0] == 0.0


def test_scas_and_dcs_summed_only_when_engaged():
    cmd = normalize("autopilot/scas", dict(elevator=1 * DEG, rudder=2 * DEG), 1)
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 0}))
    off = cp(frame(m, 0, scas=cmd, dcs=cmd, mode=0))
    assert off["elevator"][0] == pytest.approx(-2 * DEG)
    m.apply_command("engage", {"scas": True, "dcs": False})
    one = cp(frame(m, 0, scas=cmd, dcs=cmd, mode=0))
    assert one["elevator"][0] == pytest.approx(-1 * DEG)
    m.apply_command("engage", {"scas": True, "dcs": True})
    both = cp(frame(m, 0, scas=cmd, dcs=cmd, mode=0))
    assert both["elevator"][0] == pytest.approx(0.0, abs=1e-12)
    assert both["rudder"][0] == pytest.approx(4 * DEG)


def test_trim_lamps_thresholds():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 1}))
    lev = (50.0 - QSTOL["DT:MIN"]) / (QSTOL["DT:MAX"] - QSTOL["DT:MIN"])
    at_trim = cp(frame(m, 0, pilot(throttle=lev, flap_lever=0.5), mode=0))
    assert not at_trim["lamp_throttle"][0]
    off = cp(frame(m, 0, pilot(throttle=lev + 0.03, flap_lever=0.5), mode=0))
    assert off["lamp_throttle"][0]


def test_spoiler_mixing_raises_the_down_going_wings_spoiler():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 1}))
    out = cp(frame(m, 0, pilot(wheel=1.0), mode=0))
    assert out["spoiler_right"][0] > 0 and out["spoiler_left"][0] == 0.0


def test_unknown_flag_lists_the_valid_names():
    m = CockpitModel(QSTOL)
    with pytest.raises(CommandError) as e:
        m.check_command("flags", {"names": ["NOPE"], "values": [1]})
    assert "MASTER" in str(e.value) and "MASTER" in e.value.fields["valid_names"]
    assert len(FlagSet.load().report) == 37


def test_flag_bits_round_trip():
    fs = FlagSet.load(overrides={"GRNSW": 0, "FLAG2": 1})
    back = fs.unpack(fs.bits())
    assert back["GRNSW"] == 0 and back["FLAG2"] == 1 and back["MASTER"] == 1


def test_joy_mapping_drives_the_column_and_brakes():
    from fspk_cockpit.joystick import JoystickModel
    j = JoystickModel()
    out = j.pilot(axes=[0.0, -0.5, 1.0, 0.0], buttons=[0, 0, 0, 0, 1, 0])
    assert out["column"] == 0.5                       # stick back (inverted axis 1)
    assert out["throttle"] == 0.0 and out["brake_left"] and not out["brake_right"]
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 1}))
    controls = cp(frame(m, 0, pilot(**{k: v for k, v in out.items()}), mode=0))
    assert controls["column_deg"][0] == pytest.approx((0.5 * QSTOL["DC:MAX"] - QSTOL["DC:DB"])
                                                      / DEG)
    assert controls["brake_left"][0] > 0 and controls["brake_right"][0] == 0.0


def test_gear_ratios_follow_the_equivalent_airspeed():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 1}))
    p = pilot(column=0.5)          # half the column: no deflection reaches its stop
    for eas_kt, ratio in ((60.0, 1.67), (100.0, 1.0), (125.0, 0.85), (250.0, 0.5)):
        air = normalize("airframe/air", dict(eas=eas_kt * KT), 1)
        out = m.step(FrameInfo(k=0, t=0, dt=0.02, mode=0),
                     dict(air=air, trim=trim(), pilot=p, scas=None, dcs=None))
        c = out["cockpit/controls"]
        assert c["elevator_gear"][0] == pytest.approx(ratio)
        assert c["elevator"][0] == pytest.approx(-2 * DEG - ratio * c["column_deg"][0] * DEG)


def test_out_of_range_autopilot_command_is_clamped_counted_and_named():
    m = CockpitModel(QSTOL, flags=FlagSet.load(overrides={"MASTER": 0, "SCAS": 1}))
    cmd = normalize("autopilot/scas", dict(rudder=2.0), 1)           # 115 deg
    out = cp(frame(m, 0, scas=cmd, mode=0))
    assert out["rudder"][0] == pytest.approx(QSTOL["DR:MAX"])
    assert np.ravel(out["rejected_inputs"])[0] == 1
    topic, field, value, reason = m.warnings[0]
    assert (topic, field, value) == ("autopilot/scas", "rudder", 2.0) and "clamped" in reason


def test_a_batch_member_is_the_same_aircraft_alone_bit_for_bit():
    """Three members with their own pilots (levers, trim wheels, brakes, the flap lever),
    trims, airspeeds (the gear ratios) and SCAS / DCS commands (one member's out of range:
    clamped) through INIT, RUN, the autopilot engaged, a pulse and a step, the feel-trim and
    trim motors, the cockpit cut off and fly-by-wire: each member's every output, the lamp
    word LAMP:A included, has the bits of the same aircraft flown alone."""
    rng = np.random.default_rng(7)
    phase = np.array([0.0, 1.3, 2.9])
    levers = rng.uniform(-1.2, 1.2, (3, len(PILOT_SIGNALS)))      # past the stops too

    def member_inputs(rows, k):
        wobble = np.sin(0.07 * k + phase[rows])
        p = {name: levers[rows, j] * wobble for j, name in enumerate(PILOT_SIGNALS)}
        p["flap_lever"] = np.abs(p["flap_lever"])
        p.update(brake_left=(k + rows) % 7 < 3, brake_right=(k + 2 * rows) % 5 < 2)
        tr = dict(throttle_pct=40.0 + 10.0 * rows + wobble, elevator=(-2.0 + 0.5 * rows) * DEG,
                  stabilizer=0.3 * rows * DEG, flap=(20.0 + 20.0 * rows) * DEG,
                  spoiler=0.5 * rows * DEG)
        n = len(rows)
        scas = dict(elevator=1.5 * DEG * wobble, rudder=np.where(rows == 2, 2.0, 0.01 * wobble),
                    wheel_deg=20.0 * wobble, throttle_pct=5.0 * wobble)
        dcs = dict(flap=2.0 * DEG * wobble, spoiler=1.0 * DEG + 0.0 * wobble,
                   stabilizer=0.5 * DEG * wobble, aileron=1.0 * DEG * wobble)
        return dict(air=normalize("airframe/air", dict(eas=(50.0 + 40.0 * rows + 3.0 * wobble)
                                                       * KT), n),
                    trim=normalize("airframe/trim", tr, n),
                    pilot=normalize("cockpit/pilot", p, n),
                    scas=normalize("autopilot/scas", scas, n),
                    dcs=normalize("autopilot/dcs", dcs, n))

    commands = {5: ("engage", {"scas": True, "dcs": False}),
                20: ("engage", {"scas": True, "dcs": True}),
                30: ("pulse", {"kind": 9, "amplitude": 3.0, "width_s": 0.4}),
                45: ("flags", {"names": ["FELUP", "TMRET"], "values": [1, 1]}),
                60: ("flags", {"names": ["FELUP", "FELDN"], "values": [0, 1]}),
                70: ("flags", {"names": ["FELDN", "BEPUP"], "values": [0, 1]}),
                85: ("flags", {"names": ["BEPUP", "BEPDN"], "values": [0, 1]}),
                95: ("flags", {"names": ["BEPDN", "MASTER"], "values": [0, 0]}),
                110: ("pulse", {"kind": 2, "amplitude": 5.0, "width_s": 12.0}),
                125: ("flags", {"names": ["MASTER", "FBWSW"], "values": [1, 1]}),
                140: ("engage", {"scas": False, "dcs": True})}
    batch = CockpitModel(QSTOL, n=3)
    alone = [CockpitModel(QSTOL) for _ in range(3)]
    compared = 0
    for k in range(160):
        if k in commands:
            for m in [batch] + alone:
                m.apply_command(*commands[k])
        frame = FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=0 if k < 3 else 1)
        out = batch.step(frame, member_inputs(np.arange(3), k))
        for i, m in enumerate(alone):
            one = m.step(frame, member_inputs(np.array([i]), k))
            for topic, values in one.items():
                together = normalize(topic, out[topic], 3)
                for name, v in normalize(topic, values, 1).items():
                    # the flags' names and words are the section's, as the count of clamped
                    # inputs is (one for the batch)
                    if np.shape(together[name])[:1] == (3,) and name != "rejected_inputs":
                        assert v[0].tobytes() == together[name][i].tobytes(), (k, i, topic, name)
                        compared += 1
    assert compared == 160 * 3 * 38          # every field of controls and flags but the counts
    lamps = normalize("cockpit/flags", out["cockpit/flags"], 3)["lamp_a"]
    assert len(set(lamps.tolist())) > 1            # LAMP:A is each member's own
    assert batch.clamped and not alone[0].clamped and alone[2].clamped
