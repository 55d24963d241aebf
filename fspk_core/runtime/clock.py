"""The lockstep clock node (DESIGN §2): owns simulated time, ticks frames, collects Done —
the rclpy adapter around the frame protocol's pure parts: who takes part and how far each
has got (contract.roster) and which mode each frame has and when the run ends
(contract.schedule, the same scheduler `fspk batch` drives).

Frame k is published once every roster participant has reported Done for k - window
(window 1 = strict lockstep; 2 lets the next frame's head overlap this frame's tail —
each node still computes from exactly the stamped inputs, so results do not change).
Pacing, deadlines, the heartbeat, joins and interrupts are this node's; the runner drives
`poll()`; whoever spins the executor calls it between spins.
"""
from __future__ import annotations

import array
import json
import time
from dataclasses import dataclass, field

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node
from rosgraph_msgs.msg import Clock

from fspk_core.runtime import ros
from fspk_core.runtime.cdr import codec
from fspk_core.runtime.presence import RunFilter
from fspk_core.contract.protocol import (DEFAULT_DEADLINE_S, MAX_WINDOW,
                                         MODE_HOLD, MODE_NAMES, READY, ProtocolError)
from fspk_core.contract.roster import Roster
from fspk_core.contract.schedule import FrameScheduler, Schedule
from fspk_core.contract.topics import clock_topic, full, scoped, topic_frame


@dataclass
class ClockConfig:
    dt: float = 0.02
    roster: dict[str, list[str]] = field(default_factory=dict)  # participant -> provides
    depends: dict[str, set[str]] = field(default_factory=dict)  # same-frame producers
    # the frames' modes and the end (contract.schedule), and the frames in flight (window)
    schedule: Schedule = field(default_factory=Schedule)
    rate: float = 0.0             # 0 as fast as possible, 1 real time, F a factor
    deadline_s: float = DEFAULT_DEADLINE_S   # wall-clock time a frame may take before it is late
    policy: str = "abort"         # "abort" ends the run when a participant is late; "hold"
    fixed_point: bool = False
    start_timeout_s: float = 60.0
    # participants from outside the launch (`fspk run --expect`, a scenario's `external:`):
    # name -> the topics it must provide (None: whatever it declares). The first frame waits
    # until each has joined, for join_timeout_s; a join nobody expected is refused unless
    # allow_join (then it joins at the next frame).
    expected: dict[str, list[str] | None] = field(default_factory=dict)
    join_timeout_s: float = 60.0
    allow_join: bool = False
    run_id: int = 1               # the run's identity (contract.presence.new_run_id)

    def check(self):
        if not (self.dt > 0 and self.dt <= 1.0):
            raise ProtocolError(f"clock: dt must be in (0, 1] s, got {self.dt}")
        if not 1 <= self.schedule.window <= MAX_WINDOW:
            raise ProtocolError(f"clock: window must be 1..{MAX_WINDOW}, "
                                f"got {self.schedule.window}")
        if self.policy not in ("abort", "hold"):
            raise ProtocolError(f"clock: policy must be 'abort' or 'hold', got {self.policy!r}")
        if self.rate < 0:
            raise ProtocolError(f"clock: rate must be >= 0, got {self.rate}")
        if not self.roster:
            raise ProtocolError("clock: the roster is empty")
        clash = sorted(set(self.expected) & set(self.roster))
        if clash:
            raise ProtocolError(f"clock: expected participant(s) {', '.join(clash)} are "
                                f"already on the roster (names must be unique)")
        if self.schedule.run_frames is not None and self.schedule.run_frames < 0:
            raise ProtocolError(f"clock: run_frames must be >= 0, got "
                                f"{self.schedule.run_frames}")
        if not 0 < self.run_id < 2**32:
            raise ProtocolError(f"clock: run_id must be a non-zero uint32, got {self.run_id}")
        if not self.join_timeout_s > 0:
            raise ProtocolError(f"clock: join timeout must be > 0 s, got {self.join_timeout_s}")


@dataclass
class RunResult:
    ok: bool = False
    reason: str = ""
    culprit: str = ""
    frames: int = 0               # frames completed (every participant done)
    run_frames: int = 0
    first_run_frame: int | None = None
    overflows: dict[str, int] = field(default_factory=dict)
    overruns: int = 0
    restarts: dict[str, int] = field(default_factory=dict)   # policy hold: died and back
    crash: str = ""               # the crash that ended the flight (Done.end), if any
    lateness_s: list[float] = field(default_factory=list)
    wall_s: float = 0.0
    interrupted: int = 0          # the signal that ended the run (SIGINT, SIGTERM; SIGKILL: a
                                  # killed run's recovered bag), if one did
    foreign: dict[str, int] = field(default_factory=dict)  # messages of other runs ignored


class ClockNode(Node):
    def __init__(self, config: ClockConfig, *, namespace: str = "/fspk", context=None):
        config.check()
        super().__init__("clock", context=context, **ros.node_options(namespace))
        ros.clock_from_frames(self)      # the node's clock: the time it publishes
        self.cfg = config
        self.ns = namespace
        self.run_id = config.run_id
        self.runs = RunFilter(self, config.run_id)
        self.interrupted = 0              # the signal that ends the run (interrupt)
        self.refused = ""                 # another clock holds the namespace (refuse)
        self.may_start = lambda: True     # whether frame 0 may go (the launcher's claim)
        self._interrupt_wall = 0.0
        self.dt_ns = int(round(config.dt * 1e9))
        # who takes part and how far each has got (contract.roster)
        self.roster = Roster(config.roster, config.expected, config.allow_join)
        self.next_k = 0
        # the frames' modes and the run's end (contract.schedule: the batch's too)
        self.sched = FrameScheduler(config.schedule)
        self._next_t_ns = 0                  # simulated time: it stands still in HOLD
        self._last_t_ns = 0
        self._end_culprit = ""
        self.published_at: dict[int, float] = {}
        self._t_ns_of: dict[int, int] = {}     # simulated time of the frames in flight
        self.result = RunResult()
        self.finished = False
        self._wall0 = None
        self._pace0 = None          # (frame, wall time) pacing is measured from
        self._last_late_report = 0.0
        self._t_start = time.monotonic()
        self._world = topic_frame(namespace, "frame")
        self.roster_version = 0
        self._waiting_report = 0.0
        # the 1 Hz heartbeat on /diagnostics: per participant, since the last one
        self._beat_every = max(1, int(round(1.0 / config.dt)))
        self._next_beat = self._beat_every - 1
        self._beat_wall = time.monotonic()
        self._compute: dict[str, list[float]] = {}
        self._wire()
        from rclpy.task import Future
        self.finished_future = Future()
        self._timer = None
        self._set_timer()
        self._publish_roster(0)

    def _wire(self):
        """Frames, /clock, the roster, events and diagnostics out; Done, checkpoints (policy
        hold) and the trim (the trim gate) in; the control and join services."""
        from fspk_msgs.msg import Checkpoint, Done, Event, Frame, TrimValues
        from fspk_msgs.msg import Roster as RosterMsg
        from fspk_msgs.srv import ClockControl, JoinRoster
        namespace, config = self.ns, self.cfg
        self._roster_cls = RosterMsg
        self._event_cls = Event
        self.event_pub = self.create_publisher(Event, full(namespace, "events"), ros.EVENT_QOS)
        self.frame_pub = self.create_publisher(Frame, full(namespace, "frame"), ros.PROTOCOL_QOS)
        self.roster_pub = self.create_publisher(RosterMsg, full(namespace, "roster"),
                                                ros.LATCHED_QOS)
        self.clock_pub = self.create_publisher(Clock, clock_topic(namespace), ros.VOLATILE_QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", ros.VOLATILE_QOS)
        self._done_codec, self._frame_codec = codec("fspk_msgs/msg/Done"), codec(
            "fspk_msgs/msg/Frame")
        self.create_subscription(Done, full(namespace, "done"), self._on_done, ros.PROTOCOL_QOS,
                                 raw=True)
        if config.policy == "hold":
            self.create_subscription(Checkpoint, full(namespace, "checkpoint"),
                                     self._on_checkpoint, ros.PROTOCOL_QOS)
        if config.schedule.trim_gate:
            self.create_subscription(TrimValues, full(namespace, "airframe/trim"),
                                     self._on_trim, ros.DATA_QOS)
        self.create_service(ClockControl, full(namespace, "clock/control"), self._on_control)
        self.create_service(JoinRoster, full(namespace, "clock/join"), self._on_join)

    def _set_timer(self):
        """Pacing needs a fine tick; free-running only deadline checks."""
        if self._timer is not None:
            self.destroy_timer(self._timer)
        self._timer = ros.wall_timer(self, 0.001 if self.cfg.rate > 0 else 0.02, self.poll)

    # ---- inputs ---------------------------------------------------------------------
    def _on_done(self, raw):
        if not self.runs.mine_raw(raw, full(self.ns, "done")):
            return
        msg = self._done_codec.values(raw)
        name = msg["participant"]
        roster = self.roster
        if name not in roster:
            return
        if msg["error"]:
            self._finish(False, msg["error"], name)
            return
        k = msg["frame"]
        if msg["end"] and self.sched.end_flight(k):
            self.result.crash, self._end_culprit = msg["end"], name
        # Only the slowest participant's Done can complete a frame: the others' need no poll
        # (the clock's timer polls for deadlines anyway).
        slowest = roster.slowest(name)
        if roster.done(name, k):
            self._compute.setdefault(name, []).append(msg["compute_s"])
            if msg["overflows"]:
                self.result.overflows[name] = (self.result.overflows.get(name, 0)
                                               + msg["overflows"])
        if slowest or k == READY or msg["end"]:
            self.poll()

    def _on_checkpoint(self, msg):
        name = msg.participant
        if not self.runs.mine(msg.run, full(self.ns, "checkpoint"), name):
            return
        self.roster.checkpoint(name, int(msg.frame), bytes(msg.state))


    @property
    def next_t(self) -> float:
        """Simulated time of the next frame to tick [s]."""
        return self._next_t_ns * 1e-9

    def refuse(self, text: str):
        """Another clock holds the namespace (heard after the claim, before frame 0): the run
        ends without a frame; the launcher raises RunRefused with `text`."""
        if self.next_k == 0 and not self.finished:
            self.refused = text
            self._finish(False, text, "clock")

    def interrupt(self, signum: int):
        """A signal (SIGINT, SIGTERM): no frame is ticked after this; the run ends once the
        frames already ticked are done, or after 1 s whatever they do. Safe in a signal
        handler (it only sets state; the clock's own callbacks act on it)."""
        if not self.interrupted:
            self.interrupted = signum
            self._interrupt_wall = time.monotonic()

    def _on_trim(self, msg):
        if not self.runs.mine(msg.run, full(self.ns, "airframe/trim")):
            return
        self.sched.trim(int(msg.frame), msg.converged)
        self.poll()

    def _on_control(self, req, resp):
        c = type(req)
        resp.ok, resp.message, resp.frame = True, "", self.next_k
        if req.command == c.START:
            self.sched.start()
        elif req.command == c.HOLD:
            self.sched.pause()
        elif req.command == c.RESUME:
            self.sched.resume()
        elif req.command == c.STEP:
            self.sched.step(req.steps)
        elif req.command == c.RESET:
            self.sched.reset(self.next_k)
        elif req.command == c.PACING:
            if req.rate < 0:
                resp.ok, resp.message = False, f"rate must be >= 0, got {req.rate}"
            else:
                self.cfg.rate = float(req.rate)
                self._pace0 = None
                self._set_timer()
        elif req.command == c.STOP:
            self.sched.stop()
        else:
            resp.ok, resp.message = False, f"unknown command {req.command}"
        resp.message = resp.message or f"ok at frame {self.next_k}"
        self.poll()
        return resp

    def _on_join(self, req, resp):
        name = req.participant
        if req.run and req.run != self.run_id:
            # another run's participant (a service request reaches every server of the name)
            resp.ok, resp.message = False, (f"{name!r} asks to join run {req.run:08x}; this "
                                            f"clock flies run {self.run_id:08x}")
            return resp
        if req.rejoin:
            self._rejoin(name, resp)
        elif req.join:
            refused = self.roster.join_refusal(name, list(req.provides), self.finished)
            if refused:
                resp.ok, resp.message = False, refused
                self._announce_join("join_refused", name, refused, DiagnosticStatus.ERROR)
                return resp
            first = self.next_k
            self.roster.join(name, list(req.provides), first)
            self._publish_roster(first)
            resp.ok, resp.message, resp.frame = True, f"{name} joins at frame {first}", first
            late = "" if name in self.cfg.expected else " (not expected: late joins allowed)"
            self._announce_join("join", name, resp.message + late, DiagnosticStatus.OK,
                                provides=list(req.provides), command=req.command)
        else:
            if name not in self.roster:
                resp.ok, resp.message = False, f"{name!r} is not on the roster"
                return resp
            self.roster.leave(name)
            self._publish_roster(self.next_k)
            resp.ok, resp.message, resp.frame = True, f"{name} left at frame {self.next_k}", \
                self.next_k
            self._announce_join("leave", name, resp.message, DiagnosticStatus.OK)
        self.poll()
        return resp

    def _announce_join(self, kind: str, name: str, text: str, level, **detail):
        """A join, a refused join or a leave: on `events` (so the bag has it) and
        /diagnostics, and in the log."""
        ev = self._event_cls()
        self._stamp(ev.header)
        ev.frame, ev.run, ev.source, ev.kind = self.next_k, self.run_id, "clock", kind
        ev.detail = json.dumps({"participant": name, "message": text, **detail},
                               sort_keys=True)
        self.event_pub.publish(ev)
        self._diagnose(level, text, [name])
        line = f"{kind.replace('_', ' ')}: {text}"
        # (rclpy: one call site logs at one severity)
        if level == DiagnosticStatus.ERROR:
            self.get_logger().error(line)
        else:
            self.get_logger().info(line)

    def _rejoin(self, name: str, resp):
        """A restarted participant comes back: it resumes after its newest checkpoint of a
        completed frame (redoing, identically, any frame after it), or at its first frame."""
        if self.cfg.policy != "hold":
            resp.ok, resp.message = False, "rejoin needs policy hold"
        else:
            try:
                first, state = self.roster.rejoin(name)
            except ValueError as e:
                resp.ok, resp.message = False, str(e)
            else:
                resp.ok, resp.frame = True, first
                resp.message = f"{name} rejoins at frame {first}"
                if state is not None:
                    resp.checkpoint = array.array("B", state)
                self._diagnose(DiagnosticStatus.OK, resp.message, [name])
        if not resp.ok:
            self.get_logger().error(f"rejoin of {name!r} refused: {resp.message}")
        return resp

    # ---- the frame loop -------------------------------------------------------------
    def poll(self):
        """Publish every frame that may go now; check deadlines. Returns seconds until
        the next pacing instant (or a short idle interval)."""
        wait = 0.05
        while not self.finished:
            if self.interrupted:
                self._end_interrupted()
                break
            if self.next_k == 0 and not (self.may_start() and self._expected_joined()):
                break
            if not self.roster.all_ready():
                if time.monotonic() - self._t_start > self.cfg.start_timeout_s:
                    missing = self.roster.not_ready()
                    self._finish(False, f"not ready after {self.cfg.start_timeout_s:.0f} s: "
                                        f"{', '.join(missing)}", missing[0])
                break
            if self._wall0 is None:
                self._wall0 = time.monotonic()
            completed = self.roster.completed()
            self.result.frames = completed + 1
            if completed >= self._next_beat:
                self._heartbeat(completed)
            if self.sched.crashed(completed):
                self._finish(False, self.result.crash, self._end_culprit)
                break
            if self.sched.complete(completed, self.next_k):
                self._finish(True, "completed")
                break
            if self.next_k - completed > self.cfg.schedule.window:
                break
            due = self._due(self.next_k)
            now = time.monotonic()
            if due is not None and now < due:
                wait = due - now
                break
            mode = self.sched.mode_for(self.next_k)
            self.result.first_run_frame = self.sched.first_run_frame
            if mode is None:
                if self.sched.failure:
                    self._finish(False, self.sched.failure, "airframe")
                break
            if due is not None:
                late = now - due
                self.result.lateness_s.append(late)
                if late > self.cfg.dt:
                    self.result.overruns += 1
            self._publish_frame(self.next_k, mode)
            self.next_k += 1
        self._check_deadline()
        return wait

    def _end_interrupted(self):
        """After a signal: finish once every frame ticked is done, or 1 s after the signal."""
        completed = self.roster.completed()
        self.result.frames = completed + 1
        waited = time.monotonic() - self._interrupt_wall
        if completed >= self.next_k - 1 or waited > 1.0 or not self.roster.all_ready():
            name = {2: "SIGINT", 15: "SIGTERM"}.get(self.interrupted, f"signal {self.interrupted}")
            # the boundary it stopped at: frame k = completed + 1 (frames 0..k-1 flown) and its
            # time t_k, the one that frame would have had
            k = completed + 1
            t = (self._t_ns_of[completed] + self.dt_ns) * 1e-9 if completed >= 0 else 0.0
            self.result.interrupted = self.interrupted
            self._finish(False, f"interrupted at frame {k} (t = {t:.2f} s) by {name}", "")

    def _expected_joined(self) -> bool:
        """Before frame 0: have all expected participants joined? Says whom it waits for
        every few seconds, and ends the run naming who never came."""
        missing = self.roster.missing_expected()
        if not missing:
            return True
        waited = time.monotonic() - self._t_start
        if waited > self.cfg.join_timeout_s:
            self._finish(False, f"expected participant(s) never joined within "
                                f"{self.cfg.join_timeout_s:g} s: {', '.join(missing)}",
                         missing[0])
        elif waited - self._waiting_report >= 5.0 or not self._waiting_report:
            self._waiting_report = max(waited, 1e-9)
            text = (f"waiting for {', '.join(missing)} to join {full(self.ns, 'clock/join')} "
                    f"({waited:.0f} of {self.cfg.join_timeout_s:g} s)")
            self.get_logger().info(text)
            self._diagnose(DiagnosticStatus.WARN, text, missing)
        return False

    def _due(self, k: int):
        rate = self.cfg.rate if not self.sched.hold else max(self.cfg.rate, 1.0)
        if rate <= 0:
            self._pace0 = None
            return None
        if self._pace0 is None:
            self._pace0 = (k, time.monotonic())
        k0, w0 = self._pace0
        return w0 + (k - k0) * self.cfg.dt / rate

    def _publish_frame(self, k: int, mode: int):
        # Simulated time advances by dt with every frame but a HOLD one: paused, the graph
        # still ticks (its nodes republish), while /clock and the stamps stand still.
        if mode == MODE_HOLD and k > 0:
            t_ns = self._last_t_ns
        else:
            t_ns, self._next_t_ns = self._next_t_ns, self._next_t_ns + self.dt_ns
        self._last_t_ns = t_ns
        run_frame = self.sched.ticked(k, mode)
        self.result.run_frames = self.sched.run_frame
        c = self._frame_codec
        raw = c.encode(c.plain(k, t_ns, {"t": t_ns * 1e-9, "dt": self.cfg.dt, "mode": mode,
                                         "fixed_point": self.cfg.fixed_point,
                                         "run_frame": run_frame,
                                         "roster_version": self.roster_version},
                               self._world, self.run_id))
        self.published_at[k] = time.monotonic()
        self.published_at.pop(k - 64, None)
        self._t_ns_of[k] = t_ns
        self._t_ns_of.pop(k - 64, None)
        self.frame_pub.publish(raw)
        clock = Clock()
        clock.clock.sec, clock.clock.nanosec = divmod(t_ns, 1_000_000_000)
        self.clock_pub.publish(clock)
        ros.set_sim_time(self, t_ns)

    def _publish_roster(self, first_frame: int, end: str = ""):
        self.roster_version += 1
        msg = self._roster_cls()
        self._stamp(msg.header)
        msg.version, msg.end, msg.reason = self.roster_version, bool(end), end
        msg.frame, msg.run = first_frame, self.run_id
        msg.participants = list(self.roster.provides)
        msg.provides = [",".join(p) for p in self.roster.provides.values()]
        msg.checkpoint = self.cfg.policy == "hold"
        self.roster_pub.publish(msg)

    def _check_deadline(self):
        if self.finished or not self.roster.provides or not self.roster.all_ready():
            return
        oldest = self.roster.completed() + 1
        sent = self.published_at.get(oldest)
        if sent is None:
            return
        now = time.monotonic()
        if now - sent <= self.cfg.deadline_s:
            return
        late = self.roster.late(oldest)
        # The culprits are the late ones not themselves waiting for a late producer.
        culprits = [n for n in late if not (self.cfg.depends.get(n, set()) & set(late))]
        waiting = [n for n in late if n not in culprits]
        text = (f"frame {oldest}: no Done from {', '.join(culprits or late)} within "
                f"{self.cfg.deadline_s:g} s"
                + (f" (waiting on it: {', '.join(waiting)})" if waiting else ""))
        late = culprits or late
        if now - self._last_late_report >= min(1.0, self.cfg.deadline_s):
            self._last_late_report = now
            self._diagnose(DiagnosticStatus.ERROR, text, late)
            self.get_logger().warning(text)
        if self.cfg.policy == "abort":
            self._finish(False, f"{text} (policy abort)", late[0])

    def _stamp(self, header):
        """The simulated time of the last frame, in the aircraft's earth frame."""
        ros.stamp(header, self._last_t_ns, self._world)

    def _heartbeat(self, completed: int):
        """Every second of simulated time: each participant OK, with its frame rate (per
        second of wall time), compute time and the frames that ran late."""
        now = time.monotonic()
        rate = self._beat_every / max(now - self._beat_wall, 1e-9)
        self._beat_wall, self._next_beat = now, completed + self._beat_every
        arr = DiagnosticArray()
        self._stamp(arr.header)
        for name in self.roster.provides:
            times = self._compute.pop(name, []) or [0.0]
            st = DiagnosticStatus(level=DiagnosticStatus.OK, name=scoped(self.ns, name),
                                  message="ok", hardware_id="fspk")
            st.values = [KeyValue(key="frame", value=str(self.roster.done_upto[name])),
                         KeyValue(key="frames_per_s", value=f"{rate:.1f}"),
                         KeyValue(key="compute_ms_mean",
                                  value=f"{1e3 * sum(times) / len(times):.3f}"),
                         KeyValue(key="compute_ms_max", value=f"{1e3 * max(times):.3f}"),
                         KeyValue(key="late_frames", value=str(self.result.overruns))]
            arr.status.append(st)
        self.diag_pub.publish(arr)

    def _diagnose(self, level, text, names=()):
        arr = DiagnosticArray()
        self._stamp(arr.header)
        st = DiagnosticStatus(level=level, name=scoped(self.ns, "clock"), message=text,
                              hardware_id="fspk")
        st.values = [KeyValue(key="late", value=",".join(names)),
                     KeyValue(key="frame", value=str(self.next_k)),
                     KeyValue(key="mode", value=MODE_NAMES.get(self.sched.mode, "?"))]
        arr.status = [st]
        self.diag_pub.publish(arr)

    def _finish(self, ok: bool, reason: str, culprit: str = ""):
        if self.finished:
            return
        self.finished = True
        self.result.ok, self.result.reason, self.result.culprit = ok, reason, culprit
        self.result.foreign = {f"{run:08x}": n for run, n in self.runs.foreign.items()}
        self.result.wall_s = time.monotonic() - (self._wall0 or self._t_start)
        if not ok:
            self._diagnose(DiagnosticStatus.ERROR, reason, [culprit] if culprit else [])
        # The end, for the participants that outlive the launch (`fspk node`, a user's own):
        # they exit on it instead of waiting for a frame that never comes.
        self._publish_roster(self.next_k, end=reason or "ended")
        self.finished_future.set_result(self.result)
