"""A component test through the test kit: the engine node, real DDS, mocked neighbours."""
import numpy as np
import pytest

from fspk_core.runtime.launcher import NodeSpec
from fspk_core.testing import Harness, Script

pytestmark = pytest.mark.component


def test_engine_node_against_scripted_airframe_and_cockpit():
    # the cockpit's throttle steps from 20 % to 80 % at frame 10; the airframe is scripted
    h = Harness(NodeSpec("engine", "engine", {}), constants="qstol", scripts=[
        Script("airframe/state", lambda k, seen: {"z_e": -100.0}),
        Script("airframe/air", lambda k, seen: {"mach": 0.1, "qbar_s": 1.0e5}),
        Script("cockpit/controls",
               lambda k, seen: {"throttle_engine_pct": [20.0 if k < 10 else 80.0] * 4}),
        Script("airframe/forces", lambda k, seen: {"x_a": 0.0, "z_a": 0.0}, lagged=True),
    ])
    out = h.run(frames=10 + 76, init_frames=10)["engine/outputs"]
    assert [m.frame for m in out] == list(range(86))
    level = np.array([m.thrust_level[0] for m in out])
    # the lever spans idle (F:TIDL, 4.2 % at M 0.1) to full: 20 % and 80 % of its travel
    lo, hi = 0.042 + 0.958 * 0.2, 0.042 + 0.958 * 0.8
    assert level[9] == pytest.approx(lo)                        # INIT: level = demand
    assert level[10 + 75] == pytest.approx(lo + 0.632 * (hi - lo), abs=0.01)  # tau_up 1.5 s
