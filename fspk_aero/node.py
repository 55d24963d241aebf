"""The aerodynamic-model node."""
from fspk_core.runtime.section import section_kind

from .model import AeroModel

make_node, participant_spec = section_kind(AeroModel, lambda c, options: AeroModel(c))
