"""`fspk run --params FILE`: option values in ROS 2's parameters-file format,

    /fspk/scas:               # a node's full name, its name alone, or /** for every node
      ros__parameters:
        k_q: 0.8

applied to the scenario's plug-ins (and scripted pilot) before anything starts and checked
as their options are (docs/scenarios.md). A section's options are fixed by the scenario.
"""
from __future__ import annotations

from pathlib import Path

from fspk_core.assembly.aircraft import plugins_of
from fspk_core.commands.scenario import Scenario, ScenarioError, check_options
from fspk_core.data.files import read_document
from fspk_core.assembly.plugins import plugin_class
from fspk_core.assembly.sections import SECTIONS


def apply_params_file(scn: Scenario, path: str | Path, namespace: str) -> None:
    """The file's values applied to the scenario's plug-ins (`apply_params`)."""
    where = str(path)
    doc = read_document(Path(path), ScenarioError, "no such parameters file")
    if not isinstance(doc, dict):
        raise ScenarioError(f"{where}: a mapping of node name: {{ros__parameters: ...}}")
    plugins = {p["name"] for p in plugins_of(scn)}
    ns = namespace.rstrip("/")
    by_target: dict[str, dict] = {}
    for node, body in doc.items():
        if not isinstance(body, dict) or set(body) != {"ros__parameters"} or not isinstance(
                body["ros__parameters"], dict):
            raise ScenarioError(f"{where}: {node}: needs exactly ros__parameters: a mapping")
        name = str(node)
        if name.startswith(ns + "/"):
            name = name[len(ns) + 1:]
        values = {k: v for k, v in body["ros__parameters"].items() if k != "use_sim_time"}
        if name in ("/**", "**"):
            targets = sorted(plugins)
        elif name in plugins:
            targets = [name]
        elif name in SECTIONS or name in ("constants", "ros", "clock", "recorder"):
            raise ScenarioError(f"{where}: {node}: a section's options are fixed by the "
                                f"scenario (set them there)")
        else:
            raise ScenarioError(f"{where}: {node}: no such node in this run (plug-ins: "
                                f"{', '.join(sorted(plugins)) or 'none'})")
        for target in targets:
            by_target.setdefault(target, {}).update(values)
    apply_params(scn, by_target, where)
    scn.params_file = str(Path(path).resolve())


def apply_params(scn: Scenario, by_target: dict, where: str) -> None:
    """Option values (plug-in name -> {option: value}) set on the scenario's plug-ins and
    kept in `scn.params`, so that the run's record carries them (`fspk replay`)."""
    plugins = {p["name"]: p for p in plugins_of(scn)}
    for target, values in by_target.items():
        if target not in plugins:
            raise ScenarioError(f"{where}: {target}: no such plug-in in this run")
        p = plugins[target]
        check_options(f"{where}: {target}", values, plugin_class(p["kind"]))
        p["options"].update(values)              # (a plug-in's own entry of the scenario)
        if target == "pilot":                    # (the pilot's: a copy)
            scn.pilot = p["options"]
        scn.params.setdefault(target, {}).update(values)
