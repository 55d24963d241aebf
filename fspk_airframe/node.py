"""The airframe-motion node: AirframeModel in the frame (options: initial, seeds)."""
from fspk_core.runtime.section import section_kind

from .model import AirframeModel
from .trim import initial_values
from .wind import SEEDS


def _build(constants, options):
    model = AirframeModel(constants, initial_values(options["initial"]),
                          seeds=tuple(options.get("seeds", SEEDS)))
    if options.get("wind"):
        model.apply_command("wind", options["wind"])
    return model


make_node, participant_spec = section_kind(AirframeModel, _build)
