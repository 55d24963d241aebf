"""`fspk replay`: re-fly a recording, or drive live sections from it; and comparing runs.

--inputs: the recorded pilot inputs (cockpit/pilot) are played, and every command the run
applied (service requests, scenario events: the `events` topic, by frame) is applied again at
its frame through a fresh graph; everything else is live. --as SECTION[,...]: those sections'
recorded outputs are played in lockstep in place of the live nodes.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from fspk_core.recording.bag import canonical, deserialize, read_messages
from fspk_core.runtime.cdr import frame_of
from fspk_core.runtime.topics import TOPICS

CONFIG_TOPIC = "run_config"
NOT_COMPARED = ("done", "roster", "constants", "events", CONFIG_TOPIC)


class ReplayError(ValueError):
    pass


@dataclass
class Recording:
    config: dict
    frames: dict[str, dict[int, bytes]] = field(default_factory=dict)   # topic -> stamp -> raw
    events: list[dict] = field(default_factory=list)


def load_recording(bag_dir: Path, namespace: str = "/fspk") -> Recording:
    bag_dir = Path(bag_dir)
    if not (bag_dir / "metadata.yaml").exists():
        raise ReplayError(f"{bag_dir}: not a bag folder (no metadata.yaml; a killed run's "
                          f"recording needs `fspk bag recover` first)")
    rec = Recording(config={})
    prefix = namespace.rstrip("/") + "/"
    for topic, _, raw in read_messages(bag_dir):
        if not topic.startswith(prefix):
            continue
        rel = topic[len(prefix):]
        if rel == CONFIG_TOPIC:
            rec.config = json.loads(deserialize(raw, TOPICS[rel]).data)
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
            if canonical(fa[stamp], typ) != canonical(fb[stamp], typ):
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

    def players(self):
        from fspk_core.runtime.launcher import InProcess
        from fspk_core.runtime.player import PlayerNode, player_spec
        from fspk_core.runtime.registry import participant_spec
        out = []
        for name in self.played:
            spec = participant_spec("pilot" if name == "pilot" else name, name, {})
            topics = [t for t in (*spec.outputs, *spec.lagged_outputs)
                      if t in self.recording.frames]
            missing = [t for t in (*spec.outputs, *spec.lagged_outputs)
                       if TOPICS[t].startswith("fspk_msgs/") and t not in self.recording.frames]
            if missing:
                raise ReplayError(f"the recording has no {', '.join(missing)} to play for {name}")
            recorded = {t: self.recording.frames[t] for t in topics}
            lagged = [t for t in spec.lagged_outputs if t in recorded]
            out.append(InProcess(name, player_spec(name, [t for t in topics if t not in lagged],
                                                   lagged),
                                 lambda ns, ctx, n=name, r=recorded, lg=lagged: PlayerNode(
                                     n, r, lg, namespace=ns, context=ctx)))
        return out


def replay(bag_dir: Path, out: Path, *, inputs: bool = False, sections=(), composed=None):
    """Fly a recorded run again (inputs) or with `sections` played; returns (status,
    summary, comparison with the recording)."""
    from fspk_core.commands.run import execute
    from fspk_core.commands.scenario import load_scenario
    rec = load_recording(bag_dir)
    cfg = rec.config
    out.mkdir(parents=True, exist_ok=True)
    scenario_file = out / "scenario.yaml"
    scenario_file.write_text(cfg["scenario_yaml"])
    scn = load_scenario(scenario_file, seed=cfg["seed"], duration_s=cfg["duration_s"])
    scn.path = cfg["scenario_path"]
    if inputs:
        played = ["pilot"] if scn.pilot is not None else []
        events = [e for e in rec.events if e["kind"] != "reject"]
    else:
        from fspk_core.runtime.registry import SECTIONS
        unknown = [s for s in sections if s not in SECTIONS + tuple(
            p["name"] for p in scn.plugins) + ("pilot",)]
        if unknown:
            raise ReplayError(f"--as: unknown section(s) {', '.join(unknown)} (sections: "
                              f"{', '.join(SECTIONS)}, plug-ins: "
                              f"{', '.join(p['name'] for p in scn.plugins) or 'none'})")
        played = list(sections)
        events = [e for e in rec.events if e["kind"] != "reject" and e["source"] not in played]
    plan = ReplayPlan(rec, played, events)
    status, summary = execute(scn, out, composed=cfg["composed"] if composed is None
                              else composed, fixed_point=cfg["fixed_point"],
                              policy=cfg["policy"], deadline_s=cfg["deadline_s"], replay=plan)
    result = compare(rec, load_recording(out))
    summary["replay"] = {"of": str(bag_dir), "played": played, **result}
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str) + "\n")
    return status, summary, result
