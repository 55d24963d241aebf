"""TASK AIRPLANE (§11): loading, the computed constants, refusing bad files."""
import shutil

import pytest

from fspk_core.data.aircraft import DataError, load_constants
from fspk_core.numerics.units import G0, KGF

from .helpers import QSTOL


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
