"""The shipped scenarios through the real graph: bag, summary, plots, checks."""
import json
import subprocess
import sys
from pathlib import Path

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

pytestmark = pytest.mark.graph


def run(scenario, out, *extra, terminal=False):
    """`fspk run` with its standard output in a pipe, or on a pseudo-terminal."""
    cmd = [sys.executable, "-m", "fspk_core.commands.cli", "run",
           f"config/scenarios/{scenario}.yaml", "--out", str(out), *extra]
    if terminal:
        r = on_terminal(cmd)
    else:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert (out / "summary.json").exists(), r.stdout + r.stderr
    summary = json.loads((out / "summary.json").read_text())
    return r, summary


def on_terminal(cmd):
    """Run cmd with its standard output on a pseudo-terminal; what it wrote there."""
    import os
    import pty
    master, slave = pty.openpty()
    p = subprocess.Popen(cmd, stdout=slave, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 65536)
        except OSError:             # the child closed its side
            break
        if not data:
            break
        chunks.append(data)
    os.close(master)
    err = p.stderr.read().decode()
    p.wait(timeout=600)
    return subprocess.CompletedProcess(cmd, p.returncode, b"".join(chunks).decode(), err)


def check_report(out, summary):
    """report.html parses, links nothing outside, shows every check and plot sheet."""
    from tests.test_results_unit import parse_page
    page = parse_page(out / "report.html")
    assert page.external_links() == []
    text = " ".join(page.text)
    for ch in summary["checks"]:
        assert ch["name"] in text, ch["name"]
    shown = [a["alt"] for t, a in page.tags if t == "img"]
    for sheet in summary.get("plots", []):
        assert Path(sheet).stem in shown
    assert f"fspk replay {out} --inputs" in text
    return page


def test_approach_engine_failure(tmp_path):
    """The default run: trimmed, engine failure, a clean landing that passes every check (no
    crash, mains first, in the touchdown zone, on the centre line, on the beam, stopped on the
    runway; docs/autopilot.md has the pass rate over seeds). In one process: the separate
    processes of `make run` fly the same frames bit for bit (tests/test_reliability_graph.py),
    and a minute of them costs the suite twice the time."""
    r, s = run("approach_engine_failure", tmp_path, "--composed")
    assert r.returncode == 0, r.stdout + r.stderr
    failed = [c["name"] for c in s["checks"] if not c["passed"]]
    assert failed == [] and len(s["checks"]) == 10, failed
    assert s["ok"] and s["crash"] == ""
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
    # off a terminal: plain progress lines, none drawn in place; the report's path printed
    progress = [ln for ln in r.stdout.splitlines() if ln.lstrip().startswith("t ")]
    assert progress and "\r" not in r.stdout and "approach" in " ".join(progress)
    assert f"report: {tmp_path / 'report.html'}" in r.stdout
    check_report(tmp_path, s)
    # fspk report rebuilds the same page from the bag alone
    page = (tmp_path / "report.html").read_text()
    (tmp_path / "report.html").unlink()
    from fspk_core.commands.cli import main
    assert main(["report", str(tmp_path)]) == 0
    assert (tmp_path / "report.html").read_text() == page
    # an independent reader decodes the bag from its embedded definitions alone
    topics = {}
    with open(tmp_path / "run.mcap", "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages(
                topics=["/fspk/airframe/state", "/fspk/engine/outputs"]):
            topics.setdefault(channel.topic, []).append(decoded)
    assert len(topics["/fspk/airframe/state"]) == s["frames"]
    assert min(m.k_ef for m in topics["/fspk/engine/outputs"]) < 0.01


@pytest.mark.parametrize("scenario, duration, quiet", [("takeoff", "32", False),
                                                       ("checkout_pulses", "26", True)])
def test_other_scenarios_composed(tmp_path, scenario, duration, quiet):
    """On a terminal: the status line, drawn in place, with the phases of the flight (but
    with --quiet); no plot sheets when asked for none, and a report page all the same."""
    r, s = run(scenario, tmp_path, "--composed", "--duration", duration, "--no-plots",
               *(["--quiet"] if quiet else []), terminal=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "plots" not in s and not (tmp_path / "plots").exists()
    assert s["ok"] and s["layout"] == "composed"
    status = [seg for seg in r.stdout.split("\r") if " t " in seg and " h " in seg]
    if quiet:
        assert status == [], status[:3]
    else:
        assert len(status) > 5, r.stdout[:2000]
        seen = " ".join(status)
        assert "take-off roll" in seen and "climb" in seen, seen[-2000:]
    check_report(tmp_path, s)


def test_a_batch_member_flies_what_the_graph_flies(tmp_path):
    """A 3-member batch over seeds and approach speeds, and `fspk run` of the re-fly
    command the batch gives for member 2: the graph flies what the member flew."""
    import shlex

    import numpy as np

    from fspk_core.commands.analysis import load_series
    from fspk_core.commands.batch import build, fly, parse_vary, refly_command
    from fspk_core.commands.scenario import load_scenario
    scn = load_scenario("config/scenarios/approach_engine_failure.yaml", duration_s=8)
    vary = parse_vary(["seed=5:7", "initial.tas_kt=76:79"], 3)
    command = shlex.split(refly_command(scn, vary, 2))
    assert command[3:] == ["--seed", "7", "--set", "initial.tas_kt=79.0"], command
    r, s = run("approach_engine_failure", tmp_path, *command[3:], "--composed",
               "--duration", "8", "--no-plots", "--quiet")
    assert s["seed"] == 7
    graph, _ = load_series(tmp_path)
    loop, _ = build(scn, 3, vary)
    batch = fly(loop, scn)
    run_g = graph["frame"]["frame"][graph["frame"]["mode"] == 1]
    run_b = batch["frame"]["frame"][batch["frame"]["mode"] == 1]
    assert len(run_g) == len(run_b) == 400
    for topic, fields in (("airframe/state", ("x_e", "h", "theta", "phi", "q", "p")),
                          ("airframe/air", ("tas", "alpha_ref_deg"))):
        g = {f: graph[topic][f][np.isin(graph[topic]["frame"], run_g)] for f in fields}
        b = {f: batch[topic][f][np.isin(batch[topic]["frame"], run_b), 2] for f in fields}
        for f in fields:
            assert np.max(np.abs(g[f] - b[f])) < 1e-9, (topic, f)
