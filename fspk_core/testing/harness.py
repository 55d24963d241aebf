"""Test kit: run one node in the lockstep frame against scripted neighbours (docs/testing.md).

    from fspk_core.testing import Harness, NodeSpec, Script
    h = Harness(NodeSpec("engine", "engine"), scripts=[
            Script("airframe/air", lambda k, seen: {"qbar_s": 5e5, "mach": 0.1}),
            Script("cockpit/controls", lambda k, seen: {"throttle_engine_pct": [60] * 4})],
        constants="qstol")
    out = h.run(frames=100)                  # {topic: [message of frame 0, 1, ...]}
    out["engine/outputs"][99].thrust
    h.events                                 # commands applied, inputs rejected

Everything is real: the node (its own process, or in this process with composed=True),
the clock, the scripted neighbours and the collector are rclpy nodes talking over Fast DDS,
under a private ROS_DOMAIN_ID, localhost only. A script gets the frame index and what the
node under test published in earlier frames (`seen`, {topic: [msgs]}), so a mock can close
the loop (seen[topic][j] holds the fields of frame j). A script with lag=0 sees the node's
frame-k outputs in frame k itself, as a section downstream of it reads them (the aero
section reads airframe/air so; fspk verify's rigid-body aerodynamics do). Neighbour topics
read with lag 1 by the node are published stamped k for frame k, exactly as the real
producer would.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from fspk_core.recording.bag import deserialize
from fspk_core.runtime.ros import private_domain
from fspk_core.runtime.clock import ClockConfig, RunResult
from fspk_core.runtime.launcher import InProcess, Launcher, NodeSpec
from fspk_core.contract.model import SectionModel
from fspk_core.runtime.msgdefs import default_values
from fspk_core.contract.protocol import InputSpec
from fspk_core.recording.recorder import RecorderNode, recorded_topics, recorder_spec
from fspk_core.contract.topics import TOPICS, full


@dataclass
class Script:
    """A neighbour topic and the function giving its fields for frame k."""
    topic: str
    values: object                      # values(k, seen) -> {field: value}
    participant: str | None = None      # defaults to "mock_<topic>"
    lagged: bool = False                # published during frame k stamped k-1
    lag: int = 1                        # reads the node's outputs of frame k - lag


class TestRunError(RuntimeError):
    pass


def _scripted_model(script: Script, watched: list[tuple[str, int]]) -> SectionModel:
    name = script.participant or "mock_" + script.topic.replace("/", "_")
    type_name = TOPICS[script.topic].split("/")[-1]
    defaults = default_values(type_name)
    outputs = () if script.lagged else (script.topic,)
    lagged = (script.topic,) if script.lagged else ()
    inputs = tuple(InputSpec(f"w{i}", t, lag) for i, (t, lag) in enumerate(watched))

    class Scripted(SectionModel):
        def step(self, frame, got):
            for inp in self.inputs:
                if got.get(inp.name) is not None:
                    self.seen.setdefault(inp.topic, []).append(got[inp.name])
            k = frame.k - 1 if script.lagged else frame.k
            if k < 0:
                return {}
            values = dict(defaults)
            values.update(script.values(k, self.seen))
            return {script.topic: {f: np.atleast_1d(v) if np.ndim(v) == 0 else np.asarray(v)
                                   for f, v in values.items()}}

    Scripted.name, Scripted.inputs = name, inputs
    Scripted.outputs, Scripted.lagged_outputs = outputs, lagged
    model = Scripted()
    model.seen = {}
    return model


class Harness:
    """One node under test, scripted neighbours, a clock and a collector."""

    def __init__(self, node: NodeSpec, scripts: list[Script] = (), *, dt: float = 0.02,
                 constants: str | None = None, composed: bool = False,
                 clock: ClockConfig | None = None, namespace: str = "/fspk", watchers=()):
        self.node = node
        self.scripts = list(scripts)
        self.dt = dt
        self.constants = constants
        self.composed = composed
        self.clock = clock
        self.ns = namespace
        self.result: RunResult | None = None
        self.watchers = list(watchers)     # make(namespace, context) -> Node, off the roster

    def run(self, frames: int, init_frames: int = 1) -> dict[str, list]:
        from fspk_core.runtime.section import SectionNode
        spec = self.node.spec()
        watched, foreign = recorded_topics([spec])
        # Scripts see the node's frame-k outputs at k + s.lag; its lagged outputs are
        # left out, since reading them would close a lag-0 loop through the node.
        models = [_scripted_model(s, [(t, s.lag) for t, lag in watched if lag == 0])
                  for s in self.scripts]
        in_process = [InProcess(m.name, m.spec(), lambda ns, ctx, m=m: SectionNode(
            type(m), namespace=ns, model=m, participant=m.name, context=ctx,
            finite_outputs=False)) for m in models]
        collected = {}

        def make_recorder(ns, ctx):
            collected["rec"] = RecorderNode(watched, namespace=ns, context=ctx)
            return collected["rec"]
        in_process.append(InProcess("recorder", recorder_spec(watched), make_recorder))
        nodes = [self.node]
        if self.constants:
            nodes.insert(0, NodeSpec("constants", "constants", {"aircraft": self.constants},
                                     on_roster=False))
        cfg = self.clock or ClockConfig(dt=self.dt)
        cfg.schedule = replace(cfg.schedule, run_frames=frames - init_frames,
                               init_frames=init_frames)
        launcher = Launcher(nodes, cfg, namespace=self.ns, composed=self.composed,
                            in_process=in_process, watchers=self.watchers, isolated=True)
        self._models = models
        self.result = launcher.run()
        rec = collected["rec"]
        out: dict[str, list] = {}
        for (topic, stamp), raw in sorted(rec.frames.items(), key=lambda kv: kv[0][1]):
            rel = topic[len(self.ns) + 1:]
            out.setdefault(rel, []).append(deserialize(raw, TOPICS[rel]))
        self.outputs = out
        self.events = [deserialize(raw, TOPICS["events"]) for topic, _, raw in rec.ungated
                       if topic == full(self.ns, "events")]
        # what the collector recorded as it came: events, diagnostics, /clock, and any
        # other topic that appeared under the namespace (topic, raw CDR)
        self.other_messages = [(topic, raw) for topic, _, raw in rec.ungated]
        if not self.result.ok:
            raise TestRunError(f"run failed: {self.result.reason}")
        return out


__all__ = ["Harness", "Script", "NodeSpec", "ClockConfig", "TestRunError", "private_domain",
           "full"]
