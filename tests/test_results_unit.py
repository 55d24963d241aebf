"""Unit tests of what a person sees (no ROS): the phase of flight, a batch's pictures and
report page. The run's page and the status line are checked on real runs in
tests/test_scenarios_graph.py."""
import json
from html.parser import HTMLParser
from pathlib import Path

from fspk_core.commands.progress import phase
from fspk_core.contract.protocol import MODE_HOLD, MODE_INIT, MODE_RUN
import pytest

pytestmark = pytest.mark.unit

SCENARIO = "config/scenarios/approach_engine_failure.yaml"


class Page(HTMLParser):
    """Every tag with its attributes, and the text, of an HTML page."""

    def __init__(self, text: str):
        super().__init__()
        self.tags, self.text = [], []
        self.feed(text)
        self.close()

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data):
        self.text.append(data)

    def external_links(self) -> list[str]:
        """Any address the page would fetch or link to: a report opens with no network."""
        out = []
        for tag, attrs in self.tags:
            for key in ("src", "href"):
                v = attrs.get(key)
                if v is not None and not v.startswith("data:") and not v.startswith("#"):
                    out.append(f"{tag} {key}={v[:60]}")
        return out


def parse_page(path: Path) -> Page:
    text = path.read_text()
    assert text.startswith("<!DOCTYPE html>")
    return Page(text)


def test_phase_of_flight():
    assert phase(MODE_INIT, (False,) * 3, 150.0, 0.0, False) == "trim"
    assert phase(MODE_HOLD, (False,) * 3, 150.0, 0.0, True) == "hold"
    assert phase(MODE_RUN, (True,) * 3, 0.0, 0.0, False) == "take-off roll"
    assert phase(MODE_RUN, (False,) * 3, 40.0, 3.0, True) == "climb"
    assert phase(MODE_RUN, (False,) * 3, 40.0, -4.0, True) == "approach"
    assert phase(MODE_RUN, (False,) * 3, 9.0, -2.0, True) == "flare"
    assert phase(MODE_RUN, (False, True, True), 0.0, 0.0, True) == "roll-out"


def test_a_small_batch_leaves_its_pictures_and_report(tmp_path):
    """Three members for two seconds: the pictures, a page that parses, links nothing
    outside, names every check with its pass count, and a re-fly command per failed member
    that the command line accepts as it is printed."""
    import shlex

    from fspk_core.commands.batch import parse_vary, run_batch
    from fspk_core.commands.cli import build_parser
    from fspk_core.commands.scenario import load_scenario
    scn = load_scenario(SCENARIO, duration_s=2.0)
    vary = parse_vary(["seed=3:5", "initial.tas_kt=76:80"], 3)
    summary = run_batch(scn, 3, vary, tmp_path, command="fspk batch (test)")
    for name in ("touchdown", "histograms", "pass_rate"):
        png = (tmp_path / f"{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000, name
    page = parse_page(Path(summary["report"]))
    assert page.external_links() == []
    images = [a for t, a in page.tags if t == "img"]
    assert len(images) == 3 and all(a["src"].startswith("data:image/png;base64,")
                                    for a in images)
    text = " ".join(page.text)
    for ch in scn.checks:
        assert ch.name in text, ch.name
    assert json.loads((tmp_path / "batch.json").read_text())["report"] == summary["report"]
    # two seconds of an approach fail every ground check: each member is listed, with the
    # command that flies it alone in the graph
    commands = [d for d in page.text if d.startswith("fspk run ")]
    assert len(commands) == 3, commands
    assert "fspk run config/scenarios/approach_engine_failure.yaml --seed 4 --set " \
           "initial.tas_kt=78.0" in commands
    for c in commands:
        args = build_parser().parse_args(shlex.split(c)[1:])
        assert args.seed in (3, 4, 5) and args.set[0].startswith("initial.tas_kt=")
