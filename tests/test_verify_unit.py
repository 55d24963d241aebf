"""Unit tests (no ROS) of verification's parts: the rigid body's data and aerodynamics, the
independent reference, and the checks of case files (docs/verification.md,
docs/aircraft-format.md)."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fspk_aero import rigid_body
from fspk_airframe import tasks
from fspk_core.commands.scenario import ScenarioError, load_scenario
from fspk_core.commands.verify.cases import CaseError, load_case
from fspk_core.commands.verify.reference import (ReferenceError, RigidBody, integrate,
                                                 nasa_csv)
from fspk_core.data.aircraft import DataError, load_constants, rigid_body_coefficients
from fspk_core.numerics.units import G0

pytestmark = pytest.mark.unit

ROOT = Path(__file__).resolve().parent.parent
BRICK = ROOT / "config/verify/aircraft/nasa_brick_damped"
CASE2 = ROOT / "config/verify/nasa_case_02_tumbling_brick.yaml"


def _body(tmp_path, constants: str, extra: str = "") -> Path:
    folder = tmp_path / "body"
    folder.mkdir(exist_ok=True)
    (folder / "constants.yaml").write_text(f"body: rigid\nconstants: {{{constants}}}\n{extra}")
    return folder


GOOD = "WEIT: 10.0, IX: 1.0, IY: 2.0, IZ: 3.0, IXZ: 0.0, S: 1.0, MAC: 1.0, SPAN: 2.0"


def test_a_rigid_body_needs_no_transport_data(tmp_path):
    c = load_constants(str(_body(tmp_path, GOOD)))
    assert c["MASS"] == pytest.approx(10.0) and c["XCG"] == 0.0 and c["ZCG"] == 0.0
    assert "LXGN" not in c.values and "NENG" not in c.values
    assert rigid_body_coefficients(str(tmp_path / "body")) == {
        k: 0.0 for k in ("C_D", "C_L", "C_Y", "C_l", "C_m", "C_n", "C_lp", "C_mq", "C_nr")}
    out = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "check",
                          str(tmp_path / "body")], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "a rigid body" in out.stdout


@pytest.mark.parametrize("constants, extra, message", [
    (GOOD.replace("SPAN: 2.0", "SPAN: 2.0, NENG: 4"), "", "unknown key(s) NENG"),
    (GOOD.replace(", SPAN: 2.0", ""), "", "missing key(s) SPAN"),
    (GOOD.replace("IX: 1.0", "IX: -1.0"), "", "IX: inertia must be positive"),
    (GOOD.replace("IXZ: 0.0", "IXZ: 2.0"), "", "IXZ"),
    (GOOD.replace("S: 1.0", "S: .nan"), "", "S: must be a finite number"),
    (GOOD, "coefficients: {C_X: 1.0}", "coefficients: unknown key(s) C_X"),
    (GOOD, "coefficients: {C_D: .inf}", "coefficients: C_D: a finite number"),
    (GOOD, "coefficients: [1, 2]", "coefficients: a mapping"),
])
def test_bad_rigid_body_data_is_named(tmp_path, constants, extra, message):
    folder = _body(tmp_path, constants, extra)
    with pytest.raises(DataError, match="constants.yaml") as e:
        load_constants(str(folder))
        rigid_body_coefficients(str(folder))
    assert message in str(e.value)


@pytest.mark.parametrize("text, message", [
    (f"body: brick\nconstants: {{{GOOD}}}\n", "body: 'aircraft'"),
    (f"constants: {{{GOOD}}}\ncoefficients: {{C_D: 1}}\n", "only a rigid body"),
    (f"body: rigid\nunits: si\nconstants: {{{GOOD}}}\n", "units: 'report'"),
    (f"body: rigid\nmass: 3\nconstants: {{{GOOD}}}\n", "unknown key(s) mass"),
])
def test_the_file_s_own_keys_are_checked(tmp_path, text, message):
    """body, units, coefficients and nothing else beside the constants and limits."""
    folder = _body(tmp_path, GOOD)
    (folder / "constants.yaml").write_text(text)
    with pytest.raises(DataError) as e:
        load_constants(str(folder))
    assert message in str(e.value)


def test_a_scenario_refuses_a_rigid_body(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(f"name: s\naircraft: {BRICK}\nduration_s: 1.0\n"
                    "initial: {trim: false, u_m_s: 0.0, h_m: 1000.0}\n")
    with pytest.raises(ScenarioError, match="is a rigid body .* `fspk verify"):
        load_scenario(path)


def test_rigid_body_aero_through_airforce_gives_the_forces_meant():
    """Drag along the whole relative wind, damping moments about the body axes: the
    coefficients in the report's convention, turned by AIRFORCE (4.7.1)-(4.7.6)."""
    c = load_constants(str(BRICK))
    coef = {**rigid_body_coefficients(str(BRICK)), "C_L": 0.3, "C_Y": 0.1, "C_m": 0.05}
    u, v, w, p, q, r = 30.0, -12.0, 45.0, 0.4, -0.7, 1.1
    tas = math.sqrt(u * u + v * v + w * w)
    alpha = math.atan2(w, u)
    air = {"tas": tas, "u_a": u, "v_a": v, "w_a": w, "p_a": p, "q_a": q, "r_a": r,
           "cos_alpha": math.cos(alpha), "sin_alpha": math.sin(alpha)}
    k = rigid_body.coefficients(coef, air, c)
    rho = 0.5
    qs = 0.5 * rho * tas * tas * c["S"]
    f = tasks.air_forces(tuple(k[n] for n in ("c_l", "c_d", "c_m", "c_y", "c_roll", "c_n")),
                         qs, air["cos_alpha"], air["sin_alpha"], c)
    vel = np.array([u, v, w])
    lift = np.array([w, 0.0, -u]) / math.hypot(u, w)
    want = qs * (-0.01 * vel / tas + 0.3 * lift + np.array([0.0, 0.1, 0.0]))
    assert [f["x_a"], f["y_a"], f["z_a"]] == pytest.approx(want.tolist(), rel=1e-12)
    b, cbar, damp = c["SPAN"], c["MAC"], 0.25 * rho * tas * c["S"]
    assert f["l_a"] == pytest.approx(-damp * b * b * p, rel=1e-12)
    assert f["m_a"] == pytest.approx(qs * cbar * 0.05 - damp * cbar * cbar * q, rel=1e-12)
    assert f["n_a"] == pytest.approx(-damp * b * b * r, rel=1e-12)
    assert set(rigid_body.coefficients(coef, {**air, "tas": 0.0}, c).values()) == {0.0}


def test_the_reference_integrates_free_fall_and_torque_free_spin_exactly():
    coef = {k: 0.0 for k in ("C_D", "C_L", "C_Y", "C_l", "C_m", "C_n", "C_lp", "C_mq", "C_nr")}
    body = RigidBody(2.0, 1.0, 2.0, 3.0, 0.0, 1.0, 1.0, 1.0, coef)
    state = dict(u=0.0, v=0.0, w=0.0, p=0.0, q=0.0, r=0.5, phi=0.0, theta=0.0, psi=0.0,
                 x_e=0.0, y_e=0.0, z_e=-1000.0)
    ref = integrate(body, state, 4.0, 0.02)
    assert ref["h_m"][-1] == pytest.approx(1000.0 - 0.5 * G0 * 16.0, abs=1e-9)
    assert ref["h_dot_m_s"][-1] == pytest.approx(-G0 * 4.0, abs=1e-9)
    # a spin about a principal axis stays there: r constant, psi = r t
    assert np.allclose(ref["r_deg_s"], math.degrees(0.5))
    assert ref["psi_deg"][-1] == pytest.approx(math.degrees(2.0), abs=1e-9)
    # Euler's equations conserve the energy and the angular momentum of a tumbling body
    tumble = integrate(body, {**state, "p": 0.3, "q": 0.6, "r": 0.2}, 10.0, 0.02)
    w = np.radians([tumble["p_deg_s"], tumble["q_deg_s"], tumble["r_deg_s"]])
    energy = 0.5 * (1.0 * w[0] ** 2 + 2.0 * w[1] ** 2 + 3.0 * w[2] ** 2)
    momentum = np.sqrt(w[0] ** 2 + (2.0 * w[1]) ** 2 + (3.0 * w[2]) ** 2)
    assert np.ptp(energy) < 1e-9 * energy[0] and np.ptp(momentum) < 1e-9 * momentum[0]


def test_the_nasa_csv_reads_in_fspk_units(tmp_path):
    ref = nasa_csv(ROOT / "config/verify/reference/Atmos_02_sim_01.csv")
    assert ref["t"][-1] == pytest.approx(30.0) and len(ref["t"]) == 301
    assert ref["h_m"][0] == pytest.approx(9144.0)
    assert ref["p_deg_s"][0] == pytest.approx(10.0) and ref["r_deg_s"][0] == pytest.approx(30.0)
    bad = tmp_path / "bad.csv"
    bad.write_text("time,altitudeMsl_ft\n0.0,30000\n0.1,abc\n")
    with pytest.raises(ReferenceError, match="line 3: not a number"):
        nasa_csv(bad)
    with pytest.raises(ReferenceError, match="time"):
        (tmp_path / "empty.csv").write_text("a,b\n1,2\n")
        nasa_csv(tmp_path / "empty.csv")


def _case(tmp_path, text: str) -> Path:
    path = tmp_path / "case.yaml"
    path.write_text(text)
    return path


BASE = f"""name: c
aircraft: {BRICK}
dt: 0.02
duration_s: 1.0
initial: {{h_m: 1000.0}}
references:
  - kind: integrated
    tolerances: {{h_m: [0.1, "why"]}}
"""


def test_the_shipped_cases_load():
    case = load_case(CASE2)
    assert case.frames == 1500 and [r.kind for r in case.references] == ["integrated",
                                                                         "nasa_csv"]
    assert all(t.why for r in case.references for t in r.tolerances)


@pytest.mark.parametrize("change, message", [
    (("name: c", "name: c\nseed: 3"), "unknown key(s) seed"),
    ((f"aircraft: {BRICK}", "aircraft: qstol"), "not a rigid body"),
    ((f"aircraft: {BRICK}", "aircraft: ./nowhere"), "aircraft:"),
    (("dt: 0.02", "dt: 0.0"), "dt: a number"),
    (("duration_s: 1.0", "duration_s: 1.001"), "not a whole number of frames"),
    (("{h_m: 1000.0}", "{h_m: 1000.0, trim: true}"), "trim"),
    (("{h_m: 1000.0}", "{h_m: -5.0}"), "h_m must be a finite number"),
    (("{h_m: 1000.0}", "{h_m: 1000.0, u_m_s: 1.0, tas_kt: 3.0}"), "not both"),
    (("kind: integrated", "kind: analytic"), "kind: one of integrated, nasa_csv"),
    (('{h_m: [0.1, "why"]}', '{h_m: [0.1, ""]}'), "h_m: [largest difference > 0, why]"),
    (('{h_m: [0.1, "why"]}', '{alt: [0.1, "why"]}'), "alt: unknown"),
    (("kind: integrated", "kind: nasa_csv\n    file: missing.csv"), "no such file"),
])
def test_bad_case_files_are_named(tmp_path, change, message):
    path = _case(tmp_path, BASE.replace(*change))
    with pytest.raises(CaseError) as e:
        load_case(path)
    assert str(path) in str(e.value) and message in str(e.value)


def test_verify_names_a_bad_case_and_exits_2(tmp_path):
    path = _case(tmp_path, BASE.replace("kind: integrated", "kind: analytic"))
    out = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "verify", str(path)],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "kind: one of" in out.stderr
    assert "Traceback" not in out.stderr
