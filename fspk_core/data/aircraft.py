"""Aircraft data: the constants of TASK AIRPLANE (report §11) and the function tables.

A data set lives in config/aircraft/NAME/ (or any folder, by path): constants.yaml (Table A-1
symbols in the report's units) and one JSON file of tables per section (each table declares
its axes, units and source). A rigid body (`body: rigid`: a mass, an inertia tensor, reference
geometry and constant coefficients; docs/aircraft-format.md) has constants.yaml alone.
Loading converts to SI through fspk_core.numerics.units, computes what §11 computes
(m = W/g, x_cg = c(x_cg/c - 0.25), gear and eye point moved to the CG), and refuses bad
data with a message naming file and key.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fspk_core.numerics import units
from fspk_core.data.files import read_document
from fspk_core.numerics.fixed_point import load_pool
from fspk_core.paths import CONFIG
from fspk_core.numerics.tables import Table, TableError, scaled

AIRCRAFT_DIR = CONFIG / "aircraft"

INTEGER_KEYS = ("NENG", "J:HRZ", "J:VRT", "T:MODE")
# Constants not in Table A-1 as such: x_cg/c is the card input behind XCG (11.1.2).
EXTRA_UNITS = {"XCGBAR": "-"}
DERIVED = ("MASS", "XCG")     # computed by AIRPLANE, not read
# a scenario's loading (its `loading:`): the key, the constant it sets, its unit; each
# within the data's `limits:` for that constant
LOADING = {"weight_kgf": ("WEIT", "kgf"), "xcg_mac": ("XCGBAR", "-")}
REQUIRED = (
    "WEIT", "IX", "IY", "IZ", "IXZ", "S", "MAC", "SPAN", "ZWING", "SH", "XH", "ZH", "SV", "XV",
    "ZV", "XCGBAR", "ZCG", "H:MIN", "X:CP", "Y:CP", "Z:CP", "NENG", "TE:UP", "TE:DN",
    "CJBND", "USB00", "USB20", "USB40", "USB60", "USB80", "J:HRZ", "J:VRT", "LXGN", "LZGN",
    "LXGL", "LYGL", "LZGL", "LXGR", "LYGR", "LZGR", "O:NOSE", "O:MAIN", "T:NOSE", "T:MAIN",
    "DC:MAX", "DC:MIN", "DW:MAX", "DP:MAX", "DP:MIN", "DT:MAX", "DT:MIN", "FP:MAX", "FP:MIN",
    "DS:MAX", "DS:MIN", "DF:MAX", "DF:MIN", "AT:MAX", "RT:MAX", "DE:MAX", "DE:MIN", "DH:MAX",
    "DH:MIN", "DA:MAX", "DR:MAX", "DC:DB", "DW:DB", "DP:DB", "DT:DB", "FP:DB", "DS:DB", "AT:DB",
    "RT:DB", "R:USB", "R:SPL", "R:ELV", "R:AIL", "R:RUD", "R:FLP", "T:MODE")
# A rigid body (`body: rigid`): what MOTION and AIRFORCE need, with the CG at the reference
# point unless XCGBAR / ZCG say otherwise; no gear, engines, cockpit or aero tables
RIGID_REQUIRED = ("WEIT", "IX", "IY", "IZ", "IXZ", "S", "MAC", "SPAN")
RIGID_DEFAULTS = {"XCGBAR": 0.25, "ZCG": 0.0}
# a rigid body's constant coefficients (constants.yaml `coefficients:`; zero when absent):
# drag along the relative wind, lift normal to it in the plane of symmetry, side force and
# moments in body axes, and the rate-damping derivatives (per p b/2V, q c/2V, r b/2V)
RIGID_COEFFICIENTS = ("C_D", "C_L", "C_Y", "C_l", "C_m", "C_n", "C_lp", "C_mq", "C_nr")


class DataError(ValueError):
    """Bad aircraft data; the message names the file and the key or table."""


@dataclass
class Constants:
    """The aircraft constants in SI (lever travels stay in %, cm; see fspk_core.numerics.units)."""
    aircraft: str
    source: str
    values: dict[str, float]

    def __getitem__(self, key: str) -> float:
        return self.values[key]

    def get(self, key, default=None):
        return self.values.get(key, default)

    def to_lists(self):
        names = sorted(self.values)
        return names, [float(self.values[n]) for n in names]

    @classmethod
    def from_lists(cls, aircraft, source, names, values):
        return cls(aircraft, source, {n: float(v) for n, v in zip(names, values)})

    @property
    def directory(self) -> Path:
        return Path(self.source).parent


def aircraft_dir(name_or_path: str) -> Path:
    p = Path(name_or_path)
    if p.is_dir():
        return p
    d = AIRCRAFT_DIR / str(name_or_path)
    if not d.is_dir():
        known = sorted(x.name for x in AIRCRAFT_DIR.iterdir() if x.is_dir())
        raise DataError(f"aircraft {name_or_path!r}: no folder {d} (known: {', '.join(known)})")
    return d


def _unit(key: str) -> str:
    if key in EXTRA_UNITS:
        return EXTRA_UNITS[key]
    return load_pool()[key].unit


def _document(name_or_path: str) -> tuple[Path, dict]:
    path = aircraft_dir(name_or_path) / "constants.yaml"
    doc = read_document(path, DataError)
    if not isinstance(doc, dict) or not isinstance(doc.get("constants"), dict):
        raise DataError(f"{path}: needs a mapping 'constants:'")
    unknown = sorted(set(doc) - {"aircraft", "units", "body", "constants", "limits",
                                 "coefficients"})
    if unknown:
        raise DataError(f"{path}: unknown key(s) {', '.join(unknown)} (known: aircraft, units, "
                        f"body, constants, limits, coefficients)")
    if doc.get("units", "report") != "report":
        raise DataError(f"{path}: units: 'report' (Table A-1's units, the only ones read), "
                        f"got {doc['units']!r}")
    body = doc.get("body", "aircraft")
    if body not in ("aircraft", "rigid"):
        raise DataError(f"{path}: body: 'aircraft' (the default: every section's data) or "
                        f"'rigid' (constants and coefficients only), got {body!r}")
    if body != "rigid" and "coefficients" in doc:
        raise DataError(f"{path}: coefficients: only a rigid body (body: rigid) has them; an "
                        f"aircraft's come from its aero tables")
    return path, doc


def is_rigid_body(name_or_path: str) -> bool:
    """Whether the folder holds a rigid body (`body: rigid`) rather than a whole aircraft."""
    return _document(name_or_path)[1].get("body") == "rigid"


def rigid_body_coefficients(name_or_path: str) -> dict[str, float]:
    """A rigid body's constant coefficients (RIGID_COEFFICIENTS, zero when absent)."""
    path, doc = _document(name_or_path)
    coef = doc.get("coefficients") or {}
    if not isinstance(coef, dict):
        raise DataError(f"{path}: coefficients: a mapping of {', '.join(RIGID_COEFFICIENTS)}")
    unknown = sorted(set(coef) - set(RIGID_COEFFICIENTS))
    if unknown:
        raise DataError(f"{path}: coefficients: unknown key(s) {', '.join(unknown)} (known: "
                        f"{', '.join(RIGID_COEFFICIENTS)})")
    out = {}
    for key in RIGID_COEFFICIENTS:
        v = coef.get(key, 0.0)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or abs(v) > 100.0:
            raise DataError(f"{path}: coefficients: {key}: a finite number within +-100, "
                            f"got {v!r}")
        out[key] = float(v)
    return out


def load_constants(name_or_path: str, loading: dict | None = None) -> Constants:
    """The aircraft's constants; `loading` ({"weight_kgf": W, "xcg_mac": x}) replaces the
    data's weight and CG before AIRPLANE derives from them, each within the data's limits."""
    path, doc = _document(name_or_path)
    rigid = doc.get("body") == "rigid"
    raw = doc["constants"]
    _check_limits(doc.get("limits"), path)
    if loading:
        raw = {**raw, **_loading(loading, doc.get("limits"), path)}
    required = RIGID_REQUIRED if rigid else REQUIRED
    known = (*RIGID_REQUIRED, *RIGID_DEFAULTS) if rigid else REQUIRED
    unknown = sorted(set(raw) - set(known))
    if unknown:
        derived = [k for k in unknown if k in DERIVED]
        hint = f" ({', '.join(derived)} are computed by AIRPLANE)" if derived else ""
        if rigid and not derived:
            hint = f" (a rigid body has {', '.join(known)})"
        raise DataError(f"{path}: unknown key(s) {', '.join(unknown)}{hint}")
    missing = [k for k in required if k not in raw]
    if missing:
        raise DataError(f"{path}: missing key(s) {', '.join(missing)}")
    if rigid:
        raw = {**RIGID_DEFAULTS, **raw}
        rigid_body_coefficients(name_or_path)           # checked with the constants
    si = {}
    for key in raw:
        v = raw[key]
        if key in INTEGER_KEYS:
            if isinstance(v, bool) or not isinstance(v, int):
                raise DataError(f"{path}: {key}: must be an integer, got {v!r}")
            si[key] = float(v)
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise DataError(f"{path}: {key}: must be a finite number, got {v!r}")
        si[key] = units.to_si(float(v), _unit(key))
    (_rigid_body if rigid else _airplane)(si, path)
    return Constants(str(doc.get("aircraft", path.parent.name)), str(path), si)


def _check_limits(limits, path: Path):
    """constants.yaml's `limits:` (optional): {WEIT or XCGBAR: [low, high]}, each within
    what AIRPLANE accepts of the constant itself."""
    if limits is None:
        return
    known = {sym for sym, _ in LOADING.values()}
    if not isinstance(limits, dict) or set(limits) - known:
        raise DataError(f"{path}: limits: a mapping of {', '.join(sorted(known))} to "
                        f"[low, high], got {limits!r}")
    for sym, b in limits.items():
        if not (isinstance(b, list) and len(b) == 2 and all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                for x in b) and 0 < b[0] <= b[1]):
            raise DataError(f"{path}: limits: {sym}: [low, high] with 0 < low <= high, "
                            f"got {b!r}")


def _loading(loading: dict, limits, path: Path) -> dict:
    """The constants a loading sets, checked against the data's `limits:` (report units)."""
    out = {}
    for key, value in loading.items():
        if key not in LOADING:
            raise DataError(f"loading: {key}: unknown (known: {', '.join(LOADING)})")
        sym, unit = LOADING[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value):
            raise DataError(f"loading: {key}: must be a finite number, got {value!r}")
        bounds = (limits or {}).get(sym)
        if bounds is None:
            raise DataError(f"loading: {key}: {path} gives no limits for {sym} "
                            f"(limits: {{{sym}: [low, high]}})")
        if not bounds[0] <= value <= bounds[1]:
            raise DataError(f"loading: {key}: {value:g} {unit} is outside the aircraft's "
                            f"limits {bounds[0]:g}..{bounds[1]:g} ({path}: limits: {sym})")
        out[sym] = float(value)
    return out


def _rigid_body(c: dict, path: Path):
    """What AIRPLANE checks and computes of any body: mass, inertia, reference geometry,
    (11.1.1) and (11.1.2)."""
    def bad(key, why):
        raise DataError(f"{path}: {key}: {why}")
    for key in ("WEIT", "S", "MAC", "SPAN"):
        if c[key] <= 0:
            bad(key, f"must be > 0, got {units.from_si(c[key], _unit(key)):g} {_unit(key)}")
    for key in ("IX", "IY", "IZ"):
        if c[key] <= 0:
            bad(key, "inertia must be positive")
    if c["IXZ"] ** 2 >= c["IX"] * c["IZ"]:
        bad("IXZ", "IXZ^2 must be below IX*IZ (the inertia tensor is not positive definite)")
    c["MASS"] = c["WEIT"] / units.G0                      # (11.1.1)
    c["XCG"] = c["MAC"] * (c["XCGBAR"] - 0.25)           # (11.1.2)


def _airplane(c: dict, path: Path):
    """TASK AIRPLANE (§11): checks, then (11.1.1), (11.1.2) and the CG corrections."""
    def bad(key, why):
        raise DataError(f"{path}: {key}: {why}")
    _rigid_body(c, path)                                  # mass, inertia, MASS and XCG
    for key in ("SH", "SV", "O:NOSE", "O:MAIN", "T:NOSE", "T:MAIN", "TE:UP", "TE:DN", "CJBND",
                "H:MIN"):
        if c[key] <= 0:
            bad(key, f"must be > 0, got {units.from_si(c[key], _unit(key)):g} {_unit(key)}")
    if not 1 <= c["NENG"] <= 4:
        bad("NENG", f"engine count must be 1..4, got {c['NENG']:g}")
    for key in ("J:HRZ", "J:VRT"):
        if c[key] not in (0.0, 1.0):
            bad(key, "flag must be 0 or 1")
    if c["T:MODE"] not in (0.0, 1.0):
        bad("T:MODE", "0 (trim with the elevator) or 1 (with the stabilizer)")
    flaps = [c[k] for k in ("USB00", "USB20", "USB40", "USB60", "USB80")]
    if any(b <= a for a, b in zip(flaps, flaps[1:])):
        bad("USB00..USB80", "flap settings must increase")
    for hi, lo in (("DC:MAX", "DC:MIN"), ("DP:MAX", "DP:MIN"), ("DT:MAX", "DT:MIN"),
                   ("FP:MAX", "FP:MIN"), ("DS:MAX", "DS:MIN"), ("DF:MAX", "DF:MIN"),
                   ("DE:MAX", "DE:MIN"), ("DH:MAX", "DH:MIN")):
        if c[hi] <= c[lo]:
            bad(hi, f"must be above {lo}")
    for key in ("DW:MAX", "AT:MAX", "RT:MAX", "DA:MAX", "DR:MAX", "R:USB", "R:SPL", "R:ELV",
                "R:AIL", "R:RUD", "R:FLP"):
        if c[key] <= 0:
            bad(key, "must be > 0")
    for key in ("DC:DB", "DW:DB", "DP:DB", "DT:DB", "FP:DB", "DS:DB", "AT:DB", "RT:DB"):
        if c[key] < 0:
            bad(key, "dead band must be >= 0")
    # CG corrections (§11 (ii)): the CG is XCG aft of and ZCG above the reference point,
    # so a point at (x, y, z) from the reference point is at (x + XCG, y, z + ZCG) from it.
    for key in ("LXGN", "LXGL", "LXGR", "X:CP"):
        c[key] += c["XCG"]
    for key in ("LZGN", "LZGL", "LZGR", "Z:CP"):
        c[key] += c["ZCG"]
    for leg in ("N", "L", "R"):
        if c[f"LZG{leg}"] <= 0:
            bad(f"LZG{leg}", "the wheel must be below the CG")
    if not c["LXGN"] > 0 > c["LXGL"] and c["LXGR"] < 0:
        bad("LXGN", "the nose wheel must be ahead of the CG and the mains behind it")
    if not c["LYGL"] < 0 < c["LYGR"]:
        bad("LYGL", "the left main must be left (y < 0) and the right main right (y > 0)")


# ---- function tables ------------------------------------------------------------------
@dataclass
class TableSet:
    """The tables of one data file, as SI-in / SI-out callables, and its scalars in SI."""
    path: Path
    tables: dict[str, "UnitTable"] = field(default_factory=dict)
    scalars: dict[str, float] = field(default_factory=dict)
    # named points of the airframe (x, y, z in m from the reference point, body axes)
    points: dict[str, np.ndarray] = field(default_factory=dict)

    def scalar(self, name: str) -> float:
        try:
            return self.scalars[name]
        except KeyError:
            raise DataError(f"{self.path}: scalar {name!r} missing") from None

    def __getitem__(self, name: str) -> "UnitTable":
        try:
            return self.tables[name]
        except KeyError:
            raise DataError(f"{self.path}: table {name!r} missing") from None

    def within(self, name: str, lo: float, hi: float, what: str):
        """Check that every value of a table lies in [lo, hi)."""
        v = np.asarray(self[name].table.values, dtype=float)
        if not (np.all(v >= lo) and np.all(v < hi)):
            raise DataError(f"{self.path}: table {name}: {what} must be in [{lo:g}, {hi:g}), "
                            f"got {v.min():g}..{v.max():g}")

    def require(self, specs: dict[str, tuple[str, ...]]):
        """Check that each named table exists with these axis names."""
        for name, axes in specs.items():
            t = self[name]
            if tuple(t.table.axis_names) != tuple(axes):
                raise DataError(f"{self.path}: table {name}: axes {list(t.table.axis_names)}, "
                                f"expected {list(axes)}")


class UnitTable:
    """A Table whose breakpoints and values are in stated units; called with SI arguments,
    returns SI."""

    def __init__(self, table: Table, axis_units, unit: str):
        self.table = table
        self.in_scale = [units.si_factor(u) for u in axis_units]
        self.out_scale = units.si_factor(unit)
        self.axis_units = tuple(axis_units)
        self.unit = unit

    def __call__(self, *x):
        return self.table._grid(x, self.in_scale, self.out_scale)

    def point(self, *x: float) -> float:
        """The value at one point given as floats: the bits __call__ gives there, without
        its handling of arrays (a third of the cost where a model has the floats)."""
        return self.table._grid.value(scaled(x, self.in_scale), self.out_scale)


def load_tables(folder: Path, filename: str) -> TableSet:
    path = Path(folder) / filename
    doc = read_document(path, DataError)
    tables = doc.get("tables") if isinstance(doc, dict) else None
    if not isinstance(tables, dict):
        raise DataError(f"{path}: needs an object 'tables'")
    out = TableSet(path)
    for name, spec in tables.items():
        where = f"{path}: table {name}"
        try:
            axes = spec["axes"]
            names = [a["name"] for a in axes]
            aunits = [a["unit"] for a in axes]
            breaks = [np.asarray(a["breakpoints"], dtype=float) for a in axes]
            unit = spec["unit"]
            values = np.asarray(spec["values"], dtype=float)
        except KeyError as e:
            raise DataError(f"{where}: needs {e.args[0]!r} (a table has axes [{{name, unit, "
                            f"breakpoints}}], unit and values)") from None
        except (TypeError, ValueError) as e:
            raise DataError(f"{where}: axes, breakpoints and values must be lists of numbers "
                            f"({e})") from None
        for a, u in zip(names, aunits):
            if not units.known(u):
                raise DataError(f"{where}, axis {a}: unknown unit {u!r}")
        if not units.known(unit):
            raise DataError(f"{where}: unknown unit {unit!r}")
        try:
            table = Table(name, tuple(breaks), values, tuple(names))
        except TableError as e:
            raise DataError(f"{path}: {e}") from None
        out.tables[name] = UnitTable(table, aunits, unit)
    units_of = doc.get("scalar_units", {})
    for name, value in doc.get("scalars", {}).items():
        unit = units_of.get(name)
        if unit is None or not units.known(unit):
            raise DataError(f"{path}: scalar {name}: unit {unit!r} missing or unknown")
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value):
            raise DataError(f"{path}: scalar {name}: must be a finite number, got {value!r}")
        out.scalars[name] = units.to_si(float(value), unit)
    out.points = _points(path, doc.get("points"))
    return out


def _points(path: Path, spec) -> dict[str, np.ndarray]:
    """The optional `points` object: {"unit": U, "values": {name: [x, y, z]}} in body axes
    (x forward, y right, z down) from the reference point, as the report gives the gear."""
    if spec is None:
        return {}
    where = f"{path}: points"
    if not isinstance(spec, dict) or not isinstance(spec.get("values"), dict):
        raise DataError(f"{where}: needs {{'unit': ..., 'values': {{name: [x, y, z]}}}}")
    unit = spec.get("unit")
    if not isinstance(unit, str) or not units.known(unit):
        raise DataError(f"{where}: unit {unit!r} missing or unknown")
    out = {}
    for name, xyz in spec["values"].items():
        if (not isinstance(xyz, list) or len(xyz) != 3
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                           and math.isfinite(v) for v in xyz)):
            raise DataError(f"{where}.{name}: must be [x, y, z], three finite numbers")
        out[name] = np.array([units.to_si(float(v), unit) for v in xyz])
    return out
