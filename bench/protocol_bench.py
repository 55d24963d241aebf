"""The frame protocol's ceiling: participants that compute nothing, multi-process and
composed. Prints frames/s.

- `report`: the clock and 8 empty relays wired as the report's data flow (DESIGN §2 table);
- `scenario`: the default scenario's graph with every participant replaced by a relay with
  its inputs, lags and fspk topics, recorded to a bag as a run is (commands/floors.py: the
  floor `fspk bench` prints beside its graph figures).

    .venv/bin/python bench/protocol_bench.py [--frames N] [--graph report|scenario]
"""
from __future__ import annotations

import argparse
import json

from fspk_core.commands.floors import measure, scenario_dataflow
from fspk_core.runtime.relay import report_dataflow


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
