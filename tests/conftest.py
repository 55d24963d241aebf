import os

import pytest

from fspk_core.testing.harness import private_domain

# pytest -n N (xdist): each worker isolates its runs in its own part of the private domains
if os.environ.get("PYTEST_XDIST_WORKER"):
    _worker = int(os.environ["PYTEST_XDIST_WORKER"].removeprefix("gw"))
    _block = 72 // int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    os.environ["FSPK_PRIVATE_DOMAINS"] = f"{30 + _worker * _block}-{30 + (_worker + 1) * _block - 1}"

# unit tests start no nodes: they share one domain, so that the tests that do (the
# component and graph tests, and the test kit's runs) each get one of their own
UNIT_DOMAIN = private_domain()


KINDS = ("graph", "component", "unit")     # the markers of pyproject.toml, one a test module


def kind_of(item) -> str:
    """A test's kind: its module's one kind marker (`pytestmark = pytest.mark.unit`)."""
    marks = item.module.__dict__.get("pytestmark", [])
    found = [m.name for m in (marks if isinstance(marks, (list, tuple)) else [marks])
             if getattr(m, "name", None) in KINDS]
    if len(found) != 1:
        raise pytest.UsageError(f"{item.module.__file__}: a test module says its kind, one of "
                                f"{', '.join(KINDS)}, by `pytestmark = pytest.mark.KIND` "
                                f"(found {found or 'none'})")
    return found[0]


# The longest tests first: the flights through the graph, the flight of the default
# scenario before all. Two workers then finish together instead of one waiting for a
# two-minute flight that was handed out last (xdist hands tests out in this order).
FIRST = ("test_approach_engine_failure",)


def pytest_collection_modifyitems(config, items):
    def rank(item):
        return (0 if item.name in FIRST else 1 + KINDS.index(kind_of(item)))
    items.sort(key=rank)


@pytest.fixture(autouse=True)
def private_ros_domain(monkeypatch, request):
    """Every test that starts nodes gets its own ROS domain, localhost only."""
    unit = kind_of(request.node) == "unit"
    monkeypatch.setenv("ROS_DOMAIN_ID", str(UNIT_DOMAIN if unit else private_domain()))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
