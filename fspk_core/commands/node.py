"""`fspk node`: one participant in its own process, joining a running graph on this domain
(from another shell or another host: DDS carries the frames). It waits for the run, joins
the roster (at frame 0 when the run expects it), computes every frame in lockstep and exits
0 when the clock announces the end of the run.
"""
from __future__ import annotations

from fspk_core.commands.scenario import ScenarioError, check_options
from fspk_core.contract.protocol import valid_participant
from fspk_core.assembly.plugins import PluginError, plugin_class
from fspk_core.runtime.registry import SECTION_KINDS, is_plugin, participant_spec


class NodeError(ValueError):
    """A kind, participant or options `fspk node` cannot start (exit 2)."""


def resolve(kind: str, participant: str | None, options: dict) -> str:
    """Check everything before anything starts; returns the participant name."""
    if not isinstance(options, dict):
        raise NodeError(f"--options: a JSON object of option: value, got {options!r}")
    try:
        if is_plugin(kind):
            cls = plugin_class(kind)
            check_options(f"{kind} --options", options, cls)
            name = participant or (kind if ":" not in kind else cls.name)
        elif kind in ("constants", "relay"):
            raise NodeError(f"kind {kind!r} is not a participant `fspk node` can run (known: "
                            f"{', '.join(k for k in SECTION_KINDS if k not in ('constants', 'relay'))}"
                            f", or a plug-in)")
        else:
            name = participant or kind
            participant_spec(kind, name, options)
    except (PluginError, ScenarioError) as e:
        raise NodeError(str(e)) from None
    if not valid_participant(name):
        raise NodeError(f"--participant: letters, digits and _ only, got {name!r}")
    return name


def run_node(kind: str, participant: str, namespace: str, options: dict, log=print) -> int:
    import json
    import os
    import shlex

    from fspk_core.runtime import ros
    from fspk_core.runtime.node_main import serve
    ros.prepare_environment(isolated=False)
    command = shlex.join(["fspk", "node", kind, "--participant", participant, "--namespace",
                          namespace, "--domain", str(ros.domain_id())]
                         + (["--options", json.dumps(options)] if options else []))
    if ":" in kind:                     # module:Class is found from the folder it ran in
        command = f"cd {shlex.quote(os.getcwd())} && {command}"
    log(f"fspk node: {participant} ({kind}) on ROS 2 domain {ros.domain_id()}, namespace "
        f"{namespace}: waiting for a run to join")
    node, stopped = serve(kind, participant, namespace, options, join=True, command=command,
                          on_joined=lambda n:
                          log(f"fspk node: {participant} joined at frame {n.gate.first_frame}"))
    frames = node.frames_computed
    if node.error:
        log(f"fspk node: {node.error}")
        return 1
    if stopped:
        log(f"fspk node: {participant} interrupted after {frames} frames")
        return 128 + stopped                # 130 SIGINT, 143 SIGTERM
    log(f"fspk node: {participant} computed {frames} frames; the run ended: {node.ended}")
    return 0
