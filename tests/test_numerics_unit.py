"""Unit tests: tables, AB2, the fixed-point pool."""
import numpy as np
import pytest

from fspk_core.runtime.cdr import codec
from fspk_core.numerics.fixed_point import Attribute, FieldQuantizer, load_pool
from fspk_core.numerics.integrators import AB2
from fspk_core.numerics.tables import Table, TableError

pytestmark = pytest.mark.unit


def table2():
    return Table("t", (np.array([0.0, 1.0, 3.0]), np.array([-10.0, 0.0, 10.0])),
                 np.array([[0.0, 1.0, 2.0], [10.0, 11.0, 12.0], [30.0, 31.0, 32.0]]),
                 ("alpha", "beta"))


def test_table_exact_on_breakpoints():
    t = table2()
    for i, a in enumerate(t.axes[0]):
        for j, b in enumerate(t.axes[1]):
            assert t(a, b) == t.values[i, j]


def test_table_linear_between_and_clamped_outside():
    t = table2()
    assert t(2.0, 0.0) == pytest.approx(21.0)          # halfway 1 -> 3
    assert t(0.5, 5.0) == pytest.approx(0.5 * (1.5 + 11.5))
    assert t(-5.0, -50.0) == 0.0                        # clamped low on both axes
    assert t(99.0, 99.0) == 32.0                        # clamped high


def test_table_batch_equals_loop():
    t = table2()
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-1, 4, 500), rng.uniform(-20, 20, 500)
    batch = t(a, b)
    loop = np.array([t(x, y) for x, y in zip(a, b)])
    assert batch.shape == (500,)
    np.testing.assert_array_equal(batch, loop)


@pytest.mark.parametrize("dims", [1, 2, 3, 4, 5])
def test_table_point_path_gives_the_batch_paths_bits(dims):
    """The point path (written out for 1-4 axes, a loop beyond) collapses the corners in
    the batch path's order: the same bits at every point, clamped and between."""
    rng = np.random.default_rng(dims)
    axes = [np.cumsum(rng.uniform(0.1, 2.0, 3 + d)) for d in range(dims)]
    t = Table("t", axes, rng.uniform(-5, 5, [len(a) for a in axes]))
    x = [rng.uniform(a[0] - 1.0, a[-1] + 1.0, 300) for a in axes]
    batch = t(*x)
    point = np.array([t(*p) for p in zip(*x)])
    assert batch.tobytes() == point.tobytes()


def test_table_5d_and_single_breakpoint_axis():
    axes = [np.array([0.0, 1.0]), np.array([5.0]), np.array([0.0, 2.0]),
            np.array([0.0, 1.0, 2.0]), np.array([0.0, 1.0])]
    f = lambda a, b, c, d, e: 1 + 2 * a + 3 * c + 4 * d - e
    grid = np.meshgrid(*axes, indexing="ij")
    t = Table("t5", axes, f(*grid))
    x = (0.25, 99.0, 1.5, 1.2, 0.5)
    assert t(*x) == pytest.approx(f(0.25, 5.0, 1.5, 1.2, 0.5))


def test_table_rejects_bad_data():
    with pytest.raises(TableError, match="strictly increasing"):
        Table("bad", (np.array([0.0, 0.0]),), np.array([1.0, 2.0]))
    with pytest.raises(TableError, match="shape"):
        Table("bad", (np.array([0.0, 1.0]),), np.array([1.0, 2.0, 3.0]))
    with pytest.raises(TableError, match="non-finite"):
        Table("bad", (np.array([0.0, 1.0]),), np.array([1.0, np.nan]))


def test_ab2_starts_with_euler_then_two_step():
    ab = AB2()
    x = ab.step(np.array([0.0]), np.array([2.0]), 0.1)
    assert x[0] == pytest.approx(0.2)                   # no history: Euler
    x = ab.step(x, np.array([4.0]), 0.1)
    assert x[0] == pytest.approx(0.2 + 0.1 * (1.5 * 4.0 - 0.5 * 2.0))
    ab.reset()                                           # DRIVE = 0 clears the history
    assert ab.step(np.array([0.0]), np.array([1.0]), 1.0)[0] == 1.0


def test_attribute_semantics():
    j18 = Attribute.parse("J18")
    assert j18.lsb == 2.0 ** -18 and j18.range == 0.125
    k16 = Attribute.parse("K16")
    assert k16.bits == 32 and k16.range == 2.0 ** 15
    assert Attribute.parse("J-5").lsb == 32.0
    assert Attribute.parse("I").kind == "I"


def test_rho_j18():
    pool = load_pool()
    rho = pool["RHO"].attr
    q, over = rho.quantize(0.12492)                      # rho_0 just fits
    assert not over and abs(q - 0.12492) <= rho.lsb / 2
    words, _ = rho.words(0.12492)
    assert words == 32747                                # 0.12492 * 2^18 = 32747.03
    q, over = rho.quantize(0.13)                          # saturates
    assert over and q == (2 ** 15 - 1) * 2.0 ** -18


def test_hg_j10_and_xe_k16():
    pool = load_pool()
    hg = pool["HG"].attr
    assert hg.range == 32.0
    q, over = hg.quantize(np.array([12.3456, 31.999, 32.5, -40.0]))
    np.testing.assert_array_equal(over, [False, False, True, True])
    assert q[0] == round(12.3456 * 1024) / 1024
    assert q[2] == (2 ** 15 - 1) / 1024 and q[3] == -32.0
    xe = pool["XE"].attr
    words, over = xe.words(-1234.56789)
    assert not over and words == round(-1234.56789 * 65536)
    q, over = xe.quantize(40000.0)
    assert over and q == (2 ** 31 - 1) / 65536


def test_every_table_a1_symbol_is_in_the_pool():
    pool = load_pool()
    for sym in ("AX", "RHO", "QS", "XA", "CL", "CJAE0", "TH:4", "DC:CP", "LAMP:T", "DRIVE",
                "GUST:Z", "DUMMY:0", "TAS:KT", "GLMP:L", "X:VD", "D:EYE", "WEIT", "T:MODE",
                "R:FLP", "USB80", "LZGR"):
        assert sym in pool, sym
    assert len(pool) > 400


def test_field_quantizer_converts_units_and_counts_overflows():
    fq = FieldQuantizer("airframe/air")
    m = codec("fspk_msgs/msg/AirData").plain(0, 0, {
        "rho": 1.225,                # SI kg/m^3 -> 0.12492 kgf s^2/m^4
        "alpha_ref_deg": 5.0,
        "qbar_s": 3.0e6,             # N: 3e6 / g = 305915 kgf, inside QS's J-5 range
        "tas": 300.0})               # J7: +-256 m/s -> overflow
    n = fq.apply(m)
    assert n == 1 and fq.overflows == {"TAS": 1}
    assert m["tas"] == pytest.approx((2 ** 15 - 1) / 128)
    assert m["rho"] == pytest.approx(1.225, rel=1e-4) and m["rho"] != 1.225
    assert m["alpha_ref_deg"] == round(5.0 * 256) / 256
    assert fq.apply(m) == 0                # the saturated value is in range
    m["tas"] = -300.0
    fq.apply(m)
    assert fq.overflows == {"TAS": 2}


def test_clamp_is_np_clip_nan_included():
    from fspk_core.numerics.limits import clamp
    x = np.array([-np.inf, -2.0, -1.0, -0.0, 0.0, 0.5, 1.0, 3.0, np.inf, np.nan])
    for lo, hi in ((-1.0, 1.0), (0, 1), (np.full(10, -0.5), 2.0)):
        a, b = clamp(x, lo, hi), np.clip(x, lo, hi)
        assert a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True)


def test_shared_locators_answer_each_lookup_as_a_fresh_one():
    """The locators tables share keep their last answer; a lookup after others on the
    same breakpoints — the same x, a changed one, a zero of the other sign, NaN, out of
    range — gives the bits of the interpolation worked out on its own, at one point and for
    a batch."""
    from bisect import bisect_right
    axis, other = [-1.0, 0.0, 0.5, 2.0], [0.0, 1.0]
    values = np.arange(8.0).reshape(4, 2) - 3.0
    a = Table("a", (np.array(axis),), np.array([3.0, -1.0, 2.0, 5.0]))
    b = Table("b", (np.array(axis), np.array(other)), values)

    def alone(x, y):                  # the lookup's arithmetic, in its order, nothing kept
        def cell(bp, v):
            vc = min(max(v, bp[0]), bp[-1])
            i = bisect_right(bp[1:-1], vc)
            return i, (vc - bp[i]) / (bp[i + 1] - bp[i])
        (i, t), (j, r) = cell(axis, x), cell(other, y)
        a0 = values[i, j] * (1.0 - t) + values[i + 1, j] * t
        a1 = values[i, j + 1] * (1.0 - t) + values[i + 1, j + 1] * t
        return a0 * (1.0 - r) + a1 * r

    def bits(v):
        return np.asarray(v, dtype=float).view(np.int64)
    for x in (0.25, 0.25, -0.0, 0.0, -0.0, 7.0, 7.0, -3.0, 0.25):
        a(x)
        assert bits(b(x, 0.3)) == bits(alone(x, 0.3)), x
    assert np.isnan(b(np.nan, 0.3))
    y = np.array([0.5, 0.2, 0.9])
    for x in ([0.25, -0.0, 1.0], [0.25, -0.0, 1.0], [0.25, 0.0, 1.0], [7.0, 0.1, -2.5],
              [7.0, 0.1, -2.5], [0.3, 0.1, 2.5]):
        x = np.array(x)
        a(x)
        want = [alone(xi, yi) for xi, yi in zip(x, y)]
        assert np.array_equal(bits(b(x, y)), bits(want)), x
    nan = np.array([np.nan, 0.1, 2.5])
    a(nan)
    first, again = b(nan, y), b(nan, y)              # worked out, then the kept answer
    assert np.isnan(first[0]) and np.isnan(again[0])
    assert np.array_equal(bits(first[1:]), bits(again[1:]))
