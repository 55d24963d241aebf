"""Plug-ins by kind: the SectionModel subclasses a scenario, `fspk node` or a test names, and
the folders they are looked up in (docs/write-your-own-control-law.md).

A plug-in kind is a built-in name (`PLUGINS`), an entry point of the group `fspk.plugins` of
an installed package, or an import path `module:Class`. Its keyword arguments are its
options; a first parameter named `constants` gets the aircraft constants, one named `n` the
batch size. Import paths are looked up on sys.path, the current directory and the folders
added with `add_import_path` (a scenario's own folder); child processes get the same path.
No ROS import here: the batch, the scenario loader and the nodes resolve plug-ins alike.
"""
from __future__ import annotations

import importlib
import importlib.metadata
import inspect
import os
import sys

# The shipped plug-ins: control laws and the scripted pilot.
PLUGINS = {
    "scas": "fspk_autopilot.laws:ScasModel",
    "dcs": "fspk_autopilot.laws:DcsModel",
    "pilot": "fspk_autopilot.pilot:PilotModel",
}
ENTRY_POINT_GROUP = "fspk.plugins"

_import_paths: list[str] = []


class PluginError(ValueError):
    """A kind that cannot be resolved, or options its class does not take."""


def add_import_path(folder) -> None:
    """Look for `module:Class` plug-ins in `folder` too (here and in child processes)."""
    folder = os.path.abspath(str(folder))
    if folder not in _import_paths:
        _import_paths.append(folder)
    if folder not in sys.path:
        sys.path.append(folder)


def import_paths() -> list[str]:
    """Where plug-ins are looked up besides the Python path (a run records them, so that
    its replay finds the same plug-ins)."""
    return list(dict.fromkeys([os.getcwd(), *_import_paths]))


def child_pythonpath(env: dict) -> str:
    """PYTHONPATH for a node process: the import paths plug-ins were resolved with."""
    parts = import_paths() + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    return os.pathsep.join(dict.fromkeys(parts))


def _remember_root(module, module_name: str):
    """The folder a plug-in's module was imported from goes to child processes' path (the
    user's test may have found it on a sys.path entry of its own)."""
    path = getattr(module, "__file__", None)
    if not path:
        return
    root = os.path.dirname(os.path.abspath(path))
    if os.path.basename(path).startswith("__init__."):
        root = os.path.dirname(root)
    for _ in range(module_name.count(".")):
        root = os.path.dirname(root)
    if root not in _import_paths and not root.startswith(sys.prefix):
        _import_paths.append(root)


def _entry_points() -> dict[str, str]:
    return {ep.name: ep.value for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)}


def plugin_class(kind: str):
    """The SectionModel subclass a plug-in kind names; PluginError says why not."""
    from fspk_core.contract.model import SectionModel
    from fspk_core.contract.topics import TOPICS
    if not isinstance(kind, str) or not kind:
        raise PluginError(f"kind must be a name or module:Class, got {kind!r}")
    path = PLUGINS.get(kind) or _entry_points().get(kind) or kind
    if ":" not in path:
        raise PluginError(
            f"unknown kind {kind!r}: not a shipped plug-in ({', '.join(PLUGINS)}), not an "
            f"entry point of {ENTRY_POINT_GROUP!r}, and not an import path module:Class")
    module_name, _, attr = path.partition(":")
    if os.getcwd() not in sys.path:
        sys.path.append(os.getcwd())        # as `python -m` does: the user's folder
    try:
        module = importlib.import_module(module_name)
    except Exception as e:   # the user's module: any error in it is theirs to see, named
        raise PluginError(f"kind {kind!r}: cannot import {module_name!r}: "
                          f"{type(e).__name__}: {e}") from None
    _remember_root(module, module_name)
    cls = module
    for part in attr.split("."):
        cls = getattr(cls, part, None)
    if cls is None:
        raise PluginError(f"kind {kind!r}: module {module_name!r} has no {attr!r}")
    if not (inspect.isclass(cls) and issubclass(cls, SectionModel)):
        raise PluginError(f"kind {kind!r}: {attr} is not a SectionModel subclass "
                          f"(fspk_core.contract.SectionModel)")
    for topic in (*cls.outputs, *cls.lagged_outputs, *(i.topic for i in cls.inputs)):
        if topic not in TOPICS:
            raise PluginError(f"kind {kind!r}: topic {topic!r} is not a topic of the graph "
                              f"(fspk_core.contract.topics.TOPICS)")
    return cls


def needs_constants(cls) -> bool:
    return "constants" in inspect.signature(cls).parameters


def plugin_options(cls) -> dict:
    """A plug-in's options: its keyword arguments and their defaults."""
    return {name: p.default for name, p in inspect.signature(cls).parameters.items()
            if p.default is not inspect.Parameter.empty and name not in ("n", "constants")}


def build_plugin(cls, options: dict, constants=None, n: int = 1):
    """The plug-in's model; PluginError naming an option it refuses."""
    params = inspect.signature(cls).parameters
    unknown = sorted(set(options) - set(plugin_options(cls)))
    if unknown:
        raise PluginError(f"{cls.__name__}: unknown option(s) {', '.join(unknown)} (known: "
                          f"{', '.join(sorted(plugin_options(cls))) or 'none'})")
    args = [constants] if "constants" in params else []
    kwargs = {"n": n} if "n" in params else {}
    try:
        return cls(*args, **kwargs, **options)
    except (TypeError, ValueError) as e:
        raise PluginError(f"{cls.__name__}: {e}") from None


