"""Unit tests of the shipped DCS and scripted pilot (no graph): direct lift about the trim's
spoiler bias, the throttle's anti-windup, lift dump, the roll-out's nose-wheel steering."""
import numpy as np
import pytest

from fspk_autopilot.laws import DcsModel
from fspk_autopilot.pilot import PilotModel
from fspk_core.contract.model import MODE_INIT, MODE_RUN, FrameInfo
from fspk_core.data.aircraft import load_constants
from fspk_core.numerics.units import DEG, KT, NM

pytestmark = pytest.mark.unit

QSTOL = load_constants("qstol")
N = 3


def frame(k, mode=MODE_RUN):
    return FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=mode, run_frame=k)


def dcs_inputs(gamma_deg, on_ground=False, running=4, spoiler_deg=15.0):
    """Three aircraft on the 6 deg beam at 150 m, flying the given path angles."""
    z = np.zeros(N)
    state = {k: z.copy() for k in ("phi", "theta", "psi", "p", "q", "r", "y_e", "y_e_dot")}
    state.update(h=z + 150.0, x_e=z - 1427.0, z_e_dot=z + 4.0)
    air = {"tas": z + 78 * KT, "beta_body": z.copy()}
    trim = {"theta0": z - 2 * DEG, "throttle_pct": z + 60.0, "spoiler": z + spoiler_deg * DEG}
    ins = {"gamma": np.asarray(gamma_deg) * DEG, "distance_nm": z + 1435.0 / NM,
           "gs_error_deg": z.copy()}
    gear = {"on_ground": np.tile([on_ground, on_ground, on_ground], (N, 1))}
    up = [1] * running + [0] * (4 - running)
    engine = {"n_engines": z + 4, "running": np.tile(up, (N, 1)),
              "thrust_engine": np.tile([30e3 * u for u in up], (N, 1))}
    return dict(state=state, air=air, trim=trim, instruments=ins, gear=gear, engine=engine)


def test_direct_lift_moves_the_spoilers_about_their_bias_and_no_further():
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    # shallow (above the path: more spoiler), on the path, steep (less)
    out = dcs.step(frame(1), dcs_inputs([-5.8, -6.0, -6.2]))["autopilot/dcs"]
    sp = out["spoiler"] / DEG
    assert sp[0] > 0 > sp[2] and abs(sp[1]) < 1e-9
    assert np.allclose(np.abs(sp[[0, 2]]), 30.0 * 0.2)           # 30 deg per deg
    out = dcs.step(frame(2), dcs_inputs([-2.0, -6.0, -10.0]))["autopilot/dcs"]
    assert np.allclose(out["spoiler"][[0, 2]] / DEG, [15.0, -15.0])   # within the bias
    # trimmed without spoilers: no direct lift
    plain = DcsModel(n=N)
    plain.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N, spoiler_deg=0.0))
    out = plain.step(frame(1), dcs_inputs([-5.0, -6.0, -7.0], spoiler_deg=0.0))
    assert np.all(out["autopilot/dcs"]["spoiler"] == 0.0)


def test_at_the_throttle_stop_the_spoilers_stow_and_the_integral_holds():
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    for k in range(1, 200):      # far below the path for 4 s, one engine out
        out = dcs.step(frame(k), dcs_inputs([-12.0] * N, running=3))["autopilot/dcs"]
    assert np.all(out["throttle_pct"] == 40.0)
    assert np.allclose(out["spoiler"] / DEG, -15.0)
    held = dcs.i_gamma.copy()
    assert np.all(held < 40.0)                 # did not wind up to its own bound
    out = dcs.step(frame(200), dcs_inputs([-6.0] * N, running=3))["autopilot/dcs"]
    assert np.all(out["throttle_pct"] < 40.0)   # back on the path: off the stop at once


def test_an_engine_out_feeds_its_thrust_asymmetry_to_the_wheel_and_the_rudder():
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    four = dcs.step(frame(1), dcs_inputs([-6.0] * N))["autopilot/dcs"]
    assert np.all(four["wheel_deg"] == 0.0) and np.all(four["rudder"] == 0.0)
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    out = dcs.step(frame(1), dcs_inputs([-6.0] * N, running=3))["autopilot/dcs"]
    # the right outboard out: asymmetry 1/3, the wheel to the left, the rudder yawing left
    assert np.allclose(out["wheel_deg"], -120.0 / 3, atol=0.5)
    assert np.allclose(out["rudder"] / DEG, 25.0 / 3, atol=0.5)


def test_in_the_flare_the_wing_goes_down_into_the_sideslip():
    """Decrabbed in a crosswind from the left the flow comes from the left (beta < 0): the
    flare banks left (the wheel to the left), 0.3 deg per deg, on the centre line."""
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    inputs = dcs_inputs([-3.0] * N)
    inputs["state"]["h"][:] = 6.0                     # the wheels 3 m up: flaring
    inputs["air"]["beta_body"] = np.radians([-10.0, 0.0, 10.0])
    out = dcs.step(frame(1), inputs)["autopilot/dcs"]
    assert dcs.flaring.all()
    wheel = out["wheel_deg"]
    assert wheel[0] < 0.0 < wheel[2] and wheel[1] == 0.0
    assert np.allclose(wheel[[0, 2]], [-15.0 * 3.0, 15.0 * 3.0], atol=0.1)   # 15 deg per deg


def test_after_touchdown_the_spoilers_dump_the_lift():
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    out = dcs.step(frame(1), dcs_inputs([-1.0] * N, on_ground=True))["autopilot/dcs"]
    assert np.allclose(out["spoiler"] / DEG, 60.0 - 15.0)   # the lever's bias plus this: 60


def test_after_touchdown_the_power_holds_until_the_nose_wheel_is_down_then_ramps_to_idle():
    """Mains down: the trim's power (no throttle offset); nose down: to idle over
    idle_ramp_s (2 s), so the weight the powered lift lets go of does not land on the nose
    leg at once (docs/autopilot.md)."""
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    mains = dcs_inputs([-1.0] * N, on_ground=True)
    mains["gear"]["on_ground"][:, 0] = False
    out = dcs.step(frame(1), mains)["autopilot/dcs"]
    assert np.allclose(out["throttle_pct"], 0.0)
    down = dcs_inputs([-1.0] * N, on_ground=True)
    offsets = [dcs.step(frame(k), down)["autopilot/dcs"]["throttle_pct"][0]
               for k in range(2, 2 + 120)]
    assert offsets[0] == pytest.approx(-60.0 * 0.02 / 2.0)        # one frame of the ramp
    assert offsets[49] == pytest.approx(-30.0)                     # halfway after 1 s
    assert offsets[99] == pytest.approx(-60.0) and offsets[-1] == pytest.approx(-60.0)
    assert np.all(np.diff(offsets) <= 1e-12)


def pilot_inputs(y_m, psi_deg, mains):
    z = np.zeros(N)
    state = {"theta": z.copy(), "psi": np.asarray(psi_deg) * DEG, "y_e": np.asarray(y_m),
             "y_e_dot": z.copy()}
    return {"trim": {"throttle_pct": z + 60, "flap": z + 80 * DEG, "spoiler": z},
            "state": state, "air": {"eas": z + 30.0},
            "gear": {"on_ground": np.tile([False, mains, mains], (N, 1))}}


def test_the_pilot_steers_the_nose_wheel_to_the_centre_line_once_down():
    pilot = PilotModel(QSTOL, n=N, hold_trim=False, steer_after_touchdown=True)
    out = pilot.step(frame(1), pilot_inputs([3.0, 0.0, 0.0], [0.0, 2.0, 0.0], True))
    tiller = out["cockpit/pilot"]["steering"]
    assert tiller[0] < 0 and tiller[1] < 0 and tiller[2] == 0.0   # right of it / nose right
    out = pilot.step(frame(2), pilot_inputs([300.0, 0.0, -300.0], [0.0] * 3, True))
    assert np.allclose(out["cockpit/pilot"]["steering"], [-0.15, 0.0, 0.15])
    out = pilot.step(frame(3), pilot_inputs([3.0] * 3, [2.0] * 3, False))
    assert np.all(out["cockpit/pilot"]["steering"] == 0.0)       # in the air: hands off
    still = PilotModel(QSTOL, n=N, hold_trim=False)
    out = still.step(frame(1), pilot_inputs([3.0] * 3, [2.0] * 3, True))
    assert np.all(out["cockpit/pilot"]["steering"] == 0.0)


def test_the_crosswind_landing_crabs_on_the_approach_and_decrabs_in_the_flare():
    """One member of config/scenarios/crosswind_landing.yaml through the section models (no
    graph): trimmed crabbed into the 15 kt wind and still crabbed at 60 m, the crab at least
    halved by the first contact (the decrab is not complete: docs/autopilot.md), no crash."""
    from fspk_core.commands.batch import build, fly, member_events
    from fspk_core.commands.scenario import load_scenario
    scn = load_scenario("config/scenarios/crosswind_landing.yaml", duration_s=46.0)
    loop, _ = build(scn, 1)
    s = fly(loop, scn)
    st, run = s["airframe/state"], s["frame"]["mode"] == MODE_RUN
    h, psi = st["h"][:, 0], np.degrees(st["psi"][:, 0])
    at_60 = np.flatnonzero(run & (h < 60.0))[0]
    contact = np.flatnonzero(run & s["gear/loads"]["on_ground"][:, 0, 1:].any(axis=1))[0]
    crab = np.degrees(np.arcsin(-15.0 / (78.0 * np.cos(np.radians(6.0)))))
    assert psi[np.flatnonzero(run)[0]] == pytest.approx(crab, abs=0.05)
    assert abs(psi[at_60]) > 5.0, psi[at_60]
    assert abs(psi[contact]) < 0.6 * abs(psi[at_60]), (psi[contact], psi[at_60])
    assert member_events(loop)[0] == {}


def test_the_take_off_meets_its_stol_numbers_at_the_take_off_weight():
    """config/scenarios/takeoff.yaml through the section models: 38.5 t, flaps 40, the
    stabilizer at its take-off setting; every check of the file (lift-off 70-85 kt, ground
    roll, 35 ft, rotation without overshoot) and no tail strike."""
    from fspk_core.commands.analysis import metrics
    from fspk_core.commands.batch import build, fly, member, member_events
    from fspk_core.commands.scenario import glide_slope_x_m, load_scenario
    scn = load_scenario("config/scenarios/takeoff.yaml", duration_s=30.0)
    assert scn.loading == {"weight_kgf": 38500.0, "xcg_mac": 0.30}
    loop, _ = build(scn, 1)
    assert loop.by_name["airframe"].c["MASS"] == 38500.0
    m = metrics(member(fly(loop, scn), 0), scn.runway, scn.dt, glide_slope_x_m(scn))
    assert member_events(loop)[0] == {}
    failed = [c.name for c in scn.checks if not c.judge(m.get(c.metric))]
    assert failed == [], (failed, m)
    assert 70.0 <= m["liftoff_tas_kt"] <= 85.0 and m["ground_roll_m"] < m["distance_to_35ft_m"]


def test_a_loading_is_checked_against_the_aircraft_limits():

    from fspk_core.data.aircraft import DataError
    c = load_constants("qstol", {"weight_kgf": 38500.0, "xcg_mac": 0.34})
    assert c["MASS"] == 38500.0 and c["XCG"] == pytest.approx(4.1 * (0.34 - 0.25))
    for loading, words in (({"weight_kgf": 45000.0}, "outside the aircraft's limits 26000..39000"),
                           ({"xcg_mac": 0.1}, "outside the aircraft's limits 0.22..0.36"),
                           ({"fuel_kg": 1.0}, "loading: fuel_kg: unknown"),
                           ({"weight_kgf": float("nan")}, "must be a finite number")):
        with pytest.raises(DataError, match=words):
            load_constants("qstol", loading)


def test_bad_take_off_settings_are_refused_naming_them(tmp_path):
    import yaml

    from fspk_core.commands.run import validate
    from fspk_core.commands.scenario import ScenarioError, load_scenario
    base = yaml.safe_load(open("config/scenarios/takeoff.yaml"))
    cases = ((lambda d: d["initial"].__setitem__("stabilizer_deg", -12.0),
              "stabilizer_deg -12 is outside the aircraft's DH:MIN..DH:MAX, -10..4 deg"),
             (lambda d: d.__setitem__("loading", {"weight_kgf": 50000.0}),
              "weight_kgf: 50000 kgf is outside"),
             (lambda d: d.__setitem__("loading", {"weight_kgf": "heavy"}),
              "loading: weight_kgf: must be a finite number"),
             (lambda d: d["pilot"]["rotate"].__setitem__("vr", 60.0),
              "pilot rotate: keys vr_kt, pitch_deg"))
    for i, (change, words) in enumerate(cases):
        doc = yaml.safe_load(yaml.safe_dump(base))
        change(doc)
        path = tmp_path / f"bad{i}.yaml"
        path.write_text(yaml.safe_dump(doc))
        with pytest.raises(ScenarioError, match=words):
            validate(load_scenario(path))


def test_the_envelope_gives_minimum_speeds_that_fall_with_flap_and_power():
    """`fspk envelope qstol`: per flap, V_min with power below V_min without it, both falling
    as the flaps go down; the approach trims level on the 6 deg path; full power climbs."""
    import json
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "envelope"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    env = json.loads(r.stdout)
    rows = env["minimum_speeds"]
    assert [row["flap_deg"] for row in rows] == [0.0, 20.0, 40.0, 60.0, 80.0]
    off = [row["v_min_power_off_kt"] for row in rows]
    on = [row["v_min_power_on_kt"] for row in rows]
    assert all(a > b for a, b in zip(off, off[1:])) and all(a > b for a, b in zip(on, on[1:]))
    assert all(p < q for p, q in zip(on, off)) and 40.0 < on[-1] < 78.0
    points = {p["point"]: p for p in env["standard_points"]}
    assert all(p["converged"] for p in points.values())
    assert 0.0 <= points["approach"]["theta_deg"] < 2.0
    assert points["take-off climb, full power"]["gamma_deg"] > 5.0
    bad = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "envelope",
                          "--h-ft", "-5"], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "--h-ft -5.0: 0..40000 ft" in bad.stderr


def test_every_dcs_option_is_read_by_the_law_under_its_declared_name():
    """No option renamed inside the law (a renamed one could not be tuned by its name): the
    compiled law (fspk_autopilot.kernel) and the model read each by its declared name, and
    the record the law reads holds every option's value."""
    import ast
    import inspect

    from fspk_autopilot import kernel
    from fspk_autopilot.laws import DcsModel
    read = set()
    for source in (inspect.getsource(kernel), inspect.getsource(DcsModel)):
        read |= {n.slice.value for n in ast.walk(ast.parse(source))
                 if isinstance(n, ast.Subscript) and isinstance(n.slice, ast.Constant) and (
                     isinstance(n.value, ast.Name) and n.value.id == "g"            # g[...]
                     or isinstance(n.value, ast.Attribute) and n.value.attr == "g")}  # self.g
    assert read == set(DcsModel.OPTIONS)
    tuned = {name: float(i) for i, name in enumerate(DcsModel.OPTIONS)}
    dcs = DcsModel(n=N, **dict(list(tuned.items())[:10]))
    for name, value in list(tuned.items())[10:]:
        dcs.set_option(name, value)
    assert dcs._options.dtype.names == tuple(DcsModel.OPTIONS)
    assert [float(dcs._options[name][0]) for name in DcsModel.OPTIONS] == list(tuned.values())


def test_every_dcs_option_is_tunable_during_a_run_through_its_node():
    """Each declared option set as a ROS parameter of the DCS's node (rclpy's parameter
    machinery: descriptors, the node's callback), scheduled for the next frame and applied
    there under its name."""
    import rclpy
    from rclpy.parameter import Parameter

    from fspk_autopilot.laws import DcsModel
    from fspk_core.runtime.section import model_node
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        node = model_node("dcs")[0]("/fspk", "dcs", {"k_gamma": 10.0}, ctx)
        declared = {name: node.get_parameter(name).value for name in DcsModel.OPTIONS}
        assert declared == {**DcsModel.OPTIONS, "k_gamma": 10.0}
        new = {name: float(v) * 1.5 + 0.25 for name, v in declared.items()}
        results = node.set_parameters([Parameter(k, Parameter.Type.DOUBLE, v)
                                       for k, v in new.items()])
        assert all(r.successful for r in results), [r.reason for r in results]
        due = [args for k in sorted(node.commands.by_frame)
               for kind, args in node.commands.by_frame[k] if kind == "parameter"]
        assert {k: v for args in due for k, v in args.items()} == new
        for args in due:                         # what the node does at that frame
            for name, value in args.items():
                node.model.set_option(name, value)
        assert node.model.g == new
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)


def batch_inputs(k):
    """Three members' DCS inputs at frame k, each on its own descent: down the beam (off it
    by its own error), through the flare to the touchdown and the nose wheel's, the third
    with an engine out; the fields of one member are rows [i]."""
    z = np.zeros(N)
    m = np.arange(N)
    h = np.maximum(150.0 - k * (1.2 + 0.3 * m), 2.0 + 0.4 * m)
    wobble = np.sin(0.07 * k + m)
    state = {"h": h, "theta": (-2.0 + 2.0 * wobble) * DEG, "psi": (1.0 + m) * wobble * DEG,
             "phi": 3.0 * wobble * DEG, "x_e": -1427.0 + 40.0 * k + z, "y_e": 4.0 * wobble - m,
             "y_e_dot": 0.5 * wobble, "z_e_dot": 4.0 - 0.02 * k + m * 0.5}
    air = {"tas": (78.0 + 3.0 * wobble) * KT, "beta_body": 2.0 * wobble * DEG}
    trim = {"theta0": z - 2 * DEG, "throttle_pct": z + 60.0 + m, "spoiler": z + 15.0 * DEG}
    ins = {"gamma": (-6.0 + 0.8 * wobble) * DEG,
           "distance_nm": (1435.0 - 40.0 * k) / NM + z + 0.01 * m,
           "gs_error_deg": 0.3 * wobble}
    mains = h < 2.5 + 0.4 * m
    gear = {"on_ground": np.stack([mains & (k > 110 + 5 * m), mains, mains], axis=1)}
    up = np.ones((N, 4), dtype=bool)
    up[2, 3] = k < 30
    engine = {"n_engines": 4, "running": up, "thrust_engine": np.where(up, 30e3, 0.0)}
    return dict(state=state, air=air, trim=trim, instruments=ins, gear=gear, engine=engine)


def member(inputs, i):
    """Member i of a batch's inputs, as its own message (a field given once stays so, a
    lag-1 input not there yet too)."""
    return {topic: None if fields is None else {
        k: v[i:i + 1] if isinstance(v, np.ndarray) else v for k, v in fields.items()}
        for topic, fields in inputs.items()}


def test_a_dcs_batch_member_is_the_same_aircraft_alone_bit_for_bit():
    """The compiled DCS computes each member on its own: through the beam, the flare, the
    touchdown and the roll-out (one member with an engine out), every channel and every
    state of a member of three has the bits of the same aircraft alone."""
    batch = DcsModel(n=N)
    alone = [DcsModel(n=1) for _ in range(N)]
    for k in range(160):
        f = frame(k, MODE_INIT if k == 0 else MODE_RUN)
        inputs = batch_inputs(k)
        out = batch.step(f, inputs)["autopilot/dcs"]
        for i, one in enumerate(alone):
            mine = one.step(f, member(inputs, i))["autopilot/dcs"]
            for name, v in mine.items():
                assert v.tobytes() == out[name][i:i + 1].tobytes(), (k, i, name)
    assert batch.touched.all() and batch.flaring.all() and (batch.nose_s > 0).any()
    for name in DcsModel.state_attrs[1:]:
        together = getattr(batch, name)
        assert b"".join(getattr(m, name).tobytes() for m in alone) == together.tobytes(), name


def test_a_tuned_dcs_option_applies_at_the_next_frame_and_after_a_restart():
    """set_option (a ROS parameter's way in) reaches the compiled law at the next frame, and
    a model restored from a checkpoint flies on with the options tuned before it."""
    dcs = DcsModel(n=N)
    dcs.step(frame(0, MODE_INIT), dcs_inputs([-6.0] * N))
    shallow = dcs_inputs([-5.8] * N)
    before = dcs.step(frame(1), shallow)["autopilot/dcs"]["spoiler"].copy()
    dcs.set_option("k_dlc", 10.0)
    after = dcs.step(frame(2), shallow)["autopilot/dcs"]["spoiler"]
    assert np.allclose(after, before / 3.0)
    again = DcsModel(n=N)
    again.restore(dcs.snapshot())
    assert again.g["k_dlc"] == 10.0
    for k in range(3, 6):
        a = dcs.step(frame(k), shallow)["autopilot/dcs"]
        b = again.step(frame(k), shallow)["autopilot/dcs"]
        assert all(a[c].tobytes() == b[c].tobytes() for c in a)


def test_a_scas_batch_member_is_the_same_aircraft_alone_bit_for_bit():
    from fspk_autopilot.laws import ScasModel
    batch, alone = ScasModel(n=N), [ScasModel(n=1) for _ in range(N)]
    for k in range(50):
        f = frame(k, MODE_INIT if k < 2 else MODE_RUN)
        rates = np.sin(0.1 * k + np.arange(3 * N)).reshape(3, N)
        inputs = {"state": dict(zip(("p", "q", "r"), rates))}
        out = batch.step(f, inputs)["autopilot/scas"]
        for i, one in enumerate(alone):
            mine = one.step(f, member(inputs, i))["autopilot/scas"]
            assert all(v.tobytes() == out[c][i:i + 1].tobytes() for c, v in mine.items()), k


def test_a_pilot_batch_member_is_the_same_aircraft_alone_bit_for_bit():
    """Time histories (a step in one), the rotation, the brakes after touchdown and the
    tiller, each member on its own speed, attitude and gear contact."""
    script = dict(hold_trim=True, inputs={"throttle": [[0.0, 0.0], [1.0, 1.0], [1.0, 0.5]],
                                          "wheel": [[0.5, -0.2]],
                                          "brakes": [[0.0, 0.0], [1.5, 1.0]]},
                  brakes_after_touchdown_s=0.3, steer_after_touchdown=True,
                  rotate={"vr_kt": 60, "pitch_deg": 10.5, "gain_per_deg": 0.8,
                          "rate_gain_per_deg_s": 0.8})
    batch = PilotModel(QSTOL, n=N, **script)
    alone = [PilotModel(QSTOL, n=1, **script) for _ in range(N)]
    for k in range(100):
        f = frame(k, MODE_INIT if k < 2 else MODE_RUN)
        m = np.arange(N)
        wobble = np.sin(0.1 * k + m)
        inputs = pilot_inputs(3.0 * wobble, wobble, True)
        inputs["gear"]["on_ground"][:, 1:] = (wobble > -0.5)[:, None]
        inputs["state"].update(theta=wobble * 0.1, q=wobble * 0.02)
        inputs["air"]["eas"] = (55.0 + k * 0.2 + m) * KT
        if k == 0:
            inputs["gear"] = None
        out = batch.step(f, inputs)["cockpit/pilot"]
        for i, one in enumerate(alone):
            mine = one.step(f, member(inputs, i))["cockpit/pilot"]
            for name, v in mine.items():
                assert v.tobytes() == out[name][i:i + 1].tobytes(), (k, i, name)
        if k == 20:                              # past V_R from 25 - 5 i frames
            assert batch.rotating.tolist() == [False, True, True]
    assert out["brake_left"].all() and np.all(out["throttle"] == 0.5)
