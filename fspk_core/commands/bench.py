"""`fspk bench`: fspk's speeds side by side with JSBSim's, in one run (docs/performance.md).

core_fps: one aircraft through every section model in-process (no ROS); batch_aircraft_fps:
N aircraft at once, on the processes `fspk batch` would fly them on (commands/workers);
composed_fps / graph_fps: the full graph (the approach scenario) in one process / as
separate processes, also with fixed-point emulation; composed_floor_fps / graph_floor_fps:
the same graph with participants that compute nothing (commands/floors.py), measured in the
same run, and each graph figure's ratio to its floor (composed_over_floor,
graph_over_floor); jsbsim_steps_per_s: JSBSim's 737 trimmed in level flight at its 120 Hz
(tools/requirements-bench.txt, which `make bench` installs); batch_over_jsbsim: the largest
batch over JSBSim, the median of three pairs measured one after the other.
"""
from __future__ import annotations

import json
import tempfile
import time
from pathlib import Path

import numpy as np

from fspk_core.commands.floors import SCENARIO, measure, scenario_dataflow

DT = 0.02


def _core(n: int, frames: int) -> float:
    """Aircraft-frames/s of n aircraft, on as many processes as `fspk batch` would use."""
    from fspk_core.commands.scenario import load_scenario
    from fspk_core.commands.workers import run_slices, worker_count
    count = worker_count(n)
    walls = run_slices(_timed_frames, (load_scenario(SCENARIO), frames), n, count,
                       synchronized=True)
    return n * frames / max(walls)


def _timed_frames(scn, frames: int, first: int, n: int, on_run_frame, wait) -> float:
    """Wall seconds of `frames` RUN frames of members first..first+n-1, trimmed first."""
    from fspk_core.commands.batch import build
    from fspk_core.runtime.core import MODE_INIT, MODE_RUN
    loop, _ = build(scn, n, first=first)
    with np.errstate(all="ignore"):
        for _ in range(100):
            loop.frame(MODE_INIT)
            if loop.get("airframe/trim")["converged"].all():
                break
        wait()
        t0 = time.perf_counter()
        for _ in range(frames):
            loop.frame(MODE_RUN)
            on_run_frame()
    return time.perf_counter() - t0


def _graph(composed: bool, fixed_point: bool, seconds: float) -> float:
    from fspk_core.commands.run import execute
    from fspk_core.commands.scenario import load_scenario
    scn = load_scenario(SCENARIO, duration_s=seconds)
    with tempfile.TemporaryDirectory() as tmp:
        _, summary = execute(scn, Path(tmp) / "run", composed=composed, fixed_point=fixed_point,
                             log=lambda *_: None, isolated=True)
    return summary["frames"] / summary["graph_wall_s"]


def _jsbsim(steps: int) -> float | None:
    """JSBSim's 737 stepped alone (steps/s), or None where JSBSim is not installed: it is
    an optional extra (tools/requirements-bench.txt), which `make bench` installs."""
    try:
        import jsbsim
    except ImportError:
        return None
    fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
    fdm.set_debug_level(0)
    fdm.load_model("737")
    fdm["ic/h-sl-ft"], fdm["ic/vc-kts"], fdm["ic/gamma-deg"] = 10000, 250, 0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["simulation/do_simple_trim"] = 1
    t0 = time.perf_counter()
    for _ in range(steps):
        fdm.run()
    return steps / (time.perf_counter() - t0)


def run_bench(quick: bool = False, log=print, progress: bool = False) -> dict:
    from fspk_core.commands.progress import bar
    frames = 100 if quick else 400
    sizes = (1, 100) if quick else (1, 100, 1000, 10000)
    seconds = 4.0 if quick else 20.0
    shown = bar(2 + len(sizes) + 6, "stage", "bench", enabled=progress)
    if not shown.disable:
        log = shown.write          # the figures above the bar, not through it
    out = {"dt_s": DT}
    out["core_fps"] = _core(1, frames)
    log(f"core_fps                       {out['core_fps']:10.0f}")
    shown.update(1)
    out["batch_aircraft_fps"] = {}
    for n in sizes:
        f = max(10, frames // max(1, n // 100))
        out["batch_aircraft_fps"][str(n)] = _core(n, f)
        log(f"batch_aircraft_fps N={n:<6d}      {out['batch_aircraft_fps'][str(n)]:10.0f}")
        shown.update(1)
    for fp in (False, True):
        suffix = "_fixed_point" if fp else ""
        for composed, key in ((True, "composed_fps"), (False, "graph_fps")):
            out[key + suffix] = _graph(composed, fp, seconds)
            log(f"{key + suffix:30s} {out[key + suffix]:10.0f}")
            shown.update(1)
    flow = scenario_dataflow()
    for key, composed in (("composed", True), ("graph", False)):
        floor = out[f"{key}_floor_fps"] = measure(flow, composed, 200 if quick else 1000)
        out[f"{key}_over_floor"] = out[f"{key}_fps"] / floor
        log(f"{key + '_floor_fps':30s} {floor:10.0f}   ({key}_fps is "
            f"{out[f'{key}_over_floor']:.2f} of it)")
        shown.update(1)
    out["jsbsim_steps_per_s"] = _jsbsim(20000 if quick else 100000)
    log(f"jsbsim_steps_per_s             {out['jsbsim_steps_per_s']:10.0f}"
        if out["jsbsim_steps_per_s"] else
        "jsbsim_steps_per_s             not installed (make bench installs the extra: "
        "tools/requirements-bench.txt); the JSBSim figures are left out")
    shown.close()
    rtf = {k: v * DT for k, v in out.items()
           if k.endswith("_fps") and k != "batch_aircraft_fps" and "floor" not in k}
    rtf.update({f"batch_N{n}": v * DT for n, v in out["batch_aircraft_fps"].items()})
    out["real_time_factors"] = rtf
    if out["jsbsim_steps_per_s"]:
        rtf["jsbsim"] = out["jsbsim_steps_per_s"] / 120.0
        out.update(_batch_over_jsbsim(max(sizes), frames, 20000 if quick else 100000))
        log(f"batch_over_jsbsim (N={max(sizes)}) median {out['batch_over_jsbsim']:.2f} of "
            f"{', '.join(f'{r:.2f}' for r in out['batch_over_jsbsim_runs'])}")
    return out


def _batch_over_jsbsim(n: int, frames: int, steps: int, runs: int = 3) -> dict:
    """The largest batch's aircraft-frames/s over JSBSim's steps/s, the median of `runs`
    pairs measured one after the other (the machine's speed drifts within a run)."""
    f = max(10, frames // max(1, n // 100))
    ratios = [_core(n, f) / _jsbsim(steps) for _ in range(runs)]
    return {"batch_over_jsbsim": float(np.median(ratios)), "batch_over_jsbsim_runs": ratios}


def main(quick: bool = False) -> int:
    out = run_bench(quick, progress=True)
    print(json.dumps(out))
    return 0
