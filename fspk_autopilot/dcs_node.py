"""The DCS plug-in node (autopilot/dcs)."""
from .laws import DcsModel
from .nodes import law_kind

make_node, participant_spec = law_kind(DcsModel)
