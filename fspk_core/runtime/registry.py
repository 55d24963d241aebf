"""Node kinds by name: the one resolver of `fspk run`, `fspk node`, the launcher and the test
kit. A kind is a section or tool node of fspk (`SECTION_KINDS`: its module has
make_node(namespace, participant, options, context) -> Node and participant_spec(participant,
options)), or a plug-in (fspk_core.assembly.plugins: a SectionModel subclass by name, entry
point or import path), whose node is the section runtime around its model.
"""
from __future__ import annotations

import importlib
import importlib.util

from fspk_core.runtime.section import model_node


SECTION_KINDS = {
    "constants": "fspk_airframe.constants_node",
    "airframe": "fspk_airframe.node",
    "gear": "fspk_gear.node",
    "aero": "fspk_aero.node",
    "engine": "fspk_engine.node",
    "cockpit": "fspk_cockpit.node",
    "instruments": "fspk_instruments.node",
    "visual": "fspk_visual.node",
    "ros": "fspk_ros.node",
    "relay": "fspk_core.runtime.relay",
    "joystick": "fspk_cockpit.joystick_node",
}


def is_plugin(kind: str) -> bool:
    return kind not in SECTION_KINDS


def _node_module(kind: str):
    return importlib.import_module(SECTION_KINDS[kind])


def available(kind: str) -> bool:
    if is_plugin(kind):
        return True
    try:
        return importlib.util.find_spec(SECTION_KINDS[kind]) is not None
    except ModuleNotFoundError:
        return False


def factory(kind: str):
    """make_node(namespace, participant, options, context) -> Node of the kind."""
    if is_plugin(kind):
        return model_node(kind)[0]
    return _node_module(kind).make_node


def participant_spec(kind: str, participant: str, options: dict):
    if is_plugin(kind):
        return model_node(kind)[1](participant, options)
    return _node_module(kind).participant_spec(participant, options)
