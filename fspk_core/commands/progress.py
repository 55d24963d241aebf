"""What a run, a batch or a benchmark shows while it works (docs/results.md).

`fspk run`: the recorder keeps a reference to the last frame it wrote (one assignment per
frame); a wall-clock timer of 4 Hz decodes that frame and shows simulated time against the
run's length, the real-time factor, the phase of flight, height, airspeed and the latest
event — on a terminal as one line updated in place (tqdm), elsewhere (CI, a pipe) as a plain
line every few seconds. Nothing of it runs on a node's per-frame path.
"""
from __future__ import annotations

import json
import sys
import time

from fspk_core.contract.protocol import MODE_HOLD, MODE_INIT
from fspk_core.numerics.units import KT

PLAIN_EVERY_S = 5.0          # off a terminal: one line per this many wall seconds
REFRESH_S = 0.25             # the status timer's period (wall clock)
FLARE_HEIGHT_M = 15.0        # below this wheel height, descending: the flare (docs/results.md)
CLIMB_RATE_M_S = 0.5         # rising faster than this: a climb


def phase(mode: int, on_ground, wheel_height_m: float, climb_rate_m_s: float,
          was_airborne: bool) -> str:
    """The phase of flight from what a frame says (the rules are in docs/results.md)."""
    if mode == MODE_INIT:
        return "trim"
    if mode == MODE_HOLD:
        return "hold"
    if any(on_ground):
        return "roll-out" if was_airborne else "take-off roll"
    if climb_rate_m_s > CLIMB_RATE_M_S:
        return "climb"
    return "flare" if wheel_height_m < FLARE_HEIGHT_M else "approach"


def bar(total: int, unit: str, desc: str, stream=None, enabled: bool = True, **kw):
    """A progress bar with the count and the time left (tqdm), on a terminal only."""
    import shutil

    from tqdm import tqdm
    stream = stream or sys.stderr
    # a terminal that reports no size (a bare pseudo-terminal) gets 100 x 24: in zero rows
    # tqdm draws nothing
    size = shutil.get_terminal_size((100, 24))
    return tqdm(total=total, unit=unit, desc=desc, file=stream, leave=False,
                disable=not enabled or not stream.isatty(), ncols=size.columns,
                nrows=size.lines, **kw)


class RunStatus:
    """The status of a flying run, drawn from the recorder's last written frame."""

    def __init__(self, recorder, run_frames: int, dt: float, stream=None):
        self.rec = recorder
        self.run_frames = run_frames
        self.dt = dt
        self.stream = stream or sys.stdout
        self.tty = self.stream.isatty()
        self.was_airborne = False
        self.event = ""
        self._last_plain = time.monotonic()
        self._run_start: tuple[float, int] | None = None    # (wall, run frame) at first RUN
        self._bar = None

    def tick(self):
        """The timer's callback: one decode of the last frame, one line."""
        if self.rec.latest is None:
            return
        text, run_frame = self.describe()
        now = time.monotonic()
        if self.tty:
            if self._bar is None:
                self._bar = bar(self.run_frames, "frame", "fspk", self.stream,
                                bar_format="{desc} {bar:10} {postfix}")
            self._bar.n = min(run_frame, self.run_frames)
            self._bar.set_postfix_str(text, refresh=True)
        elif now - self._last_plain >= PLAIN_EVERY_S:
            self._last_plain = now
            print(f"  {text}", file=self.stream, flush=True)

    def describe(self) -> tuple[str, int]:
        from fspk_core.recording.bag import deserialize
        from fspk_core.contract.topics import TOPICS
        k, got = self.rec.latest
        frame = deserialize(got["frame"], TOPICS["frame"])
        mode, run_frame = int(frame.mode), int(frame.run_frame)
        h = tas = climb = 0.0
        on_ground, wheel_h = (False,), 1e9
        if got.get("airframe/state") is not None:
            st = deserialize(got["airframe/state"], TOPICS["airframe/state"])
            h, climb = float(st.h), -float(st.z_e_dot)
        if got.get("airframe/air") is not None:
            tas = float(deserialize(got["airframe/air"], TOPICS["airframe/air"]).tas)
        if got.get("gear/loads") is not None:
            g = deserialize(got["gear/loads"], TOPICS["gear/loads"])
            on_ground, wheel_h = tuple(bool(x) for x in g.on_ground), float(min(g.wheel_height))
        ph = phase(mode, on_ground, wheel_h, climb, self.was_airborne)
        if mode != MODE_INIT and not any(on_ground):
            self.was_airborne = True
        now = time.monotonic()
        if mode != MODE_INIT and self._run_start is None:
            self._run_start = (now, run_frame)
        rtf = ""
        if self._run_start and now > self._run_start[0] + 0.5:
            rtf = f"{(run_frame - self._run_start[1]) * self.dt / (now - self._run_start[0]):.1f}x"
        ev = self.rec.latest_event
        if ev is not None:
            e = deserialize(ev, TOPICS["events"])
            if e.kind != "reject":
                what = json.loads(e.detail or "{}").get("what", "")
                self.event = f"{e.kind}{' ' + what if what else ''} @{int(e.frame)}"
        t = run_frame * self.dt
        # short enough for 100 columns with the bar and an event
        text = (f"t {t:5.1f}/{self.run_frames * self.dt:.0f} s {rtf:>5} {ph:<13} "
                f"h {h:6.1f} m V {tas / KT:5.1f} kt" + (f" [{self.event}]" if self.event else ""))
        return text, run_frame

    def close(self):
        if self._bar is not None:
            self._bar.close()
            self._bar = None
