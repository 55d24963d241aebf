"""Unit tests of the ground (no ROS): the gear's energy in drop tests, an aircraft at rest,
crashes and limits as events, non-finite outputs named by the core loop."""
import numpy as np
import pytest

from fspk_airframe import tasks
from fspk_core.commands.drop_test import drop_test, sink_rates
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import MODE_RUN
from fspk_core.runtime.core import CoreLoop, normalize
from fspk_gear.model import GearModel

from .helpers import QSTOL

pytestmark = pytest.mark.unit

RUNWAY = {"length_m": 1500.0, "half_width_m": 22.5}


@pytest.mark.parametrize("pitch_deg, sinks", [(0.0, "0.5:6:0.5"), (6.0, "0.5:6:1.1")])
def test_drop_tests_absorb_energy_at_every_sink_rate(pitch_deg, sinks):
    """Free drops with lift = weight (FAR 25.723's idea) from 0.5 to 6 m/s: nothing comes
    back with more energy than it brought, the rebound ratio stays at or below 0.4 at every
    sink, the peak load factor grows with the sink rate, and the structural limit is named
    from LIMIT_SINK on."""
    rows = drop_test("qstol", sink_rates(sinks), pitch_deg=pitch_deg)["rows"]
    rebound = np.array([r["rebound_ratio"] for r in rows])
    n = np.array([r["peak_load_factor"] for r in rows])
    assert np.all(rebound <= 0.4), rebound
    assert np.all(np.diff(n) > 0), n
    assert all(r["energy_absorbed_j"] > 0 for r in rows)
    for r in rows:
        assert r["structural_limit_exceeded"] == (r["sink_m_s"] > 3.66), r["sink_m_s"]


def test_at_rest_with_brakes_on_the_aircraft_stands_still(tmp_path):
    """60 s on a level runway, brakes on, engines at idle, every section model: over the last
    5 s the tire forces vary by less than 1 % of the static load, the ground speed stays
    below 1 mm/s and the body rates below 0.01 deg/s."""
    from fspk_core.commands.batch import build
    from fspk_core.commands.scenario import load_scenario
    path = tmp_path / "parked.yaml"
    path.write_text("""
name: parked
aircraft: qstol
dt: 0.02
duration_s: 60.0
initial: {tas_kt: 0.0, h0_ft: 0.0, x0_nm: 0.1, flap_deg: 0.0}
flags: {MASTER: 1}
pilot: {hold_trim: true, inputs: {brakes: [[0.0, 1.0]]}}
checks: []
""")
    scn = load_scenario(str(path))
    loop, _ = build(scn, 1)
    series = {"airframe/state": [], "gear/loads": []}
    from fspk_core.runtime.core import MODE_INIT
    for i in range(5 + scn.run_frames):
        k = loop.frame(MODE_INIT if i < 5 else MODE_RUN)
        if i >= 5 + scn.run_frames - 250:
            for t in series:
                series[t].append(loop.get(t, k))
    st = series["airframe/state"]
    speed = np.array([np.hypot(s["x_e_dot"][0], s["y_e_dot"][0]) for s in st])
    rates = np.degrees([[s["p"][0], s["q"][0], s["r"][0]] for s in st])
    fv = np.array([g["tire_force"][0] for g in series["gear/loads"]])
    assert speed.max() < 1e-3
    assert np.abs(rates).max() < 0.01
    assert np.all((fv.max(0) - fv.min(0)) < 0.01 * fv.mean(0))
    assert not loop.events                      # no crash, no limit


def _state(h=3.0, theta_deg=0.0, phi_deg=0.0, x=300.0, y=0.0, sink=0.0):
    th, ph = np.radians([theta_deg]), np.radians([phi_deg])
    dcm = tasks.direction_cosines(ph, th, np.zeros(1), principal=False)
    z = np.zeros(1)
    return {**dcm, "h": np.array([h]), "x_e": np.array([x]), "y_e": np.array([y]),
            "z_e_dot": np.array([sink]), "u": np.array([40.0]), "v": z, "w": z, "p": z,
            "q": z, "r": z, "theta": th, "phi": ph}


def _events(*states):
    """Fly the gear alone through these states (one a frame) and return its events."""
    gear = GearModel(QSTOL, runway=RUNWAY)
    cockpit = {"steering": np.zeros(1), "brake_left": np.zeros(1), "brake_right": np.zeros(1)}
    out = []
    for k, s in enumerate(states):
        gear.step(FrameInfo(k, k * 0.02, 0.02, mode=MODE_RUN), {"state": s, "cockpit": cockpit})
        out += [(k, kind, args["what"]) for kind, args in gear.events]
        gear.events.clear()
    return out


AIRBORNE = _state(h=10.0)


@pytest.mark.parametrize("states, expected", [
    ((AIRBORNE, _state(h=3.0, phi_deg=25.0)), ("crash", "wing_tip_right strike")),
    ((AIRBORNE, _state(h=3.0, phi_deg=-25.0)), ("crash", "wing_tip_left strike")),
    ((AIRBORNE, _state(h=3.0, phi_deg=80.0)), ("crash", "nacelle_4 strike")),
    ((AIRBORNE, _state(h=3.2, theta_deg=15.0)), ("crash", "tail strike")),
    ((AIRBORNE, _state(h=3.1, y=30.0)), ("crash", "runway excursion")),
    ((AIRBORNE, _state(h=3.1, x=-20.0)), ("crash", "runway excursion")),
    ((AIRBORNE, _state(h=1.6)), ("crash", "gear L collapse (load above 1.5 x limit)")),
    ((AIRBORNE, _state(h=2.72)), ("limit", "gear L load above its limit")),
    ((AIRBORNE, _state(h=3.1, sink=4.0)), ("limit", "touchdown sink above the limit sink rate")),
    ((AIRBORNE, _state(h=3.5, theta_deg=-3.0)), ("limit", "nose wheel down before both mains")),
])
def test_each_crash_and_limit_is_an_event(states, expected):
    got = _events(*states)
    assert (1, *expected) in got, got
    assert all(k == 1 for k, _, _ in got)            # nothing while airborne


def test_a_normal_touchdown_is_no_event_and_each_event_is_named_once():
    assert _events(AIRBORNE, _state(h=3.12, theta_deg=2.0, sink=1.5),
                   _state(h=3.1, theta_deg=1.0, sink=0.5)) == []
    tip = _state(h=3.0, phi_deg=25.0)
    got = _events(AIRBORNE, tip, tip, tip)
    assert [w for _, _, w in got].count("wing_tip_right strike") == 1


class _Poisoned(SectionModel):
    """Publishes a NaN for member 1 from frame 5 on, and huge finite values (their sum
    overflows) for every member from frame 2 on."""
    name = "poisoned"
    outputs = ("autopilot/scas",)

    def __init__(self, n):
        self.n = n

    def step(self, frame, inputs):
        v = np.zeros(self.n)
        if frame.k >= 5:
            v[1] = np.nan
        huge = np.full(self.n, 1e308 if frame.k >= 2 else 0.0)
        return {"autopilot/scas": {"elevator": v, "aileron": huge, "rudder": huge}}


@pytest.mark.parametrize("n", [3, 100])       # the check's sum end to end / a field at a time
def test_the_core_loop_names_each_members_first_non_finite_output(n):
    loop = CoreLoop([_Poisoned(n)], n=n)
    with np.errstate(over="ignore"):          # as the batch runs it (commands/batch.py)
        for _ in range(8):
            loop.frame(MODE_RUN)
    assert loop.non_finite == {1: (5, "poisoned autopilot/scas.elevator")}


class _Stateful(SectionModel):
    """Returns its state array, a view of it and a fresh result, then changes its state in
    place."""
    name = "stateful"
    outputs = ("autopilot/scas",)

    def __init__(self):
        self.state = np.zeros((1, 2))

    def step(self, frame, inputs):
        fresh = self.state[:, 0] + 1.0
        return {"autopilot/scas": {"elevator": self.state[:, 0], "aileron": self.state[:, 1],
                                   "rudder": fresh}}

    def after(self):
        self.state += 10.0


def test_the_core_loop_keeps_what_a_model_returned_though_it_changes_its_state():
    """normalize keeps a fresh result without a copy and copies what the model still holds
    (its state, a view of it): the history keeps each frame's values."""
    m = _Stateful()
    loop = CoreLoop([m], n=1)
    for _ in range(3):
        loop.frame(MODE_RUN)
        m.after()
    got = [loop.history["autopilot/scas"][k] for k in (1, 2)]
    assert [g["elevator"][0] for g in got] == [10.0, 20.0]
    assert [g["rudder"][0] for g in got] == [11.0, 21.0]
    held = np.zeros(1)
    out = normalize("autopilot/scas", {"elevator": held, "rudder": held * 1.0}, 1)
    assert out["elevator"] is not held and out["elevator"][0] == 0.0
