"""The cockpit node (options: flags, the initial flag values)."""
from fspk_core.runtime.section import section_kind

from .model import CockpitModel
from .switch import FlagSet


def _build(constants, options):
    return CockpitModel(constants, flags=FlagSet.load(overrides=options.get("flags")))


make_node, participant_spec = section_kind(CockpitModel, _build)
