"""Airframe tasks (report §4) without ROS."""
import numpy as np
import pytest

from fspk_airframe import tasks
from fspk_airframe.atmosphere import AtmosphereError, atmosphere
from fspk_airframe.wind import Wind, scale_lengths
from fspk_core.numerics.integrators import AB2
from fspk_core.numerics.units import G0

from .helpers import QSTOL

pytestmark = pytest.mark.unit


def fall(dt, t_end=10.0):
    """Free fall with zero forces: MOTION + EARTH through AB2, as the airframe model does."""
    s = dict(u=np.zeros(1), v=np.zeros(1), w=np.zeros(1), p=np.zeros(1), q=np.zeros(1),
             r=np.zeros(1), **tasks.direction_cosines(np.zeros(1), np.zeros(1), np.zeros(1)))
    zero = {k: np.zeros(1) for k in ("x", "y", "z", "l", "m", "n")}
    ab_v, ab_p = AB2(), AB2()
    z = np.zeros(1)
    for _ in range(int(round(t_end / dt))):
        d = tasks.motion_derivatives(s, zero, QSTOL)
        zd = tasks.earth_rates(s)[2]
        w_new = ab_v.step(s["w"], d["w_dot"], dt)
        z = ab_p.step(z, zd, dt)
        s["w"] = w_new
    return float(z[0])


def test_free_fall_matches_half_g_t2_to_second_order():
    exact = 0.5 * G0 * 10.0 ** 2
    e1 = abs(fall(0.02) - exact)
    e2 = abs(fall(0.01) - exact)
    assert e1 / exact < 1e-3
    assert 3.0 < e1 / e2 < 5.0            # AB2: the error falls ~4x when dt halves


def test_constant_body_rates_give_the_right_euler_angles():
    dt = 0.02
    ab = AB2()
    e = np.zeros((3, 1))
    s = dict(p=np.zeros(1), q=np.array([0.02]), r=np.zeros(1))
    for _ in range(500):                  # 10 s of pure pitch rate
        s.update(tasks.direction_cosines(e[0], e[1], e[2]))
        e = ab.step(e, np.stack(tasks.euler_rates(s)), dt)
    assert e[1, 0] == pytest.approx(0.2, abs=1e-6)
    assert abs(e[0, 0]) < 1e-12 and abs(e[2, 0]) < 1e-12


def test_dcm_orthonormal_and_heading_through_pi():
    dt = 0.02
    ab = AB2()
    e = np.array([[0.3], [0.1], [3.0]])
    s = dict(p=np.zeros(1), q=np.zeros(1), r=np.array([0.05]))
    worst, psis = 0.0, []
    for _ in range(int(600 / dt)):       # 10 simulated minutes of a steady turn
        d = tasks.direction_cosines(e[0], e[1], e[2])
        s.update(d)
        m = np.array([[d["l1"][0], d["l2"][0], d["l3"][0]], [d["m1"][0], d["m2"][0], d["m3"][0]],
                      [d["n1"][0], d["n2"][0], d["n3"][0]]])
        worst = max(worst, np.abs(m @ m.T - np.eye(3)).max())
        e = ab.step(e, np.stack(tasks.euler_rates(s)), dt)
        psis.append(e[2, 0])
    assert worst < 1e-9
    steps = np.abs(np.diff(psis))
    assert psis[-1] > 3 * np.pi and steps.max() < 0.01   # passes +-pi without a jump


@pytest.mark.parametrize("h, T, p, rho", [(0, 288.15, 101325.0, 1.2250),
                                          (1000, 281.651, 89874.6, 1.11164),
                                          (5000, 255.676, 54048.3, 0.736429),
                                          (11000, 216.774, 22699.9, 0.364801),
                                          (15000, 216.650, 12111.8, 0.194755),
                                          (20000, 216.650, 5529.30, 0.0889097)])
def test_standard_atmosphere(h, T, p, rho):
    t_, p_, rho_, a_ = atmosphere([h])
    assert t_[0] == pytest.approx(T, rel=1e-3)
    assert p_[0] == pytest.approx(p, rel=1e-3)
    assert rho_[0] == pytest.approx(rho, rel=1e-3)
    assert a_[0] == pytest.approx(np.sqrt(1.4 * 287.05287 * T), rel=1e-3)


def test_atmosphere_out_of_range():
    with pytest.raises(AtmosphereError, match="outside"):
        atmosphere([40000.0])


def test_dryden_rms_and_spectrum():
    n, steps, dt = 64, 4000, 0.02
    seeds = np.array([[7 + 13 * i, 5 + 17 * i, 3 + 19 * i, 1 + 23 * i] for i in range(n)])
    wind = Wind(n, seeds)
    wind.settings.sigma_u, wind.settings.gust_z = 2.0, True
    tas, h = np.full(n, 60.0), np.full(n, 1000.0)           # above 533 m: L = 533.4 m
    dcm = [np.ones(n), 0, 0, 0, np.ones(n), 0, 0, 0, np.ones(n)]
    u, v, w = [], [], []
    for _ in range(steps):
        out = wind.step(dt, tas, h, QSTOL["SPAN"], dcm, advance=True)
        u.append(out["u_wind"])
        v.append(out["v_wind"])
        w.append(out["w_wind"])
    u, v, w = (np.array(x)[200:] for x in (u, v, w))
    for series in (u, v, w):
        assert np.sqrt(np.mean(series ** 2)) == pytest.approx(2.0, rel=0.05)
    # u: first order: the autocorrelation at lag tau is exp(-V tau / L)
    lu = scale_lengths(1000.0)[0]
    lag = 25
    r = np.mean(u[lag:] * u[:-lag]) / np.mean(u * u)
    assert r == pytest.approx(np.exp(-60.0 * lag * dt / lu), abs=0.05)
    # v, w: the Dryden second-order form crosses zero correlation later than a first order
    # one would: R(tau) = (1 - V tau / (2L)) exp(-V tau / L)
    rv = np.mean(v[lag:] * v[:-lag]) / np.mean(v * v)
    x = 60.0 * lag * dt / lu
    assert rv == pytest.approx((1 - x / 2) * np.exp(-x), abs=0.05)


def test_noise_generators_jump_twelve_steps_with_the_sequential_generators_bits():
    """The twelve congruential steps a sample sums, taken at once (jump coefficients), give
    the bits of taking them one after another (§4.10 (ii)), state and sample."""
    from fspk_airframe.wind import LCG_A, LCG_C, LCG_M, NoiseGenerators
    rng = np.random.default_rng(3)
    gen = NoiseGenerators(50, rng.integers(0, LCG_M, size=(50, 4)).astype(np.uint64))
    state = [int(s) for s in gen.state.ravel()]
    for _ in range(30):
        sample = gen.normal().ravel()
        for i, s in enumerate(state):
            total = 0.0
            for _ in range(12):
                s = (s * LCG_A + LCG_C) % LCG_M
                total += ((s >> 16) & 0x7FFF) / 32768.0
            state[i] = s
            assert sample[i] == total - 6.0
        assert gen.state.ravel().tolist() == state


def test_a_batch_member_is_the_same_aircraft_alone_bit_for_bit():
    """The kernel computes each member on its own: three aircraft trimmed from different
    requests, with their own turbulence seeds and inputs, give member by member the bits of
    each aircraft alone — through INIT frames (TRIM:SET's feedback, converged members held)
    and RUN frames (AB2, the quaternion, the turbulence)."""
    from fspk_airframe.model import AirframeModel
    from fspk_airframe.trim import InitialValues
    from fspk_airframe.wind import WindSettings
    from fspk_core.contract.model import FrameInfo
    from fspk_core.runtime.core import MODE_INIT, MODE_RUN
    ivs = [InitialValues(tas_kt=78.0 + 10.0 * i, gamma_deg=-3.0 * i, h0_ft=500.0 + 300.0 * i,
                         flap_deg=40.0) for i in range(3)]
    seeds = np.array([[7 + i, 5 + 2 * i, 3 + 3 * i, 1 + 4 * i] for i in range(3)])
    sigma = np.array([1.9, 0.5, 1.0])         # one a member (every one on: see Wind.inputs)
    batch = AirframeModel(QSTOL, ivs, 3, seeds=seeds, strict=False)
    batch.wind.settings = WindSettings(west=2.0, sigma_u=sigma, gust_z=True)
    alone = []
    for i in range(3):
        m = AirframeModel(QSTOL, ivs[i], 1, seeds=seeds[i:i + 1], strict=False)
        m.wind.settings = WindSettings(west=2.0, sigma_u=float(sigma[i]), gust_z=True)
        alone.append(m)
    rng = np.random.default_rng(5)
    topics = {"aero": ("c_l", "c_d", "c_m", "c_y", "c_roll", "c_n", "alpha_max_deg"),
              "gear": ("x_g", "y_g", "z_g", "l_g", "m_g", "n_g"), "engine": ("x_t", "z_t")}
    scale = {"c_l": 1.0, "c_d": 0.1, "c_m": 0.01, "c_y": 0.01, "c_roll": 0.001, "c_n": 0.001,
             "alpha_max_deg": 20.0, "x_t": 1e5, "z_t": 1e4}
    for k in range(80):
        mode = MODE_INIT if k < 40 else MODE_RUN
        frame = FrameInfo(k, k * 0.02, 0.02, mode=mode)
        inputs = {t: {f: scale.get(f, 1e3) * rng.normal(size=3) for f in fs}
                  for t, fs in topics.items()}
        inputs["aero"]["c_l"] = 1.5 + 0.1 * inputs["aero"]["c_l"]
        inputs["flags"] = None
        out = batch.step(frame, inputs)
        for i, m in enumerate(alone):
            one = m.step(frame, {t: v if v is None else {f: x[i:i + 1] for f, x in v.items()}
                                 for t, v in inputs.items()})
            for topic, fields in one.items():
                for name, v in fields.items():
                    if isinstance(v, np.ndarray):
                        assert v.tobytes() == out[topic][name][i:i + 1].tobytes(), (k, i,
                                                                                    topic, name)
    assert batch.trim.status[0] != "converged"           # the feedback ran throughout


def test_an_altitude_outside_the_atmosphere_is_an_error_or_a_batch_members_own():
    """Strict (the graph): a state above 32 km raises AtmosphereError naming the altitude.
    Not strict (a batch; the option is read each frame): that member sees the atmosphere's
    nearest edge (NaN: sea level), the others theirs."""
    from fspk_airframe.model import AirframeModel
    from fspk_airframe.trim import InitialValues
    from fspk_core.contract.model import FrameInfo
    from fspk_core.runtime.core import MODE_RUN

    def started(heights):
        af = AirframeModel(QSTOL, InitialValues(tas_kt=150.0, h0_ft=20000.0), len(heights))
        z = np.zeros(len(heights))
        af.set_state(dict(u=z + 80.0, v=z, w=z, p=z, q=z, r=z, phi=z, theta=z, psi=z, x_e=z,
                          y_e=z, z_e=-np.array(heights)))
        return af
    frame = FrameInfo(0, 0.0, 0.02, mode=MODE_RUN)
    nothing = {"aero": None, "gear": None, "engine": None, "flags": None}
    with pytest.raises(AtmosphereError, match="altitude 40000 m outside"):
        started([40000.0]).step(frame, nothing)
    batch = started([6000.0, 40000.0, np.nan])
    batch.strict = False
    rho = batch.step(frame, nothing)["airframe/air"]["rho"]
    assert rho.tolist() == [atmosphere([h])[2][0] for h in (6000.0, 32000.0, 0.0)]


def test_a_trim_that_lacks_a_constant_it_reads_is_an_error_naming_it():
    """TRIM:SET's feedback reads the aircraft's throttle and surface limits (an airframe
    flown from given values, as NASA's check cases fly it, needs none): an INIT frame of a
    trim without DT:MIN says so by name, instead of trimming to NaN."""
    import dataclasses
    from fspk_airframe.model import AirframeModel
    from fspk_airframe.trim import InitialValues
    from fspk_core.contract.model import FrameInfo
    from fspk_core.runtime.core import MODE_INIT
    values = {k: v for k, v in QSTOL.values.items() if k != "DT:MIN"}
    lacking = dataclasses.replace(QSTOL, values=values)
    af = AirframeModel(lacking, InitialValues(tas_kt=78.0, h0_ft=1000.0), 1)
    nothing = {"aero": None, "gear": None, "engine": None, "flags": None}
    with pytest.raises(ValueError, match="qstol's DT:MIN: not given"):
        af.step(FrameInfo(0, 0.0, 0.02, mode=MODE_INIT), nothing)
