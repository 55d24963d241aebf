"""A participant that plays recorded messages in lockstep: for frame k it publishes, on each
of its topics, the recorded message stamped k (stamped k-1 for a lagged topic), byte for byte,
then reports Done k. `fspk replay` puts players in place of live sections."""
from __future__ import annotations

from rclpy.node import Node

from fspk_core.runtime import ros
from fspk_core.runtime.cdr import done, frame_of, with_run
from fspk_core.runtime.presence import RunFilter
from fspk_core.contract.protocol import READY, InputGate, InputSpec, ParticipantSpec
from fspk_core.contract.topics import TOPICS, full, topic_frame


def player_spec(participant: str, outputs, lagged_outputs=()) -> ParticipantSpec:
    return ParticipantSpec(participant, (InputSpec("frame", "frame", 0),), tuple(outputs),
                           tuple(lagged_outputs))


class PlayerNode(Node):
    def __init__(self, participant: str, recorded: dict[str, dict[int, bytes]],
                 lagged=(), *, namespace: str = "/fspk", context=None):
        super().__init__(participant.replace("/", "_"), context=context,
                         **ros.node_options(namespace))
        from fspk_msgs.msg import Done, Frame
        self.participant = participant
        self.ns = namespace
        self.recorded = recorded
        self.lagged = set(lagged)
        self.gate = InputGate((InputSpec("frame", "frame", 0),))
        self.runs = RunFilter(self)
        self.next_k = 0
        self.pubs = {t: self.create_publisher(ros.msg_class(TOPICS[t]), full(namespace, t),
                                              ros.DATA_QOS) for t in recorded}
        self._done = self.create_publisher(Done, full(namespace, "done"), ros.PROTOCOL_QOS)
        self.create_subscription(Frame, full(namespace, "frame"), self._on_frame,
                                 ros.PROTOCOL_QOS, raw=True)
        self.missing: list[tuple[str, int]] = []
        self._timer = ros.wall_timer(self, 0.02, self._announce)

    def _announce(self):
        self._timer.cancel()
        self._send(READY)

    def _send(self, k):
        error = ""
        if self.missing:
            topic, stamp = self.missing[0]
            error = f"{self.participant}: the recording has no {topic} stamped {stamp}"
        self._done.publish(done(k, self.participant, error=error,
                                frame_id=topic_frame(self.ns, "done"), run=self.runs.run or 0))

    def _on_frame(self, raw):
        if not self.runs.mine_raw(raw, "frame"):
            return
        self.gate.put("frame", frame_of(raw), raw)
        while self.gate.ready(self.next_k):
            k = self.next_k
            self.gate.take(k)
            for topic, by_stamp in self.recorded.items():
                stamp = k - 1 if topic in self.lagged else k
                if stamp < 0:
                    continue
                data = by_stamp.get(stamp)
                if data is None:
                    self.missing.append((topic, stamp))
                    continue
                self.pubs[topic].publish(with_run(data, self.runs.run))
            self._send(k)
            self.next_k += 1
