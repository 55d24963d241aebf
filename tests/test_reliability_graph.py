"""Determinism, replay, recording under signals, bad input from a plug-in (real processes)."""
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from fspk_core.runtime.launcher import NodeSpec
from fspk_core.commands.record import compare, load_recording
from fspk_core.runtime.clock import ClockConfig
from fspk_core.testing import Harness, Script
from fspk_core.testing.harness import private_domain

from .helpers import scas_cockpit

pytestmark = pytest.mark.graph

SCENARIO = "config/scenarios/approach_engine_failure.yaml"


def fspk(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", *args], capture_output=True,
                          text=True, timeout=timeout)


# the tests of one module-scoped fixture share a worker of `pytest -n` (make test), the others
# are spread test by test
RUNS_GROUP = pytest.mark.xdist_group("reliability_runs")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    # module-scoped: set up before the per-test domain fixture, so it takes its own
    os.environ["ROS_DOMAIN_ID"] = str(private_domain())
    base = tmp_path_factory.mktemp("runs")
    made = {}
    # 13 s (the engine fails at 12 s) end before the landing: the run completes, its landing
    # checks cannot pass; the fixed-point pair flies 6 s
    for name, seconds, extra in (("a", 13, []), ("c", 13, ["--composed"]),
                                 ("fa", 6, ["--fixed-point"]),
                                 ("fc", 6, ["--fixed-point", "--composed"])):
        fspk("run", SCENARIO, "--duration", str(seconds), "--no-plots", "--out",
             str(base / name), *extra)
        summary = json.loads((base / name / "summary.json").read_text())
        assert summary["run_frames"] == seconds * 50
        assert summary["reason"].startswith("failed checks")
        made[name] = base / name
    return made


@RUNS_GROUP
def test_same_scenario_and_seed_same_frames_in_both_layouts(runs):
    a = load_recording(runs["a"])
    result = compare(a, load_recording(runs["c"]))
    assert result["identical"], result
    assert result["compared"] > 300 * 10


@RUNS_GROUP
def test_fixed_point_runs_are_deterministic_and_differ_from_float(runs):
    fa, fc = load_recording(runs["fa"]), load_recording(runs["fc"])
    assert compare(fa, fc)["identical"]
    assert not compare(load_recording(runs["a"]), fa)["identical"]
    summary = json.loads((runs["fa"] / "summary.json").read_text())
    assert summary["fixed_point"] is True


@RUNS_GROUP
def test_replay_inputs_reproduces_every_topic(runs, tmp_path):
    # the composed run (the layouts fly the same frames: the test above)
    r = fspk("replay", str(runs["c"]), "--inputs", "--no-plots", "--out", str(tmp_path / "re"))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "identical" in r.stdout
    s = json.loads((tmp_path / "re" / "summary.json").read_text())
    assert s["replay"]["identical"] and s["replay"]["played"] == ["pilot"]


@RUNS_GROUP
def test_replay_as_drives_the_instruments_from_the_recording(runs, tmp_path):
    played = "airframe,cockpit,engine,gear,aero,visual,pilot,scas,dcs"
    r = fspk("replay", str(runs["c"]), "--as", played, "--no-plots", "--out", str(tmp_path / "as"))
    assert r.returncode == 0, r.stdout + r.stderr
    s = json.loads((tmp_path / "as" / "summary.json").read_text())
    assert s["replay"]["identical"] and "instruments" not in s["replay"]["played"]
    bad = fspk("replay", str(runs["c"]), "--as", "wings", "--out", str(tmp_path / "x"))
    assert bad.returncode == 2 and "unknown participant(s) wings" in bad.stderr


@pytest.fixture
def start_run():
    """Start `fspk run` in the background; whatever a failed test leaves running is killed
    (its nodes follow it: PR_SET_PDEATHSIG)."""
    started = []

    def start(out, duration="40", extra=(), plots=False):
        # a session of its own, as a terminal's foreground job: a signal to its process
        # group reaches the launcher and whatever else is in the group, as Ctrl-C does
        p = subprocess.Popen([sys.executable, "-m", "fspk_core.commands.cli", "run", SCENARIO,
                              "--duration", duration, "--out", str(out), *extra,
                              *([] if plots else ["--no-plots"])],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             start_new_session=True)
        started.append(p)
        return p
    yield start
    for p in started:
        if p.poll() is None:
            p.kill()
            p.communicate()


def wait_for_bytes(path: Path, size: int, timeout=90.0):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if path.exists() and path.stat().st_size > size:
            return
        time.sleep(0.2)
    raise AssertionError(f"{path} never grew past {size} bytes")


@pytest.mark.parametrize("layout", [["--composed"], []], ids=["composed", "processes"])
def test_ctrl_c_ends_the_run_at_a_frame_boundary(tmp_path, start_run, layout):
    """SIGINT to the run's process group (a terminal's Ctrl-C) in each layout: every process
    gone within 3 s, exit 130, no traceback, a bag an independent MCAP reader opens with
    every frame up to the interrupt, a summary and a report page that say so."""
    from mcap.reader import make_reader
    out = tmp_path / "int"
    p = start_run(out, extra=layout, plots=bool(layout))     # (the sheets: composed only)
    wait_for_bytes(out / "run" / "run.mcap", 550_000)
    nodes = descendants(p)
    assert layout or len(nodes) >= 8, nodes
    os.killpg(p.pid, signal.SIGINT)
    t0 = time.monotonic()
    while [n for n in nodes if Path(f"/proc/{n}").exists()] and time.monotonic() - t0 < 10:
        time.sleep(0.05)
    nodes_gone = time.monotonic() - t0
    stdout, err = p.communicate(timeout=60)
    assert p.returncode == 130, stdout + err
    assert nodes_gone < 3.0, f"node processes took {nodes_gone:.1f} s to exit"
    assert "Traceback" not in stdout + err and "KeyboardInterrupt" not in err, err
    s = json.loads((out / "summary.json").read_text())
    assert s["interrupted"] == signal.SIGINT
    assert s["reason"].startswith(f"interrupted at frame {s['frames']} (t = ")
    assert "check FAIL" not in stdout and "check not reached" in stdout
    with open(out / "run.mcap", "rb") as f:
        frames = [m.log_time for _, channel, m in make_reader(f).iter_messages()
                  if channel.topic == "/fspk/frame"]
    assert len(frames) == s["frames"] >= 50
    rec = load_recording(out)
    assert sorted(rec.frames["airframe/state"]) == list(range(s["frames"]))
    page = (out / "report.html").read_text()
    assert "interrupted at frame" in page and "not reached" in page
    assert (out / "plots" / "longitudinal.png").exists() == bool(layout)


def test_a_second_ctrl_c_ends_at_once_and_bag_recover_mends_the_bag(tmp_path, start_run):
    out = tmp_path / "twice"
    p = start_run(out)
    wait_for_bytes(out / "run" / "run.mcap", 550_000)
    nodes = descendants(p)
    os.killpg(p.pid, signal.SIGINT)
    time.sleep(0.05)             # (wall time here only spaces the two presses of Ctrl-C)
    os.killpg(p.pid, signal.SIGINT)
    stdout, err = p.communicate(timeout=30)
    assert p.returncode == 130 and "Traceback" not in stdout + err, stdout + err
    t0 = time.monotonic()
    while any(Path(f"/proc/{n}").exists() for n in nodes) and time.monotonic() - t0 < 10:
        time.sleep(0.05)
    assert not [n for n in nodes if Path(f"/proc/{n}").exists()], "orphaned nodes"
    r = fspk("bag", "recover", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    assert len(load_recording(out).frames["frame"]) >= 50


def test_sigkill_then_bag_recover(tmp_path, start_run):
    p = start_run(tmp_path / "kill")
    wait_for_bytes(tmp_path / "kill" / "run" / "run.mcap", 800_000)
    nodes = descendants(p)
    assert len(nodes) >= 8, nodes               # the node server and the sections' processes
    p.kill()
    p.wait(timeout=30)
    t0 = time.monotonic()
    while any(Path(f"/proc/{n}").exists() for n in nodes) and time.monotonic() - t0 < 30:
        time.sleep(0.1)
    assert not [n for n in nodes if Path(f"/proc/{n}").exists()], "orphaned nodes"
    r = fspk("bag", "recover", str(tmp_path / "kill"))
    assert r.returncode == 0, r.stdout + r.stderr
    s = json.loads((tmp_path / "kill" / "summary.json").read_text())
    assert s["recovered"]["frames"] >= 50
    rec = load_recording(tmp_path / "kill")                     # a valid bag again
    assert len(rec.frames["frame"]) == s["recovered"]["frames"]
    page = (tmp_path / "kill" / "report.html").read_text()      # and its report page
    assert f"killed after frame {s['recovered']['last_frame']}" in page


def _processes():
    """(pid, parent pid, name) of every process (the name ps shows: comm)."""
    for d in filter(str.isdigit, os.listdir("/proc")):
        try:
            stat = Path(f"/proc/{d}/stat").read_text()
            parent = int(stat.rsplit(")", 1)[1].split()[1])
            name = stat[stat.index("(") + 1:stat.rindex(")")]
        except (OSError, ValueError, IndexError):
            continue
        yield int(d), parent, name


def descendants(run: subprocess.Popen) -> list[int]:
    """Every process below this `fspk run`: its node server and the nodes it forked."""
    procs = list(_processes())
    servers = [pid for pid, parent, _ in procs if parent == run.pid]
    return servers + [pid for pid, parent, _ in procs if parent in servers]


def node_pid(run: subprocess.Popen, participant: str, timeout=60.0) -> int:
    """The pid of the node process that this `fspk run` started for `participant` (not
    another test's: the suite runs on two workers): named fspk-<participant>, forked by
    the run's node server."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        names = {pid: name for pid, _, name in _processes()}
        for pid in descendants(run):
            if names.get(pid) == f"fspk-{participant}"[:15]:
                return pid
        time.sleep(0.1)
    raise AssertionError(f"no node process of {participant}")


def test_a_died_section_ends_the_run_naming_it_with_policy_abort(tmp_path, start_run):
    p = start_run(tmp_path / "abort")
    wait_for_bytes(tmp_path / "abort" / "run" / "run.mcap", 550_000)
    os.kill(node_pid(p, "gear"), signal.SIGKILL)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 1 and "gear: process exited with status -9 at frame " in err
    s = json.loads((tmp_path / "abort" / "summary.json").read_text())
    assert s["culprit"] == "gear" and not s["ok"]
    # every completed frame is in the bag; the gear may have published the frame in flight
    # when it was killed (the others' Done for it not yet in)
    from fspk_core.contract.protocol import DEFAULT_WINDOW
    recorded = len(load_recording(tmp_path / "abort").frames["gear/loads"])
    assert s["frames"] <= recorded <= s["frames"] + DEFAULT_WINDOW


@RUNS_GROUP
def test_died_sections_come_back_with_policy_hold_and_the_run_is_unchanged(runs, tmp_path,
                                                                           start_run):
    """Killed mid-run and restarted by fspk run, a section rejoins the running frame from its
    last checkpoint: every topic of every frame equals the uninterrupted run's. The airframe
    holds the most state; the cockpit reads a plug-in's (untrusted) topic."""
    out = tmp_path / "hold"
    p = start_run(out, duration="13", extra=["--policy", "hold"])
    wait_for_bytes(out / "run" / "run.mcap", 400_000)
    # The cockpit dies just after the airframe is back: before the airframe has read the
    # cockpit's last outputs, which the restarted cockpit then sends again.
    for victim in ("airframe", "cockpit"):
        os.kill(node_pid(p, victim), signal.SIGKILL)
        log = out / "logs" / f"{victim}.log"
        t0 = time.monotonic()
        while "rejoined at frame" not in log.read_text() and time.monotonic() - t0 < 60:
            time.sleep(0.1)
    _, err = p.communicate(timeout=240)
    for victim in ("airframe", "cockpit"):
        assert re.search(f"{victim}: process exited with status -9 at frame \\d+ .*; "
                         f"restarting it", err), err
    s = json.loads((out / "summary.json").read_text())
    assert s["run_frames"] == 650, s["reason"]
    assert s["restarts"] == {"airframe": 1, "cockpit": 1}
    result = compare(load_recording(runs["a"]), load_recording(out))
    assert result["identical"], result
    assert result["compared"] > 300 * 10


def test_nan_from_a_plugged_in_node_is_rejected_and_named():
    def scas(k, seen):
        return {"elevator": math.nan if 5 <= k < 8 else 0.01, "aileron": 0.0}
    h = Harness(NodeSpec("cockpit", "cockpit", {"flags": {"MASTER": 0, "SCAS": 1}}),
                constants="qstol", scripts=[
                    Script("airframe/air", lambda k, seen: {"eas": 40.0}),
                    Script("airframe/trim", lambda k, seen: {"throttle_pct": 50.0,
                                                             "elevator": -0.03}),
                    Script("autopilot/scas", scas)])
    out = h.run(frames=20, init_frames=1)["cockpit/controls"]
    elevators = np.array([m.elevator for m in out])
    assert np.all(np.isfinite(elevators))
    rejects = [e for e in h.events if e.kind == "reject"]
    assert len(rejects) == 3 and all("autopilot/scas" in e.detail for e in rejects)
    assert all("elevator" in e.detail and "nan" in e.detail.lower() for e in rejects)


def test_a_message_stamped_ahead_is_rejected_and_named():
    from diagnostic_msgs.msg import DiagnosticArray
    from fspk_msgs.msg import AutopilotCommand
    from rclpy.node import Node

    from fspk_core.runtime import ros
    box = {"diag": []}

    class Bogus(Node):
        """A plug-in gone wrong: commands stamped 10000 frames ahead, sent until one has been
        refused after /diagnostics matched (discovery between processes takes a while)."""
        def __init__(self, ns, ctx):
            super().__init__("bogus", context=ctx)
            self.pub = self.create_publisher(AutopilotCommand, f"{ns}/autopilot/scas",
                                             ros.DATA_QOS)
            self.create_subscription(DiagnosticArray, "/diagnostics",
                                     lambda m: box["diag"].append(m), ros.VOLATILE_QOS)
            self.sent = 0
            self.run = int(os.environ["FSPK_RUN_ID"])     # its run's (the launcher's)
            self.timer = self.create_timer(0.2, self.send)

        def send(self):
            if box["diag"] or self.sent > 40:
                self.timer.cancel()
                return
            self.pub.publish(AutopilotCommand(frame=10000 + self.sent, run=self.run,
                                              elevator=0.5))
            self.sent += 1
    out = scas_cockpit(Bogus).run(frames=300, init_frames=1)["cockpit/controls"]
    assert all(abs(m.elevator - 0.01) < 1e-9 for m in out[2:])     # the bogus one never used
    texts = [s.message for m in box["diag"] for s in m.status]
    assert any("autopilot/scas" in t and "ahead" in t for t in texts), texts


def test_a_plugin_stamping_one_frame_ahead_is_named():
    """Within the window an early stamp looks legal; the consumer, holding the later stamps
    but not the one it needs, names the topic and says its producer stamps wrongly."""
    from diagnostic_msgs.msg import DiagnosticArray
    from fspk_msgs.msg import AutopilotCommand, Done, Frame
    from fspk_msgs.srv import JoinRoster
    from rclpy.node import Node

    from fspk_core.runtime import ros
    from fspk_core.testing import TestRunError
    texts = []

    class OffByOne(Node):
        """A plug-in on the roster that stamps its command for frame k with k + 1."""
        def __init__(self, ns, ctx):
            super().__init__("off_by_one", context=ctx)
            self.pub = self.create_publisher(AutopilotCommand, f"{ns}/autopilot/scas",
                                             ros.DATA_QOS)
            self.done = self.create_publisher(Done, f"{ns}/done", ros.PROTOCOL_QOS)
            self.create_subscription(Frame, f"{ns}/frame", self.tick, ros.PROTOCOL_QOS)
            self.create_subscription(DiagnosticArray, "/diagnostics",
                                     lambda m: texts.extend(s.message for s in m.status),
                                     ros.VOLATILE_QOS)
            self.join_client = self.create_client(JoinRoster, f"{ns}/clock/join")
            self.first, self.ticks = None, []
            self.timer = self.create_timer(0.05, self.join)

        def join(self):
            if not self.join_client.service_is_ready():
                return
            self.timer.cancel()
            req = JoinRoster.Request(participant="off_by_one", join=True,
                                     provides=["autopilot/scas"])
            self.join_client.call_async(req).add_done_callback(self.joined)

        def joined(self, future):
            self.first = int(future.result().frame)
            for k in self.ticks:
                self.answer(k)

        def tick(self, msg):
            self.run = msg.run                   # (its Done carries the run's identity)
            if self.first is None:
                self.ticks.append(int(msg.frame))
            else:
                self.answer(int(msg.frame))

        def answer(self, k):
            if k >= self.first:
                self.pub.publish(AutopilotCommand(frame=k + 1, run=self.run, elevator=0.01))
                self.done.publish(Done(frame=k, participant="off_by_one", run=self.run))
    h = Harness(NodeSpec("cockpit", "cockpit", {"flags": {"MASTER": 0, "SCAS": 1}}),
                constants="qstol", watchers=[OffByOne], scripts=[
                    Script("airframe/air", lambda k, seen: {"eas": 40.0}),
                    Script("airframe/trim", lambda k, seen: {"throttle_pct": 50.0})])
    h.clock = ClockConfig(dt=0.02, deadline_s=4.0,     # the consumer reports after 1 s
                          expected={"off_by_one": ["autopilot/scas"]})
    with pytest.raises(TestRunError, match="cockpit"):
        h.run(frames=3000, init_frames=1)
    assert any("autopilot/scas@" in t and "stamps frames wrongly" in t for t in texts), texts
