"""Unit tests of the airframe's attitude at every angle (no ROS): a torque-free body turning
about a principal axis through the vertical and inverted, against the analytic rotation."""
import dataclasses

import numpy as np
import pytest

from fspk_airframe import tasks
from fspk_airframe.model import AirframeModel
from fspk_airframe.trim import InitialValues
from fspk_core.contract.model import SectionModel
from fspk_core.contract.protocol import MODE_RUN
from fspk_core.runtime.core import CoreLoop

from .helpers import QSTOL

pytestmark = pytest.mark.unit

RATE = 0.5          # rad/s: a full turn in 12.6 s


class _NoForces(SectionModel):
    """Zero aerodynamic coefficients, gear loads and thrust: only gravity acts."""
    name = "no_forces"
    outputs = ("aero/coefficients", "gear/loads", "engine/outputs")

    def step(self, frame, inputs):
        return {t: {} for t in self.outputs}


def _fly(axis: str, seconds: float):
    c = QSTOL
    if axis == "p":                 # the body x axis is principal only without I_xz
        c = dataclasses.replace(c, values=dict(c.values, IXZ=0.0))
    af = AirframeModel(c, InitialValues(tas_kt=150.0, h0_ft=20000.0))
    z = np.zeros(1)
    state = dict(u=z + 80.0, v=z.copy(), w=z.copy(), p=z.copy(), q=z.copy(), r=z.copy(),
                 phi=z.copy(), theta=z.copy(), psi=z.copy(), x_e=z.copy(), y_e=z.copy(),
                 z_e=z - 6000.0)
    state[axis] = z + RATE
    af.set_state(state)
    loop = CoreLoop([af, _NoForces()])
    out = []
    for _ in range(int(round(seconds / 0.02))):
        k = loop.frame(MODE_RUN)
        out.append(loop.get("airframe/state", k))
    return out


@pytest.mark.parametrize("axis", ["q", "p"])
def test_a_full_turn_through_vertical_and_inverted_stays_finite_and_exact(axis):
    """Pitch (a loop) and roll (a barrel without I_xz) at 0.5 rad/s for 14 s: the body
    passes 90 deg and 180 deg; every direction cosine matches the rotation R(RATE t) within
    1e-4, the Euler angles describe the same attitude, nothing is non-finite."""
    states = _fly(axis, 14.0)
    t = np.arange(len(states)) * 0.02
    assert all(np.isfinite(v).all() for s in states for v in s.values())
    a = RATE * t                    # frame k is the state at t = k dt
    ca, sa = np.cos(a), np.sin(a)
    got = {k: np.array([s[k][0] for s in states]) for k in ("l1", "l3", "m2", "m3", "n1",
                                                            "n2", "n3")}
    if axis == "q":                 # rotation about body y: theta = a
        want = {"l1": ca, "l3": sa, "m2": np.ones_like(a), "n1": -sa, "n3": ca}
    else:                           # rotation about body x: phi = a
        want = {"l1": np.ones_like(a), "m2": ca, "m3": -sa, "n2": sa, "n3": ca}
    for k, w in want.items():
        assert np.max(np.abs(got[k] - w)) < 1e-4, k
    assert a[-1] > 2 * np.pi        # more than a full turn: vertical and inverted passed
    for s in states:                # the reported angles are the same attitude
        d = tasks.direction_cosines(s["phi"], s["theta"], s["psi"], principal=False)
        for k in ("l1", "l2", "l3", "m1", "m2", "m3", "n1", "n2", "n3"):
            assert abs(d[k][0] - s[k][0]) < 1e-9, k


def test_the_quaternion_is_the_report_euler_angles_at_small_angles():
    """The same small manoeuvre through the quaternion and through EULER (4.2.1)-(4.2.3):
    they agree to the integration error."""
    from fspk_core.contract.model import FrameInfo
    c = QSTOL
    results = []
    for principal in (False, True):
        af = AirframeModel(c, InitialValues(tas_kt=150.0, h0_ft=20000.0))
        z = np.zeros(1)
        af.set_state(dict(u=z + 80.0, v=z.copy(), w=z.copy(), p=z + 0.05, q=z + 0.03,
                          r=z + 0.02, phi=z.copy(), theta=z.copy(), psi=z.copy(),
                          x_e=z.copy(), y_e=z.copy(), z_e=z - 6000.0))
        zero = {k: np.zeros(1) for k in ("c_l", "c_d", "c_m", "c_y", "c_roll", "c_n")}
        loads = {k: np.zeros(1) for k in ("x_g", "y_g", "z_g", "l_g", "m_g", "n_g")}
        thrust = {"x_t": np.zeros(1), "z_t": np.zeros(1)}
        for k in range(150):
            out = af.step(FrameInfo(k, k * 0.02, 0.02, mode=MODE_RUN, fixed_point=principal),
                          {"aero": zero, "gear": loads, "engine": thrust, "flags": None})
        results.append(out["airframe/state"])
    q, e = results
    for k in ("phi", "theta", "psi"):
        assert abs(q[k][0] - e[k][0]) < 1e-4, k
