"""The recorder: a roster participant that writes every topic of every frame.

It subscribes without deserializing (raw CDR), reads each message's frame from its bytes,
and reports Done k once it holds every per-frame topic stamped for frame k — so the run
cannot end before its recording is complete. Frames are written in a fixed topic order;
other topics (events, done, diagnostics, /clock) as they come. A participant that joins
adds its per-frame topics (the roster says which, and from which frame): they are gated
like the sections'. Any other topic that appears under the namespace is discovered and
recorded as it comes, with its type. Writes go to a rosbag2 MCAP bag, flushed every
`flush_every` frames, or to memory (`frames`) for tests.
"""
from __future__ import annotations

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from fspk_core.runtime import ros
from fspk_core.recording.bag import DEFAULT_COMPRESSION, BagWriter, topic_types
from fspk_core.runtime.cdr import Ticks, codec, done, frame_of
from fspk_core.runtime.presence import RunFilter
from fspk_core.contract.protocol import READY, InputGate, InputSpec, ParticipantSpec
from fspk_core.contract.topics import (TOPICS, clock_topic, full, reader_profile_of, scoped,
                                      topic_frame, topic_type)

UNGATED = ("events", "done", "roster", "constants", "/diagnostics")   # and the graph's clock
PARTICIPANT = "recorder"


def recorded_topics(specs):
    """(per-frame fspk topics with their lag, other topics) the participants publish: the
    recorder waits for the first kind every frame; the second (sensor_msgs) carry no frame
    index and are recorded as they come."""
    gated, foreign = [], []
    for sp in specs:
        for topic, lag in [(t, 0) for t in sp.outputs] + [(t, 1) for t in sp.lagged_outputs]:
            (gated if topic_type(topic).startswith("fspk_msgs/") else foreign).append(
                (topic, lag) if topic_type(topic).startswith("fspk_msgs/") else topic)
    return gated, foreign


def recorder_spec(gated: list[tuple[str, int]]) -> ParticipantSpec:
    inputs = tuple(InputSpec(t, t, lag) for t, lag in [("frame", 0), *gated])
    return ParticipantSpec(PARTICIPANT, inputs, ())


class RecorderNode(Node):
    def __init__(self, gated: list[tuple[str, int]], *, namespace: str = "/fspk",
                 bag_path=None, flush_every: int = 50, context=None, extra: tuple = (),
                 launched=None, compression: str = DEFAULT_COMPRESSION):
        super().__init__("recorder", context=context, **ros.node_options(namespace))
        ros.clock_from_frames(self)      # the node's clock: its frame ticks' time
        from fspk_msgs.msg import Done, Roster
        self.ns = namespace
        self.spec = recorder_spec(gated)
        self.gate = InputGate(self.spec.inputs)
        self.runs = RunFilter(self)       # another run's frames, Done and rosters: not recorded
        # the ungated topics that carry the run
        self._stamped = {full(namespace, t) for t in ("done", "events", "roster")}
        self._constants_topic = full(namespace, "constants")
        self._constants_codec = codec(TOPICS["constants"])
        self.order = [i.topic for i in self.spec.inputs]
        self.bag = BagWriter(bag_path, namespace, compression) if bag_path else None
        self.frames: dict[tuple[str, int], bytes] = {}
        self.ungated: list[tuple[str, int, bytes]] = []
        self.flush_every = flush_every
        self.next_k = 0
        self.last_t_ns = 0
        self._dt_ns = 0
        self.lag = {i.topic: i.lag for i in self.spec.inputs}
        # the launch's participants (their topics are in `gated` or deliberately not, as the
        # test kit's mocks); the topics of any other that joins are added. None: no joiners.
        self.launched = launched
        self.roster_version = 0
        self._ticks = Ticks()
        # the last frame written and the last event, for a status display (commands/progress)
        self.latest: tuple[int, dict] | None = None
        self.latest_event: bytes | None = None
        self._events_topic = full(namespace, "events")
        types = topic_types(namespace)
        for inp in self.spec.inputs:
            self._subscribe_gated(inp.topic)
        ungated = (*UNGATED, clock_topic(namespace), *extra)
        self.subscribed = {full(namespace, t) for t in (*self.order, *ungated)}
        for topic in ungated:
            name = full(namespace, topic)
            qos = ros.QOS[reader_profile_of(topic)]
            self.create_subscription(ros.msg_class(types[name]), name,
                                     lambda raw, n=name: self._on_ungated(n, raw), qos, raw=True)
        self._done_pub = self.create_publisher(Done, full(namespace, "done"), ros.PROTOCOL_QOS)
        self._diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics",
                                               ros.VOLATILE_QOS)
        self.create_subscription(Roster, full(namespace, "roster"), self._on_roster,
                                 ros.LATCHED_QOS)
        self._ready_timer = ros.wall_timer(self, 0.02, self._announce)
        self.skipped: dict[str, str] = {}     # discovered topics it cannot record: why
        ros.wall_timer(self, 0.5, self._discover)

    def _subscribe_gated(self, topic: str):
        self.create_subscription(ros.msg_class(TOPICS[topic]), full(self.ns, topic),
                                 lambda raw, t=topic: self._on_gated(t, raw),
                                 ros.PROTOCOL_QOS if topic == "frame" else ros.DATA_QOS,
                                 raw=True)

    def _on_roster(self, msg):
        """A joined participant's per-frame topics are recorded from its first frame; a
        participant that left is not waited for."""
        if not self.runs.adopt(msg.run):
            return
        self.roster_version = max(self.roster_version, int(msg.version))
        if msg.end:
            return
        live = {t for p in msg.provides for t in p.split(",") if t}
        joined = {t for name, p in zip(msg.participants, msg.provides)
                  if self.launched is not None and name not in self.launched
                  for t in p.split(",") if t}
        for topic in sorted(joined):
            if topic not in self.lag and TOPICS.get(topic, "").startswith("fspk_msgs/"):
                self.gate.add(InputSpec(topic, topic, 0, optional=True))
                self.gate.live_from[topic] = int(msg.frame)
                self.lag[topic] = 0
                self.order.append(topic)
                self.subscribed.add(full(self.ns, topic))
                self._subscribe_gated(topic)
        for inp in self.gate.inputs:
            if inp.optional and inp.topic not in live:
                self.gate.live_from.pop(inp.topic, None)
        self._on_gated(None, None)

    def _discover(self):
        """Record, as they come, the other topics that appear under the namespace."""
        prefix = self.ns.rstrip("/") + "/"
        for name, type_names in self.get_topic_names_and_types():
            if name in self.subscribed or name in self.skipped or not name.startswith(prefix):
                continue
            rel = name[len(prefix):]
            if rel in TOPICS:       # the graph's own: recorded when a participant provides it
                continue
            why = self._recordable(type_names)
            if why:
                self.skipped[name] = why
                self._warn(f"recorder: {name} is not recorded: {why}", name)
                continue
            info = self.get_publishers_info_by_topic(name)
            # volatile matches any writer; the writer's reliability keeps best effort matched
            qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=64,
                             durability=DurabilityPolicy.VOLATILE,
                             reliability=info[0].qos_profile.reliability if info
                             else ros.DATA_QOS.reliability)
            if self.bag:
                from fspk_core.recording.bag import offered_qos
                self.bag.types[name] = type_names[0]
                if info:
                    q = info[0].qos_profile
                    self.bag.qos[name] = offered_qos(
                        q.depth or 1, "transient_local" if q.durability ==
                        DurabilityPolicy.TRANSIENT_LOCAL else "volatile",
                        q.reliability == ReliabilityPolicy.RELIABLE)
            self.subscribed.add(name)
            self.create_subscription(ros.msg_class(type_names[0]), name,
                                     lambda raw, n=name: self._on_ungated(n, raw), qos,
                                     raw=True)

    @staticmethod
    def _recordable(type_names) -> str:
        from fspk_core.recording.bag import typestore
        if len(type_names) != 1:
            return f"published with several types {type_names}"
        try:
            ros.msg_class(type_names[0])
        except (ImportError, AttributeError, ValueError):
            return f"its type {type_names[0]} is not installed here"
        if type_names[0] not in typestore().types:
            return f"its type {type_names[0]} is not in the bag's type store"
        return ""

    def _warn(self, text: str, topic: str):
        self.get_logger().warning(text)
        arr = DiagnosticArray()
        ros.stamp(arr.header, self.last_t_ns, topic_frame(self.ns, "events"))
        st = DiagnosticStatus(level=DiagnosticStatus.WARN, name=scoped(self.ns, "recorder"),
                              message=text, hardware_id="fspk")
        st.values = [KeyValue(key="topic", value=topic)]
        arr.status = [st]
        self._diag_pub.publish(arr)

    def _announce(self):
        self._ready_timer.cancel()
        self._send_done(READY)

    def _send_done(self, k: int):
        self._done_pub.publish(done(k, PARTICIPANT, stamp_ns=self.last_t_ns,
                                    frame_id=topic_frame(self.ns, "done"),
                                    run=self.runs.run or 0))

    def _on_gated(self, topic: str | None, raw: bytes | None):
        if topic is not None:
            if not self.runs.mine_raw(raw, topic):
                return
            self.gate.put(topic, frame_of(raw), raw)
        while self.gate.ready(self.next_k) and self._roster_current(self.next_k):
            k = self.next_k
            got = self.gate.take(k)
            frame_raw = got["frame"]
            t_ns = self._frame_time(k, frame_raw)
            self.last_t_ns = t_ns
            ros.set_sim_time(self, t_ns)
            for topic_ in self.order:
                raw_ = got[topic_]
                if raw_ is None:
                    continue
                lag = self.lag[topic_]
                stamp = k - lag
                self._store(full(self.ns, topic_), stamp, t_ns - lag * self._dt_ns, raw_)
            if self.bag and (k + 1) % self.flush_every == 0:
                self.bag.flush()
            self.next_k += 1
            self.latest = (k, got)
            self._send_done(k)

    def _roster_current(self, k: int) -> bool:
        """Frame k's tick names its roster: a topic that joined with it is waited for."""
        return (self._ticks.values(k, self.gate.held("frame", k))["roster_version"]
                <= self.roster_version)

    def _frame_time(self, k: int, raw: bytes) -> int:
        f = self._ticks.values(k, raw)
        self._dt_ns = int(round(f["dt"] * 1e9))
        return f["header.stamp.sec"] * 1_000_000_000 + f["header.stamp.nanosec"]

    def _store(self, topic: str, stamp: int, t_ns: int, raw: bytes):
        if self.bag:
            self.bag.write(topic, t_ns, raw)
        else:
            self.frames[(topic, stamp)] = bytes(raw)

    def _on_ungated(self, topic: str, raw: bytes):
        if topic == self._constants_topic:        # (its run follows the header: decoded)
            if not self.runs.mine(self._constants_codec.values(raw)["run"], topic):
                return
        elif topic in self._stamped and not self.runs.mine_raw(raw, topic):
            return
        if topic == self._events_topic:
            self.latest_event = raw
        if self.bag:
            self.bag.write(topic, self.last_t_ns, raw)
        else:
            self.ungated.append((topic, self.last_t_ns, bytes(raw)))

    def close(self):
        if self.bag:
            self.bag.close()
            self.bag = None
