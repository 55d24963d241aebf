"""`fspk replay`: re-fly a recording, or drive live sections from it (the recording read
back, and compared, by commands/record.py).

--inputs: the recorded pilot inputs (cockpit/pilot) and the outputs of every external
participant (one that joined the roster from outside the launch: `fspk node`, a user's own
node) are played, and every command the run applied (service requests, scenario events: the
`events` topic, by frame) is applied again at its frame through a fresh graph; everything
else is live — the external nodes are not needed. --as NAME[,...]: those participants'
recorded outputs (sections, plug-ins, external participants) are played in lockstep in
place of the live nodes.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from fspk_core.commands.record import (Recording, RecordError, compare, load_recording,
                                       recorded_scenario)
from fspk_core.contract.topics import TOPICS

# events that are not commands to apply again: what the run observed or decided itself
OBSERVED = ("reject", "crash", "limit")


@dataclass
class ReplayPlan:
    """What `execute` needs to replay: who is played from the recording, which recorded
    commands are applied again."""
    recording: Recording
    played: list[str]                 # participants replaced by players
    events: list[dict]                # recorded commands, by frame and source
    external: dict[str, list[str]] = field(default_factory=dict)   # name -> its topics
    kinds: dict[str, str] = field(default_factory=dict)   # plug-in name -> its kind
    of: str = ""                      # the recording's folder

    def comparison(self, out: Path) -> dict:
        """The new run's recording in `out` against the one replayed (summary's `replay`)."""
        return {"of": self.of, "played": self.played,
                **compare(self.recording, load_recording(out))}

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
                raise RecordError(f"the recording has no {', '.join(missing)} to play for {name}")
            recorded = {t: self.recording.frames[t] for t in topics}
            lagged = [t for t in lagged_outputs if t in recorded]
            out.append(InProcess(name, player_spec(name, [t for t in topics if t not in lagged],
                                                   lagged),
                                 lambda ns, ctx, n=name, r=recorded, lg=lagged: PlayerNode(
                                     n, r, lg, namespace=ns, context=ctx)))
        return out


def replay(bag_dir: Path, out: Path, *, inputs: bool = False, sections=(), composed=None,
           expect=(), join_timeout_s=60.0, log=print, plots=True, isolated=False):
    """Fly a recorded run again (inputs) or with `sections` played, with `expect`ed
    participants of the user's beside them; returns (status, summary, comparison with the
    recording)."""
    from fspk_core.commands.run import execute
    from fspk_core.assembly.aircraft import plugins_of
    from fspk_core.assembly.sections import LAUNCHED, SECTIONS
    rec = load_recording(bag_dir)
    cfg = rec.config
    out.mkdir(parents=True, exist_ok=True)
    scn = recorded_scenario(cfg, out)
    plugins = {p["name"]: p["kind"] for p in plugins_of(scn)}
    external = {n: topics for n, (first, topics) in rec.participants.items()
                if n not in LAUNCHED and n not in plugins and n != "recorder"}
    late = {n: rec.participants[n][0] for n in external if rec.participants[n][0] > 0}
    if late:
        raise RecordError("participants that joined after frame 0 cannot be replayed: "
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
            raise RecordError(f"--as: unknown participant(s) {', '.join(unknown)} (sections: "
                              f"{', '.join(SECTIONS)}; plug-ins and external participants "
                              f"of this run: {', '.join([*plugins, *external]) or 'none'})")
        # an external participant is not in the scenario's graph: played whether named or not
        played = list(dict.fromkeys([*sections, *sorted(external)]))
        events = [e for e in commands if e["source"] not in played]
    plan = ReplayPlan(rec, played, events, external, plugins, str(bag_dir))
    status, summary = execute(scn, out, composed=cfg["composed"] if composed is None
                              else composed, fixed_point=cfg["fixed_point"],
                              policy=cfg["policy"], deadline_s=cfg["deadline_s"], replaying=plan,
                              # (compressed as the recording; a recording before the choice
                              # existed was not)
                              bag_compression=cfg.get("bag_compression", "none"),
                              expect=expect, join_timeout_s=join_timeout_s, log=log,
                              plots=plots, namespace=rec.namespace, isolated=isolated)
    result = {k: v for k, v in summary["replay"].items() if k not in ("of", "played")}
    return status, summary, result
