"""Table lookups on the one-aircraft path: microseconds a call, by table dimension, over
every table of the qstol data (arguments of shape (1,), as the section models pass them).
Also checks that the point path gives the batch path's bits. Run: python bench/table_bench.py
"""
import time
from collections import defaultdict

import numpy as np

from fspk_core.data.aircraft import aircraft_dir, load_tables


def main(repeat: int = 2000):
    folder = aircraft_dir("qstol")
    rng = np.random.default_rng(0)
    per_dim = defaultdict(list)
    mismatches = 0
    for name in ("aero.json", "engine.json", "gear.json", "cockpit.json"):
        for key, table in load_tables(folder, name).tables.items():
            axes = table.table.axes
            args = [np.array([rng.uniform(a[0] - 1, a[-1] + 1) * s]) for a, s
                    in zip(axes, table.in_scale)]
            t0 = time.perf_counter()
            for _ in range(repeat):
                out = table(*args)
            per_dim[len(axes)].append((time.perf_counter() - t0) / repeat * 1e6)
            batch = table(*[np.repeat(a, 3) for a in args])
            mismatches += int(out.tobytes() != batch[:1].tobytes())
    for d in sorted(per_dim):
        v = per_dim[d]
        print(f"{d}-D tables: {len(v):3d}, {np.mean(v):6.2f} us a call (min {min(v):.2f})")
    print(f"point path differs from the batch path in {mismatches} tables")


if __name__ == "__main__":
    main()
