"""The fspk_msgs definitions read from their .msg files, without ROS.

Used to build the same field dictionaries the nodes publish when the models run without a
graph (batch runner, offline trim), and to register the types with `rosbags`.
"""
from __future__ import annotations

from functools import lru_cache

from fspk_core.paths import ROOT

MSG_DIR = ROOT / "fspk_msgs" / "msg"
SRV_DIR = ROOT / "fspk_msgs" / "srv"


@lru_cache(maxsize=None)
def msg_text(name: str) -> str:
    return (MSG_DIR / f"{name}.msg").read_text()


@lru_cache(maxsize=None)
def fields(name: str) -> tuple[tuple[str, str, int | None], ...]:
    """(field, base type, fixed array length or None; -1 for unbounded) of a message."""
    out = []
    for line in msg_text(name).splitlines():
        line = line.split("#", 1)[0].strip()
        if not line or "=" in line.split()[-1] or "=" in line:
            continue
        typ, field = line.split()[:2]
        length = None
        if typ.endswith("[]"):
            typ, length = typ[:-2], -1
        elif typ.endswith("]"):
            typ, n = typ[:-1].split("[")
            length = int(n)
        out.append((field, typ, length))
    return tuple(out)


def all_msg_names() -> list[str]:
    return sorted(p.stem for p in MSG_DIR.glob("*.msg"))


def default_values(name: str) -> dict:
    """Zero values of a message's data fields (header, frame and run excluded)."""
    import numpy as np
    out = {}
    for field, typ, length in fields(name):
        if field in ("header", "frame", "run"):
            continue
        zero = {"bool": False, "string": ""}.get(typ, 0.0 if typ.startswith("float") else 0)
        if length is None:
            out[field] = zero
        elif length == -1:
            out[field] = []
        else:
            out[field] = (np.zeros(length) if typ.startswith("float")
                          else [zero] * length)
    return out
