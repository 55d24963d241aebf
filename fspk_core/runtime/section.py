"""The section runtime: a thin rclpy node around a SectionModel (DESIGN §1, §2).

It subscribes to the frame tick and the model's inputs, fires for frame k only when it holds
every input at its required stamp (`InputGate`), has its participant's pure part compute the
frame (runtime/participant.py: commands, inputs checked, the step, outputs checked finite,
quantized when the frame asks for fixed point, encoded), publishes the outputs, then reports
Done k. Services turn requests into commands scheduled for a frame; an applied command is
published on `events` so that a run can be replayed. No physics here.
"""
from __future__ import annotations

import array
import gc
import json
import pickle
import time

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node

from fspk_core.runtime import ros
from fspk_core.runtime.cdr import CodecError, Ticks, done, frame_of, run_of
from fspk_core.runtime.participant import ParticipantCore
from fspk_core.runtime.presence import RunFilter
from fspk_core.contract.model import CommandError, FrameInfo, SectionModel, ServiceSpec
from fspk_core.contract.protocol import MAX_WINDOW, READY, InputGate, InputSpec
from fspk_core.contract.schedule import CommandSchedule
from fspk_core.contract.topics import TOPICS, full, scoped, topic_frame

FRAME_INPUT = InputSpec("frame", "frame", 0)
# how far ahead a service request may schedule its command (5.5 h at 50 Hz)
MAX_FRAMES_AHEAD = 1_000_000


class SectionNode(Node):
    """Runs `model` in the lockstep frame. `build(constants)` makes the model once the
    aircraft constants have arrived (None: `model` is given and needs no constants).
    `options`: declared as its ROS parameters once the model exists; with `tunable`, those
    the model says may change (SectionModel.tunable_options) are writable."""

    def __init__(self, model_cls: type[SectionModel], *, namespace: str = "/fspk",
                 build=None, model: SectionModel | None = None, participant: str | None = None,
                 context=None, run_events=(), finite_outputs: bool = True,
                 options: dict | None = None, tunable: bool = False):
        self.participant = participant or model_cls.name
        super().__init__(self.participant.replace("/", "_"), context=context,
                         **ros.node_options(namespace))
        ros.clock_from_frames(self)      # the node's clock: its frame ticks' time
        self.ns = namespace
        self.runs = RunFilter(self)       # the run it belongs to; others' messages ignored
        self._constants_of: dict[int, object] = {}   # constants heard before its run is known
        self.model_cls = model_cls
        self._build = build
        self.inputs = (FRAME_INPUT,) + tuple(model_cls.inputs)
        self.gate = InputGate(self.inputs)
        # the model in the frame, without ROS (runtime/participant.py)
        self.core = ParticipantCore(model_cls, self.participant, {
            t: topic_frame(namespace, t) for t in (*model_cls.outputs,
                                                   *model_cls.lagged_outputs)},
            run_events, finite_outputs)
        self.core.model = model
        self.next_k = 0
        self.ready_sent = False
        self.roster_seen = False      # READY waits for it: it says whether to checkpoint
        self.roster_version = 0       # a tick computed with a newer roster waits for it
        self.ended: str | None = None  # the clock announced the end of the run (why)
        self.checkpointing = False
        self.rejected = 0
        self._tunable: set[str] = set()     # options a running graph may change
        self._options = (options, tunable)
        self.error: str | None = None
        self._world = topic_frame(namespace, "events")
        self._ticks = Ticks()
        self._t_ns = 0                # simulated time of the frame last computed
        self.joining = False
        self.join_command = ""        # how this participant is started (a join tells the clock)
        self.rejoining = False
        # the frames it computed: from the first, in order (a count, not a list: a list of
        # every frame grew a run's memory by ~0.4 kB a frame over its nodes, #38)
        self.first_computed: int | None = None
        self.frames_computed = 0
        self._wire_data()
        self._wire_protocol()
        self._ready_timer = ros.wall_timer(self, 0.02, self._announce)
        self._last_progress = time.monotonic()
        ros.wall_timer(self, 0.5, self._report_waiting)
        if self.model is not None:
            self._declare_options()

    @property
    def model(self) -> SectionModel | None:
        return self.core.model

    @property
    def commands(self) -> CommandSchedule:
        return self.core.commands

    def _wire_data(self):
        """The model's inputs and outputs, raw: fspk_core.runtime.cdr reads and writes the
        bytes (rclpy's message objects cost more than a model at N = 1)."""
        namespace, model_cls = self.ns, self.model_cls
        for inp in self.inputs:
            self.create_subscription(ros.msg_class(TOPICS[inp.topic]), full(namespace, inp.topic),
                                     lambda raw, t=inp.topic: self._on_input(t, raw),
                                     ros.DATA_QOS if inp.topic != "frame" else ros.PROTOCOL_QOS,
                                     raw=True)
        self._pub = {}
        for topic in (*model_cls.outputs, *model_cls.lagged_outputs):
            cls = ros.msg_class(TOPICS[topic])
            self._pub[topic] = self.create_publisher(cls, full(namespace, topic), ros.DATA_QOS)

    def _wire_protocol(self):
        """Done, checkpoints, events and diagnostics out; the roster and the constants in;
        the model's services; the clock's join service."""
        namespace = self.ns
        from fspk_msgs.msg import AircraftConstants, Checkpoint, Done, Event, Roster
        self._done_pub = self.create_publisher(Done, full(namespace, "done"), ros.PROTOCOL_QOS)
        self._ckpt_pub = self.create_publisher(Checkpoint, full(namespace, "checkpoint"),
                                               ros.PROTOCOL_QOS)
        self._ckpt_cls = Checkpoint
        self._event_pub = self.create_publisher(Event, full(namespace, "events"), ros.EVENT_QOS)
        self._diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", ros.VOLATILE_QOS)
        self._event_cls = Event
        self.create_subscription(Roster, full(namespace, "roster"), self._on_roster,
                                 ros.LATCHED_QOS)
        if self.model is None:
            self.create_subscription(AircraftConstants, full(namespace, "constants"),
                                     self._on_constants, ros.LATCHED_QOS)
        for svc in self.model_cls.services:
            self.create_service(ros.msg_class(svc.srv_type), full(namespace, svc.name),
                                lambda req, resp, s=svc: self._on_service(s, req, resp))
        from fspk_msgs.srv import JoinRoster
        self._join_client = self.create_client(JoinRoster, full(namespace, "clock/join"))
        self._join_cls = JoinRoster

    # ---- start-up -------------------------------------------------------------------
    def _on_constants(self, msg):
        if self.model is not None:
            return
        if not self.runs.mine(msg.run, "constants"):
            if self.runs.run is None:             # a joiner: its run comes with the roster
                self._constants_of[int(msg.run)] = msg
            return
        try:
            self.core.model = self._build(msg)
        except Exception as e:  # a bad data set: say so on Done, the clock ends the run
            self.error = f"{self.participant}: cannot build the model: {e}"
            self.get_logger().error(self.error)
            self._send_done(READY)
            return
        self._declare_options()

    def _declare_options(self):
        options, tunable = self._options
        if options is not None:
            self.declare_options(options, self.model.tunable_options(options) if tunable
                                 else ())

    def _on_roster(self, msg):
        if (msg.end and self.runs.run is None) or not self.runs.adopt(msg.run):
            return
        if self.model is None and self.runs.run in self._constants_of:
            self._on_constants(self._constants_of.pop(self.runs.run))
        self.roster_seen = True
        self.roster_version = max(self.roster_version, int(msg.version))
        if msg.end:
            self.ended = msg.reason or "the run ended"
            return
        self.checkpointing = bool(msg.checkpoint)
        live = {}
        for provides in msg.provides:
            for topic in filter(None, provides.split(",")):
                live[topic] = int(msg.frame)
        for inp in self.inputs:
            if inp.optional:
                if inp.topic in live:
                    self.gate.live_from.setdefault(inp.topic, live[inp.topic])
                else:
                    self.gate.live_from.pop(inp.topic, None)
        self._pump()

    def _announce(self):
        if self.ready_sent or self.model is None or not self.roster_seen:
            return
        if self.joining or self.rejoining:    # ask the clock for the frame to start at
            if not self._join_client.service_is_ready():
                return
            self._ready_timer.cancel()
            req = self._join_cls.Request(participant=self.participant, join=self.joining,
                                         rejoin=self.rejoining, run=self.runs.run,
                                         command=self.join_command,
                                         provides=list(self.model_cls.outputs)
                                         + list(self.model_cls.lagged_outputs))
            self._join_client.call_async(req).add_done_callback(self._joined)
            return
        self.ready_sent = True
        self._ready_timer.cancel()
        # What start-up built (modules, tables, the model) leaves the garbage collector's
        # sight: a full collection then scans only what frames allocate, and pauses a
        # frame for a few ms instead of tens (docs/performance.md).
        gc.freeze()
        self._send_done(READY)
        self._pump()

    def _joined(self, future):
        resp = future.result()
        if not resp.ok:
            self.error = f"{self.participant}: join refused: {resp.message}"
            self.get_logger().error(self.error)
            return
        self.next_k = int(resp.frame)
        if self.rejoining:
            # Back in the running frame: lag-1 inputs of the first frame are real (the
            # producers' transient-local history holds them), so first_frame stays 0.
            if len(resp.checkpoint):
                self._restore(bytes(resp.checkpoint))
                for k in sorted(self.core.recent):
                    for topic, raw in self.core.recent[k]:
                        self._pub[topic].publish(raw)
            self.get_logger().info(f"{self.participant}: rejoined at frame {self.next_k}")
        else:
            self.gate.first_frame = self.next_k
        self.ready_sent = True
        self._pump()

    def join(self, command: str = ""):
        """Join a running graph (`fspk node`, a node of the user's own): the clock gives
        the first frame to compute, frame 0 when the run expects this participant.
        `command`: how it is started, for the run's record."""
        self.joining, self.join_command = True, command

    def rejoin(self):
        """This process replaces one of the same participant that died (policy hold): it
        resumes from the clock's last checkpoint of it instead of starting at frame 0."""
        self.rejoining = True

    def _checkpoint(self, k: int):
        msg = self._ckpt_cls()
        msg.frame, msg.participant, msg.run = k, self.participant, self.runs.run
        msg.state = array.array("B", pickle.dumps(self.core.state(),
                                                  protocol=pickle.HIGHEST_PROTOCOL))
        self._ckpt_pub.publish(msg)

    def _restore(self, blob: bytes):
        self.core.restore(pickle.loads(blob))

    def leave(self):
        """Leave the roster (a participant that joined at run time)."""
        req = self._join_cls.Request(participant=self.participant, join=False)
        return self._join_client.call_async(req)

    # ---- frames ---------------------------------------------------------------------
    def _on_input(self, topic: str, raw: bytes):
        try:
            stamp = frame_of(raw)
            if not self.runs.mine(run_of(raw), topic):
                return
        except CodecError as e:                    # not CDR a user's node could send
            self._reject(topic, "frame", f"unreadable message: {e}")
            return
        if (topic in self.gate.untrusted and stamp >= self.next_k + MAX_WINDOW
                and not (self.rejoining and not self.ready_sent)):
            # Until this node is done with next_k the clock ticks at most next_k - 1 + window,
            # so no producer can be further ahead (a restarted node learns its frame from the
            # clock; until then it only buffers).
            self._reject(topic, "frame", f"stamped {stamp}, ahead of frame {self.next_k} by "
                                         f"more than the clock's window")
            return
        if self.gate.held(topic, stamp) == raw or (topic not in self.gate.untrusted
                                                   and self.gate.stale(stamp)):
            return              # a restarted producer redoing or resending a frame (hold)
        reason = self.gate.put(topic, stamp, raw)
        if reason:
            self._reject(topic, "frame", reason)
        self._pump()

    def _report_waiting(self):
        """Say what a participant that holds frame k's tick still waits for (an input that
        never comes stamped right is named here, not only the late participant)."""
        if (not self.ready_sent or self.error or self.model is None
                or time.monotonic() - self._last_progress < 1.0):
            return
        k = self.next_k
        missing = self.gate.missing(k)
        if missing and not missing[0].startswith("frame@"):   # the tick is here, an input not
            self._diagnose(DiagnosticStatus.WARN, f"{self.participant} at frame {k} waits for "
                           f"{', '.join(missing)}", missing)

    def _pump(self):
        while (self.ready_sent and self.error is None and self.model is not None
               and self.gate.ready(self.next_k) and self._roster_current(self.next_k)):
            self._compute(self.next_k)
            if self.first_computed is None:
                self.first_computed = self.next_k
            self.frames_computed += 1
            self.next_k += 1
            self._last_progress = time.monotonic()

    def _roster_current(self, k: int) -> bool:
        """Frame k's tick names the roster it goes with; a join just before it may still be
        on its way here (another topic), and with it the first frame of an optional input."""
        tick = self._ticks.values(k, self.gate.held("frame", k))
        return tick["roster_version"] <= self.roster_version

    def _compute(self, k: int):
        start = time.perf_counter()
        got = self.gate.take(k)
        f = self._ticks.values(k, got.pop("frame"))
        frame = FrameInfo(k=k, t=f["t"], dt=f["dt"], mode=f["mode"],
                          fixed_point=f["fixed_point"], run_frame=f["run_frame"])
        t_ns = f["header.stamp.sec"] * 1_000_000_000 + f["header.stamp.nanosec"]
        self._t_ns = t_ns
        ros.set_sim_time(self, t_ns)
        out = self.core.compute(frame, got, t_ns, int(round(f["dt"] * 1e9)), self.runs.run)
        for what, *detail in out.happened:
            if what == "event":
                self._event(k, *detail)
            else:
                self._reject(*detail, k)
        if out.error:
            self.error = out.error
            self.get_logger().error(out.error + "\n" + out.trace)
            self._send_done(k)
            return
        for topic, raw in out.encoded:
            self._pub[topic].publish(raw)
        self.after_frame(frame, t_ns)
        if self.checkpointing:
            self.core.keep_recent(k, out.encoded)
            self._checkpoint(k)
        self._send_done(k, time.perf_counter() - start, out.overflows, out.end)

    def after_frame(self, frame: FrameInfo, t_ns: int):
        """Called once a frame's outputs are out, before its Done: a node that publishes
        more than its model's topics (fspk_ros: standard messages) does it here."""

    def _send_done(self, k: int, compute_s: float = 0.0, overflows: int = 0, end: str = ""):
        self._done_pub.publish(done(k, self.participant, compute_s, overflows,
                                    self.error or "", end, stamp_ns=self._t_ns,
                                    frame_id=self._world, run=self.runs.run or 0))

    # ---- parameters -----------------------------------------------------------------
    def declare_options(self, options: dict, tunable=()):
        """The node's options as ROS parameters with descriptors: numbers and switches typed,
        structured ones as JSON text; read-only but the `tunable` ones, which a running
        graph may change (`ros2 param set`, set_parameters): applied at the next frame and
        published on `events`, so `fspk replay` applies them again at the same frame."""
        from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, ParameterType
        self._tunable = set(tunable)
        for name, value in options.items():
            if isinstance(value, bool):
                kind = ParameterType.PARAMETER_BOOL
            elif isinstance(value, int):
                kind = ParameterType.PARAMETER_INTEGER
            elif isinstance(value, float):
                kind = ParameterType.PARAMETER_DOUBLE
            else:
                kind, value = ParameterType.PARAMETER_STRING, json.dumps(value, sort_keys=True)
            ro = name not in self._tunable
            desc = ParameterDescriptor(
                type=kind, read_only=ro, description=f"{self.model_cls.__name__} option "
                f"{name}" + (" (fixed for the run)" if ro else " (changes at the next frame)"))
            if kind == ParameterType.PARAMETER_DOUBLE and name.endswith("_s"):
                # seconds: >= 0, as the scenario's options (check_options)
                desc.floating_point_range = [FloatingPointRange(from_value=0.0,
                                                                to_value=1.0e9)]
            self.declare_parameter(name, value, desc)
        self.add_on_set_parameters_callback(self._on_set_parameters)

    def _on_set_parameters(self, params):
        from rcl_interfaces.msg import SetParametersResult
        changes = {}
        for p in params:
            if p.name == "use_sim_time":
                continue
            why = self._parameter_refusal(p)
            if why:
                self.get_logger().warning(f"parameter {p.name} = {p.value!r} refused: {why}")
                return SetParametersResult(successful=False, reason=why)
            changes[p.name] = p.value
        if changes:
            self.schedule(self.next_k, "parameter", changes)
        return SetParametersResult(successful=True)

    def _parameter_refusal(self, p) -> str:
        if p.name not in self._tunable:
            return f"{p.name} cannot change during a run"
        # (the type: rclpy refuses another than the descriptor's, naming both)
        if isinstance(p.value, float) and not np.isfinite(p.value):
            return f"{p.name} must be finite, got {p.value}"
        return ""

    # ---- commands -------------------------------------------------------------------
    def _on_service(self, svc: ServiceSpec, req, resp):
        args = {name: _plain(getattr(req, name))
                for name in req.get_fields_and_field_types() if name != "frame"}
        frame = int(getattr(req, "frame", 0)) or self.next_k
        resp.frame = frame
        try:
            if self.model is None:
                raise CommandError(f"{self.participant} is not ready (no aircraft constants)")
            if frame < self.next_k:
                raise CommandError(f"frame {frame} is already computed (next: {self.next_k})")
            if frame > self.next_k + MAX_FRAMES_AHEAD:
                raise CommandError(f"frame {frame} is more than {MAX_FRAMES_AHEAD} frames "
                                   f"ahead of the next ({self.next_k}); 0 = the next frame")
            self.model.check_command(svc.kind, args)
        except CommandError as e:
            resp.ok, resp.message = False, str(e)
            for key, value in getattr(e, "fields", {}).items():
                setattr(resp, key, value)
            return resp
        self.schedule(frame, svc.kind, args)
        resp.ok, resp.message = True, f"{svc.kind} at frame {frame}"
        return resp

    def schedule(self, frame: int, kind: str, args: dict):
        self.commands.at(frame, (kind, args))

    def _event(self, k: int, kind: str, args: dict):
        ev = self._event_cls()
        ros.stamp(ev.header, self._t_ns, self._world)
        ev.frame, ev.run, ev.source, ev.kind = k, self.runs.run, self.participant, kind
        ev.detail = json.dumps(args, sort_keys=True)
        self._event_pub.publish(ev)

    def _reject(self, topic: str, field: str, reason: str, k: int | None = None):
        self.rejected += 1
        text = f"{full(self.ns, topic)}: field {field}: {reason}; rejected"
        if k is not None:
            self._event(k, "reject", {"topic": topic, "field": field, "reason": reason})
        self._diagnose(DiagnosticStatus.WARN, text, [topic], field=field)
        self.get_logger().warning(text)

    def _diagnose(self, level, text: str, topics, field: str = ""):
        arr = DiagnosticArray()
        ros.stamp(arr.header, self._t_ns, self._world)
        st = DiagnosticStatus(level=level, name=scoped(self.ns, self.participant), message=text,
                              hardware_id="fspk")
        st.values = [KeyValue(key="topic", value=",".join(topics)),
                     KeyValue(key="field", value=field),
                     KeyValue(key="rejected_total", value=str(self.rejected))]
        arr.status = [st]
        self._diag_pub.publish(arr)


def _plain(v):
    if hasattr(v, "tolist"):
        return v.tolist()
    if isinstance(v, (list, tuple)):
        return list(v)
    return v


def model_node(kind: str):
    """(make_node, participant_spec) of a section or plug-in kind: its model built by the
    assembly (fspk_core.assembly) from the aircraft constants once they arrive (at once, a
    plug-in that takes none), its options the node's ROS parameters; a plug-in's options that
    it keeps as attributes may change during a run."""
    from fspk_core.assembly.sections import (IMPLEMENTATIONS, build, declared_options,
                                             model_class, needs_constants)
    from fspk_core.contract.protocol import ParticipantSpec
    from fspk_core.data.aircraft import Constants
    model_cls = model_class(kind)

    def make_node(namespace, participant, options, context):
        options = dict(options)
        run_events = options.pop("events", ())            # the scenario's, by RUN frame
        replayed = options.pop("frame_events", ())        # fspk replay's, by frame
        made = dict(model=None, build=None)
        if needs_constants(kind):
            made["build"] = lambda msg: build(kind, Constants.from_lists(
                msg.aircraft, msg.source, msg.names, msg.values), options)
        else:
            made["model"] = build(kind, None, options)
        node = SectionNode(model_cls, namespace=namespace, participant=participant,
                           context=context, run_events=run_events,
                           options=declared_options(kind, options),
                           tunable=kind not in IMPLEMENTATIONS, **made)
        for frame, cmd, args in replayed:
            node.schedule(int(frame), cmd, args)
        return node

    def participant_spec(participant, options):
        return ParticipantSpec(participant, tuple(model_cls.inputs), tuple(model_cls.outputs),
                               tuple(model_cls.lagged_outputs))
    return make_node, participant_spec
