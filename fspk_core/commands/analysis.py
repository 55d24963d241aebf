"""Reading a run back: time series per topic from a bag, and the metrics scenarios check."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from fspk_core.recording.bag import deserialize, read_messages
from fspk_core.runtime.topics import TOPICS, full
from fspk_core.numerics.units import KT, RAD2DEG

SERIES_TOPICS = ("frame", "airframe/state", "airframe/air", "airframe/trim", "cockpit/controls",
                 "engine/outputs", "gear/loads", "aero/coefficients", "instruments/signals",
                 "autopilot/scas", "autopilot/dcs")
_SKIP = {"header", "frame", "__msgtype__", "analog_names", "analog", "names", "values", "bits"}


def load_series(bag_dir: Path, namespace: str = "/fspk", topics=SERIES_TOPICS):
    """{topic: {field: array over its frames, 'frame': frame indices}} and the events."""
    wanted = {full(namespace, t): t for t in topics}
    wanted[full(namespace, "events")] = "events"
    rows: dict[str, dict[int, object]] = {t: {} for t in topics}
    events = []
    for topic, _, raw in read_messages(bag_dir, list(wanted)):
        rel = wanted[topic]
        msg = deserialize(raw, TOPICS[rel])
        if rel == "events":
            events.append({"frame": int(msg.frame), "source": msg.source, "kind": msg.kind,
                           "detail": json.loads(msg.detail or "{}")})
        else:
            rows[rel][int(msg.frame)] = msg
    out = {}
    for rel, by_frame in rows.items():
        if not by_frame:
            continue
        frames = sorted(by_frame)
        first = by_frame[frames[0]]
        cols = {"frame": np.array(frames)}
        for name in first.__dataclass_fields__:
            if name in _SKIP:
                continue
            v = getattr(first, name)
            if isinstance(v, (int, float, bool, np.integer, np.floating)) or (
                    isinstance(v, np.ndarray) and v.dtype.kind in "fbiu"):
                cols[name] = np.array([getattr(by_frame[f], name) for f in frames])
        out[rel] = cols
    return out, events


def run_window(series):
    """Indices into the frame series of the RUN frames (mode 1)."""
    fr = series["frame"]
    return fr["frame"][fr["mode"] == 1]


def _at(series, topic, frames):
    col = series[topic]
    index = {f: i for i, f in enumerate(col["frame"])}
    return np.array([index[f] for f in frames if f in index], dtype=int)


def metrics(series, runway: dict) -> dict:
    run = run_window(series)
    if len(run) == 0:
        return {}
    st = series["airframe/state"]
    i = _at(series, "airframe/state", run)
    gear = series.get("gear/loads")
    air = series["airframe/air"]
    ia = _at(series, "airframe/air", run)
    ins = series.get("instruments/signals")
    m = {}
    phi = st["phi"][i] * RAD2DEG
    m["max_abs_bank_deg"] = float(np.max(np.abs(phi)))
    m["max_alpha_deg"] = float(np.max(air["alpha_ref_deg"][ia]))
    m["max_abs_beta_deg"] = float(np.max(np.abs(air["beta_ref_deg"][ia])))
    m["max_abs_pitch_rate_deg_s"] = float(np.max(np.abs(st["q"][i])) * RAD2DEG)
    m["min_height_m"] = float(np.min(st["h"][i]))
    m["max_height_m"] = float(np.max(st["h"][i]))
    m["final_tas_kt"] = float(air["tas"][ia][-1] / KT)
    gspeed = np.hypot(st["x_e_dot"][i], st["y_e_dot"][i])
    m["final_gamma_deg"] = float(RAD2DEG * (np.arctan2(-st["z_e_dot"][i][-1],
                                                       max(gspeed[-1], 1e-6))))
    m["max_abs_y_m"] = float(np.max(np.abs(st["y_e"][i])))
    if gear is not None:
        ig = _at(series, "gear/loads", run)
        mains = gear["on_ground"][ig][:, 1:].any(axis=1)
        any_leg = gear["on_ground"][ig].any(axis=1)
        airborne = ~any_leg
        td = None
        seen_air = False
        for j in range(len(ig)):
            if airborne[j]:
                seen_air = True
            elif seen_air and mains[j]:
                td = j
                break
        m["lifted_off"] = bool(any_leg[0] and airborne.any()) if len(any_leg) else False
        if td is not None:
            # sink rate of the touchdown frame: the earth-axis descent rate of the CG
            m["touchdown_sink_m_s"] = float(st["z_e_dot"][i][td])
            m["touchdown_x_m"] = float(st["x_e"][i][td])
            m["touchdown_frame"] = int(run[td])
        on_ground_end = bool(any_leg[-1])
        x_end, y_end = float(st["x_e"][i][-1]), float(st["y_e"][i][-1])
        m["final_ground_speed_m_s"] = float(gspeed[-1])
        m["stopped_on_runway"] = bool(on_ground_end and gspeed[-1] < 1.0
                                      and 0.0 <= x_end <= runway["length_m"]
                                      and abs(y_end) <= runway["half_width_m"])
    if ins is not None:
        ii = _at(series, "instruments/signals", run)
        above = st["h"][i] > 30.0
        if above.any():
            m["max_gs_dots"] = float(np.max(np.abs(ins["gs_dots"][ii][above[:len(ii)]])))
            m["max_loc_dots"] = float(np.max(np.abs(ins["loc_dots"][ii][above[:len(ii)]])))
        m["peak_n_z"] = float(np.max(ins["n_z"][ii]))
    return m
