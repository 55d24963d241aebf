"""The instruments node (options: gyro_horizon)."""
from fspk_core.runtime.section import section_kind

from .model import InstrumentsModel, load_settings


def _build(constants, options):
    settings = load_settings()
    settings.update({k: v for k, v in options.items() if k in settings})
    return InstrumentsModel(constants, settings=settings)


make_node, participant_spec = section_kind(InstrumentsModel, _build)
