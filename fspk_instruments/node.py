"""The instruments node (options: the instruments' settings, config/instruments.yaml)."""
from fspk_core.runtime.section import model_node

make_node, participant_spec = model_node("instruments")
