"""What the node server (fspk_core.runtime.node_server) imports once for every node process it
forks: numpy, rclpy and the nodes of fspk's sections and plug-ins. Nothing here initialises
rclpy (no context, no DDS participant)."""
import importlib

import numpy  # noqa: F401
import rclpy.executors  # noqa: F401
import rclpy.experimental  # noqa: F401
import rclpy.node  # noqa: F401

from fspk_core.runtime import node_main  # noqa: F401
from fspk_core.assembly.plugins import PLUGINS
from fspk_core.runtime.registry import SECTION_KINDS

for _module in (*SECTION_KINDS.values(), *(p.split(":")[0] for p in PLUGINS.values())):
    importlib.import_module(_module)
