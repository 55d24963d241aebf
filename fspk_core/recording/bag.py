"""rosbag2 (MCAP) files with `rosbags`: the type store, writing, reading back, recovery.

Verified facts behind this module: ../shared/notes/rosbags.md (version 9, MCAP, embedded
message definitions, raw CDR bytes pass through unchanged, SIGKILL loses the open chunk).
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from fspk_core.runtime.msgdefs import all_msg_names, msg_text
from fspk_core.contract.topics import (GLOBAL_TOPICS, PROFILES, TOPICS, clock_topic, full,
                                      profile_of)

BAG_VERSION = 9
BAG_NAME = "run"  # a run folder holds run.mcap (and run/ while it records)
# MCAP chunk compression (every MCAP reader decompresses chunks: rosbags, the mcap library,
# Foxglove). The default approach's 1 s chunks (411 kB, 50 frames): zstd 3.8x smaller for
# 21 us a frame, lz4 3.0x for 9 us (docs/performance.md, "Bags").
COMPRESSIONS = ("none", "lz4", "zstd")
DEFAULT_COMPRESSION = "zstd"
# where a bag says its chunks' compression: rosbag2's metadata compression fields mean file
# or message compression, so they stay empty for chunk compression (rosbags' STORAGE mode)
COMPRESSION_KEY = "fspk.chunk_compression"


@lru_cache(maxsize=1)
def typestore():
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore
    ts = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name in all_msg_names():
        types.update(get_types_from_msg(msg_text(name), f"fspk_msgs/msg/{name}"))
    ts.register(types)
    return ts


# rosbag2's "infinite" duration (deadline, lifespan, lease), as Jazzy writes it
_INFINITE = (9223372036, 854775807)


def offered_qos(depth: int, durability: str, reliable: bool = True):
    """A writer's QoS as rosbag2 records it in metadata.yaml (`ros2 bag play` republishes
    each topic with it, so transient-local readers still match)."""
    from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness,
                                    QosReliability, QosTime)
    return Qos(QosHistory.KEEP_LAST, depth,
               QosReliability.RELIABLE if reliable else QosReliability.BEST_EFFORT,
               QosDurability[durability.upper()], QosTime(*_INFINITE), QosTime(*_INFINITE),
               QosLiveliness.AUTOMATIC, QosTime(*_INFINITE), False)


def topic_types(namespace: str) -> dict[str, str]:
    """Every recordable topic (absolute name) -> message type."""
    out = {full(namespace, t): typ for t, typ in TOPICS.items()}
    out.update(GLOBAL_TOPICS)
    out[clock_topic(namespace)] = GLOBAL_TOPICS["/clock"]
    return out


class BagWriter:
    """A rosbag2 MCAP writer that flushes a complete chunk on request (bounding what a
    SIGKILL can lose to the messages since the last flush), its chunks compressed
    (`compression`: one of COMPRESSIONS)."""

    def __init__(self, path: Path, namespace: str, compression: str = DEFAULT_COMPRESSION):
        from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer
        if compression not in COMPRESSIONS:
            raise ValueError(f"bag compression {compression!r}: one of {', '.join(COMPRESSIONS)}")
        self.path = Path(path)
        self.writer = Writer(self.path, version=BAG_VERSION, storage_plugin=StoragePlugin.MCAP)
        if compression != "none":
            # rosbags' STORAGE mode: MCAP chunk compression (zstd), metadata fields empty
            self.writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
        self.writer.set_custom_data(COMPRESSION_KEY, compression)
        self.writer.open()
        if compression == "lz4":      # the same chunks, the MCAP format's other compressor
            import lz4.frame
            self.writer.storage.compression = "lz4"
            self.writer.storage.compressor = lz4.frame.compress
        self.ns = namespace
        self.types = topic_types(namespace)
        self.qos = {}              # topic -> offered QoS where not the graph's own profile
        self.connections = {}
        self.count = 0

    def connection(self, topic: str):
        conn = self.connections.get(topic)
        if conn is None:
            prefix = self.ns.rstrip("/") + "/"
            qos = self.qos.get(topic) or offered_qos(*PROFILES[profile_of(
                topic[len(prefix):] if topic.startswith(prefix) else topic)])
            conn = self.writer.add_connection(topic, self.types[topic], typestore=typestore(),
                                              offered_qos_profiles=[qos])
            self.connections[topic] = conn
        return conn

    def write(self, topic: str, t_ns: int, raw: bytes):
        self.writer.write(self.connection(topic), int(t_ns), bytes(raw))
        self.count += 1

    def write_string(self, topic: str, t_ns: int, text: str):
        ts = typestore()
        msg = ts.types["std_msgs/msg/String"](data=text)
        self.write(topic, t_ns, bytes(ts.serialize_cdr(msg, "std_msgs/msg/String")))

    def flush(self):
        storage = self.writer.storage
        if storage is not None and storage.chunk.bio.tell():
            storage.close_chunk()
            storage.bio.flush()

    def close(self):
        self.writer.close()


def read_messages(bag_dir: Path, topics: list[str] | None = None):
    """Yield (topic, timestamp_ns, raw bytes) from a bag directory, in file order."""
    from rosbags.rosbag2 import Reader
    with Reader(Path(bag_dir)) as reader:
        conns = [c for c in reader.connections if topics is None or c.topic in topics]
        if not conns:            # (rosbags reads every connection when given none)
            return
        for conn, t_ns, raw in reader.messages(connections=conns):
            yield conn.topic, t_ns, raw


def deserialize(raw: bytes, msgtype: str):
    return typestore().deserialize_cdr(raw, msgtype)


def comparable(raw: bytes, msgtype: str) -> bytes:
    """The content a reproduction of a run must match (`canonical`): a frame's roster
    version counts the joins and leaves of that run's graph (a replay plays its external
    participants from the start), and its run is the run's identity, not the flight."""
    from fspk_core.runtime.cdr import carries_run, with_run
    if carries_run(msgtype):
        raw = with_run(raw, 0)
    if msgtype != "fspk_msgs/msg/Frame":
        return canonical(raw, msgtype)
    ts = typestore()
    msg = ts.deserialize_cdr(raw, msgtype)
    msg.roster_version = 0
    return bytes(ts.serialize_cdr(msg, msgtype))


def canonical(raw: bytes, msgtype: str) -> bytes:
    """The message re-serialized by rosbags: the same bytes for the same content, whatever
    trailing alignment padding the DDS layer that produced `raw` added (intra- and
    inter-process serializers differ there)."""
    ts = typestore()
    return bytes(ts.serialize_cdr(ts.deserialize_cdr(raw, msgtype), msgtype))
