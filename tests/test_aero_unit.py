"""The aerodynamic model (report §6) and the qstol data set."""
import json
import shutil

import numpy as np
import pytest

from fspk_aero.model import AeroModel
from fspk_core.commands.check import check_aircraft
from fspk_core.runtime.core import normalize
from fspk_core.contract.model import FrameInfo

from .helpers import QSTOL

pytestmark = pytest.mark.unit

MODEL = AeroModel(QSTOL)


def coefficients(alpha=5.0, beta=0.0, flap=80.0, cj=1.0, k_ef=1.0, failed=0, rudder=0.0,
                 aileron=0.0, q=0.0, h=300.0, model=MODEL, init=True):
    a = np.radians(alpha)
    air = normalize("airframe/air", dict(
        tas=40.0, alpha_ref_deg=alpha, beta_ref_deg=beta, alpha_body=a,
        beta_body=np.radians(beta), mach=0.12, cos_alpha=np.cos(a), sin_alpha=np.sin(a),
        q_a=q, q_hat=q * 4.1 / 80.0), 1)
    eng = normalize("engine/outputs", dict(c_j=cj, c_j_aeo=cj, c_j_left=cj, c_j_right=cj,
                                           k_ef=k_ef, n_engines=4, failed_engine=failed), 1)
    ck = normalize("cockpit/controls", dict(flap=np.radians(flap), rudder=np.radians(rudder),
                                            aileron=np.radians(aileron)), 1)
    st = normalize("airframe/state", dict(h=h), 1)
    flags = {"names": ["GRNSW"], "values": np.array([[1]])}
    out = model.step(FrameInfo(k=0, t=0, dt=0.02, mode=0 if init else 1),
                     dict(air=air, engine=eng, cockpit=ck, state=st, flags=flags, user=None))
    return {k: float(np.ravel(v)[0]) if np.ndim(v) <= 1 else v[0]
            for k, v in out["aero/coefficients"].items()}


def test_sideslip_mirrors_the_lateral_coefficients():
    p, m = coefficients(beta=6.0), coefficients(beta=-6.0)
    for k in ("c_y", "c_roll", "c_n"):
        assert p[k] == pytest.approx(-m[k], abs=1e-12)
    for k in ("c_l", "c_d", "c_m"):
        assert p[k] == pytest.approx(m[k], abs=1e-12)


def test_left_engine_out_mirrors_the_right():
    right = coefficients(k_ef=0.0, failed=4)
    left = coefficients(k_ef=0.0, failed=1)
    for k in ("c_y", "c_roll", "c_n"):
        assert right[k] == pytest.approx(-left[k], abs=1e-12)
    assert right["c_roll"] > 0 and right["c_n"] > 0        # right wing drops, nose right


@pytest.mark.parametrize("k_ef", [1.0, 0.5, 0.0])
def test_engine_failure_transition(k_ef):
    aeo, oei = coefficients(k_ef=1.0, failed=4), coefficients(k_ef=0.0, failed=4)
    mid = coefficients(k_ef=k_ef, failed=4)
    w = 1.0 - k_ef
    for k in ("c_l", "c_roll", "c_n", "alpha_max_deg"):
        assert mid[k] == pytest.approx(aeo[k] + w * (oei[k] - aeo[k]), abs=1e-9)


@pytest.mark.parametrize("flap, cj", [(0.0, 0.1), (80.0, 1.0)])
def test_static_stability_signs(flap, cj):
    cm_a = (coefficients(6.0, flap=flap, cj=cj)["c_m"] - coefficients(4.0, flap=flap, cj=cj)["c_m"]) / 2
    cn_b = (coefficients(beta=2.0, flap=flap, cj=cj)["c_n"]
            - coefficients(beta=-2.0, flap=flap, cj=cj)["c_n"]) / 4
    cl_b = (coefficients(beta=2.0, flap=flap, cj=cj)["c_roll"]
            - coefficients(beta=-2.0, flap=flap, cj=cj)["c_roll"]) / 4
    assert cm_a < 0 and cn_b > 0 and cl_b < 0


def test_tables_clamp_outside_their_range():
    assert coefficients(alpha=60.0)["wing_body"][0] == pytest.approx(
        coefficients(alpha=40.0)["wing_body"][0])
    assert coefficients(cj=9.0)["c_l"] == pytest.approx(coefficients(cj=4.0)["c_l"])


def test_downwash_reaches_the_tail_after_delta_t_h():
    m = AeroModel(QSTOL)
    coefficients(cj=1.0, model=m, init=True)                 # steady history at C_j = 1
    after = coefficients(cj=2.0, model=m, init=False)        # the wing's downwash jumps now
    dt_h = QSTOL["XH"] / 40.0                                 # ~0.36 s: 18 frames
    assert after["epsilon"] > 0
    eps_h_now = after["alpha_h_deg"]
    steady = coefficients(cj=1.0, model=AeroModel(QSTOL))["alpha_h_deg"]
    assert eps_h_now == pytest.approx(steady, abs=1e-9)       # the tail has not seen it yet
    for _ in range(int(dt_h / 0.02) + 2):
        later = coefficients(cj=2.0, model=m, init=False)
    assert later["alpha_h_deg"] < steady - 0.5                 # now it has


def test_qstol_passes_check():
    ok, lines = check_aircraft("qstol")
    assert ok, lines


def test_broken_data_set_fails_check_with_a_named_error(tmp_path):
    bad = tmp_path / "broken"
    shutil.copytree(QSTOL.directory, bad)
    doc = json.loads((bad / "aero.json").read_text())
    doc["tables"]["CL_WB"]["axes"][2]["breakpoints"][3] = -50.0
    (bad / "aero.json").write_text(json.dumps(doc))
    ok, lines = check_aircraft(str(bad))
    assert not ok and "aero.json" in lines[-1] and "CL_WB" in lines[-1] and "alpha" in lines[-1]
    del doc["tables"]["CN_SP"]
    doc["tables"]["CL_WB"]["axes"][2]["breakpoints"][3] = 4.0
    (bad / "aero.json").write_text(json.dumps(doc))
    ok, lines = check_aircraft(str(bad))
    assert not ok and "CN_SP" in lines[-1] and "missing" in lines[-1]


def test_totals_are_the_component_sums_with_the_cg_corrections():
    c = coefficients(alpha=6.0, beta=4.0, rudder=3.0, aileron=2.0, q=0.05, h=5.0)
    comp = ("wing_body", "dynamic", "htail", "vtail", "spoiler", "aileron", "ground", "user")
    a = np.radians(6.0)
    xcg, zcg, cbar, b = QSTOL["XCG"], QSTOL["ZCG"], QSTOL["MAC"], QSTOL["SPAN"]
    cl = sum(c[k][0] for k in comp)                                       # (6.1.1)
    cd = sum(c[k][1] for k in comp)                                       # (6.1.2)
    assert c["c_l"] == pytest.approx(cl) and c["c_d"] == pytest.approx(cd)
    dcm = (cl * (xcg * np.cos(a) + zcg * np.sin(a))
           - cd * (zcg * np.cos(a) - xcg * np.sin(a))) / cbar             # (6.1.4)
    assert c["c_m"] == pytest.approx(sum(c[k][2] for k in comp) + dcm)    # (6.1.3)
    cy = sum(c[k][3] for k in comp)                                       # (6.2.1)
    assert c["c_roll"] == pytest.approx(sum(c[k][4] for k in comp)
                                        - cy * (zcg * np.cos(a) - xcg * np.sin(a)) / b)
    assert c["c_n"] == pytest.approx(sum(c[k][5] for k in comp)
                                     + cy * (xcg * np.cos(a) + zcg * np.sin(a)) / b)


def test_htail_by_hand():
    """(6.5.1)-(6.5.13) at a chosen point from the table values."""
    m = AeroModel(QSTOL)
    c = coefficients(alpha=4.0, flap=40.0, cj=0.5, model=m)
    t = m.t
    a = np.radians(4.0)
    eps = c["epsilon"]
    om = np.arctan2(QSTOL["ZH"], QSTOL["XH"])
    x_ha = QSTOL["XH"] * np.cos(om - a) / np.cos(om)
    z_ha = QSTOL["XH"] * np.sin(om - a) / np.cos(om)
    alpha_h = a - eps                                 # delta_H = 0, q = 0, no delay at INIT
    assert np.radians(c["alpha_h_deg"]) == pytest.approx(alpha_h)
    d0 = np.zeros(1)
    pg = t["DK_CLH_M"](np.array([0.12]))[0]
    clt = (1 + pg) * t["CLT"](d0, np.array([alpha_h]))[0]
    cdt = t["CD0_T"](d0)[0] + t["KIND_T"](d0)[0] * clt ** 2
    k = c["q_h_ratio"] * QSTOL["SH"] / QSTOL["S"]
    d_cl = (clt * np.cos(eps) - cdt * np.sin(eps)) * k
    d_cd = (cdt * np.cos(eps) + clt * np.sin(eps)) * k
    assert c["htail"][0] == pytest.approx(d_cl)
    assert c["htail"][1] == pytest.approx(d_cd)
    assert c["htail"][2] == pytest.approx((d_cd * z_ha - d_cl * x_ha) / QSTOL["MAC"])


def test_rudder_antisymmetry_and_spoilers_past_stall():
    right, left = coefficients(rudder=10.0), coefficients(rudder=-10.0)
    assert right["vtail"][3] == pytest.approx(-left["vtail"][3])           # (6.6.7)-(6.6.8)
    assert right["vtail"][5] < 0                                            # positive: yaw left
    stalled = coefficients(alpha=35.0)
    assert stalled["alpha_max_deg"] < 35.0
    assert stalled["spoiler"][4] == 0.0 and stalled["spoiler"][5] == 0.0


MEMBERS = [  # three aircraft, each input different; member 0 with both engines fine
    dict(alpha=5.0, beta=2.0, flap=80.0, cj=1.0, k_ef=1.0, failed=0, rudder=4.0, aileron=2.0,
         spoiler=0.0, q=0.02, p=0.01, r=-0.01, h=2.0, user=0.0),
    dict(alpha=12.0, beta=-3.0, flap=40.0, cj=1.6, k_ef=0.3, failed=1, rudder=-6.0,
         aileron=-1.0, spoiler=0.2, q=-0.01, p=-0.02, r=0.02, h=300.0, user=0.01),
    dict(alpha=-2.0, beta=6.0, flap=0.0, cj=0.2, k_ef=0.0, failed=4, rudder=0.0, aileron=5.0,
         spoiler=0.1, q=0.0, p=0.03, r=0.0, h=30.0, user=-0.02)]


def batch_inputs(members, k):
    """Inputs of frame k for these members (each changing from frame to frame, so the delay
    lines carry different histories)."""
    col = {key: np.array([m[key] for m in members], dtype=float) for key in members[0]}
    n = len(members)
    alpha, beta = col["alpha"] + 0.3 * k, col["beta"] - 0.1 * k
    a = np.radians(alpha)
    air = normalize("airframe/air", dict(
        tas=40.0 + k, alpha_ref_deg=alpha, beta_ref_deg=beta, alpha_body=a,
        beta_body=np.radians(beta), mach=0.12 + 0.001 * k, cos_alpha=np.cos(a),
        sin_alpha=np.sin(a), p_a=col["p"], q_a=col["q"], r_a=col["r"], p_hat=col["p"] * 0.1,
        q_hat=col["q"] * 0.05, r_hat=col["r"] * 0.1, alpha_hat=0.01 * k), n)
    cj = col["cj"] * (1.0 + 0.05 * k)
    eng = normalize("engine/outputs", dict(
        c_j=cj, c_j_aeo=cj * 0.9, c_j_left=cj * 1.1, c_j_right=cj * 0.8, k_ef=col["k_ef"],
        n_engines=np.full(n, 4), failed_engine=col["failed"].astype(int)), n)
    ck = normalize("cockpit/controls", dict(
        flap=np.radians(col["flap"]), rudder=np.radians(col["rudder"]),
        aileron=np.radians(col["aileron"]), elevator=np.radians(-2.0 + 0.1 * k + 0 * cj),
        stabilizer=np.radians(1.0 + 0 * cj), spoiler_left=col["spoiler"],
        spoiler_right=col["spoiler"] * 0.5), n)
    user = {f: col["user"] * (j + 1) for j, f in enumerate(
        ("d_c_l", "d_c_d", "d_c_m", "d_c_y", "d_c_roll", "d_c_n"))}
    return dict(air=air, engine=eng, cockpit=ck, state=normalize("airframe/state", dict(
        h=col["h"]), n), flags={"names": ["GRNSW"], "values": np.array([[1]])}, user=user)


def fly(model, members, frames=40):
    """Two INIT frames, then RUN frames: every frame's outputs."""
    out = []
    for k in range(frames):
        frame = FrameInfo(k=k, t=0.02 * k, dt=0.02, mode=0 if k < 2 else 1)
        out.append(model.step(frame, batch_inputs(members, k))["aero/coefficients"])
    return out


def test_a_batch_member_is_the_aircraft_alone_bit_for_bit():
    """Each member is computed on its own (the engine-out blend too: member 0 flies with
    both engines while the others fail), so a batch of three gives each aircraft's bits."""
    batch = fly(AeroModel(QSTOL, 3), MEMBERS)
    for i, member in enumerate(MEMBERS):
        alone = fly(AeroModel(QSTOL, 1), [member])
        for k, (b, a) in enumerate(zip(batch, alone)):
            for field, value in a.items():
                assert value[0].tobytes() == b[field][i].tobytes(), (i, k, field)


def test_outputs_are_fresh_arrays_and_the_state_survives_a_snapshot():
    model = AeroModel(QSTOL, 3)
    first = fly(model, MEMBERS, frames=20)
    again = AeroModel(QSTOL, 3)
    again.restore(model.snapshot())
    later = model.step(FrameInfo(k=20, t=0.4, dt=0.02), batch_inputs(MEMBERS, 20))
    restored = again.step(FrameInfo(k=20, t=0.4, dt=0.02), batch_inputs(MEMBERS, 20))
    for field, value in later["aero/coefficients"].items():
        assert value.tobytes() == restored["aero/coefficients"][field].tobytes(), field
    assert not np.shares_memory(first[-1]["epsilon"], model.eps_line.buf)


def test_the_tail_incidences_are_read_at_each_frame():
    model = AeroModel(QSTOL)
    before = coefficients(model=model)
    model.delta_alpha_h, model.delta_beta_v = np.radians(1.0), np.radians(2.0)
    after = coefficients(model=model)
    assert after["alpha_h_deg"] - before["alpha_h_deg"] == pytest.approx(1.0, abs=1e-9)
    assert after["alpha_v_deg"] - before["alpha_v_deg"] == pytest.approx(-2.0, abs=1e-9)


def test_a_primed_downwash_rate_reaches_the_tail_as_its_delay_times_the_rate():
    """prime_downwash_rate (the linear model's alpha-dot column): the next RUN frame's tail
    reads the downwash of Delta T_H ago on the primed ramp."""
    steady, primed = AeroModel(QSTOL), AeroModel(QSTOL)
    rate = 0.05
    for m in (steady, primed):
        coefficients(model=m, init=True)
    primed.prime_downwash_rate(np.array([rate]))
    a = coefficients(model=steady, init=False)["alpha_h_deg"]
    b = coefficients(model=primed, init=False)["alpha_h_deg"]
    a0 = np.radians(5.0)
    om = np.arctan2(QSTOL["ZH"], QSTOL["XH"])
    delay = QSTOL["XH"] * np.cos(om - a0) / np.cos(om) / 40.0      # (6.5.5), V = 40 m/s
    assert np.radians(b - a) == pytest.approx(rate * delay, rel=1e-6)
