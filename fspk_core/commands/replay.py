"""`fspk replay`: re-fly a recording, or drive live sections from it; and comparing runs.

--inputs: the recorded pilot inputs (cockpit/pilot) and the outputs of every external
participant (one that joined the roster from outside the launch: `fspk node`, a user's own
node) are played, and every command the run applied (service requests, scenario events: the
`events` topic, by frame) is applied again at its frame through a fresh graph; everything
else is live — the external nodes are not needed. --as NAME[,...]: those participants'
recorded outputs (sections, plug-ins, external participants) are played in lockstep in
place of the live nodes.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from fspk_core.recording.bag import comparable, deserialize, read_messages
from fspk_core.runtime.cdr import frame_of
from fspk_core.runtime.topics import TOPICS

CONFIG_TOPIC = "run_config"
NOT_COMPARED = ("done", "roster", "constants", "events", CONFIG_TOPIC)
# events that are not commands to apply again: what the run observed or decided itself
OBSERVED = ("reject", "crash", "limit")


class ReplayError(ValueError):
    pass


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
                raise ReplayError(f"{bag_dir}: recorded by an fspk from before run identities "
                                  f"(its Frame has no run field); this fspk cannot read it "
                                  f"back (fly the scenario again)")
        for c in reader.connections:
            if c.topic.endswith("/" + CONFIG_TOPIC):
                return c.topic[:-len(CONFIG_TOPIC) - 1]
    raise ReplayError(f"{bag_dir}: no {CONFIG_TOPIC} in the recording (not made by fspk run)")


def load_recording(bag_dir: Path) -> Recording:
    bag_dir = Path(bag_dir)
    if not (bag_dir / "metadata.yaml").exists():
        raise ReplayError(f"{bag_dir}: not a bag folder (no metadata.yaml; a killed run's "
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
        raise ReplayError(f"{bag_dir}: no {CONFIG_TOPIC} in the recording (not made by fspk run)")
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


@dataclass
class ReplayPlan:
    """What `execute` needs to replay: who is played from the recording, which recorded
    commands are applied again."""
    recording: Recording
    played: list[str]                 # participants replaced by players
    events: list[dict]                # recorded commands, by frame and source
    external: dict[str, list[str]] = field(default_factory=dict)   # name -> its topics
    kinds: dict[str, str] = field(default_factory=dict)   # plug-in name -> its kind

    def players(self):
        from fspk_core.runtime.launcher import InProcess
        from fspk_core.runtime.player import PlayerNode, player_spec
        from fspk_core.runtime.registry import participant_spec
        out = []
        for name in self.played:
            if name in self.external:
                outputs, lagged_outputs = self.external[name], []
            else:
                spec = participant_spec(self.kinds.get(name, name), name, {})
                outputs, lagged_outputs = spec.outputs, spec.lagged_outputs
            topics = [t for t in (*outputs, *lagged_outputs) if t in self.recording.frames]
            missing = [t for t in (*outputs, *lagged_outputs)
                       if TOPICS.get(t, "").startswith("fspk_msgs/")
                       and t not in self.recording.frames]
            if missing:
                raise ReplayError(f"the recording has no {', '.join(missing)} to play for {name}")
            recorded = {t: self.recording.frames[t] for t in topics}
            lagged = [t for t in lagged_outputs if t in recorded]
            out.append(InProcess(name, player_spec(name, [t for t in topics if t not in lagged],
                                                   lagged),
                                 lambda ns, ctx, n=name, r=recorded, lg=lagged: PlayerNode(
                                     n, r, lg, namespace=ns, context=ctx)))
        return out


def recorded_scenario(cfg: dict, folder: Path):
    """The scenario a run_config recorded (its file's text, seed, duration and --set
    values), its plug-ins findable where the run found them; written to folder/scenario.yaml."""
    from fspk_core.commands.scenario import load_scenario
    from fspk_core.runtime.registry import add_import_path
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


def replay(bag_dir: Path, out: Path, *, inputs: bool = False, sections=(), composed=None,
           expect=(), join_timeout_s=60.0, log=print, plots=True, isolated=False):
    """Fly a recorded run again (inputs) or with `sections` played, with `expect`ed
    participants of the user's beside them; returns (status, summary, comparison with the
    recording)."""
    from fspk_core.commands.run import execute
    from fspk_core.commands.scenario import plugins_of
    from fspk_core.runtime.registry import LAUNCHED, SECTIONS
    rec = load_recording(bag_dir)
    cfg = rec.config
    out.mkdir(parents=True, exist_ok=True)
    scn = recorded_scenario(cfg, out)
    plugins = {p["name"]: p["kind"] for p in plugins_of(scn)}
    external = {n: topics for n, (first, topics) in rec.participants.items()
                if n not in LAUNCHED and n not in plugins and n != "recorder"}
    late = {n: rec.participants[n][0] for n in external if rec.participants[n][0] > 0}
    if late:
        raise ReplayError("participants that joined after frame 0 cannot be replayed: "
                          + ", ".join(f"{n} (frame {f})" for n, f in late.items())
                          + " (fly them expected: fspk run --expect NAME)")
    commands = [e for e in rec.events if e["kind"] not in OBSERVED and e["source"] != "clock"]
    if inputs:
        played = (["pilot"] if "pilot" in plugins else []) + sorted(external)
        events = commands
    else:
        known = (*SECTIONS, *plugins, *external)
        unknown = [s for s in sections if s not in known]
        if unknown:
            raise ReplayError(f"--as: unknown participant(s) {', '.join(unknown)} (sections: "
                              f"{', '.join(SECTIONS)}; plug-ins and external participants "
                              f"of this run: {', '.join([*plugins, *external]) or 'none'})")
        # an external participant is not in the scenario's graph: played whether named or not
        played = list(dict.fromkeys([*sections, *sorted(external)]))
        events = [e for e in commands if e["source"] not in played]
    plan = ReplayPlan(rec, played, events, external, plugins)
    status, summary = execute(scn, out, composed=cfg["composed"] if composed is None
                              else composed, fixed_point=cfg["fixed_point"],
                              policy=cfg["policy"], deadline_s=cfg["deadline_s"], replay=plan,
                              expect=expect, join_timeout_s=join_timeout_s, log=log,
                              plots=plots, namespace=rec.namespace, isolated=isolated)
    result = compare(rec, load_recording(out))
    summary["replay"] = {"of": str(bag_dir), "played": played, **result}
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str) + "\n")
    return status, summary, result
