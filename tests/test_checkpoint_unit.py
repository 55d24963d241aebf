"""Unit test (no ROS): a section model rebuilt from the aircraft data and given another's
`snapshot()` continues bit for bit — what policy hold's restart of a died process relies on."""
import copy
import pickle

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
    a, _ = build(scn, 1)
    for _ in range(400):
        a.frame(MODE_INIT)
        if a.get("airframe/trim")["converged"][0]:
            break
    _frames(a, MODE_INIT, 2)
    _frames(a, MODE_RUN, 60)
    a.schedule(a.run_frame + 20, "engine", "engine_failure", {"engine": 4},
               run=True)
    b, _ = build(scn, 1)
    for name, model in a.by_name.items():
        b.by_name[name].restore(model.snapshot())
    for attr in ("history", "last", "k", "run_frame", "commands"):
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
    loop, _ = build(scn, 1)
    sizes = {name: len(m.snapshot()) for name, m in loop.by_name.items()}
    assert max(sizes.values()) < 50_000, sizes           # the aero tables alone are ~1 MB


def test_a_cache_is_not_state_where_the_state_is_declared():
    """A declared model's snapshot keeps exactly its state_attrs: an attribute added later
    (a cache, a table) is left out; every declared name is an attribute of the model."""
    scn = load_scenario(SCENARIO)
    loop, _ = build(scn, 1)
    for name, model in loop.by_name.items():
        assert model.state_attrs is not None, f"{name}: state not declared"
        assert set(model.state_attrs) <= set(vars(model)), name
        before = pickle.loads(model.snapshot())
        model._cache = np.zeros(1000)
        assert pickle.loads(model.snapshot()).keys() == before.keys() == set(model.state_attrs)


def test_an_undeclared_plugin_keeps_every_attribute_but_the_static_ones():
    from fspk_core.contract.model import SectionModel

    class Old(SectionModel):             # a plug-in written before state was declared
        name = "old"

        def __init__(self):
            self.c, self.gain, self.x = "data", 2.0, np.zeros(1)

        def step(self, frame, inputs):
            return {}
    m = Old()
    assert m.warnings == [] and m.events == []      # part of every model (the contract)
    assert set(pickle.loads(m.snapshot())) == {"gain", "x"}


def test_the_options_a_run_may_change_are_in_the_checkpoint():
    """A shipped plug-in's tunable options survive a restart (policy hold): they are
    state."""
    scn = load_scenario(SCENARIO)
    loop, _ = build(scn, 1)
    from fspk_core.assembly.plugins import plugin_options
    for name in ("pilot", "scas", "dcs"):
        model = loop.by_name[name]
        tunable = model.tunable_options(plugin_options(type(model)))
        held = set(pickle.loads(model.snapshot()))
        if name == "dcs":                   # its every option, in its one table
            assert tunable == set(model.g) == set(model.OPTIONS) and "g" in held
        else:
            assert tunable and tunable <= held, name
