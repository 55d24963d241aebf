"""Entry point of one node process started by the launcher:
python -m fspk_core.runtime.node_main KIND PARTICIPANT NAMESPACE OPTIONS_JSON [--rejoin]
(--rejoin: this process replaces a died one and resumes the running frame, policy hold).
"""
from __future__ import annotations

import ctypes
import json
import signal
import sys


def _die_with_parent():
    """Linux: get SIGTERM when the launcher dies, so no node outlives its run."""
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGTERM)   # PR_SET_PDEATHSIG
    except OSError:
        pass


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    kind, participant, namespace, options = argv[0], argv[1], argv[2], json.loads(argv[3])
    _die_with_parent()
    import rclpy

    from fspk_core.runtime import ros
    from fspk_core.runtime.registry import factory
    rclpy.init(signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    node = factory(kind)(namespace, participant, options, None)
    if "--rejoin" in argv[4:]:
        node.rejoin()
    executor = ros.make_executor()
    executor.add_node(node)
    try:
        ros.spin_until(executor, lambda: bool(stop))
    finally:
        executor.remove_node(node)
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
