"""Unit test: the layers of docs/architecture.md, read from every module's imports (AST only,
nothing is executed; imports inside functions count as much as those at the top).

Rules:
1. A module imports only from its own layer or a lower one (rank below); two layers of the
   same rank do not import each other.
2. Section models (every module of a section package that is not a node module) import only
   numerics, contract, data, fspk_core.paths and other section models: never ROS, never the
   runtime, recording, testing or commands.
3. ROS (rclpy, interface packages) is imported only by runtime/, recording/ and section node
   modules (node.py, nodes.py, *_node.py).
4. No circle of imports anywhere, within a layer too.
"""
from __future__ import annotations

import ast
from pathlib import Path
import pytest

pytestmark = pytest.mark.unit

ROOT = Path(__file__).resolve().parent.parent
SECTION_PACKAGES = ("fspk_airframe", "fspk_gear", "fspk_aero", "fspk_engine", "fspk_cockpit",
                    "fspk_instruments", "fspk_visual", "fspk_autopilot", "fspk_ros")
# layer -> rank; lowest first (docs/architecture.md draws the same order)
RANKS = {"base": 0, "numerics": 1, "contract": 2, "data": 3, "section model": 4, "assembly": 5,
         "runtime": 6, "section node": 7, "recording": 7, "testing": 8, "commands": 9}
ROS_LAYERS = {"runtime", "recording", "section node"}
ROS_PACKAGES = {"rclpy", "rosidl_runtime_py", "rosidl_parser", "rosgraph_msgs", "fspk_msgs"}
MODEL_MAY_IMPORT = {"base", "numerics", "contract", "data", "section model"}


def is_node_module(leaf: str) -> bool:
    return leaf in ("node", "nodes") or leaf.endswith("_node")


def layer_of(module: str) -> str | None:
    """The layer of an fspk module name; None for anything outside fspk."""
    parts = module.split(".")
    if parts[0] == "fspk_core":
        if len(parts) == 1 or parts[1] == "paths":
            return "base"
        return parts[1] if parts[1] in RANKS else None
    if parts[0] in SECTION_PACKAGES:
        if len(parts) == 1:
            return "section model"
        return "section node" if is_node_module(parts[1]) else "section model"
    return None


def is_ros(module: str) -> bool:
    top = module.split(".")[0]
    return top in ROS_PACKAGES or top.endswith(("_msgs", "_srvs", "_interfaces"))


def imports_of(module: str, source: str, is_package: bool = False) -> list[tuple[int, str]]:
    """(line, absolute module name) of every import in the source, relative ones resolved."""
    package = module if is_package else module.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            found.append((node.lineno, target))
            # `from pkg import sub` may name a sub-module: judge it as that module
            found += [(node.lineno, f"{target}.{a.name}") for a in node.names
                      if layer_of(f"{target}.{a.name}") not in (None, layer_of(target))]
    return found


def violations(module: str, source: str, is_package: bool = False) -> list[str]:
    me = layer_of(module)
    out = []
    for line, target in imports_of(module, source, is_package):
        where = f"{module}:{line} imports {target}"
        if is_ros(target):
            if me not in ROS_LAYERS:
                out.append(f"{where}: only runtime, recording and section nodes import ROS")
            continue
        them = layer_of(target)
        if them is None or them == me:
            continue
        if me == "section model" and them not in MODEL_MAY_IMPORT:
            out.append(f"{where}: a section model imports only numerics, contract, data and "
                       f"section models, not {them}")
        elif RANKS[them] >= RANKS[me]:
            out.append(f"{where}: layer {me} may not import layer {them} "
                       f"(rank {RANKS[them]} >= {RANKS[me]})")
    return out


def project_modules():
    for pkg in ("fspk_core",) + SECTION_PACKAGES:
        for path in sorted((ROOT / pkg).rglob("*.py")):
            rel = path.relative_to(ROOT).with_suffix("")
            parts = list(rel.parts)
            is_package = parts[-1] == "__init__"
            if is_package:
                parts.pop()
            yield ".".join(parts), path, is_package


def test_every_module_has_a_layer():
    unplaced = [m for m, _, _ in project_modules() if layer_of(m) is None]
    assert not unplaced, f"modules outside every layer of docs/architecture.md: {unplaced}"


def test_fspk_core_holds_only_its_layers():
    loose = sorted(p.name for p in (ROOT / "fspk_core").glob("*.py")
                   if p.name not in ("__init__.py", "paths.py"))
    assert not loose, f"modules at the top of fspk_core (put them in a layer): {loose}"


def test_the_tree_keeps_the_layers():
    found = []
    for module, path, is_package in project_modules():
        found += violations(module, path.read_text(), is_package)
    assert not found, "\n".join(found)


def test_the_rules_catch_a_bad_import():
    # synthetic modules: each breaks one rule, and the checker must name it
    bad = {
        ("fspk_core.numerics.tables", "from fspk_core.runtime import section"): "layer numerics",
        ("fspk_core.data.aircraft", "from ..commands.scenario import Scenario"): "layer data",
        ("fspk_gear.model", "import rclpy"): "only runtime",
        ("fspk_gear.model", "from fspk_core.runtime.section import SectionNode"): "section model",
        ("fspk_gear.model", "from .node import make_node"): "section model",
        ("fspk_core.commands.run", "from rclpy.node import Node"): "only runtime",
        ("fspk_core.recording.bag", "def f():\n    from fspk_aero.node import x"): "layer recording",
        ("fspk_core.runtime.clock", "from fspk_core import testing"): "layer runtime",
    }
    for (module, source), expected in bad.items():
        found = violations(module, source)
        assert found and expected in found[0], (module, source, found)
    good = [("fspk_gear.model", "from fspk_core.numerics import units\nimport numpy"),
            ("fspk_gear.node", "from rclpy.node import Node\nfrom .model import GearModel"),
            ("fspk_core.commands.cli", "from fspk_core.runtime.launcher import Launcher"),
            ("fspk_core.contract", "from fspk_core.contract.model import SectionModel")]
    for module, source in good:
        assert violations(module, source, is_package=module.count(".") == 1) == [], module


def import_graph(modules) -> dict[str, set[str]]:
    """module -> the project's modules it imports (at the top or inside a function; a
    package's name stands for its __init__). modules: (name, source, is_package)."""
    names = {m for m, _, _ in modules}
    graph = {}
    for module, source, is_package in modules:
        targets = [t for _, t in imports_of(module, source, is_package)]
        for node in ast.walk(ast.parse(source)):     # `from pkg import sub`: the module sub
            if isinstance(node, ast.ImportFrom) and not node.level and node.module:
                targets += [f"{node.module}.{a.name}" for a in node.names]
        out = set()
        for target in targets:
            while target and target not in names:        # `from a.b import name`: a.b
                target = target.rpartition(".")[0]
            if target and target != module:
                out.add(target)
        graph[module] = out
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The import circles: every strongly connected group of more than one module (Tarjan),
    each sorted, in order."""
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                found.append(sorted(group))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(found)


def test_no_import_circle_anywhere_in_the_tree():
    """Rule 4: no circle of imports, within a layer too (an import inside a function counts:
    it hides a circle, it does not break one)."""
    modules = [(m, p.read_text(), pkg) for m, p, pkg in project_modules()]
    assert cycles(import_graph(modules)) == []


def test_the_circle_rule_catches_a_synthetic_circle():
    modules = [("fspk_core.commands.a", "from fspk_core.commands.b import f", False),
               ("fspk_core.commands.b", "def g():\n    from fspk_core.commands import c", False),
               ("fspk_core.commands.c", "import fspk_core.commands.a", False),
               ("fspk_core.commands.d", "from fspk_core.commands.a import x", False)]
    assert cycles(import_graph(modules)) == [["fspk_core.commands.a", "fspk_core.commands.b",
                                              "fspk_core.commands.c"]]
    assert cycles(import_graph(modules[1:])) == []
