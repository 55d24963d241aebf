"""A running node's ROS parameters through rclpy's parameter client, for `fspk param`."""
from __future__ import annotations

from fspk_core.runtime import ros


class ParamError(ValueError):
    """A node, name or value the command cannot use (exit 2)."""


def _call(full: str, request, timeout_s: float):
    import rclpy
    from rclpy.parameter_client import AsyncParameterClient
    ros.prepare_environment(isolated=False)
    ctx = rclpy.Context()
    rclpy.init(context=ctx, signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    try:
        me = rclpy.create_node("fspk_param", context=ctx)
        executor = ros.make_executor(ctx)
        executor.add_node(me)
        client = AsyncParameterClient(me, full)
        if not client.wait_for_services(timeout_sec=timeout_s):
            raise ParamError(f"no node {full} on ROS domain {ros.domain_id()} (within "
                             f"{timeout_s:g} s; is its run flying, on this domain?)")
        future = request(client)
        executor.spin_until_future_complete(future, timeout_sec=timeout_s)
        if not future.done():
            raise ParamError(f"{full} did not answer within {timeout_s:g} s")
        return future.result()
    finally:
        rclpy.try_shutdown(context=ctx)


def set_parameter(full: str, name: str, value, timeout_s: float = 10.0) -> tuple[bool, str]:
    """(successful, the node's reason if not) of setting one parameter."""
    from rclpy.parameter import Parameter
    param = Parameter(name, Parameter.Type.from_parameter_value(value), value)
    (result,) = _call(full, lambda c: c.set_parameters([param]), timeout_s).results
    return bool(result.successful), result.reason


def get_parameter(full: str, name: str, timeout_s: float = 10.0):
    """A parameter's value (ParamError if the node has none of that name)."""
    from rclpy.parameter import parameter_value_to_python
    (value,) = _call(full, lambda c: c.get_parameters([name]), timeout_s).values
    if value.type == 0:                           # PARAMETER_NOT_SET
        raise ParamError(f"{full} has no parameter {name}")
    return parameter_value_to_python(value)
