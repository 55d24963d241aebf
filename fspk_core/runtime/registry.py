"""Node kinds the launcher can start, by name, and the module that makes each.

Each module has make_node(namespace, participant, options, context) -> Node and
participant_spec(participant, options) -> ParticipantSpec (for the start-up DAG check).
"""
from __future__ import annotations

import importlib
import importlib.util

KINDS = {
    "constants": "fspk_airframe.constants_node",
    "airframe": "fspk_airframe.node",
    "gear": "fspk_gear.node",
    "aero": "fspk_aero.node",
    "engine": "fspk_engine.node",
    "cockpit": "fspk_cockpit.node",
    "instruments": "fspk_instruments.node",
    "visual": "fspk_visual.node",
    "scas": "fspk_autopilot.scas_node",
    "dcs": "fspk_autopilot.dcs_node",
    "pilot": "fspk_autopilot.pilot_node",
    "relay": "fspk_core.runtime.relay",
    "joystick": "fspk_cockpit.joystick_node",
}

# The seven sections of the report in the order of Table 3.2.
SECTIONS = ("airframe", "cockpit", "engine", "gear", "aero", "instruments", "visual")


def _module_name(kind: str) -> str:
    if kind not in KINDS:
        raise KeyError(f"unknown node kind {kind!r} (known: {', '.join(sorted(KINDS))})")
    return KINDS[kind]


def available(kind: str) -> bool:
    try:
        return importlib.util.find_spec(_module_name(kind)) is not None
    except ModuleNotFoundError:
        return False


def factory(kind: str):
    return importlib.import_module(_module_name(kind)).make_node


def participant_spec(kind: str, participant: str, options: dict):
    return importlib.import_module(_module_name(kind)).participant_spec(participant, options)
