import random

import pytest


@pytest.fixture(autouse=True)
def private_ros_domain(monkeypatch):
    """Every test that starts nodes gets its own ROS domain, localhost only."""
    monkeypatch.setenv("ROS_DOMAIN_ID", str(random.SystemRandom().randint(110, 200)))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
