"""Component tests: one section node over real DDS against scripted neighbours (test kit)."""
import numpy as np
import pytest

from fspk_core.runtime.launcher import NodeSpec
from fspk_core.testing import Harness, Script
from fspk_core.numerics.units import G0

pytestmark = pytest.mark.component

APPROACH = {"tas_kt": 78.0, "gamma_deg": -6.0, "x0_nm": -0.7, "h0_ft": 500.0, "flap_deg": 80.0}


def test_airframe_node_falls_freely_with_no_forces():
    zero_flags = {"names": ["GUST:Z"], "values": [0]}
    h = Harness(NodeSpec("airframe", "airframe", {"initial": APPROACH}), constants="qstol",
                composed=True, scripts=[
                    Script("aero/coefficients", lambda k, seen: {}),
                    Script("gear/loads", lambda k, seen: {}),
                    Script("engine/outputs", lambda k, seen: {}),
                    Script("cockpit/flags", lambda k, seen: zero_flags)])
    out = h.run(frames=60, init_frames=10)
    st = out["airframe/state"]
    forces = out["airframe/forces"]
    assert all(abs(f.a_z) < 1e-12 for f in forces)          # no force: specific force zero
    dz = st[-1].z_e_dot - st[9].z_e_dot                       # 50 RUN frames = 1 s
    assert dz == pytest.approx(G0 * 1.0, rel=1e-6)
    assert all(m.frame == i for i, m in enumerate(st))


def test_aero_node_computes_what_its_model_computes():
    from fspk_aero.model import AeroModel
    from fspk_core.data.aircraft import load_constants
    from fspk_core.runtime.core import normalize
    from fspk_core.contract.model import FrameInfo
    air = {"tas": 40.0, "alpha_ref_deg": 5.0, "alpha_body": np.radians(5.0), "mach": 0.12,
           "cos_alpha": np.cos(np.radians(5.0)), "sin_alpha": np.sin(np.radians(5.0))}
    eng = {"c_j": 1.0, "c_j_aeo": 1.0, "c_j_left": 1.0, "c_j_right": 1.0, "k_ef": 1.0,
           "n_engines": 4}
    ck = {"flap": np.radians(80.0), "elevator": np.radians(-2.0)}
    flags = {"names": ["GRNSW"], "values": [1]}
    h = Harness(NodeSpec("aero", "aero", {}), constants="qstol", composed=True, scripts=[
        Script("airframe/state", lambda k, seen: {"h": 100.0}),
        Script("airframe/air", lambda k, seen: air),
        Script("engine/outputs", lambda k, seen: eng),
        Script("cockpit/controls", lambda k, seen: ck),
        Script("cockpit/flags", lambda k, seen: flags)])
    got = h.run(frames=5, init_frames=5)["aero/coefficients"][-1]
    model = AeroModel(load_constants("qstol"))
    want = model.step(FrameInfo(0, 0.0, 0.02, mode=0), {
        "state": normalize("airframe/state", {"h": 100.0}, 1),
        "air": normalize("airframe/air", air, 1), "engine": normalize("engine/outputs", eng, 1),
        "cockpit": normalize("cockpit/controls", ck, 1),
        "flags": {"names": ["GRNSW"], "values": np.array([[1]])}, "user": None})
    want = want["aero/coefficients"]
    for k in ("c_l", "c_d", "c_m", "epsilon", "alpha_max_deg"):
        assert getattr(got, k) == want[k][0], k
    assert np.array_equal(got.htail, want["htail"][0])


def test_gear_node_on_the_ground_carries_the_weight():
    from fspk_core.data.aircraft import load_constants
    c = load_constants("qstol")
    h_static = c["H:MIN"]
    state = {"h": h_static, "z_e": -h_static, "n3": 1.0, "u": 0.0}
    h = Harness(NodeSpec("gear", "gear", {}), constants="qstol", composed=True, scripts=[
        Script("airframe/state", lambda k, seen: state),
        Script("cockpit/controls", lambda k, seen: {})])
    loads = h.run(frames=3, init_frames=3)["gear/loads"][-1]
    assert all(loads.on_ground)
    assert -loads.z_g == pytest.approx(c["WEIT"], rel=0.05)


def test_instruments_and_visual_nodes_against_scripted_neighbours():
    import math
    state = {"x_e": -1000.0, "y_e": 0.0, "z_e": -1000.0 * np.tan(np.radians(6.0)),
             "x_e_dot": 40.0, "z_e_dot": 4.2, "h": 104.7, "n3": 1.0, "l1": 1.0, "m2": 1.0}
    common = [Script("airframe/state", lambda k, seen: state),
              Script("airframe/air", lambda k, seen: {"tas": 40.0, "eas": 40.0, "mach": 0.12,
                                                      "pressure": 101325.0})]
    h = Harness(NodeSpec("instruments", "instruments", {}), constants="qstol", composed=True,
                scripts=common + [
                    Script("gear/loads", lambda k, seen: {}),
                    Script("aero/coefficients", lambda k, seen: {"alpha_max_deg": 14.0}),
                    Script("engine/outputs", lambda k, seen: {"n_engines": 4,
                                                              "thrust_level": [0.6] * 4}),
                    Script("cockpit/controls", lambda k, seen: {}),
                    Script("cockpit/flags", lambda k, seen: {"names": ["INSTSW", "STALL"],
                                                             "values": [1, 1]}),
                    Script("airframe/forces", lambda k, seen: {"a_z": -9.80665}, lagged=True)])
    sig = h.run(frames=30, init_frames=2)["instruments/signals"][-1]
    assert sig.gs_dots == pytest.approx(0.0, abs=1e-9)       # on the 6 deg beam
    assert sig.n_z == pytest.approx(1.0, abs=1e-6)
    assert sig.power_left == pytest.approx(0.6) and sig.alt_ft == pytest.approx(
        -state["z_e"] / 0.3048)
    assert sig.tas_kt == pytest.approx(40.0 / 0.514444, rel=1e-5)
    v = Harness(NodeSpec("visual", "visual", {}), constants="qstol", composed=True,
                scripts=common + [Script("instruments/signals", lambda k, seen: {})])
    eye = v.run(frames=5, init_frames=5)["visual/eyepoint"][-1]
    from fspk_core.data.aircraft import load_constants
    c = load_constants("qstol")
    assert eye.x_eye == pytest.approx(state["x_e"] + c["X:CP"])
    assert eye.z_eye == pytest.approx(state["z_e"] + c["Z:CP"])
    assert math.isfinite(eye.x_vd) and abs(eye.x_vd) <= 1.0
