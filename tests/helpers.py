"""Shared set-ups for the tests: models of qstol in the in-process loop."""
import numpy as np

from fspk_airframe.trim import InitialValues
from fspk_core.data.aircraft import load_constants
from fspk_core.assembly.sections import section_models
from fspk_core.runtime.core import MODE_INIT, CoreLoop

QSTOL = load_constants("qstol")
APPROACH = InitialValues(tas_kt=78.0, gamma_deg=-6.0, x0_nm=-0.7, h0_ft=500.0, flap_deg=80.0)
CRUISE = InitialValues(tas_kt=140.0, gamma_deg=0.0, x0_nm=-10.0, h0_ft=3000.0, flap_deg=0.0)


def trimmed_loop(initial, flags=None, max_frames=2000, extra=(), wind=None):
    """The models trimmed through INIT frames (in a `wind`, if given)."""
    models = section_models(QSTOL, {"airframe": {"initial": initial, "wind": wind},
                                    "cockpit": {"flags": flags or {"MASTER": 0}}})
    loop = CoreLoop(models + list(extra))
    for _ in range(max_frames):
        loop.frame(MODE_INIT)
        if loop.get("airframe/trim")["converged"][0]:
            break
    loop.frame(MODE_INIT)
    loop.frame(MODE_INIT)
    return loop


def deg(x):
    return float(np.degrees(np.ravel(x)[0]))


def scas_cockpit(watcher):
    """The cockpit with the SCAS engaged, its neighbours scripted (the SCAS commanding 0.01
    rad of elevator), beside `watcher` (make(namespace, context) -> Node): a harness whose
    cockpit/controls show whether anything but the scripted SCAS moved the elevator. Paced
    at twice real time, so that the watcher's node is discovered while it flies."""
    from fspk_core.testing.harness import ClockConfig, Harness, NodeSpec, Script
    h = Harness(NodeSpec("cockpit", "cockpit", {"flags": {"MASTER": 0, "SCAS": 1}}),
                constants="qstol", watchers=[watcher], scripts=[
                    Script("airframe/air", lambda k, seen: {"eas": 40.0}),
                    Script("airframe/trim", lambda k, seen: {"throttle_pct": 50.0}),
                    Script("autopilot/scas", lambda k, seen: {"elevator": 0.01})])
    h.clock = ClockConfig(dt=0.02, rate=2.0)
    return h
