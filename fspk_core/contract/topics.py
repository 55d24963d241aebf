"""Every topic of the graph: name (relative to the aircraft namespace) and message type.

Names only, no ROS import: the models, the recorder and the bag tools share this table.
"""
from __future__ import annotations

DEFAULT_NAMESPACE = "/fspk"

TOPICS: dict[str, str] = {
    # protocol
    "frame": "fspk_msgs/msg/Frame",
    "done": "fspk_msgs/msg/Done",
    "roster": "fspk_msgs/msg/Roster",
    "checkpoint": "fspk_msgs/msg/Checkpoint",  # policy hold only; not recorded
    "events": "fspk_msgs/msg/Event",
    "constants": "fspk_msgs/msg/AircraftConstants",
    "run_config": "std_msgs/msg/String",        # JSON: how the run was made (fspk replay)
    "run_result": "std_msgs/msg/String",        # JSON: how it ended (fspk report)
    "clock/beacon": "fspk_msgs/msg/ClockBeacon",  # one graph a namespace; not recorded
    # sections (DESIGN §2 table)
    "airframe/state": "fspk_msgs/msg/AirframeState",
    "airframe/forces": "fspk_msgs/msg/AirframeForces",
    "airframe/air": "fspk_msgs/msg/AirData",
    "airframe/trim": "fspk_msgs/msg/TrimValues",
    "cockpit/controls": "fspk_msgs/msg/CockpitOutputs",
    "cockpit/flags": "fspk_msgs/msg/Flags",
    "engine/outputs": "fspk_msgs/msg/EngineOutputs",
    "gear/loads": "fspk_msgs/msg/GearLoads",
    "aero/coefficients": "fspk_msgs/msg/AeroCoefficients",
    "instruments/signals": "fspk_msgs/msg/Instruments",
    "instruments/imu": "sensor_msgs/msg/Imu",
    "visual/eyepoint": "fspk_msgs/msg/Visual",
    # inputs from outside the sections
    "cockpit/pilot": "fspk_msgs/msg/PilotInputs",
    "cockpit/joy": "sensor_msgs/msg/Joy",
    "autopilot/scas": "fspk_msgs/msg/AutopilotCommand",
    "autopilot/dcs": "fspk_msgs/msg/AutopilotCommand",
    "aero/user_terms": "fspk_msgs/msg/AeroUserTerms",
    # the ecosystem's view (fspk_ros, docs/visualise.md)
    "odom": "nav_msgs/msg/Odometry",
    "fix": "sensor_msgs/msg/NavSatFix",
    "joint_states": "sensor_msgs/msg/JointState",
    "robot_description": "std_msgs/msg/String",
}

# Absolute topics that are not under the aircraft namespace.
GLOBAL_TOPICS = {"/clock": "rosgraph_msgs/msg/Clock",
                 "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
                 "/tf": "tf2_msgs/msg/TFMessage", "/tf_static": "tf2_msgs/msg/TFMessage"}


def topic_type(topic: str) -> str:
    """The message type of a graph topic (relative) or a global one (absolute)."""
    return GLOBAL_TOPICS[topic] if topic.startswith("/") else TOPICS[topic]


# Frames (REP 103/105, docs/visualise.md), each but `map` prefixed with the aircraft's
# namespace ("fspk/base_link"): `map` the shared ENU world; `runway_ned` the report's earth
# axes (x along the centre line from the threshold, y to its right, z down: the "north" of
# this NED frame is the runway heading); `odom` ENU, at map (a simulation knows its position
# exactly: no drift); `base_link` the body in FLU; `base_link_frd` the report's body axes
# (x forward, y right, z down); the aircraft's fixed points under base_link_frd.
WORLD_FRAME = "map"
BODY_TOPICS = ("airframe/state", "airframe/forces", "airframe/air", "airframe/trim",
               "cockpit/controls", "cockpit/flags", "cockpit/pilot", "engine/outputs",
               "gear/loads", "aero/coefficients", "aero/user_terms", "instruments/signals",
               "instruments/imu", "autopilot/scas", "autopilot/dcs")


def scoped(namespace: str, name: str) -> str:
    """A name in the aircraft's namespace without the leading slash ("fspk/base_link"):
    frames, and the status names on the global /diagnostics."""
    prefix = namespace.strip("/")
    return f"{prefix}/{name}" if prefix else name


def frame_id(namespace: str, frame: str) -> str:
    """A frame's name in the aircraft's namespace (`map` is everyone's)."""
    return frame if frame == WORLD_FRAME else scoped(namespace, frame)


def topic_frame(namespace: str, topic: str) -> str:
    """header.frame_id of a topic's messages: the body axes for the sections' variables
    (most are in body axes; earth positions in them are in runway_ned, as the fields say),
    the earth axes for the rest (protocol, events, eye point)."""
    return frame_id(namespace, "base_link_frd" if topic in BODY_TOPICS else "runway_ned")


# The QoS profiles of the graph (docs/plug-in-contract.md): name -> (depth, durability), all
# RELIABLE and KEEP_LAST. rclpy's profiles (runtime/ros.py) and the bag's offered QoS
# (recording/bag.py) are both made from this table.
PROFILES = {
    "data": (16, "transient_local"),       # per-frame topics
    "protocol": (256, "transient_local"),  # frame, done, checkpoint
    "latched": (1, "transient_local"),     # roster, constants, /tf_static
    "events": (1000, "transient_local"),
    "volatile": (64, "volatile"),          # /clock, /diagnostics, /tf
    # a reader of /tf_static: every graph on the domain latches its own message there (one
    # each, depth 1), so a depth-1 reader keeps only one of them -- tf2's listener reads
    # /tf_static at depth 100 for the same reason
    "static_listener": (100, "transient_local"),
}
_PROFILE_OF = {"frame": "protocol", "done": "protocol", "checkpoint": "protocol",
               "roster": "latched", "constants": "latched", "events": "events",
               "run_config": "latched", "run_result": "latched", "clock/beacon": "latched",
               "robot_description": "latched"}


def profile_of(topic: str) -> str:
    """The profile a topic (relative, or absolute for the global ones) is published with."""
    if topic == "/tf_static":
        return "latched"
    if topic.startswith("/"):
        return "volatile"
    return _PROFILE_OF.get(topic, "data")


def reader_profile_of(topic: str) -> str:
    """The profile a topic is subscribed with: its publishers', except /tf_static's."""
    return "static_listener" if topic == "/tf_static" else profile_of(topic)


def clock_topic(namespace: str) -> str:
    """Where a graph publishes its simulated time: `/clock` for the default namespace, as
    ROS tools expect; an aircraft in a namespace of its own has `<ns>/clock`, and its
    nodes' `/clock` is remapped to it (one clock per graph, docs/frame-protocol.md)."""
    return "/clock" if namespace.rstrip("/") == DEFAULT_NAMESPACE else full(namespace, "clock")


def full(namespace: str, topic: str) -> str:
    if topic.startswith("/"):
        return topic
    return f"{namespace.rstrip('/')}/{topic}"
