"""A batch's members over the machine's cores: contiguous slices of members, one process
each (docs/scenarios.md).

A member's arithmetic is element-wise along the batch axis, so the slice it is flown in does
not change its bits; each slice keeps the graph's frame schedule on its own (INIT until its
members' trim has converged, then the scenario's RUN frames). Processes are spawned, not
forked (a fork copies whatever threads the parent holds), with one BLAS thread each: the
cores are the workers'.
"""
from __future__ import annotations

import os
import queue
import traceback
from contextlib import contextmanager

# A frame's cost is a fixed part (a few thousand numpy calls, ~5 ms) and a part per member
# (~9 us): with fewer members than this per process the fixed part, which every process pays
# in full, eats the gain (measured, 2 processes against 1: 60 members 1.03x, 500 1.26x,
# 4 000 1.73x; docs/performance.md).
MEMBERS_PER_PROCESS = 200
# one BLAS thread per process: the processes take the cores
_SINGLE_THREADED = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


class WorkerError(RuntimeError):
    """A worker process died or raised something that is not the user's input error."""


def worker_count(n: int, workers: int | None = None) -> int:
    """How many processes fly n members: `workers` as asked (at most one a member), or
    by default one per core but no more than one per MEMBERS_PER_PROCESS members (fewer
    pay more in start-up than they save)."""
    if workers is not None:
        if not 1 <= workers <= n:
            raise ValueError(f"--workers {workers} for {n} members: 1 to {n} (each process "
                             f"flies at least one member)")
        return workers
    return max(1, min(os.cpu_count() or 1, n // MEMBERS_PER_PROCESS))


def slices(n: int, count: int) -> list[tuple[int, int]]:
    """(first member, members) of each of `count` contiguous slices of n members."""
    base, extra = divmod(n, count)
    out, first = [], 0
    for w in range(count):
        size = base + (w < extra)
        out.append((first, size))
        first += size
    return out


def run_slices(fn, args: tuple, n: int, count: int, bar=None, synchronized: bool = False):
    """[fn(*args, first, size, on_run_frame=...) for each slice], in slice order. One slice
    runs in this process; more run in `count` spawned processes. `bar` (a progress bar)
    counts the RUN frames the slowest slice has done. `synchronized`: fn also gets `wait`, a
    barrier of every slice (a benchmark starts its clocks together)."""
    parts = slices(n, count)
    if count == 1:
        tick = (lambda: bar.update(1)) if bar is not None else (lambda: None)
        return [fn(*args, 0, n, on_run_frame=tick,
                   **({"wait": lambda: None} if synchronized else {}))]
    import multiprocessing as mp
    ctx = mp.get_context("spawn")
    done = ctx.RawArray("q", count)
    results = ctx.Queue()
    barrier = ctx.Barrier(count) if synchronized else None
    with _environment(_SINGLE_THREADED):
        procs = [ctx.Process(target=_work, args=(fn, args, first, size, w, done, results,
                                                 barrier), daemon=True)
                 for w, (first, size) in enumerate(parts)]
        for p in procs:
            p.start()
    got: dict[int, object] = {}
    shown = 0
    try:
        while len(got) < count:
            try:
                w, value = results.get(timeout=0.25)
            except queue.Empty:
                dead = [w for w, p in enumerate(procs) if w not in got and p.exitcode is not None]
                if dead:
                    raise WorkerError(f"batch worker {dead[0]} (members from "
                                      f"{parts[dead[0]][0]}) ended with exit code "
                                      f"{procs[dead[0]].exitcode} and no result") from None
            else:
                if isinstance(value, BaseException):
                    raise value
                got[w] = value
            if bar is not None and min(done) > shown:
                bar.update(min(done) - shown)
                shown = min(done)
    finally:
        for p in procs:
            if p.is_alive():
                p.terminate()
            p.join()
    return [got[w] for w in range(count)]


def _work(fn, args, first, size, slot, done, results, barrier):
    def tick():
        done[slot] += 1
    extra = {"wait": barrier.wait} if barrier is not None else {}
    try:
        results.put((slot, fn(*args, first, size, on_run_frame=tick, **extra)))
    except Exception as e:                 # noqa: BLE001 - carried to the parent, which raises it
        try:
            import pickle
            pickle.dumps(e)
        except Exception:                  # noqa: BLE001 - an exception that cannot travel
            e = WorkerError(traceback.format_exc())
        results.put((slot, e))


@contextmanager
def _environment(values: dict[str, str]):
    """os.environ with `values` set while spawning (a spawned child inherits it)."""
    old = {k: os.environ.get(k) for k in values}
    os.environ.update(values)
    try:
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
