"""The cockpit node (options: flags, the initial flag values)."""
from fspk_core.runtime.section import model_node

make_node, participant_spec = model_node("cockpit")
