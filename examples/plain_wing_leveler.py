"""A wing leveler written with rclpy and fspk_msgs only: no fspk import.

It follows docs/plug-in-contract.md: join the clock's roster, compute frame k once it holds
the tick of frame k and the state stamped k, publish the command stamped k, report Done k,
and exit when the clock announces the end of the run. Run it beside a run that expects it:

    fspk run examples/level_pulse.yaml --expect plain_leveler     # shell 1
    python examples/plain_wing_leveler.py                          # shell 2
"""
import math
import sys

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from fspk_msgs.msg import AirframeState, AutopilotCommand, Done, Frame, Roster
from fspk_msgs.srv import JoinRoster

NAMESPACE = "/fspk"
PARTICIPANT = "plain_leveler"


def qos(depth):
    # reliable and transient local: what the graph's readers ask for; a message published
    # before a reader matched still reaches it
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


class PlainWingLeveler(Node):
    def __init__(self, k_phi=6.0, k_p=3.0):
        super().__init__(PARTICIPANT)
        self.k_phi, self.k_p = k_phi, k_p
        self.ticks, self.states = {}, {}          # by frame
        self.next_k = None                        # the first frame, from the join reply
        self.roster_version = 0
        self.run = None                           # the run's identity, from its roster
        self.ended = None
        self.cmd_pub = self.create_publisher(AutopilotCommand, f"{NAMESPACE}/autopilot/scas",
                                             qos(16))
        self.done_pub = self.create_publisher(Done, f"{NAMESPACE}/done", qos(256))
        self.create_subscription(Frame, f"{NAMESPACE}/frame", self.on_frame, qos(256))
        self.create_subscription(AirframeState, f"{NAMESPACE}/airframe/state", self.on_state,
                                 qos(16))
        self.create_subscription(Roster, f"{NAMESPACE}/roster", self.on_roster, qos(1))
        self.join = self.create_client(JoinRoster, f"{NAMESPACE}/clock/join")
        self.get_logger().info("waiting for the clock")
        self.join.wait_for_service()
        request = JoinRoster.Request(participant=PARTICIPANT, join=True,
                                     provides=["autopilot/scas"])
        self.join.call_async(request).add_done_callback(self.on_joined)

    def on_joined(self, future):
        reply = future.result()
        if not reply.ok:
            self.ended = f"join refused: {reply.message}"
            return
        self.next_k = reply.frame
        self.get_logger().info(reply.message)
        self.step()

    def on_roster(self, msg):
        if self.run is None and not msg.end:
            self.run = msg.run
        if msg.run != self.run:                   # another run's (never use it)
            return
        self.roster_version = max(self.roster_version, msg.version)
        if msg.end:
            self.ended = msg.reason
        self.step()

    def on_frame(self, msg):
        if msg.run != self.run:                   # not (yet) known to be our run's
            return
        if self.next_k is None or msg.frame >= self.next_k:   # (older ones: before we joined)
            self.ticks[msg.frame] = msg
        self.step()

    def on_state(self, msg):
        if msg.run != self.run:                   # another run's state
            return
        if self.next_k is None or msg.frame >= self.next_k:
            self.states[msg.frame] = msg
        self.step()

    def step(self):
        # Frame k: its tick, the state stamped k (lag 0), and the roster the tick names.
        while (self.next_k is not None and self.next_k in self.ticks
               and self.next_k in self.states
               and self.ticks[self.next_k].roster_version <= self.roster_version):
            k = self.next_k
            tick, state = self.ticks.pop(k), self.states.pop(k)
            cmd = AutopilotCommand()
            cmd.header.stamp = tick.header.stamp      # simulated time t_k
            cmd.frame, cmd.run = k, tick.run          # this frame of this run
            # wheel [deg], > 0 rolls right: oppose the bank and the roll rate
            cmd.wheel_deg = -math.degrees(self.k_phi * state.phi + self.k_p * state.p)
            self.cmd_pub.publish(cmd)
            self.done_pub.publish(Done(frame=k, participant=PARTICIPANT, run=tick.run))
            self.next_k = k + 1


def main():
    rclpy.init()
    node = PlainWingLeveler()
    while rclpy.ok() and node.ended is None:
        rclpy.spin_once(node, timeout_sec=0.1)
    node.get_logger().info(f"the run ended: {node.ended}")
    refused = node.ended.startswith("join refused")
    node.destroy_node()
    rclpy.shutdown()
    return 1 if refused else 0


if __name__ == "__main__":
    sys.exit(main())
