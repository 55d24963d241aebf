"""Graph test: `fspk verify` flies NASA TM-2015-218675's atmospheric cases 1, 2, 3 and 6
through the real airframe node over DDS (the test kit's mocked neighbours) and every
variable stays within its case file's tolerance (docs/verification.md)."""
import json
import subprocess
import sys
import pytest

pytestmark = pytest.mark.graph

EXPECTED = {"nasa_case_01_dropped_sphere": {"h_m", "h_dot_m_s", "tas_m_s"},
            "nasa_case_02_tumbling_brick": {"phi_deg", "theta_deg", "psi_deg", "p_deg_s",
                                            "q_deg_s", "r_deg_s", "h_m", "h_dot_m_s"},
            "nasa_case_03_damped_brick": {"phi_deg", "theta_deg", "psi_deg", "p_deg_s",
                                          "q_deg_s", "r_deg_s", "h_m", "h_dot_m_s"},
            "nasa_case_06_sphere_with_drag": {"h_m", "h_dot_m_s", "tas_m_s"}}


def test_the_nasa_suite_passes_through_the_airframe_node(tmp_path):
    r = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "verify", "--json",
                        "--plot", str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    result = json.loads(r.stdout)
    assert result["passed"] is True
    by_stem = {c["file"].rsplit("/", 1)[-1].removesuffix(".yaml"): c for c in result["cases"]}
    assert set(by_stem) == set(EXPECTED)
    for stem, variables in EXPECTED.items():
        case = by_stem[stem]
        assert case["frames"] == 1500 and case["passed"]
        assert {row["variable"] for row in case["rows"]} == variables
        for row in case["rows"]:
            assert row["max_abs_diff"] <= row["tolerance"] and row["why"]
    # case 2 against NASA's own simulation: the brick's rates agree to the integrator's
    # error, the Euler angles to the earth's rotation, the fall to the gravity model
    nasa = {row["variable"]: row for row in by_stem["nasa_case_02_tumbling_brick"]["rows"]
            if row["reference"] == "nasa_csv"}
    assert all(nasa[v]["max_abs_diff"] < 0.01 for v in ("p_deg_s", "q_deg_s", "r_deg_s"))
    assert 0.05 < nasa["phi_deg"]["max_abs_diff"] < 0.2
    assert 15.0 < nasa["h_m"]["max_abs_diff"] < 27.0
    assert sorted(p.name for p in tmp_path.glob("verify_*.png")) == sorted(
        f"verify_{s}.png" for s in EXPECTED)
