"""Unit test (no ROS): one assembly of an aircraft and one frame scheduler.

- only fspk_core/assembly constructs the models of the sections and the shipped plug-ins, and
  the graph's nodes and the batch build the same models from a scenario;
- only contract/schedule.py decides a frame's mode (the clock and the batch ask it);
- options reach a model in one way, checked by name.
"""
from __future__ import annotations

import ast
import pickle

import pytest

from fspk_core.assembly.aircraft import participants
from fspk_core.assembly.plugins import PLUGINS, PluginError
from fspk_core.assembly.sections import IMPLEMENTATIONS, build
from fspk_core.commands.batch import build as batch_build
from fspk_core.commands.run import plan
from fspk_core.commands.scenario import load_scenario
from fspk_core.data.aircraft import load_constants
from .test_layering_unit import project_modules

pytestmark = pytest.mark.unit

SCENARIO = "config/scenarios/approach_engine_failure.yaml"
MODEL_CLASSES = {path.split(":")[1] for path in
                 [i.model for i in IMPLEMENTATIONS.values()] + list(PLUGINS.values())}
# the modules that fly frames of one mode by definition, not a run's schedule: the offline
# trim and the envelope (INIT frames), the linear models (a RUN frame from a trimmed state)
# and the benchmark of the models (their RUN frames timed apart from the trim); the frame's
# and the core loop's defaults; the scheduler itself and where the modes are defined
FIXED_MODE = {"fspk_core.commands.offline_trim", "fspk_core.commands.envelope",
              "fspk_core.commands.linear", "fspk_core.commands.bench",
              "fspk_core.contract.model", "fspk_core.runtime.core",
              "fspk_core.contract.schedule", "fspk_core.contract.protocol"}
MODES = {"MODE_INIT", "MODE_RUN", "MODE_HOLD"}


def constructions(source: str) -> list[str]:
    """Calls of a section or shipped plug-in model's class, and of build_plugin."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(
                f, ast.Attribute) else ""
            if name in MODEL_CLASSES or name == "build_plugin":
                found.append(f"line {node.lineno}: {name}(...)")
    return found


def mode_decisions(source: str) -> list[str]:
    """Uses of a mode constant that are not a comparison (nor its import)."""
    tree = ast.parse(source)
    compared = {id(n) for c in ast.walk(tree) if isinstance(c, ast.Compare)
                for n in ast.walk(c)}
    return [f"line {n.lineno}: {n.id}" for n in ast.walk(tree)
            if isinstance(n, ast.Name) and n.id in MODES and id(n) not in compared]


def test_only_the_assembly_constructs_section_models():
    found = []
    for module, path, _ in project_modules():
        if not module.startswith("fspk_core.assembly"):
            found += [f"{module} {where}" for where in constructions(path.read_text())]
    assert not found, "\n".join(found)


def test_the_construction_rule_catches_a_model_built_elsewhere():
    assert constructions("m = AeroModel(c)") == ["line 1: AeroModel(...)"]
    assert constructions("def f():\n    return laws.DcsModel(n=2)") == ["line 2: DcsModel(...)"]
    assert constructions("build_plugin(cls, {}, c)") == ["line 1: build_plugin(...)"]
    assert constructions("m = build('aero', c)\nx = AeroModel.name") == []


def test_only_the_scheduler_decides_a_frames_mode():
    found = []
    for module, path, _ in project_modules():
        if module not in FIXED_MODE:
            found += [f"{module} {where}" for where in mode_decisions(path.read_text())]
    assert not found, "\n".join(found)


def test_the_mode_rule_catches_a_mode_chosen_elsewhere():
    assert mode_decisions("mode = MODE_RUN") == ["line 1: MODE_RUN"]
    assert mode_decisions("loop.frame(MODE_INIT)") == ["line 1: MODE_INIT"]
    assert mode_decisions("from x import MODE_RUN\nif mode == MODE_RUN:\n    pass") == []
    assert mode_decisions("ok = frame.mode in (MODE_RUN, MODE_HOLD)") == []


def test_the_graphs_nodes_and_the_batch_build_the_same_models():
    """Every section the graph starts, built from its node's options, has the state the
    batch's member 0 has (only `strict` differs: a batch member's bad value is its own)."""
    scn = load_scenario(SCENARIO)
    c = load_constants(scn.aircraft, scn.loading)
    loop, _ = batch_build(scn, 1)
    nodes = {spec.participant: spec for spec in plan(scn)}
    compared = settings = 0
    for name, model in loop.by_name.items():
        options = {k: v for k, v in nodes[name].options.items() if k != "events"}
        graph = build(nodes[name].kind, c, options)
        assert graph.state_names() == model.state_names(), name
        assert pickle.dumps(graph.snapshot()) == pickle.dumps(model.snapshot()), name
        # and every setting besides the state (the instruments' settings, the runway, ...)
        for attr in sorted(set(vars(graph)) - {"strict", "c", "t", "at"}):
            try:
                mine = pickle.dumps(getattr(graph, attr))
            except (AttributeError, TypeError, pickle.PicklingError):
                continue          # a table's function, built from the same data
            assert mine == pickle.dumps(getattr(model, attr)), (name, attr)
            settings += 1
        compared += 1
    assert compared == len(loop.by_name) == 10        # 7 sections, pilot, SCAS, DCS
    assert settings > 100
    assert loop.by_name["airframe"].strict is False
    assert build("airframe", c, {"initial": scn.initial}).strict is True


def test_the_view_is_launched_but_not_flown_in_the_loop():
    scn = load_scenario(SCENARIO)
    parts = {p.name: p for p in participants(scn)}
    assert not parts["ros"].in_loop and parts["dcs"].in_loop
    assert [p.name for p in participants(scn)][:8] == [
        "airframe", "cockpit", "engine", "gear", "aero", "instruments", "visual", "ros"]
    assert parts["engine"].events and parts["engine"].events[0][1] == "engine_failure"


def test_an_option_a_section_does_not_take_is_named():
    c = load_constants("qstol")
    with pytest.raises(PluginError, match="gear: unknown option.*runwya.*known: runway"):
        build("gear", c, {"runwya": {}})
    with pytest.raises(PluginError, match="instruments: unknown option.*gyro_horizn"):
        build("instruments", c, {"gyro_horizn": True})
    with pytest.raises(PluginError, match="DcsModel: unknown option.*k_gama"):
        build("dcs", c, {"k_gama": 1.0})
