import pytest

from fspk_core.testing.harness import private_domain


@pytest.fixture(autouse=True)
def private_ros_domain(monkeypatch):
    """Every test that starts nodes gets its own ROS domain, localhost only."""
    monkeypatch.setenv("ROS_DOMAIN_ID", str(private_domain()))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
