"""Unit test (no ROS): the frame scheduler (contract/schedule.py) that the clock node and the
batch both drive — INIT and the trim gate, RUN frames and the end, the operator's commands,
the end of a crashed flight."""
from __future__ import annotations

import pytest

from fspk_core.contract.protocol import MODE_HOLD, MODE_INIT, MODE_RUN
from fspk_core.contract.schedule import FrameScheduler, Schedule

pytestmark = pytest.mark.unit


def fly(sched: FrameScheduler, frames: int, converged_from: int | None = None) -> list:
    """Tick up to `frames` frames as the clock does; the trim converges from that frame."""
    modes = []
    for k in range(frames):
        mode = sched.mode_for(k)
        if mode is None:
            break
        sched.ticked(k, mode)
        sched.trim(k, converged_from is not None and k >= converged_from)
        modes.append(mode)
    return modes


def test_the_trim_gate_reads_the_trim_two_frames_back():
    sched = FrameScheduler(Schedule(init_frames=2, trim_gate=True, run_frames=5))
    modes = fly(sched, 100, converged_from=10)
    # trim of frame 10 converged -> frame 12 is the first RUN frame
    assert modes == [MODE_INIT] * 12 + [MODE_RUN] * 5
    assert sched.first_run_frame == 12 and sched.final_k == 16
    assert sched.complete(16, 17) and not sched.complete(15, 17)


def test_an_unknown_trim_holds_the_frame_back():
    sched = FrameScheduler(Schedule(init_frames=2, trim_gate=True))
    assert sched.mode_for(0) == sched.mode_for(1) == MODE_INIT
    assert sched.mode_for(2) is None and not sched.failure      # trim of frame 0 not heard
    sched.trim(0, True)
    assert sched.mode_for(2) == MODE_RUN


def test_a_trim_that_never_converges_fails_the_run():
    sched = FrameScheduler(Schedule(init_frames=2, trim_gate=True, max_init_frames=30))
    modes = fly(sched, 100, converged_from=None)
    assert len(modes) == 30 and set(modes) == {MODE_INIT}
    assert sched.failure == "trim did not converge in 30 INIT frames"


def test_init_only_when_no_run_frames_are_asked_for():
    sched = FrameScheduler(Schedule(init_frames=3, run_frames=0))
    assert fly(sched, 10) == [MODE_INIT] * 3
    assert sched.first_run_frame == 3 and sched.final_k == 2


def test_hold_step_resume_and_the_run_frame_count():
    sched = FrameScheduler(Schedule(init_frames=1))
    assert sched.mode_for(0) == MODE_INIT
    assert [sched.ticked(k, m) for k, m in [(0, MODE_INIT)]] == [0]
    assert sched.mode_for(1) == MODE_RUN and sched.ticked(1, MODE_RUN) == 0
    sched.pause()
    assert sched.mode_for(2) == MODE_HOLD and sched.ticked(2, MODE_HOLD) == 0
    sched.step(2)
    got = []
    for k in range(3, 7):
        m = sched.mode_for(k)
        got.append((m, sched.ticked(k, m)))
    assert got == [(MODE_RUN, 1), (MODE_RUN, 2), (MODE_HOLD, 0), (MODE_HOLD, 0)]
    sched.resume()
    assert sched.mode_for(7) == MODE_RUN and sched.ticked(7, MODE_RUN) == 3


def test_reset_trims_again_and_start_forces_run():
    sched = FrameScheduler(Schedule(init_frames=2, trim_gate=True))
    fly(sched, 5, converged_from=0)
    assert sched.mode == MODE_RUN
    sched.reset(5)
    assert sched.mode_for(5) == sched.mode_for(6) == MODE_INIT
    assert sched.mode_for(7) is None            # the trim of frame 5 is not known yet
    sched.start()
    assert sched.mode_for(7) == MODE_RUN


def test_stop_and_a_crash_end_the_frames():
    sched = FrameScheduler(Schedule(init_frames=1, window=2))
    fly(sched, 10)
    assert sched.end_flight(12) and not sched.end_flight(13)     # the first end counts
    assert sched.end_frame == 14
    assert sched.mode_for(14) == MODE_RUN and sched.mode_for(15) is None
    assert not sched.crashed(13) and sched.crashed(14)
    sched.stop()
    assert sched.mode_for(10) is None
    assert sched.complete(9, 10) and not sched.complete(8, 10)
