"""The contract between a section's model (plain numpy) and the runtimes that drive it:
the ROS node (`fspk_core.runtime.section`), the in-process core loop and the batch runner.
"""
from __future__ import annotations

import abc
import pickle
from dataclasses import dataclass

import numpy as np

from fspk_core.contract.protocol import MODE_HOLD, MODE_INIT, MODE_RUN, InputSpec, ParticipantSpec


@dataclass(frozen=True)
class ServiceSpec:
    """A service of a section: its name (relative to the namespace), type and command kind;
    the request's fields (but `frame`) become the command's arguments."""
    name: str
    srv_type: str
    kind: str


@dataclass(frozen=True)
class FrameInfo:
    k: int
    t: float
    dt: float
    mode: int = MODE_RUN
    fixed_point: bool = False
    run_frame: int = 0

    @property
    def drive(self) -> int:
        """The report's DRIVE flag: 0 initial values / trim, 1 motion."""
        return 1 if self.mode == MODE_RUN else 0

    @property
    def init(self) -> bool:
        return self.mode == MODE_INIT

    @property
    def hold(self) -> bool:
        return self.mode == MODE_HOLD


class CommandError(ValueError):
    """A command (service request, scenario event) the model refuses; says why."""


def unknown_keys(unknown, known) -> str:
    """'unknown key(s) a, b', each with the closest known name where one is near (a typo:
    "tas_k (did you mean tas_kt?)")."""
    import difflib
    known = [str(k) for k in known]
    parts = []
    for key in sorted(map(str, unknown)):
        near = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
        parts.append(f"{key} (did you mean {near[0]}?)" if near else key)
    return f"unknown key(s) {', '.join(parts)}"


def number(what: str, v, lo: float = -np.inf, hi: float = np.inf) -> float:
    """A command's argument that must be a finite number in [lo, hi]; CommandError naming
    it otherwise."""
    if (isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, float, np.integer,
                                                               np.floating))
            or not np.isfinite(v) or not lo <= v <= hi):
        bounds = f" in [{lo:g}, {hi:g}]" if np.isfinite(lo) or np.isfinite(hi) else ""
        raise CommandError(f"{what} must be a finite number{bounds}, got {v!r}")
    return float(v)


def switch(what: str, v) -> bool:
    """A command's argument that must be true or false."""
    if not isinstance(v, (bool, np.bool_)):
        raise CommandError(f"{what} must be true or false, got {v!r}")
    return bool(v)


class SectionModel(abc.ABC):
    """One computation section of FSPK-I.

    Subclasses set `name`, `inputs` (InputSpec, lag 0/1), `outputs` (topics stamped k) and
    `lagged_outputs` (topics published during frame k stamped k-1), and implement `step`.
    `step(frame, inputs)` gets each input's fields (batch convention of fspk_core.runtime.cdr;
    None where a lag-1 input has no earlier frame) and returns {topic: {field: value}}; for a
    lagged output it returns the fields of frame k-1 (or omits the topic at the first frame).
    Commands (flags, pulses, engine failures, wind) arrive through `check_command`, which
    raises CommandError with the reason, and `apply_command`, called at the start of the
    frame the command is scheduled for. A model that clamps or refuses part of an input
    appends (topic, field, value, reason) to `self.warnings`; the node names each in
    /diagnostics and on `events`. A model that detects a crash or a limit of the airframe
    appends (kind, args) to `self.events`, kind one of EVENT_KINDS, args a JSON-able dict with
    at least "what" and "member" (the batch index); the node publishes it on `events` and a
    crash ends the flight (docs/frame-protocol.md). Both lists exist on every model from
    its construction (`__new__`). Every output must be finite: a non-finite value is an error
    of the section, named with its field and frame.

    Its state is declared: `state_attrs` names the attributes a later frame depends on
    (integrators, filters, delay lines, latched commands, and the options a run may change),
    and `snapshot` keeps exactly those — a cache or a table added later never becomes state
    by accident. A model that declares none (a plug-in written before the declaration) keeps
    every attribute but `static_attrs` (docs/plug-in-contract.md).
    """
    name = "section"
    inputs: tuple[InputSpec, ...] = ()
    outputs: tuple[str, ...] = ()
    lagged_outputs: tuple[str, ...] = ()
    commands: tuple[str, ...] = ()
    services: tuple[ServiceSpec, ...] = ()
    # The attributes `snapshot()` keeps; None: every attribute but `static_attrs` (and the
    # warnings and events lists, which a frame empties).
    state_attrs: tuple[str, ...] | None = None
    # Undeclared state only: attributes built from the aircraft data that no frame changes,
    # left out of `snapshot()` (a restarted participant rebuilds them from the same data).
    static_attrs: tuple[str, ...] = ("c", "t")

    def __new__(cls, *args, **kwargs):
        self = super().__new__(cls)
        self.warnings = []          # (topic, field, value, reason): drained by the runtime
        self.events = []            # (kind, args), kind in EVENT_KINDS: drained likewise
        return self

    def spec(self) -> ParticipantSpec:
        return ParticipantSpec(self.name, tuple(self.inputs), tuple(self.outputs),
                               tuple(self.lagged_outputs))

    @abc.abstractmethod
    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        """Compute frame k from its inputs; returns {topic: {field: value}}."""

    def check_command(self, kind: str, args: dict) -> None:
        if kind not in self.commands:
            raise CommandError(f"{self.name}: unknown command {kind!r} "
                               f"(known: {', '.join(self.commands) or 'none'})")

    def apply_command(self, kind: str, args: dict) -> None:
        raise CommandError(f"{self.name}: unknown command {kind!r}")

    def tunable_options(self, options: dict) -> set[str]:
        """Which of its options may change during a run (ROS parameters, `set_parameters`,
        applied at the next frame): by default the numbers and switches it keeps as
        attributes of that name (a structured option is a JSON text as a parameter, and is
        fixed for the run)."""
        return {name for name, value in options.items() if name in vars(self)
                and isinstance(value, (bool, int, float))}

    def set_option(self, name: str, value) -> None:
        setattr(self, name, value)

    def state_names(self) -> tuple[str, ...]:
        """The attributes that are its state (`state_attrs`, or today's rule without it)."""
        if self.state_attrs is not None:
            return tuple(self.state_attrs)
        return tuple(k for k in vars(self)
                     if k not in self.static_attrs and k not in ("warnings", "events"))

    def snapshot(self) -> bytes:
        """Its state (`state_names`) pickled: with `restore` it makes a model built afresh
        from the same data continue bit for bit (policy hold's restart,
        docs/reliability.md)."""
        return pickle.dumps({k: getattr(self, k) for k in self.state_names()},
                            protocol=pickle.HIGHEST_PROTOCOL)

    def restore(self, snapshot: bytes) -> None:
        vars(self).update(pickle.loads(snapshot))


__all__ = ["FrameInfo", "SectionModel", "CommandError", "InputSpec", "ServiceSpec", "flag_values",
           "MODE_INIT", "MODE_RUN", "MODE_HOLD"]


# What a model may report on `events` by itself: "crash" ends the flight, "limit" is named
EVENT_KINDS = ("crash", "limit")


def drain(items: list) -> list:
    """What a model appended to its `warnings` or `events` list since the last call."""
    if not items:
        return []
    out = list(items)
    items.clear()
    return out


def non_finite(values: dict):
    """(field, value) of the first non-finite float field of a model's values, or None.
    Every float field is checked in one call (a call per field cost more than the check at
    N = 1), and looked at one by one only when something is not finite."""
    floats = [a.ravel() for a in (np.asarray(v) for v in values.values()
                                  if not isinstance(v, str)) if a.dtype.kind == "f"]
    if not floats or np.isfinite(np.concatenate(floats)).all():
        return None
    for name, v in values.items():
        a = np.asarray(v) if not isinstance(v, str) else None
        if a is not None and a.dtype.kind == "f":
            bad = ~np.isfinite(a)
            if bad.any():
                return name, float(a[bad].ravel()[0])
    return None


def flag_values(flags) -> dict[str, int]:
    """The cockpit's flags (the fields of a cockpit/flags message) as {name: value}."""
    if flags is None:
        return {}
    return dict(zip(flags["names"], np.ravel(flags["values"]).astype(int).tolist()))
