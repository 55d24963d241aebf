"""TASK SWITCH (report §8.6): the 37 word flags and their I/O-panel bit words.

config/flags.yaml holds the flags (19 of FSPK, 18 for users), their defaults and which are
read-only; bits() packs them in table order, 16 to a 16-bit word (Figs. 8.6/8.7 are not in
the text), unpack() the reverse.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import yaml

from fspk_core.contract.model import CommandError
from fspk_core.paths import CONFIG

FLAGS_FILE = CONFIG / "flags.yaml"
WORD_BITS = 16


@dataclass
class FlagSet:
    names: list[str]
    values: dict[str, int]
    read_only: set[str] = field(default_factory=set)

    @classmethod
    def load(cls, path=FLAGS_FILE, overrides: dict | None = None) -> "FlagSet":
        doc = yaml.safe_load(open(path))
        fspk = doc.get("fspk", {})
        user = doc.get("user", [])
        names = list(fspk) + list(user)
        if len(set(names)) != len(names):
            raise ValueError(f"{path}: a flag is listed twice")
        values = {n: int(v) for n, v in fspk.items()}
        values.update({n: 0 for n in user})
        fs = cls(names, values, set(doc.get("read_only", [])))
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
                raise CommandError(f"flags: {n} is read-only (set by the "
                                   f"{'clock' if n == 'DRIVE' else 'engine section'})")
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

    def bits(self) -> list[int]:
        """Flags packed 16 to a word in table order (K:PLS as its low bit: on/off)."""
        words = [0] * ((len(self.names) + WORD_BITS - 1) // WORD_BITS)
        for i, n in enumerate(self.names):
            if self.values[n]:
                words[i // WORD_BITS] |= 1 << (i % WORD_BITS)
        return words

    def unpack(self, words: list[int]) -> dict[str, int]:
        """The flags a panel's bit words set (inverse of bits() for the on/off flags)."""
        out = {}
        for i, n in enumerate(self.names):
            w = words[i // WORD_BITS] if i // WORD_BITS < len(words) else 0
            out[n] = (w >> (i % WORD_BITS)) & 1
        return out
