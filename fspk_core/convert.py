"""Messages <-> the models' field dictionaries (the batch convention of the models).

Model side: every value has a leading batch axis — a scalar field is an array of shape (N,),
a float64[3] field (N, 3). A node runs its model with N = 1 and converts element 0.
"""
from __future__ import annotations

import re

import numpy as np

_SEQ = re.compile(r"^sequence<(\w+)(?:, \d+)?>$")
_ARR = re.compile(r"^(\w+)\[(\d+)\]$")
_FLOAT = {"double", "float"}
_INT = {"int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "octet"}


def _kind(rostype: str):
    m = _ARR.match(rostype) or _SEQ.match(rostype)
    base = m.group(1) if m else rostype
    shape = "array" if m else "scalar"
    if base in _FLOAT:
        return "float", shape
    if base in _INT:
        return "int", shape
    if base == "boolean":
        return "bool", shape
    if base == "string":
        return "string", shape
    return "other", shape


class Converter:
    """Fills and reads one message type; `skip` fields are handled by the caller."""

    def __init__(self, msg_cls, skip=("header", "frame")):
        self.cls = msg_cls
        self.fields = []
        for name, rostype in msg_cls.get_fields_and_field_types().items():
            if name in skip:
                continue
            self.fields.append((name,) + _kind(rostype))
        self.names = [f[0] for f in self.fields]
        self.has_frame = "frame" in msg_cls.get_fields_and_field_types()

    def to_msg(self, frame: int, stamp_ns: int, values: dict, frame_id: str = ""):
        msg = self.cls()
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(int(stamp_ns), 1_000_000_000)
        msg.header.frame_id = frame_id
        if self.has_frame:
            msg.frame = int(frame)
        self.fill(msg, values)
        return msg

    def fill(self, msg, values: dict):
        for name, kind, shape in self.fields:
            if name not in values:
                continue
            v = values[name]
            if kind == "other":                 # a nested message from an array
                sub = getattr(msg, name)
                vals = np.ravel(np.asarray(v, dtype=float)[0] if np.ndim(v) == 2 else v)
                for fname, x in zip(sub.get_fields_and_field_types(), vals):
                    setattr(sub, fname, float(x))
                continue
            if shape == "scalar":
                v = v[0] if isinstance(v, np.ndarray) and v.ndim else v
                if kind == "float":
                    v = float(v)
                elif kind == "int":
                    v = int(v)
                elif kind == "bool":
                    v = bool(v)
            else:
                v = np.asarray(v)
                if v.ndim == 2:
                    v = v[0]
                if kind == "float":
                    v = v.astype(float)
                elif kind == "bool":
                    v = [bool(b) for b in v]
                elif kind == "int":
                    v = [int(b) for b in v]
                else:
                    v = list(v)
            setattr(msg, name, v)
        return msg

    def from_msg(self, msg) -> "MessageFields":
        return MessageFields(msg, self.kinds)

    @property
    def kinds(self) -> dict:
        kinds = self.__dict__.get("_kinds")
        if kinds is None:
            kinds = self.__dict__["_kinds"] = {n: (k, s) for n, k, s in self.fields}
        return kinds


class MessageFields(dict):
    """A message's fields in the batch convention, converted on first access (a model
    reads a few fields of each input; converting all of them would dominate a frame)."""

    def __init__(self, msg, kinds):
        super().__init__()
        self._msg, self._kinds = msg, kinds

    def __missing__(self, name):
        kind, shape = self._kinds[name]
        v = getattr(self._msg, name)
        if kind in ("string", "other"):
            out = v
        elif shape == "scalar":
            out = np.array([v], dtype=float if kind == "float" else None)
        else:
            out = np.asarray(v, dtype=float if kind == "float" else None)[None]
        self[name] = out
        return out

    def get(self, name, default=None):
        return self[name] if name in self._kinds else default

    def __contains__(self, name):
        return name in self._kinds

    def keys(self):
        return self._kinds.keys()

    def items(self):
        return ((n, self[n]) for n in self._kinds)

    def values(self):
        return (self[n] for n in self._kinds)

    def __iter__(self):
        return iter(self._kinds)

    def __len__(self):
        return len(self._kinds)


def stamp_ns(t: float) -> int:
    """Simulated time t [s] as integer nanoseconds (bag timestamps must be ints)."""
    return int(round(t * 1e9))
