"""A run of one's own on a shared machine (docs/frame-protocol.md, "One graph a namespace"):
a second run on the same domain and namespace is refused, naming the first, and the first
flies exactly as it does alone; two runs started at the same moment settle it, one flying;
two namespaces on one domain fly side by side. Real `fspk run` processes over Fast DDS."""
import json
import os
import re
import subprocess
import sys

from fspk_core.commands.replay import compare, load_recording
from fspk_core.testing.harness import private_domain

SCENARIO = "config/scenarios/checkout_pulses.yaml"


def start(out, *extra, domain=None):
    env = dict(os.environ)
    if domain is not None:
        env["ROS_DOMAIN_ID"] = str(domain)
    return subprocess.Popen([sys.executable, "-m", "fspk_core.commands.cli", "run", SCENARIO,
                             "--duration", "3", "--composed", "--no-plots", "--quiet",
                             "--out", str(out), *extra], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)


def flying(p) -> str:
    """Read the run's output until it says it flies; its run id."""
    for line in p.stdout:
        m = re.search(r"namespace \S+, run ([0-9a-f]{8})", line)
        if m:
            return m.group(1)
    raise AssertionError(f"never flew: {p.communicate()}")


def test_a_second_run_on_the_namespace_is_refused_and_the_first_flies_as_alone(tmp_path):
    first = start(tmp_path / "first")
    run_id = flying(first)
    second = start(tmp_path / "second")
    beside = start(tmp_path / "beside", "--namespace", "/ac2")     # same domain, own namespace
    out, err = second.communicate(timeout=120)
    assert second.returncode == 2, out + err
    assert "another fspk run holds namespace /fspk on ROS domain" in err and run_id in err, err
    assert "--namespace" in err and "--isolated" in err and "Traceback" not in err
    assert not (tmp_path / "second").exists()           # nothing of it started
    for p in (first, beside):
        out, err = p.communicate(timeout=120)
        assert p.returncode == 0, out + err
    alone = start(tmp_path / "alone", domain=private_domain())
    assert alone.wait(timeout=120) == 0
    result = compare(load_recording(tmp_path / "first"), load_recording(tmp_path / "alone"))
    assert result["identical"] and result["compared"] > 1000, result
    s = json.loads((tmp_path / "first" / "summary.json").read_text())
    assert s["foreign_messages"] == {} and s["run_id"] == run_id


def test_two_runs_started_at_once_settle_it_one_flies(tmp_path):
    domain = private_domain()
    runs = [start(tmp_path / name, domain=domain) for name in ("a", "b")]
    results = [(p.communicate(timeout=120), p.returncode) for p in runs]
    codes = sorted(code for _, code in results)
    assert codes == [0, 2], results
    (err,) = [e for (_, e), code in results if code == 2]
    (flown,) = [o for (o, _), code in results if code == 0]
    winner = re.search(r"run ([0-9a-f]{8})", flown).group(1)
    assert f"run {winner}" in err, (err, flown)
