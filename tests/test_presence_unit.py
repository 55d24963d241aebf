"""One graph a namespace: the rule that decides whether a clock may start (contract.presence),
without ROS."""
from fspk_core.contract.presence import (CLAIMING, REFUSED, RUNNING, STALE_S, Claim,
                                         live_claims, new_run_id, refusal, rival)
import pytest

pytestmark = pytest.mark.unit


def claim(run, state=CLAIMING, at=100.0, **kw):
    return Claim(run=run, state=state, claimed_unix_s=at, **kw)


def test_alone_it_starts_and_its_own_beacon_is_no_rival():
    assert rival(claim(7), []) is None
    assert rival(claim(7), [claim(7, RUNNING, at=1.0)]) is None


def test_a_flying_clock_keeps_the_namespace_whenever_it_claimed():
    flying = claim(9, RUNNING, at=200.0)         # later claim, but flying: it wins
    assert rival(claim(3, at=100.0), [flying]) == flying


def test_two_claims_at_once_settle_by_time_then_run_id_and_exactly_one_starts():
    a, b = claim(5, at=100.0), claim(6, at=100.5)
    assert rival(a, [b]) is None and rival(b, [a]) == a       # the earlier claim
    c, d = claim(5, at=100.0), claim(6, at=100.0)
    assert rival(c, [d]) is None and rival(d, [c]) == c       # equal: the smaller run id
    # three at once: only the first of all starts, each other one names it
    e = claim(4, at=100.0)
    assert rival(e, [c, d]) is None
    assert rival(c, [d, e]) == e and rival(d, [c, e]) == e


def test_a_refused_or_silent_clock_holds_nothing():
    """A claims first but is refused by a flyer that B never hears, or is killed mid-claim:
    B is not refused by A's old beacon."""
    a, b = claim(5, at=100.0), claim(6, at=100.2)
    assert rival(b, live_claims([(10.0, a)], now_s=10.0 + STALE_S / 2)) == a   # A still there
    assert rival(b, live_claims([(10.0, a)], now_s=10.0 + 2 * STALE_S)) is None  # gone
    refused = Claim(**{**a.__dict__, "state": REFUSED})
    assert rival(b, live_claims([(10.0, refused)], now_s=10.0)) is None


def test_a_later_claim_does_not_stop_an_earlier_one():
    assert rival(claim(5, at=100.0), [claim(2, at=101.0)]) is None


def test_the_refusal_names_the_clock_and_says_what_to_do():
    other = claim(0xABCDEF01, RUNNING, at=1000.0, host="lab-7", pid=4242,
                  scenario="config/scenarios/checkout_pulses.yaml", frame=1907, t=37.4)
    text = refusal("/fspk", 0, other, now_unix_s=1065.0)
    for part in ("namespace /fspk", "ROS domain 0", "abcdef01", "lab-7", "pid 4242",
                 "checkout_pulses.yaml", "flying for 65 s", "frame 1907", "--namespace",
                 "--isolated"):
        assert part in text, (part, text)
    assert "starting" in refusal("/ac1", 3, claim(1, at=10.0), now_unix_s=10.4)


def test_run_ids_are_non_zero_uint32():
    ids = {new_run_id() for _ in range(2000)}
    assert all(0 < i < 2**32 for i in ids) and len(ids) > 1990
