"""The lockstep frame protocol (DESIGN §2) as plain logic, without ROS.

A participant declares each input with a lag: 0 (needs the value stamped k) or 1 (needs the
value stamped k-1). `InputGate` buffers what arrives by stamp and says when frame k may be
computed; `check_acyclic` rejects a graph whose lag-0 edges have a cycle. The ROS layer
(`fspk_core.runtime.section`, `fspk_core.runtime.clock`) only moves messages in and out of these.
"""
from __future__ import annotations

from dataclasses import dataclass, field

MODE_INIT, MODE_RUN, MODE_HOLD = 0, 1, 2
MODE_NAMES = {MODE_INIT: "INIT", MODE_RUN: "RUN", MODE_HOLD: "HOLD"}

# Largest pipelining depth: the clock may publish frame k once every participant is done
# with k - window. Mode decisions that read stamped data (trim convergence) look back
# MODE_LOOKBACK frames, which must be >= window, so that the result does not depend on it.
MAX_WINDOW = 2
DEFAULT_WINDOW = 2   # frames the clock runs ahead of the slowest participant by default
MODE_LOOKBACK = 2
READY = 2**64 - 1  # Done.frame value that announces "all my inputs are matched"
DEFAULT_DEADLINE_S = 5.0  # wall-clock time a frame may take before it is late (fspk run)


class ProtocolError(ValueError):
    """A participant graph or a message that breaks the frame protocol."""


def valid_participant(name) -> bool:
    """A roster name: letters, digits and _ (it names a ROS node and a status too)."""
    return isinstance(name, str) and bool(name) and name.replace("_", "").isalnum()


@dataclass(frozen=True)
class InputSpec:
    """One input of a participant: a topic (relative to the aircraft namespace) and its lag."""
    name: str          # key under which the model sees it
    topic: str         # e.g. "airframe/state"
    lag: int           # 0 or 1
    optional: bool = False   # waited for only once a roster participant provides it
    untrusted: bool = False  # from a user's node: non-finite values are rejected

    def __post_init__(self):
        if self.lag not in (0, 1):
            raise ProtocolError(f"input {self.name!r} on {self.topic!r}: lag must be 0 or 1, "
                                f"got {self.lag!r}")


@dataclass(frozen=True)
class ParticipantSpec:
    """What the protocol needs to know of a participant: its inputs and output topics."""
    name: str
    inputs: tuple[InputSpec, ...]
    outputs: tuple[str, ...]
    # Topics whose stamp lags the frame: published during frame k stamped k - 1.
    lagged_outputs: tuple[str, ...] = ()


def same_frame_producers(participants: list[ParticipantSpec]) -> dict[str, set[str]]:
    """For each participant, the participants whose frame-k output it waits for in frame k
    (lag-0 inputs, and lag-1 reads of outputs stamped k-1)."""
    producer = {t: p.name for p in participants for t in (*p.outputs, *p.lagged_outputs)}
    lagged = {t for p in participants for t in p.lagged_outputs}
    return {p.name: {producer[i.topic] for i in p.inputs
                     if i.topic in producer and (i.lag == 0 or i.topic in lagged)
                     and producer[i.topic] != p.name}
            for p in participants}


def check_acyclic(participants: list[ParticipantSpec]) -> list[str]:
    """Return the participants in an order that respects every lag-0 edge.

    Raises ProtocolError naming the cycle if the lag-0 edges are not a DAG, or a topic
    published by two participants. An input whose topic no participant publishes is an
    external input (pilot, user node) and adds no edge.
    """
    producer: dict[str, str] = {}
    for p in participants:
        for topic in (*p.outputs, *p.lagged_outputs):
            if topic in producer:
                raise ProtocolError(f"topic {topic!r} is published by both "
                                    f"{producer[topic]!r} and {p.name!r}")
            producer[topic] = p.name
    lagged = {t for p in participants for t in p.lagged_outputs}
    edges: dict[str, list[str]] = {p.name: [] for p in participants}
    for p in participants:
        for inp in p.inputs:
            src = producer.get(inp.topic)
            if src is None:
                continue
            # An output stamped k-1 read with lag 1 is the value computed in this frame by
            # its producer: a lag-0 edge in the order of work.
            same_frame = inp.lag == 0 or inp.topic in lagged
            if inp.lag == 0 and inp.topic in lagged:
                raise ProtocolError(f"{p.name!r} reads {inp.topic!r} with lag 0, but that "
                                    f"topic is stamped k-1 by {src!r}: use lag 1")
            if same_frame and src != p.name:
                edges[src].append(p.name)
    order: list[str] = []
    state: dict[str, int] = {}  # 1 = on the stack, 2 = done
    stack: list[str] = []

    def visit(n: str):
        state[n] = 1
        stack.append(n)
        for m in edges[n]:
            if state.get(m) == 1:
                cycle = stack[stack.index(m):] + [m]
                raise ProtocolError("lag-0 cycle: " + " -> ".join(cycle)
                                    + " (make one of these inputs lag 1)")
            if m not in state:
                visit(m)
        stack.pop()
        state[n] = 2
        order.append(n)

    for p in participants:
        if p.name not in state:
            visit(p.name)
    return order[::-1]


@dataclass
class InputGate:
    """Buffers inputs by stamp; `ready(k)` tells whether frame k has all it needs.

    `first_frame` is the first frame this participant computes: a lag-1 input is not
    required for it (there is no frame before), so the model then sees None. An optional
    input is required only from the frame its producer joined the roster (`live_from`).
    An untrusted input's stamps must follow each other one by one: its producer publishes
    every frame in order and DDS keeps one writer's order, so a stamp that skips frames is
    a wrong one.
    """
    inputs: tuple[InputSpec, ...]
    first_frame: int = 0
    live_from: dict[str, int] = field(default_factory=dict)   # optional topic -> frame
    _buffers: dict[str, dict[int, object]] = field(default_factory=dict)
    _oldest: int = 0
    _last: dict[str, int] = field(default_factory=dict)      # untrusted topic -> stamp

    def __post_init__(self):
        for inp in self.inputs:
            self._buffers.setdefault(inp.topic, {})
        self.untrusted = {inp.topic for inp in self.inputs if inp.untrusted}

    def put(self, topic: str, stamp: int, msg: object) -> str | None:
        """Buffer a message; returns why it was refused, or None."""
        buf = self._buffers[topic]
        if self.stale(stamp):
            return f"stamped {stamp}, older than the oldest frame still needed ({self._oldest})"
        if stamp in buf:
            return f"a second message stamped {stamp}"
        if topic in self.untrusted:
            last = self._last.get(topic)
            if last is not None and stamp > last + 1:
                return f"stamped {stamp} right after {last}: skips a frame (a wrong stamp)"
            self._last[topic] = max(stamp, last if last is not None else stamp)
        buf[stamp] = msg
        return None

    def later_stamps(self, topic: str, stamp: int) -> list[int]:
        """Stamps buffered for `topic` after `stamp` (held while `stamp` is missing)."""
        return sorted(s for s in self._buffers[topic] if s > stamp)

    def stale(self, stamp: int) -> bool:
        """No frame still to compute needs a message of this stamp."""
        return stamp < self._oldest

    def held(self, topic: str, stamp: int):
        """The message buffered for `topic` at `stamp`, or None."""
        return self._buffers[topic].get(stamp)

    def needed_stamp(self, inp: InputSpec, k: int) -> int | None:
        stamp = k - inp.lag
        if stamp < self.first_frame:
            return None
        if inp.optional:
            start = self.live_from.get(inp.topic)
            if start is None or stamp < start:
                return None
        return stamp

    def ready(self, k: int) -> bool:
        for inp in self.inputs:
            stamp = self.needed_stamp(inp, k)
            if stamp is not None and stamp not in self._buffers[inp.topic]:
                return False
        return True

    def missing(self, k: int) -> list[str]:
        """What frame k lacks, as topic@stamp; a producer publishes its frames in order, so
        later stamps held while this one is missing name a producer that stamps wrongly."""
        out = []
        for inp in self.inputs:
            stamp = self.needed_stamp(inp, k)
            if stamp is not None and stamp not in self._buffers[inp.topic]:
                later = self.later_stamps(inp.topic, stamp)
                held = (f" (has {later[0]}..{later[-1]} but not {stamp}: its producer "
                        f"stamps frames wrongly)" if later else "")
                out.append(f"{inp.topic}@{stamp}{held}")
        return out

    def take(self, k: int) -> dict[str, object]:
        """The inputs of frame k by name; drops what no later frame needs."""
        got = {}
        for inp in self.inputs:
            stamp = self.needed_stamp(inp, k)
            got[inp.name] = None if stamp is None else self._buffers[inp.topic][stamp]
        # Frame k+1 needs stamps >= k (lag 1) and k+1 (lag 0): everything older can go.
        self._oldest = k
        for buf in self._buffers.values():
            for s in [s for s in buf if s < k]:
                del buf[s]
        return got

    def add(self, inp: InputSpec) -> None:
        """A further input (the recorder, as participants join with new topics)."""
        self.inputs = (*self.inputs, inp)
        self._buffers.setdefault(inp.topic, {})
        if inp.untrusted:
            self.untrusted.add(inp.topic)

    def buffered(self) -> int:
        return sum(len(b) for b in self._buffers.values())
