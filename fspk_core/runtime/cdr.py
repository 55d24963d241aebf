"""fspk messages <-> their CDR bytes, without rclpy's Python message objects.

The section nodes subscribe raw and publish bytes: building and reading a rclpy message
(property setters, a Header and a Time object each) cost more than a section's model at
N = 1 (docs/performance.md). A `Codec` is compiled from the message class's field types
(nested messages expanded): runs of fixed-size
fields become one `struct` (little-endian CDR, each field aligned to its size from byte 4,
zero padding), strings and sequences are read one by one. rclpy and rosbags read what it
writes as the message rclpy would have written, and it reads what rclpy writes
(tests/test_cdr_unit.py, every fspk message type). Only padding differs: Fast CDR leaves
those bytes as it finds them where the codec writes zeros, and pads an empty sequence of
8-byte numbers, which rosbags cannot read.

Values follow the models' batch convention (fspk_core.contract.model): a scalar field is an array of
shape (1,), a fixed or variable array (1, L); strings (and string arrays) stay as they are.
"""
from __future__ import annotations

import math
import re
import struct
from functools import lru_cache

import numpy as np

PRIMITIVES = {"double": "d", "float": "f", "int8": "b", "uint8": "B", "octet": "B",
              "char": "B", "boolean": "?", "int16": "h", "uint16": "H", "int32": "i",
              "uint32": "I", "int64": "q", "uint64": "Q"}
ENCAPSULATION = b"\x00\x01\x00\x00"   # CDR, little-endian
_ARRAY = re.compile(r"^(.+)\[(\d+)\]$")
_SEQUENCE = re.compile(r"^sequence<([^,>]+)(?:, \d+)?>$")


_STAMP_KEYS = ("header.stamp.sec", "header.stamp.nanosec", "header.frame_id", "frame", "run")
# How `Codec.plain` converts a field (compared by identity)
_SCALAR, _ARRAY_FIELD, _LEAVES, _STRINGS = "scalar", "array", "leaves", "strings"
_CASTS = {"f": float, "b": bool, "i": int, "u": int}


class CodecError(ValueError):
    pass


def _align(pos: int, size: int) -> int:
    return pos + (-pos) % size


class _Run:
    """Consecutive fixed-size fields: one struct per start offset modulo 8."""

    def __init__(self, items):
        self.items = items                       # (name, code, count or None)
        self.names = [name for name, _, _ in items]
        self.scalar = all(count is None for _, _, count in items)
        self._structs = {}

    def layout(self, pos: int) -> struct.Struct:
        key = pos % 8
        st = self._structs.get(key)
        if st is None:
            fmt, p = "<", pos
            for _, code, count in self.items:
                size = struct.calcsize(code)
                pad = (-p) % size
                fmt += "x" * pad + (f"{count}{code}" if count else code)
                p += pad + size * (count or 1)
            st = self._structs[key] = struct.Struct(fmt)
        return st


def frame_of(raw: bytes) -> int:
    """The `frame` field of a serialized fspk message (header, then uint64 frame), read
    without decoding the rest."""
    if raw[:2] != ENCAPSULATION[:2]:
        raise CodecError("not little-endian CDR")
    try:
        (length,) = struct.unpack_from("<I", raw, 4 + 8)
        (frame,) = struct.unpack_from("<Q", raw, 4 + _align(8 + 4 + length, 8))
    except struct.error as e:
        raise CodecError(f"unreadable message ({e})") from None
    return frame


def _run_offset(raw: bytes) -> int:
    """Where the `run` of a serialized fspk message (header, uint64 frame, uint32 run) is."""
    try:
        (length,) = struct.unpack_from("<I", raw, 4 + 8)
    except struct.error as e:
        raise CodecError(f"unreadable message ({e})") from None
    offset = 4 + _align(8 + 4 + length, 8) + 8
    if len(raw) < offset + 4:
        raise CodecError("unreadable message (too short for its run)")
    return offset


def run_of(raw: bytes) -> int:
    """The `run` field of a serialized fspk message stamped with a frame, read without
    decoding the rest."""
    (run,) = struct.unpack_from("<I", raw, _run_offset(raw))
    return run


def with_run(raw: bytes, run: int) -> bytes:
    """The message with another `run` (a recording played into a new run: fspk replay)."""
    offset = _run_offset(raw)
    return raw[:offset] + struct.pack("<I", run) + raw[offset + 4:]


@lru_cache(maxsize=None)
def carries_run(type_name: str) -> bool:
    """Whether a message type is stamped header, frame, run (every fspk frame message)."""
    from fspk_core.runtime import ros
    if not type_name.startswith("fspk_msgs/"):
        return False
    return list(ros.msg_class(type_name).get_fields_and_field_types())[:3] == [
        "header", "frame", "run"]


def _flatten(type_name: str, prefix: str = ""):
    """(dotted name, base type, None | array length | -1 for a sequence) of every leaf of a
    message, nested messages expanded in order."""
    from fspk_core.runtime import ros
    cls = ros.msg_class(type_name)
    for field, rostype in cls.get_fields_and_field_types().items():
        m = _ARRAY.match(rostype) or _SEQUENCE.match(rostype)
        base = m.group(1) if m else rostype
        length = (int(m.group(2)) if m.lastindex == 2 else -1) if m else None
        name = prefix + field
        if base in PRIMITIVES or base == "string":
            yield name, base, length
        elif "/" in base and length is None:
            pkg, sub = base.split("/")
            yield from _flatten(f"{pkg}/msg/{sub}", name + ".")
        else:
            raise CodecError(f"{type_name}.{field}: type {rostype} has no codec")


class Codec:
    """Encode and decode one message type (`pkg/msg/Name`)."""

    def __init__(self, type_name: str):
        self.type_name = type_name
        items = list(_flatten(type_name))
        self.segments = []                       # _Run, or (kind, name, code)
        run = []
        for name, typ, length in items:
            if typ != "string" and length != -1:
                run.append((name, PRIMITIVES[typ], length))
                continue
            if run:
                self.segments.append(_Run(run))
                run = []
            kind = ("string" if length is None else "strings") if typ == "string" else "seq"
            self.segments.append((kind, name, PRIMITIVES.get(typ)))
        if run:
            self.segments.append(_Run(run))
        self._last = (None, None)                # (raw, values) of the last message decoded
        # What a model sees: top-level fields but the header and the frame; a nested
        # message (sensor_msgs' vectors) as one array of its fields.
        self.kinds = {}                          # field -> (dtype or "string", array?, leaves)
        for name, typ, length in items:
            if name in ("frame", "run") or name.startswith("header."):
                continue
            top = name.split(".")[0]
            dtype = "string" if typ == "string" else np.dtype("<" + PRIMITIVES[typ])
            if top != name:
                leaves = self.kinds.get(top, (dtype, True, []))[2]
                self.kinds[top] = (dtype, True, leaves + [name])
            else:
                self.kinds[name] = (dtype, length is not None, None)
        # how `plain` converts each field: (kind, its argument, leaves), the argument being a
        # scalar's cast, an array's dtype, the leaves' dtype or whether strings are an array
        self._plans = {}
        for name, (dtype, array, leaves) in self.kinds.items():
            if leaves:
                self._plans[name] = (_LEAVES, dtype, leaves)
            elif dtype == "string":
                self._plans[name] = (_STRINGS, array, None)
            elif array:
                self._plans[name] = (_ARRAY_FIELD, dtype, None)
            else:
                self._plans[name] = (_SCALAR, _CASTS[dtype.kind], None)
        self._float_scalars = [n for n, t, length in items if t in ("double", "float")
                               and length is None]
        self._float_arrays = [n for n, t, length in items if t in ("double", "float")
                              and length is not None]
        # immutable: `plain` copies this dict shallowly for every message
        self.defaults = {n: ("" if t == "string" else () if length == -1 else
                             (_zero(t),) * length if length else _zero(t))
                         for n, t, length in items}

    # ---- decoding -------------------------------------------------------------------
    def values(self, raw: bytes) -> dict:
        """Every field as a Python value (arrays as tuples or lists), header included. The
        dict is shared with the next caller that passes the same bytes (the readers of a
        topic in one process each get the message: it is decoded once): read, never write."""
        last_raw, last_values = self._last
        if raw == last_raw:
            return last_values
        if raw[:2] != ENCAPSULATION[:2]:
            raise CodecError(f"{self.type_name}: not little-endian CDR")
        try:
            values = self._values(raw)
        except (struct.error, UnicodeDecodeError) as e:
            raise CodecError(f"{self.type_name}: unreadable message ({e})") from None
        self._last = (raw, values)
        return values

    def _values(self, raw: bytes) -> dict:
        out, pos = {}, 0
        for seg in self.segments:
            if seg.__class__ is _Run:
                st = seg.layout(pos)
                flat = st.unpack_from(raw, 4 + pos)
                pos += st.size
                if seg.scalar:
                    out.update(zip(seg.names, flat))
                    continue
                i = 0
                for name, _, count in seg.items:
                    if count is None:
                        out[name] = flat[i]
                        i += 1
                    else:
                        out[name] = flat[i:i + count]
                        i += count
                continue
            kind, name, code = seg
            pos = _align(pos, 4)
            (n,) = struct.unpack_from("<I", raw, 4 + pos)
            pos += 4
            if kind == "string":
                out[name] = raw[4 + pos:4 + pos + n - 1].decode()
                pos += n
            elif kind == "strings":
                texts = []
                for _ in range(n):
                    pos = _align(pos, 4)
                    (m,) = struct.unpack_from("<I", raw, 4 + pos)
                    texts.append(raw[4 + pos + 4:4 + pos + 3 + m].decode())
                    pos += 4 + m
                out[name] = texts
            else:
                size = struct.calcsize(code)
                if n:
                    pos = _align(pos, size)
                out[name] = list(struct.unpack_from(f"<{n}{code}", raw, 4 + pos))
                pos += n * size
        return out

    def fields(self, raw: bytes) -> "Fields":
        """The model's view of a message (header and frame left out), converted lazily."""
        return Fields(self.values(raw), self.kinds)

    # ---- encoding -------------------------------------------------------------------
    def plain(self, frame: int, stamp_ns: int, values: dict, frame_id: str = "",
              run: int = 0) -> dict:
        """A model's output (batch convention, element 0 taken) as plain Python values,
        every field present; fields the model leaves out keep their zero value. `run`: the
        run's identity, for the messages that carry one (Frame, Done)."""
        out = dict(self.defaults)
        sec, nanosec = divmod(int(stamp_ns), 1_000_000_000)
        for key, v in zip(_STAMP_KEYS, (sec, nanosec, frame_id, int(frame), int(run))):
            if key in out:
                out[key] = v
        plans = self._plans
        for name, v in values.items():
            plan = plans.get(name)
            if plan is None:
                continue
            how, arg, leaves = plan
            if how is _SCALAR:                      # element 0 of the batch, cast
                out[name] = arg(v.item(0) if v.__class__ is np.ndarray else v)
            elif how is _ARRAY_FIELD:
                a = np.asarray(v)
                a = a[0] if a.ndim == 2 else a
                out[name] = (a if a.dtype == arg else a.astype(arg)).tolist()
            elif how is _LEAVES:
                a = np.asarray(v, dtype=arg)
                for leaf, x in zip(leaves, (a[0] if a.ndim == 2 else a).tolist()):
                    out[leaf] = x
            else:                                   # a string, or strings if arg
                if isinstance(v, np.ndarray) and v.ndim == (2 if arg else 1):
                    v = v[0]
                out[name] = [str(x) for x in v] if arg else str(v)
        return out

    def finite(self, plain: dict) -> bool:
        """Whether every float of a message's plain values is finite, in one sum (NaN and
        infinities carry through it). A sum of finite values beyond the float range also
        says False: the caller then looks field by field."""
        total = 0.0
        for name in self._float_scalars:
            total += plain[name]
        for name in self._float_arrays:
            total += sum(plain[name])
        return math.isfinite(total)

    def encode(self, plain: dict) -> bytes:
        parts, pos = [ENCAPSULATION], 0
        for seg in self.segments:
            if seg.__class__ is _Run:
                st = seg.layout(pos)
                if seg.scalar:
                    flat = [plain[n] for n in seg.names]
                else:
                    flat = []
                    for name, _, count in seg.items:
                        v = plain[name]
                        if count is None:
                            flat.append(v)
                        elif len(v) != count:
                            raise CodecError(f"{self.type_name}.{name}: needs {count} "
                                             f"values, got {len(v)}")
                        else:
                            flat.extend(v)
                try:
                    parts.append(st.pack(*flat))
                except struct.error as e:
                    raise CodecError(f"{self.type_name}: {e} (fields "
                                     f"{', '.join(seg.names)})") from None
                pos += st.size
                continue
            kind, name, code = seg
            v = plain[name]
            pad = (-pos) % 4
            if kind == "string":
                data = v.encode() + b"\x00"
                parts.append(b"\x00" * pad + struct.pack("<I", len(data)) + data)
                pos += pad + 4 + len(data)
            elif kind == "strings":
                chunk = bytearray(b"\x00" * pad + struct.pack("<I", len(v)))
                pos += pad + 4
                for text in v:
                    data = text.encode() + b"\x00"
                    p = (-pos) % 4
                    chunk += b"\x00" * p + struct.pack("<I", len(data)) + data
                    pos += p + 4 + len(data)
                parts.append(bytes(chunk))
            else:
                size = struct.calcsize(code)
                head = b"\x00" * pad + struct.pack("<I", len(v))
                pos += pad + 4
                # no alignment for an empty one (Fast CDR pads it, rosbags cannot read that)
                p = (-pos) % size if v else 0
                parts.append(head + b"\x00" * p + struct.pack(f"<{len(v)}{code}", *v))
                pos += p + size * len(v)
        return b"".join(parts)


class Fields(dict):
    """A message's fields in the batch convention, converted on first access (a model
    reads a few fields of each input; converting all of them would dominate a frame)."""

    def __init__(self, values: dict, kinds: dict):
        super().__init__()
        self._values, self._kinds = values, kinds

    def __missing__(self, name):
        dtype, array, leaves = self._kinds[name]
        v = [self._values[leaf] for leaf in leaves] if leaves else self._values[name]
        if dtype == "string":
            out = v
        elif array:
            out = np.array(v, dtype=dtype)[None]
        else:
            out = np.array([v], dtype=dtype if dtype.kind == "f" else None)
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


@lru_cache(maxsize=None)
def codec(type_name: str) -> Codec:
    return Codec(type_name)


class Ticks:
    """Each tick's Frame decoded once: a node reads its roster version before computing the
    frame and its time and mode while computing it."""

    def __init__(self):
        self._codec = codec("fspk_msgs/msg/Frame")
        self._k, self._values = None, None

    def values(self, k: int, raw: bytes) -> dict:
        if k != self._k:
            self._k, self._values = k, self._codec.values(raw)
        return self._values


def done(frame: int, participant: str, compute_s: float = 0.0, overflows: int = 0,
         error: str = "", end: str = "", *, stamp_ns: int = 0, frame_id: str = "",
         run: int = 0) -> bytes:
    """A participant's Done of a frame (DESIGN §2) in run `run`, encoded."""
    c = codec("fspk_msgs/msg/Done")
    return c.encode(c.plain(frame, stamp_ns, {"participant": participant,
                                              "compute_s": compute_s, "overflows": overflows,
                                              "error": error, "end": end}, frame_id, run))


def _zero(typ: str):
    return False if typ == "boolean" else 0.0 if typ in ("double", "float") else 0

