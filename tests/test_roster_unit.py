"""Unit test (no ROS): the roster's bookkeeping (contract/roster.py) the clock node publishes —
Done counted once and in order, joins refused with the reason, leaves, checkpoints kept and
pruned, where a restarted participant resumes."""
from __future__ import annotations

import pytest

from fspk_core.contract.protocol import READY
from fspk_core.contract.roster import Roster

pytestmark = pytest.mark.unit


def roster(**kw):
    return Roster({"airframe": ["airframe/state"], "aero": ["aero/coefficients"]}, **kw)


def test_done_completes_frames_in_order_and_once():
    r = roster()
    assert not r.all_ready() and r.not_ready() == ["aero", "airframe"]
    r.done("airframe", READY)
    r.done("aero", READY)
    assert r.all_ready() and r.completed() == -1
    assert r.done("airframe", 1) and r.done_upto["airframe"] == -1     # 0 not done yet
    assert r.done("airframe", 0) and r.done_upto["airframe"] == 1
    assert not r.done("airframe", 1)                                   # redone: counted once
    assert r.slowest("aero") and not r.slowest("airframe")
    r.done("aero", 0)
    assert r.completed() == 0 and r.late(1) == ["aero"]


def test_a_join_is_refused_with_its_reason():
    r = roster(expected={"law": ["autopilot/dcs"]})
    assert "letters, digits" in r.join_refusal("my-law", [], False)
    assert "already on the roster" in r.join_refusal("aero", [], False)
    assert "has ended" in r.join_refusal("law", ["autopilot/dcs"], True)
    assert "not expected" in r.join_refusal("other", [], False)
    assert "relative to the namespace" in r.join_refusal("law", ["/abs"], False)
    assert "which 'aero' already provides" in r.join_refusal("law", ["aero/coefficients"],
                                                             False)
    assert "expects it to provide" in r.join_refusal("law", ["autopilot/scas"], False)
    assert r.join_refusal("law", ["autopilot/dcs"], False) == ""
    assert roster(allow_join=True).join_refusal("other", ["x"], False) == ""


def test_join_and_leave():
    r = roster(expected={"law": None})
    assert r.missing_expected() == ["law"]
    r.join("law", ["autopilot/dcs"], 40)
    assert r.missing_expected() == [] and r.done_upto["law"] == 39 and "law" in r.ready
    r.leave("law")
    assert "law" not in r and "law" not in r.ready


def test_checkpoints_are_pruned_to_the_newest_completed_and_resumed_after():
    r = roster()
    assert r.rejoin("aero") == (0, None)               # nothing done: from its first frame
    for k in range(4):
        r.checkpoint("aero", k, f"state {k}".encode())
    r.done("aero", 0)
    r.done("aero", 1)
    assert r.rejoin("aero") == (2, b"state 1")          # redoes 2 and 3 identically
    assert sorted(r.checkpoints["aero"]) == [1, 2, 3]   # older than the base: dropped
    r.checkpoints["aero"].clear()
    with pytest.raises(ValueError, match="no checkpoint of 'aero'"):
        r.rejoin("aero")
    with pytest.raises(ValueError, match="not on the roster"):
        r.rejoin("gear")
