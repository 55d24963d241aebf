"""The airframe-motion node (options: fspk_core.assembly.sections._airframe)."""
from fspk_core.runtime.section import model_node

make_node, participant_spec = model_node("airframe")
