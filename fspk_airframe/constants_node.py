"""TASK AIRPLANE (§11) as a node: loads the aircraft's constants once and publishes them,
latched, for every section (options: aircraft, and the scenario's loading)."""
from __future__ import annotations

from rclpy.node import Node

from fspk_core.runtime import ros
from fspk_core.runtime.presence import RunFilter
from fspk_core.data.aircraft import load_constants
from fspk_core.contract.protocol import ParticipantSpec
from fspk_core.contract.topics import full, topic_frame


class ConstantsNode(Node):
    def __init__(self, aircraft: str, namespace: str = "/fspk", context=None,
                 loading: dict | None = None):
        super().__init__("constants", context=context, **ros.node_options(namespace))
        from fspk_msgs.msg import AircraftConstants
        c = load_constants(aircraft, loading)
        msg = AircraftConstants()
        msg.header.frame_id = topic_frame(namespace, "constants")
        msg.aircraft, msg.source = c.aircraft, c.source
        msg.names, msg.values = c.to_lists()
        self.msg = msg
        self.pub = self.create_publisher(AircraftConstants, full(namespace, "constants"),
                                         ros.LATCHED_QOS)
        # stamped with its run (a launched node knows it; one made by hand takes the run
        # of the first roster it hears)
        self.runs = RunFilter(self)
        if self.runs.run is None:
            from fspk_msgs.msg import Roster
            self.create_subscription(Roster, full(namespace, "roster"), self._on_roster,
                                     ros.LATCHED_QOS)
        else:
            self._publish()

    def _on_roster(self, msg):
        if self.msg.run == 0 and not msg.end and self.runs.adopt(msg.run):
            self._publish()

    def _publish(self):
        self.msg.run = self.runs.run
        self.pub.publish(self.msg)


def make_node(namespace, participant, options, context):
    return ConstantsNode(options["aircraft"], namespace, context, options.get("loading"))


def participant_spec(participant, options):
    return ParticipantSpec(participant, (), ())
