"""TASK SWITCH (report §8.6): the word flags and their I/O-panel bit words.

config/flags.yaml holds Table A-1's 37 flags (the report's, in its order), fspk's own beside
them, their defaults and which are read-only; bits() packs them in that order, 16 to a
16-bit word, skipping the words' reserved bits (Figs. 8.6/8.7 are not in the text), and
unpack() reads a panel's words back into flags.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property


from fspk_core.data.aircraft import DataError
from fspk_core.data.files import read_document
from fspk_core.contract.model import CommandError
from fspk_core.paths import CONFIG

FLAGS_FILE = CONFIG / "flags.yaml"
WORD_BITS = 16
SET_BY = {"DRIVE": "the clock", "EGSG": "the engine section's state",
          "TMFWD": "STABIL's feel-trim motor", "TMULK": "STABIL's feel-trim motor",
          "TMON": "STABIL's feel-trim motor"}


@dataclass
class FlagSet:
    names: list[str]
    values: dict[str, int]
    read_only: set[str] = field(default_factory=set)

    report: list[str] = field(default_factory=list)      # Table A-1's, in its order
    reserved: set[tuple[int, int]] = field(default_factory=set)   # (word, bit) not flags
    # the values message() packed last and their words (packed again when one changes)
    packed: tuple | None = field(default=None, init=False, repr=False, compare=False)

    @classmethod
    def load(cls, path=FLAGS_FILE, overrides: dict | None = None) -> "FlagSet":
        doc = read_document(path, DataError)
        report, fspk = doc.get("report", {}), doc.get("fspk", {})
        names = list(report) + list(fspk)
        if len(set(names)) != len(names):
            raise ValueError(f"{path}: a flag is listed twice")
        values = {n: int(v) for n, v in {**report, **fspk}.items()}
        fs = cls(names, values, set(doc.get("read_only", [])), list(report),
                 {tuple(b) for b in doc.get("reserved_bits", [])})
        if overrides:
            fs.check(list(overrides), list(overrides.values()), allow_read_only=False)
            fs.set(list(overrides), list(overrides.values()))
        return fs

    def __getitem__(self, name: str) -> int:
        return self.values[name]

    def check(self, names, values, allow_read_only=False):
        if len(names) != len(values):
            raise CommandError(f"flags: {len(names)} names but {len(values)} values")
        for n, v in zip(names, values):
            if n not in self.values:
                e = CommandError(f"flags: unknown flag {n!r}; valid: {', '.join(self.names)}")
                e.fields = {"valid_names": list(self.names)}
                raise e
            if n in self.read_only and not allow_read_only:
                raise CommandError(f"flags: {n} is read-only (set by {SET_BY.get(n, 'fspk')})")
            if isinstance(v, bool) or not isinstance(v, int):
                raise CommandError(f"flags: {n} must be an integer, got {v!r}")
            if n == "K:PLS" and not 0 <= v <= 11:
                raise CommandError(f"flags: K:PLS must be 0..11, got {v}")
            if n != "K:PLS" and v not in (0, 1):
                raise CommandError(f"flags: {n} must be 0 or 1, got {v}")

    def set(self, names, values):
        for n, v in zip(names, values):
            self.values[n] = int(v)

    def as_lists(self):
        return list(self.names), [self.values[n] for n in self.names]

    def message(self) -> tuple[list[str], list[int], list[int]]:
        """The names, their values and bits(), as a frame's cockpit/flags carries them (fresh
        lists). The words are packed again only when a value has changed: the flags change
        seldom, and packing them took more than the cockpit's arithmetic of a frame."""
        names, values = list(self.names), list(map(self.values.__getitem__, self.names))
        if self.packed is None or self.packed[0] != values:
            self.packed = (list(values), self.bits())
        return names, values, list(self.packed[1])

    @cached_property
    def positions(self) -> dict[str, tuple[int, int]]:
        """Each flag's (word, bit): table order, 16 to a word, the reserved bits skipped
        (the names are fixed at load: worked out once, read every frame by bits())."""
        out, slot = {}, 0
        for n in self.names:
            while (slot // WORD_BITS, slot % WORD_BITS) in self.reserved:
                slot += 1
            out[n] = (slot // WORD_BITS, slot % WORD_BITS)
            slot += 1
        return out

    def bits(self) -> list[int]:
        """The flags packed into words (K:PLS by its low bit: on/off) — the lamp words."""
        pos = self.positions
        words = [0] * (max(w for w, _ in pos.values()) + 1)
        for n, (w, b) in pos.items():
            if self.values[n]:
                words[w] |= 1 << b
        return words

    def unpack(self, words: list[int]) -> dict[str, int]:
        """The writable on/off flags a panel's words set (the inverse of bits(); K:PLS, a
        number, and the read-only flags are not a panel's to set)."""
        out = {}
        for n, (w, b) in self.positions.items():
            if n in self.read_only or n == "K:PLS":
                continue
            out[n] = (int(words[w]) >> b) & 1 if w < len(words) else 0
        return out
