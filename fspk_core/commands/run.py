"""`fspk run`: a scenario through the whole graph, recorded, summarised and plotted."""
from __future__ import annotations

import json
import shutil
import time
from dataclasses import asdict
from pathlib import Path

from fspk_core.data.aircraft import DataError, load_constants
from fspk_core.commands.analysis import load_series
from fspk_core.runtime import ros
from fspk_core.runtime.clock import ClockConfig
from fspk_core.contract.topics import DEFAULT_NAMESPACE
from fspk_core.runtime.launcher import InProcess, Launcher, NodeSpec
from fspk_core.contract.presence import RunRefused
from fspk_core.contract.model import CommandError
from fspk_core.recording.bag import BAG_NAME, DEFAULT_COMPRESSION
from fspk_core.recording.recorder import RecorderNode, recorded_topics, recorder_spec
from fspk_core.commands.record import json_default, summarize
from fspk_core.assembly.aircraft import participants, plugins_of, schedule_of
from fspk_core.assembly.plugins import PluginError, import_paths
from fspk_core.assembly.sections import LAUNCHED, SECTIONS
from fspk_core.runtime.registry import available
from fspk_core.commands.scenario import Scenario, ScenarioError


def validate(scn: Scenario):
    """Everything a run needs, checked before any node starts (DataError, ScenarioError):
    the aircraft, every participant's model built as its node will build it, the events'
    and the wind's commands."""
    try:
        c = load_constants(scn.aircraft, scn.loading)
    except DataError as e:
        raise ScenarioError(f"{scn.path}: {e}") from None
    models = {}
    for p in participants(scn):
        if not available(p.kind):          # (a section not built yet: flown without it)
            continue
        where = p.name if p.kind in LAUNCHED else f"plugins {p.name}"
        try:
            models[p.name] = p.model(c)
        except (CommandError, PluginError) as e:
            raise ScenarioError(f"{scn.path}: {where}: {e}") from None
    for ev in scn.events:
        try:
            models[ev.section].check_command(ev.kind, ev.args)
        except CommandError as e:
            raise ScenarioError(f"{scn.path}: event at t={ev.t:g} s: {e}") from None
    if scn.wind:
        try:
            models["airframe"].check_command("wind", scn.wind)
        except CommandError as e:
            raise ScenarioError(f"{scn.path}: wind: {e}") from None
    return c


def plan(scn: Scenario, replaying=None) -> list[NodeSpec]:
    """The nodes of the run: constants, and the scenario's participants (assembly) whose
    nodes are built. With a replay plan (`replaying`), the participants it plays are left
    out and the commands it replays replace the scenario's events."""
    frame_events: dict[str, list] = {}
    played = set(replaying.played) if replaying else set()
    for ev in (replaying.events if replaying else ()):
        frame_events.setdefault(ev["source"], []).append([ev["frame"], ev["kind"],
                                                          ev["args"]])
    nodes = [NodeSpec("constants", "constants", {"aircraft": scn.aircraft,
                                                 "loading": scn.loading}, on_roster=False)]
    for p in participants(scn):
        if p.name in played or not available(p.kind):
            continue
        opts = dict(p.options)
        if p.events and replaying is None:
            opts["events"] = [list(ev) for ev in p.events]
        if p.name in frame_events:
            opts["frame_events"] = frame_events[p.name]
        nodes.append(NodeSpec(p.kind, p.name, opts))
    return nodes


def missing_sections() -> list[str]:
    return [s for s in SECTIONS if not available(s)]


def expected_participants(scn: Scenario, expect=(), replaying=None) -> dict:
    """Who the run waits for before its first frame: the scenario's `external:` and
    `--expect` names (name -> the topics it must provide, None: any), but those a replay
    plays from the recording."""
    out = {e["name"]: e["provides"] for e in scn.external}
    for name in expect:
        if name in out or name in {p["name"] for p in plugins_of(scn)} or name in SECTIONS:
            raise ScenarioError(f"--expect {name}: that participant is already in the run")
        out[name] = None
    played = set(replaying.played) if replaying else set()
    return {n: p for n, p in out.items() if n not in played}


def execute(scn: Scenario, out: Path, *, composed=False, rate=0.0, fixed_point=False,
            policy="abort", deadline_s=ClockConfig.deadline_s, log=print, replaying=None,
            expect=(), join_timeout_s=60.0, allow_join=False, isolated=False,
            plots=True, namespace=DEFAULT_NAMESPACE, progress=False,
            bag_compression=DEFAULT_COMPRESSION) -> tuple[int, dict]:
    """Fly the scenario (or replay a recording of it: `replaying` is a ReplayPlan); returns
    (exit status, summary). `progress`: a status line while it flies (commands/progress);
    `bag_compression`: the bag's chunks' (recording.bag.COMPRESSIONS)."""
    validate(scn)
    expected = expected_participants(scn, expect, replaying)
    nodes = plan(scn, replaying)
    # (only now: everything the run needs has been checked)
    log(f"fspk: flying {scn.name} ({scn.aircraft}, {scn.duration_s:g} s at {1 / scn.dt:g} Hz, "
        f"{'one process' if composed else 'separate processes'}"
        f"{', fixed point' if fixed_point else ''}) -> {out}")
    made_out = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    bag_dir = out / BAG_NAME
    if bag_dir.exists():
        shutil.rmtree(bag_dir)
    launcher = Launcher(nodes, ClockConfig(), namespace=namespace, composed=composed,
                        log_dir=str(out / "logs"),
                        in_process=replaying.players() if replaying is not None else (),
                        isolated=isolated, title=scn.path)
    specs = launcher.participant_specs()
    gated = recorded_topics(specs)[0]
    box = {}

    config = run_config(scn, launcher.run_id, composed=composed, fixed_point=fixed_point,
                        rate=rate, policy=policy, deadline_s=deadline_s,
                        expect=sorted(expected), namespace=namespace, isolated=isolated,
                        bag_compression=bag_compression)

    launcher.in_process.append(InProcess("recorder", recorder_spec(gated), _recorder_factory(
        box, scn, config, bag_dir, specs, progress)))
    launcher.clock_cfg = ClockConfig(dt=scn.dt, schedule=schedule_of(scn), rate=rate,
                                     fixed_point=fixed_point, policy=policy,
                                     deadline_s=deadline_s, expected=expected,
                                     join_timeout_s=join_timeout_s, allow_join=allow_join)
    missing = missing_sections()
    if missing:
        log(f"fspk: sections not built yet, flying without them: {', '.join(missing)}")
    launcher.on_start = lambda launcher_: _say_where(launcher_, expected, isolated, log)
    t0 = time.monotonic()
    result = _fly(launcher, box, out if made_out else None)
    return write_results(scn, out, result, config, time.monotonic() - t0, plots, replaying)


def _fly(launcher: Launcher, box: dict, made_out: Path | None):
    """The launched run, its result recorded as run_result and the bag closed; a refused run
    leaves nothing behind (`made_out`: the folder it made, removed then)."""
    try:
        try:
            result = launcher.run()
        except RunRefused:          # nothing of the run flew: leave nothing behind
            if "rec" in box:
                box.pop("rec").close()
            if made_out is not None:
                shutil.rmtree(made_out, ignore_errors=True)
            raise
        if "rec" in box and box["rec"].bag:
            box["rec"].bag.write_string(f"{launcher.ns}/run_result", box["rec"].last_t_ns,
                                        json.dumps(asdict(result), default=json_default))
    finally:
        if "status" in box:
            box["status"].close()
        if "rec" in box:
            box["rec"].close()
    return result


def _recorder_factory(box: dict, scn: Scenario, config: dict, bag_dir: Path, specs,
                      progress: bool):
    """make(namespace, context) of the run's recorder (kept in box["rec"]): it writes the
    run_config first, and drives the status line when `progress`."""
    gated, foreign = recorded_topics(specs)

    def make_recorder(ns, ctx):
        config["domain"] = ros.domain_id()       # (an isolated run's, drawn by now)
        box["rec"] = RecorderNode(gated, namespace=ns, bag_path=bag_dir, context=ctx,
                                  flush_every=max(1, int(round(1.0 / scn.dt))),
                                  extra=tuple(foreign),
                                  launched={s.name for s in specs} | {"recorder"},
                                  compression=config["bag_compression"])
        box["rec"].bag.write_string(f"{ns}/run_config", 0, json.dumps(config))
        if progress:
            from fspk_core.commands.progress import REFRESH_S, RunStatus
            box["status"] = RunStatus(box["rec"], scn.run_frames, scn.dt)
            ros.wall_timer(box["rec"], REFRESH_S, box["status"].tick)
        return box["rec"]
    return make_recorder


def run_config(scn: Scenario, run_id: int, **how) -> dict:
    """How the run was made, everything that changes its flight (recorded as run_config:
    `fspk replay` flies it again from this, `fspk report` shows it)."""
    return {"scenario_path": scn.path, "scenario_yaml": Path(scn.path).read_text(),
            "seed": scn.seed, "duration_s": scn.duration_s, **how,
            "import_paths": import_paths(), "overrides": scn.overrides,
            "params": scn.params, "params_file": scn.params_file, "run_id": run_id,
            "plugins": {p["name"]: {"kind": p["kind"], "options": p["options"]}
                        for p in plugins_of(scn)}}


def _say_where(launcher: Launcher, expected: dict, isolated: bool, log):
    """Once the run has its domain: where it flies, and how to join it."""
    log(f"  ROS 2 domain {ros.domain_id()}, namespace {launcher.ns}, run {launcher.run_id:08x}"
        + (f"; waiting for {', '.join(sorted(expected))} to join" if expected else ""))
    if isolated or expected:
        log(f"  join it: {join_command(launcher.ns, ros.domain_id(), expected)}")


def write_results(scn: Scenario, out: Path, result, config: dict, wall: float,
                  plots: bool, replaying=None) -> tuple[int, dict]:
    """The flown run's bag in place, its summary (a replay's: with its comparison with the
    recording it replays), plot sheets and report page; (exit status, summary)."""
    _flatten_bag(out / BAG_NAME, out)
    namespace = config["namespace"]
    series, events = load_series(out, namespace)
    summary = summarize(scn, result, series, events, wall, config["fixed_point"],
                        config["composed"])
    summary["namespace"] = namespace
    summary["run_id"] = f"{config['run_id']:08x}"
    if replaying is not None:
        summary["replay"] = replaying.comparison(out)
    if plots and result.first_run_frame is not None and "frame" in series:
        from fspk_core.commands.plots import write_plots
        paths = write_plots(series, events, out / "plots", scn.name, scn.dt,
                            result.first_run_frame)
        summary["plots"] = [str(p) for p in paths]
    from fspk_core.commands.report import write_run_report
    summary["report"] = str(write_run_report(out, summary, config))
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=json_default) + "\n")
    return exit_status(summary, result), summary


def exit_status(summary: dict, result) -> int:
    """0 a run that passed, 1 one that failed; 128 + the signal for an interrupted one (130
    SIGINT, 143 SIGTERM), as a shell reports a command a signal ended."""
    if result.interrupted:
        return 128 + result.interrupted
    return 0 if summary["ok"] else 1


def join_command(namespace: str, domain: int, expected=()) -> str:
    """The command that joins a run from another shell (its domain and namespace)."""
    who = next(iter(sorted(expected)), "NAME")
    return (f"fspk node --domain {domain} --namespace {namespace} --participant {who} "
            f"module:Class")


def _flatten_bag(bag_dir: Path, out: Path):
    """DIR/run/{run.mcap, metadata.yaml} -> DIR/run.mcap, DIR/metadata.yaml: DIR is then
    the rosbag2 bag (summary and plots beside it are ignored by bag readers)."""
    for name in (f"{BAG_NAME}.mcap", "metadata.yaml"):
        src = bag_dir / name
        if src.exists():
            shutil.move(str(src), str(out / name))
    if bag_dir.exists() and not any(bag_dir.iterdir()):
        bag_dir.rmdir()


