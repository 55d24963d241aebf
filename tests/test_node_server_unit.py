"""Unit test (no graph, no DDS participant): the node server forks node processes and reports
how they end; a child that fails before its node starts is reported and never takes over
the server's loop."""
import os

from fspk_core.runtime import node_server
import pytest

pytestmark = pytest.mark.unit


def _start(tmp_path, log, participant="x"):
    env = dict(os.environ, ROS_DOMAIN_ID="201", ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    return node_server.start(["no_such_kind", participant, "/t", "{}"], env, log)


def test_a_failing_node_is_reported_with_its_status_and_its_log(tmp_path):
    node = _start(tmp_path, str(tmp_path / "x.log"))
    node.join(timeout=60)
    assert node.exitcode == 1
    assert "no_such_kind" in (tmp_path / "x.log").read_text()


def test_a_child_that_cannot_open_its_log_ends_and_the_server_goes_on(tmp_path):
    bad = _start(tmp_path, str(tmp_path / "missing" / "x.log"))
    bad.join(timeout=60)
    assert bad.exitcode == 1
    good = _start(tmp_path, str(tmp_path / "y.log"), "y")
    good.join(timeout=60)
    assert good.exitcode == 1 and "no_such_kind" in (tmp_path / "y.log").read_text()
    assert good.pid != bad.pid and node_server._server.alive()
