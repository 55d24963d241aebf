"""`fspk batch`: N aircraft at once through the section models, no ROS (Monte Carlo).

The models are vectorised over their first axis: one CoreLoop flies every member, each with
its own initial condition and turbulence seeds. The frame schedule is the graph's (INIT until
the trim stamped k-2 has converged, then RUN), and a converged trim stays put, so a member
flies what `fspk run` of the same scenario and seed flies.
"""
from __future__ import annotations

import csv
import json
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from fspk_core.commands.analysis import metrics
from fspk_core.contract.protocol import MODE_RUN
from fspk_core.contract.schedule import FrameScheduler, crash_end
from fspk_core.runtime.core import CoreLoop
from fspk_core.commands.scenario import (OVERRIDABLE, Scenario, ScenarioError,
                                         glide_slope_x_m, seeds_for)

VARIABLE = {*OVERRIDABLE, "seed"}
RECORD = {"airframe/state": ("phi", "theta", "psi", "q", "h", "x_e", "y_e", "x_e_dot",
                             "y_e_dot", "z_e_dot", "p", "r"),
          "airframe/air": ("alpha_ref_deg", "beta_ref_deg", "tas"),
          "gear/loads": ("on_ground", "wheel_height"),
          "instruments/signals": ("gs_dots", "loc_dots", "gs_valid", "loc_valid", "n_z")}


def parse_vary(items: list[str], n: int) -> dict[str, np.ndarray]:
    out = {}
    for item in items:
        key, _, rng = item.partition("=")
        if key not in VARIABLE:
            raise ScenarioError(f"--vary {item}: KEY is one of {', '.join(sorted(VARIABLE))}")
        try:
            lo, hi = (float(x) for x in rng.split(":"))
        except ValueError:
            raise ScenarioError(f"--vary {item}: expected KEY=LO:HI") from None
        out[key] = np.linspace(lo, hi, n)
    return out


def member_seed(scn: Scenario, vary: dict, i: int) -> int | None:
    """Member i's turbulence seed (`fspk run --seed`); None: the file's own (member 0)."""
    if "seed" in vary:
        return int(vary["seed"][i])
    return None if i == 0 else scn.seed + i


def refly_command(scn: Scenario, vary: dict, i: int) -> str:
    """The `fspk run` that flies member i alone, through the graph."""
    import shlex
    seed = member_seed(scn, vary, i)
    cmd = ["fspk", "run", scn.path] + ([] if seed is None else ["--seed", str(seed)])
    for key, values in vary.items():
        if key != "seed":
            cmd += ["--set", f"{key}={float(values[i])!r}"]
    return shlex.join(cmd)


def build(scn: Scenario, n: int, vary: dict[str, np.ndarray] | None = None, first: int = 0):
    """The CoreLoop of n members, members first..first+n-1 of the batch `vary` spreads, and
    the members (assembly.Member: their trim requests, seeds, sigma_u)."""
    from fspk_airframe.trim import InitialState, initial_values
    from fspk_core.assembly.aircraft import Member, participants
    from fspk_core.data.aircraft import load_constants
    seed_of = {i: member_seed(scn, vary or {}, first + i) for i in range(n)}
    vary = {k: v[first:first + n] for k, v in (vary or {}).items()}
    c = load_constants(scn.aircraft, scn.loading)
    base = initial_values(scn.initial)
    if isinstance(base, InitialState) and any(k.startswith("initial.") for k in vary):
        raise ScenarioError(f"{scn.path}: --vary initial.*: the scenario starts from a given "
                            f"state (initial.trim: false), not a trim request")
    members = []
    for i in range(n):
        iv = base
        for key, values in vary.items():
            if key.startswith("initial."):
                iv = replace(iv, **{key.split(".", 1)[1]: float(values[i])})
        seed = seed_of[i]
        sigma_u = vary["wind.sigma_u"][i] if "wind.sigma_u" in vary else None
        members.append(Member(iv, scn.seeds if seed is None else seeds_for(seed), sigma_u))
    flown = [p for p in participants(scn, members) if p.in_loop]
    loop = CoreLoop([p.model(c, n) for p in flown], n=n, dt=scn.dt)
    for p in flown:
        for run_frame, kind, args in p.events:
            loop.schedule(run_frame, p.name, kind, args, run=True)
    return loop, members


def fly(loop: CoreLoop, scn: Scenario, record: bool = True, on_run_frame=None):
    """The graph's frame schedule in-process (contract.schedule, as the clock's); returns
    per-topic (frames, N[, ...]) series. `on_run_frame()` is called after each RUN frame (a
    progress bar's count)."""
    from fspk_core.assembly.aircraft import schedule_of
    series = {t: {f: [] for f in fields} for t, fields in RECORD.items()} if record else None
    frames, modes = [], []
    schedule = FrameScheduler(schedule_of(scn))
    while True:
        k = loop.k
        mode = schedule.mode_for(k)
        if mode is None:
            if schedule.failure:
                raise ScenarioError(f"{scn.path}: {schedule.failure}")
            break
        loop.frame(mode)
        schedule.ticked(k, mode)
        if schedule.reads_trim:
            schedule.trim(k, loop.history["airframe/trim"][k]["converged"].all())
        if mode == MODE_RUN and on_run_frame:
            on_run_frame()
        if record:
            frames.append(k)
            modes.append(mode)
            for t, fields in RECORD.items():
                vals = loop.get(t, k)
                for f in fields:
                    series[t][f].append(vals[f])
    if not record:
        return None
    out = {"frame": {"frame": np.array(frames), "mode": np.array(modes)}}
    for t, fields in series.items():
        out[t] = {"frame": np.array(frames), **{f: np.array(v) for f, v in fields.items()}}
    return out


def member(series, i, end: int | None = None):
    """Member i's series, up to and including frame `end`."""
    out = {}
    for t, cols in series.items():
        keep = slice(None) if end is None else cols["frame"] <= end
        out[t] = {f: (v[keep] if f == "frame" or t == "frame" else v[keep, i])
                  for f, v in cols.items()}
    return out


def member_events(loop: CoreLoop):
    """Per member: its first crash (frame, what) and its limits [(frame, what)]."""
    crashes, limits = {}, {}
    for k, _, kind, args in loop.events:
        if kind == "crash":
            crashes.setdefault(args["member"], (k, args["what"]))
        elif kind == "limit":
            limits.setdefault(args["member"], []).append((k, args["what"]))
    return crashes, limits


def fly_members(scn: Scenario, vary: dict, first: int, n: int, on_run_frame=None):
    """Members first..first+n-1 flown in one CoreLoop: (their batch.csv rows, the frames
    flown, the wall seconds of the frames)."""
    loop, members = build(scn, n, vary, first)
    t0 = time.perf_counter()
    with np.errstate(all="ignore"):
        series = fly(loop, scn, on_run_frame=on_run_frame)
    wall = time.perf_counter() - t0
    rows = []
    crashes, limits = member_events(loop)
    gs_x = glide_slope_x_m(scn)
    for i in range(n):
        bad = loop.non_finite.get(i)
        crash = crashes.get(i)
        # a member's flight ends where the graph's would: its crash frame and the frames in
        # flight then, or the frame before its first non-finite output
        end = min(crash_end(crash[0]) if crash else loop.k, bad[0] - 1 if bad else loop.k)
        with np.errstate(all="ignore"):
            m = metrics(member(series, i, end), scn.runway, scn.dt, gs_x)
        g = first + i
        row = {"member": g, **{k: float(v[g]) for k, v in vary.items()},
               "seeds": " ".join(str(s) for s in members[i].seeds), "diverged": bad is not None,
               "diverged_frame": bad[0] if bad else "", "diverged_field": bad[1] if bad else "",
               "crash": crash[1] if crash else "", "crash_frame": crash[0] if crash else "",
               "limits": "; ".join(f"{what} (frame {k})" for k, what in limits.get(i, [])),
               "refly": refly_command(scn, vary, g)}
        for ch in scn.checks:
            row[f"check:{ch.name}"] = ch.judge(m.get(ch.metric)) and bad is None and not crash
        row.update({k: v for k, v in m.items()})
        rows.append(row)
    return rows, loop.k, wall


def run_batch(scn: Scenario, n: int, vary: dict, out: Path, progress: bool = False,
              command: str = "", workers: int | None = None) -> dict:
    """Fly the members (on `workers` processes, None: one per core), write batch.csv,
    batch.json, the pictures and report.html."""
    from fspk_core.commands.progress import bar
    from fspk_core.commands.workers import run_slices, worker_count
    count = worker_count(n, workers)
    shown = bar(scn.run_frames, "frame", f"batch of {n}"
                + (f" on {count} processes" if count > 1 else ""), enabled=progress)
    parts = run_slices(fly_members, (scn, vary), n, count, shown)
    shown.close()
    rows = [r for part_rows, _, _ in parts for r in part_rows]
    wall = max(w for _, _, w in parts)
    frames = max(k for _, k, _ in parts)
    out.mkdir(parents=True, exist_ok=True)
    gs_x = glide_slope_x_m(scn)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(out / "batch.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    passed = sum(all(r[k] for k in r if k.startswith("check:")) for r in rows)
    crashed = sum(bool(r["crash"]) for r in rows)
    diverged = sum(r["diverged"] for r in rows)
    summary = {"scenario": scn.name, "n": n, "vary": {k: [float(v[0]), float(v[-1])]
                                                      for k, v in vary.items()},
               "frames": int(frames), "wall_s": wall, "processes": count,
               "aircraft_frames_per_s": sum(len(r) * k for r, k, _ in parts) / wall,
               "members_passing": passed,
               "members_crashed": crashed, "members_diverged": diverged}
    from fspk_core.commands.report import write_batch_report
    summary["report"] = str(write_batch_report(out, summary, rows, scn, gs_x, command))
    (out / "batch.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary
