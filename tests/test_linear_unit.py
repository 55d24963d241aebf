"""fspk linearize and fspk modes (no ROS): the linear model at a trim point against the
nonlinear models, and the modes with their MIL-F-8785C levels."""
import numpy as np
import pytest

from fspk_core.commands.linear import INPUTS, STATES, linearize, modes, trim_point
from fspk_core.numerics.units import DEG

pytestmark = pytest.mark.unit

APPROACH = ("qstol", 78.0, -6.0, 500.0, 80.0)
CRUISE = ("qstol", 160.0, 0.0, 5000.0, 0.0)


@pytest.fixture(scope="module")
def approach():
    return trim_point(*APPROACH)


def _pulse_errors(point, lin, kind, amplitude_deg, surface, variables):
    """A pulse of `surface` (cockpit pulse kind) for 1 s at the trim point, through the
    nonlinear models (a state start, 50 Hz frames) and through x' = Ax + Bu driven by the
    same surface history (RK4 at 500 Hz, the frame's value held): the largest difference
    of each variable over 10 s over its peak. The nonlinear response is the pulsed flight
    less the same flight unpulsed, which takes out the start's slow drift off the offline
    trim point (u 0.05 m/s in 10 s)."""
    from fspk_airframe.trim import InitialState
    from fspk_core.assembly.sections import section_models
    from fspk_core.data.aircraft import load_constants
    from fspk_core.runtime.core import MODE_INIT, MODE_RUN, CoreLoop
    a, b = np.array(lin["A"]), np.array(lin["B"])
    x0, u0 = point["x"], point["u"]
    iv = InitialState(u_m_s=x0["u"], w_m_s=x0["w"], theta_deg=x0["theta"] / DEG, h_m=x0["h"],
                      x_m=-20000.0, flap_deg=80.0, throttle_pct=u0["throttle_pct"],
                      elevator_deg=u0["elevator"] / DEG)

    def fly(pulse: bool):
        loop = CoreLoop(section_models(load_constants("qstol"), {
            "airframe": {"initial": iv}, "cockpit": {"flags": {"MASTER": 0}}}))
        for _ in range(3):
            loop.frame(MODE_INIT)
        if pulse:
            loop.by_name["cockpit"].apply_command("pulse", {"kind": kind, "width_s": 1.0,
                                                            "amplitude": amplitude_deg})
        states, surfaces = [], []
        for _ in range(500):
            loop.frame(MODE_RUN)
            s = loop.get("airframe/state")
            states.append([s[k][0] for k in variables])
            surfaces.append(loop.get("cockpit/controls")[surface][0])
        return np.array(states), np.array(surfaces)
    pulsed, deflection = fly(True)
    still, trimmed = fly(False)
    nonlinear, deflection = pulsed - still, deflection - trimmed
    x, h, linear = np.zeros(len(STATES)), 0.002, []
    for k in range(500):
        du = np.zeros(len(INPUTS))
        du[INPUTS.index(surface)] = deflection[k]
        f = lambda z: a @ z + b @ du            # noqa: E731
        for _ in range(10):
            k1 = f(x)
            k2 = f(x + h / 2 * k1)
            k3 = f(x + h / 2 * k2)
            k4 = f(x + h * k3)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        linear.append([x[STATES.index(k)] for k in variables])
    peak = np.abs(nonlinear).max(axis=0)
    return np.abs(nonlinear - np.array(linear)).max(axis=0) / peak


def test_the_linear_model_follows_the_nonlinear_one_after_an_aileron_pulse(approach):
    """A 1 deg aileron pulse for 1 s at the approach trim: roll rate, yaw rate and bank
    within 5 % of their peaks over 10 s (measured 3.2, 2.9, 2.3 %)."""
    lin = linearize("qstol", approach)
    errors = _pulse_errors(approach, lin, 10, 1.0, "aileron", ("p", "r", "phi"))
    assert np.all(errors < 0.05), errors


def test_the_linear_model_follows_the_nonlinear_one_after_an_elevator_pulse(approach):
    """A 0.3 deg elevator pulse for 1 s at the approach trim: q, theta, u, w within 5 % of
    their peaks over 10 s (measured 3.1, 3.9, 3.5, 3.0 %) — with the alpha-dot column
    (AERO:DYN's alpha-dot terms and the tail's downwash delay); without it 10-13 % (0.2 deg)."""
    lin = linearize("qstol", approach)
    errors = _pulse_errors(approach, lin, 9, 0.3, "elevator", ("q", "theta", "u", "w"))
    assert np.all(errors < 0.05), errors


def test_every_mode_with_its_level_at_approach_and_cruise(approach):
    """Short period, phugoid, Dutch roll, roll and spiral, each with a Level 1-4, Class III;
    the SCAS (dampers, the yaw damper's washout as a state) damps the Dutch roll more."""
    bare = modes(linearize("qstol", approach), "III", "C")
    scas = modes(linearize("qstol", approach, scas=True), "III", "C")
    cruise_point = trim_point(*CRUISE)
    cruise = modes(linearize("qstol", cruise_point), "III", "B")
    # with the SCAS at cruise the roll root and the washout couple into a pair: still a roll
    cruise_scas = modes(linearize("qstol", cruise_point, scas=True), "III", "B")
    for m in (bare, scas, cruise, cruise_scas):
        for mode in ("short_period", "phugoid", "dutch_roll", "roll", "spiral"):
            assert m[mode]["level"] in (1, 2, 3, 4), (mode, m[mode])
        assert m["short_period"]["omega_n_rad_s"] > m["phugoid"]["omega_n_rad_s"]
        assert m["roll"]["time_constant_s"] > 0
    assert scas["dutch_roll"]["zeta"] > bare["dutch_roll"]["zeta"] + 0.05
    assert cruise["short_period"]["omega_n_rad_s"] > bare["short_period"]["omega_n_rad_s"]


def test_modes_refuse_a_point_that_does_not_trim_and_bad_numbers():
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "modes", "--tas-kt",
                        "30", "--h-ft", "500"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and "the trim did not converge: below stall" in r.stderr
    r = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "linearize",
                        "--tas-kt", "nan", "--h-ft", "500"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 2 and "tas_kt must be a finite number" in r.stderr
