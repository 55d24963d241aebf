"""What a section model and the runtime agree on: the SectionModel interface (model.py) and the
frame protocol's rules — inputs with lags, participants, the input gate (protocol.py). Pure
Python: section models may import this, and nothing here imports ROS.

The public import for a control law of the user's own:
`from fspk_core.contract import InputSpec, SectionModel`.
"""
from fspk_core.contract.model import CommandError, FrameInfo, SectionModel, ServiceSpec
from fspk_core.contract.protocol import InputSpec, ParticipantSpec

__all__ = ["CommandError", "FrameInfo", "InputSpec", "ParticipantSpec", "SectionModel",
           "ServiceSpec"]
