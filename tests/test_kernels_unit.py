"""The compiled kernels' machinery (fspk_core/numerics/compiled.py): a cache that cannot be
stale, kernels that never compile at a call, numpy's values in the shared arithmetic, and the
packed tables' lookup giving the tables' own bits."""
import os
import shutil

import numpy as np
import pytest

from fspk_core.numerics import compiled
from fspk_core.numerics import packed_tables
from fspk_core.numerics.packed_tables import AXES, TablePack, pack
from fspk_core.numerics.tables import Table
from fspk_core.data.aircraft import UnitTable, load_tables

from .helpers import QSTOL

pytestmark = pytest.mark.unit


def _tree(tmp_path):
    """A copy of the kernels' sources, as a checkout elsewhere would have them."""
    for folder in compiled.KERNEL_SOURCES:
        shutil.copytree(compiled.ROOT / folder, tmp_path / folder,
                        ignore=shutil.ignore_patterns("__pycache__"))
    return tmp_path


def test_the_cache_key_changes_with_any_kernel_source_and_only_with_them(tmp_path, monkeypatch):
    root = _tree(tmp_path)
    monkeypatch.setattr(compiled, "ROOT", root)

    def key():
        compiled.source_key.cache_clear()
        return compiled.source_key()
    first = key()
    assert key() == first                               # the same sources, the same cache
    # a function a kernel calls, in another file than the kernel: numba's own index would
    # not notice it, the key does
    helper = root / "fspk_core" / "numerics" / "packed_tables.py"
    helper.write_text(helper.read_text() + "\n# changed\n")
    changed = key()
    assert changed != first
    (root / "fspk_core" / "numerics" / "notes.txt").write_text("not a source")
    assert key() == changed
    compiled.source_key.cache_clear()


def test_the_cache_directory_is_the_environments_or_the_variables(monkeypatch, tmp_path):
    monkeypatch.delenv(compiled.CACHE_ENV, raising=False)
    assert compiled.cache_dir().parent.name == "fspk-kernels"
    monkeypatch.setenv(compiled.CACHE_ENV, str(tmp_path))
    assert compiled.cache_dir() == tmp_path / compiled.source_key()


def test_fspk_compile_keeps_the_current_cache_and_removes_stale_ones(monkeypatch, tmp_path):
    from fspk_core.commands.compile import compile_kernels
    current, stale = tmp_path / compiled.source_key(), tmp_path / "0123456789abcdef"
    current.mkdir()
    stale.mkdir()
    (stale / "old.nbi").write_text("x")
    users, old_users = tmp_path / "user" / compiled.source_key(), tmp_path / "user" / ("0" * 16)
    (users / "0123456789abcdef").mkdir(parents=True)
    old_users.mkdir()
    monkeypatch.setattr(compiled, "cache_root", lambda: tmp_path)
    monkeypatch.setattr(compiled, "cache_dir", lambda: current)
    lines = []
    assert compile_kernels(log=lines.append) == 0
    assert current.exists() and not stale.exists()
    assert (users / "0123456789abcdef").exists() and not old_users.exists()
    assert "2 stale cache(s) removed" in lines[0]


USER_LAW = """
import numpy as np
from fspk_core.numerics.compiled import F1, kernel
from gains import gain

@kernel(F1)
def law(x):
    out = np.empty_like(x)
    for i in range(x.size):
        out[i] = gain(x[i])
    return out

print(law(np.ones(2))[0])
"""


def test_a_users_kernel_compiles_once_says_so_and_recompiles_when_a_helper_beside_it_changes(
        tmp_path):
    """A kernel in a user's folder (a plug-in's module) is cached by a hash of that folder's
    Python files: the first import compiles and says so on stderr, the next loads it
    silently, and a change of a compiled helper in another file of the folder (which
    numba's own index would not notice) compiles afresh with the new value."""
    import subprocess
    import sys
    law = tmp_path / "law"
    law.mkdir()
    (law / "user_law.py").write_text(USER_LAW)
    gains = law / "gains.py"
    gains.write_text("from fspk_core.numerics.compiled import compiled\n\n"
                     "@compiled\ndef gain(x):\n    return 2.0 * x\n")
    env = {**os.environ, compiled.CACHE_ENV: str(tmp_path / "cache"), "PYTHONPATH":
           os.pathsep.join([str(law), str(compiled.ROOT)])}

    def run():
        r = subprocess.run([sys.executable, "-c", "import user_law"], env=env, cwd=law,
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        return r.stdout.strip(), r.stderr
    value, said = run()
    assert value == "2.0" and "compiled the kernel user_law.law" in said
    assert str(tmp_path / "cache" / "user") in said
    assert run() == ("2.0", "")
    gains.write_text(gains.read_text().replace("2.0 * x", "3.0 * x"))
    value, said = run()
    assert value == "3.0" and "compiled the kernel user_law.law" in said


def test_a_kernel_never_compiles_at_a_call_other_types_are_refused():
    from fspk_gear import kernel
    assert len(kernel.step.signatures) == 1
    with pytest.raises(TypeError, match="No matching definition"):
        kernel.step(*([np.zeros(3, dtype=np.float32)] * 31))
    assert len(kernel.step.signatures) == 1


@pytest.mark.parametrize("a, b", [(-0.0, 0.0), (0.0, -0.0), (np.nan, 1.0), (1.0, np.nan),
                                  (2.0, 1.0), (1.0, 2.0), (-np.inf, 3.0)])
def test_maximum_minimum_clamp_give_numpys_bits(a, b):
    def bits(x):
        return np.float64(x).tobytes()
    assert bits(compiled.maximum(a, b)) == bits(np.maximum(np.array([a]), b)[0])
    assert bits(compiled.minimum(a, b)) == bits(np.minimum(np.array([a]), b)[0])
    from fspk_core.numerics.limits import clamp
    assert bits(compiled.clamp(a, 0.0, b)) == bits(clamp(np.array([a]), 0.0, b)[0])


def _lookup(p: TablePack, t, *x):
    """Table t through the lookup of its count of axes (extra coordinates ignored)."""
    n = int(p.index[t, AXES])
    lookup = getattr(packed_tables, f"lookup{n}")
    return lookup(p.index, p.breakpoints, p.values, p.scales, t, *(list(x) + [0.0] * 4)[:n])


def test_packed_tables_give_each_tables_own_bits_in_and_out_of_range():
    aero = load_tables(QSTOL.directory, "aero.json")
    names = ["CL_WB", "CY_WB", "D_CL_M", "CLT", "CL_SP", "CD_AIL"]      # 3, 4, 1, 2, 4, 3 axes
    tables = [aero[k] for k in names]
    p = pack(tables)
    rng = np.random.default_rng(7)
    for t, table in enumerate(tables):
        axes = table.table.axes
        for _ in range(200):
            # inside, on and past the breakpoints (clamped), in SI
            x = [rng.choice([rng.uniform(a[0] - 1, a[-1] + 1), rng.choice(a)]) * s
                 for a, s in zip(axes, table.in_scale)]
            want = table(*[np.array([v]) for v in x])[0]
            assert np.float64(_lookup(p, t, *x)).tobytes() == np.float64(want).tobytes(), \
                (names[t], x)


def test_a_packed_table_with_one_breakpoint_and_a_nan_argument():
    one = UnitTable(Table("ONE", (np.array([0.0, 1.0]), np.array([5.0])),
                          np.array([[2.0], [4.0]])), ["-", "-"], "-")
    p = pack([one])
    assert _lookup(p, 0, 0.25, 123.0) == 2.5
    assert np.isnan(_lookup(p, 0, np.nan, 0.0)) == np.isnan(one(np.array([np.nan]),
                                                                 np.array([0.0]))[0])


def test_a_kernels_fresh_output_block_is_kept_and_anything_the_model_holds_is_copied():
    """The core loop keeps a model's fresh outputs as they are (a block's rows viewed by the
    outputs only, even across topics) and copies what the model may still change: its
    state, a block it keeps, a block it keeps another view of, a view it keeps."""
    from fspk_core.runtime.core import normalized_outputs

    def fresh():
        block = np.ones((4, 1))
        return {"engine/outputs": {"k_ef": block[0], "c_j": block[1]},
                "gear/loads": {"x_g": block[2]}}

    out = normalized_outputs(fresh(), 1)
    assert out["engine/outputs"]["k_ef"].base is out["gear/loads"]["x_g"].base is not None
    kept = np.ones((4, 1))
    out = normalized_outputs({"engine/outputs": {"k_ef": kept[0], "c_j": kept[1]}}, 1)
    assert out["engine/outputs"]["k_ef"].base is None and out["engine/outputs"]["c_j"].base is None
    block = np.ones((4, 1))
    other_view, values = block[3], {"k_ef": block[0]}
    del block
    assert normalized_outputs({"engine/outputs": values}, 1)["engine/outputs"]["k_ef"].base is None
    assert other_view.shape == (1,)
    state = np.ones(1)
    assert normalized_outputs({"engine/outputs": {"k_ef": state}}, 1)["engine/outputs"]["k_ef"] \
        is not state
    block = np.ones((4, 1))
    row = block[0]
    del block
    assert normalized_outputs({"engine/outputs": {"k_ef": row}}, 1)["engine/outputs"]["k_ef"] \
        is not row
    # a kernel's own result (numba's base, perhaps the model's state) and a column are copied
    import numba
    state = np.zeros((3, 1))
    row = numba.njit(lambda a: a[0])(state)
    out = normalized_outputs({"engine/outputs": {"k_ef": row}}, 1)["engine/outputs"]
    state[0, 0] = 42.0
    assert out["k_ef"].tolist() == [0.0]
    block = np.ones((1, 4))
    values = {"k_ef": block[:, 1]}
    del block
    out = normalized_outputs({"engine/outputs": values}, 1)["engine/outputs"]
    assert out["k_ef"].flags.c_contiguous and out["k_ef"].tolist() == [1.0]
    # every field present, numbers as arrays of the message's type
    out = normalized_outputs({"engine/outputs": {"n_engines": 4}}, 1)["engine/outputs"]
    assert out["n_engines"].dtype == np.int64 and out["n_engines"].tolist() == [4]
    assert out["thrust"].tolist() == [0.0]
