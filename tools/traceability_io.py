"""docs/traceability.md's second part: every input and output variable of every task of the
report's Table 3.1 (config/table_3_1.yaml) with what carries it in fspk — the message field
from config/pool.yaml (Table A-1), an aircraft constant, a flag, or the table's own
`carriers`. The part below the marker line is this script's; the part above is written by
hand.

    .venv/bin/python tools/traceability_io.py          # rewrites that part

tests/test_report_tasks_unit.py checks that every variable has a carrier and that the part
is this script's output.
"""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "traceability.md"
MARKER = "<!-- below: made by tools/traceability_io.py from config/table_3_1.yaml -->"


def carrier_table() -> list[tuple[str, str, str, str, str]]:
    """(section, task, 'in' or 'out', symbol, carried by) for every Table 3.1 variable;
    carried by is '' where nothing says."""
    sys.path.insert(0, str(ROOT))
    from fspk_cockpit.switch import FlagSet
    from fspk_core.data.aircraft import DataError, load_constants
    from fspk_core.data.files import read_document
    table = read_document(ROOT / "config" / "table_3_1.yaml", DataError)
    pool = {p["symbol"]: p["field"]
            for p in read_document(ROOT / "config" / "pool.yaml", DataError)["pool"]}
    constants = load_constants("qstol").values
    flags = FlagSet.load()
    carriers = table["carriers"]
    out = []
    for task, t in table["tasks"].items():
        for io, names in (("in", t["inputs"]), ("out", t["outputs"])):
            for s in names:
                if pool.get(s):
                    by = pool[s]
                elif s in carriers:
                    by = carriers[s]
                elif s in constants:
                    by = f"constants (the aircraft's {s}, AircraftConstants)"
                elif s in flags.values:
                    by = f"cockpit/flags.values[{s}]"
                else:
                    by = ""
                out.append((t["section"], task, io, s, by))
    return out


def render(rows) -> str:
    lines = [MARKER, "", "## Every variable of Table 3.1 and what carries it",
             "",
             "Made by `tools/traceability_io.py` from config/table_3_1.yaml (the report's "
             "Table 3.1, transcribed) and config/pool.yaml (Table A-1 with each variable's "
             "message field). A field is `topic.field` under the aircraft's namespace; "
             "\"inside A -> B\" is a value one task hands the next within a section's node, "
             "not published on its own.", ""]
    task = None
    for section, t, io, s, by in rows:
        if t != task:
            lines += ["", f"### {t} ({section})", "", "| | variable | carried by |",
                      "|---|---|---|"]
            task = t
        lines.append(f"| {io} | `{s}` | {by} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    rows = carrier_table()
    missing = [(t, s) for _, t, _, s, by in rows if not by]
    if missing:
        sys.exit(f"no carrier for: {missing}")
    hand = DOC.read_text().split(MARKER)[0]
    DOC.write_text(hand + render(rows))
    print(f"wrote {DOC}: {len(rows)} variables")
