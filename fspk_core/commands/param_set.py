"""`fspk param set NODE NAME VALUE` and `fspk param get NODE NAME`: a running node's ROS
parameters, through rclpy's parameter client (the venv's set-up has no `ros2` command line:
this is its `ros2 param set` / `get`). A tunable option set during a run is applied at the
node's next frame and recorded on `events`, so `fspk replay` applies it again there."""
from __future__ import annotations

import yaml


class ParamError(ValueError):
    """A node, name or value the command cannot use (exit 2)."""


def node_name(node: str, namespace: str) -> str:
    """A node's full name: absolute as given, else under the run's namespace."""
    if node.startswith("/"):
        return node
    return f"{namespace.rstrip('/')}/{node}"


def parse_value(text: str):
    """The value as `ros2 param set` reads it: YAML (1.5 a double, 3 an integer, true a
    bool, anything else a string)."""
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        return text
    if value is None or isinstance(value, (dict, list)):
        return text
    return value


def _parameter(name: str, value):
    from rclpy.parameter import Parameter
    return Parameter(name, Parameter.Type.from_parameter_value(value), value)


def call(node: str, namespace: str, request, timeout_s: float = 10.0):
    """Run `request(client)` against the node's parameter services; its answer."""
    import rclpy

    from fspk_core.runtime import ros
    from rclpy.parameter_client import AsyncParameterClient
    ros.prepare_environment(isolated=False)
    ctx = rclpy.Context()
    rclpy.init(context=ctx, signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    try:
        me = rclpy.create_node("fspk_param", context=ctx)
        executor = ros.make_executor(ctx)
        executor.add_node(me)
        full = node_name(node, namespace)
        client = AsyncParameterClient(me, full)
        if not client.wait_for_services(timeout_sec=timeout_s):
            raise ParamError(f"no node {full} on ROS domain {ros.domain_id()} (within "
                             f"{timeout_s:g} s; is its run flying, on this domain?)")
        future = request(client)
        executor.spin_until_future_complete(future, timeout_sec=timeout_s)
        if not future.done():
            raise ParamError(f"{full} did not answer within {timeout_s:g} s")
        return full, future.result()
    finally:
        rclpy.try_shutdown(context=ctx)


def set_param(node: str, name: str, text: str, namespace: str, log=print) -> int:
    value = parse_value(text)
    full, answer = call(node, namespace, lambda c: c.set_parameters([_parameter(name, value)]))
    (result,) = answer.results
    if not result.successful:
        log(f"fspk param: {full} {name} = {value!r} refused: {result.reason}")
        return 1
    log(f"fspk param: {full} {name} = {value!r} (applied at its next frame)")
    return 0


def get_param(node: str, name: str, namespace: str, log=print) -> int:
    from rclpy.parameter import parameter_value_to_python
    full, answer = call(node, namespace, lambda c: c.get_parameters([name]))
    (value,) = answer.values
    if value.type == 0:                           # PARAMETER_NOT_SET
        raise ParamError(f"{full} has no parameter {name}")
    log(f"{full} {name} = {parameter_value_to_python(value)!r}")
    return 0
