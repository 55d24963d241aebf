"""The README's current figures, from recorded results: one tool, so that they cannot drift.

    python tools/readme_figures.py record --run RUN_DIR --batch approach=DIR \\
        --batch approach_untuned=DIR --batch crosswind=DIR --batch crosswind_untuned=DIR
    python tools/readme_figures.py write      # README.md's marked figures from docs/figures.json
    python tools/readme_figures.py check      # exit 1 where README.md differs from them

`record` reads a run's summary.json (the default scenario, flown as `make run` flies it) and
the batches' batch.json (fspk batch of the default approach and of the crosswind landing,
seeds 0-99 and 500-599 × 74-82 kt) into docs/figures.json, then writes README.md. The README
marks each current figure `<!-- figures:NAME -->...<!-- /figures -->`; tests/test_figures_unit.py
fails when a marked span is not what docs/figures.json gives. Dated history (the tables of
docs/autopilot.md and docs/performance.md) is written by hand and never rewritten.
(The pictures of the report pages: tools/report_screenshots.sh.)
"""
from __future__ import annotations

import argparse
import datetime
import json
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
FIGURES = REPO / "docs" / "figures.json"
README = REPO / "README.md"
BATCHES = ("approach", "approach_untuned", "crosswind", "crosswind_untuned")
SPAN = re.compile(r"<!-- figures:(?P<name>[a-z_-]+) -->(?P<text>.*?)<!-- /figures -->", re.S)


def _seeds(vary: dict) -> str:
    lo, hi = vary.get("seed", [0, 0])
    return f"{int(lo)}–{int(hi)}"


def record_batch(folder: Path) -> dict:
    b = json.loads((Path(folder) / "batch.json").read_text())
    return {"scenario": b["scenario"], "n": b["n"], "passed": b["members_passing"],
            "crashed": b["members_crashed"], "diverged": b["members_diverged"],
            "seeds": _seeds(b["vary"]), "vary": b["vary"]}


def record_run(folder: Path) -> dict:
    s = json.loads((Path(folder) / "summary.json").read_text())
    return {"scenario": s["scenario"], "layout": s["layout"], "ok": s["ok"],
            "simulated_s": round(s["simulated_s"], 1), "graph_wall_s": round(s["graph_wall_s"], 1),
            "wall_s": round(s["wall_s"], 1), "real_time_factor": round(s["real_time_factor"], 2),
            "checks": f"{sum(c['passed'] for c in s['checks'])}/{len(s['checks'])}"}


def render(fig: dict) -> dict[str, str]:
    """The text of each marked span."""
    b, r = fig["batches"], fig["run"]
    a, au, c, cu = (b[k] for k in BATCHES)
    return {
        "pass-rates": (
            f"over {a['n']} seeds ({a['seeds']}) × approach speeds 74–82 kt {a['passed']} pass "
            f"every check "
            f"({au['passed']} of {au['n']} seeds never tuned on, {au['seeds']}), and of the "
            f"15 kt crosswind landing (`config/scenarios/crosswind_landing.yaml`) {c['passed']} "
            f"({cu['passed']}); {a['crashed'] + au['crashed'] + c['crashed'] + cu['crashed']} "
            f"of the {a['n'] + au['n'] + c['n'] + cu['n']} crash (recorded {fig['recorded']})"),
        "run-time": (
            f"{r['simulated_s']:g} s of flight in {r['graph_wall_s']:g} s of frames, "
            f"{r['real_time_factor']:g}× real time ({r['wall_s']:g} s in all, {r['layout']}, "
            f"every check {'passed' if r['ok'] else 'NOT passed'}: {r['checks']}; recorded "
            f"{fig['recorded']} on this project's 2-core machine)"),
    }


def apply(text: str, spans: dict[str, str]) -> str:
    def one(m):
        name = m.group("name")
        if name not in spans:
            raise SystemExit(f"README.md: no figure named {name!r} (known: {', '.join(spans)})")
        return f"<!-- figures:{name} -->{spans[name]}<!-- /figures -->"
    return SPAN.sub(one, text)


def differences(text: str, spans: dict[str, str]) -> list[str]:
    """The marked spans of `text` that are not what `spans` says (and the figures unused)."""
    found = {m.group("name"): m.group("text") for m in SPAN.finditer(text)}
    out = [f"{name}: README says {found[name]!r}, the record {spans[name]!r}"
           for name in found if name in spans and found[name] != spans[name]]
    out += [f"{name}: not in README.md" for name in spans if name not in found]
    out += [f"{name}: no such figure" for name in found if name not in spans]
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    rec = sub.add_parser("record")
    rec.add_argument("--run", required=True, type=Path)
    rec.add_argument("--batch", action="append", required=True, metavar="NAME=DIR")
    sub.add_parser("write")
    sub.add_parser("check")
    args = p.parse_args(argv)
    if args.command == "record":
        batches = dict(item.split("=", 1) for item in args.batch)
        missing = sorted(set(BATCHES) - set(batches))
        if missing:
            raise SystemExit(f"--batch: missing {', '.join(missing)}")
        fig = {"recorded": datetime.date.today().isoformat(), "run": record_run(args.run),
               "batches": {k: record_batch(Path(batches[k])) for k in BATCHES}}
        FIGURES.write_text(json.dumps(fig, indent=2, ensure_ascii=False) + "\n")
    spans = render(json.loads(FIGURES.read_text()))
    text = README.read_text()
    if args.command == "check":
        diff = differences(text, spans)
        for line in diff:
            print(f"README.md: {line}", file=sys.stderr)
        return 1 if diff else 0
    README.write_text(apply(text, spans))
    return 0


if __name__ == "__main__":
    sys.exit(main())
