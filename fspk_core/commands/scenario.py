"""Scenario files (config/scenarios/*.yaml, docs/scenarios.md): what to fly and how to judge it.

Every key is checked; a bad file raises ScenarioError naming the file and the key, before
any node starts. Times are seconds from the first RUN frame (after the trim).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from fspk_core.data.files import read_document
from fspk_core.contract.model import CommandError, unknown_keys
from fspk_core.contract.protocol import valid_participant

KNOWN = {"name", "description", "aircraft", "dt", "duration_s", "seed", "seeds", "initial",
         "flags", "wind", "pilot", "plugins", "events", "checks", "runway", "instruments",
         "max_trim_frames", "external", "site", "loading"}
EVENT_KINDS = {  # key in the file -> (section, command kind)
    "engine_failure": ("engine", "engine_failure"),
    "flags": ("cockpit", "flags"),
    "pulse": ("cockpit", "pulse"),
    "engage": ("cockpit", "engage"),
    "wind": ("airframe", "wind"),
}
# names the graph gives its own participants: no plug-in or external participant takes one
RESERVED_NAMES = ("constants", "airframe", "cockpit", "engine", "gear", "aero", "instruments",
                  "visual", "pilot", "recorder", "clock")
METRICS = ("first_contact_sink_m_s", "first_contact_pitch_deg", "first_contact_abs_bank_deg",
           "first_contact_x_m", "first_contact_past_gs_m", "first_contact_abs_y_m",
           "mains_first", "stopped_on_runway", "stop_x_m", "stop_abs_y_m",
           "max_abs_bank_deg", "max_alpha_deg", "min_height_m", "max_height_m", "lifted_off",
           "final_tas_kt", "max_gs_dots", "max_loc_dots", "max_abs_y_m", "peak_n_z",
           "final_gamma_deg", "max_abs_pitch_rate_deg_s", "max_abs_beta_deg",
           "first_contact_y_m", "stop_y_m", "liftoff_tas_kt", "ground_roll_m",
           "distance_to_35ft_m", "max_pitch_deg")


# metrics of how the flight ended (its last frame): an interrupted run has not reached them
FINAL_METRICS = ("stopped_on_runway", "stop_x_m", "stop_abs_y_m", "stop_y_m", "final_tas_kt",
                 "final_gamma_deg")


# values a batch spreads over its members, and `fspk run --set` sets for one run (the
# re-flight of a batch member)
OVERRIDABLE = ("initial.tas_kt", "initial.gamma_deg", "initial.h0_ft", "initial.x0_nm",
               "initial.y0_m", "initial.flap_deg", "wind.sigma_u")


def parse_overrides(items, where="--set") -> dict[str, float]:
    """KEY=VALUE pairs (KEY one of OVERRIDABLE) -> {key: value}."""
    out = {}
    for item in items or ():
        key, _, value = str(item).partition("=")
        if key not in OVERRIDABLE:
            raise ScenarioError(f"{where} {item}: KEY is one of {', '.join(OVERRIDABLE)}")
        try:
            out[key] = float(value)
        except ValueError:
            raise ScenarioError(f"{where} {item}: expected KEY=NUMBER") from None
        if not math.isfinite(out[key]):
            raise ScenarioError(f"{where} {item}: expected a finite number")
    return out


def glide_slope_x_m(scn) -> float:
    """Where the scenario's glide-slope antenna stands (x from the threshold, m)."""
    from fspk_instruments.model import load_settings
    return float({**load_settings(), **scn.instruments}["glide_slope_x_m"])


class ScenarioError(ValueError):
    pass


@dataclass
class Event:
    t: float
    section: str
    kind: str
    args: dict

    def run_frame(self, dt: float) -> int:
        return int(round(self.t / dt))


@dataclass
class Check:
    name: str
    metric: str
    min: float | None = None
    max: float | None = None
    equals: object = None

    def judge(self, value) -> bool:
        if value is None:
            return False
        if self.equals is not None:
            return value == self.equals
        ok = True
        if self.min is not None:
            ok &= value >= self.min
        if self.max is not None:
            ok &= value <= self.max
        return bool(ok)


@dataclass
class Scenario:
    path: str
    name: str
    description: str
    aircraft: str
    dt: float
    duration_s: float
    seeds: tuple[int, int, int, int]
    seed: int
    initial: dict
    flags: dict
    wind: dict | None
    pilot: dict | None
    plugins: list[dict]          # {kind, name, options}: kind a registry kind or module:Class
    events: list[Event]
    checks: list[Check]
    runway: dict = field(default_factory=lambda: {"length_m": 1500.0, "half_width_m": 22.5})
    instruments: dict = field(default_factory=dict)
    max_trim_frames: int = 3000
    external: list[dict] = field(default_factory=list)   # {name, provides or None}
    site: dict = field(default_factory=dict)     # overrides of config/ros.yaml's site
    overrides: dict = field(default_factory=dict)   # `--set KEY=VALUE` applied to the file
    loading: dict = field(default_factory=dict)     # weight and CG (fspk_core.data.aircraft)
    # `--params FILE` applied to the plug-ins: plug-in name -> the option values it set
    params: dict = field(default_factory=dict)
    params_file: str = ""

    @property
    def run_frames(self) -> int:
        return int(round(self.duration_s / self.dt))


def seeds_for(seed: int) -> tuple[int, int, int, int]:
    """The report's starting values 7, 5, 3, 1 for seed 0; other seeds move all four."""
    return tuple(int((s + 7919 * seed) % (2 ** 31)) for s in (7, 5, 3, 1))


def load_scenario(path: str | Path, *, seed: int | None = None,
                  duration_s: float | None = None, overrides: dict | None = None,
                  folder: Path | None = None) -> Scenario:
    """The scenario file, with `overrides` ({"initial.tas_kt": 76.0, ...}: OVERRIDABLE keys)
    put in before any key is checked. Relative paths in it (an aircraft folder, a plug-in's
    module) are the file's folder's, or `folder`'s (a recorded scenario's original place)."""
    path = Path(path)
    folder = Path(folder) if folder is not None else path.resolve().parent
    where = str(path)
    doc = _document(path, where, overrides or {})

    def need(key, kind, default=None, check=None):
        return _need(doc, where, key, kind, default, check)
    name = need("name", str, path.stem)
    aircraft = _aircraft(where, folder, need("aircraft", str))
    dt = need("dt", float, 0.02, lambda v: 0.001 <= v <= 0.1)
    file_duration = need("duration_s", float, None, lambda v: 0 < v <= 3600)
    duration = file_duration if duration_s is None else duration_s
    if not (isinstance(duration, (int, float)) and 0 < duration <= 3600):
        raise ScenarioError(f"{where}: duration {duration!r}: must be in (0, 3600] s")
    s = seed if seed is not None else need("seed", int, 0, lambda v: v >= 0)
    seeds = _seeds(where, doc.get("seeds") if seed is None else None, s)  # a seed given wins
    initial = need("initial", dict)
    from fspk_airframe.trim import initial_values
    try:
        initial_values(initial, where=f"{where}: initial")
    except CommandError as e:
        raise ScenarioError(str(e)) from None
    flags = _flags(where, doc.get("flags", {}) or {})
    wind = doc.get("wind")
    if wind is not None:
        wind = _command(where, "wind", wind)
    pilot = doc.get("pilot")
    if pilot is not None:
        if not isinstance(pilot, dict):
            raise ScenarioError(f"{where}: pilot: a mapping of the scripted pilot's options")
        from fspk_core.assembly.plugins import plugin_class
        check_options(f"{where}: pilot", pilot, plugin_class("pilot"))
    plugins = _plugins(where, folder, doc.get("plugins", []) or [])
    external = _external(where, doc.get("external", []) or [],
                         {p["name"] for p in plugins})
    events = [_event(f"{where}: events[{i}]", e, file_duration)
              for i, e in enumerate(_list(where, doc, "events"))]
    checks = [_check(f"{where}: checks[{i}]", c)
              for i, c in enumerate(_list(where, doc, "checks"))]
    runway = _runway(where, doc.get("runway", {"length_m": 1500.0, "half_width_m": 22.5}))
    instruments = _instruments(where, doc.get("instruments", {}) or {})
    return Scenario(str(path), name, str(doc.get("description", "")), aircraft, dt,
                    float(duration), seeds, s, dict(initial), dict(flags), wind, pilot,
                    # every event, also those after a shortened run's end: each is checked
                    # (run.validate) though a run that ends first never reaches it
                    plugins, sorted(events, key=lambda ev: ev.t), checks, runway, instruments,
                    int(doc.get("max_trim_frames", 3000)), external,
                    _site(where, doc.get("site", {}) or {}), dict(overrides or {}),
                    _loading(where, doc.get("loading", {}) or {}))


def _document(path: Path, where: str, overrides: dict) -> dict:
    """The file's mapping with the overrides put in, its keys checked."""
    doc = read_document(path, ScenarioError, "no such scenario file")
    if not isinstance(doc, dict):
        raise ScenarioError(f"{where}: must be a mapping")
    for key, value in overrides.items():
        if key not in OVERRIDABLE:
            raise ScenarioError(f"{where}: cannot set {key} (one of {', '.join(OVERRIDABLE)})")
        part, _, leaf = key.partition(".")
        if doc.get(part) is not None and not isinstance(doc[part], dict):
            raise ScenarioError(f"{where}: {part}: a mapping, got {doc[part]!r}")
        doc[part] = {**(doc.get(part) or {}), leaf: value}
    unknown = sorted(set(doc) - KNOWN)
    if unknown:
        raise ScenarioError(f"{where}: {unknown_keys(unknown, KNOWN)} "
                            f"(known: {', '.join(sorted(KNOWN))})")
    return doc


def _need(doc: dict, where: str, key: str, kind, default=None, check=None):
    """doc[key] (or its default) of the type `kind` (an int is a float too), in range."""
    v = doc.get(key, default)
    if v is None:
        raise ScenarioError(f"{where}: {key}: required")
    if kind is float and isinstance(v, int) and not isinstance(v, bool):
        v = float(v)
    if not isinstance(v, kind) or isinstance(v, bool) and kind is not bool:
        raise ScenarioError(f"{where}: {key}: expected {kind.__name__}, got {v!r}")
    if check and not check(v):
        raise ScenarioError(f"{where}: {key}: {v!r} out of range")
    return v


def _aircraft(where: str, folder: Path, aircraft: str) -> str:
    """A shipped aircraft's name, or a folder of one's own (relative to the scenario's)."""
    if "/" in aircraft or aircraft.startswith("."):     # a folder of one's own, not a name
        own = Path(aircraft) if Path(aircraft).is_absolute() else folder / aircraft
        if not own.is_dir():
            raise ScenarioError(f"{where}: aircraft: no folder {own}")
        aircraft = str(own.resolve())
    _not_a_rigid_body(where, aircraft)
    return aircraft


def _seeds(where: str, seeds, seed: int) -> tuple:
    """TASK WIND's four starting values: the file's `seeds:`, or those of the seed."""
    if seeds is None:
        return seeds_for(seed)
    if (not isinstance(seeds, list) or len(seeds) != 4
            or not all(isinstance(x, int) and 0 < x < 2 ** 31 for x in seeds)):
        raise ScenarioError(f"{where}: seeds: four integers 1..2^31-1 (u, v, w, p)")
    return tuple(seeds)


def _flags(where: str, flags) -> dict:
    if not isinstance(flags, dict):
        raise ScenarioError(f"{where}: flags: a mapping of flag: value")
    from fspk_cockpit.switch import FlagSet
    try:
        FlagSet.load().check(list(flags), list(flags.values()))
    except CommandError as e:
        raise ScenarioError(f"{where}: flags: {e}") from None
    return flags


def _event(loc: str, e, duration_s: float) -> Event:
    """One of `events:`: its time from the first RUN frame and its one command."""
    if not isinstance(e, dict) or "t" not in e:
        raise ScenarioError(f"{loc}: needs t (s from the first RUN frame) and one command")
    t = e["t"]
    if isinstance(t, bool) or not isinstance(t, (int, float)) or not 0 <= t <= duration_s:
        raise ScenarioError(f"{loc}: t = {t!r} must be within [0, duration_s]")
    cmds = [k for k in e if k != "t"]
    if len(cmds) != 1 or cmds[0] not in EVENT_KINDS:
        raise ScenarioError(f"{loc}: one command of {', '.join(EVENT_KINDS)}, got {cmds}")
    section, kind = EVENT_KINDS[cmds[0]]
    return Event(float(t), section, kind, _command(loc, cmds[0], e[cmds[0]]))


def _check(loc: str, c) -> Check:
    """One of `checks:`: a metric and the bounds it must keep."""
    if not isinstance(c, dict) or c.get("metric") not in METRICS:
        raise ScenarioError(f"{loc}: metric must be one of {', '.join(METRICS)}")
    unknown = set(c) - {"name", "metric", "min", "max", "equals"}
    if unknown:
        raise ScenarioError(f"{loc}: "
                            f"{unknown_keys(unknown, ('name', 'metric', 'min', 'max', 'equals'))}")
    if all(c.get(b) is None for b in ("min", "max", "equals")):
        raise ScenarioError(f"{loc}: needs min, max or equals (a check that cannot fail "
                            f"checks nothing)")
    for b in ("min", "max"):
        if c.get(b) is not None and not _finite(c[b]):
            raise ScenarioError(f"{loc}: {b}: expected a finite number, got {c[b]!r}")
    if c.get("min") is not None and c.get("max") is not None and c["min"] > c["max"]:
        raise ScenarioError(f"{loc}: min {c['min']} is above max {c['max']}")
    if c.get("equals") is not None and not (isinstance(c["equals"], bool)
                                            or _finite(c["equals"])):
        raise ScenarioError(f"{loc}: equals: expected true, false or a finite number, "
                            f"got {c['equals']!r}")
    return Check(c.get("name", c["metric"]), c["metric"], c.get("min"), c.get("max"),
                 c.get("equals"))


def _not_a_rigid_body(where, aircraft: str):
    """A scenario flies the whole graph: a rigid body (body: rigid) has no sections' data."""
    from fspk_core.data.aircraft import DataError, is_rigid_body
    try:
        rigid = is_rigid_body(aircraft)
    except DataError:
        return                     # an unknown aircraft is named when the run loads it
    if rigid:
        raise ScenarioError(f"{where}: aircraft: {aircraft} is a rigid body (body: rigid): no "
                            f"aero tables, gear, engines or cockpit for a scenario's graph; "
                            f"fly it with `fspk verify CASE.yaml` (docs/verification.md)")


def _list(where, doc: dict, key: str) -> list:
    v = doc.get(key, []) or []
    if not isinstance(v, list):
        raise ScenarioError(f"{where}: {key}: a list, got {v!r}")
    return v


def _finite(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


RUNWAY_RANGES = {"length_m": (1.0, 20000.0), "half_width_m": (1.0, 500.0)}


def _runway(where, rw) -> dict:
    if not isinstance(rw, dict) or set(rw) != set(RUNWAY_RANGES):
        raise ScenarioError(f"{where}: runway: needs exactly length_m and half_width_m, got "
                            f"{rw!r}")
    for key, (lo, hi) in RUNWAY_RANGES.items():
        if not _finite(rw[key]) or not lo <= rw[key] <= hi:
            raise ScenarioError(f"{where}: runway.{key}: expected a number in [{lo:g}, {hi:g}] "
                                f"m, got {rw[key]!r}")
    return {k: float(v) for k, v in rw.items()}


SITE_RANGES = {"latitude_deg": (-89.0, 89.0), "longitude_deg": (-180.0, 180.0),
               "elevation_m": (-500.0, 9000.0), "heading_deg": (0.0, 360.0)}


def _loading(where, loading) -> dict:
    """A mapping; its keys, values and limits are the aircraft data's to check
    (fspk_core.data.aircraft.load_constants, when the run loads the aircraft)."""
    if not isinstance(loading, dict):
        raise ScenarioError(f"{where}: loading: a mapping, got {loading!r}")
    return dict(loading)


def _site(where, site) -> dict:
    """site: the runway threshold's geographic reference (docs/visualise.md)."""
    if not isinstance(site, dict):
        raise ScenarioError(f"{where}: site: a mapping of {', '.join(SITE_RANGES)}")
    for key, v in site.items():
        if key not in SITE_RANGES:
            raise ScenarioError(f"{where}: site.{key}: unknown (known: {', '.join(SITE_RANGES)})")
        lo, hi = SITE_RANGES[key]
        if not _finite(v) or not lo <= v <= hi:
            raise ScenarioError(f"{where}: site.{key}: expected a number in [{lo:g}, {hi:g}], "
                                f"got {v!r}")
    return {k: float(v) for k, v in site.items()}


def _instruments(where, overrides) -> dict:
    """Overrides of config/instruments.yaml's settings: a known key, of its value's type."""
    from fspk_instruments.model import load_settings
    if not isinstance(overrides, dict):
        raise ScenarioError(f"{where}: instruments: a mapping of setting: value")
    defaults = load_settings()
    for key, v in overrides.items():
        loc = f"{where}: instruments.{key}"
        if key not in defaults or isinstance(defaults[key], dict):
            known = sorted(k for k, d in defaults.items() if not isinstance(d, dict))
            raise ScenarioError(f"{loc}: not a setting a scenario may override (known: "
                                f"{', '.join(known)})")
        if isinstance(defaults[key], bool):
            if not isinstance(v, bool):
                raise ScenarioError(f"{loc}: expected true or false, got {v!r}")
        elif not _finite(v):
            raise ScenarioError(f"{loc}: expected a finite number, got {v!r}")
    if overrides.get("glide_slope_deg", 6.0) not in (2.5, 6.0, 10.0):
        raise ScenarioError(f"{where}: instruments.glide_slope_deg: 2.5, 6.0 or 10.0 (9.2.3), "
                            f"got {overrides['glide_slope_deg']!r}")
    return dict(overrides)


def _participant_name(loc: str, name, taken: set) -> str:
    if not valid_participant(name):
        raise ScenarioError(f"{loc}.name: letters, digits and _ only, got {name!r}")
    if name in RESERVED_NAMES or name in taken:
        raise ScenarioError(f"{loc}.name: {name!r} is taken (by "
                            f"{'the graph' if name in RESERVED_NAMES else 'another entry'})")
    taken.add(name)
    return name


def _plugins(where: str, folder: Path, entries) -> list[dict]:
    """plugins: [{kind, name, options}]: kind a shipped plug-in, an entry point of
    fspk.plugins or module:Class (looked up beside the scenario file too)."""
    from fspk_core.assembly.plugins import PluginError, add_import_path, plugin_class
    if not isinstance(entries, list):
        raise ScenarioError(f"{where}: plugins: a list of {{kind, name, options}}")
    add_import_path(folder)
    out, taken = [], set()
    for i, p in enumerate(entries):
        loc = f"{where}: plugins[{i}]"
        if not isinstance(p, dict) or "kind" not in p:
            raise ScenarioError(f"{loc}: a mapping with kind (and name, options)")
        unknown = set(p) - {"kind", "name", "options"}
        if unknown:
            raise ScenarioError(f"{loc}: {unknown_keys(unknown, ('kind', 'name', 'options'))}")
        try:
            cls = plugin_class(p["kind"])
        except PluginError as e:
            raise ScenarioError(f"{loc}.kind: {e}") from None
        options = p.get("options", {}) or {}
        if not isinstance(options, dict):
            raise ScenarioError(f"{loc}.options: a mapping of option: value")
        check_options(f"{loc} ({p['kind']}).options", options, cls)
        name = _participant_name(loc, p.get("name", cls.name if ":" in p["kind"]
                                            else p["kind"]), taken)
        out.append({"kind": p["kind"], "name": name, "options": options})
    return out


def _external(where: str, entries, taken: set) -> list[dict]:
    """external: [{name, provides}]: participants the run waits for (docs/plug-in-contract.md)."""
    from fspk_core.contract.topics import TOPICS
    if not isinstance(entries, list):
        raise ScenarioError(f"{where}: external: a list of {{name, provides}}")
    out = []
    for i, e in enumerate(entries):
        loc = f"{where}: external[{i}]"
        if not isinstance(e, dict) or "name" not in e or set(e) - {"name", "provides"}:
            raise ScenarioError(f"{loc}: a mapping of name and provides (topics)")
        name = _participant_name(loc, e["name"], taken)
        provides = e.get("provides")
        if provides is not None:
            if not isinstance(provides, list) or not all(
                    isinstance(t, str) and t in TOPICS for t in provides):
                raise ScenarioError(f"{loc}.provides: a list of the graph's topics "
                                    f"(e.g. autopilot/scas), got {provides!r}")
        out.append({"name": name, "provides": provides})
    return out


# options whose default is None: what they take instead
NONE_DEFAULT_KINDS = {"inputs": dict, "rotate": dict, "brakes_after_touchdown_s": float}


def check_options(loc, options: dict, cls):
    """Each option declared by the plug-in, of its default's type, finite (numbers >= 0 where
    the name says seconds); the model's own constructor checks the structured ones."""
    from fspk_core.assembly.plugins import plugin_options
    declared = plugin_options(cls)
    for key, v in options.items():
        if key not in declared:
            raise ScenarioError(f"{loc}.{key}: unknown option (known: "
                                f"{', '.join(sorted(declared))})")
        default = declared[key]
        want = NONE_DEFAULT_KINDS.get(key, type(default)) if default is None else type(default)
        if v is None and default is None:
            continue
        if want is bool:
            ok = isinstance(v, bool)
        elif want in (int, float):
            ok = _finite(v) and (not key.endswith("_s") or v >= 0)
        else:
            ok = isinstance(v, want)
        if not ok:
            expected = {bool: "true or false", int: "a finite number", float:
                        "a finite number"}.get(want, f"a {want.__name__}")
            if want in (int, float) and key.endswith("_s"):
                expected += " of seconds >= 0"
            raise ScenarioError(f"{loc}.{key}: expected {expected}, got {v!r}")


def _command(where, kind, args):
    if not isinstance(args, dict):
        raise ScenarioError(f"{where}: {kind}: a mapping of the command's fields")
    fields = {"engine_failure": {"engine": int, "fail": bool},
              "flags": None, "pulse": {"kind": int, "amplitude": float, "width_s": float},
              "engage": {"scas": bool, "dcs": bool},
              "wind": {"north_kt": float, "west_kt": float, "down_kt": float, "gust_kt": float,
                       "sigma_u": float}}[kind]
    if fields is None:   # flags: name -> value
        return {"names": list(args), "values": [int(v) for v in args.values()]}
    out = {}
    for key, v in args.items():
        if key not in fields:
            raise ScenarioError(f"{where}: {kind}: unknown field {key!r} "
                                f"(known: {', '.join(fields)})")
        typ = fields[key]
        if typ is float and isinstance(v, int) and not isinstance(v, bool):
            v = float(v)
        if not isinstance(v, typ) or (typ is not bool and isinstance(v, bool)) or (
                typ is float and not math.isfinite(v)):
            raise ScenarioError(f"{where}: {kind}: {key} must be {typ.__name__}, got {v!r}")
        out[key] = v
    if kind == "engine_failure":
        out.setdefault("fail", True)
    if kind == "engage":
        out.setdefault("scas", False)
        out.setdefault("dcs", False)
    return out
