"""The fspk command's forms other tools depend on, and its exit statuses."""
import json
import subprocess
import sys

import pytest

pytestmark = pytest.mark.unit


def fspk(*args):
    return subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", *args], capture_output=True,
                          text=True, timeout=120)


def test_help_lists_the_commands():
    out = fspk("--help").stdout
    for cmd in ("run", "trim", "atmosphere", "check", "gyro-horizon", "report", "batch",
                "linearize", "modes", "envelope", "verify"):
        assert cmd in out


def test_atmosphere_json_and_range():
    r = fspk("atmosphere", "--alt-m", "5000")
    d = json.loads(r.stdout)
    assert r.returncode == 0 and set(d) == {"alt_m", "T_K", "p_Pa", "rho_kg_m3", "a_m_s"}
    assert d["rho_kg_m3"] == pytest.approx(0.73643, rel=1e-3)
    bad = fspk("atmosphere", "--alt-m", "50000")
    assert bad.returncode == 2 and "outside" in bad.stderr and "Traceback" not in bad.stderr


def test_trim_json():
    r = fspk("trim", "--aircraft", "qstol", "--tas-kt", "78", "--gamma-deg", "-6", "--h-ft",
             "500", "--flap-deg", "80")
    d = json.loads(r.stdout)
    assert r.returncode == 0 and d["converged"] is True
    for key in ("U0", "W0", "theta0", "throttle", "elevator", "residuals"):
        assert key in d
    bad = fspk("trim", "--tas-kt", "60", "--gamma-deg", "0", "--h-ft", "1000")
    assert bad.returncode == 1 and json.loads(bad.stdout)["converged"] is False


def test_gyro_horizon_form():
    r = fspk("gyro-horizon", "--c", "0.04", "--case", "constant-aoa", "--t", "1.0")
    d = json.loads(r.stdout)
    assert r.returncode == 0 and d["t"] == 1.0
    assert d["error_rad"] == pytest.approx(4.022e-3, rel=0.01)
    assert {"x_rad", "y_rad", "error_rad"} <= set(d)


def test_check_qstol():
    r = fspk("check", "qstol")
    assert r.returncode == 0 and "aircraft qstol: ok" in r.stdout


def test_bad_scenario_exits_2_naming_file_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\naircraft: qstol\nduration_s: 5\ninitial: {tas_kt: 78, "
                   "flap_deg: 200}\n")
    r = fspk("run", str(bad), "--out", str(tmp_path / "out"))
    assert r.returncode == 2 and "bad.yaml" in r.stderr and "flap_deg" in r.stderr
    bad.write_text("name: x\naircraft: qstol\nduration_s: 5\ninitial: {tas_kt: 78}\n"
                   "events: [{t: 1, engine_failure: {engine: 7}}]\n")
    r = fspk("run", str(bad), "--out", str(tmp_path / "out"))
    assert r.returncode == 2 and "engine must be 1..4" in r.stderr
    bad.write_text("name: x\naircraft: qstol\nduration_s: 5\ninitial: {tas_kt: 78}\nspeed: 3\n")
    r = fspk("run", str(bad), "--out", str(tmp_path / "out"))
    assert r.returncode == 2 and "unknown key(s) speed" in r.stderr
    assert not (tmp_path / "out").exists()              # no node started


def test_set_and_report_refuse_bad_input(tmp_path):
    """--set takes only the batch's keys and finite numbers, checked like the file's own
    values; fspk report needs a run's folder. Each exits 2 naming what, nothing started."""
    scn = "config/scenarios/approach_engine_failure.yaml"
    for item, words in (("initial.mass_kg=1", "KEY is one of"), ("initial.tas_kt=fast",
                        "KEY=NUMBER"), ("wind.sigma_u=nan", "finite"),
                        ("initial.flap_deg=200", "flap_deg")):
        r = fspk("run", scn, "--set", item, "--out", str(tmp_path / "out"))
        assert r.returncode == 2 and words in r.stderr, (item, r.stderr)
    assert not (tmp_path / "out").exists()
    r = fspk("report", str(tmp_path))
    assert r.returncode == 2 and "not a run's folder" in r.stderr
    taken = tmp_path / "a_file"
    taken.write_text("")
    r = fspk("batch", scn, "--n", "1", "--out", str(taken))
    assert r.returncode == 2 and f"--out {taken}: exists and is not a folder" in r.stderr


SCENARIO_HEAD = "name: x\nduration_s: 10\n"
INITIAL = "initial: {tas_kt: 140, gamma_deg: 0, h0_ft: 3000, flap_deg: 20}\n"
POINT = ("--tas-kt", "78", "--gamma-deg", "-6", "--h-ft", "500", "--flap-deg", "75")


@pytest.mark.parametrize("files, args, words", [
    ({"s.yaml": SCENARIO_HEAD + "aircraft: nope\n" + INITIAL}, ("run", "s.yaml"),
     "aircraft 'nope': no folder"),
    ({"s.yaml": SCENARIO_HEAD + "aircraft: qstol\n" + INITIAL
      + "events: [{t: 3, engine_failure: {engine: 9}}]\n"},
     ("run", "s.yaml", "--duration", "0.5"), "event at t=3 s: engine_failure: engine must be 1..4"),
    ({"s.yaml": SCENARIO_HEAD + "aircraft: qstol\n"
      + "initial: {tas_k: 140, gamma_deg: 0, h0_ft: 3000}\n"}, ("run", "s.yaml"),
     "unknown key(s) tas_k (did you mean tas_kt?)"),
    ({"s.yaml": SCENARIO_HEAD + "aircraft: ./broken\n" + INITIAL,
      "broken/constants.yaml": "aircraft: broken\nunits: report\n["},
     ("run", "s.yaml"), "broken"),
    ({}, ("trim", "--aircraft", "nope", *POINT), "aircraft 'nope': no folder"),
    ({}, ("linearize", "--aircraft", "nope", *POINT), "aircraft 'nope': no folder"),
    ({}, ("modes", "--aircraft", "nope", *POINT, "--category", "C"), "aircraft 'nope'"),
    ({}, ("envelope", "--aircraft", "nope"), "aircraft 'nope': no folder"),
    ({}, ("verify", "nope.yaml"), "nope.yaml: no such verification case"),
    ({}, ("report", "nope"), "not a run's folder"),
    ({}, ("replay", "nope", "--inputs"), "nope: not a bag folder"),
    ({}, ("replay", "nope", "--inputs", "--domain", "300"), "--domain must be 0..101"),
    ({}, ("node", "nope:Nope"), "cannot import 'nope'"),
    ({}, ("node", "scas", "--options", "{"), "--options: not JSON"),
    ({}, ("node", "scas", "--domain", "-1"), "--domain must be 0..101"),
    ({}, ("param", "set", "scas", "k_q", "1", "--domain", "102"), "--domain must be 0..101"),
    ({}, ("bench", "--nope"), "unrecognized arguments: --nope"),
    ({}, ("batch", "config/scenarios/checkout_pulses.yaml", "--n", "2", "--workers", "3",
          "--out", "b"), "--workers must be 1..2"),
])
def test_bad_input_exits_2_named_with_no_traceback_and_nothing_flown(tmp_path, monkeypatch,
                                                                      capsys, files, args,
                                                                      words):
    """Round 3 of bad input (issue #33): every command, a bad aircraft, file or option —
    exit 2, the reason named, no traceback, nothing printed as flying."""
    from pathlib import Path
    repo = Path(__file__).resolve().parents[1]
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "config").symlink_to(repo / "config")
    # in this process (the command's main, as the console script calls it): an uncaught
    # exception fails the test as a traceback would
    from fspk_core.commands.cli import main
    try:
        code = main(list(args))
    except SystemExit as e:                     # argparse's own refusals
        code = e.code
    out, err = capsys.readouterr()
    assert code == 2 and words in err, (args, out, err)
    assert "flying" not in out
