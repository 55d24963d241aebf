"""A user's own nodes in the lockstep graph (docs/write-your-own-control-law.md): the three
ways exactly as the doc prints them, expected participants, refused joins, the join
timeout, recording and replay without the participant, and the test kit on a law from a
folder outside the repository. Real processes over Fast DDS, each test on its own domain.
"""
import json
import os
import signal
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from fspk_core.commands.record import load_recording

pytestmark = pytest.mark.graph

REPO = Path(__file__).resolve().parents[1]
DOC = REPO / "docs" / "write-your-own-control-law.md"
BIN = Path(sys.executable).parent


def doc_commands(section: str) -> list[str]:
    """The commands of one way ("## 1." ...), as printed, comments cut."""
    text = DOC.read_text()
    body = text.split(f"## {section}", 1)[1].split("\n## ", 1)[0]
    lines = [ln.strip() for ln in body.splitlines() if ln.startswith("    ")]
    return [re.sub(r"\s+#.*$", "", ln) for ln in lines
            if ln.split()[0] in ("fspk", "python", "cd")]


@pytest.fixture
def workdir(tmp_path):
    """A fresh folder with the repository's examples/ in it: commands run as printed and
    write their runs/ here."""
    (tmp_path / "examples").symlink_to(REPO / "examples")
    return tmp_path


def shell(cmd: str, cwd: Path) -> subprocess.Popen:
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    # its own session: a command that hangs is ended with everything it started (finish)
    return subprocess.Popen(["bash", "-c", cmd], cwd=cwd, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)


def wait_for_line(proc: subprocess.Popen, needle: str) -> list[str]:
    """Read the process's output until a line holds `needle` (no sleeps)."""
    seen = []
    for line in proc.stdout:
        seen.append(line)
        if needle in line:
            return seen
    raise AssertionError(f"never printed {needle!r}:\n{''.join(seen)}")


def finish(proc: subprocess.Popen, seen=()) -> tuple[int, str]:
    try:
        out, _ = proc.communicate(timeout=300)
    except subprocess.TimeoutExpired:
        # not left behind: an orphan that spins would slow every test after this one
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        raise AssertionError(f"{proc.args[-1]!r} did not end within 300 s:\n"
                             + "".join(seen) + out) from None
    return proc.returncode, "".join(seen) + out


def the_run(cwd: Path) -> tuple[Path, dict]:
    (run,) = (cwd / "runs").iterdir()
    return run, json.loads((run / "summary.json").read_text())


def assert_law_flew_every_frame(run: Path, summary: dict, participant: str):
    assert summary["ok"], summary["reason"]
    assert summary["checks"][0]["value"] < 3.0        # bank held (6.3 deg without the law)
    rec = load_recording(run)
    stamps = sorted(rec.frames["autopilot/scas"])
    assert stamps == list(range(summary["frames"])), "a frame without the law's command"
    assert rec.participants[participant] == (0, ["autopilot/scas"])


def test_way_1_scenario_plugin_by_import_path(workdir):
    (cmd,) = doc_commands("1.")
    code, out = finish(shell(cmd, workdir))
    assert code == 0, out
    run, summary = the_run(workdir)
    assert_law_flew_every_frame(run, summary, "wing_leveler")
    assert "ROS 2 domain " + os.environ["ROS_DOMAIN_ID"] + ", namespace /fspk" in out


def test_way_2_fspk_node_started_after_the_run_expects_it(workdir):
    """The run waits for the expected law, which starts after it: lockstep from frame 0. A
    second node nobody expected is refused and named, the run unharmed. The recording then
    re-flies bit for bit without the law."""
    run_cmd, node_cmd = doc_commands("2.")
    run = shell(run_cmd, workdir)
    seen = wait_for_line(run, "waiting for wing_leveler to join")
    stranger = shell(node_cmd + " --participant stranger", workdir)
    code, out = finish(stranger)
    assert code == 1 and "'stranger' is not expected by this run" in out, out
    node = shell(node_cmd, workdir)
    node_code, node_out = finish(node)
    code, out = finish(run, seen)
    assert code == 0 and node_code == 0, out + node_out
    assert "joined at frame 0" in node_out and "the run ended: completed" in node_out
    bag, summary = the_run(workdir)
    assert_law_flew_every_frame(bag, summary, "wing_leveler")
    kinds = [(e["kind"], e["detail"]["participant"]) for e in summary["events"]
             if e["source"] == "clock"]
    assert ("join_refused", "stranger") in kinds and ("join", "wing_leveler") in kinds
    # the page names the law that joined and the command that starts it again
    page = (bag / "report.html").read_text()
    assert "fspk node wing_leveler:WingLeveler --participant wing_leveler" in page, page
    replay = subprocess.run([BIN / "fspk", "replay", str(bag), "--inputs", "--no-plots", "--out",
                             str(workdir / "replay")], capture_output=True, text=True,
                            timeout=300)
    assert replay.returncode == 0 and "identical" in replay.stdout, replay.stdout + replay.stderr
    played = json.loads((workdir / "replay" / "summary.json").read_text())["replay"]["played"]
    assert played == ["wing_leveler"]


def test_way_3_plain_rclpy_node(workdir):
    run_cmd, node_cmd = doc_commands("3.")
    source = (REPO / "examples" / "plain_wing_leveler.py").read_text()
    imports = {m.split()[1].split(".")[0] for m in re.findall(r"^(?:from|import) \S+", source,
                                                               re.M)}
    assert imports <= {"math", "sys", "rclpy", "fspk_msgs"}, imports
    node = shell(node_cmd, workdir)          # first this time: it waits for the clock
    run = shell(run_cmd, workdir)
    code, out = finish(run)
    node_code, node_out = finish(node)
    assert code == 0 and node_code == 0, out + node_out
    bag, summary = the_run(workdir)
    assert_law_flew_every_frame(bag, summary, "plain_leveler")


def test_a_participant_that_never_comes_ends_the_run_naming_it(tmp_path):
    r = subprocess.run([BIN / "fspk", "run", str(REPO / "examples" / "level_pulse.yaml"),
                        "--composed", "--expect", "ghost", "--join-timeout", "1", "--out",
                        str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1
    assert "expected participant(s) never joined within 1 s: ghost" in r.stderr


def test_the_test_kit_runs_a_law_from_a_folder_outside_the_repository(tmp_path, monkeypatch):
    repo = tmp_path / "my_repo"
    (repo / "laws").mkdir(parents=True)
    (repo / "laws" / "__init__.py").write_text("")
    (repo / "laws" / "leveler.py").write_text(textwrap.dedent('''
        import numpy as np
        from fspk_core.contract import InputSpec, SectionModel

        class Leveler(SectionModel):
            name = "leveler"
            inputs = (InputSpec("state", "airframe/state", 0),)
            outputs = ("autopilot/scas",)

            def __init__(self, n=1, k_phi=6.0):
                self.n, self.k_phi = n, k_phi

            def step(self, frame, inputs):
                out = {ch: np.zeros(self.n) for ch in ("wheel_deg", "throttle_pct", "flap",
                       "spoiler", "stabilizer", "elevator", "aileron", "rudder")}
                out["wheel_deg"] = -self.k_phi * np.degrees(inputs["state"]["phi"])
                return {"autopilot/scas": out}
    '''))
    monkeypatch.chdir(repo)
    from fspk_core.testing import Harness, NodeSpec, Script
    h = Harness(NodeSpec("laws.leveler:Leveler", "leveler", {"k_phi": 2.0}), scripts=[
        Script("airframe/state", lambda k, seen: {"phi": 0.01 * k})])
    out = h.run(frames=12)
    wheel = [m.wheel_deg for m in out["autopilot/scas"]]
    assert wheel == pytest.approx([-2.0 * 0.57295779513 * k for k in range(12)])


def test_a_topic_that_appears_under_the_namespace_is_recorded_with_its_type():
    """The recorder discovers a topic nobody declared (a user's node publishing its own
    debug values) and records it as it comes (it looks every 0.5 s of wall time)."""
    from rclpy.node import Node
    from std_msgs.msg import Float64

    from fspk_core.recording.bag import deserialize
    from fspk_core.testing import Harness, NodeSpec, Script

    class Debug(Node):
        def __init__(self, ns, ctx):
            super().__init__("user_debug", context=ctx)
            pub = self.create_publisher(Float64, f"{ns}/user/bank_error", 10)
            self.create_timer(0.05, lambda: pub.publish(Float64(data=1.5)))

    h = Harness(NodeSpec("scas", "scas"), watchers=[Debug], scripts=[
        Script("airframe/state", lambda k, seen: {"p": 0.01})])
    h.run(frames=500)
    got = [deserialize(raw, "std_msgs/msg/Float64").data
           for topic, raw in h.other_messages if topic == "/fspk/user/bank_error"]
    assert got and set(got) == {1.5}


def test_a_params_run_is_tuned_live_and_replays_bit_for_bit(tmp_path):
    """`fspk run --params FILE` sets the law's gains before it flies; `fspk param get/set`
    reads and tunes them while it flies (a fixed option refused, exit 1); the record carries
    both, so `fspk replay --inputs` reproduces the run bit for bit, and its report page shows
    the changed value and the command with --params."""
    params = tmp_path / "gains.yaml"
    params.write_text("/fspk/wing_leveler:\n  ros__parameters:\n    k_phi: 1.5\n")
    out = tmp_path / "run"
    run = subprocess.Popen([BIN / "fspk", "run", str(REPO / "examples" / "level_pulse_plugin.yaml"),
                            "--params", str(params), "--duration", "6", "--rate", "1",
                            "--composed", "--no-plots", "--quiet", "--out", str(out)],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    seen = wait_for_line(run, "ROS 2 domain")

    def param(*args):             # (the three at once: each waits for discovery)
        return subprocess.Popen([BIN / "fspk", "param", *args], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
    calls = [param("get", "wing_leveler", "k_phi"), param("set", "wing_leveler", "k_p", "0.5"),
             param("set", "cockpit", "flags", "{}")]
    (got, _), (tuned, _), (fixed, _) = [c.communicate(timeout=60) for c in calls]
    codes = [c.returncode for c in calls]
    assert codes[0] == 0 and "k_phi = 1.5" in got, got
    assert codes[1] == 0 and "applied at its next frame" in tuned, tuned
    assert codes[2] == 1 and "read-only parameter: flags" in fixed, fixed
    code, text = finish(run, seen)
    # (the tuned law may hold the bank worse than the scenario's check wants: 0 or 1)
    assert code in (0, 1) and "check " in text, text
    summary = json.loads((out / "summary.json").read_text())
    assert [e["detail"] for e in summary["events"] if e["kind"] == "parameter"] == [{"k_p": 0.5}]
    page = (out / "report.html").read_text()
    assert "wing_leveler.k_phi = 1.5" in page
    assert re.search(r"<pre>fspk run [^<]*--params [^<]*gains\.yaml", page), page
    r = subprocess.run([BIN / "fspk", "replay", str(out), "--inputs", "--no-plots", "--out",
                        str(tmp_path / "re")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "identical" in r.stdout, r.stdout + r.stderr


def test_an_isolated_run_prints_the_command_that_joins_it(workdir):
    """`fspk run --isolated --expect NAME` draws a private domain and prints the `fspk node
    --domain N --namespace NS` command; that command, with the law's class, joins it."""
    run = shell("fspk run examples/level_pulse.yaml --expect wing_leveler --isolated "
                "--duration 4 --no-plots --quiet", workdir)
    seen = wait_for_line(run, "join it: ")
    command = seen[-1].split("join it: ", 1)[1].strip()
    domain = int(re.search(r"--domain (\d+)", command).group(1))
    assert 30 <= domain <= 101 and str(domain) != os.environ["ROS_DOMAIN_ID"], command
    assert command.endswith("--participant wing_leveler module:Class"), command
    node = shell("cd examples && " + command.replace("module:Class", "wing_leveler:WingLeveler"),
                 workdir)
    node_code, node_out = finish(node)
    code, out = finish(run, seen)
    assert code == 0 and node_code == 0, out + node_out
    assert f"on ROS 2 domain {domain}" in node_out and "joined at frame 0" in node_out
