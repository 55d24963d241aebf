"""A configurable participant with no physics: the protocol's test and benchmark load.

It reads its inputs with the lags it is given and publishes, on each output topic, the
message type that topic carries with its first float field set to a deterministic function
of the inputs' first float fields — so a wrong stamp anywhere shows in every later value.
Options: inputs [[topic, lag], ...], outputs [topic, ...], lagged_outputs [...],
delay_s (random compute delay up to this), stall_at (frame at which it stops answering)
for stall_s seconds (default: for good).
"""
from __future__ import annotations

import random
import time

import numpy as np

from fspk_core.contract.model import SectionModel
from fspk_core.runtime.msgdefs import fields
from fspk_core.contract.protocol import InputSpec, ParticipantSpec
from fspk_core.contract.topics import TOPICS


def _first_float(topic: str) -> str | None:
    name = TOPICS[topic].split("/")[-1]
    return next((f for f, typ, length in fields(name)
                 if typ == "float64" and length is None), None)


def participant_spec(participant: str, options: dict) -> ParticipantSpec:
    return ParticipantSpec(
        participant,
        tuple(InputSpec(f"in{i}", t, int(lag)) for i, (t, lag) in enumerate(options.get("inputs", []))),
        tuple(options.get("outputs", [])), tuple(options.get("lagged_outputs", [])))


def relay_class(participant: str, options: dict) -> type[SectionModel]:
    spec = participant_spec(participant, options)
    return type(f"Relay_{participant}", (RelayModel,), {
        "name": participant, "inputs": spec.inputs, "outputs": spec.outputs,
        "lagged_outputs": spec.lagged_outputs})


class RelayModel(SectionModel):
    def __init__(self, delay_s: float = 0.0, stall_at: int | None = None,
                 stall_s: float = 3600.0, salt: float = 1.0):
        self.delay_s = delay_s
        self.stall_at = stall_at
        self.stall_s = stall_s
        self.salt = salt
        self._rng = random.Random()   # wall-clock seeded on purpose: delays must not matter
        self._out_fields = {t: _first_float(t) for t in (*self.outputs, *self.lagged_outputs)}
        self._in_fields = {i.name: _first_float(i.topic) for i in self.inputs}

    def step(self, frame, inputs):
        if self.stall_at is not None and frame.k == self.stall_at:
            time.sleep(self.stall_s)
        if self.delay_s:
            time.sleep(self._rng.uniform(0.0, self.delay_s))
        acc = self.salt + 1e-3 * frame.k + frame.mode
        for name, values in inputs.items():
            if values is not None and self._in_fields[name]:
                acc = np.sin(acc + 0.5 * values[self._in_fields[name]])
        out = {t: ({f: np.atleast_1d(acc)} if f else {}) for t, f in self._out_fields.items()}
        if frame.k == 0:
            for t in self.lagged_outputs:
                out.pop(t)
        return out


def make_node(namespace, participant, options, context):
    from fspk_core.runtime.section import SectionNode
    cls = relay_class(participant, options)
    model = cls(delay_s=float(options.get("delay_s", 0.0)), stall_at=options.get("stall_at"),
                stall_s=float(options.get("stall_s", 3600.0)),
                salt=float(options.get("salt", 1.0)))
    return SectionNode(cls, namespace=namespace, model=model, participant=participant,
                       context=context)


def report_dataflow(delay_s: float = 0.0) -> dict[str, dict]:
    """Relay options wiring 8 participants as the report's data flow (DESIGN §2 table),
    an autopilot included: the protocol's load with no physics."""
    flow = {
        "airframe": ([("aero/coefficients", 1), ("gear/loads", 1), ("engine/outputs", 1)],
                     ["airframe/state", "airframe/air", "airframe/trim"], ["airframe/forces"]),
        "cockpit": ([("airframe/air", 0), ("airframe/trim", 0), ("autopilot/scas", 1)],
                    ["cockpit/controls", "cockpit/flags"], []),
        "engine": ([("airframe/air", 0), ("cockpit/controls", 0), ("airframe/forces", 1)],
                   ["engine/outputs"], []),
        "gear": ([("airframe/state", 0), ("cockpit/controls", 0)], ["gear/loads"], []),
        "aero": ([("airframe/air", 0), ("engine/outputs", 0), ("cockpit/controls", 0)],
                 ["aero/coefficients"], []),
        "instruments": ([("airframe/state", 0), ("airframe/air", 0), ("gear/loads", 0),
                         ("aero/coefficients", 0), ("engine/outputs", 0),
                         ("cockpit/controls", 0), ("airframe/forces", 1)],
                        ["instruments/signals"], []),
        "visual": ([("airframe/state", 0), ("instruments/signals", 0)], ["visual/eyepoint"], []),
        "autopilot": ([("airframe/state", 0), ("instruments/signals", 0)],
                      ["autopilot/scas"], []),
    }
    return {name: {"inputs": [list(i) for i in ins], "outputs": outs, "lagged_outputs": lagged,
                   "delay_s": delay_s, "salt": 1.0 + 0.1 * n}
            for n, (name, (ins, outs, lagged)) in enumerate(flow.items())}
