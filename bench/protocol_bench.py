"""The frame protocol's ceiling: the clock and 8 empty participants wired as the report's
data flow (DESIGN §2 table), multi-process and composed. Prints frames/s.

    .venv/bin/python bench/protocol_bench.py [--frames N]
"""
from __future__ import annotations

import argparse
import json

from fspk_core.runtime.clock import ClockConfig
from fspk_core.runtime.launcher import Launcher, NodeSpec
from fspk_core.runtime.relay import report_dataflow


def measure(composed: bool, frames: int, window: int) -> float:
    nodes = [NodeSpec("relay", n, o) for n, o in report_dataflow().items()]
    result = Launcher(nodes, ClockConfig(dt=0.02, run_frames=frames, window=window),
                      composed=composed, isolated=True).run()
    assert result.ok, result.reason
    return result.frames / result.wall_s


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--frames", type=int, default=2000)
    args = p.parse_args()
    out = {}
    for window in (1, 2):
        for composed in (False, True):
            key = f"{'composed' if composed else 'processes'}_window{window}_fps"
            out[key] = round(measure(composed, args.frames, window), 1)
            print(f"{key:32s} {out[key]:8.1f} frames/s", flush=True)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
