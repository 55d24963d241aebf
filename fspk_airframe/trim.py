"""TASK TRIM:SET (report §4.9): initial values and the trim through INIT frames.

The seven initial values (TAS, flight-path angle, x0, y0, h0, flap, spoiler) set the flight
condition. Below 30 kt the aircraft starts on the ground: U0 = TAS, everything else zero, the
CG at H:MIN. Otherwise each INIT frame moves U0, W0 (hence alpha and theta0 = gamma + alpha),
delta_th0 and delta_e0 (or delta_H0, T:MODE = 1) against the residual accelerations of the
frame before, with the gains of config/trim.yaml (Fig. 4.7 is not in the text; the law is in
docs/report-gaps.md). A trim that cannot converge says why in `status`. The trim point and
the feedback are compiled (`point`, `feedback`, `ground_feedback`: one member's, called by
the airframe's kernel); TrimSet holds the variables and names the statuses.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fspk_core.data.files import read_document
from fspk_core.data.aircraft import Constants, DataError
from fspk_core.contract.model import CommandError, number, switch, unknown_keys
from fspk_core.paths import CONFIG
from fspk_core.numerics.compiled import F2, FLOAT, INT, clamp, compiled, kernel, maximum
from fspk_core.numerics.units import DEG, FT, G0, KT, NM

from .tasks import STATE_KEYS

GROUND_START_KT = 30.0


def load_trim_gains(path=CONFIG / "trim.yaml") -> dict:
    doc = read_document(path, DataError)
    for key in ("K_wO", "K_dT", "K_cm", "tol_acc", "tol_qdot", "settle_frames"):
        if not isinstance(doc.get(key), (int, float)) or doc[key] <= 0:
            raise ValueError(f"{path}: {key}: must be a positive number")
    return doc


@dataclass(frozen=True)
class InitialValues:
    """The card inputs U:BR, P:BR, X:BR, Y:BR, H:BR, DF:BR, DS:BR (report units)."""
    tas_kt: float
    gamma_deg: float = 0.0
    x0_nm: float = 0.0
    y0_m: float = 0.0
    h0_ft: float = 0.0
    flap_deg: float = 0.0
    spoiler_deg: float = 0.0
    # §4.9 (i): the initial values from the card reader (the request) or the cockpit: with
    # this and MASTER = 1 the flap and spoiler are the cockpit's levers DF:CP, DS:CP
    from_cockpit: bool = False
    # not a card input of the report: the stabilizer set before the trim (a take-off trim
    # setting on the ground; held while TRIM:SET trims with the elevator, T:MODE 0; where
    # T:MODE 1 trims with the stabilizer, where it starts), within DH:MIN..DH:MAX
    stabilizer_deg: float = 0.0

    RANGES = {"tas_kt": (0.0, 400.0), "gamma_deg": (-15.0, 15.0), "x0_nm": (-50.0, 50.0),
              "y0_m": (-5000.0, 5000.0), "h0_ft": (0.0, 40000.0), "flap_deg": (0.0, 80.0),
              "spoiler_deg": (0.0, 60.0), "stabilizer_deg": (-15.0, 15.0)}

    @classmethod
    def from_request(cls, args: dict, where: str = "trim") -> "InitialValues":
        unknown = set(args) - set(cls.RANGES) - {"from_cockpit"}
        if unknown:          # first: a misspelt required key is named as what it is
            raise CommandError(f"{where}: "
                               f"{unknown_keys(unknown, [*cls.RANGES, 'from_cockpit'])}")
        values = {}
        for key, (lo, hi) in cls.RANGES.items():
            v = args.get(key, 0.0 if key != "tas_kt" else None)
            if v is None:
                raise CommandError(f"{where}: tas_kt is required")
            values[key] = number(f"{where}: {key}", v, lo, hi)
        values["from_cockpit"] = switch(f"{where}: from_cockpit", args.get("from_cockpit", False))
        return cls(**values)

    @property
    def on_ground(self) -> bool:
        return self.tas_kt < GROUND_START_KT


@dataclass(frozen=True)
class InitialState:
    """A full initial state instead of a trim request (`trim: false`, docs/scenarios.md): the
    body-axis velocity (u, v, w, or the airspeed with alpha and beta), body rates, Euler
    angles, position; the configuration and the levers held as given. The aircraft starts
    there at the first RUN frame, whatever it does next (a tumbling brick, a spin entry)."""
    u_m_s: float
    v_m_s: float = 0.0
    w_m_s: float = 0.0
    p_deg_s: float = 0.0
    q_deg_s: float = 0.0
    r_deg_s: float = 0.0
    phi_deg: float = 0.0
    theta_deg: float = 0.0
    psi_deg: float = 0.0
    x_m: float = 0.0
    y_m: float = 0.0
    h_m: float = 0.0
    flap_deg: float = 0.0
    spoiler_deg: float = 0.0
    throttle_pct: float = 0.0
    elevator_deg: float = 0.0
    stabilizer_deg: float = 0.0

    RANGES = {"u_m_s": (-300.0, 300.0), "v_m_s": (-300.0, 300.0), "w_m_s": (-300.0, 300.0),
              "p_deg_s": (-720.0, 720.0), "q_deg_s": (-720.0, 720.0),
              "r_deg_s": (-720.0, 720.0), "phi_deg": (-180.0, 180.0),
              "theta_deg": (-90.0, 90.0), "psi_deg": (-180.0, 180.0),
              "x_m": (-100000.0, 100000.0), "y_m": (-100000.0, 100000.0),
              "h_m": (0.0, 12000.0), "flap_deg": (0.0, 80.0), "spoiler_deg": (0.0, 60.0),
              "throttle_pct": (0.0, 100.0), "elevator_deg": (-30.0, 30.0),
              "stabilizer_deg": (-15.0, 15.0)}
    AIR = ("tas_kt", "alpha_deg", "beta_deg")       # the velocity's other form

    @classmethod
    def from_request(cls, args: dict, where: str = "initial") -> "InitialState":
        args = {k: v for k, v in args.items() if k != "trim"}
        unknown = set(args) - set(cls.RANGES) - set(cls.AIR)
        if unknown:
            raise CommandError(f"{where}: {unknown_keys(unknown, [*cls.RANGES, *cls.AIR])} for "
                               f"a state start (trim: false); one of: "
                               f"{', '.join([*cls.RANGES, *cls.AIR])}")
        body = {"u_m_s", "v_m_s", "w_m_s"} & set(args)
        air = set(cls.AIR) & set(args)
        if body and air:
            raise CommandError(f"{where}: the velocity as u_m_s, v_m_s, w_m_s or as tas_kt, "
                               f"alpha_deg, beta_deg, not both (got {', '.join(sorted(body | air))})")
        if not body and "tas_kt" not in args:
            raise CommandError(f"{where}: a state start needs its velocity: u_m_s (v_m_s, "
                               f"w_m_s) or tas_kt (alpha_deg, beta_deg)")
        values = {k: number(f"{where}: {k}", args[k], lo, hi)
                  for k, (lo, hi) in cls.RANGES.items() if k in args}
        if air:
            tas = number(f"{where}: tas_kt", args.get("tas_kt"), 0.0, 600.0) * KT
            a = number(f"{where}: alpha_deg", args.get("alpha_deg", 0.0), -180.0, 180.0) * DEG
            b = number(f"{where}: beta_deg", args.get("beta_deg", 0.0), -90.0, 90.0) * DEG
            values.update(u_m_s=tas * math.cos(a) * math.cos(b), v_m_s=tas * math.sin(b),
                          w_m_s=tas * math.sin(a) * math.cos(b))
        return cls(**values)

    on_ground = False

    def state(self) -> dict:
        """The state in SI: the airframe's STATE_KEYS."""
        return dict(u=self.u_m_s, v=self.v_m_s, w=self.w_m_s, p=self.p_deg_s * DEG,
                    q=self.q_deg_s * DEG, r=self.r_deg_s * DEG, phi=self.phi_deg * DEG,
                    theta=self.theta_deg * DEG, psi=self.psi_deg * DEG, x_e=self.x_m,
                    y_e=self.y_m, z_e=-self.h_m)


def initial_values(args: dict, where: str = "initial"):
    """A scenario's `initial:`: a trim request (InitialValues) or, with `trim: false`, a full
    state (InitialState); every key checked, the two forms not mixed."""
    if switch(f"{where}: trim", args.get("trim", True)):
        return InitialValues.from_request({k: v for k, v in args.items() if k != "trim"}, where)
    return InitialState.from_request(args, where)


# rows of TrimSet.rows: the trim variables, the frames in a row within the tolerances, the
# residuals (4), the requested flap and spoiler
(V, GAMMA, ALPHA, THROTTLE, ELEVATOR, STABILIZER, X0, Y0, Z0, FLAP, SPOILER, THETA_GROUND,
 SETTLED, RESIDUAL, REQ_FLAP, REQ_SPOILER) = (*range(13), 13, 17, 18)
ROWS = 19
# how a batch starts: trimmed in the air, trimmed on its gear, or from a given state
AIR, GROUND, GIVEN = 0, 1, 2
# how TRIM:SET takes the flap and spoiler: not at all (a given state), the cockpit's levers,
# the request less the autopilots' share
KEEP, LEVERS, REQUEST = 0, 1, 2
# the statuses `feedback` and `ground_feedback` give (UNCHANGED: a converged member's stays)
UNCHANGED, TRIMMING, CONVERGED, THRUST, DRAG, STALL, ALPHA_LIMIT, ON_GEAR = range(-1, 7)
STATUS = {TRIMMING: "trimming", CONVERGED: "converged",
          ALPHA_LIMIT: "below stall: alpha at its upper limit", ON_GEAR: "trimming on the gear"}
# the constants the compiled trim takes (`constants`)
(K_WO, K_DT, K_CM, K_ZG, K_THG, TOL_ACC, TOL_QDOT, FP_TOL_ACC, FP_TOL_QDOT, SETTLE, ALPHA_LO,
 ALPHA_HI, DT_MIN, DT_MAX, DE_MIN, DE_MAX, DH_MIN, DH_MAX, T_MODE, IY, MAC) = range(21)


def constants(c: Constants, gains: dict) -> np.ndarray:
    """The gains (config/trim.yaml) and the aircraft's limits as `feedback` reads them; a
    gain the file lacks is NaN (only a ground start reads K_zg, K_thg; only the fixed-point
    frame its tolerances), and so is a limit the aircraft lacks (an airframe flown from
    given forces, as NASA's check cases fly it, never trims)."""
    lo, hi = (x * DEG for x in gains.get("alpha_limits_deg", (-10.0, 30.0)))
    g = [gains.get(k, math.nan) for k in ("K_wO", "K_dT", "K_cm", "K_zg", "K_thg", "tol_acc",
                                          "tol_qdot", "fixed_point_tol_acc",
                                          "fixed_point_tol_qdot", "settle_frames")]
    return np.array(g + [lo, hi] + [c.get(k, math.nan) for k in AIRCRAFT_LIMITS], dtype=float)


# the aircraft's constants the feedback reads
AIRCRAFT_LIMITS = ("DT:MIN", "DT:MAX", "DE:MIN", "DE:MAX", "DH:MIN", "DH:MAX", "T:MODE", "IY",
                   "MAC")


def missing(c: Constants, gains: dict, kind: int, fixed_point: bool) -> list[str]:
    """What a trim of this kind (AIR, GROUND) reads and lacks: the aircraft's limits, the
    ground start's gains, the fixed-point frame's tolerances (config/trim.yaml)."""
    names = [f"{c.aircraft}'s {k}" for k in AIRCRAFT_LIMITS if c.get(k) is None]
    need = (("K_zg", "K_thg") if kind == GROUND else ()) + (
        ("fixed_point_tol_acc", "fixed_point_tol_qdot") if fixed_point else ())
    return names + [f"config/trim.yaml's {k}" for k in need
                    if not isinstance(gains.get(k), (int, float))]


class _Row:
    """A row of TrimSet.rows by name: reads as a view of it, assigns into it."""

    def __init__(self, row: int, count: int = 0):
        self.index = slice(row, row + count) if count else row

    def __get__(self, trim, owner=None):
        return self if trim is None else trim.rows[self.index]

    def __set__(self, trim, value):
        trim.rows[self.index] = value


class TrimSet:
    """Trim variables of a batch of aircraft (rows of `rows`, by name below); their
    INIT-frame update is the airframe kernel's (`feedback`, `ground_feedback`)."""
    v, gamma, alpha, throttle = _Row(V), _Row(GAMMA), _Row(ALPHA), _Row(THROTTLE)
    elevator, stabilizer = _Row(ELEVATOR), _Row(STABILIZER)
    flap, spoiler = _Row(FLAP), _Row(SPOILER)
    x0, y0, z0, theta_ground = _Row(X0), _Row(Y0), _Row(Z0), _Row(THETA_GROUND)
    settled, residual = _Row(SETTLED), _Row(RESIDUAL, 4)

    def __init__(self, c: Constants, initial: InitialValues, n: int, gains: dict):
        self.c, self.n, self.g = c, n, gains
        # the steady wind in earth axes (TASK WIND's G:NRTH, G:WEST, G:DOWN under GUST:Z):
        # the trim's V and gamma are air-relative, the state it sets is ground-relative
        self.steady_wind = (0.0, 0.0, 0.0)
        self.restart(initial)

    def restart(self, initial):
        """Start over from the initial values: one InitialValues for every aircraft, or a
        list of one per aircraft (all in the air, or all on the ground)."""
        ivs = list(initial) if isinstance(initial, (list, tuple)) else [initial] * self.n
        if len(ivs) != self.n:
            raise ValueError(f"{len(ivs)} initial values for {self.n} aircraft")
        if len({iv.on_ground for iv in ivs}) != 1:
            raise ValueError("a batch starts all in the air or all on the ground")
        if len({type(iv) for iv in ivs}) != 1:
            raise ValueError("a batch starts all from trim requests or all from states")
        self.initial = iv = ivs[0]
        self.initials = ivs
        self.given = None
        self.rows = np.zeros((ROWS, self.n))
        if isinstance(iv, InitialState):
            self._restart_given(ivs)
            return

        def col(f):
            return np.array([f(x) for x in ivs], dtype=float)
        n = self.n
        self.kind = GROUND if iv.on_ground else AIR
        self.v = col(lambda x: x.tas_kt * KT)
        self.gamma = np.zeros(n) if iv.on_ground else col(lambda x: x.gamma_deg * DEG)
        self.alpha = np.zeros(n) if iv.on_ground else np.full(n, 4.0 * DEG)
        self.throttle = np.zeros(n) if iv.on_ground else np.full(n, 50.0)
        self.stabilizer = col(lambda x: x.stabilizer_deg * DEG)
        lo, hi = self.c["DH:MIN"], self.c["DH:MAX"]
        if np.any((self.stabilizer < lo - 1e-9) | (self.stabilizer > hi + 1e-9)):
            raise CommandError(f"initial: stabilizer_deg {iv.stabilizer_deg:g} is outside the "
                               f"aircraft's DH:MIN..DH:MAX, {lo / DEG:g}..{hi / DEG:g} deg")
        self.x0 = col(lambda x: x.x0_nm * NM)
        self.y0 = col(lambda x: x.y0_m)
        self.z0 = np.full(n, -self.c["H:MIN"]) if iv.on_ground else col(lambda x: -x.h0_ft * FT)
        self.flap = self.rows[REQ_FLAP] = col(lambda x: x.flap_deg * DEG)
        self.spoiler = self.rows[REQ_SPOILER] = col(lambda x: x.spoiler_deg * DEG)
        self.status = ["trimming"] * n

    def _restart_given(self, ivs):
        """A state start: no trim; the levers and configuration as given (`given`: the
        state, the airframe's STATE_KEYS by row)."""
        def col(f):
            return np.array([f(x) for x in ivs], dtype=float)
        self.kind = GIVEN
        self.given = np.array([col(lambda x, k=k: x.state()[k]) for k in STATE_KEYS])
        u, v, w = self.given[:3]
        self.v = np.hypot(np.hypot(u, v), w)
        self.throttle = col(lambda x: x.throttle_pct)
        self.elevator = col(lambda x: x.elevator_deg * DEG)
        self.stabilizer = col(lambda x: x.stabilizer_deg * DEG)
        self.flap = col(lambda x: x.flap_deg * DEG)
        self.spoiler = col(lambda x: x.spoiler_deg * DEG)
        self.x0, self.y0, self.z0 = self.given[9:12]
        self.settled = self.g["settle_frames"]
        self.status = ["converged"] * self.n        # nothing to trim: the state is given

    @property
    def converged(self) -> np.ndarray:
        return self.settled >= self.g["settle_frames"]

    def state(self) -> dict:
        """The aircraft at the current trim point (wings level, heading along the runway or
        crabbed into a steady crosswind): the airframe's STATE_KEYS."""
        if self.given is not None:
            return dict(zip(STATE_KEYS, self.given.copy()))
        z = np.zeros(self.n)
        u, v, w, theta, psi = _point(self.rows, self.kind, *self.steady_wind)
        return dict(u=u, v=v, w=w, p=z.copy(), q=z.copy(), r=z.copy(), phi=z.copy(),
                    theta=theta, psi=psi, x_e=self.x0.copy(), y_e=self.y0.copy(),
                    z_e=self.z0.copy())

    def name(self, codes, alpha_max_deg):
        """The statuses of the feedback's codes (UNCHANGED: as they were); alpha_max_deg:
        the aero section's, member by member."""
        c = self.c
        for i, code in enumerate(codes.tolist()):
            if code == UNCHANGED:
                continue
            if code == THRUST:
                text = (f"beyond available thrust: {c['DT:MAX']:.0f} % throttle leaves "
                        f"{self.residual[3][i]:+.4f} g along the path")
            elif code == DRAG:
                text = (f"too little drag: idle thrust still accelerates "
                        f"{self.residual[3][i]:+.4f} g along the path")
            elif code == STALL:
                alpha_max = np.ravel(alpha_max_deg * DEG)
                alpha_max = float(alpha_max[min(i, alpha_max.size - 1)])
                text = (f"below stall: alpha {self.alpha[i] / DEG:.1f} deg reaches alpha_max "
                        f"{alpha_max / DEG:.1f} deg")
            else:
                text = STATUS[code]
            self.status[i] = text


@compiled
def point(t, i, kind, xw, yw, zw):
    """(u, v, w, theta, psi) of member i at its trim point (t: TrimSet.rows; xw, yw, zw: the
    steady wind, earth axes): a ground start at rest at its attitude on the gear, heading
    along the runway."""
    if kind == GROUND:
        return t[V, i], 0.0, 0.0, t[THETA_GROUND, i], 0.0
    # TRIM:SET trims at the true airspeed V_TAS on the air path gamma (§4.9 (ii)): the body
    # velocity is the air-relative one plus the steady wind, wings level. The report heads
    # along the runway (psi = 0); in a steady crosswind fspk heads into it by the crab angle
    # that keeps the ground track on the runway, sin psi = -Y_W / (V cos gamma)
    # (docs/report-gaps.md), so the run does not begin drifting off the centre line
    v, gamma, alpha = t[V, i], t[GAMMA, i], t[ALPHA, i]
    theta = gamma + alpha
    psi = math.asin(clamp(-yw / maximum(v * math.cos(gamma), 1.0), -0.5, 0.5)) + 0.0
    cps, sps = math.cos(psi), math.sin(psi)
    xh, yh = xw * cps + yw * sps, yw * cps - xw * sps      # the wind in heading axes
    ct, st = math.cos(theta), math.sin(theta)
    u = v * math.cos(alpha) + xh * ct - zw * st
    w = v * math.sin(alpha) + xh * st + zw * ct
    return u, 0.0 + yh, w, theta, 0.0 + psi


@kernel(F2, INT, FLOAT, FLOAT, FLOAT, F2)
def _points(t, kind, xw, yw, zw, out):
    for i in range(t.shape[1]):
        values = point(t, i, kind, xw, yw, zw)
        for k in range(5):
            out[k, i] = values[k]


def _point(t, kind, xw, yw, zw):
    """`point` of every member: (u, v, w, theta, psi) by row."""
    out = np.empty((5, t.shape[1]))
    _points(t, kind, float(xw), float(yw), float(zw), out)
    return out


@compiled
def _settle(t, i, ok):
    """The frames in a row within the tolerances: one more, or none."""
    t[SETTLED, i] = t[SETTLED, i] + 1.0 if ok else 0.0


@compiled
def feedback(t, i, g, ud, wd, qd, qbar_s, fixed_point, alpha_max):
    """One feedback step of member i in the air from the derivatives its trim point gave
    in the frame before (t: TrimSet.rows, updated; g: `constants`; qbar_s: that frame's;
    alpha_max: the aero section's [rad]); its status code."""
    # a converged aircraft stays put: its trim (and so its flight) does not depend on how
    # many INIT frames the others, or the clock, took
    moving = not t[SETTLED, i] >= g[SETTLE]
    alpha = t[ALPHA, i]
    ca, sa = math.cos(alpha), math.sin(alpha)
    a_xw = ud * ca + wd * sa
    a_zw = -ud * sa + wd * ca
    cm_res = qd * g[IY] / maximum(qbar_s * g[MAC], 1.0)
    t[RESIDUAL, i], t[RESIDUAL + 1, i], t[RESIDUAL + 2, i] = ud, wd, qd
    t[RESIDUAL + 3, i] = a_xw / G0
    step = 0.0
    if moving:
        t[ALPHA, i] = clamp(alpha + g[K_WO] * (a_zw / G0) / maximum(t[V, i], 1.0),
                            g[ALPHA_LO], g[ALPHA_HI])
        t[THROTTLE, i] = clamp(t[THROTTLE, i] - g[K_DT] * a_xw / G0, g[DT_MIN], g[DT_MAX])
        step = g[K_CM] * cm_res * DEG
    if g[T_MODE] == 1.0:
        t[STABILIZER, i] = clamp(t[STABILIZER, i] + step, g[DH_MIN], g[DH_MAX])
    else:
        t[ELEVATOR, i] = clamp(t[ELEVATOR, i] + step, g[DE_MIN], g[DE_MAX])
    tol_acc = g[FP_TOL_ACC] if fixed_point else g[TOL_ACC]
    tol_qdot = g[FP_TOL_QDOT] if fixed_point else g[TOL_QDOT]
    ok = abs(a_xw) < tol_acc and abs(a_zw) < tol_acc and abs(qd) < tol_qdot
    if not moving:
        return UNCHANGED
    _settle(t, i, ok)
    if ok:
        return CONVERGED if t[SETTLED, i] >= g[SETTLE] else TRIMMING
    if t[THROTTLE, i] >= g[DT_MAX] and a_xw < 0:
        return THRUST
    if t[THROTTLE, i] <= g[DT_MIN] and a_xw > 0:
        return DRAG
    if t[ALPHA, i] >= alpha_max:
        return STALL
    return ALPHA_LIMIT if t[ALPHA, i] >= g[ALPHA_HI] else TRIMMING


@compiled
def ground_feedback(t, i, g, ud, wd, qd, fixed_point):
    """A ground start in equilibrium on its gear (config/trim.yaml: K_zg, K_thg): the CG
    height and the attitude of member i move against the vertical and pitching
    accelerations the gear loads of the frame before leave; its status code."""
    moving = not t[SETTLED, i] >= g[SETTLE]
    t[RESIDUAL, i], t[RESIDUAL + 1, i], t[RESIDUAL + 2, i] = ud, wd, qd
    t[RESIDUAL + 3, i] = 0.0
    if moving:
        t[Z0, i] = t[Z0, i] + g[K_ZG] * wd
        t[THETA_GROUND, i] = t[THETA_GROUND, i] + g[K_THG] * qd
    tol_acc = g[FP_TOL_ACC] if fixed_point else g[TOL_ACC]
    tol_qdot = g[FP_TOL_QDOT] if fixed_point else g[TOL_QDOT]
    if moving:
        _settle(t, i, abs(wd) < tol_acc and abs(qd) < tol_qdot)
    return CONVERGED if t[SETTLED, i] >= g[SETTLE] else ON_GEAR
