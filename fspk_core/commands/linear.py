"""`fspk linearize` and `fspk modes`: the linear model at a trim point and its modes.

The aircraft is trimmed offline (`fspk trim`'s solver), then every state and input is moved
up and down by a small step, each in its own member of one batch of the section models (a
state start, `trim: false`), and the derivatives the models give in two INIT frames — the
same models the graph runs, as the offline trim uses them — are differenced centrally:
A = df/dx, B = df/du, C = dy/dx, D = dy/du. In INIT frames the flow-angle rates (4.6.8),
(4.6.9) are zero and the tail's downwash is steady, so alpha-dot is found apart: one RUN
frame of the same models with alpha primed to change at +-ALPHA_DOT_STEP — AERO:DYN's
alpha-dot terms and the downwash the tail sees Delta T_H late (6.5.5) — gives df/d(alpha-dot),
and x' = A0 x + B0 u + e alpha-dot with alpha-dot = g x' makes A = M A0, B = M B0,
M = (I - e g^T)^-1. No beta-dot terms and no engine lag (docs/verification.md).

The modes come from A's longitudinal (u, w, q, theta) and lateral-directional (v, p, r, phi)
blocks: short period and phugoid, Dutch roll, roll and spiral, each with its MIL-F-8785C
level for the aircraft class and flight-phase category.
"""
from __future__ import annotations

import numpy as np

from fspk_core.contract.model import SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import DEG, FT
from fspk_core.runtime.core import MODE_INIT, MODE_RUN, CoreLoop

STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "h")
INPUTS = ("throttle_pct", "elevator", "aileron", "rudder")
OUTPUTS = ("tas", "alpha", "beta")
SETS = {"all": STATES, "longitudinal": ("u", "w", "q", "theta", "h"),
        "lateral": ("v", "p", "r", "phi", "psi")}
# steps: a thousandth of the quantity's usual range (central differences, error O(step^2))
STEP = {"u": 0.05, "v": 0.05, "w": 0.05, "p": 0.05 * DEG, "q": 0.05 * DEG, "r": 0.05 * DEG,
        "phi": 0.05 * DEG, "theta": 0.05 * DEG, "psi": 0.05 * DEG, "h": 0.5,
        "throttle_pct": 0.5, "elevator": 0.05 * DEG, "aileron": 0.05 * DEG,
        "rudder": 0.05 * DEG}
ALPHA_DOT_STEP = 0.05 * DEG        # rad/s


class Probe(SectionModel):
    """A DCS of fixed aileron and rudder commands per member: the lateral inputs of B."""
    name = "dcs"
    inputs = (InputSpec("state", "airframe/state", 0),)
    outputs = ("autopilot/dcs",)

    def __init__(self, aileron, rudder):
        self.aileron, self.rudder = np.asarray(aileron), np.asarray(rudder)

    def step(self, frame, inputs):
        return {"autopilot/dcs": {"aileron": self.aileron, "rudder": self.rudder}}


def trim_point(aircraft: str, tas_kt, gamma_deg, h_ft, flap_deg, spoiler_deg=0.0) -> dict:
    """The offline trim (fspk trim) as a state: x0 (SI) and u0 (throttle %, surfaces rad)."""
    from fspk_airframe.trim import InitialValues

    from fspk_core.commands.offline_trim import solve_trim
    iv = InitialValues.from_request({"tas_kt": tas_kt, "gamma_deg": gamma_deg, "h0_ft": h_ft,
                                     "flap_deg": flap_deg, "spoiler_deg": spoiler_deg})
    tr = solve_trim(aircraft, iv)
    if not tr["converged"]:
        raise LinearizationError(f"the trim did not converge: {tr['status']}")
    x = dict(u=tr["U0"], v=0.0, w=tr["W0"], p=0.0, q=0.0, r=0.0, phi=0.0, theta=tr["theta0"],
             psi=0.0, h=h_ft * FT)
    u = dict(throttle_pct=tr["throttle"], elevator=tr.get("elevator", 0.0), aileron=0.0,
             rudder=0.0)
    return {"trim": tr, "x": x, "u": u, "flap": flap_deg * DEG, "spoiler": spoiler_deg * DEG,
            "stabilizer": tr.get("stabilizer", 0.0)}


class LinearizationError(ValueError):
    pass


def _members(point, names):
    """The batch: member 0 at the trim point, then +step and -step of each name."""
    out = [dict(point["x"], **point["u"])]
    for n in names:
        for sign in (1.0, -1.0):
            m = dict(point["x"], **point["u"])
            m[n] = m[n] + sign * STEP[n]
            out.append(m)
    return out


def _loop(aircraft: str, point: dict, members: list[dict], scas: bool) -> CoreLoop:
    """The section models of the batch, one member per state start; with the shipped SCAS
    engaged if asked (its washout seen at its high-frequency gain)."""
    from fspk_airframe.trim import InitialState
    from fspk_core.assembly.sections import build, section_models
    from fspk_core.data.aircraft import load_constants
    c = load_constants(aircraft)
    ivs = [InitialState(u_m_s=m["u"], v_m_s=m["v"], w_m_s=m["w"], p_deg_s=m["p"] / DEG,
                        q_deg_s=m["q"] / DEG, r_deg_s=m["r"] / DEG, phi_deg=m["phi"] / DEG,
                        theta_deg=m["theta"] / DEG, psi_deg=m["psi"] / DEG, h_m=m["h"],
                        x_m=-20000.0, flap_deg=point["flap"] / DEG,
                        spoiler_deg=point["spoiler"] / DEG, throttle_pct=m["throttle_pct"],
                        elevator_deg=m["elevator"] / DEG,
                        stabilizer_deg=point["stabilizer"] / DEG) for m in members]
    n = len(members)
    models = section_models(c, {"airframe": {"initial": ivs},
                                "cockpit": {"flags": {"MASTER": 0, "DCS": 1, "SCAS": int(scas)}}}, n)
    probe = Probe([m["aileron"] for m in members], [m["rudder"] for m in members])
    extra = [probe]
    if scas:
        extra.append(build("scas", c, {}, n))
    return CoreLoop(models + extra, n=n)


def _derivatives(loop: CoreLoop) -> dict:
    f = loop.get("airframe/forces")
    st = loop.get("airframe/state", loop.k - 2)
    return dict(u=f["u_dot"], v=f["v_dot"], w=f["w_dot"], p=f["p_dot"], q=f["q_dot"],
                r=f["r_dot"], phi=st["phi_dot"], theta=st["theta_dot"], psi=st["psi_dot"],
                h=-st["z_e_dot"])


def _evaluate(aircraft: str, point: dict, members: list[dict], scas: bool = False):
    """Derivatives and outputs of each member after INIT frames with the state held."""
    loop = _loop(aircraft, point, members, scas)
    with np.errstate(all="ignore"):
        for _ in range(3):
            loop.frame(MODE_INIT)
    xdot = _derivatives(loop)
    air = loop.get("airframe/air", loop.k - 2)
    y = dict(tas=air["tas"], alpha=air["alpha_ref_deg"] * DEG, beta=air["beta_ref_deg"] * DEG)
    return xdot, y


def _alpha_dot_column(aircraft: str, point: dict, scas: bool) -> dict:
    """df/d(alpha-dot) at the trim point: members 0, 1 with alpha primed to change at
    +-ALPHA_DOT_STEP (FLOWANGL's alpha-dot and the tail's downwash history alike), 2, 3 at
    w +- STEP for the downwash slope d(epsilon)/d(alpha); one RUN frame, then the
    derivatives of that frame's state are read in an INIT frame."""
    base = dict(point["x"], **point["u"])
    members = [base, base, dict(base, w=base["w"] + STEP["w"]),
               dict(base, w=base["w"] - STEP["w"])]
    loop = _loop(aircraft, point, members, scas)
    with np.errstate(all="ignore"):
        for _ in range(3):
            loop.frame(MODE_INIT)
        eps = loop.get("aero/coefficients")["epsilon"]
        alpha = loop.get("airframe/air")["alpha_ref_deg"] * DEG
        slope = (eps[2] - eps[3]) / (alpha[2] - alpha[3])
        rate = np.array([ALPHA_DOT_STEP, -ALPHA_DOT_STEP, 0.0, 0.0])
        loop.by_name["airframe"].prime_alpha_rate(rate, loop.dt)
        loop.by_name["aero"].prime_downwash_rate(slope * rate)
        loop.frame(MODE_RUN)
        loop.frame(MODE_INIT)
    xdot = _derivatives(loop)
    return {k: float((v[0] - v[1]) / (2.0 * ALPHA_DOT_STEP)) for k, v in xdot.items()}


def _with_alpha_dot(out: dict, states: list, e: dict, point: dict, xcg: float) -> dict:
    """x' = A0 x + B0 u + e alpha-dot, alpha-dot = g x' (alpha at the reference point,
    (4.6.3): atan2(w - x_cg q, u)) -> A = M A0, B = M B0 with M = (I - e g^T)^-1."""
    u, w = point["x"]["u"], point["x"]["w"]
    den = u * u + w * w
    dalpha = {"u": -w / den, "w": u / den, "q": -xcg * u / den}
    g = np.array([dalpha.get(s, 0.0) for s in states])
    ev = np.array([e[s] for s in states])
    m = np.linalg.inv(np.eye(len(states)) - np.outer(ev, g))
    return {**out, "A": m @ out["A"], "B": m @ out["B"]}


def linearize(aircraft: str, point: dict, states=STATES, inputs=INPUTS,
              scas: bool = False) -> dict:
    names = list(states) + list(inputs)
    members = _members(point, names)
    xdot, y = _evaluate(aircraft, point, members, scas)

    def column(values, j):
        return (values[1 + 2 * j] - values[2 + 2 * j]) / (2.0 * STEP[names[j]])
    jac = {"A": (states, states), "B": (states, inputs), "C": (OUTPUTS, states),
           "D": (OUTPUTS, inputs)}
    out = {}
    for key, (rows, cols) in jac.items():
        src = xdot if key in "AB" else y
        m = np.zeros((len(rows), len(cols)))
        for j, name in enumerate(cols):
            jj = names.index(name)
            for i, r in enumerate(rows):
                m[i, j] = column(np.asarray(src[r], dtype=float), jj)
        out[key] = m
    states = list(states)
    if "w" in states:                                  # alpha moves: its rate matters
        from fspk_core.data.aircraft import load_constants
        out = _with_alpha_dot(out, states, _alpha_dot_column(aircraft, point, scas), point,
                              load_constants(aircraft)["XCG"])
    if not all(np.all(np.isfinite(v)) for v in out.values()):
        raise LinearizationError("a derivative is not finite at this point")
    if scas and "r" in states and "rudder" in inputs:
        out, states = _with_yaw_damper_washout(out, states, list(inputs))
    return {"states": states, "inputs": list(inputs), "outputs": list(OUTPUTS),
            "scas": scas, "trim": point["trim"],
            "units": {"u": "m/s", "v": "m/s", "w": "m/s", "p": "rad/s", "q": "rad/s",
                      "r": "rad/s", "phi": "rad", "theta": "rad", "psi": "rad", "h": "m",
                      "throttle_pct": "%", "elevator": "rad", "aileron": "rad",
                      "rudder": "rad", "tas": "m/s", "alpha": "rad", "beta": "rad"},
            **{k: v.tolist() for k, v in out.items()}}


def _with_yaw_damper_washout(m: dict, states: list, inputs: list):
    """The SCAS yaw damper, delta_r += k_r (r - r_w) with r_w' = (r - r_w) / tau: in INIT
    frames its washout has settled (r_w = r: no output), so it is added here as a state of
    its own, with the rudder column of B (the shipped law's gains)."""
    from fspk_core.assembly.sections import build
    law = build("scas", None)
    a, b, c, d = (np.asarray(m[k]) for k in "ABCD")
    n, ir, ju = len(states), states.index("r"), inputs.index("rudder")
    aa = np.zeros((n + 1, n + 1))
    aa[:n, :n] = a
    aa[:n, ir] += b[:, ju] * law.k_r
    aa[:n, n] = -b[:, ju] * law.k_r
    aa[n, ir], aa[n, n] = 1.0 / law.washout_s, -1.0 / law.washout_s
    bb = np.vstack([b, np.zeros((1, b.shape[1]))])
    cc = np.hstack([c, np.zeros((c.shape[0], 1))])
    cc[:, ir] += d[:, ju] * law.k_r
    cc[:, n] = -d[:, ju] * law.k_r
    return {"A": aa, "B": bb, "C": cc, "D": d}, states + ["r_washout"]


# ---- modes and MIL-F-8785C levels -------------------------------------------------------

# MIL-F-8785C (1980): 3.2.1.2 short-period damping by category (Level 1, 2, 3 bounds on zeta,
# minimum and maximum), 3.2.1.2 phugoid (zeta >= 0.04, >= 0; Level 3 T2 >= 55 s), 3.3.1.1
# Dutch roll by class and category (zeta, zeta*omega, omega minima), 3.3.1.2 roll-mode time
# constant maxima, 3.3.1.3 spiral time to double minima.
SHORT_PERIOD = {"A": ((0.35, 1.30), (0.25, 2.00), (0.15, None)),
                "B": ((0.30, 2.00), (0.20, 2.00), (0.15, None)),
                "C": ((0.35, 1.30), (0.25, 2.00), (0.15, None))}
DUTCH_ROLL = {  # (class, category) -> Level 1, 2, 3: (zeta, zeta*omega, omega) minima
    ("III", "A"): ((0.19, 0.35, 0.4), (0.02, 0.05, 0.4), (0.0, None, 0.4)),
    ("III", "B"): ((0.08, 0.15, 0.4), (0.02, 0.05, 0.4), (0.0, None, 0.4)),
    ("III", "C"): ((0.08, 0.10, 0.4), (0.02, 0.05, 0.4), (0.0, None, 0.4)),
    ("I", "C"): ((0.08, 0.15, 1.0), (0.02, 0.05, 0.4), (0.0, None, 0.4)),
    ("II", "C"): ((0.08, 0.15, 1.0), (0.02, 0.05, 0.4), (0.0, None, 0.4)),
    ("IV", "C"): ((0.08, 0.15, 1.0), (0.02, 0.05, 0.4), (0.0, None, 0.4))}
ROLL_TAU = {("III", "A"): (1.4, 3.0, 10.0), ("III", "B"): (1.4, 3.0, 10.0),
            ("III", "C"): (1.4, 3.0, 10.0), ("I", "C"): (1.0, 1.4, 10.0)}
SPIRAL_T2 = {"A": (12.0, 8.0, 5.0), "B": (20.0, 8.0, 5.0), "C": (12.0, 8.0, 5.0)}


def _pair(lam):
    wn = abs(lam)
    return {"eigenvalue": [float(lam.real), float(lam.imag)], "omega_n_rad_s": float(wn),
            "zeta": float(-lam.real / wn) if wn > 0 else 0.0,
            "period_s": float(2 * np.pi / abs(lam.imag)) if lam.imag else None}


def _real(lam):
    s = float(lam.real)
    return {"eigenvalue": [s, 0.0], "time_constant_s": float(-1.0 / s) if s < 0 else None,
            "time_to_half_s": float(np.log(2) / -s) if s < 0 else None,
            "time_to_double_s": float(np.log(2) / s) if s > 0 else None}


def _level(passes) -> int:
    """The best level whose test passes (4: none)."""
    for level, ok in enumerate(passes, start=1):
        if ok:
            return level
    return 4


# (over 60 lines: the five modes and their MIL-F-8785C levels, one block each)
def modes(lin: dict, aircraft_class="III", category="C") -> dict:
    """The five classical modes of a linear model (states u, w, q, theta, v, p, r, phi)."""
    idx = {s: i for i, s in enumerate(lin["states"])}
    need = ("u", "w", "q", "theta", "v", "p", "r", "phi")
    missing = [s for s in need if s not in idx]
    if missing:
        raise LinearizationError(f"modes need the states {', '.join(need)}; missing "
                                 f"{', '.join(missing)}")
    a = np.asarray(lin["A"])
    lon = [idx[s] for s in ("u", "w", "q", "theta")]
    lat = [idx[s] for s in ("v", "p", "r", "phi", "r_washout") if s in idx]
    ev_lon = np.linalg.eigvals(a[np.ix_(lon, lon)])
    ev_lat, vec_lat = np.linalg.eig(a[np.ix_(lat, lat)])
    out = {"class": aircraft_class, "category": category}
    cplx = sorted([e for e in ev_lon if e.imag > 1e-9], key=abs)
    reals = sorted([e for e in ev_lon if abs(e.imag) <= 1e-9], key=lambda e: abs(e.real))
    if len(cplx) == 2:
        phugoid, short = _pair(cplx[0]), _pair(cplx[1])
    elif len(cplx) == 1:         # the short period split into two real roots
        phugoid, short = _pair(cplx[0]), {"eigenvalues": [[float(e.real), 0.0] for e in reals],
                                          "zeta": 1.0 + 1e-9, "omega_n_rad_s": float(np.sqrt(
                                              abs(np.prod([e.real for e in reals[-2:]]))))}
    else:
        raise LinearizationError(f"no oscillatory longitudinal mode: {ev_lon.tolist()}")
    z, bounds = short["zeta"], SHORT_PERIOD[category]
    short["level"] = _level([lo <= z and (hi is None or z <= hi) for lo, hi in bounds])
    zp = phugoid["zeta"]
    t2 = np.log(2) / (zp * phugoid["omega_n_rad_s"]) if zp < 0 else np.inf
    phugoid["level"] = _level([zp >= 0.04, zp >= 0.0, t2 >= 55.0])
    out["short_period"], out["phugoid"] = short, phugoid
    cplx = [e for e in ev_lat if e.imag > 1e-9]
    real_i = [i for i, e in enumerate(ev_lat) if abs(e.imag) <= 1e-9]
    if "r_washout" in idx and len(real_i) >= 3:
        # the washout's own root: of the real roots but the slowest (the spiral), the one
        # whose eigenvector lies most in the washout state
        spiral_i = min(real_i, key=lambda i: abs(ev_lat[i].real))
        share = {i: abs(vec_lat[-1, i]) / np.linalg.norm(vec_lat[:, i]) for i in real_i
                 if i != spiral_i}
        real_i.remove(max(share, key=share.get))
    reals = sorted([ev_lat[i] for i in real_i], key=lambda e: -abs(e.real))
    cplx = sorted(cplx, key=abs)
    if len(cplx) == 2 and len(reals) == 1:
        # the roll root and the yaw damper's washout coupled into a pair (a fast SCAS): the
        # roll mode is that pair, its time constant from the real part
        reals = [complex(cplx[1].real, 0.0), reals[0]]
    if not cplx or len(reals) < 2:
        raise LinearizationError(f"no Dutch roll with a roll and a spiral root: "
                                 f"{ev_lat.tolist()}")
    dr = _pair(cplx[0])
    lim = DUTCH_ROLL.get((aircraft_class, category), DUTCH_ROLL[("III", "C")])
    dr["level"] = _level([dr["zeta"] >= zz and (zw is None or dr["zeta"] * dr["omega_n_rad_s"]
                                                >= zw) and dr["omega_n_rad_s"] >= w
                          for zz, zw, w in lim])
    roll, spiral = _real(reals[0]), _real(reals[-1])
    tau = roll["time_constant_s"] or np.inf
    roll["level"] = _level([tau <= t for t in ROLL_TAU.get((aircraft_class, category),
                                                           ROLL_TAU[("III", "C")])])
    t2 = spiral["time_to_double_s"]
    spiral["level"] = _level([t2 is None or t2 >= t for t in SPIRAL_T2[category]])
    out.update(dutch_roll=dr, roll=roll, spiral=spiral)
    return out
