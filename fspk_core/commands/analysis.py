"""Reading a run back: time series per topic from a bag, and the metrics scenarios check."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from fspk_core.recording.bag import deserialize, read_messages
from fspk_core.contract.topics import TOPICS, full
from fspk_core.numerics.units import FT, KT, RAD2DEG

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


LEG_CODES = ("N", "L", "R")
AIRSPEED_VALID_KT = 40.0          # air-data extremes only above this (flow angles at taxi are noise)
SCREEN_HEIGHT_M = 35.0 * FT       # the take-off's screen height (FAR 25.113), lowest wheel
APPROACH_WINDOW_FT = (100.0, 500.0)   # beam deviations judged from 500 ft down to the decision height


def metrics(series, runway: dict, dt: float, glide_slope_x_m: float) -> dict:
    """Every metric a scenario check may name; each is defined in docs/scenarios.md."""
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
    valid = air["tas"][ia] >= AIRSPEED_VALID_KT * KT
    if valid.any():
        m["max_alpha_deg"] = float(np.max(air["alpha_ref_deg"][ia][valid]))
        m["max_abs_beta_deg"] = float(np.max(np.abs(air["beta_ref_deg"][ia][valid])))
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
        m.update(_ground_metrics(st, i, gear, ig, gspeed, air["tas"][ia], runway, dt,
                                 glide_slope_x_m))
    if ins is not None:
        ii = _at(series, "instruments/signals", run)
        h_ft = st["h"][i][:len(ii)] / FT
        window = (h_ft >= APPROACH_WINDOW_FT[0]) & (h_ft <= APPROACH_WINDOW_FT[1])
        for beam in ("gs", "loc"):
            seen = window & ins[f"{beam}_valid"][ii].astype(bool)
            if seen.any():
                m[f"max_{beam}_dots"] = float(np.max(np.abs(ins[f"{beam}_dots"][ii][seen])))
        m["peak_n_z"] = float(np.max(ins["n_z"][ii]))
    return m


def _ground_metrics(st, i, gear, ig, gspeed, tas, runway, dt, glide_slope_x_m) -> dict:
    """First contact of any gear after being airborne (the touchdown), lift-off, the stop."""
    m = {}
    loaded = gear["on_ground"][ig]
    any_leg = loaded.any(axis=1)
    m["lifted_off"] = bool(any_leg[0] and (~any_leg).any()) if len(any_leg) else False
    airborne = np.flatnonzero(~any_leg)
    if m["lifted_off"]:
        # the take-off: from the first RUN frame to the last wheel leaving the runway, and
        # on to the lowest wheel 35 ft (10.7 m) above it
        x = st["x_e"][i]
        lo = airborne[0]
        m["liftoff_tas_kt"] = float(tas[min(lo, len(tas) - 1)] / KT)
        m["ground_roll_m"] = float(x[lo] - x[0])
        screen = np.flatnonzero(gear["wheel_height"][ig].min(axis=1) >= SCREEN_HEIGHT_M)
        if len(screen):
            m["distance_to_35ft_m"] = float(x[screen[0]] - x[0])
        m["max_pitch_deg"] = float(np.max(st["theta"][i]) * RAD2DEG)
    after = [j for j in np.flatnonzero(any_leg) if len(airborne) and j > airborne[0]]
    if after:
        td = after[0]
        legs = loaded[td]
        # the touching wheels' sink over the frame before (their height's fall per second)
        wh = gear["wheel_height"][ig]
        sink = (wh[td - 1] - wh[td]) / dt
        first = {}
        for leg in range(loaded.shape[1]):
            hits = np.flatnonzero(loaded[td:, leg])
            first[leg] = td + hits[0] if len(hits) else None
        m["first_contact_legs"] = ",".join(name for name, on in zip(LEG_CODES, legs) if on)
        m["first_contact_sink_m_s"] = float(np.max(sink[legs]))
        m["first_contact_pitch_deg"] = float(st["theta"][i][td] * RAD2DEG)
        m["first_contact_abs_bank_deg"] = float(abs(st["phi"][i][td]) * RAD2DEG)
        m["first_contact_x_m"] = float(st["x_e"][i][td])
        m["first_contact_past_gs_m"] = float(st["x_e"][i][td] - glide_slope_x_m)
        m["first_contact_abs_y_m"] = float(abs(st["y_e"][i][td]))
        m["first_contact_y_m"] = float(st["y_e"][i][td])
        m["first_contact_frame"] = int(st["frame"][i][td])
        mains = [first[1], first[2]]
        m["mains_first"] = bool(all(f is not None for f in mains)
                                and (first[0] is None or first[0] > max(mains)))
    x_end, y_end = float(st["x_e"][i][-1]), float(st["y_e"][i][-1])
    m["final_ground_speed_m_s"] = float(gspeed[-1])
    m["stopped_on_runway"] = bool(any_leg[-1] and gspeed[-1] < 1.0
                                  and 0.0 <= x_end <= runway["length_m"]
                                  and abs(y_end) <= runway["half_width_m"])
    if m["stopped_on_runway"]:
        m["stop_x_m"], m["stop_y_m"], m["stop_abs_y_m"] = x_end, y_end, abs(y_end)
    return m

