"""The frame scheduler: which mode each frame has, and when a run's frames end — the one
place that decides it, driven by the clock node in the graph and by `fspk batch`'s loop
alike, so that both fly the same frames (docs/frame-protocol.md). No ROS, no wall clock.

A run begins in INIT (the report's DRIVE = 0: the trim) for at least `init_frames`; with
`trim_gate` it goes to RUN at the first frame k whose airframe trim stamped
k - MODE_LOOKBACK has converged — a rule that reads stamped data only, the same in every
layout — and fails after `max_init_frames`. RUN frames count up to `run_frames`; HOLD frames
(paused: the graph ticks, simulated time stands still) are not counted. The operator's
commands (START, HOLD, RESUME, STEP, RESET, STOP) change the mode at the next frame. A
participant that ends the flight at frame k (a crash) ends it with frame k + window: the
frames in flight then, and no later one, are completed in every layout.
"""
from __future__ import annotations

from dataclasses import dataclass

from fspk_core.contract.protocol import (DEFAULT_WINDOW, MODE_HOLD, MODE_INIT, MODE_LOOKBACK,
                                         MODE_RUN)


@dataclass(frozen=True)
class Schedule:
    init_frames: int = 1          # INIT frames at least
    trim_gate: bool = False       # stay in INIT until the airframe's trim has converged
    max_init_frames: int = 3000   # with trim_gate: give up (the run fails) after these
    run_frames: int | None = None  # RUN frames to fly, None = until STOP
    window: int = DEFAULT_WINDOW  # frames in flight beyond the last one completed


class FrameScheduler:
    def __init__(self, schedule: Schedule):
        self.s = schedule
        self.mode = MODE_INIT
        self.init_from = 0            # INIT began here (0, or the frame of a RESET)
        self.run_frame = 0            # RUN frames ticked
        self.first_run_frame: int | None = None
        self.final_k: int | None = None   # the last frame to tick (run_frames reached)
        self.end_frame: int | None = None  # the flight was ended: complete up to this one
        self.hold = False
        self.step_left: int | None = None
        self.force_run = False
        self.stop_requested = False
        self.failure = ""             # why the run cannot go on (no trim)
        self._trim: dict[int, bool] = {}   # frame -> its trim converged (INIT only)

    # ---- what it is told ----------------------------------------------------------------
    def trim(self, k: int, converged: bool):
        """The airframe's trim of frame k (read MODE_LOOKBACK frames later, in INIT)."""
        if self.mode == MODE_INIT:
            self._trim[k] = bool(converged)

    def start(self):
        """START: RUN at the next frame, trimmed or not."""
        self.force_run, self.hold = True, False

    def pause(self):
        """HOLD: the graph ticks, the models hold their outputs, time stands still."""
        self.hold = True

    def resume(self):
        self.hold, self.step_left = False, None

    def step(self, frames: int):
        """STEP: `frames` RUN frames, then HOLD."""
        self.hold, self.step_left = False, int(frames)

    def reset(self, k: int):
        """RESET: INIT again from frame k (the trim starts over)."""
        self.mode, self.force_run, self.hold = MODE_INIT, False, False
        self.init_from = k
        self._trim.clear()

    def stop(self):
        self.stop_requested = True

    def end_flight(self, k: int) -> bool:
        """A participant ended the flight with frame k (a crash); True the first time."""
        if self.end_frame is not None:
            return False
        self.end_frame = crash_end(k, self.s.window)
        return True

    @property
    def reads_trim(self) -> bool:
        """Whether the airframe's trim values still matter (INIT behind a trim gate)."""
        return self.mode == MODE_INIT and self.s.trim_gate

    # ---- what it decides ----------------------------------------------------------------
    def mode_for(self, k: int) -> int | None:
        """The mode of frame k, or None: no frame k (the run's frames are over, or the trim
        of k - MODE_LOOKBACK is not known yet, or it never converged: `failure`)."""
        s = self.s
        if self.final_k is not None or self.failure:   # run_frames RUN frames ticked
            return None
        if self.stop_requested or (self.end_frame is not None and k > self.end_frame):
            return None
        if self.mode == MODE_INIT:
            if self.force_run:
                self.mode = MODE_RUN
            elif k - self.init_from < s.init_frames:
                return MODE_INIT
            elif not s.trim_gate:
                self.mode = MODE_RUN
            else:
                j = k - MODE_LOOKBACK
                if j not in self._trim:
                    return None
                for old in [f for f in self._trim if f < j]:
                    del self._trim[old]
                if self._trim[j]:
                    self.mode = MODE_RUN
                elif k - self.init_from >= s.max_init_frames:
                    self.failure = f"trim did not converge in {s.max_init_frames} INIT frames"
                    return None
                else:
                    return MODE_INIT
            if self.first_run_frame is None:
                self.first_run_frame = k
                if s.run_frames == 0:        # INIT only (a component test of the trim)
                    self.final_k = k - 1
                    return None
        if self.hold:
            return MODE_HOLD
        if self.step_left is not None:
            if self.step_left <= 0:
                self.hold, self.step_left = True, None
                return MODE_HOLD
            self.step_left -= 1
        return MODE_RUN

    def ticked(self, k: int, mode: int) -> int:
        """Frame k goes with `mode`; returns its RUN frame number (0 for another mode)."""
        if mode != MODE_RUN:
            return 0
        run_frame = self.run_frame
        self.run_frame += 1
        if self.s.run_frames is not None and self.run_frame >= self.s.run_frames:
            self.final_k = k
        return run_frame

    def crashed(self, completed: int) -> bool:
        """The flight was ended and every frame up to its end is complete."""
        return self.end_frame is not None and completed >= self.end_frame

    def complete(self, completed: int, next_k: int) -> bool:
        """The run's frames are flown: a STOP once every frame ticked is done, or its last
        RUN frame done."""
        if self.stop_requested and completed == next_k - 1:
            return True
        return self.final_k is not None and completed >= self.final_k


def crash_end(k: int, window: int = DEFAULT_WINDOW) -> int:
    """The last frame of a flight ended with frame k: the frames up to k + window may be in
    flight already in the graph (none later), so it always completes exactly those."""
    return k + window


class CommandSchedule:
    """Commands waiting for their frame: by frame (a service request, a parameter change, a
    replayed command) or by RUN frame (a scenario's events: t from the end of the trim).
    The entries are the caller's (a node's (kind, args), the core loop's (section, kind,
    args)); `due` hands out, once, those of a frame."""

    def __init__(self, run_events=()):
        self.by_frame: dict[int, list] = {}
        self.by_run_frame: dict[int, list] = {}
        for run_frame, kind, args in run_events:
            self.at_run_frame(int(run_frame), (kind, args))

    def at(self, frame: int, entry):
        self.by_frame.setdefault(frame, []).append(entry)

    def at_run_frame(self, run_frame: int, entry):
        self.by_run_frame.setdefault(run_frame, []).append(entry)

    def due(self, frame) -> list:
        """The entries of frame `frame` (a FrameInfo): its frame's, then, in RUN, its RUN
        frame's."""
        due = self.by_frame.pop(frame.k, [])
        if frame.mode == MODE_RUN:
            due += self.by_run_frame.pop(frame.run_frame, [])
        return due
