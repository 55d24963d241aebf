"""ROS 2 plumbing shared by every node: QoS, type lookup, isolation, the spin loop."""
from __future__ import annotations

import importlib
import os
import random

from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy)

# Frame data: reliable and transient-local, so a message published before a subscriber
# matched is still delivered to it (start-up races, DESIGN §2). Depth covers the pipelining
# window with room to spare; readers keep more, since one keyless topic may have several
# writers (done).
DATA_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=16,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)
PROTOCOL_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=256,
                          reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL)
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
EVENT_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000,
                       reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.TRANSIENT_LOCAL)
VOLATILE_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=64,
                          reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)


def msg_class(type_name: str):
    """'fspk_msgs/msg/Frame' -> the rosidl class."""
    pkg, kind, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


def isolate_environment(env: dict | None = None) -> dict:
    """DESIGN §8: a run gets its own ROS_DOMAIN_ID unless the user set one, and stays on
    localhost unless the user chose a discovery range or static peers."""
    env = os.environ if env is None else env
    if not env.get("ROS_DOMAIN_ID"):
        # 0..101 and 215..232 are the domains whose ports stay below the ephemeral range.
        env["ROS_DOMAIN_ID"] = str(random.SystemRandom().randint(1, 101))
    if not env.get("ROS_AUTOMATIC_DISCOVERY_RANGE") and not env.get("ROS_STATIC_PEERS"):
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    return env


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
