"""The visual node."""
from fspk_core.runtime.section import section_kind

from .model import VisualModel

make_node, participant_spec = section_kind(VisualModel, lambda c, options: VisualModel(c))
