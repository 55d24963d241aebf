"""The frame protocol's ceiling: participants that compute nothing, multi-process and
composed. Prints frames/s.

- `report`: the clock and 8 empty relays wired as the report's data flow (DESIGN §2 table);
- `scenario`: the default scenario's graph with every participant replaced by a relay with
  its inputs, lags and fspk topics (the ROS view's standard topics left out, so the figure
  is an upper bound), recorded to a bag as a run is: what `fspk run` would fly with models
  that cost nothing (docs/performance.md, "what bounds the graph").

    .venv/bin/python bench/protocol_bench.py [--frames N] [--graph report|scenario]
"""
from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from fspk_core.commands.bench import SCENARIO
from fspk_core.commands.run import plan
from fspk_core.commands.scenario import load_scenario
from fspk_core.recording.recorder import RecorderNode, recorded_topics, recorder_spec
from fspk_core.runtime.clock import ClockConfig
from fspk_core.contract.schedule import Schedule
from fspk_core.runtime.launcher import InProcess, Launcher, NodeSpec
from fspk_core.runtime.relay import report_dataflow
from fspk_core.contract.topics import topic_type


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


def measure(flow: dict[str, dict], composed: bool, frames: int, window: int,
            record: bool) -> float:
    nodes = [NodeSpec("relay", n, o) for n, o in flow.items()]
    launcher = Launcher(nodes, ClockConfig(dt=0.02, schedule=Schedule(run_frames=frames, window=window)),
                        composed=composed, isolated=True)
    with tempfile.TemporaryDirectory() as tmp:
        if record:
            gated, _ = recorded_topics(launcher.participant_specs())

            def make(ns, ctx):
                return RecorderNode(gated, namespace=ns, bag_path=Path(tmp) / "bag",
                                    context=ctx, launched=set(flow) | {"recorder"})
            launcher.in_process.append(InProcess("recorder", recorder_spec(gated), make))
        result = launcher.run()
    assert result.ok, result.reason
    return result.frames / result.wall_s


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--frames", type=int, default=2000)
    p.add_argument("--graph", choices=("report", "scenario"), default="report")
    p.add_argument("--windows", default="1,2", help="frame windows to measure, e.g. 2")
    args = p.parse_args()
    flow = report_dataflow() if args.graph == "report" else scenario_dataflow()
    out = {}
    for window in (int(w) for w in args.windows.split(",")):
        for composed in (False, True):
            key = f"{args.graph}_{'composed' if composed else 'processes'}_window{window}_fps"
            out[key] = round(measure(flow, composed, args.frames, window,
                                     record=args.graph == "scenario"), 1)
            print(f"{key:40s} {out[key]:8.1f} frames/s", flush=True)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
