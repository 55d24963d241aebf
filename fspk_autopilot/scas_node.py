"""The SCAS plug-in node (autopilot/scas)."""
from .laws import ScasModel
from .nodes import law_kind

make_node, participant_spec = law_kind(ScasModel)
