import os

import pytest

from fspk_core.testing.harness import private_domain

# pytest -n N (xdist): each worker isolates its runs in its own part of the private domains
if os.environ.get("PYTEST_XDIST_WORKER"):
    _worker = int(os.environ["PYTEST_XDIST_WORKER"].removeprefix("gw"))
    _block = 72 // int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    os.environ["FSPK_PRIVATE_DOMAINS"] = f"{30 + _worker * _block}-{30 + (_worker + 1) * _block - 1}"

# unit tests start no nodes: they share one domain, so that the tests that do (38 of them,
# and the test kit's runs) each get one of their own for the whole session
UNIT_DOMAIN = private_domain()


# The longest tests first: the flights through the graph (in *_graph.py modules), the flight
# of the default scenario before all. Two workers then finish together instead of one waiting
# for a two-minute flight that was handed out last (xdist hands tests out in this order).
FIRST = ("test_approach_engine_failure",)


def pytest_collection_modifyitems(config, items):
    def rank(item):
        return (0 if item.name in FIRST else 1 if item.module.__name__.endswith("_graph")
                else 2)
    items.sort(key=rank)


@pytest.fixture(autouse=True)
def private_ros_domain(monkeypatch, request):
    """Every test that starts nodes gets its own ROS domain, localhost only."""
    unit = request.module.__name__.endswith("_unit")
    monkeypatch.setenv("ROS_DOMAIN_ID", str(UNIT_DOMAIN if unit else private_domain()))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
