"""The report's tasks exactly (issue #24): each deviation found by reading the report against
the code, checked against the report's equation or the physics it describes. Unit tests: the
models in the in-process loop, no ROS."""
import numpy as np
import pytest

from fspk_core.numerics.units import KT
from fspk_core.runtime.core import MODE_RUN

from .helpers import APPROACH, trimmed_loop

HEADWIND = {"north_kt": -20.0, "gust_z": True, "sigma_u": 1.5}


def test_wind_filters_take_the_true_airspeed(monkeypatch):
    """(4.10.1)-(4.10.6) scale by V_TAS (Table 3.1(a): WIND reads TAS): in a 20 kt headwind
    the filters get the airspeed of the frame before, not the ground speed."""
    from fspk_airframe import wind
    seen = []
    step = wind.Wind.step

    def spy(self, dt, tas, *a, **k):
        seen.append(np.array(tas, dtype=float))
        return step(self, dt, tas, *a, **k)
    monkeypatch.setattr(wind.Wind, "step", spy)
    loop = trimmed_loop(APPROACH, flags={"MASTER": 0, "GUST:Z": 1}, wind=HEADWIND)
    for _ in range(50):
        before = loop.get("airframe/air")["tas"].copy()
        st = loop.get("airframe/state")
        ground = float(np.hypot(st["u"], st["w"])[0])
        loop.frame(MODE_RUN)
        assert seen[-1][0] == pytest.approx(before[0], abs=1e-12)
        assert abs(seen[-1][0] - ground) > 8.0          # 20 kt of headwind apart


def test_trim_is_at_the_true_airspeed_in_a_steady_wind():
    """TRIM:SET's condition is V_TAS on the air path (§4.9): with 20 kt of headwind the
    trimmed aircraft flies 78 kt through the air and 20 kt less over the ground."""
    loop = trimmed_loop(APPROACH, flags={"MASTER": 0, "GUST:Z": 1},
                        wind={"north_kt": -20.0, "gust_z": True})
    tr, air, st = (loop.get(t) for t in ("airframe/trim", "airframe/air", "airframe/state"))
    assert tr["converged"][0]
    assert air["tas"][0] / KT == pytest.approx(78.0, abs=0.01)
    ground_along = float(st["x_e_dot"][0]) / KT
    assert ground_along == pytest.approx(78.0 * np.cos(np.radians(6.0)) - 20.0, abs=0.05)
    gamma_air = np.degrees(np.arctan2(-st["z_e_dot"][0], st["x_e_dot"][0] + 20.0 * KT))
    assert gamma_air == pytest.approx(-6.0, abs=0.01)


def test_non_dimensional_rates_are_zero_at_rest():
    """(4.6.10)-(4.6.14) below 1 m/s: held at zero as the flow angles are (P = 0.02 rad/s
    at rest gave P-hat = 0.306); above it, P b / 2V exactly. (4.6.1): the four-quadrant
    arctangent, so a flow from behind is alpha near 180 deg, not near 0."""
    from fspk_airframe import tasks
    from tests.helpers import QSTOL
    z = np.zeros(1)

    def air(u, w=0.0, p=0.02):
        a = dict(u_a=np.array([u]), v_a=z, w_a=np.array([w]), p_a=np.array([p]), q_a=z + 0.01,
                 r_a=z + 0.01)
        a["tas"] = np.hypot(a["u_a"], a["w_a"])
        return a
    rest, _, _ = tasks.flow_angles(air(0.3), QSTOL, z, z, 0.02, True)
    assert all(rest[k][0] == 0.0 for k in ("p_hat", "q_hat", "r_hat", "alpha_hat", "beta_hat"))
    moving, _, _ = tasks.flow_angles(air(40.0), QSTOL, z, z, 0.02, True)
    assert moving["p_hat"][0] == pytest.approx(0.02 * QSTOL["SPAN"] / 80.0)
    behind, _, _ = tasks.flow_angles(air(-10.0, 1.0), QSTOL, z, z, 0.02, True)
    assert abs(np.degrees(behind["alpha_body"][0])) > 170.0


def test_gear_reactions_go_back_to_body_axes_through_the_transpose():
    """(5.3.1)-(5.3.21): on a braked roll at theta 8 deg, phi 3 deg the published R are the
    reactions in the heading-aligned earth axes, and the body-axis loads are those turned by
    the transpose of the body-to-earth matrix (the report's printed form turns them by the
    matrix again: the friction's body-z share then has the wrong sign)."""
    from fspk_airframe import tasks
    from fspk_core.contract.model import FrameInfo
    from fspk_gear.model import GearModel
    from tests.helpers import QSTOL
    th, ph = np.radians([8.0]), np.radians([3.0])
    dcm = tasks.direction_cosines(ph, th, np.zeros(1), principal=False)
    z = np.zeros(1)
    state = {**dcm, "h": np.array([2.9]), "x_e": np.array([300.0]), "y_e": z,
             "z_e_dot": z, "u": np.array([20.0]), "v": z, "w": z, "p": z, "q": z, "r": z,
             "theta": th, "phi": ph}
    brakes = {"steering": z, "brake_left": z + 0.3, "brake_right": z + 0.3}
    gear = GearModel(QSTOL)
    for k in range(3):
        out = gear.step(FrameInfo(k, k * 0.02, 0.02, mode=MODE_RUN),
                        {"state": state, "cockpit": brakes})["gear/loads"]
    assert out["on_ground"][0, 1:].all()
    c, s_ = np.cos, np.sin
    t, p = th[0], ph[0]
    body_to_earth = np.array([[c(t), s_(t) * s_(p), s_(t) * c(p)],
                              [0.0, c(p), -s_(p)],
                              [-s_(t), c(t) * s_(p), c(t) * c(p)]])
    r = np.stack([out["rx"][0], out["ry"][0], out["rz"][0]])          # (3, legs)
    body = body_to_earth.T @ r
    assert body[0].sum() == pytest.approx(out["x_g"][0], rel=1e-12)
    assert body[1].sum() == pytest.approx(out["y_g"][0], abs=1e-9)
    assert body[2].sum() == pytest.approx(out["z_g"][0], rel=1e-12)
    # the strut force alone is along the leg (body z): turned back it has no x or y share
    strut = body_to_earth @ np.array([0.0, 0.0, -1.0])
    assert np.allclose(body_to_earth.T @ strut, [0.0, 0.0, -1.0])
    # braking acts against the motion: earth x negative, and the body x load too
    assert (out["rx"][0, 1:] < 0).all() and out["x_g"][0] < 0
    printed = body_to_earth @ r                                       # the report's form
    assert abs(printed[2].sum() - body[2].sum()) > 0.01 * abs(body[2].sum())


def test_a_ground_start_begins_in_equilibrium_on_its_gear():
    """A ground start (TAS below 30 kt) trims its CG height and attitude on the gear: at the
    first RUN frame the tires carry the weight (it was 1.045 W at H:MIN) and nothing pitches
    or heaves."""
    from fspk_airframe.trim import InitialValues
    from tests.helpers import QSTOL
    loop = trimmed_loop(InitialValues(tas_kt=0.0, flap_deg=20.0))
    assert loop.get("airframe/trim")["converged"][0]
    loop.frame(MODE_RUN)
    f = loop.get("gear/loads")["tire_force"][0]
    assert f.sum() == pytest.approx(QSTOL["WEIT"], rel=1e-4)
    d = loop.get("airframe/forces")
    assert abs(d["w_dot"][0]) < 1e-3 and abs(d["q_dot"][0]) < 1e-4


# ---- the cockpit (§8, Tables 8.1-8.4, A-1) --------------------------------------------------

TABLE_A1_FLAGS = {   # Table A-1's TASK SWITCH flags, in its order, with its meanings
    "MASTER": "マスター・フラッグ", "DRIVE": "運動計算開始フラッグ",
    "VIEW": "機体前進計算開始フラッグ", "EGSG": "エンジン作動状態フラッグ",
    "KICK": "パルス信号発生フラッグ", "K:PLS": "パルス信号の種類",
    **{n: "ユーザー用スイッチ信号" for n in ("PCSW", "ATSW", "ASSW", "SPSW", "FPCSW", "CCSW",
                                          "UCSW", "PTYPESW", "RCSW", "BCSW", "YDSW", "EFSW",
                                          "DCSLSW", "DCSVSW")},
    "TMRET": "フィール・トリム・モーター・ロック解除完了フラッグ",
    "FELUP": "フィール・トリム上げスイッチ", "FELDN": "フィール・トリム下げスイッチ",
    "BEPUP": "水平安定板後縁上げスイッチ", "BEPDN": "水平安定板後縁下げスイッチ",
    "GRNSW": "地面効果スイッチ", "FBWSW": "フライ・バイ・ワイヤー・モード・スイッチ",
    "INSTSW": "計器信号スイッチ", "DROOP": "エルロン・ドループ・スイッチ",
    "GUST:X": "ステップ状前後突風発生スイッチ", "GUST:Y": "ステップ状上下突風発生スイッチ",
    "GUST:Z": "定常風および擾乱発生スイッチ", "CALMD": "ペン・キャリブレーション信号発生スイッチ",
    "STALL": "失速試験用スイッチ",
    **{n: "ユーザ用スイッチ信号" for n in ("FLAG1", "FLAG2", "FLAG3")}}

MEANINGS = {   # what docs/flags.md must say of each (the report's meaning, in English)
    "MASTER": "cockpit connected", "DRIVE": "motion", "VIEW": "forward motion",
    "EGSG": "engine", "KICK": "pulse", "K:PLS": "pulse kind", "TMRET": "lock released",
    "FELUP": "feel-trim up", "FELDN": "feel-trim down", "BEPUP": "trailing edge up",
    "BEPDN": "trailing edge down", "GRNSW": "ground effect", "FBWSW": "fly-by-wire",
    "INSTSW": "instrument", "DROOP": "droop", "GUST:X": "step gust along body x",
    "GUST:Y": "step gust along body z", "GUST:Z": "steady wind and turbulence",
    "CALMD": "calibration", "STALL": "stall"}


def test_the_flags_are_table_a1s_37_with_fspks_own_beside_them():
    from pathlib import Path

    from fspk_cockpit.switch import FlagSet
    fs = FlagSet.load()
    assert fs.report == list(TABLE_A1_FLAGS)
    assert set(fs.names) - set(fs.report) == {"SCAS", "DCS", "TMFWD", "TMULK", "TMON"}
    rows = {}
    for line in Path("docs/flags.md").read_text().splitlines():
        if line.startswith("| ") and not line.startswith("| flag"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            for name in cells[0].replace(",", " ").split():
                rows[name] = cells[1]
    for name in TABLE_A1_FLAGS:
        assert name in rows, f"docs/flags.md has no row for {name}"
        if name in MEANINGS:
            assert MEANINGS[name] in rows[name], (name, rows[name])
        else:
            assert "user" in rows[name], (name, rows[name])


def cockpit(**flags):
    from fspk_cockpit.model import CockpitModel
    from fspk_cockpit.switch import FlagSet
    from tests.helpers import QSTOL
    return CockpitModel(QSTOL, flags=FlagSet.load(overrides=flags))


def cockpit_frame(m, k, pilot=None, mode=1, engine=None, eas_kt=78.0):
    from fspk_core.contract.model import FrameInfo
    from fspk_core.numerics.units import DEG
    from fspk_core.runtime.core import normalize
    air = normalize("airframe/air", dict(eas=eas_kt * KT), 1)
    tr = normalize("airframe/trim", dict(throttle_pct=50.0, elevator=-2 * DEG, stabilizer=0.0,
                                         flap=40 * DEG, spoiler=0.0), 1)
    return m.step(FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=mode),
                  dict(air=air, trim=tr, pilot=None if pilot is None
                       else normalize("cockpit/pilot", pilot, 1), scas=None, dcs=None,
                       engine=engine))


def flag(out, name):
    f = out["cockpit/flags"]
    return f["values"][f["names"].index(name)]


def test_egsg_reports_an_engine_failure():
    """EGSG (every engine running) follows the engine section, a frame later."""
    from fspk_core.runtime.core import normalize
    m = cockpit(MASTER=1)
    running = np.array([[True, True, True, True]])
    eng = normalize("engine/outputs", dict(n_engines=4, running=running), 1)
    assert flag(cockpit_frame(m, 0, engine=eng, mode=0), "EGSG") == 1
    eng = normalize("engine/outputs", dict(n_engines=4, running=running & [1, 1, 1, 0]), 1)
    assert flag(cockpit_frame(m, 1, engine=eng), "EGSG") == 0
    eng = normalize("engine/outputs", dict(n_engines=4, running=running), 1)
    assert flag(cockpit_frame(m, 2, engine=eng), "EGSG") == 1


def test_kick_by_the_flags_fires_the_pulse_k_pls():
    """KICK = 1 through set_flags fires kind K:PLS with A:PLS, T:PLS (the last pulse
    command's, else 1 unit for 1 s); KICK with no kind chosen is refused."""
    from fspk_core.contract.model import CommandError
    from fspk_core.numerics.units import DEG
    m = cockpit(MASTER=0)
    cockpit_frame(m, 0, mode=0)
    with pytest.raises(CommandError, match="K:PLS"):
        m.check_command("flags", {"names": ["KICK"], "values": [1]})
    args = {"names": ["K:PLS", "KICK"], "values": [9, 1]}
    m.check_command("flags", args)
    m.apply_command("flags", args)
    out = [cockpit_frame(m, k) for k in range(1, 80)]
    elevator = [o["cockpit/controls"]["elevator"][0] for o in out]
    assert max(elevator) - (-2 * DEG) == pytest.approx(1 * DEG, abs=1e-9)      # 1 deg
    assert sum(e > -2 * DEG + 1e-9 for e in elevator) in range(50, 60)          # ~1 s (servo)
    assert flag(out[-1], "KICK") == 0


def test_a_panels_switch_words_set_the_flags_and_the_lamp_words_are_packed():
    from fspk_cockpit.switch import FlagSet
    panel = FlagSet.load(overrides={"GRNSW": 0, "FLAG2": 1, "BEPUP": 1})
    m = cockpit(MASTER=1)
    out = cockpit_frame(m, 0, pilot=dict(panel=True, switch_words=panel.bits()), mode=0)
    assert flag(out, "GRNSW") == 0 and flag(out, "FLAG2") == 1 and flag(out, "BEPUP") == 1
    assert out["cockpit/flags"]["bits"] == panel.bits()
    word0 = panel.bits()[0]
    assert not word0 & (1 << 12) and not word0 & (1 << 13)     # the brakes' bits
    # LAMP:A: trim-set lamps T, H, E and SCASOFF (SCAS not engaged here)
    assert out["cockpit/flags"]["lamp_a"] & 0b1000


def test_fly_by_wire_zeroes_the_pilots_deflections_but_not_the_spoiler_mixing():
    """§8.5 (ii): the pilot's elevator, aileron, rudder deflections are zeroed; the wheel
    still drives the roll spoilers through F:SPMITX (they zeroed the levers before)."""
    from fspk_core.numerics.units import DEG
    m = cockpit(MASTER=1, FBWSW=1)
    out = cockpit_frame(m, 0, pilot=dict(column=0.5, wheel=0.9, pedal=0.5), mode=0)
    c = out["cockpit/controls"]
    assert c["elevator"][0] == pytest.approx(-2 * DEG)
    assert c["aileron"][0] == 0.0 and c["rudder"][0] == 0.0
    assert c["wheel_deg"][0] > 50.0 and c["spoiler_right"][0] > 0.0


def test_cut_off_the_stabilizer_takes_the_trim_and_pulse_only():
    """Table 8.3: with MASTER = 0 BEPUP / BEPDN do not drive the stabilizer."""
    m = cockpit(MASTER=0, BEPUP=1)
    cockpit_frame(m, 0, mode=0)
    assert all(cockpit_frame(m, k)["cockpit/controls"]["stabilizer"][0] == 0.0
               for k in range(1, 50))
    m = cockpit(MASTER=1, BEPUP=1)
    cockpit_frame(m, 0, mode=0)
    assert [cockpit_frame(m, k) for k in range(1, 50)][-1]["cockpit/controls"][
        "stabilizer"][0] < 0.0


def test_the_fpc_lever_is_not_a_throttle():
    """ENGINE reads THRLV alone; FPCLV is an output for a control law."""
    m = cockpit(MASTER=1)
    c = cockpit_frame(m, 0, pilot=dict(throttle=0.5, fpc=1.0), mode=0)["cockpit/controls"]
    assert c["fpc_deg"][0] > 5.0
    assert np.all(c["throttle_engine_pct"][0] == c["throttle_pct"][0])


def test_the_feel_trim_motor_drive_and_limits():
    """Fig. 8.3 (docs/report-gaps.md): in INIT the column neutral gives the trim elevator;
    FELUP asks for the lock (TMULK) and runs (TMON) only once TMRET answers, at
    FEEL_TRIM_RATE, nose up, up to DC:MAX."""
    from fspk_core.numerics.units import DEG
    from tests.helpers import QSTOL
    m = cockpit(MASTER=1)
    c0 = cockpit_frame(m, 0, mode=0)["cockpit/controls"]
    assert c0["elevator"][0] == pytest.approx(-2 * DEG)
    m.apply_command("flags", {"names": ["FELUP"], "values": [1]})
    out = cockpit_frame(m, 1)
    assert flag(out, "TMULK") == 1 and flag(out, "TMON") == 0
    assert out["cockpit/controls"]["feel_trim_deg"][0] == pytest.approx(c0["feel_trim_deg"][0])
    m.apply_command("flags", {"names": ["TMRET"], "values": [1]})
    outs = [cockpit_frame(m, k) for k in range(2, 52)]           # 1 s of running
    assert flag(outs[0], "TMON") == 1 and flag(outs[0], "TMFWD") == 0
    moved = outs[-1]["cockpit/controls"]["feel_trim_deg"][0] - c0["feel_trim_deg"][0]
    assert moved == pytest.approx(50 * 0.02 * m.feel_rate / DEG)
    assert outs[-1]["cockpit/controls"]["elevator"][0] < c0["elevator"][0]   # nose up
    outs = [cockpit_frame(m, k) for k in range(52, 1200)]
    assert outs[-1]["cockpit/controls"]["feel_trim_deg"][0] == pytest.approx(
        QSTOL["DC:MAX"] / DEG)


def test_view_0_holds_the_forward_motion():
    """VIEW (EARTH's input, the forward-motion start): with VIEW = 0 the aircraft flies but
    X_E, Y_E stay where they are; with VIEW = 1 they move on."""
    loop = trimmed_loop(APPROACH, flags={"MASTER": 0, "VIEW": 0})
    x0 = float(loop.get("airframe/state")["x_e"][0])
    h0 = float(loop.get("airframe/state")["h"][0])
    for _ in range(100):
        loop.frame(MODE_RUN)
    st = loop.get("airframe/state")
    assert float(st["x_e"][0]) == x0 and float(st["h"][0]) < h0 - 5.0
    loop.by_name["cockpit"].apply_command("flags", {"names": ["VIEW"], "values": [1]})
    for _ in range(50):
        loop.frame(MODE_RUN)
    assert float(loop.get("airframe/state")["x_e"][0]) > x0 + 30.0
