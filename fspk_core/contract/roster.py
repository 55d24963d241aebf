"""The roster of a run: who takes part, what each provides, how far each has got, and the
checkpoints a restarted one resumes from — the clock's bookkeeping of joins, leaves, rejoins
and Done messages, without ROS (docs/frame-protocol.md). The clock node asks it and
publishes what it says.
"""
from __future__ import annotations

from fspk_core.contract.protocol import READY, valid_participant


class Roster:
    def __init__(self, provides: dict[str, list[str]], expected: dict | None = None,
                 allow_join: bool = False):
        self.provides = {name: list(p) for name, p in provides.items()}
        # participants from outside the launch: name -> the topics it must provide (None:
        # whatever it declares); a join nobody expected is refused unless allow_join
        self.expected = dict(expected or {})
        self.allow_join = allow_join
        self.joined_at = {name: 0 for name in self.provides}
        self.done_upto = {name: -1 for name in self.provides}
        self._done: dict[str, set[int]] = {name: set() for name in self.provides}
        # policy hold: each participant's latest states, to restart it from (by frame)
        self.checkpoints: dict[str, dict[int, bytes]] = {name: {} for name in self.provides}
        self.ready: set[str] = set()

    def __contains__(self, name: str) -> bool:
        return name in self.provides

    def all_ready(self) -> bool:
        return self.ready == set(self.provides)

    def not_ready(self) -> list[str]:
        return sorted(set(self.provides) - self.ready)

    def completed(self) -> int:
        """The last frame every participant is done with (-1: none)."""
        return min(self.done_upto.values(), default=-1)

    def slowest(self, name: str) -> bool:
        """Only the slowest participant's Done can complete a frame."""
        return self.done_upto[name] == self.completed()

    def done(self, name: str, k: int) -> bool:
        """Its Done of frame k (READY: it is ready); True when it got further (a restarted
        participant redoes frames: those count once)."""
        if k == READY:
            self.ready.add(name)
            return False
        if k <= self.done_upto[name]:
            return False
        done = self._done[name]
        done.add(k)
        while self.done_upto[name] + 1 in done:
            done.discard(self.done_upto[name] + 1)
            self.done_upto[name] += 1
        self._prune(name)
        return True

    def late(self, frame: int) -> list[str]:
        """Who has not done `frame` yet."""
        return sorted(n for n, d in self.done_upto.items() if d < frame)

    def missing_expected(self) -> list[str]:
        return sorted(set(self.expected) - set(self.provides))

    # ---- joins and leaves -----------------------------------------------------------------
    def join_refusal(self, name: str, provides: list[str], ended: bool) -> str:
        """Why a join is refused ("" if it is not): names participant and topic."""
        if not valid_participant(name):
            return f"participant name {name!r}: letters, digits and _ only"
        if name in self.provides:
            return f"{name!r} is already on the roster (participant names are unique)"
        if ended:
            return "the run has ended"
        if name not in self.expected and not self.allow_join:
            return (f"{name!r} is not expected by this run (fspk run --expect {name}, a "
                    f"scenario's external:, or --allow-late-join)")
        for topic in provides:
            if not topic or topic.startswith("/") or " " in topic:
                return f"{name!r} provides {topic!r}: a topic name relative to the namespace"
            owner = next((n for n, p in self.provides.items() if topic in p), None)
            if owner is not None:
                return f"{name!r} provides {topic!r}, which {owner!r} already provides"
        declared = self.expected.get(name)
        if declared is not None and sorted(declared) != sorted(provides):
            return (f"{name!r} provides {sorted(provides)}, but the run expects it to provide "
                    f"{sorted(declared)}")
        return ""

    def join(self, name: str, provides: list[str], first: int):
        """On the roster from frame `first` (ready: it asked once it was)."""
        self.provides[name] = list(provides)
        self.joined_at[name] = first
        self.done_upto[name] = first - 1
        self._done[name] = set()
        self.checkpoints[name] = {}
        self.ready.add(name)

    def leave(self, name: str):
        for table in (self.provides, self.joined_at, self.done_upto, self._done,
                      self.checkpoints):
            table.pop(name, None)
        self.ready.discard(name)

    # ---- checkpoints (policy hold) ----------------------------------------------------------
    def checkpoint(self, name: str, frame: int, state: bytes):
        if name in self.checkpoints:
            self.checkpoints[name][frame] = state
            self._prune(name)

    def base_checkpoint(self, name: str) -> int | None:
        """The frame of the newest checkpoint of a completed frame of `name`, or None."""
        upto = self.done_upto[name]
        return max((f for f in self.checkpoints[name] if f <= upto), default=None)

    def rejoin(self, name: str) -> tuple[int, bytes | None]:
        """Where a restarted participant resumes: after its newest checkpoint of a completed
        frame (redoing, identically, any frame after it), or at its first frame; with that
        checkpoint. ValueError why it cannot."""
        if name not in self.provides:
            raise ValueError(f"{name!r} is not on the roster")
        base = self.base_checkpoint(name)
        if base is None:
            if self.done_upto[name] >= self.joined_at[name]:
                raise ValueError(f"no checkpoint of {name!r} to resume from")
            return self.joined_at[name], None
        return base + 1, self.checkpoints[name][base]

    def _prune(self, name: str):
        base = self.base_checkpoint(name)
        if base is not None:
            for f in [f for f in self.checkpoints[name] if f < base]:
                del self.checkpoints[name][f]
