"""Graph tests (real processes and DDS): a crash ends the run cleanly, a non-finite output is
an error that names its section, field and frame."""
import json
import subprocess
import sys

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from fspk_core import testing as kit
from fspk_core.testing import Harness, NodeSpec, Script

pytestmark = pytest.mark.graph


def test_a_crash_ends_the_run_with_exit_1_and_a_complete_readable_bag(tmp_path):
    """A take-off begun 30 m beside the centre line is a runway excursion in its first RUN
    frame: RUN stops after the frames in flight, fspk run exits 1 naming the crash, the
    summary and the bag hold the event, and the bag holds every completed frame."""
    scn = tmp_path / "off_runway.yaml"
    text = open("config/scenarios/takeoff.yaml").read().replace("y0_m: 0.0", "y0_m: 30.0")
    assert "y0_m: 30.0" in text
    scn.write_text(text)
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "fspk_core.commands.cli", "run", str(scn),
                        "--out", str(out), "--composed", "--no-plots"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "crash: runway excursion" in r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["crash"].startswith("crash: runway excursion") and s["culprit"] == "gear"
    crashes = [e for e in s["events"] if e["kind"] == "crash"]
    assert len(crashes) == 1 and crashes[0]["detail"]["what"] == "runway excursion"
    first_run = s["trim"]["init_frames"]
    assert crashes[0]["frame"] == first_run
    assert s["frames"] == first_run + 3 and s["run_frames"] == 3   # the crash + the window
    with open(out / "run.mcap", "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        frames = {}
        for _, channel, _, msg in reader.iter_decoded_messages(
                topics=["/fspk/airframe/state", "/fspk/gear/loads", "/fspk/events"]):
            frames.setdefault(channel.topic, []).append(msg)
    for topic in ("/fspk/airframe/state", "/fspk/gear/loads"):
        assert [m.frame for m in frames[topic]] == list(range(s["frames"])), topic
    assert any(m.kind == "crash" for m in frames["/fspk/events"])


def test_a_non_finite_output_is_an_error_naming_section_field_and_frame():
    """The gear fed a state its equations cannot take (n3 = 0 with the wheels in the ground:
    (5.1.4) divides by n3) computes infinite loads: the node refuses to publish them and the
    run ends naming gear, the field and the frame."""
    state = {"h": -1.0, "z_e": 1.0, "n3": 0.0, "u": 0.0}
    h = Harness(NodeSpec("gear", "gear", {}), constants="qstol", composed=True, scripts=[
        Script("airframe/state", lambda k, seen: state),
        Script("cockpit/controls", lambda k, seen: {})])
    with pytest.raises(kit.TestRunError) as e:
        h.run(frames=4, init_frames=2)
    assert "gear at frame 0: ValueError: output gear/loads field" in str(e.value)
    assert str(e.value).endswith(("is inf", "is -inf", "is nan"))
