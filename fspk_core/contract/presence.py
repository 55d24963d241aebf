"""One graph a namespace (DESIGN §8): the rule by which a clock decides whether it may start,
as plain logic without ROS.

Before anything of a run is published, its clock announces a claim on its namespace (a
beacon, `fspk_msgs/ClockBeacon`) and listens for LISTEN_S seconds. It refuses to start when
it hears a clock that is already flying there, or one that claimed first. Two clocks that
claim at the same moment settle it by the tie-break: the earlier claim wins; equal claims,
the smaller run id; so exactly one of them flies. Only beacons count, and only a live clock
sends them: a killed run's lingering DDS participant blocks nobody.
"""
from __future__ import annotations

import secrets
from dataclasses import dataclass

from fspk_core.contract.protocol import ProtocolError

CLAIMING, RUNNING, REFUSED = "claiming", "running", "refused"
# The launcher hands its run's identity to every node it starts (in its process or forked)
# in this environment variable; a node started by hand (`fspk node`) takes it from the
# roster of the run it joins.
RUN_ID_ENV = "FSPK_RUN_ID"
BEACON_PERIOD_S = 0.25
# How long a clock listens before anything of its run starts (the beacon is latched: a match
# delivers the last one at once) ...
LISTEN_S = 1.0
# and longer (up to this) while discovery shows more beacon writers than beacons heard: on a
# loaded machine a writer's latched beacon follows its discovery by a while
MAX_LISTEN_S = 5.0
# ... and how long its claim stands before its first frame on a shared domain (not a private
# one, `isolated`): Fast DDS on this host discovered another process's participant after
# 0.8-2.5 s (measured, beside an idle or a flying run; Fast DDS announces a participant every
# 3 s), and a clock heard before the first frame still makes this run give way. Separate
# processes take this long to start anyway.
HOLD_S = 3.0
# a claim not heard again for this long is a clock that is gone (killed mid-claim): beacons
# come every BEACON_PERIOD_S, so three missed ones
STALE_S = 3 * BEACON_PERIOD_S


class RunRefused(ProtocolError):
    """Another live clock holds the namespace on this domain: the run does not start (its
    frame 0 is never ticked)."""


def new_run_id() -> int:
    """A run's identity: a random non-zero uint32 (0 is a message's default, never a run)."""
    return secrets.randbelow(2**32 - 1) + 1


@dataclass(frozen=True)
class Claim:
    """What a beacon says of its clock."""
    run: int
    state: str
    claimed_unix_s: float
    host: str = ""
    pid: int = 0
    scenario: str = ""
    frame: int = 0
    t: float = 0.0

    def precedes(self, other: "Claim") -> bool:
        """Whether this claim wins over `other` (a flying clock over one still claiming;
        then the earlier claim; then the smaller run id)."""
        return ((self.state != RUNNING, self.claimed_unix_s, self.run)
                < (other.state != RUNNING, other.claimed_unix_s, other.run))


def live_claims(heard, now_s: float) -> list[Claim]:
    """Of (when heard [s, monotonic], claim) pairs, the claims of clocks still there: one
    that said it was refused, or that has not been heard for STALE_S (killed mid-claim),
    holds nothing."""
    return [c for t, c in heard if c.state in (CLAIMING, RUNNING) and now_s - t <= STALE_S]


def rival(mine: Claim, heard) -> Claim | None:
    """The clock that keeps the namespace against `mine`, or None if `mine` may start:
    of the other runs' claims heard, the one that precedes all others and `mine`."""
    others = [c for c in heard if c.run != mine.run]
    if not others:
        return None
    first = others[0]
    for c in others[1:]:
        if c.precedes(first):
            first = c
    return first if first.precedes(mine) else None


def refusal(namespace: str, domain: int, other: Claim, now_unix_s: float) -> str:
    """Why a run does not start, naming the clock that holds its namespace and what to do."""
    age = max(0.0, now_unix_s - other.claimed_unix_s)
    doing = (f"flying for {age:.0f} s (frame {other.frame}, t = {other.t:.2f} s)"
             if other.state == RUNNING else f"starting ({age:.1f} s ago)")
    what = f" {other.scenario}" if other.scenario else ""
    return (f"another fspk run holds namespace {namespace} on ROS domain {domain}: run "
            f"{other.run:08x}{what}, host {other.host or '?'} pid {other.pid}, {doing}. "
            f"Fly beside it with --namespace /other, or on a private domain with --isolated")
