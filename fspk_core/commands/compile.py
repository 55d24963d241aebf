"""`fspk compile`: every compiled kernel of the sections and shipped plug-ins compiled, or
loaded from its cache (fspk_core.numerics.compiled), so that no run compiles one. `make setup`
runs it; caches of older sources are removed (their key can never come back but by the same
sources, which would compile the same code again), with users' kernels' caches made by them.
"""
from __future__ import annotations

import importlib
import shutil
import time


def compile_kernels(log=print) -> int:
    from fspk_core.assembly.plugins import PLUGINS
    from fspk_core.assembly.sections import IMPLEMENTATIONS
    from fspk_core.numerics import compiled
    t0 = time.perf_counter()
    modules = sorted({impl.model.split(":")[0] for impl in IMPLEMENTATIONS.values()}
                     | {p.split(":")[0] for p in PLUGINS.values()})
    for name in modules:
        importlib.import_module(name)
    here = compiled.cache_dir()
    users = compiled.user_cache_root()
    stale = [d for d in compiled.cache_root().glob("*") if d.is_dir() and d not in (here,
                                                                                   users.parent)]
    stale += [d for d in users.parent.glob("*") if d.is_dir() and d != users]
    for d in stale:
        shutil.rmtree(d, ignore_errors=True)
    log(f"kernels of {len(modules)} model modules ready in {time.perf_counter() - t0:.1f} s "
        f"({here}{f'; {len(stale)} stale cache(s) removed' if stale else ''})")
    return 0
