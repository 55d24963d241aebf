"""The landing-gear node."""
from fspk_core.runtime.section import section_kind

from .model import GearModel

make_node, participant_spec = section_kind(
    GearModel, lambda c, options: GearModel(c, runway=options.get("runway")))
