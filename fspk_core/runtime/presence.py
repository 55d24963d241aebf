"""A run's claim on its namespace over DDS: the beacon of fspk_core.contract.presence.

The launcher makes this node before anything else of the run exists, listens, and starts the
run only if `settle` finds no rival; afterwards the node keeps beaconing ("running", with
the clock's frame) for the runs that come later, and names once any other clock it hears.
"""
from __future__ import annotations

import os
import socket
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node

from fspk_core.contract.presence import (BEACON_PERIOD_S, CLAIMING, LISTEN_S,
                                         MAX_LISTEN_S, RUN_ID_ENV,
                                         REFUSED, RUNNING, Claim, RunRefused, live_claims,
                                         refusal, rival)
from fspk_core.runtime import ros
from fspk_core.runtime.cdr import CodecError, run_of
from fspk_core.contract.topics import full, scoped

BEACON_TOPIC = "clock/beacon"


class PresenceNode(Node):
    def __init__(self, run_id: int, namespace: str, scenario: str = "", context=None):
        super().__init__("clock_beacon", context=context, namespace=namespace)
        from fspk_msgs.msg import ClockBeacon
        self.ns = namespace
        self.mine = Claim(run=run_id, state=CLAIMING, claimed_unix_s=time.time(),
                          host=socket.gethostname(), pid=os.getpid(), scenario=scenario)
        self.heard: dict[int, tuple[float, Claim]] = {}   # run -> (when heard, its claim)
        self.named: set[int] = set()          # other runs already reported while flying
        self.clock = None                     # the run's ClockNode once it flies
        self._cls = ClockBeacon
        topic = self._topic = full(namespace, BEACON_TOPIC)
        self._pub = self.create_publisher(ClockBeacon, topic, ros.LATCHED_QOS)
        self.create_subscription(ClockBeacon, topic, self._on_beacon, ros.LATCHED_QOS)
        self._diag = self.create_publisher(DiagnosticArray, "/diagnostics", ros.VOLATILE_QOS)
        self._beacon()
        ros.wall_timer(self, BEACON_PERIOD_S, self._beacon)

    def _beacon(self):
        msg = self._cls()
        now = time.time()
        msg.header.stamp.sec, msg.header.stamp.nanosec = int(now), int(now % 1 * 1e9)
        c = self.mine
        msg.run, msg.state, msg.claimed_unix_s = c.run, c.state, c.claimed_unix_s
        msg.host, msg.pid, msg.scenario = c.host, c.pid, c.scenario
        if self.clock is not None:
            msg.frame, msg.t = int(self.clock.next_k), self.clock.next_t
        self._pub.publish(msg)

    def _on_beacon(self, msg):
        if msg.run == self.mine.run:
            return
        claim = Claim(run=int(msg.run), state=msg.state, claimed_unix_s=msg.claimed_unix_s,
                      host=msg.host, pid=int(msg.pid), scenario=msg.scenario,
                      frame=int(msg.frame), t=float(msg.t))
        self.heard[claim.run] = (time.monotonic(), claim)
        if self._give_way():
            return
        if RUNNING == self.mine.state == claim.state and claim.run not in self.named:
            # Past the check, another flying clock can only be one that skipped it (or one
            # whose discovery took longer than the listen): its messages are ignored here, by
            # run. (One still claiming is refused by this run's beacon.)
            self.named.add(claim.run)
            text = (f"another clock on {self.ns}: run {claim.run:08x} {claim.scenario}, host "
                    f"{claim.host} pid {claim.pid}; its frames, rosters and inputs are "
                    f"ignored by this run")
            self.get_logger().warning(text)
            arr = DiagnosticArray()
            st = DiagnosticStatus(level=DiagnosticStatus.WARN, name=scoped(self.ns, "clock"),
                                  message=text, hardware_id="fspk")
            st.values = [KeyValue(key="foreign_run", value=f"{claim.run:08x}")]
            arr.status = [st]
            self._diag.publish(arr)

    def attach(self, clock, hold_s: float):
        """The run's clock, once it exists: its frame goes in the beacon, its first frame
        waits until the claim has stood `hold_s`, and a clock heard before that frame still
        makes this run give way."""
        self.clock = clock
        clock.may_start = lambda: time.monotonic() - self.claimed_at >= hold_s
        self._give_way()

    def _give_way(self) -> bool:
        """A clock that precedes this one, heard only after the claim (discovery slower than
        the listen) but before this run's first frame: the run ends with nothing flown."""
        if self.mine.state != RUNNING or self.clock is None or self.clock.next_k != 0:
            return False
        other = rival(self.mine, live_claims(self.heard.values(), time.monotonic()))
        if other is not None:
            self.clock.refuse(refusal(self.ns, ros.domain_id(), other, time.time()))
        return other is not None

    def settle(self, executor, listen_s: float = LISTEN_S):
        """Listen for `listen_s` and decide; raises RunRefused naming the rival, or marks
        this run's claim as running."""
        start = self.claimed_at = time.monotonic()

        def settled():
            now = time.monotonic() - start
            if now < listen_s:
                return False
            # beacon writers discovered (this run's included) whose beacon has not come yet
            unheard = self.count_publishers(self._topic) - 1 - len(self.heard)
            return unheard <= 0 or now >= MAX_LISTEN_S
        ros.spin_until(executor, settled, timeout_sec=0.05)
        # only the clocks still beaconing count: one that was refused (it says so) or killed
        # during the listen holds nothing
        other = rival(self.mine, live_claims(self.heard.values(), time.monotonic()))
        if other is not None:
            self.mine = Claim(**{**self.mine.__dict__, "state": REFUSED})
            self._beacon()
            executor.spin_once(timeout_sec=0.05)      # (its last word on the way)
            raise RunRefused(refusal(self.ns, ros.domain_id(), other, time.time()))
        self.mine = Claim(**{**self.mine.__dict__, "state": RUNNING})
        self._beacon()


class RunFilter:
    """A node's view of which run it belongs to: the launcher's (RUN_ID_ENV), or, for a node
    started by hand, the run of the first live roster it hears. Messages of another run are
    counted by run and named once in the node's log, and never used."""

    def __init__(self, node: Node, run: int | None = None):
        self.node = node
        env = os.environ.get(RUN_ID_ENV)
        self.run: int | None = run or (int(env) if env else None)
        self.foreign: dict[int, int] = {}
        self.unreadable: set[str] = set()
        self._diag = None

    def adopt(self, run: int) -> bool:
        """A roster of `run` arrived: whether it is this node's run (a node that has none
        yet takes it)."""
        if self.run is None and run:
            self.run = int(run)
        return self.mine(run, "roster")

    def mine_raw(self, raw: bytes, topic: str) -> bool:
        """`mine` of a serialized message; one too short or malformed to carry a run (an old
        copy of fspk_msgs in a user's workspace) is not, and is named once."""
        try:
            return self.mine(run_of(raw), topic)
        except CodecError as e:
            if topic not in self.unreadable:
                self.unreadable.add(topic)
                self.node.get_logger().warning(
                    f"{topic}: an unreadable message ({e}; a stale fspk_msgs?); ignored")
            return False

    def mine(self, run: int, topic: str, who: str = "") -> bool:
        if run == self.run and run:
            return True
        if self.run is None:        # not yet in a run: nothing is used, nothing is foreign
            return False
        first = run not in self.foreign
        self.foreign[run] = self.foreign.get(run, 0) + 1
        if first:
            whose = ("no run (0: its publisher does not copy the frame's run into it"
                     if not run else f"another run ({run:08x}")
            text = (f"{topic}: a message of {whose}{', ' + who if who else ''}) on this run's "
                    f"namespace ({self.run:08x}); it and any more like it are ignored")
            self.node.get_logger().warning(text)
            if self._diag is None:     # (made when first needed: most runs hear none)
                self._diag = self.node.create_publisher(DiagnosticArray, "/diagnostics",
                                                        ros.VOLATILE_QOS)
            st = DiagnosticStatus(level=DiagnosticStatus.WARN, message=text, hardware_id="fspk",
                                  name=scoped(self.node.get_namespace(), self.node.get_name()))
            st.values = [KeyValue(key="topic", value=topic),
                         KeyValue(key="foreign_run", value=f"{run:08x}")]
            self._diag.publish(DiagnosticArray(status=[st]))
        return False
