"""The joystick node: the JoystickModel (joystick.py) fed by sensor_msgs/Joy on cockpit/joy."""
from __future__ import annotations

from sensor_msgs.msg import Joy

from fspk_core.assembly.sections import build
from fspk_core.contract.protocol import ParticipantSpec
from fspk_core.runtime import ros
from fspk_core.runtime.section import SectionNode
from fspk_core.contract.topics import full

from .joystick import JoystickModel


def make_node(namespace, participant, options, context):
    model = build("joystick", None, options)
    node = SectionNode(JoystickModel, namespace=namespace, model=model,
                       participant=participant, context=context)

    def on_joy(msg):
        model.latest = (list(msg.axes), list(msg.buttons))
    node.create_subscription(Joy, full(namespace, "cockpit/joy"), on_joy, ros.VOLATILE_QOS)
    return node


def participant_spec(participant, options):
    return ParticipantSpec(participant, (), JoystickModel.outputs)
