"""The README's current figures are the recorded ones (tools/readme_figures.py, docs/figures.json)."""
import importlib.util
import json
from pathlib import Path
import pytest

pytestmark = pytest.mark.unit

REPO = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("readme_figures", REPO / "tools" / "readme_figures.py")
figures = importlib.util.module_from_spec(spec)
spec.loader.exec_module(figures)


def recorded() -> dict:
    return figures.render(json.loads((REPO / "docs" / "figures.json").read_text()))


def test_readme_quotes_the_recorded_figures():
    assert figures.differences((REPO / "README.md").read_text(), recorded()) == []


def test_a_stale_figure_is_caught_and_written_anew():
    spans = recorded()
    stale = "before <!-- figures:pass-rates -->90 pass<!-- /figures --> after"
    (diff,) = [d for d in figures.differences(stale, spans) if d.startswith("pass-rates")]
    assert "90 pass" in diff
    fresh = figures.apply(stale, spans)
    assert fresh.startswith("before ") and fresh.endswith(" after")
    assert not [d for d in figures.differences(fresh, spans) if d.startswith("pass-rates:")]
