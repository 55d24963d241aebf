"""One aircraft of a scenario as its participants: every section, the ROS view and the
scenario's plug-ins (its scripted pilot first), each with its kind, its options and the
scenario's commands for it — what `fspk run` starts as nodes and what `fspk batch`, its
validation and the test kit build as models in one loop. The frame schedule of a scenario
(its trim gate, INIT and RUN frames) is `schedule_of`.

A batch's members differ only in the airframe's options (their trim requests, turbulence
seeds and sigma_u): `Member`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fspk_core.assembly.sections import LAUNCHED, VIEW, build
from fspk_core.contract.protocol import MODE_LOOKBACK
from fspk_core.contract.schedule import Schedule
from fspk_core.data.aircraft import Constants

# the INIT frames every run begins with before the trim gate is looked at: the first trim
# the gate reads is then the one stamped frame 0
INIT_FRAMES = MODE_LOOKBACK


@dataclass(frozen=True)
class Participant:
    name: str                   # on the roster
    kind: str                   # a section kind or a plug-in kind (fspk_core.assembly)
    options: dict               # its builder's keyword arguments
    events: tuple = ()          # the scenario's commands for it: (RUN frame, kind, args)

    @property
    def in_loop(self) -> bool:
        """Flown by the in-process loop too (the ROS view only draws for the graph)."""
        return self.kind != VIEW

    def model(self, constants: Constants, n: int = 1):
        return build(self.kind, constants, self.options, n)


@dataclass(frozen=True)
class Member:
    """One aircraft of a batch: its trim request or state, its turbulence seeds and, where
    the batch spreads it, its sigma_u [m/s]."""
    initial: object
    seeds: tuple
    sigma_u: float | None = None


def plugins_of(scn) -> list[dict]:
    """The scenario's plug-ins, its scripted pilot first (a plug-in of kind pilot)."""
    pilot = [] if scn.pilot is None else [{"kind": "pilot", "name": "pilot",
                                           "options": dict(scn.pilot)}]
    return pilot + list(scn.plugins)


def section_options(scn, members: list[Member] | None = None) -> dict[str, dict]:
    """Each section's options from the scenario (`members`: the airframe's per member)."""
    airframe = {"initial": scn.initial, "seeds": list(scn.seeds), "wind": scn.wind}
    if members is not None:
        airframe = {"initial": [m.initial for m in members],
                    "seeds": [list(m.seeds) for m in members], "wind": scn.wind,
                    "strict": False}
        if any(m.sigma_u is not None for m in members):
            airframe["wind"] = {**(scn.wind or {}),
                                "sigma_u": np.array([m.sigma_u for m in members], dtype=float)}
    return {"airframe": airframe,
            "cockpit": {"flags": scn.flags},
            "gear": {"runway": scn.runway},
            "instruments": dict(scn.instruments),
            VIEW: {"site": scn.site, "instruments": dict(scn.instruments)}}


def participants(scn, members: list[Member] | None = None) -> list[Participant]:
    """The scenario's participants in the order they are launched: sections, the view, the
    plug-ins."""
    options = section_options(scn, members)
    events: dict[str, list] = {}
    for ev in scn.events:
        events.setdefault(ev.section, []).append((ev.run_frame(scn.dt), ev.kind, ev.args))
    out = [Participant(s, s, options.get(s, {}), tuple(events.get(s, ()))) for s in LAUNCHED]
    out += [Participant(p["name"], p["kind"], dict(p["options"])) for p in plugins_of(scn)]
    return out


def schedule_of(scn) -> Schedule:
    """The frames of a scenario's run: INIT until the trim has converged (at most its
    max_trim_frames), then its RUN frames."""
    return Schedule(init_frames=INIT_FRAMES, trim_gate=True,
                    max_init_frames=scn.max_trim_frames, run_frames=scn.run_frames)
