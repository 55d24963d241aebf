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
    summary = json.loads((out / "summary.json").read_text())
    return r, summary


def test_approach_engine_failure_multiprocess(tmp_path):
    r, s = run("approach_engine_failure", tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert s["ok"] and all(c["passed"] for c in s["checks"])
    assert s["trim"]["converged"] and s["run_frames"] == 2750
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
    r, s = run(scenario, tmp_path, "--composed", "--duration", duration)
    assert r.returncode == 0, r.stdout + r.stderr
    assert s["ok"] and s["layout"] == "composed"


def test_a_batch_member_flies_what_the_graph_flies(tmp_path):
    """fspk run and a 3-member batch of the same scenario and seed: member 0 = the graph."""
    import numpy as np

    from fspk_core.commands.analysis import load_series
    from fspk_core.commands.batch import build, fly
    from fspk_core.commands.scenario import load_scenario
    r, s = run("approach_engine_failure", tmp_path, "--composed", "--duration", "14")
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
