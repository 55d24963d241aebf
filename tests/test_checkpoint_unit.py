"""Unit test (no ROS): a section model rebuilt from the aircraft data and given another's
`snapshot()` continues bit for bit — what policy hold's restart of a died process relies on."""
import copy

import numpy as np

from fspk_core.commands.batch import build
from fspk_core.runtime.core import MODE_INIT, MODE_RUN
from fspk_core.commands.scenario import load_scenario
import pytest

pytestmark = pytest.mark.unit

SCENARIO = "config/scenarios/approach_engine_failure.yaml"


def _frames(loop, mode, count):
    out = []
    for _ in range(count):
        k = loop.frame(mode)
        out.append({t: copy.deepcopy(h[s]) for t, h in loop.history.items() for s in h
                    if s == k or s == k - 1})
    return out


def test_every_model_continues_bit_for_bit_from_its_snapshot():
    scn = load_scenario(SCENARIO)
    a, _, _ = build(scn, 1)
    for _ in range(400):
        a.frame(MODE_INIT)
        if a.get("airframe/trim")["converged"][0]:
            break
    _frames(a, MODE_INIT, 2)
    _frames(a, MODE_RUN, 60)
    a.schedule(a.run_frame + 20, "engine", "engine_failure", {"engine": 4},
               run=True)
    b, _, _ = build(scn, 1)
    for name, model in a.by_name.items():
        b.by_name[name].restore(model.snapshot())
    for attr in ("history", "last", "k", "run_frame", "scheduled", "run_scheduled"):
        setattr(b, attr, copy.deepcopy(getattr(a, attr)))
    ra, rb = _frames(a, MODE_RUN, 80), _frames(b, MODE_RUN, 80)
    compared = 0
    for fa, fb in zip(ra, rb):
        assert fa.keys() == fb.keys()
        for topic in fa:
            for field, va in fa[topic].items():
                vb = fb[topic][field]
                if isinstance(va, np.ndarray):
                    assert va.tobytes() == vb.tobytes(), (topic, field)
                    compared += 1
                else:
                    assert va == vb, (topic, field)
    assert compared > 80 * 50
    assert a.get("engine/outputs")["failed_engine"][0] == 4          # the failure came after the copy


def test_state_leaves_out_the_aircraft_data():
    scn = load_scenario(SCENARIO)
    loop, _, _ = build(scn, 1)
    sizes = {name: len(m.snapshot()) for name, m in loop.by_name.items()}
    assert max(sizes.values()) < 50_000, sizes           # the aero tables alone are ~1 MB
