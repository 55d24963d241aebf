"""Is the flight the same bits as before a change? Records the reference flights of a tree
once, then compares another tree's flights with them message by message.

The reference flights (issue #34's bar for a change that must not change the flight): the
default approach, the take-off and the crosswind landing, each in both layouts (one process
a node, and `--composed`), and the batch.csv of a 20-member batch of the default approach.
Messages are compared with the record layer's `compare` (which leaves out the Done timings
and the run identity); batch.csv byte for byte.

    .venv/bin/python bench/same_bits.py record DIR      # fly the flights into DIR
    .venv/bin/python bench/same_bits.py compare REF NEW  # fly into NEW (unless there), compare
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

from fspk_core.commands.record import compare, load_recording

SCENARIOS = ("approach_engine_failure", "takeoff", "crosswind_landing")
LAYOUTS = {"separate": [], "composed": ["--composed"]}
BATCH = ("approach_engine_failure", 20)


def fly(out: Path) -> None:
    """Every reference flight into `out` (a flight already there is kept)."""
    fspk = str(Path(sys.executable).with_name("fspk"))
    for scenario in SCENARIOS:
        for layout, flags in LAYOUTS.items():
            run = out / f"{scenario}-{layout}"
            if not (run / "metadata.yaml").exists():
                # exit 1 (a failed check) is a flight like any other here
                subprocess.run([fspk, "run", f"config/scenarios/{scenario}.yaml", "--isolated",
                                "--out", str(run), *flags], check=False,
                               stdout=subprocess.DEVNULL)
    batch = out / "batch"
    if not (batch / "batch.csv").exists():
        subprocess.run([fspk, "batch", f"config/scenarios/{BATCH[0]}.yaml", "--n",
                        str(BATCH[1]), "--out", str(batch)], check=True,
                       stdout=subprocess.DEVNULL)


def same(ref: Path, new: Path) -> dict:
    """Per flight: identical, or its first difference."""
    out = {}
    for scenario in SCENARIOS:
        for layout in LAYOUTS:
            name = f"{scenario}-{layout}"
            result = compare(load_recording(ref / name), load_recording(new / name))
            out[name] = result
    ref_csv, new_csv = (p / "batch" / "batch.csv" for p in (ref, new))
    out["batch.csv"] = {"identical": ref_csv.read_bytes() == new_csv.read_bytes()}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    sub.add_parser("record").add_argument("dir", type=Path)
    cmp = sub.add_parser("compare")
    cmp.add_argument("ref", type=Path)
    cmp.add_argument("new", type=Path)
    args = ap.parse_args(argv)
    if args.what == "record":
        fly(args.dir)
        return 0
    fly(args.new)
    result = same(args.ref, args.new)
    print(json.dumps(result, indent=2))
    return 0 if all(r["identical"] for r in result.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
