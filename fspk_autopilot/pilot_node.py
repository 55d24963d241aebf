"""The scripted-pilot plug-in node (cockpit/pilot)."""
from fspk_core.runtime.section import section_kind

from .pilot import PilotModel

make_node, participant_spec = section_kind(PilotModel, lambda c, o: PilotModel(c, **o))
