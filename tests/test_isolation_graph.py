"""A run of one's own on a shared machine (docs/frame-protocol.md, "One graph a namespace"):
a second run on the same domain and namespace is refused, naming the first, and the first
flies exactly as it does alone; two runs started at the same moment settle it, one flying;
two namespaces on one domain fly side by side. Real `fspk run` processes over Fast DDS."""
import json
import os
import re
import subprocess
import sys

from fspk_core.commands.record import compare, load_recording
from fspk_core.testing.harness import private_domain
import pytest

pytestmark = pytest.mark.graph

SCENARIO = "config/scenarios/checkout_pulses.yaml"


def start(out, *extra, domain=None, seconds=3):
    env = dict(os.environ)
    if domain is not None:
        env["ROS_DOMAIN_ID"] = str(domain)
    return subprocess.Popen([sys.executable, "-m", "fspk_core.commands.cli", "run", SCENARIO,
                             "--duration", str(seconds), "--composed", "--no-plots", "--quiet",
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
    # the first flies long enough to be flying still when the second starts (with the
    # compiled models 3 s of flight took 1.3 s, less than a run's start on a loaded machine)
    first = start(tmp_path / "first", seconds=20)
    alone = start(tmp_path / "alone", domain=private_domain(), seconds=20)  # the same, alone
    run_id = flying(first)
    second = start(tmp_path / "second")
    beside = start(tmp_path / "beside", "--namespace", "/ac2")     # same domain, own namespace
    out, err = second.communicate(timeout=120)
    assert second.returncode == 2, out + err
    second_out = out
    assert "another fspk run holds namespace /fspk on ROS domain" in err and run_id in err, err
    assert "--namespace" in err and "--isolated" in err and "Traceback" not in err
    assert not (tmp_path / "second").exists()           # nothing of it started
    for p in (first, beside):
        out, err = p.communicate(timeout=120)
        assert p.returncode == 0, out + err
    assert alone.wait(timeout=120) == 0
    result = compare(load_recording(tmp_path / "first"), load_recording(tmp_path / "alone"))
    assert result["identical"] and result["compared"] > 1000, result
    s = json.loads((tmp_path / "first" / "summary.json").read_text())
    # a second that heard the first only after its listen (a loaded machine) gave way before
    # its first frame; its nodes' READY may have reached the first, which ignored them
    second_id = set(re.findall(r"run ([0-9a-f]{8})\n", second_out))
    assert set(s["foreign_messages"]) <= second_id and s["run_id"] == run_id, (s, out)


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


def test_messages_of_another_run_are_counted_named_and_never_used():
    """An impostor on the run's namespace (a graph that skipped the refusal): its frames,
    Done, commands and events, stamped with another run, are ignored — the section computes
    from its own run's inputs only — and counted and named."""
    from diagnostic_msgs.msg import DiagnosticArray
    from fspk_msgs.msg import AutopilotCommand, Done, Event, Frame
    from rclpy.node import Node

    from fspk_core.runtime import ros

    from .helpers import scas_cockpit
    box = {"diag": []}
    other = 0x5EED

    class Impostor(Node):
        def __init__(self, ns, ctx):
            super().__init__("impostor", context=ctx)
            self.pubs = [(self.create_publisher(cls, f"{ns}/{topic}", qos), cls)
                         for cls, topic, qos in ((Frame, "frame", ros.PROTOCOL_QOS),
                                                 (Done, "done", ros.PROTOCOL_QOS),
                                                 (AutopilotCommand, "autopilot/scas",
                                                  ros.DATA_QOS),
                                                 (Event, "events", ros.EVENT_QOS))]
            self.create_subscription(DiagnosticArray, "/diagnostics",
                                     lambda m: box["diag"].append(m), ros.VOLATILE_QOS)
            self.k = 0
            self.create_timer(0.02, self.send)

        def send(self):
            for pub, cls in self.pubs:
                extra = {"participant": "cockpit"} if cls is Done else (
                    {"elevator": 0.5} if cls is AutopilotCommand else {})
                pub.publish(cls(frame=self.k, run=other, **extra))
            self.k += 1
    h = scas_cockpit(Impostor)
    out = h.run(frames=200, init_frames=1)
    controls = out["cockpit/controls"]
    assert len(controls) == 200 and all(abs(m.elevator - 0.01) < 1e-9 for m in controls[2:])
    assert all(m.run == controls[0].run != other for m in controls)
    assert h.result.foreign.get(f"{other:08x}", 0) > 10        # the clock ignored its Done
    assert not [e for e in h.events if e.run == other]          # nor were its events recorded
    texts = [s.message for m in box["diag"] for s in m.status]
    assert any(f"another run ({other:08x}" in t for t in texts), texts


def test_a_killed_runs_lingering_participant_blocks_nobody(tmp_path):
    """SIGKILL leaves the run's DDS participant in discovery until its lease ends, but it
    sends no beacon: the next run on the namespace flies at once."""
    dead = start(tmp_path / "dead", "--duration", "60")
    flying(dead)
    dead.kill()
    dead.communicate(timeout=30)
    nxt = start(tmp_path / "next")
    out, err = nxt.communicate(timeout=120)
    assert nxt.returncode == 0, out + err
