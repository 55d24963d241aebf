"""ENGINE and EFORCE (report §7) without ROS."""
import numpy as np
import pytest

from fspk_core.contract.model import CommandError, FrameInfo
from fspk_engine.model import EngineModel

from .helpers import QSTOL

pytestmark = pytest.mark.unit


def inputs(throttle, qs=1.0e5, mach=0.1, forces=None):
    return {"state": {"z_e": np.array([-100.0])},
            "air": {"mach": np.array([mach]), "qbar_s": np.array([qs])},
            "cockpit": {"throttle_engine_pct": np.full((1, 4), throttle),
                        "flap": np.array([np.radians(80.0)])},
            "forces": forces}


def lever(model, pct, mach=0.1):
    """The thrust level a throttle lever asks for: idle (F:TIDL) to full over its travel."""
    idle = float(model.idle(np.array([mach]))[0])
    return idle + (1.0 - idle) * pct / 100.0


def run(model, throttle, frames, dt=0.02, **kw):
    out = None
    for k in range(frames):
        out = model.step(FrameInfo(k=k, t=k * dt, dt=dt, mode=1), inputs(throttle, **kw))
    return out["engine/outputs"]


def test_time_constants_up_and_down():
    m = EngineModel(QSTOL)
    m.step(FrameInfo(0, 0, 0.02, mode=0), inputs(20.0))           # INIT: level = throttle
    tau_up = QSTOL["TE:UP"]
    out = run(m, 80.0, int(round(tau_up / 0.02)))
    lo, hi = lever(m, 20.0), lever(m, 80.0)
    assert out["thrust_level"][0, 0] == pytest.approx(lo + 0.632 * (hi - lo), abs=0.005)
    m2 = EngineModel(QSTOL)
    m2.step(FrameInfo(0, 0, 0.02, mode=0), inputs(80.0))
    out = run(m2, 20.0, int(round(QSTOL["TE:DN"] / 0.02)))
    assert out["thrust_level"][0, 0] == pytest.approx(hi - 0.632 * (hi - lo), abs=0.005)


def test_failure_k_ef_follows_the_failed_engines_lag_only():
    m = EngineModel(QSTOL)
    m.step(FrameInfo(0, 0, 0.02, mode=0), inputs(60.0))
    m.apply_command("engine_failure", {"engine": 4, "fail": True})
    out = run(m, 60.0, int(round(QSTOL["TE:DN"] / 0.02)))
    assert out["k_ef"][0] == pytest.approx(np.exp(-1.0), abs=0.01)     # 1 -> 0 along tau_down
    assert np.allclose(out["thrust_level"][0, :3], lever(m, 60.0))       # the others untouched
    assert out["c_j_aeo"][0] == pytest.approx(out["c_j_left"][0])       # normal side: left
    out = run(m, 60.0, 500)
    assert out["k_ef"][0] < 1e-3
    m.apply_command("engine_failure", {"engine": 4, "fail": False})      # relight
    out = run(m, 60.0, 500)
    assert out["k_ef"][0] == pytest.approx(1.0, abs=1e-3)


def test_thrust_coefficients_by_hand():
    m = EngineModel(QSTOL)
    m.step(FrameInfo(0, 0, 0.02, mode=0), inputs(50.0, qs=2.0e5))
    out = m.step(FrameInfo(1, 0.02, 0.02, mode=0), inputs(50.0, qs=2.0e5))["engine/outputs"]
    k_b = float(m.bleed(np.array([np.radians(80.0)]))[0])          # F:BLEED at flaps 80
    f_max = (1 - k_b) * float(m.f_max(np.array([0.1]), np.array([100.0]))[0])
    f_i = lever(m, 50.0) * f_max
    assert out["thrust"][0] == pytest.approx(4 * f_i)
    assert out["c_j_engine"][0, 0] == pytest.approx(f_i / 2.0e5)
    assert out["c_j"][0] == pytest.approx(4 * f_i / 2.0e5)
    assert out["c_j_left"][0] == pytest.approx(2 * f_i / (2.0e5 * 0.5))


def test_eforce_switches_at_its_threshold_and_is_finite_at_rest():
    m = EngineModel(QSTOL)
    forces = {"x_a": np.array([1.0e4]), "z_a": np.array([-2.0e4])}
    m.step(FrameInfo(0, 0, 0.02, mode=0), inputs(100.0, qs=1.0e5, forces=forces))
    fast = m.step(FrameInfo(1, 0.02, 0.02, mode=0), inputs(100.0, qs=1.0e5, forces=forces))
    assert fast["engine/outputs"]["x_t"][0] == 0.0                      # k_T > 1
    out = m.step(FrameInfo(2, 0.04, 0.02, mode=0), inputs(100.0, qs=1.0e3, forces=forces))
    e = out["engine/outputs"]
    k_t = 1.0e3 / (e["thrust"][0] / QSTOL["CJBND"])
    assert e["x_t"][0] == pytest.approx((k_t - 1) * (1.0e4 - e["thrust"][0]))
    assert e["z_t"][0] == pytest.approx((k_t - 1) * -2.0e4)
    rest = m.step(FrameInfo(3, 0.06, 0.02, mode=0), inputs(100.0, qs=0.0, forces=forces))
    e = rest["engine/outputs"]
    assert all(np.all(np.isfinite(e[k])) for k in ("c_j", "c_j_engine", "c_j_aeo", "x_t"))


def test_bad_engine_number_names_the_range():
    m = EngineModel(QSTOL)
    with pytest.raises(CommandError, match="1..4"):
        m.check_command("engine_failure", {"engine": 5, "fail": True})


def test_a_batch_member_is_the_same_aircraft_alone_bit_for_bit():
    """Three members with their own throttles, Mach numbers, heights, flaps and dynamic
    pressures (one near rest: EFORCE's correction) through INIT, RUN, an engine failure and
    a relight: each member's every output has the bits of the same aircraft flown alone."""
    throttle = np.array([[20.0, 40.0, 60.0, 80.0], [100.0] * 4, [0.0, 5.0, 120.0, -3.0]])
    mach = np.array([0.05, 0.12, 0.2])
    z_e = np.array([-30.0, -150.0, -900.0])
    flap = np.radians([80.0, 40.0, 0.0])
    qs = np.array([4.0e4, 1.0e5, 80.0])

    def member_inputs(rows, k):
        wobble = 1.0 + 0.3 * np.sin(0.1 * k + rows)
        forces = None if k == 0 else {"x_a": -1.0e4 * wobble, "z_a": -2.0e5 * wobble}
        return {"state": {"z_e": z_e[rows]},
                "air": {"mach": mach[rows], "qbar_s": qs[rows] * wobble},
                "cockpit": {"throttle_engine_pct": throttle[rows] * wobble[:, None],
                            "flap": flap[rows]},
                "forces": forces}

    batch = EngineModel(QSTOL, n=3)
    alone = [EngineModel(QSTOL) for _ in range(3)]
    for k in range(120):
        if k in (40, 90):
            for m in [batch] + alone:
                m.apply_command("engine_failure", {"engine": 3, "fail": k == 40})
        frame = FrameInfo(k=k, t=k * 0.02, dt=0.02, mode=0 if k < 3 else 1)
        out = batch.step(frame, member_inputs(np.arange(3), k))["engine/outputs"]
        for i, m in enumerate(alone):
            one = m.step(frame, member_inputs(np.array([i]), k))["engine/outputs"]
            for name, v in one.items():
                if isinstance(v, np.ndarray):
                    assert v[0].tobytes() == out[name][i].tobytes(), (k, i, name)
