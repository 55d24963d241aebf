"""The frame protocol's floor: the default scenario's graph with every participant replaced
by a relay that computes nothing (its inputs, lags and fspk topics; the ROS view's standard
topics left out, so the figure is an upper bound), recorded to a bag as a run is — what
`fspk run` would fly with models that cost nothing (docs/performance.md, "what bounds the
graph"). `fspk bench` prints it beside the graph's figures, so each is also a ratio to its
floor in the same run; bench/protocol_bench.py measures it alone, and the report's own data
flow too.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

from fspk_core.commands.run import plan
from fspk_core.commands.scenario import load_scenario
from fspk_core.contract.protocol import DEFAULT_WINDOW
from fspk_core.contract.schedule import Schedule
from fspk_core.contract.topics import topic_type
from fspk_core.paths import CONFIG
from fspk_core.recording.recorder import RecorderNode, recorded_topics, recorder_spec
from fspk_core.runtime.clock import ClockConfig
from fspk_core.runtime.launcher import InProcess, Launcher, NodeSpec

SCENARIO = CONFIG / "scenarios" / "approach_engine_failure.yaml"


def scenario_dataflow() -> dict[str, dict]:
    """Relay options for each participant of the default scenario: its inputs with their
    lags (but optional ones nobody publishes, as a user's aero terms), and the fspk topics
    it publishes."""
    specs = [node.spec() for node in plan(load_scenario(SCENARIO)) if node.on_roster]
    published = {t for sp in specs for t in (*sp.outputs, *sp.lagged_outputs)}
    flow = {}
    for n, sp in enumerate(specs):
        ours = [t for t in sp.outputs if topic_type(t).startswith("fspk_msgs/")]
        flow[sp.name] = {"inputs": [[i.topic, i.lag] for i in sp.inputs
                                    if i.topic in published],
                         "outputs": ours, "lagged_outputs": list(sp.lagged_outputs),
                         "salt": 1.0 + 0.1 * n}
    return flow


def measure(flow: dict[str, dict], composed: bool, frames: int, window: int = DEFAULT_WINDOW,
            record: bool = True) -> float:
    """Frames/s of the relays of `flow` (one process each, or composed), recorded or not."""
    nodes = [NodeSpec("relay", n, o) for n, o in flow.items()]
    launcher = Launcher(nodes, ClockConfig(dt=0.02, schedule=Schedule(run_frames=frames,
                                                                       window=window)),
                        composed=composed, isolated=True)
    with tempfile.TemporaryDirectory() as tmp:
        if record:
            gated, _ = recorded_topics(launcher.participant_specs())

            def make(ns, ctx):
                return RecorderNode(gated, namespace=ns, bag_path=Path(tmp) / "bag",
                                    context=ctx, launched=set(flow) | {"recorder"})
            launcher.in_process.append(InProcess("recorder", recorder_spec(gated), make))
        result = launcher.run()
    if not result.ok:
        raise RuntimeError(f"the relay graph failed: {result.reason}")
    return result.frames / result.wall_s
