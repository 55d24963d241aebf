"""Node processes forked from one server process that has imported what every node needs
(numpy, rclpy, the sections and plug-ins of fspk), so that a node starts with a fork instead
of ~0.5 s of CPU in imports: twelve nodes started at once on two cores took ~6 s to the first
frame (docs/performance.md).

The launcher's side (`start`) runs one server per process, started with its first node and
kept for its later runs (a test session has many); `python -m fspk_core.runtime.node_server`
is the server. It reads a request per line on stdin (JSON: argv, env, log, append, cwd,
path), forks, and answers with the child's pid; it reaps its children and reports each exit
(`{"exit": pid, "code": c}`, c negative for a signal, as subprocess gives it). The server
never initialises rclpy (no context, no DDS participant: each node makes its own); its only
threads but the main one are two idle LTTng-UST listeners that rclpy's libraries start on
loading, which a forked child does without (it only loses tracing). A child takes its run's
environment (the server may have been started for an earlier run, in another ROS domain),
working directory and sys.path, its log, and the process name `fspk-<participant>` (ps,
top, pgrep); it dies with the server (PR_SET_PDEATHSIG, node_main), which dies with the
process that started it.
"""
from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import sys
import time
import traceback


class ForkedNode:
    """A node process forked by the server: what the launcher needs of a subprocess."""

    def __init__(self, server: "_Server", pid: int):
        self.server, self.pid = server, pid
        self.code: int | None = None

    @property
    def exitcode(self) -> int | None:
        """None while it runs; its exit status once the server has reaped it."""
        self.server.read_reports()
        return self.code

    def terminate(self):
        self._signal(signal.SIGTERM)

    def kill(self):
        self._signal(signal.SIGKILL)

    def _signal(self, sig: int):
        if self.exitcode is None:
            try:
                os.kill(self.pid, sig)
            except ProcessLookupError:
                pass

    def join(self, timeout: float | None = None):
        """Wait until it has ended (at most `timeout` seconds)."""
        end = None if timeout is None else time.monotonic() + timeout
        while self.exitcode is None and (end is None or time.monotonic() < end):
            self.server.read_reports(0.05)


class _Server:
    """The launcher's end of a node server."""

    def __init__(self, env: dict):
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "fspk_core.runtime.node_server"], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, env=dict(env, OPENBLAS_NUM_THREADS="1"),
            # a session of its own: a terminal's Ctrl-C (SIGINT to the foreground process
            # group) reaches the launcher alone, which ends the run and then its nodes
            start_new_session=True)
        self.fd = self.proc.stdout.fileno()
        os.set_blocking(self.fd, False)
        self.buffer = b""
        self.nodes: dict[int, ForkedNode] = {}
        self.started: list[int] = []          # pids answered, not yet taken by `fork`

    def alive(self) -> bool:
        return self.proc.poll() is None

    def fork(self, request: dict) -> ForkedNode:
        self.proc.stdin.write((json.dumps(request) + "\n").encode())
        self.proc.stdin.flush()
        while not self.started:
            if not self.read_reports(1.0) and not self.alive():
                raise RuntimeError(f"the node server exited with status "
                                   f"{self.proc.returncode}")
        pid = self.started.pop(0)
        node = self.nodes[pid] = ForkedNode(self, pid)
        return node

    def read_reports(self, wait: float = 0.0) -> bool:
        """Apply the server's reports that have arrived, waiting up to `wait` s for the
        first; whether any came. At its end every node still counted running died with it."""
        got = False
        while select.select([self.fd], [], [], wait)[0]:
            wait = 0.0
            try:
                chunk = os.read(self.fd, 65536)
            except BlockingIOError:
                break
            if not chunk:                               # the server is gone, its nodes too
                for node in self.nodes.values():
                    node.code = -signal.SIGKILL
                self.nodes.clear()
                break
            got = True
            *lines, self.buffer = (self.buffer + chunk).split(b"\n")
            for line in lines:
                report = json.loads(line)
                if "pid" in report:
                    self.started.append(report["pid"])
                else:
                    node = self.nodes.pop(report["exit"], None)
                    if node is not None:
                        node.code = report["code"]
        return got


_server: _Server | None = None


def stop():
    """End the node server now (its nodes with it: PR_SET_PDEATHSIG), instead of with this
    process: an interrupted run's processes are all gone before its report is written."""
    global _server
    if _server is None:
        return
    server, _server = _server, None
    server.proc.stdin.close()            # the server's loop ends on EOF
    try:
        server.proc.wait(timeout=0.3)
    except subprocess.TimeoutExpired:    # (its nodes have ended: nothing of it is left to save)
        server.proc.kill()
        server.proc.wait()


def start(argv: list[str], env: dict, log: str | None = None, append: bool = False) -> ForkedNode:
    """Fork a node process running node_main.main(argv) in `env` (its PYTHONPATH ahead of
    this process's sys.path), its output to `log`."""
    global _server
    if _server is None or not _server.alive():
        _server = _Server(env)
    path = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p] + sys.path
    return _server.fork({"argv": argv, "env": env, "log": log, "append": append,
                         "cwd": os.getcwd(), "path": list(dict.fromkeys(path))})


# ---- the server ---------------------------------------------------------------------
def _child(request: dict) -> int:
    """In the forked child: this run's environment, folder, path and log, then the node;
    returns its exit status (what fails is printed: to the log, or before it is open to the
    launcher's stderr)."""
    try:
        os.environ.clear()
        os.environ.update(request["env"])
        os.chdir(request["cwd"])
        sys.path[:] = request["path"]
        null = os.open(os.devnull, os.O_RDONLY)
        os.dup2(null, 0)
        os.close(null)
        os.dup2(2, 1)                      # stdout was the server's pipe to the launcher
        log = request["log"]
        if log:
            flags = os.O_WRONLY | os.O_CREAT | (os.O_APPEND if request["append"] else
                                                os.O_TRUNC)
            fd = os.open(log, flags, 0o644)
            os.dup2(fd, 1)
            os.dup2(fd, 2)
            os.close(fd)
        from fspk_core.runtime import node_main
        node_main.name_process(f"fspk-{request['argv'][1]}")
        node_main.main(request["argv"])
        return 0
    except SystemExit as e:
        return e.code if isinstance(e.code, int) else 1
    except BaseException:
        traceback.print_exc()
        return 1
    finally:
        sys.stdout.flush()
        sys.stderr.flush()


def serve():
    """The server's loop: preload, then fork a node per request and report every exit."""
    # the launcher ends its nodes (SIGTERM); an interrupt is the launcher's to handle
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    import fspk_core.runtime.node_preload  # noqa: F401  (numpy, rclpy, the sections)
    from fspk_core.runtime import node_main
    node_main.die_with_parent()
    requests, pending = sys.stdin.buffer, b""
    while True:
        ready, _, _ = select.select([requests], [], [], 0.1)
        if ready:
            chunk = os.read(requests.fileno(), 65536)
            if not chunk:                   # the launcher's process is gone: so are we
                return
            pending += chunk
            *lines, pending = pending.split(b"\n")
            for line in lines:
                request = json.loads(line)
                pid = os.fork()
                if pid == 0:                # the child never returns into this loop
                    os._exit(_child(request))
                _report({"pid": pid})
        while True:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                break
            if pid == 0:
                break
            _report({"exit": pid, "code": os.waitstatus_to_exitcode(status)})


def _report(report: dict):
    os.write(1, (json.dumps(report) + "\n").encode())


if __name__ == "__main__":
    serve()
