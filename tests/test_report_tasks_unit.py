"""The report's tasks exactly (issue #24): each deviation found by reading the report against
the code, checked against the report's equation or the physics it describes. Unit tests: the
models in the in-process loop, no ROS."""
import numpy as np
import pytest

from fspk_core.numerics.units import KT
from fspk_core.runtime.core import MODE_RUN

from .helpers import APPROACH, trimmed_loop

pytestmark = pytest.mark.unit

HEADWIND = {"north_kt": -20.0, "gust_z": True, "sigma_u": 1.5}


def test_wind_filters_take_the_true_airspeed():
    """(4.10.1)-(4.10.6) scale by V_TAS (Table 3.1(a): WIND reads TAS): in a 20 kt headwind
    the filters get the airspeed of the frame before, not the ground speed: the airframe's
    wind is, bit for bit, TASK WIND's run beside it on that airspeed, and not the one run on
    the ground speed."""
    import copy
    from tests.helpers import QSTOL
    loop = trimmed_loop(APPROACH, flags={"MASTER": 0, "GUST:Z": 1}, wind=HEADWIND)
    wind = loop.by_name["airframe"].wind
    by_tas, by_ground = copy.deepcopy(wind), copy.deepcopy(wind)
    dcm = ("l1", "l2", "l3", "m1", "m2", "m3", "n1", "n2", "n3")
    for _ in range(50):
        before = loop.get("airframe/air")["tas"].copy()
        st = loop.get("airframe/state")
        ground = np.hypot(st["u"], st["w"])
        assert abs(before[0] - ground[0]) > 8.0          # 20 kt of headwind apart
        loop.frame(MODE_RUN)
        st, air = loop.get("airframe/state"), loop.get("airframe/air")
        want = by_tas.step(loop.dt, before, st["h"], QSTOL["SPAN"], [st[k] for k in dcm],
                           advance=True)
        other = by_ground.step(loop.dt, ground, st["h"], QSTOL["SPAN"], [st[k] for k in dcm],
                               advance=True)
        for k, v in want.items():
            assert air[k].tobytes() == v.tobytes(), k
    assert other["u_wind"][0] != want["u_wind"][0]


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
    # 15 kt across the runway: crabbed into it, the ground track on the runway, no sideslip
    loop = trimmed_loop(APPROACH, flags={"MASTER": 0, "GUST:Z": 1},
                        wind={"west_kt": 15.0, "gust_z": True})
    tr, air, st = (loop.get(t) for t in ("airframe/trim", "airframe/air", "airframe/state"))
    assert tr["converged"][0] and air["tas"][0] / KT == pytest.approx(78.0, abs=0.01)
    crab = np.degrees(np.arcsin(-15.0 / (78.0 * np.cos(np.radians(6.0)))))
    assert np.degrees(st["psi"][0]) == pytest.approx(crab, abs=0.01) and crab < -10.0
    assert abs(st["y_e_dot"][0]) < 1e-6 and abs(air["beta_ref_deg"][0]) < 0.01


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
    # (4.6.8) the short way round: from +179 deg to the -179 deg of this flow from behind
    # (w < 0 now) is +2 deg in the frame, not -358 (a parked aircraft in a crosswind)
    was = np.radians([179.0]) + z
    flipped, _, _ = tasks.flow_angles(air(-10.0, -0.35, p=0.0), QSTOL, was, z, 0.02, False)
    now = flipped["alpha_ref_deg"][0]
    assert now < -170.0
    assert np.degrees(flipped["alpha_dot"][0]) * 0.02 == pytest.approx(now + 360.0 - 179.0)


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
    state = {**dcm, "h": np.array([2.7]), "x_e": np.array([300.0]), "y_e": z,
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


# ---- the instruments (§9) -------------------------------------------------------------------

def instruments(steps=1, drive=1, state=None, air=None, forces=None, cockpit=None, gear=None,
                flags=None):
    """The instruments model held at one input for `steps` frames; its last outputs."""
    from fspk_core.contract.model import FrameInfo
    from fspk_core.runtime.core import normalize
    from fspk_instruments.model import InstrumentsModel
    from tests.helpers import QSTOL
    m = InstrumentsModel(QSTOL)
    fl = flags or {"INSTSW": 1, "STALL": 1, "MASTER": 1}
    inputs = dict(
        state=normalize("airframe/state", {"n3": 1.0, "h": 100.0, "z_e": -100.0,
                                           "x_e": -1000.0, **(state or {})}, 1),
        air=normalize("airframe/air", {"tas": 40.0, "mach": 0.12, "pressure": 101325.0,
                                       **(air or {})}, 1),
        gear=normalize("gear/loads", gear or {}, 1),
        aero=normalize("aero/coefficients", dict(alpha_max_deg=14.0), 1),
        engine=normalize("engine/outputs", dict(n_engines=4), 1),
        cockpit=normalize("cockpit/controls", cockpit or {}, 1),
        flags={"names": list(fl), "values": np.array([list(fl.values())])},
        forces=normalize("airframe/forces", forces or {"a_z": -9.80665}, 1))
    for k in range(steps):
        out = m.step(FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=0 if (k == 0 or drive == 0)
                               else 1), inputs)
    return out["instruments/signals"], QSTOL


def test_nz_ball_and_needle_in_a_steady_turn_match_the_rigid_body():
    """A coordinated 30 deg turn at 40 m/s: at the cockpit X_C/P ahead of the CG the
    specific force is a_CG + w x (w x r) (no angular acceleration), so (9.2.9) reads
    -(A_Z + P R X_C/P)/g (the printed (Q' - R Q) gave -(A_Z - R Q X)), the ball
    atan((A_Y + P Q X) / |A_Z + P R X|); the turn needle's rate gyro reads the body rate R,
    not the turn rate (15 % more at 30 deg of bank)."""
    g = 9.80665
    phi, theta, v = np.radians(30.0), np.radians(4.0), 40.0
    omega = g * np.tan(phi) / v
    p, q, r = -omega * np.sin(theta), omega * np.sin(phi) * np.cos(theta), \
        omega * np.cos(phi) * np.cos(theta)
    az = -g * np.cos(theta) / np.cos(phi)
    sig, c = instruments(steps=300, state=dict(phi=phi, theta=theta, p=p, q=q, r=r,
                                               psi_dot=omega),
                         forces=dict(a_z=az, a_y=0.0, q_dot=0.0, r_dot=0.0))
    x = c["X:CP"]
    assert sig["n_z"][0] == pytest.approx(-(az + p * r * x) / g, rel=1e-9)
    assert sig["ball_angle"][0] == pytest.approx(np.arctan(p * q * x / abs(az + p * r * x)),
                                                 abs=1e-9)
    assert sig["turn_needle"][0] == pytest.approx(r, rel=1e-6)
    assert omega / r == pytest.approx(1.0 / (np.cos(phi) * np.cos(theta)))


def test_flow_ind_reads_the_cg_sideslip_and_filters_alpha_max():
    """FLOW:IND: BET:IN from BET:DG (beta at the CG, UNIT:CNV), not the reference point's;
    AMX:IN through its first-order filter like the other six."""
    sig, _ = instruments(steps=1, air=dict(beta_body=np.radians(2.0), beta_ref_deg=5.0))
    assert sig["beta_ind_deg"][0] == pytest.approx(2.0)
    from fspk_core.contract.model import FrameInfo
    from fspk_core.runtime.core import normalize
    from fspk_instruments.model import InstrumentsModel
    from tests.helpers import QSTOL
    m = InstrumentsModel(QSTOL)
    base = dict(state=normalize("airframe/state", {"n3": 1.0}, 1),
                air=normalize("airframe/air", {"tas": 40.0, "pressure": 101325.0}, 1),
                gear=normalize("gear/loads", {}, 1), engine=normalize("engine/outputs",
                                                                      dict(n_engines=4), 1),
                cockpit=normalize("cockpit/controls", {}, 1), forces=None,
                flags={"names": ["INSTSW"], "values": np.array([[1]])})
    m.step(FrameInfo(0, 0.0, 0.02, mode=0), {**base, "aero": normalize(
        "aero/coefficients", dict(alpha_max_deg=14.0), 1)})
    out = m.step(FrameInfo(1, 0.02, 0.02, mode=1), {**base, "aero": normalize(
        "aero/coefficients", dict(alpha_max_deg=10.0), 1)})["instruments/signals"]
    assert 10.0 < out["alpha_max_ind_deg"][0] < 14.0                # lagging, not a step


def test_trim_ind_led_ground_lamp_and_the_cockpits_levers_in_init():
    """TRIM:IND (docs/report-gaps.md): in INIT with the cockpit connected the pointers show
    the levers DT:CP, DE:CP, DF:CP, DH:CP; in RUN the thrust and the surfaces. LED:AO reads
    UO [kt] in INIT (the state's u: the trim point there) and sqrt(U:RMS) in RUN; GRND
    when a wheel is loaded."""
    from fspk_core.numerics.units import DEG
    ck = dict(throttle_cp_pct=40.0, elevator_cp_deg=-3.0, flap_cp_deg=60.0,
              stabilizer_cp_deg=-1.0, elevator=-1.0 * DEG, flap=80.0 * DEG, stabilizer=0.0)
    init, _ = instruments(steps=1, drive=0, cockpit=ck, state=dict(u=40.0, z_e=-150.0,
                                                                   h=150.0))
    assert init["power_left"][0] == pytest.approx(0.4) and init["elevator_deg"][0] == -3.0
    assert init["flap_deg"][0] == 60.0 and init["stabilizer_deg"][0] == -1.0
    assert init["led_ao"][0] == pytest.approx(40.0 / KT)
    assert not init["ground"][0]
    run, _ = instruments(steps=3, drive=1, cockpit=ck, air=dict(u_rms=2.25),
                         gear=dict(tire_force=np.array([0.0, 1000.0, 0.0])))
    assert run["elevator_deg"][0] == pytest.approx(-1.0) and run["flap_deg"][0] == 80.0
    assert run["led_ao"][0] == pytest.approx(1.5) and run["ground"][0]
    assert list(run["gear_lamp"][0]) == [False, True, False]


# ---- TRIM:SET's and ENGINE's other inputs (Table 3.1) -------------------------------------

def test_trim_set_takes_the_flap_from_the_cockpit_or_less_the_autopilots():
    """§4.9 (i), Table 3.1: the initial flap from the card reader (the request) less what an
    engaged DCS commands on it, so that the surface is at the request; or, `from_cockpit`
    with MASTER = 1, the cockpit's flap lever DF:CP."""
    from dataclasses import replace

    from fspk_core.contract.model import SectionModel
    from fspk_core.contract.protocol import InputSpec

    class Flaps(SectionModel):            # a DCS that holds 2 deg of flap
        name, inputs, outputs = "dcs", (InputSpec("state", "airframe/state", 0),), \
            ("autopilot/dcs",)

        def step(self, frame, inputs):
            return {"autopilot/dcs": {"flap": np.radians([2.0])}}

    class Lever(SectionModel):            # a pilot with the flap lever at its 60 deg detent
        name, inputs, outputs = "pilot", (InputSpec("state", "airframe/state", 0),), \
            ("cockpit/pilot",)

        def step(self, frame, inputs):
            return {"cockpit/pilot": {"flap_lever": np.array([0.75]),
                                      "throttle": np.array([0.6])}}
    loop = trimmed_loop(APPROACH, flags={"MASTER": 0, "DCS": 1}, extra=[Flaps()])
    assert np.degrees(loop.get("airframe/trim")["flap"][0]) == pytest.approx(78.0)
    assert np.degrees(loop.get("cockpit/controls")["flap"][0]) == pytest.approx(80.0)
    loop = trimmed_loop(replace(APPROACH, from_cockpit=True), flags={"MASTER": 1},
                        extra=[Lever()], max_frames=5)
    assert np.degrees(loop.get("airframe/trim")["flap"][0]) == pytest.approx(60.0)


def test_the_engine_idles_at_f_tidl_and_bleeds_by_the_flap():
    """ENGINE's F:TIDL (idle thrust at the throttle's stop) and F:BLEED (k_B of (7.1.3)
    from the USB flap): the lever's stop gives idle thrust, and flaps 80 lose more to bleed
    than flaps up."""
    from fspk_core.contract.model import FrameInfo
    from fspk_engine.model import EngineModel
    from tests.helpers import QSTOL

    def thrust(throttle, flap_deg):
        m = EngineModel(QSTOL)
        ins = {"state": {"z_e": np.array([-100.0])},
               "air": {"mach": np.array([0.0]), "qbar_s": np.array([1.0e5])},
               "cockpit": {"throttle_engine_pct": np.full((1, 4), throttle),
                           "flap": np.radians([flap_deg])}, "forces": None}
        return m.step(FrameInfo(0, 0.0, 0.02, mode=0), ins)["engine/outputs"], m
    idle, m = thrust(0.0, 0.0)
    full, _ = thrust(100.0, 0.0)
    assert idle["thrust_level"][0, 0] == pytest.approx(float(m.idle(np.array([0.0]))[0]))
    assert 0.03 < idle["thrust"][0] / full["thrust"][0] < 0.08
    full80, _ = thrust(100.0, 80.0)
    assert full80["thrust"][0] < full["thrust"][0]
    assert full80["f_g_max"][0] / full["f_g_max"][0] == pytest.approx(0.97 / 0.99)


def test_every_table_3_1_variable_has_its_carrier_in_the_traceability_page():
    """docs/traceability.md's second part: every input and output of every task of Table 3.1
    with what carries it, and that part is tools/traceability_io.py's output."""
    import importlib.util
    from pathlib import Path
    spec = importlib.util.spec_from_file_location("traceability_io", "tools/traceability_io.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    rows = tool.carrier_table()
    assert len({t for _, t, _, _, _ in rows}) == 36 and len(rows) > 900
    assert [(t, s) for _, t, _, s, by in rows if not by] == []
    page = Path("docs/traceability.md").read_text()
    assert tool.MARKER in page and page.split(tool.MARKER)[1] == tool.render(rows).split(
        tool.MARKER)[1]


# ---- any initial state (issue #20, first part) ----------------------------------------------

def test_a_state_start_begins_exactly_at_the_given_state():
    """`initial: {trim: false, ...}`: no trim; the first RUN frame starts from the given
    velocity (here as the airspeed with alpha and beta), rates, attitude and position."""
    from fspk_airframe.trim import initial_values
    iv = initial_values({"trim": False, "tas_kt": 120.0, "alpha_deg": 10.0, "beta_deg": 5.0,
                         "p_deg_s": 30.0, "q_deg_s": -10.0, "r_deg_s": 5.0, "phi_deg": 60.0,
                         "theta_deg": 20.0, "psi_deg": -45.0, "x_m": -3000.0, "h_m": 1500.0,
                         "throttle_pct": 40.0})
    loop = trimmed_loop(iv, max_frames=3)
    tr = loop.get("airframe/trim")
    assert tr["converged"][0] and tr["status"] == "converged"
    assert tr["throttle_pct"][0] == 40.0
    st = loop.get("airframe/state")
    v = 120.0 * KT
    a, b = np.radians(10.0), np.radians(5.0)
    want = dict(u=v * np.cos(a) * np.cos(b), v=v * np.sin(b), w=v * np.sin(a) * np.cos(b),
                p=np.radians(30.0), q=np.radians(-10.0), r=np.radians(5.0), phi=np.radians(60.0),
                theta=np.radians(20.0), psi=np.radians(-45.0), x_e=-3000.0, z_e=-1500.0)
    for k, value in want.items():
        assert st[k][0] == pytest.approx(value, abs=1e-9), k
    loop.frame(MODE_RUN)
    st = loop.get("airframe/state")
    assert st["phi"][0] == pytest.approx(np.radians(60.0) + 0.02 * np.radians(30.0), abs=2e-3)


@pytest.mark.parametrize("initial, words", [
    ({"trim": False, "u_m_s": 50.0, "tas_kt": 90.0}, "not both"),
    ({"trim": False, "p_deg_s": 3.0}, "needs its velocity"),
    ({"trim": False, "u_m_s": float("nan")}, "u_m_s must be a finite number"),
    ({"trim": False, "u_m_s": 50.0, "theta_deg": 95.0}, "theta_deg must be a finite number in [-90, 90], got 95.0"),
    ({"trim": False, "u_m_s": 50.0, "gamma_deg": -3.0}, "unknown key(s) gamma_deg"),
    ({"trim": "no", "u_m_s": 50.0}, "trim must be true or false"),
    ({"tas_kt": 78.0, "p_deg_s": 3.0}, "unknown key(s) p_deg_s"),
])
def test_a_bad_initial_state_is_refused_naming_the_key(tmp_path, initial, words):
    import yaml

    from fspk_core.commands.scenario import ScenarioError, load_scenario
    doc = yaml.safe_load(open("config/scenarios/approach_engine_failure.yaml"))
    doc["initial"] = initial
    path = tmp_path / "state.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError) as e:
        load_scenario(path)
    assert "state.yaml: initial" in str(e.value) and words in str(e.value), str(e.value)


def test_a_batch_spreads_the_turbulence_intensity_over_its_members():
    """`fspk batch --vary wind.sigma_u=0:1.9`: G:VOL one per member (it raised on the array
    before); the member at 0 flies in still air, the other in turbulence."""
    from fspk_core.commands.batch import build, fly, parse_vary
    from fspk_core.commands.scenario import load_scenario
    scn = load_scenario("config/scenarios/approach_engine_failure.yaml", duration_s=2.0)
    loop, _ = build(scn, 2, parse_vary(["wind.sigma_u=0:1.9"], 2))
    fly(loop, scn, record=False)
    air = loop.get("airframe/air")
    assert air["u_wind"][0] == 0.0 and air["w_wind"][0] == 0.0
    assert air["u_wind"][1] != 0.0 and air["w_wind"][1] != 0.0
