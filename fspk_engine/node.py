"""The engine node."""
from fspk_core.runtime.section import section_kind

from .model import EngineModel

make_node, participant_spec = section_kind(EngineModel, lambda c, options: EngineModel(c))
