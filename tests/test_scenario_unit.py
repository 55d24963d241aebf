"""Unit tests: scenario keys that used to slip through are refused before anything starts,
naming file, key, value and what was expected (issue #22's list)."""
import copy

import pytest
import yaml

from fspk_core.commands.run import validate
from fspk_core.commands.scenario import ScenarioError, load_scenario

BASE = yaml.safe_load(open("config/scenarios/approach_engine_failure.yaml"))


def _engine_9(d):
    d["events"][0] = {"t": 3, "engine_failure": {"engine": 9, "fail": True}}


@pytest.mark.parametrize("edit, expected", [
    (_engine_9, "engine_failure: engine must be 1..4, got 9"),
    (lambda d: d["checks"].append({"name": "x", "metric": "max_alpha_deg"}),
     "checks[10]: needs min, max or equals"),
    (lambda d: d["checks"].append({"metric": "max_alpha_deg", "min": 5, "max": 1}),
     "checks[10]: min 5 is above max 1"),
    (lambda d: d["checks"].append({"metric": "max_alpha_deg", "max": "high"}),
     "checks[10]: max: expected a finite number, got 'high'"),
    (lambda d: d.__setitem__("runway", {"length_m": -1, "half_width_m": 22.5}),
     "runway.length_m: expected a number in [1, 20000] m, got -1"),
    (lambda d: d.__setitem__("runway", {"length_m": 1500}),
     "runway: needs exactly length_m and half_width_m"),
    (lambda d: d["pilot"].__setitem__("brakes_after_touchdown_s", float("nan")),
     "pilot.brakes_after_touchdown_s: expected a finite number of seconds >= 0, got nan"),
    (lambda d: d["pilot"].__setitem__("hold_trim", "yes"),
     "pilot.hold_trim: expected true or false, got 'yes'"),
    (lambda d: d["pilot"].__setitem__("brakes", 1.0), "pilot.brakes: unknown option"),
    (lambda d: d["instruments"].__setitem__("glide_slope_x_m", "far"),
     "instruments.glide_slope_x_m: expected a finite number, got 'far'"),
    (lambda d: d["instruments"].__setitem__("tau", {"ball": 1.0}),
     "instruments.tau: not a setting a scenario may override"),
    (lambda d: d["plugins"][1]["options"].__setitem__("glide_slope_deg", "steep"),
     "plugins[1] (dcs).options.glide_slope_deg: expected a finite number, got 'steep'"),
    (lambda d: d["plugins"][0].__setitem__("options", {"k_q": float("inf")}),
     "plugins[0] (scas).options.k_q: expected a finite number, got inf"),
    (lambda d: d["plugins"][0].__setitem__("options", {"gain": 1.0}),
     "plugins[0] (scas).options.gain: unknown option"),
])
def test_a_bad_key_is_refused_naming_it(tmp_path, edit, expected):
    doc = copy.deepcopy(BASE)
    edit(doc)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError) as e:
        validate(load_scenario(path))
    assert str(e.value).startswith(str(path)) and expected in str(e.value), str(e.value)


@pytest.mark.parametrize("name", ["approach_engine_failure", "takeoff", "checkout_pulses"])
def test_the_shipped_scenarios_pass_every_check_of_their_keys(name):
    validate(load_scenario(f"config/scenarios/{name}.yaml"))
