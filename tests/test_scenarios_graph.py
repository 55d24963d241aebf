"""The shipped scenarios through the real graph: bag, summary, plots, checks."""
import json
import subprocess
import sys

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def run(scenario, out, *extra):
    r = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "run",
                        f"config/scenarios/{scenario}.yaml", "--out", str(out), *extra],
                       capture_output=True, text=True, timeout=600)
    assert (out / "summary.json").exists(), r.stdout + r.stderr
    summary = json.loads((out / "summary.json").read_text())
    return r, summary


def test_approach_engine_failure_multiprocess(tmp_path):
    """The default run: trimmed, engine failure, a clean landing (no crash, mains first, in
    the touchdown zone, on the centre line, stopped on the runway). Its seed misses one check,
    the glide slope within 1 dot (docs/autopilot.md): the run says so and exits 1."""
    r, s = run("approach_engine_failure", tmp_path)
    assert r.returncode == 1, r.stdout + r.stderr
    failed = [c["name"] for c in s["checks"] if not c["passed"]]
    assert failed == ["glide slope within 1 dot from 500 to 100 ft"], failed
    assert s["reason"] == "failed checks: " + failed[0] and s["crash"] == ""
    m = s["metrics"]
    assert m["mains_first"] and m["first_contact_sink_m_s"] < 2.5 and m["stopped_on_runway"]
    assert s["trim"]["converged"] and s["run_frames"] == 3250
    # it stands still after its stop: the last 5 s from the bag (docs/gear.md)
    import numpy as np

    from fspk_core.commands.analysis import load_series
    series, _ = load_series(tmp_path, topics=("airframe/state", "gear/loads"))
    st, g = series["airframe/state"], series["gear/loads"]
    last = slice(-250, None)
    assert np.hypot(st["x_e_dot"][last], st["y_e_dot"][last]).max() < 1e-3
    assert np.degrees(np.abs(np.stack([st[k][last] for k in "pqr"]))).max() < 0.01
    fv = g["tire_force"][last]
    assert np.all(fv.max(0) - fv.min(0) < 0.01 * fv.mean(0))
    assert any(e["kind"] == "engine_failure" for e in s["events"])
    for sheet in ("longitudinal", "lateral", "engines", "gear", "instruments"):
        assert (tmp_path / "plots" / f"{sheet}.png").stat().st_size > 10000
    # an independent reader decodes the bag from its embedded definitions alone
    topics = {}
    with open(tmp_path / "run.mcap", "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages(
                topics=["/fspk/airframe/state", "/fspk/engine/outputs"]):
            topics.setdefault(channel.topic, []).append(decoded)
    assert len(topics["/fspk/airframe/state"]) == s["frames"]
    assert min(m.k_ef for m in topics["/fspk/engine/outputs"]) < 0.01


@pytest.mark.parametrize("scenario, duration", [("takeoff", "32"), ("checkout_pulses", "26")])
def test_other_scenarios_composed(tmp_path, scenario, duration):
    r, s = run(scenario, tmp_path, "--composed", "--duration", duration, "--no-plots")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "plots" not in s and not (tmp_path / "plots").exists()
    assert s["ok"] and s["layout"] == "composed"


def test_a_batch_member_flies_what_the_graph_flies(tmp_path):
    """fspk run and a 3-member batch of the same scenario and seed: member 0 = the graph."""
    import numpy as np

    from fspk_core.commands.analysis import load_series
    from fspk_core.commands.batch import build, fly
    from fspk_core.commands.scenario import load_scenario
    r, s = run("approach_engine_failure", tmp_path, "--composed", "--duration", "14",
               "--no-plots")
    graph, _ = load_series(tmp_path)
    scn = load_scenario("config/scenarios/approach_engine_failure.yaml", duration_s=14)
    loop, _, _ = build(scn, 3)
    batch = fly(loop, scn)
    run_g = graph["frame"]["frame"][graph["frame"]["mode"] == 1]
    run_b = batch["frame"]["frame"][batch["frame"]["mode"] == 1]
    assert len(run_g) == len(run_b) == 700
    for topic, fields in (("airframe/state", ("x_e", "h", "theta", "phi", "q", "p")),
                          ("airframe/air", ("tas", "alpha_ref_deg"))):
        g = {f: graph[topic][f][np.isin(graph[topic]["frame"], run_g)] for f in fields}
        b = {f: batch[topic][f][np.isin(batch[topic]["frame"], run_b), 0] for f in fields}
        for f in fields:
            assert np.max(np.abs(g[f] - b[f])) < 1e-9, (topic, f)
