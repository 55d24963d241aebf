"""The M-70 fixed-point pool (DESIGN §3, report Tables A-1 and A-2).

`Jq` is a 16-bit word whose least significant bit is 2^-q (range ±2^(15-q)), `Kq` a 32-bit
word with LSB 2^-q (range ±2^(31-q)), `I` an integer flag. Attributes apply to the value in
the report's unit. With emulation on, a section passes every pool variable it publishes
through `FieldQuantizer.apply` before the message is encoded: round to the word,
saturate at the range, count overflows.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from fspk_core.numerics import units
from fspk_core.paths import CONFIG

POOL_FILE = CONFIG / "pool.yaml"
_ATTR = re.compile(r"^([JK])(-?\d+)$")


class PoolError(ValueError):
    pass


@dataclass(frozen=True)
class Attribute:
    kind: str      # "J", "K" or "I"
    q: int = 0

    @classmethod
    def parse(cls, text: str) -> "Attribute":
        text = str(text).replace(" ", "")
        if text == "I":
            return cls("I")
        m = _ATTR.match(text)
        if not m:
            raise PoolError(f"attribute {text!r}: expected Jq, Kq or I")
        return cls(m.group(1), int(m.group(2)))

    @property
    def bits(self) -> int:
        return {"J": 16, "K": 32, "I": 32}[self.kind]

    @property
    def lsb(self) -> float:
        return 2.0 ** -self.q if self.kind != "I" else 1.0

    @property
    def word_max(self) -> int:
        return 2 ** (self.bits - 1) - 1

    @property
    def word_min(self) -> int:
        return -(2 ** (self.bits - 1))

    @property
    def range(self) -> float:
        """Magnitude of the representable range, ±2^(15-q) or ±2^(31-q)."""
        return 2.0 ** (self.bits - 1) * self.lsb

    def words(self, value):
        """The words the value (in the report's unit) is held as, and where it overflowed."""
        raw = np.rint(np.asarray(value, dtype=float) / self.lsb)
        over = (raw > self.word_max) | (raw < self.word_min)
        return np.clip(raw, self.word_min, self.word_max), over

    def quantize(self, value):
        """(value as the pool holds it, overflow mask), both in the report's unit."""
        words, over = self.words(value)
        return words * self.lsb, over


@dataclass(frozen=True)
class PoolEntry:
    symbol: str
    attr: Attribute
    unit: str
    field: str | None     # "topic.field" or "topic.field[i]"


@lru_cache(maxsize=4)
def load_pool(path: Path = POOL_FILE) -> dict[str, PoolEntry]:
    data = yaml.safe_load(Path(path).read_text())
    pool = {}
    for i, row in enumerate(data.get("pool", [])):
        where = f"{path}: pool[{i}]"
        try:
            sym = row["symbol"]
            entry = PoolEntry(sym, Attribute.parse(row["attr"]), row["unit"], row.get("field"))
        except (KeyError, TypeError, PoolError) as e:
            raise PoolError(f"{where}: {e}") from None
        if sym in pool:
            raise PoolError(f"{where}: symbol {sym!r} twice")
        pool[sym] = entry
    return pool


_FIELD = re.compile(r"^([a-z0-9_/]+)\.([a-z0-9_]+)(?:\[(\d+)\])?$")


class FieldQuantizer:
    """Quantizes the pool variables carried by one topic's messages."""

    def __init__(self, topic: str, pool: dict[str, PoolEntry] | None = None):
        pool = load_pool() if pool is None else pool
        self.topic = topic
        self.items = []   # (symbol, field, index or None, scale to report unit, Attribute)
        for entry in pool.values():
            if not entry.field or entry.attr.kind == "I":
                continue
            m = _FIELD.match(entry.field)
            if not m:
                raise PoolError(f"{POOL_FILE}: {entry.symbol}: bad field {entry.field!r}")
            t, name, index = m.group(1), m.group(2), m.group(3)
            if t != topic:
                continue
            field_si = units.si_factor(units.field_unit(name) or "-")
            report_si = units.si_factor(entry.unit)
            self.items.append((entry.symbol, name, None if index is None else int(index),
                               field_si / report_si, entry.attr))
        self.overflows: dict[str, int] = {}

    def apply(self, plain: dict) -> int:
        """Quantize the pool fields of a message's plain values ({field: float or
        sequence}, fspk_core.runtime.cdr), replacing them in `plain`; returns this call's overflow
        count."""
        count = 0
        for symbol, name, index, scale, attr in self.items:
            value = plain[name] if index is None else plain[name][index]
            q, over = attr.quantize(value * scale)
            if over:
                count += 1
                self.overflows[symbol] = self.overflows.get(symbol, 0) + 1
            out = float(q) / scale
            if index is None:
                plain[name] = out
            else:
                plain[name] = (*plain[name][:index], out, *plain[name][index + 1:])
        return count
