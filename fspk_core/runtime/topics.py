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
}

# Absolute topics that are not under the aircraft namespace.
GLOBAL_TOPICS = {"/clock": "rosgraph_msgs/msg/Clock",
                 "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray"}


def full(namespace: str, topic: str) -> str:
    if topic.startswith("/"):
        return topic
    return f"{namespace.rstrip('/')}/{topic}"
