"""The frame protocol over real DDS: relay participants wired as the report's data flow."""
import time

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.node import Node

from fspk_core.runtime import ros
from fspk_core.recording.bag import comparable
from fspk_core.runtime.clock import ClockConfig
from fspk_core.contract.schedule import Schedule
from fspk_core.runtime.launcher import InProcess, Launcher, NodeSpec
from fspk_core.contract.protocol import ProtocolError
from fspk_core.recording.recorder import RecorderNode, recorder_spec
from fspk_core.runtime.relay import report_dataflow
from fspk_core.contract.topics import TOPICS

pytestmark = pytest.mark.graph


def run_relays(composed, frames=40, delay_s=0.0, edit=None, clock=None, watchers=()):
    flow = report_dataflow(delay_s)
    if edit:
        edit(flow)
    nodes = [NodeSpec("relay", n, o) for n, o in flow.items()]
    gated = []
    for o in flow.values():
        gated += [(t, 0) for t in o["outputs"]] + [(t, 1) for t in o["lagged_outputs"]]
    box = {}

    def make(ns, ctx):
        box["rec"] = RecorderNode(gated, namespace=ns, context=ctx)
        return box["rec"]
    cfg = clock or ClockConfig(dt=0.02, schedule=Schedule(run_frames=frames))
    # (a private domain of its own, as the test kit's runs: the protocol, not the claim)
    launcher = Launcher(nodes, cfg, composed=composed, watchers=watchers, isolated=True,
                        in_process=[InProcess("recorder", recorder_spec(gated), make)])
    result = launcher.run()
    frames_ = {key: comparable(raw, TOPICS[key[0][len("/fspk/"):]])
               for key, raw in box["rec"].frames.items()}
    return result, frames_


def test_random_delays_give_identical_frames_in_both_layouts():
    runs = []
    for composed in (False, False, True, True):
        result, frames = run_relays(composed, frames=30, delay_s=0.003)
        assert result.ok, result.reason
        runs.append(frames)
    first = runs[0]
    assert len(first) == 31 * 12 + 30          # 12 topics per frame, forces stamped k-1
    for other in runs[1:]:
        assert other.keys() == first.keys()
        diff = [k for k in first if first[k] != other[k]]
        assert not diff, f"frames differ at {sorted(diff, key=lambda k: k[1])[:3]}"


class DiagnosticsListener(Node):
    def __init__(self, ns, ctx):
        super().__init__("diag_listener", context=ctx)
        self.seen = []
        self.create_subscription(DiagnosticArray, "/diagnostics",
                                 lambda m: self.seen.append((time.monotonic(), m)),
                                 ros.VOLATILE_QOS)


def stall_gear(at, seconds):
    def edit(flow):
        flow["gear"]["stall_at"] = at
        flow["gear"]["stall_s"] = seconds
    return edit


def test_stalled_participant_is_named_and_abort_ends_the_run():
    box = {}

    def listener(ns, ctx):
        box["l"] = DiagnosticsListener(ns, ctx)
        return box["l"]
    # (4 s: on two busy test workers a process can be starved of a second or two)
    cfg = ClockConfig(dt=0.02, schedule=Schedule(run_frames=200), deadline_s=4.0, policy="abort")
    t0 = time.monotonic()
    result, frames = run_relays(False, edit=stall_gear(10, 3600.0), clock=cfg,
                                watchers=[listener])
    assert not result.ok
    assert result.culprit == "gear" and "gear" in result.reason
    assert result.frames == 10                 # frames 0..9 completed, 10 never
    named = [m for t, m in box["l"].seen
             if any("gear" in s.message for s in m.status)]
    assert named, "the stalled participant was not named in /diagnostics"
    assert time.monotonic() - t0 < 30


def test_hold_policy_waits_for_the_late_participant():
    box = {}

    def listener(ns, ctx):
        box["l"] = DiagnosticsListener(ns, ctx)
        return box["l"]
    cfg = ClockConfig(dt=0.02, schedule=Schedule(run_frames=30), deadline_s=0.3, policy="hold")
    # Multi-process: in one process a stalled node stalls the clock's thread with it.
    result, frames = run_relays(False, edit=stall_gear(5, 1.5), clock=cfg, watchers=[listener])
    assert result.ok, result.reason
    assert result.frames == 31
    assert any("gear" in s.message for _, m in box["l"].seen for s in m.status)


def test_lag0_cycle_is_refused_before_start():
    def edit(flow):
        flow["airframe"]["inputs"] = [["aero/coefficients", 0]]
    with pytest.raises(ProtocolError, match="lag-0 cycle: .*airframe"):
        run_relays(False, edit=edit)


def test_a_participant_joins_at_run_time():
    from fspk_core.runtime.relay import relay_class
    from fspk_core.runtime.section import SectionNode
    box = {}

    def joiner(ns, ctx):
        options = {"inputs": [["airframe/state", 0]], "outputs": []}
        cls = relay_class("late", options)
        box["node"] = SectionNode(cls, namespace=ns, model=cls(), participant="late",
                                  context=ctx)
        box["node"].join()
        return box["node"]
    cfg = ClockConfig(dt=0.02, schedule=Schedule(run_frames=400), deadline_s=5.0, allow_join=True)
    result, frames = run_relays(True, clock=cfg, watchers=[joiner])
    assert result.ok, result.reason
    node = box["node"]                                  # every frame from its first, in order
    assert node.first_computed is not None
    assert node.frames_computed == result.frames - node.first_computed > 0
