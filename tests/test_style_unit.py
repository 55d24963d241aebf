"""Unit test: the tree's rules of style that a reader relies on — no function over 60 lines
in fspk's packages without its reason written above it, `# (over 60 lines: why)`."""
from __future__ import annotations

import ast

import pytest

from .test_layering_unit import project_modules

pytestmark = pytest.mark.unit

MOST_LINES = 60
REASON = "# (over 60 lines:"


def long_functions(source: str) -> list[str]:
    """Functions longer than MOST_LINES whose line above does not give the reason."""
    lines = source.splitlines()
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            length = node.end_lineno - node.lineno + 1
            first = min([node.lineno] + [d.lineno for d in node.decorator_list])
            above = "\n".join(lines[max(0, first - 4):first - 1])
            if length > MOST_LINES and REASON not in above:
                found.append(f"{node.name} (line {node.lineno}, {length} lines)")
    return found


def test_no_long_function_without_its_reason():
    found = []
    for module, path, _ in project_modules():
        found += [f"{module}: {f}" for f in long_functions(path.read_text())]
    assert not found, "\n".join(found)


def test_the_rule_sees_a_long_function_and_its_reason():
    body = "\n".join(f"    x{i} = {i}" for i in range(MOST_LINES))
    assert long_functions(f"def f():\n{body}\n") == [f"f (line 1, {MOST_LINES + 1} lines)"]
    assert long_functions(f"# (over 60 lines: one table)\ndef f():\n{body}\n") == []
    assert long_functions("def g():\n    return 1\n") == []
