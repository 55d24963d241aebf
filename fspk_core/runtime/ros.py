"""ROS 2 plumbing shared by every node: QoS, type lookup, isolation, the spin loop."""
from __future__ import annotations

import importlib
import itertools
import os
import random

from rclpy.clock import ClockType
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy)
from rclpy.time import Time

from fspk_core.contract.topics import PROFILES, clock_topic

def _profile(name: str) -> QoSProfile:
    depth, durability = PROFILES[name]
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL
                      if durability == "transient_local" else DurabilityPolicy.VOLATILE)


# Frame data: reliable and transient-local, so a message published before a subscriber
# matched is still delivered to it (start-up races, DESIGN §2). Depth covers the pipelining
# window with room to spare; protocol readers keep more, since one keyless topic may have
# several writers (done).
DATA_QOS = _profile("data")
PROTOCOL_QOS = _profile("protocol")
LATCHED_QOS = _profile("latched")
EVENT_QOS = _profile("events")
VOLATILE_QOS = _profile("volatile")
QOS = {name: _profile(name) for name in PROFILES}


def node_options(namespace: str) -> dict:
    """Keyword arguments of every fspk node: named inside the aircraft's namespace, on
    simulated time (use_sim_time, following its own graph's clock topic)."""
    from rclpy.parameter import Parameter
    clock = clock_topic(namespace)
    return {"namespace": namespace,
            "parameter_overrides": [Parameter("use_sim_time", Parameter.Type.BOOL, True)],
            "cli_args": [] if clock == "/clock" else ["--ros-args", "-r", f"/clock:={clock}"]}


def clock_from_frames(node):
    """A node that holds the simulated time itself (a participant from its frame ticks, the
    clock node from what it publishes, the recorder from the frame it writes) keeps its ROS
    clock on it by `set_sim_time`, instead of the /clock subscription use_sim_time gives every
    node: that subscription is a delivery and a Python callback per frame in every process
    (22.5 -> 20.7 ms of CPU a frame without it, docs/performance.md). use_sim_time stays true and
    settable (false: wall time); rclpy has no public way to keep the parameter and drop the
    subscription, hence its time source's detach_node (the clocks stay attached to it)."""
    node._time_source.detach_node()


def set_sim_time(node, t_ns: int):
    """The node's ROS clock at simulated time t_ns (when use_sim_time is true)."""
    node.get_clock().set_ros_time_override(Time(nanoseconds=int(t_ns),
                                                clock_type=ClockType.ROS_TIME))


def stamp(header, t_ns: int, frame_id: str):
    """A std_msgs/Header at simulated time t_ns in a named frame (every stamp of the graph)."""
    header.stamp.sec, header.stamp.nanosec = divmod(int(t_ns), 1_000_000_000)
    header.frame_id = frame_id


def wall_timer(node, period_s: float, callback):
    """A timer on wall time: the nodes' own clocks follow /clock, which stands still before
    the first frame and in HOLD, while start-up, deadlines and pacing must not."""
    from rclpy.clock import Clock, ClockType
    return node.create_timer(period_s, callback, clock=Clock(clock_type=ClockType.STEADY_TIME))


def msg_class(type_name: str):
    """'fspk_msgs/msg/Frame' -> the rosidl class."""
    pkg, kind, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


_DOMAINS = itertools.count(random.SystemRandom().randint(0, 71))
# ROS 2 recommends 0-101 on Linux (higher domains' ports reach the ephemeral range); 0-29
# are left to users' own choices, the rest are fspk's private ones
PRIVATE_DOMAINS = (30, 101)   # FSPK_PRIVATE_DOMAINS=LO-HI narrows it (parallel test workers)


def private_domain() -> int:
    """A ROS_DOMAIN_ID of its own for an isolated run: the next of 30..101 in turn (from a
    random start), away from the default 0, so no two of 72 runs in one process share a
    domain. Another user's isolated run may draw the same one: its clock's beacon then
    refuses this run, which draws again (runtime/launcher.py). Processes that isolate runs
    side by side give each its own part of the range."""
    lo, hi = PRIVATE_DOMAINS
    if os.environ.get("FSPK_PRIVATE_DOMAINS"):
        lo, hi = (int(v) for v in os.environ["FSPK_PRIVATE_DOMAINS"].split("-"))
    return lo + next(_DOMAINS) % (hi - lo + 1)


def prepare_environment(isolated: bool, env: dict | None = None) -> dict:
    """DESIGN §8: a run uses the environment's ROS_DOMAIN_ID (ROS's default 0 when unset),
    an isolated one a private domain; either stays on localhost unless the user chose a
    discovery range or static peers."""
    env = os.environ if env is None else env
    if isolated:
        env["ROS_DOMAIN_ID"] = str(private_domain())
    if not env.get("ROS_AUTOMATIC_DISCOVERY_RANGE") and not env.get("ROS_STATIC_PEERS"):
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    return env


def domain_id(env: dict | None = None) -> int:
    """The domain a node started now joins."""
    env = os.environ if env is None else env
    return int(env.get("ROS_DOMAIN_ID") or 0)


def make_executor(context=None):
    """EventsExecutor (fastest here, notes/rclpy-performance.md); only ever driven by
    spin_once, since its spin() hangs in this build."""
    from rclpy.experimental import EventsExecutor
    return EventsExecutor(context=context)


def spin_until(executor, done, future=None, timeout_sec: float = 0.1):
    """Spin until done() is true. spin_until_future_complete serves many callbacks per
    call (spin_once serves one: ~50 us of overhead each); the timeout bounds how late
    done() is noticed when nothing completes the future."""
    from rclpy.task import Future
    future = future or Future()
    while not done() and not future.done():
        executor.spin_until_future_complete(future, timeout_sec=timeout_sec)
