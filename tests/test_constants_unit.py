"""TASK AIRPLANE (§11): loading, the computed constants, refusing bad files."""
import shutil

import pytest

from fspk_core.data.aircraft import DataError, load_constants
from fspk_core.numerics.units import G0, KGF

from .helpers import QSTOL

pytestmark = pytest.mark.unit


def test_airplane_computes_mass_xcg_and_moves_the_gear_to_the_cg():
    c = QSTOL
    assert c["MASS"] == pytest.approx(35000.0 * KGF / G0)            # (11.1.1): 35 t
    assert c["XCG"] == pytest.approx(4.1 * (0.30 - 0.25))             # (11.1.2)
    assert c["LXGN"] == pytest.approx(9.0 + c["XCG"])
    assert c["LZGL"] == pytest.approx(2.85 + c["ZCG"])


@pytest.mark.parametrize("edit, message", [
    (("WEIT: 35000.0", "WEIT: -5.0"), "WEIT: must be > 0"),
    (("IXZ: 5100.0", "IXZ: 200000.0"), "IXZ: IXZ^2 must be below IX*IZ"),
    (("IY: 117300.0", "IY: 0.0"), "IY: inertia must be positive"),
    (("LZGN: 2.85", "LZGN: -3.5"), "LZGN: the wheel must be below the CG"),
    (("NENG: 4", "NENG: 6"), "NENG: engine count must be 1..4"),
    (("NENG: 4", "NENG: 4.5"), "NENG: must be an integer"),
    (("S: 120.5", "S: fast"), "S: must be a finite number"),
    (("S: 120.5", "S: 120.5\n  WINGS: 2"), "unknown key(s) WINGS"),
    (("  MAC: 4.1", "  #MAC: 4.1"), "missing key(s) MAC"),
])
def test_bad_constants_are_refused_naming_file_and_key(tmp_path, edit, message):
    d = tmp_path / "bad"
    shutil.copytree(QSTOL.directory, d)
    path = d / "constants.yaml"
    text = path.read_text()
    assert edit[0] in text
    path.write_text(text.replace(edit[0], edit[1], 1))
    with pytest.raises(DataError) as e:
        load_constants(str(d))
    assert str(path) in str(e.value) and message in str(e.value)


def _edit_json(fname, change):
    def edit(folder):
        import json
        p = folder / fname
        doc = json.loads(p.read_text())
        change(doc)
        p.write_text(json.dumps(doc))
    return edit


def _edit_constants(change):
    def edit(folder):
        import yaml
        p = folder / "constants.yaml"
        doc = yaml.safe_load(p.read_text())
        change(doc["constants"])
        p.write_text(yaml.safe_dump(doc))
    return edit


DATA_FAULTS = [   # (what is wrong, how to make it, what the error must name)
    ("a missing table", _edit_json("aero.json", lambda d: d["tables"].pop("CL_WB")),
     "aero.json: table 'CL_WB' missing"),
    ("a non-monotonic axis", _edit_json("engine.json", lambda d: d["tables"]["F_MAX"]["axes"][0]
                                        .__setitem__("breakpoints", [0, .2, .1, .3, .4, .5, .6])),
     "engine.json: table F_MAX, axis mach: breakpoints must be strictly increasing"),
    ("a NaN value", _edit_json("gear.json", lambda d: d["tables"]["TIRE_MAIN"]["values"]
                               .__setitem__(2, float("nan"))), "TIRE_MAIN: non-finite value"),
    ("an unknown unit", _edit_json("cockpit.json", lambda d: d["tables"]["DE_GR"]["axes"][0]
                                   .__setitem__("unit", "furlong")), "unknown unit 'furlong'"),
    ("values of the wrong shape", _edit_json("engine.json", lambda d: d["tables"]["IDLE"]
                                             .__setitem__("values", [0.05, 0.04])),
     "table IDLE: values have shape (2,)"),
    ("a missing scalar", _edit_json("gear.json", lambda d: d["scalars"].pop("MU0")),
     "scalar 'MU0' missing"),
    ("a text scalar", _edit_json("gear.json", lambda d: d["scalars"].__setitem__("MU0", "lots")),
     "scalar MU0: must be a finite number, got 'lots'"),
    ("idle above full thrust", _edit_json("engine.json", lambda d: d["tables"]["IDLE"]
                                          .__setitem__("values", [1.5] * 7)),
     "table IDLE: the idle thrust level (F:TIDL) must be in [0, 1)"),
    ("an axis without a name", _edit_json("aero.json", lambda d: d["tables"]["CL_WB"]["axes"][0]
                                          .pop("name")), "table CL_WB: needs 'name'"),
    ("a bad clearance point", _edit_json("gear.json", lambda d: d["points"]["values"]
                                         .__setitem__("tail", [1.0, "x"])),
     "points.tail: must be [x, y, z]"),
    ("a negative weight", _edit_constants(lambda c: c.__setitem__("WEIT", -5.0)),
     "WEIT: must be > 0, got -5 kgf"),
    ("a missing file", lambda folder: (folder / "gear.json").unlink(), "gear.json: missing"),
    ("a broken file", lambda folder: (folder / "aero.json").write_text("{not json"),
     "aero.json: not valid JSON"),
]


@pytest.mark.parametrize("what, edit, message", DATA_FAULTS, ids=[f[0] for f in DATA_FAULTS])
def test_fspk_check_names_each_fault_of_an_aircraft_folder(tmp_path, what, edit, message):
    """Every file of an aircraft folder is checked as the sections read it; a fault is named
    with its file and key, no traceback (fspk check, and every command that loads it)."""
    import shutil

    from fspk_core.commands.check import check_aircraft
    from fspk_core.paths import CONFIG
    folder = tmp_path / "broken"
    shutil.copytree(CONFIG / "aircraft" / "qstol", folder)
    edit(folder)
    ok, lines = check_aircraft(str(folder))
    assert not ok and message in lines[-1], (what, lines[-1])
