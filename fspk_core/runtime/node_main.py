"""One node process: the launcher's children (forked by fspk_core.runtime.node_server) and
`fspk node`.

python -m fspk_core.runtime.node_main KIND PARTICIPANT NAMESPACE OPTIONS_JSON [--rejoin]
(--rejoin: this process replaces a died one and resumes the running frame, policy hold).
"""
from __future__ import annotations

import ctypes
import json
import signal
import sys


def die_with_parent():
    """Linux: killed by the kernel when the parent dies (a node's: the node server; the
    server's: the launcher), so no node outlives its run.
    SIGKILL, not SIGTERM: a launcher that dies has no run left to end gracefully (it stops
    its nodes itself before a normal exit), and a SIGTERM needs the node's Python to run —
    an orphan spinning in the executor's C++ wait with the GIL held kept a SIGTERM and the
    watchdog thread waiting for minutes, busy at 60 % of a core (a CI run of
    test_sigkill_then_bag_recover). The launcher starts the server from its main thread,
    whose exit is the process's, and the server forks from its only Python thread."""
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGKILL)   # PR_SET_PDEATHSIG
    except OSError:
        pass


def name_process(name: str):
    """The process's name as ps, top and pgrep show it (Linux: 15 characters)."""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(15, name[:15].encode())  # PR_SET_NAME
    except OSError:
        pass


def _watchdog(stop: list, parent: int | None):
    """End the process 3 s after a SIGTERM it has not honoured, or after its launcher is
    gone: an executor's wait can spin in C++ without returning to Python once its DDS peers
    vanish (seen after a SIGKILLed launcher: an orphan busy at half a core), and then no
    Python signal handler runs. A thread of its own still does."""
    import os
    import threading
    import time

    def watch():
        since = None
        while True:
            time.sleep(0.5)
            gone = parent is not None and os.getppid() != parent
            if since is None and (stop or gone):
                since = time.monotonic()
            if since is not None and time.monotonic() - since > 3.0:
                os._exit(0 if stop and not gone else 1)
    threading.Thread(target=watch, name="fspk-watchdog", daemon=True).start()


def serve(kind: str, participant: str, namespace: str, options: dict, *, join=False,
          rejoin=False, on_joined=None, parent: int | None = None, command: str = ""):
    """Make the node and spin it until SIGTERM/SIGINT or the clock's end of the run;
    returns (the node, whether a signal stopped it). on_joined(node) is called once the
    node is on the roster (join)."""
    import rclpy

    from fspk_core.runtime import ros
    from fspk_core.runtime.registry import factory
    rclpy.init(signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    stop = []
    old = {s: signal.signal(s, lambda signum, _: stop.append(signum)) for s in (signal.SIGINT,
                                                                    signal.SIGTERM)}
    _watchdog(stop, parent)
    node = factory(kind)(namespace, participant, options, None)
    if join:
        node.join(command)
    if rejoin:
        node.rejoin()
    executor = ros.make_executor()
    executor.add_node(node)
    announced = []

    def over():
        if on_joined and not announced and getattr(node, "ready_sent", False):
            announced.append(1)
            on_joined(node)
        return bool(stop) or getattr(node, "ended", None) is not None or bool(
            getattr(node, "error", None) and join)
    try:
        ros.spin_until(executor, over)
    finally:
        executor.remove_node(node)
        node.destroy_node()
        rclpy.try_shutdown()
        for s, h in old.items():
            signal.signal(s, h)
    return node, (stop[0] if stop else 0)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    kind, participant, namespace, options = argv[0], argv[1], argv[2], json.loads(argv[3])
    import os
    parent = os.getppid()
    die_with_parent()
    serve(kind, participant, namespace, options, rejoin="--rejoin" in argv[4:], parent=parent)


if __name__ == "__main__":
    main()
