"""The section models in one loop, without ROS: the same frame protocol (stamped inputs,
lags, the lag-0 order of work) run in-process — for batches of aircraft, the offline trim,
benchmarks and the check that the graph computes what the models compute.
"""
from __future__ import annotations

import sys
from functools import lru_cache

import numpy as np

from fspk_core.contract.model import FrameInfo, SectionModel, drain
from fspk_core.runtime.msgdefs import fields
from fspk_core.contract.protocol import MODE_HOLD, MODE_INIT, MODE_RUN, check_acyclic
from fspk_core.contract.schedule import CommandSchedule
from fspk_core.contract.topics import TOPICS


@lru_cache(maxsize=None)
def _plan(topic: str):
    """(field, kind, dtype, fixed length) of a topic's message, header, frame and run left
    out (the graph's stamps: a core loop has no run)."""
    name = TOPICS[topic].split("/")[-1]
    plan = []
    for field, typ, length in fields(name):
        if field in ("header", "frame", "run"):
            continue
        if typ == "string":
            plan.append((field, "string", None, length))
        elif length == -1:
            plan.append((field, "sequence", None, length))
        else:
            dtype = bool if typ == "bool" else (float if typ.startswith("float") else np.int64)
            plan.append((field, "number", np.dtype(dtype), length))
    return tuple(plan)


_FSPK = {t for t, typ in TOPICS.items() if typ.startswith("fspk_msgs/")}


@lru_cache(maxsize=None)
def _float_fields(topic: str) -> tuple[str, ...]:
    """The float fields of a topic's message (normalize makes them float64 arrays)."""
    return tuple(f for f, kind, dtype, _ in _plan(topic) if kind == "number"
                 and dtype.kind == "f")


@lru_cache(maxsize=None)
def _sequences(topic: str) -> tuple[str, ...]:
    return tuple(f for f, kind, _, _ in _plan(topic) if kind == "sequence")


@lru_cache(maxsize=None)
def _shapes(topic: str, n: int):
    """_plan for n members: its numbers as (field, dtype, shape), its strings' and its
    sequences' fields."""
    plan = _plan(topic)
    return (tuple((field, dtype, (n,) if length is None else (n, length))
                  for field, kind, dtype, length in plan if kind == "number"),
            tuple(field for field, kind, _, _ in plan if kind == "string"),
            tuple(field for field, kind, _, _ in plan if kind == "sequence"))


def normalize(topic: str, values: dict, n: int) -> dict:
    """One topic's message (normalized_outputs)."""
    return normalized_outputs({topic: values}, n)[topic]


def normalized_outputs(outputs: dict, n: int) -> dict:
    """A model's outputs, topic -> fields, as their messages would carry them: every field
    present, numeric fields as float64 / bool / int arrays with the batch axis first.

    An array of the right shape and type is kept as it is when nothing but `outputs` holds
    it — a fresh result, or a row of a fresh block that only the outputs' fields view (a
    kernel's output block, perhaps shared by several topics); anything else the model may
    still hold (its state, a block it keeps, another view of one) is copied, C-contiguous,
    since the model may change it later. A model never writes into an output it returned
    (it may keep and read the outputs' dictionary, as the airframe its last air data). At
    N = 1 copying every field cost ~0.2 ms a frame; at N = 10 000, 2.5 ms of an 80 ms frame."""
    refs, ndarray = sys.getrefcount, np.ndarray
    result = {}
    views = {}               # id(base) -> [base, (topic, field) of each of its views]
    for topic, values in outputs.items():
        if topic not in _FSPK:
            result[topic] = values
            continue
        result[topic] = out = {}
        numbers, strings, sequences = _shapes(topic, n)
        for field, dtype, shape in numbers:
            v = values.get(field)
            # held by `values`, `v` and getrefcount's argument only; a view only of an
            # ndarray's block, C-contiguous (a kernel takes its arguments so; a kernel's
            # own result's base is numba's, which may be the model's state)
            if v.__class__ is ndarray and v.shape == shape and v.dtype is dtype \
                    and refs(v) == 3 and v.flags.c_contiguous \
                    and (v.base is None or v.base.__class__ is ndarray):
                out[field] = v
                if v.base is not None:
                    views.setdefault(id(v.base), [v.base]).append((topic, field))
            elif v is None:
                out[field] = np.zeros(shape, dtype=dtype)
            else:
                out[field] = np.array(np.broadcast_to(np.asarray(v).astype(dtype), shape),
                                      order="C")
        for field in strings:
            v = values.get(field)
            out[field] = "" if v is None else v
        for field in sequences:
            v = values.get(field)
            out[field] = np.asarray([] if v is None else v)[None]
    v = None
    for base, *shared in views.values():
        # a base held by its views in the outputs only (and here: the list, `base`, the
        # argument) belongs to these messages; one more holder (the model, another view)
        # may change it
        if refs(base) != len(shared) + 3:
            for topic, field in shared:
                result[topic][field] = result[topic][field].copy()
    return result


class CoreLoop:
    def __init__(self, models: list[SectionModel], n: int = 1, dt: float = 0.02):
        self.by_name = {m.name: m for m in models}
        order = check_acyclic([m.spec() for m in models])
        self.models = [self.by_name[name] for name in order]
        self.n, self.dt = n, dt
        self.produced = {t for m in models for t in (*m.outputs, *m.lagged_outputs)}
        self.history: dict[str, dict[int, dict]] = {}
        self.last: dict[str, dict] = {}
        self.k = 0
        self.run_frame = 0
        self.commands = CommandSchedule()      # entries (section, kind, args)
        self.events: list[tuple[int, str, str, dict]] = []   # (frame, section, kind, args)
        # member -> (frame, "section topic.field") of its first non-finite output
        self.non_finite: dict[int, tuple[int, str]] = {}

    def schedule(self, frame: int, section: str, kind: str, args: dict, run: bool = False):
        """A command for `section` at frame `frame` (run=True: at that RUN frame)."""
        self.by_name[section].check_command(kind, args)
        (self.commands.at_run_frame if run else self.commands.at)(frame, (section, kind, args))

    def frame(self, mode: int = MODE_RUN) -> int:
        """Compute frame k for every model; returns k."""
        k = self.k
        info = FrameInfo(k=k, t=k * self.dt, dt=self.dt, mode=mode,
                         run_frame=self.run_frame if mode == MODE_RUN else 0)
        for section, kind, args in self.commands.due(info):
            self.by_name[section].apply_command(kind, args)
        for m in self.models:
            if mode == MODE_HOLD and m.name in self.last:
                outputs = self.last[m.name]
            else:
                inputs = {}
                for inp in m.inputs:
                    stamp = k - inp.lag
                    if inp.topic not in self.produced or stamp < 0:
                        inputs[inp.name] = None
                    else:
                        inputs[inp.name] = self.history[inp.topic][stamp]
                outputs = m.step(info, inputs)
                self.last[m.name] = outputs
                self.events += [(k, m.name, kind, args) for kind, args in drain(m.events)]
            for topic, values in normalized_outputs(outputs, self.n).items():
                stamp = k - 1 if topic in m.lagged_outputs else k
                self._check_finite(k, m.name, topic, values)
                self.history.setdefault(topic, {})[stamp] = values
        for hist in self.history.values():
            for s in [s for s in hist if s < k - 1]:
                del hist[s]
        if mode == MODE_RUN:
            self.run_frame += 1
        self.k += 1
        return k

    def _check_finite(self, k: int, section: str, topic: str, values: dict):
        """Name each member's first non-finite output (the node's error, per member). The
        message's float fields are summed (a sum is one pass where isfinite and all are
        two), and looked at one by one only when the sum is not finite (a NaN or an
        infinity among them, or finite values whose sum overflows)."""
        if topic in _FSPK:
            floats = [values[f] for f in _float_fields(topic)]
            floats += [v for f in _sequences(topic) if (v := values[f]).dtype.kind == "f"
                       and v.shape[0] == self.n]
        else:
            floats = [v for v in values.values() if isinstance(v, np.ndarray)
                      and v.dtype.kind == "f" and v.ndim and v.shape[0] == self.n]
        if not floats:
            return
        if self.n <= 64:        # a few aircraft: one sum of the fields put end to end
            total = np.concatenate(floats, axis=None).sum()
        else:                   # many: a sum a field (the copy end to end costs twice that)
            total = sum(v.sum() for v in floats)
        if np.isfinite(total):
            return
        for name, v in values.items():
            if isinstance(v, np.ndarray) and v.dtype.kind == "f" and v.ndim \
                    and v.shape[0] == self.n and not np.isfinite(v).all():
                rows = ~np.isfinite(v.reshape(self.n, -1)).all(axis=1)
                for i in np.flatnonzero(rows):
                    self.non_finite.setdefault(int(i), (k, f"{section} {topic}.{name}"))

    def get(self, topic: str, stamp: int | None = None) -> dict:
        hist = self.history[topic]
        return hist[max(hist) if stamp is None else stamp]


__all__ = ["CoreLoop", "normalize", "normalized_outputs", "MODE_INIT", "MODE_RUN", "MODE_HOLD"]
