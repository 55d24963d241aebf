"""Unit test (no ROS): a participant's pure part (runtime/participant.py) — what a section node
computes for a frame: commands due, inputs checked, the step, outputs stamped and encoded,
what happened in order, an error named."""
from __future__ import annotations

import numpy as np
import pytest

from fspk_core.contract.model import MODE_HOLD, MODE_RUN, CommandError, FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.runtime.cdr import codec, frame_of

pytestmark = pytest.mark.unit

USER = "aero/user_terms"
OUT = "autopilot/scas"


class Law(SectionModel):
    name = "law"
    inputs = (InputSpec("user", USER, 0, optional=True, untrusted=True),)
    outputs = (OUT,)
    commands = ("gain",)

    def __init__(self):
        self.gain, self.calls = 1.0, 0

    def apply_command(self, kind, args):
        if kind != "gain":
            raise CommandError(kind)
        self.gain = args["value"]

    def step(self, frame, inputs):
        self.calls += 1
        user = inputs["user"]
        if user is not None and user["d_c_l"][0] > 1e6:
            raise ValueError("far too much lift")
        lift = 0.0 if user is None else float(user["d_c_l"][0])
        if lift < 0:
            self.events.append(("crash", {"what": "negative lift", "member": 0}))
        return {OUT: {"wheel_deg": np.array([self.gain * lift])}}


def participant():
    from fspk_core.runtime.participant import ParticipantCore
    core = ParticipantCore(Law, "law", {OUT: "fspk/base_link"})
    core.model = Law()
    return core


def user_terms(k, d_c_l):
    c = codec("fspk_msgs/msg/AeroUserTerms")
    return c.encode(c.plain(k, 0, {"d_c_l": np.array([d_c_l])}, "fspk/base_link", 7))


def frame(k, mode=MODE_RUN):
    return FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=mode, run_frame=k)


def test_a_frame_computed_stamped_and_its_commands_applied_first():
    core = participant()
    core.commands.at(3, ("gain", {"value": 2.0}))
    out = core.compute(frame(3), {"user": user_terms(3, 0.5)}, 60_000_000, 20_000_000, 7)
    assert not out.error and out.happened == [("event", "gain", {"value": 2.0})]
    (topic, raw), = out.encoded
    assert topic == OUT and frame_of(raw) == 3
    assert codec("fspk_msgs/msg/AutopilotCommand").values(raw)["wheel_deg"] == 1.0


def test_a_bad_input_of_a_users_node_is_refused_and_the_last_valid_one_used():
    core = participant()
    core.compute(frame(0), {"user": user_terms(0, 0.25)}, 0, 20_000_000, 7)
    out = core.compute(frame(1), {"user": user_terms(1, float("nan"))}, 20_000_000,
                       20_000_000, 7)
    assert out.happened == [("reject", USER, "d_c_l", "non-finite value nan")]
    raw = dict(out.encoded)[OUT]
    assert codec("fspk_msgs/msg/AutopilotCommand").values(raw)["wheel_deg"] == 0.25


def test_hold_sends_the_last_outputs_again_and_a_crash_ends_the_flight():
    core = participant()
    core.compute(frame(0), {"user": user_terms(0, -1.0)}, 0, 20_000_000, 7)
    assert core.model.calls == 1
    out = core.compute(frame(1, MODE_HOLD), {"user": None}, 20_000_000, 20_000_000, 7)
    assert core.model.calls == 1 and out.encoded          # not stepped: the last outputs
    out = core.compute(frame(2), {"user": user_terms(2, -1.0)}, 40_000_000, 20_000_000, 7)
    assert out.end == "crash: negative lift (frame 2, law)"
    assert out.happened == [("event", "crash", {"what": "negative lift", "member": 0})]


def test_an_error_of_the_model_is_named_with_its_frame_and_nothing_is_sent():
    core = participant()
    out = core.compute(frame(4), {"user": user_terms(4, 1e9)}, 80_000_000, 20_000_000, 7)
    assert out.error == "law at frame 4: ValueError: far too much lift"
    assert "Traceback" in out.trace and out.encoded == []
