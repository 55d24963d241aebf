"""Unit tests of the frame protocol logic (no ROS)."""
import pytest

from fspk_core.contract.protocol import (InputGate, InputSpec, ParticipantSpec, ProtocolError,
                                check_acyclic)
from fspk_core.runtime.relay import participant_spec, report_dataflow

pytestmark = pytest.mark.unit


def P(name, inputs, outputs, lagged=()):
    return ParticipantSpec(name, tuple(InputSpec(t, t, lag) for t, lag in inputs),
                           tuple(outputs), tuple(lagged))


def test_report_dataflow_order_follows_table_3_2():
    specs = [participant_spec(n, o) for n, o in report_dataflow().items()]
    order = check_acyclic(specs)
    pos = {n: i for i, n in enumerate(order)}
    assert pos["airframe"] < pos["cockpit"] < pos["engine"] < pos["aero"] < pos["instruments"]
    assert pos["instruments"] < pos["visual"] and pos["instruments"] < pos["autopilot"]
    assert pos["cockpit"] < pos["gear"]


def test_lag0_cycle_is_rejected_and_named():
    specs = [P("a", [("c/out", 0)], ["a/out"]), P("b", [("a/out", 0)], ["b/out"]),
             P("c", [("b/out", 0)], ["c/out"])]
    with pytest.raises(ProtocolError) as e:
        check_acyclic(specs)
    text = str(e.value)
    assert "lag-0 cycle" in text and "a" in text and "b" in text and "c" in text
    specs[0] = P("a", [("c/out", 1)], ["a/out"])
    assert check_acyclic(specs) == ["a", "b", "c"]


def test_lagged_output_read_with_lag0_is_refused():
    specs = [P("a", [], [], ["a/f"]), P("b", [("a/f", 0)], ["b/out"])]
    with pytest.raises(ProtocolError, match="stamped k-1"):
        check_acyclic(specs)


def test_same_topic_twice_is_refused():
    with pytest.raises(ProtocolError, match="published by both"):
        check_acyclic([P("a", [], ["x"]), P("b", [], ["x"])])


def test_bad_lag():
    with pytest.raises(ProtocolError, match="lag must be 0 or 1"):
        InputSpec("x", "x", 2)


def test_gate_waits_for_exact_stamps():
    gate = InputGate((InputSpec("now", "a", 0), InputSpec("prev", "b", 1)))
    assert gate.ready(0) is False
    gate.put("a", 0, "a0")
    assert gate.ready(0)                     # no frame -1: lag-1 input not needed at 0
    assert gate.take(0) == {"now": "a0", "prev": None}
    gate.put("a", 1, "a1")
    assert not gate.ready(1) and gate.missing(1) == ["b@0"]
    gate.put("b", 1, "b1")                   # a later stamp does not stand in for b@0
    assert not gate.ready(1)
    gate.put("b", 0, "b0")
    assert gate.take(1) == {"now": "a1", "prev": "b0"}
    assert gate.put("a", 0, "late") is not None      # older than anything still needed
    gate.put("a", 2, "a2")
    assert gate.put("a", 2, "again").startswith("a second message")


def test_optional_input_needed_from_its_live_frame():
    gate = InputGate((InputSpec("ap", "autopilot/scas", 1, optional=True),))
    assert gate.ready(5)
    gate.live_from["autopilot/scas"] = 3
    assert gate.ready(3)                     # lag 1: stamp 2 < 3, not needed yet
    assert not gate.ready(4)
    gate.put("autopilot/scas", 3, "x")
    assert gate.ready(4)


def test_untrusted_stamps_must_follow_one_by_one():
    gate = InputGate((InputSpec("ap", "autopilot/dcs", 0, untrusted=True),))
    assert gate.put("autopilot/dcs", 0, "m0") is None
    assert gate.put("autopilot/dcs", 1, "m1") is None
    assert "skips a frame" in gate.put("autopilot/dcs", 3, "m3")     # 2 never came
    assert gate.put("autopilot/dcs", 2, "m2") is None
    assert [gate.take(k)["ap"] for k in range(3)] == ["m0", "m1", "m2"]


def test_missing_names_a_producer_that_stamps_ahead():
    gate = InputGate((InputSpec("ap", "autopilot/dcs", 0, untrusted=True),))
    gate.put("autopilot/dcs", 1, "meant for 0")         # off by one from its first frame
    gate.put("autopilot/dcs", 2, "meant for 1")
    assert gate.missing(0) == ["autopilot/dcs@0 (has 1..2 but not 0: its producer stamps "
                               "frames wrongly)"]
