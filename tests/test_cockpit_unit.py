"""The cockpit section (report §8) without ROS."""
import numpy as np
import pytest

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
