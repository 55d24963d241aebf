"""The core loop's flights as hashes, and each section's step time: the quick bar for a change
of the models' numerics (same_bits.py flies the graph; this flies the models alone, in
seconds).

For each reference scenario at N = 1 and N = 3 members (the batch's build, seeds of the
batch), every output field of every frame is hashed per member, so a member's bits at N = 3
can be set beside the same aircraft alone: `hash` prints one line a scenario and N, `time`
the mean µs a frame of each section's step at N = 1 over the default approach.

    .venv/bin/python bench/core_bits.py hash [--frames K]
    .venv/bin/python bench/core_bits.py time [--frames K]
"""
from __future__ import annotations

import argparse
import hashlib
import time

import numpy as np

SCENARIOS = ("approach_engine_failure", "takeoff", "crosswind_landing")


def flights(scenario: str, n: int, frames: int, timing: dict | None = None):
    """Member i's hash of every output of every frame, per member."""
    from fspk_core.assembly.aircraft import schedule_of
    from fspk_core.commands.batch import build
    from fspk_core.commands.scenario import load_scenario
    from fspk_core.contract.schedule import FrameScheduler
    from fspk_core.paths import CONFIG
    scn = load_scenario(CONFIG / "scenarios" / f"{scenario}.yaml")
    loop, _ = build(scn, n)
    if timing is not None:
        for m in loop.models:
            _timed(m, timing)
    hashes = [hashlib.sha256() for _ in range(n)]
    schedule = FrameScheduler(schedule_of(scn))
    for _ in range(frames):
        k = loop.k
        mode = schedule.mode_for(k)
        if mode is None:
            break
        with np.errstate(all="ignore"):
            loop.frame(mode)
        schedule.ticked(k, mode)
        if schedule.reads_trim:
            schedule.trim(k, loop.history["airframe/trim"][k]["converged"].all())
        for topic in sorted(loop.history):
            values = loop.history[topic].get(k)
            if values is None:
                continue
            for field in sorted(values):
                v = values[field]
                if isinstance(v, np.ndarray) and v.ndim and v.shape[0] == n:
                    for i in range(n):
                        hashes[i].update(np.ascontiguousarray(v[i]).tobytes())
    return [h.hexdigest()[:16] for h in hashes], loop.k


def _timed(model, timing: dict):
    step = model.step

    def timed(frame, inputs):
        t0 = time.perf_counter()
        out = step(frame, inputs)
        timing.setdefault(model.name, []).append(time.perf_counter() - t0)
        return out
    model.step = timed


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=("hash", "time"))
    ap.add_argument("--frames", type=int, default=100000)
    a = ap.parse_args()
    if a.what == "hash":
        for scenario in SCENARIOS:
            for n in (1, 3):
                members, frames = flights(scenario, n, a.frames)
                print(scenario, f"N={n}", frames, "frames", *members)
        return 0
    timing: dict = {}
    flights(SCENARIOS[0], 1, a.frames, timing)
    for name, times in sorted(timing.items(), key=lambda kv: -sum(kv[1])):
        print(f"{name:14s} {1e6 * np.mean(times[5:]):8.1f} µs")
    print(f"{'all':14s} {1e6 * sum(np.mean(t[5:]) for t in timing.values()):8.1f} µs")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
