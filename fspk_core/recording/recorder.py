"""The recorder: a roster participant that writes every topic of every frame.

It subscribes without deserializing (raw CDR), reads each message's frame from its bytes,
and reports Done k once it holds every per-frame topic stamped for frame k — so the run
cannot end before its recording is complete. Frames are written in a fixed topic order;
other topics (events, done, diagnostics, /clock) as they come. Writes go to a rosbag2 MCAP
bag, flushed every `flush_every` frames, or to memory (`frames`) for tests.
"""
from __future__ import annotations

from rclpy.node import Node

from fspk_core.runtime import ros
from fspk_core.recording.bag import BagWriter, topic_types
from fspk_core.runtime.cdr import codec, done, frame_of
from fspk_core.contract.protocol import READY, InputGate, InputSpec, ParticipantSpec
from fspk_core.runtime.topics import TOPICS, full

UNGATED = ("events", "done", "roster", "constants", "/clock", "/diagnostics")
PARTICIPANT = "recorder"


def recorded_topics(specs):
    """(per-frame fspk topics with their lag, other topics) the participants publish: the
    recorder waits for the first kind every frame; the second (sensor_msgs) carry no frame
    index and are recorded as they come."""
    gated, foreign = [], []
    for sp in specs:
        for topic, lag in [(t, 0) for t in sp.outputs] + [(t, 1) for t in sp.lagged_outputs]:
            (gated if TOPICS[topic].startswith("fspk_msgs/") else foreign).append(
                (topic, lag) if TOPICS[topic].startswith("fspk_msgs/") else topic)
    return gated, foreign


def recorder_spec(gated: list[tuple[str, int]]) -> ParticipantSpec:
    inputs = tuple(InputSpec(t, t, lag) for t, lag in [("frame", 0), *gated])
    return ParticipantSpec(PARTICIPANT, inputs, ())


class RecorderNode(Node):
    def __init__(self, gated: list[tuple[str, int]], *, namespace: str = "/fspk",
                 bag_path=None, flush_every: int = 50, context=None, extra: tuple = ()):
        super().__init__("recorder", context=context)
        from fspk_msgs.msg import Done
        self.ns = namespace
        self.spec = recorder_spec(gated)
        self.gate = InputGate(self.spec.inputs)
        self.order = [i.topic for i in self.spec.inputs]
        self.bag = BagWriter(bag_path, namespace) if bag_path else None
        self.frames: dict[tuple[str, int], bytes] = {}
        self.ungated: list[tuple[str, int, bytes]] = []
        self.flush_every = flush_every
        self.next_k = 0
        self.last_t_ns = 0
        self._dt_ns = 0
        types = topic_types(namespace)
        for inp in self.spec.inputs:
            name = full(namespace, inp.topic)
            self.create_subscription(ros.msg_class(types[name]), name,
                                     lambda raw, t=inp.topic: self._on_gated(t, raw),
                                     ros.PROTOCOL_QOS if inp.topic == "frame" else ros.DATA_QOS,
                                     raw=True)
        for topic in (*UNGATED, *extra):
            name = full(namespace, topic)
            qos = {"events": ros.EVENT_QOS, "done": ros.PROTOCOL_QOS, "roster": ros.LATCHED_QOS,
                   "constants": ros.LATCHED_QOS}.get(topic, ros.VOLATILE_QOS
                                                     if topic.startswith("/") else ros.DATA_QOS)
            self.create_subscription(ros.msg_class(types[name]), name,
                                     lambda raw, n=name: self._on_ungated(n, raw), qos, raw=True)
        self._done_pub = self.create_publisher(Done, full(namespace, "done"), ros.PROTOCOL_QOS)
        self._ready_timer = self.create_timer(0.02, self._announce)

    def _announce(self):
        self._ready_timer.cancel()
        self._send_done(READY)

    def _send_done(self, k: int):
        self._done_pub.publish(done(k, PARTICIPANT))

    def _on_gated(self, topic: str, raw: bytes):
        self.gate.put(topic, frame_of(raw), raw)
        while self.gate.ready(self.next_k):
            k = self.next_k
            got = self.gate.take(k)
            frame_raw = got["frame"]
            t_ns = self._frame_time(frame_raw)
            self.last_t_ns = t_ns
            for topic_ in self.order:
                raw_ = got[topic_]
                if raw_ is None:
                    continue
                lag = 0 if topic_ == "frame" else next(i.lag for i in self.spec.inputs
                                                       if i.topic == topic_)
                stamp = k - lag
                self._store(full(self.ns, topic_), stamp, t_ns - lag * self._dt_ns, raw_)
            if self.bag and (k + 1) % self.flush_every == 0:
                self.bag.flush()
            self.next_k += 1
            self._send_done(k)

    def _frame_time(self, raw: bytes) -> int:
        f = codec("fspk_msgs/msg/Frame").values(raw)
        self._dt_ns = int(round(f["dt"] * 1e9))
        return f["header.stamp.sec"] * 1_000_000_000 + f["header.stamp.nanosec"]

    def _store(self, topic: str, stamp: int, t_ns: int, raw: bytes):
        if self.bag:
            self.bag.write(topic, t_ns, raw)
        else:
            self.frames[(topic, stamp)] = bytes(raw)

    def _on_ungated(self, topic: str, raw: bytes):
        if self.bag:
            self.bag.write(topic, self.last_t_ns, raw)
        else:
            self.ungated.append((topic, self.last_t_ns, bytes(raw)))

    def close(self):
        if self.bag:
            self.bag.close()
            self.bag = None
