"""Unit tests: scenario keys that used to slip through are refused before anything starts,
naming file, key, value and what was expected (issue #22's list)."""
import copy
from pathlib import Path

import pytest
import yaml

from fspk_core.commands.run import validate
from fspk_core.commands.scenario import ScenarioError, load_scenario

pytestmark = pytest.mark.unit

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
    (lambda d: d["plugins"][0].__setitem__("kind", "my_scas"),
     "plugins[0].kind: unknown kind 'my_scas': not a shipped plug-in"),
    (lambda d: d["plugins"][0].__setitem__("kind", "no_such_module:Law"),
     "plugins[0].kind: kind 'no_such_module:Law': cannot import 'no_such_module'"),
    (lambda d: d["plugins"][0].__setitem__("kind", "fspk_autopilot.laws:Nope"),
     "module 'fspk_autopilot.laws' has no 'Nope'"),
    (lambda d: d["plugins"][0].__setitem__("kind", "fspk_core.paths:Path"),
     "Path is not a SectionModel subclass"),
    (lambda d: d["plugins"][0].__setitem__("name", "gear"),
     "plugins[0].name: 'gear' is taken (by the graph)"),
    (lambda d: d["plugins"][1].__setitem__("name", "scas"),
     "plugins[1].name: 'scas' is taken (by another entry)"),
    (lambda d: d.__setitem__("external", [{"name": "scas"}]),
     "external[0].name: 'scas' is taken"),
    (lambda d: d.__setitem__("external", [{"name": "law", "provides": ["my/topic"]}]),
     "external[0].provides: a list of the graph's topics"),
    (lambda d: d.__setitem__("external", [{"name": "law", "topics": []}]),
     "external[0]: a mapping of name and provides"),
])
def test_a_bad_key_is_refused_naming_it(tmp_path, edit, expected):
    doc = copy.deepcopy(BASE)
    edit(doc)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError) as e:
        validate(load_scenario(path))
    assert str(e.value).startswith(str(path)) and expected in str(e.value), str(e.value)


@pytest.mark.parametrize("path", sorted(Path("config/scenarios").glob("*.yaml")),
                         ids=lambda p: p.stem)
def test_the_shipped_scenarios_pass_every_check_of_their_keys(path):
    validate(load_scenario(path))


def test_a_plugin_by_import_path_and_by_entry_point(tmp_path, monkeypatch):
    """module:Class beside the scenario file, and a short name an installed package gives
    through the fspk.plugins entry-point group (a dist-info on the path, as pip makes it)."""
    import importlib

    from fspk_core.assembly import plugins as registry
    (tmp_path / "my_laws.py").write_text(
        "from fspk_autopilot.laws import ScasModel\n\n\nclass Mine(ScasModel):\n"
        "    name = 'mine'\n")
    dist = tmp_path / "my_laws-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: my-laws\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text("[fspk.plugins]\nmine = my_laws:Mine\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    doc = copy.deepcopy(BASE)
    doc["plugins"] = [{"kind": "my_laws:Mine", "options": {"k_q": 0.5}},
                      {"kind": "mine", "name": "again"}]
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    scn = load_scenario(path)
    validate(scn)
    assert [(p["kind"], p["name"]) for p in scn.plugins] == [("my_laws:Mine", "mine"),
                                                              ("mine", "again")]
    assert registry.plugin_class("mine") is registry.plugin_class("my_laws:Mine")
    assert str(tmp_path) in registry.child_pythonpath({})


def test_fspk_batch_flies_a_plugin_by_import_path(tmp_path):
    """The same scenario through the models (no ROS): the law levels the wings."""
    from fspk_core.commands.batch import run_batch
    scn = load_scenario("examples/level_pulse_plugin.yaml", duration_s=4.0)
    validate(scn)
    summary = run_batch(scn, 2, {}, tmp_path)
    assert summary["members_passing"] == 2, summary


def test_a_params_file_sets_plugin_options_and_refuses_what_it_cannot(tmp_path):
    from fspk_core.commands.params import apply_params_file
    scn = load_scenario("config/scenarios/approach_engine_failure.yaml")
    good = tmp_path / "good.yaml"
    good.write_text("/fspk/scas:\n  ros__parameters: {k_q: 0.8, use_sim_time: true}\n"
                    "dcs:\n  ros__parameters: {k_phi: 2.0}\n")
    apply_params_file(scn, good, "/fspk")
    options = {p["name"]: p["options"] for p in scn.plugins}
    assert options["scas"]["k_q"] == 0.8 and options["dcs"]["k_phi"] == 2.0
    for text, expected in [
            ("gear:\n  ros__parameters: {x: 1}\n", "a section's options are fixed"),
            ("ghost:\n  ros__parameters: {x: 1}\n", "no such node in this run"),
            ("scas:\n  ros__parameters: {k_q: fast}\n", "k_q: expected a finite number"),
            ("scas:\n  k_q: 1\n", "needs exactly ros__parameters")]:
        bad = tmp_path / "bad.yaml"
        bad.write_text(text)
        with pytest.raises(ScenarioError, match=expected):
            apply_params_file(load_scenario("config/scenarios/approach_engine_failure.yaml"),
                              bad, "/fspk")


def test_an_aircraft_folder_of_ones_own_beside_the_scenario(tmp_path):
    """`aircraft: ./my_qstol` is a folder beside the scenario file (any folder format that
    fspk check accepts), resolved before anything starts; a missing one is named."""
    import shutil

    from fspk_core.paths import CONFIG
    shutil.copytree(CONFIG / "aircraft" / "qstol", tmp_path / "my_qstol")
    doc = yaml.safe_load(open("config/scenarios/approach_engine_failure.yaml"))
    doc["aircraft"] = "./my_qstol"
    (tmp_path / "mine.yaml").write_text(yaml.safe_dump(doc))
    scn = load_scenario(tmp_path / "mine.yaml")
    assert scn.aircraft == str((tmp_path / "my_qstol").resolve())
    assert validate(scn)["WEIT"] > 0
    doc["aircraft"] = "./nowhere"
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError, match="bad.yaml: aircraft: no folder .*nowhere"):
        load_scenario(tmp_path / "bad.yaml")
