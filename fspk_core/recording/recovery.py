"""`fspk bag recover DIR`: a valid bag from what a killed run left.

A run killed with SIGKILL leaves DIR/run/run.mcap without its summary section and without
metadata.yaml; the recorder closed and flushed a chunk every second of simulated time, so
every complete chunk is readable in file order. They are copied, message by message, into a
new bag DIR/run.mcap (+ metadata.yaml); the summary says what was recovered.
"""
from __future__ import annotations

import json
import shutil
from pathlib import Path

from fspk_core.recording.bag import BAG_NAME, BagWriter
from fspk_core.runtime.cdr import frame_of


class RecoveryError(ValueError):
    pass


def recover(out: Path, namespace: str = "/fspk") -> dict:
    from mcap.records import Channel, Message, Schema
    from mcap.stream_reader import StreamReader
    out = Path(out)
    src = out / BAG_NAME / f"{BAG_NAME}.mcap"
    if not src.exists():
        if (out / f"{BAG_NAME}.mcap").exists():
            raise RecoveryError(f"{out}: the run closed its bag; nothing to recover")
        raise RecoveryError(f"{out}: no {BAG_NAME}/{BAG_NAME}.mcap to recover")
    schemas, channels, messages = {}, {}, []
    error = ""
    with open(src, "rb") as f:
        try:
            for record in StreamReader(f).records:
                if isinstance(record, Schema):
                    schemas[record.id] = record.name
                elif isinstance(record, Channel):
                    channels[record.id] = (record.topic, record.schema_id)
                elif isinstance(record, Message):
                    messages.append((record.channel_id, record.log_time, record.data))
        except Exception as e:        # the truncated tail: everything before it is complete
            error = f"{type(e).__name__}: {e}"
    tmp = out / f"{BAG_NAME}.recovered"
    if tmp.exists():
        shutil.rmtree(tmp)
    writer = BagWriter(tmp, namespace)
    frames = set()
    frame_topic = f"{namespace.rstrip('/')}/frame"
    for cid, t_ns, data in messages:
        topic, sid = channels[cid]
        if topic not in writer.types:
            writer.types[topic] = schemas[sid]
        writer.write(topic, t_ns, data)
        if topic == frame_topic:
            frames.add(frame_of(data))
    writer.close()
    for name in (f"{BAG_NAME}.recovered.mcap", "metadata.yaml"):
        target = out / (f"{BAG_NAME}.mcap" if name.endswith(".mcap") else name)
        shutil.move(str(tmp / name), str(target))
    shutil.rmtree(tmp)
    _fix_metadata(out)
    shutil.rmtree(out / BAG_NAME)
    info = {"messages": len(messages), "frames": len(frames),
            "last_frame": max(frames) if frames else None, "truncated_at": error or None,
            "source": str(src)}
    summary_path = out / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {
        "ok": False, "reason": "the run was killed; recovered from its flushed chunks"}
    summary["recovered"] = info
    summary_path.write_text(json.dumps(summary, indent=2) + "\n")
    return info


def _fix_metadata(out: Path):
    """The bag was written as run.recovered; its files now sit in DIR as run.mcap."""
    meta = out / "metadata.yaml"
    meta.write_text(meta.read_text().replace(f"{BAG_NAME}.recovered.mcap", f"{BAG_NAME}.mcap"))
