"""The record layer: a run read back from its recording — its namespace, the recorded
scenario and run_config, how it ended (run_result), its frames by topic and stamp, the
comparison of two recordings, and the summary (checks, trim, final state) built from it.
`fspk run` (its summary), `fspk replay` (what to fly again, and the comparison), `fspk
report` and `fspk bag recover` (a page from the bag alone) all read a run through this
module, which imports none of them.
"""
from __future__ import annotations

import json
import signal
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fspk_core.commands.analysis import load_series, metrics
from fspk_core.commands.scenario import FINAL_METRICS, glide_slope_x_m
from fspk_core.recording.bag import comparable, deserialize, read_messages
from fspk_core.runtime.cdr import frame_of
from fspk_core.contract.topics import TOPICS

CONFIG_TOPIC = "run_config"
NOT_COMPARED = ("done", "roster", "constants", "events", CONFIG_TOPIC)


class RecordError(ValueError):
    """A recording that cannot be read back (not a bag, not fspk's, an older fspk's)."""


@dataclass
class Recording:
    config: dict
    namespace: str = "/fspk"
    frames: dict[str, dict[int, bytes]] = field(default_factory=dict)   # topic -> stamp -> raw
    events: list[dict] = field(default_factory=list)
    # participant -> (first frame, topics it provided), from the recorded rosters
    participants: dict[str, tuple[int, list[str]]] = field(default_factory=dict)


def recorded_namespace(bag_dir: Path) -> str:
    """The namespace the recorded aircraft flew in (its run_config topic's)."""
    from rosbags.rosbag2 import Reader
    with Reader(Path(bag_dir)) as reader:
        for c in reader.connections:
            if c.topic.endswith("/frame") and "\nuint32 run\n" not in c.msgdef.data:
                # its messages would be read with fields that are not in them
                raise RecordError(f"{bag_dir}: recorded by an fspk from before run identities "
                                  f"(its Frame has no run field); this fspk cannot read it "
                                  f"back (fly the scenario again)")
        for c in reader.connections:
            if c.topic.endswith("/" + CONFIG_TOPIC):
                return c.topic[:-len(CONFIG_TOPIC) - 1]
    raise RecordError(f"{bag_dir}: no {CONFIG_TOPIC} in the recording (not made by fspk run)")


def load_recording(bag_dir: Path) -> Recording:
    bag_dir = Path(bag_dir)
    if not (bag_dir / "metadata.yaml").exists():
        raise RecordError(f"{bag_dir}: not a bag folder (no metadata.yaml; a killed run's "
                          f"recording needs `fspk bag recover` first)")
    namespace = recorded_namespace(bag_dir)
    rec = Recording(config={}, namespace=namespace)
    prefix = namespace.rstrip("/") + "/"
    for topic, _, raw in read_messages(bag_dir):
        if not topic.startswith(prefix):
            continue
        rel = topic[len(prefix):]
        if rel == CONFIG_TOPIC:
            rec.config = json.loads(deserialize(raw, TOPICS[rel]).data)
        elif rel == "roster":
            ro = deserialize(raw, TOPICS[rel])
            if not ro.end:
                for name, provides in zip(ro.participants, ro.provides):
                    rec.participants.setdefault(name, (int(ro.frame),
                                                       [t for t in provides.split(",") if t]))
        elif rel == "events":
            ev = deserialize(raw, TOPICS[rel])
            rec.events.append({"frame": int(ev.frame), "source": ev.source, "kind": ev.kind,
                               "args": json.loads(ev.detail or "{}")})
        elif TOPICS.get(rel, "").startswith("fspk_msgs/") and rel not in NOT_COMPARED:
            rec.frames.setdefault(rel, {})[frame_of(raw)] = bytes(raw)
    if not rec.config:
        raise RecordError(f"{bag_dir}: no {CONFIG_TOPIC} in the recording (not made by fspk run)")
    return rec


def compare(a: Recording, b: Recording, topics=None) -> dict:
    """Payloads of every common topic and frame; the first difference with its field."""
    topics = sorted(set(a.frames) & set(b.frames)) if topics is None else topics
    compared, first = 0, None
    for topic in topics:
        fa, fb = a.frames.get(topic, {}), b.frames.get(topic, {})
        for stamp in sorted(set(fa) & set(fb)):
            compared += 1
            typ = TOPICS[topic]
            if comparable(fa[stamp], typ) != comparable(fb[stamp], typ):
                ma, mb = deserialize(fa[stamp], typ), deserialize(fb[stamp], typ)
                fld = next((f for f in ma.__dataclass_fields__ if f != "header"
                            and str(getattr(ma, f)) != str(getattr(mb, f))), "?")
                cand = (stamp, topic, fld, str(getattr(ma, fld, ""))[:60],
                        str(getattr(mb, fld, ""))[:60])
                if first is None or cand[0] < first[0]:
                    first = cand
                break
    missing = {t: len(set(a.frames.get(t, {})) ^ set(b.frames.get(t, {}))) for t in topics}
    out = {"identical": first is None and not any(missing.values()), "compared": compared,
           "missing": {t: n for t, n in missing.items() if n}}
    if first:
        out["first_difference"] = {"frame": first[0], "topic": first[1], "field": first[2],
                                   "recorded": first[3], "replayed": first[4]}
    return out


def recorded_scenario(cfg: dict, folder: Path):
    """The scenario a run_config recorded (its file's text, seed, duration and --set
    values), its plug-ins findable where the run found them; written to folder/scenario.yaml."""
    from fspk_core.commands.scenario import load_scenario
    from fspk_core.assembly.plugins import add_import_path
    for folder_ in cfg.get("import_paths", ()):
        add_import_path(folder_)
    scenario_file = Path(folder) / "scenario.yaml"
    scenario_file.write_text(cfg["scenario_yaml"])
    scn = load_scenario(scenario_file, seed=cfg["seed"], duration_s=cfg["duration_s"],
                        overrides=cfg.get("overrides"),
                        folder=Path(cfg["scenario_path"]).resolve().parent)
    scn.path = cfg["scenario_path"]
    if cfg.get("params"):                        # `fspk run --params FILE`'s values
        from fspk_core.commands.params import apply_params
        apply_params(scn, cfg["params"], "the recorded run_config's params")
    return scn


def summary_from_bag(run_dir: Path):
    """(summary, run_config, series, events) of a recorded run, from its bag alone."""
    from fspk_core.runtime.clock import RunResult
    ns = recorded_namespace(run_dir)
    texts = {}
    for topic, _, raw in read_messages(run_dir, [f"{ns}/run_config", f"{ns}/run_result"]):
        texts[topic.rsplit("/", 1)[1]] = json.loads(deserialize(raw, TOPICS["run_config"]).data)
    config = texts["run_config"]
    with tempfile.TemporaryDirectory() as tmp:
        scn = recorded_scenario(config, Path(tmp))
    series, events = load_series(run_dir, ns)
    if "run_result" in texts:
        result = RunResult(**texts["run_result"])
    else:                                      # a killed run's bag, recovered
        result = _killed_result(series)
    summary = summarize(scn, result, series, events, result.wall_s, config["fixed_point"],
                        config["composed"])
    summary["namespace"] = ns
    return summary, config, series, events


def _killed_result(series):
    """How a run that was killed ended, from its recovered frames alone."""
    from fspk_core.contract.protocol import MODE_RUN
    from fspk_core.runtime.clock import RunResult
    frames = series.get("frame", {})
    k = np.asarray(frames.get("frame", []), dtype=int)
    run = np.asarray(frames.get("mode", []), dtype=int) == MODE_RUN
    last = int(k.max()) if k.size else -1
    t = float(np.asarray(frames["t"])[-1]) if k.size else 0.0
    return RunResult(ok=False, reason=f"killed after frame {last} (t = {t:.2f} s); recovered "
                                      f"from its flushed chunks (fspk bag recover)",
                     frames=last + 1, run_frames=int(run.sum()),
                     first_run_frame=int(k[run][0]) if run.any() else None,
                     interrupted=signal.SIGKILL)


def _jitter(lateness):
    """p50 / p99 / max of how late each paced frame started (real time or a rate only)."""
    if not lateness:
        return None
    a = np.asarray(lateness)
    return {"p50": float(np.percentile(a, 50)), "p99": float(np.percentile(a, 99)),
            "max": float(a.max()), "frames": int(a.size)}


def json_default(v):
    """json.dumps' default for numpy values (and anything else: its text)."""
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    return str(v)


def summarize(scn, result, series, events, wall, fixed_point, composed) -> dict:
    m = (metrics(series, scn.runway, scn.dt, glide_slope_x_m(scn))
         if result.first_run_frame is not None else {})
    checks = []
    for ch in scn.checks:
        value = m.get(ch.metric)
        # a run that did not end normally (interrupted, killed) never flew to a metric it has
        # no value of (a first contact), nor to how the flight ends (the stop): those checks
        # are not reached, not FAIL; what it flew and failed stays FAIL
        not_reached = bool(result.interrupted) and (value is None or ch.metric in FINAL_METRICS)
        checks.append({"name": ch.name, "metric": ch.metric, "value": value,
                       "min": ch.min, "max": ch.max, "equals": ch.equals,
                       "passed": ch.judge(value) and not not_reached,
                       "not_reached": not_reached})
    trim = {}
    if "airframe/trim" in series and result.first_run_frame is not None:
        tr = series["airframe/trim"]
        j = int(np.searchsorted(tr["frame"], result.first_run_frame - 1))
        j = min(j, len(tr["frame"]) - 1)
        trim = {k: float(np.asarray(tr[k][j])) for k in (
            "u0", "w0", "theta0", "throttle_pct", "elevator", "stabilizer", "flap", "spoiler",
            "residual_u_dot", "residual_w_dot", "residual_q_dot")}
        trim["converged"] = bool(tr["converged"][j])
        trim["init_frames"] = int(result.first_run_frame)
    final = {}
    if "airframe/state" in series:
        st = series["airframe/state"]
        final = {k: float(st[k][-1]) for k in ("x_e", "y_e", "z_e", "u", "v", "w", "phi",
                                               "theta", "psi", "p", "q", "r")}
    sim_s = result.run_frames * scn.dt
    ok = result.ok and all(c["passed"] for c in checks)
    reason = result.reason if not result.ok else (
        "" if ok else "failed checks: " + ", ".join(c["name"] for c in checks if not c["passed"]))
    return {"ok": ok, "reason": reason, "scenario": scn.name, "scenario_file": scn.path,
            "aircraft": scn.aircraft, "seed": scn.seed, "seeds": list(scn.seeds), "dt": scn.dt,
            "layout": "composed" if composed else "processes", "fixed_point": fixed_point,
            "trim": trim, "frames": result.frames, "run_frames": result.run_frames,
            "simulated_s": sim_s, "wall_s": wall, "graph_wall_s": result.wall_s,
            "real_time_factor": sim_s / result.wall_s if result.wall_s > 0 else None,
            "overruns": result.overruns, "restarts": result.restarts,
            "fixed_point_overflows": result.overflows,
            "frame_start_jitter_s": _jitter(result.lateness_s),
            "events": events, "metrics": m, "checks": checks, "final_state": final,
            "culprit": result.culprit, "crash": result.crash,
            "interrupted": result.interrupted, "foreign_messages": result.foreign,
            "limits": [e for e in events if e["kind"] == "limit"]}
