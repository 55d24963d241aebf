"""A participant's pure part: its model in the frame, without ROS — the commands due applied,
the stamped inputs decoded and checked, the step (or, in HOLD, the last outputs again), the
outputs checked finite, quantized for the fixed-point frame and encoded with their stamps.
`SectionNode` is the rclpy adapter around it: it gates the inputs by stamp, publishes what
`compute` returns and reports Done (docs/frame-protocol.md).
"""
from __future__ import annotations

import traceback
from dataclasses import dataclass, field

from fspk_core.contract.model import FrameInfo, SectionModel, drain, non_finite
from fspk_core.contract.protocol import MAX_WINDOW, InputSpec
from fspk_core.contract.schedule import CommandSchedule
from fspk_core.contract.topics import TOPICS
from fspk_core.numerics.fixed_point import FieldQuantizer
from fspk_core.runtime.cdr import CodecError, codec


@dataclass
class Outcome:
    """What computing a frame gave, in the order it happened: `happened` holds
    ("event", kind, args) — a command applied, a crash, a limit — and ("reject", topic,
    field, reason) — an input or output refused; `error` ends the participant."""
    encoded: list = field(default_factory=list)       # (topic, raw CDR), in publishing order
    happened: list = field(default_factory=list)
    overflows: int = 0                                # fixed-point overflows of the outputs
    end: str = ""                                     # the flight ends with this frame (why)
    error: str = ""
    trace: str = ""                                   # the error's traceback, for the log


class ParticipantCore:
    def __init__(self, model_cls: type[SectionModel], name: str, frame_ids: dict[str, str],
                 run_events=(), finite_outputs: bool = True):
        self.model_cls = model_cls
        self.name = name
        self.model: SectionModel | None = None
        self.frame_ids = frame_ids            # topic -> its header's frame_id
        # every section's outputs are checked finite; the test kit's scripted neighbours
        # publish what they are told, bad values included (they inject faults)
        self.finite_outputs = finite_outputs
        self.lagged = set(model_cls.lagged_outputs)
        # commands by frame (services, parameters, replay) and the scenario's by RUN frame
        self.commands = CommandSchedule(run_events)
        self.last_outputs: dict | None = None
        self.last_valid: dict[str, dict] = {}
        # policy hold: the encoded outputs of the last frames, in the checkpoint, sent again
        # after a restart for a consumer whose producer died before it read them
        self.recent: dict[int, list[tuple[str, bytes]]] = {}
        topics = (*model_cls.outputs, *model_cls.lagged_outputs)
        self.codecs = {t: codec(TOPICS[t]) for t in
                       ("frame", *(i.topic for i in model_cls.inputs), *topics)}
        self.quantizers = {t: FieldQuantizer(t) for t in topics}

    def compute(self, frame: FrameInfo, got: dict, t_ns: int, dt_ns: int, run: int) -> Outcome:
        """Frame k from the inputs the gate held for it (`got`: input name -> raw, None
        where a lag-1 input has no earlier frame); its outputs stamped with the frame's
        simulated time `t_ns` (a lagged output: the frame before's) and the run."""
        k, out = frame.k, Outcome()
        try:
            for kind, args in self.commands.due(frame):
                if kind == "parameter":          # a tunable option (declare_options)
                    for name, value in args.items():
                        self.model.set_option(name, value)
                else:
                    self.model.apply_command(kind, args)
                out.happened.append(("event", kind, args))
            if frame.hold and self.last_outputs is not None:
                outputs = self.last_outputs
            else:
                inputs = {inp.name: self._input_values(inp, got[inp.name], out)
                          for inp in self.model_cls.inputs}
                outputs = self.model.step(frame, inputs)
                self.last_outputs = outputs
            for topic, fld, value, reason in drain(self.model.warnings):
                out.happened.append(("reject", topic, fld, f"{value!r}: {reason}"))
            for kind, args in drain(self.model.events):
                out.happened.append(("event", kind, args))
                if kind == "crash" and not out.end:
                    out.end = f"crash: {args['what']} (frame {k}, {self.name})"
            for topic, values in outputs.items():
                stamp = k - 1 if topic in self.lagged else k
                plain = self._plain_output(topic, stamp, t_ns - (k - stamp) * dt_ns, values,
                                           run)
                if frame.fixed_point:
                    out.overflows += self.quantizers[topic].apply(plain)
                out.encoded.append((topic, self.codecs[topic].encode(plain)))
        except Exception as e:     # the model's (or a user's) error: named, the run ends on it
            out.error = f"{self.name} at frame {k}: {type(e).__name__}: {e}"
            out.trace = traceback.format_exc()
        return out

    def keep_recent(self, k: int, encoded: list):
        """Frame k's outputs kept for a restart (policy hold), the last MAX_WINDOW + 1."""
        self.recent[k] = encoded
        self.recent.pop(k - MAX_WINDOW - 1, None)

    def state(self) -> dict:
        """What a restarted participant resumes from (with the model's declared state)."""
        return {"model": self.model.snapshot(), "commands": self.commands,
                "last_outputs": self.last_outputs, "last_valid": self.last_valid,
                "recent": self.recent}

    def restore(self, state: dict):
        self.model.restore(state["model"])
        self.commands = state["commands"]
        self.last_outputs, self.last_valid = state["last_outputs"], state["last_valid"]
        self.recent = state["recent"]

    def _plain_output(self, topic: str, stamp: int, t_ns: int, values: dict, run: int) -> dict:
        """An output's plain values, checked finite (a non-finite one is named and never
        published): one sum over the message's floats, field by field only when it fails."""
        c = self.codecs[topic]
        try:
            plain = c.plain(stamp, t_ns, values, self.frame_ids[topic], run)
        except (ValueError, OverflowError):          # int(NaN), int(inf): named below
            plain = None
        if self.finite_outputs and (plain is None or not c.finite(plain)):
            bad = non_finite({f: v for f, v in values.items() if f in c.kinds})
            if bad:
                raise ValueError(f"output {topic} field {bad[0]} is {bad[1]}")
        if plain is None:                            # not a non-finite value: its own error
            plain = c.plain(stamp, t_ns, values, self.frame_ids[topic], run)
        return plain

    def _input_values(self, inp: InputSpec, raw, out: Outcome):
        """An input's fields; an untrusted one (a user's node) refused when it does not
        decode or is not finite, and its last valid values used instead."""
        if raw is None:
            return None
        try:
            values = self.codecs[inp.topic].fields(raw)
        except CodecError as e:
            if not inp.untrusted:
                raise
            out.happened.append(("reject", inp.topic, "", str(e)))
            return self.last_valid.get(inp.topic)
        if inp.untrusted:
            bad = non_finite(values)
            if bad:
                fld, value = bad
                out.happened.append(("reject", inp.topic, fld, f"non-finite value {value}"))
                values = self.last_valid.get(inp.topic)
            else:
                self.last_valid[inp.topic] = values
        return values
