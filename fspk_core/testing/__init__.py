"""The test kit (docs/testing.md): one node in the lockstep frame against scripted neighbours.

The public import for users' tests is this package: `from fspk_core.testing import Harness,
NodeSpec, Script`.
"""
from fspk_core.runtime.launcher import NodeSpec
from fspk_core.testing.harness import Harness, Script, TestRunError

__all__ = ["Harness", "NodeSpec", "Script", "TestRunError"]
