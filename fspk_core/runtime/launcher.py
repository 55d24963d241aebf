"""Start the clock and a set of nodes, as separate processes (default; forked by the node
server, fspk_core.runtime.node_server) or all in one process (composed), fly until the clock
finishes, and shut everything down with no orphan.
"""
from __future__ import annotations

import json
import os
import signal
import time
from dataclasses import dataclass, field

from fspk_core.contract.presence import HOLD_S, RUN_ID_ENV, RunRefused, new_run_id
from fspk_core.runtime import node_server, ros
from fspk_core.runtime.clock import ClockConfig, ClockNode, RunResult
from fspk_core.runtime.presence import PresenceNode
from fspk_core.contract.protocol import ParticipantSpec, check_acyclic, same_frame_producers
from fspk_core.assembly.plugins import child_pythonpath
from fspk_core.runtime.registry import factory, participant_spec


@dataclass
class NodeSpec:
    kind: str
    participant: str
    options: dict = field(default_factory=dict)
    on_roster: bool = True     # the constants node publishes once and is not a participant

    def spec(self) -> ParticipantSpec:
        return participant_spec(self.kind, self.participant, self.options)


@dataclass
class InProcess:
    """A participant that lives in the launcher's own process (the recorder)."""
    participant: str
    spec: ParticipantSpec
    make: object               # make(namespace, context) -> Node


class Launcher:
    def __init__(self, nodes: list[NodeSpec], clock: ClockConfig, *, namespace: str = "/fspk",
                 composed: bool = False, in_process: list[InProcess] = (),
                 watchers=(), log_dir: str | None = None, on_start=None, restarts: int = 3,
                 isolated: bool = False, run_id: int | None = None, title: str = ""):
        self.nodes = list(nodes)
        self.clock_cfg = clock
        self.ns = namespace
        self.composed = composed
        self.in_process = list(in_process)
        self.watchers = list(watchers)   # make(namespace, context) -> Node, not on the roster
        self.log_dir = log_dir
        self.on_start = on_start       # called with the launcher once the clock exists
        self.procs: dict[str, node_server.ForkedNode] = {}
        self.restarts = restarts       # policy hold: restarts of a died process, each
        self._stop = 0                 # a signal that came before the clock existed
        self.isolated = isolated       # a private domain (tests, benchmarks), DESIGN §8
        self.run_id = run_id or new_run_id()
        self.title = title             # what the run flies, in its beacon (the scenario)
        self.clock: ClockNode | None = None
        self.context = None
        self.executor = None
        self._local_nodes = []

    def participant_specs(self) -> list[ParticipantSpec]:
        return [n.spec() for n in self.nodes if n.on_roster] + [p.spec for p in self.in_process]

    def check(self) -> list[str]:
        """The order of work in a frame; raises ProtocolError on a lag-0 cycle."""
        return check_acyclic(self.participant_specs())

    def run(self) -> RunResult:
        self.check()
        specs = self.participant_specs()
        self.clock_cfg.roster = {s.name: list(s.outputs) + list(s.lagged_outputs) for s in specs}
        self.clock_cfg.depends = same_frame_producers(specs)
        self.clock_cfg.run_id = self.run_id
        # every node of the run, in this process and in its children, takes the run's
        # identity from here (fspk_core.runtime.section)
        os.environ[RUN_ID_ENV] = str(self.run_id)
        old = {s: signal.signal(s, self._on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            presence = self._claim()
            if self.composed:
                for n in self.nodes:
                    self._add(factory(n.kind)(self.ns, n.participant, n.options, self.context))
            else:
                for n in self.nodes:
                    self._spawn(n)
            for p in self.in_process:
                self._add(p.make(self.ns, self.context))
            for make in self.watchers:
                self._add(make(self.ns, self.context))
            self.clock = ClockNode(self.clock_cfg, namespace=self.ns, context=self.context)
            self._add(self.clock)
            # (a private domain, drawn for this run, holds no colleague's run: the claim's
            # listen guards it, and no hold delays the first frame)
            presence.attach(self.clock, 0.0 if self.isolated else HOLD_S)
            if self._stop:
                self.clock.interrupt(self._stop)
            if self.on_start:
                self.on_start(self)
            result = self._loop()
            if self.clock.refused:
                raise RunRefused(self.clock.refused)
            return result
        finally:
            self._teardown()
            os.environ.pop(RUN_ID_ENV, None)
            for s, h in old.items():
                signal.signal(s, h)

    # an isolated run whose private domain another clock holds draws again, this often
    ISOLATED_DRAWS = 5

    def _claim(self) -> PresenceNode:
        """One graph a namespace (contract.presence): the run's context and executor, and
        its claim settled before anything of it exists; raises RunRefused naming the clock
        that holds the namespace (an isolated run draws another private domain first)."""
        import rclpy
        draws = self.ISOLATED_DRAWS if self.isolated else 1
        for draw in range(draws):
            ros.prepare_environment(self.isolated)
            self.context = rclpy.Context()
            rclpy.init(context=self.context,
                       signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
            self.executor = ros.make_executor(self.context)
            presence = PresenceNode(self.run_id, self.ns, self.title, context=self.context)
            self._add(presence)
            try:
                presence.settle(self.executor)
                return presence
            except RunRefused:
                if draw + 1 == draws:
                    raise
                self._teardown()
                self._local_nodes, self.context, self.executor = [], None, None

    def _add(self, node):
        self._local_nodes.append(node)
        self.executor.add_node(node)

    def _spawn(self, n: NodeSpec, rejoin: bool = False):
        argv = [n.kind, n.participant, self.ns, json.dumps(n.options)] + (
            ["--rejoin"] if rejoin else [])
        log = None
        if self.log_dir:
            os.makedirs(self.log_dir, exist_ok=True)
            log = os.path.join(self.log_dir, f"{n.participant}.log")
        env = dict(os.environ, PYTHONPATH=child_pythonpath(os.environ))
        self.procs[n.participant] = node_server.start(argv, env, log, append=rejoin)

    def _on_signal(self, signum, _frame):
        """The first SIGINT/SIGTERM ends the run at the next frame boundary (the clock ticks
        no more frames; every node stops, the bag is closed); a second ends the process at
        once, its nodes with it, leaving a bag that `fspk bag recover` mends."""
        if self._stop or (self.clock is not None and self.clock.interrupted):
            for proc in self.procs.values():
                proc.kill()
            os._exit(128 + signum)
        if self.clock is not None:
            self.clock.interrupt(signum)
        else:
            self._stop = signum

    def _loop(self) -> RunResult:
        clock = self.clock
        clock.poll()
        while not clock.finished:
            self.executor.spin_until_future_complete(clock.finished_future, timeout_sec=0.2)
            self._check_children()
        # Let what is already on its way (last diagnostics, events) reach local nodes.
        from rclpy.task import Future
        self.executor.spin_until_future_complete(Future(), timeout_sec=0.3)
        return clock.result

    def _check_children(self):
        """A died node ends the run (policy abort), or is started again and rejoins the
        running frame from its last checkpoint (policy hold, up to `restarts` times)."""
        for name, proc in list(self.procs.items()):
            code = proc.exitcode
            if code is None or self.clock.finished:
                continue
            done = self.clock.roster.done_upto.get(name, -1)
            text = (f"{name}: process exited with status {code} at frame {done + 1} (its last "
                    f"completed: {done})")
            count = self.clock.result.restarts.get(name, 0)
            if self.clock_cfg.policy == "abort" or count >= self.restarts:
                self.clock._diagnose(2, text, [name])
                again = f" (restarted {count} times)" if count else ""
                self.clock._finish(False, text + again, name)
                return
            self.clock.result.restarts[name] = count + 1
            self.clock._diagnose(1, f"{text}; restarting it (policy hold, restart {count + 1} "
                                    f"of {self.restarts})", [name])
            self.clock.get_logger().warning(f"{text}; restarting it")
            node = next(n for n in self.nodes if n.participant == name)
            self._spawn(node, rejoin=node.on_roster)

    def _teardown(self):
        interrupted = bool(self._stop or (self.clock is not None and self.clock.interrupted))
        for proc in self.procs.values():
            proc.terminate()                           # SIGTERM: the node ends its run
        # interrupted, every process goes within 3 s of the signal: the nodes get 1 s
        deadline = time.monotonic() + (1.0 if interrupted else 5.0)
        for proc in self.procs.values():
            proc.join(timeout=max(0.1, deadline - time.monotonic()))
            if proc.exitcode is None:
                proc.kill()
                proc.join()
        if interrupted:
            node_server.stop()         # no process of the run outlives it
        if self.executor is not None:
            for node in self._local_nodes:
                self.executor.remove_node(node)
                node.destroy_node()
        if self.context is not None:
            import rclpy
            rclpy.try_shutdown(context=self.context)
