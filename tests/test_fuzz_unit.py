"""Unit tests: the project's own fuzz suite (hypothesis). Malformed scenarios — any key of
the default one given any value — are refused with a ScenarioError naming the file, never
another exception; malformed command requests (what the services and scenario events carry)
are refused with a CommandError, never another exception, and what is accepted is within the
declared ranges. A fixed example count keeps it inside the suite's time budget."""
import copy
import math

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fspk_core.commands.run import validate
from fspk_core.commands.scenario import ScenarioError, load_scenario
from fspk_core.contract.model import CommandError
from fspk_core.data.aircraft import DataError

pytestmark = pytest.mark.unit

BASE = yaml.safe_load(open("config/scenarios/approach_engine_failure.yaml"))
FUZZ = settings(max_examples=200, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])

junk = st.one_of(
    st.none(), st.booleans(), st.integers(min_value=-2**70, max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
    st.lists(st.one_of(st.integers(-5, 5), st.floats(allow_nan=True), st.text(max_size=3)),
             max_size=5),
    st.dictionaries(st.text(max_size=6), st.one_of(st.integers(-3, 3), st.text(max_size=3),
                                                   st.floats(allow_nan=True)), max_size=3))


def _paths(node, prefix=()):
    """Every key path of the scenario document."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield prefix + (k,)
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield prefix + (i,)
            yield from _paths(v, prefix + (i,))


PATHS = sorted(_paths(BASE), key=str)


@FUZZ
@given(path=st.sampled_from(PATHS), value=junk)
def test_a_malformed_scenario_is_refused_naming_the_file(tmp_path_factory, path, value):
    doc = copy.deepcopy(BASE)
    node = doc
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    f = tmp_path_factory.mktemp("fuzz") / "s.yaml"
    f.write_text(yaml.safe_dump(doc))
    try:
        validate(load_scenario(f))
    except (ScenarioError, DataError) as e:
        assert str(e).startswith(str(f)) or str(f) in str(e), str(e)


def _models():
    from fspk_airframe.trim import InitialValues

    from fspk_core.assembly.sections import section_models
    from fspk_core.data.aircraft import load_constants
    initial = InitialValues(**BASE["initial"])
    return {m.name: m for m in section_models(load_constants("qstol"),
                                               {"airframe": {"initial": initial}})}


MODELS = _models()
REQUESTS = {"cockpit": ("pulse", "flags", "engage"), "airframe": ("wind", "trim"),
            "engine": ("engine_failure",)}
request_args = st.dictionaries(
    st.sampled_from(["kind", "amplitude", "width_s", "names", "values", "scas", "dcs",
                     "north_kt", "west_kt", "down_kt", "gust_kt", "sigma_u", "engine", "fail",
                     "tas_kt", "gamma_deg", "h0_ft", "flap_deg", "spoiler_deg", "x0_nm"]),
    st.one_of(st.integers(-2**64, 2**64), st.floats(allow_nan=True, allow_infinity=True),
              st.booleans(), st.text(max_size=4), st.lists(st.text(max_size=4), max_size=3)),
    max_size=6)


@FUZZ
@given(section=st.sampled_from(sorted(REQUESTS)), data=st.data())
def test_a_malformed_command_is_refused_with_a_reason(section, data):
    kind = data.draw(st.sampled_from(REQUESTS[section]))
    args = data.draw(request_args)
    model = MODELS[section]
    try:
        model.check_command(kind, args)
    except CommandError as e:
        assert str(e), "a refusal must say why"
        return
    # accepted: within what the command declares
    if kind == "pulse":
        assert math.isfinite(args["amplitude"]) and abs(args["amplitude"]) <= 100
        assert 0 < args["width_s"] <= 600
    if kind == "wind":
        assert all(math.isfinite(args.get(k, 0.0)) for k in ("north_kt", "west_kt", "down_kt",
                                                               "gust_kt", "sigma_u"))
