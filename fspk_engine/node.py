"""The engine node."""
from fspk_core.runtime.section import model_node

make_node, participant_spec = model_node("engine")
