"""`fspk param set NODE NAME VALUE` and `fspk param get NODE NAME`: a running node's ROS
parameters (the venv's set-up has no `ros2` command line: this is its `ros2 param set` /
`get`; runtime/param_client.py talks to the node). A tunable option set during a run is
applied at the node's next frame and recorded on `events`, so `fspk replay` applies it again
there."""
from __future__ import annotations

import yaml

from fspk_core.runtime.param_client import ParamError, get_parameter, set_parameter


def node_name(node: str, namespace: str) -> str:
    """A node's full name: absolute as given, else under the run's namespace."""
    import re
    full = node if node.startswith("/") else f"{namespace.rstrip('/')}/{node}"
    if not re.fullmatch(r"(/[A-Za-z][A-Za-z0-9_]*)+", full):
        raise ParamError(f"{node!r}: a node's name (letters, digits, _), as wing_leveler or "
                         f"/fspk/wing_leveler")
    return full


def parse_value(text: str):
    """The value as `ros2 param set` reads it: YAML (1.5 a double, 3 an integer, true a
    bool, anything else a string)."""
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        return text
    # a parameter is a bool, an integer, a double or a string (YAML's dates, maps, lists and
    # nulls stay the text they were)
    return value if isinstance(value, (bool, int, float, str)) else text


def set_param(node: str, name: str, text: str, namespace: str, log=print) -> int:
    full, value = node_name(node, namespace), parse_value(text)
    ok, reason = set_parameter(full, name, value)
    if not ok:
        log(f"fspk param: {full} {name} = {value!r} refused: {reason}")
        return 1
    log(f"fspk param: {full} {name} = {value!r} (applied at its next frame)")
    return 0


def get_param(node: str, name: str, namespace: str, log=print) -> int:
    full = node_name(node, namespace)
    log(f"{full} {name} = {get_parameter(full, name)!r}")
    return 0
