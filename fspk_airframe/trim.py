"""TASK TRIM:SET (report §4.9): initial values and the trim through INIT frames.

The seven initial values (TAS, flight-path angle, x0, y0, h0, flap, spoiler) set the flight
condition. Below 30 kt the aircraft starts on the ground: U0 = TAS, everything else zero, the
CG at H:MIN. Otherwise each INIT frame moves U0, W0 (hence alpha and theta0 = gamma + alpha),
delta_th0 and delta_e0 (or delta_H0, T:MODE = 1) against the residual accelerations of the
frame before, with the gains of config/trim.yaml (Fig. 4.7 is not in the text; the law is in
docs/report-gaps.md). A trim that cannot converge says why in `status`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fspk_core.data.files import read_document
from fspk_core.data.aircraft import Constants, DataError
from fspk_core.contract.model import CommandError, number, switch, unknown_keys
from fspk_core.paths import CONFIG
from fspk_core.numerics.units import DEG, FT, G0, KT, NM
from fspk_core.numerics.limits import clamp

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


class TrimSet:
    """Trim variables of a batch of aircraft and their INIT-frame update."""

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
        if isinstance(iv, InitialState):
            self._restart_given(ivs)
            return

        def col(f):
            return np.array([f(x) for x in ivs], dtype=float)
        n = self.n
        self.v = col(lambda x: x.tas_kt * KT)
        self.gamma = np.zeros(n) if iv.on_ground else col(lambda x: x.gamma_deg * DEG)
        self.alpha = np.zeros(n) if iv.on_ground else np.full(n, 4.0 * DEG)
        self.throttle = np.zeros(n) if iv.on_ground else np.full(n, 50.0)
        self.elevator = np.zeros(n)
        self.stabilizer = col(lambda x: x.stabilizer_deg * DEG)
        lo, hi = self.c["DH:MIN"], self.c["DH:MAX"]
        if np.any((self.stabilizer < lo - 1e-9) | (self.stabilizer > hi + 1e-9)):
            raise CommandError(f"initial: stabilizer_deg {iv.stabilizer_deg:g} is outside the "
                               f"aircraft's DH:MIN..DH:MAX, {lo / DEG:g}..{hi / DEG:g} deg")
        self.x0 = col(lambda x: x.x0_nm * NM)
        self.y0 = col(lambda x: x.y0_m)
        self.z0 = np.full(n, -self.c["H:MIN"]) if iv.on_ground else col(lambda x: -x.h0_ft * FT)
        self.flap = col(lambda x: x.flap_deg * DEG)
        self.spoiler = col(lambda x: x.spoiler_deg * DEG)
        self.theta_ground = np.zeros(n)
        self.settled = np.zeros(n, dtype=int)
        self.residual = np.zeros((4, n))
        self.status = ["trimming"] * n

    def _restart_given(self, ivs):
        """A state start: no trim; the levers and configuration as given."""
        n = self.n

        def col(f):
            return np.array([f(x) for x in ivs], dtype=float)
        self.given = {k: col(lambda x, k=k: x.state()[k]) for k in ivs[0].state()}
        self.v = np.hypot(np.hypot(self.given["u"], self.given["v"]), self.given["w"])
        self.gamma, self.alpha = np.zeros(n), np.zeros(n)
        self.throttle = col(lambda x: x.throttle_pct)
        self.elevator = col(lambda x: x.elevator_deg * DEG)
        self.stabilizer = col(lambda x: x.stabilizer_deg * DEG)
        self.flap = col(lambda x: x.flap_deg * DEG)
        self.spoiler = col(lambda x: x.spoiler_deg * DEG)
        self.x0, self.y0, self.z0 = self.given["x_e"], self.given["y_e"], self.given["z_e"]
        self.theta_ground = np.zeros(n)
        self.settled = np.full(n, self.g["settle_frames"])
        self.residual = np.zeros((4, n))
        self.status = ["converged"] * n         # nothing to trim: the state is given

    @property
    def converged(self) -> np.ndarray:
        return self.settled >= self.g["settle_frames"]

    def state(self) -> dict:
        """The aircraft at the current trim point (wings level, heading along the runway or
        crabbed into a steady crosswind)."""
        z = np.zeros(self.n)
        if self.given is not None:
            return {k: v.copy() for k, v in self.given.items()}
        if self.initial.on_ground:
            u, w, theta = self.v.copy(), z.copy(), self.theta_ground.copy()
            v, psi = z.copy(), z.copy()
        else:
            # TRIM:SET trims at the true airspeed V_TAS on the air path gamma (§4.9 (ii)):
            # the body velocity is the air-relative one plus the steady wind, wings level.
            # The report heads along the runway (psi = 0); in a steady crosswind fspk heads
            # into it by the crab angle that keeps the ground track on the runway,
            # sin psi = -Y_W / (V cos gamma) (docs/report-gaps.md), so the run does not
            # begin drifting off the centre line
            theta = self.gamma + self.alpha
            xw, yw, zw = self.steady_wind
            psi = np.arcsin(clamp(-yw / np.maximum(self.v * np.cos(self.gamma), 1.0),
                                  -0.5, 0.5)) + 0.0
            cps, sps = np.cos(psi), np.sin(psi)
            xh, yh = xw * cps + yw * sps, yw * cps - xw * sps      # the wind in heading axes
            ct, st = np.cos(theta), np.sin(theta)
            u = self.v * np.cos(self.alpha) + xh * ct - zw * st
            v = z + yh
            w = self.v * np.sin(self.alpha) + xh * st + zw * ct
        return dict(u=u, v=v, w=w, p=z.copy(), q=z.copy(), r=z.copy(), phi=z.copy(),
                    theta=theta, psi=z + psi, x_e=self.x0.copy(), y_e=self.y0.copy(),
                    z_e=self.z0.copy())

    def update(self, deriv: dict, air: dict, aero: dict, fixed_point: bool = False):
        """One feedback step from the derivatives the trim point gave in the frame before."""
        if self.given is not None:
            return
        if self.initial.on_ground:
            self._ground_update(deriv, fixed_point)
            return
        g, c = self.g, self.c
        # a converged aircraft stays put: its trim (and so its flight) does not depend on how
        # many INIT frames the others, or the clock, took
        moving = ~self.converged
        ca, sa = np.cos(self.alpha), np.sin(self.alpha)
        a_xw = deriv["u_dot"] * ca + deriv["w_dot"] * sa
        a_zw = -deriv["u_dot"] * sa + deriv["w_dot"] * ca
        qd = deriv["q_dot"]
        cm_res = qd * c["IY"] / np.maximum(air["qbar_s"] * c["MAC"], 1.0)
        self.residual = np.stack([deriv["u_dot"], deriv["w_dot"], qd, a_xw / G0])
        lo, hi = (x * DEG for x in g.get("alpha_limits_deg", (-10.0, 30.0)))
        self.alpha = np.where(moving, clamp(
            self.alpha + g["K_wO"] * (a_zw / G0) / np.maximum(self.v, 1.0), lo, hi), self.alpha)
        self.throttle = np.where(moving, clamp(self.throttle - g["K_dT"] * a_xw / G0,
                                               c["DT:MIN"], c["DT:MAX"]), self.throttle)
        step = np.where(moving, g["K_cm"] * cm_res * DEG, 0.0)
        if c["T:MODE"] == 1.0:
            self.stabilizer = clamp(self.stabilizer + step, c["DH:MIN"], c["DH:MAX"])
        else:
            self.elevator = clamp(self.elevator + step, c["DE:MIN"], c["DE:MAX"])
        tol_acc = g["fixed_point_tol_acc"] if fixed_point else g["tol_acc"]
        tol_qdot = g["fixed_point_tol_qdot"] if fixed_point else g["tol_qdot"]
        ok = (np.abs(a_xw) < tol_acc) & (np.abs(a_zw) < tol_acc) & (np.abs(qd) < tol_qdot)
        self.settled = np.where(moving, np.where(ok, self.settled + 1, 0), self.settled)
        alpha_max = aero["alpha_max_deg"] * DEG
        for i in range(self.n):
            if not moving[i]:
                continue
            if ok[i]:
                self.status[i] = "converged" if self.converged[i] else "trimming"
            elif self.throttle[i] >= c["DT:MAX"] and a_xw[i] < 0:
                self.status[i] = (f"beyond available thrust: {c['DT:MAX']:.0f} % throttle "
                                  f"leaves {a_xw[i] / G0:+.4f} g along the path")
            elif self.throttle[i] <= c["DT:MIN"] and a_xw[i] > 0:
                self.status[i] = (f"too little drag: idle thrust still accelerates "
                                  f"{a_xw[i] / G0:+.4f} g along the path")
            elif self.alpha[i] >= np.ravel(alpha_max)[min(i, np.size(alpha_max) - 1)]:
                self.status[i] = (f"below stall: alpha {self.alpha[i] / DEG:.1f} deg reaches "
                                  f"alpha_max {float(np.ravel(alpha_max)[0]) / DEG:.1f} deg")
            elif self.alpha[i] >= hi:
                self.status[i] = "below stall: alpha at its upper limit"
            else:
                self.status[i] = "trimming"

    def configuration(self, cockpit, autopilot_flap, autopilot_spoiler, master: bool):
        """DF:TRM, DS:TRM from TRIM:SET's inputs (Table 3.1): the cockpit's levers DF:CP,
        DS:CP when the initial values come from the cockpit (`from_cockpit`, MASTER = 1);
        otherwise the request less what the engaged SCAS and DCS command on the flap and the
        spoiler (DFSCAS + DFDCS, DSSCAS + DSDCS: CONNECTOR sums them in, so the surfaces are
        at the requested configuration)."""
        if self.given is not None:
            return
        if self.initial.from_cockpit and master and cockpit is not None:
            self.flap = np.broadcast_to(np.asarray(cockpit["flap_cp_deg"], dtype=float) * DEG,
                                        (self.n,)).copy()
            self.spoiler = np.broadcast_to(np.asarray(cockpit["speedbrake_cp_deg"], dtype=float)
                                           * DEG, (self.n,)).copy()
            return
        req_flap = np.array([iv.flap_deg * DEG for iv in self.initials])
        req_spoiler = np.array([iv.spoiler_deg * DEG for iv in self.initials])
        self.flap = req_flap - autopilot_flap
        self.spoiler = req_spoiler - autopilot_spoiler

    def _ground_update(self, deriv: dict, fixed_point: bool):
        """A ground start in equilibrium on its gear (config/trim.yaml: K_zg, K_thg): the
        CG height and the attitude move against the vertical and pitching accelerations the
        gear loads of the frame before leave."""
        g = self.g
        moving = ~self.converged
        wd, qd = deriv["w_dot"], deriv["q_dot"]
        self.residual = np.stack([deriv["u_dot"], wd, qd, np.zeros(self.n)])
        self.z0 = np.where(moving, self.z0 + g["K_zg"] * wd, self.z0)
        self.theta_ground = np.where(moving, self.theta_ground + g["K_thg"] * qd,
                                     self.theta_ground)
        tol_acc = g["fixed_point_tol_acc"] if fixed_point else g["tol_acc"]
        tol_qdot = g["fixed_point_tol_qdot"] if fixed_point else g["tol_qdot"]
        ok = (np.abs(wd) < tol_acc) & (np.abs(qd) < tol_qdot)
        self.settled = np.where(moving, np.where(ok, self.settled + 1, 0), self.settled)
        self.status = ["converged" if c else "trimming on the gear" for c in self.converged]

    def values(self) -> dict:
        conv = self.converged
        point = self.state()
        return dict(converged=conv, on_ground=np.full(self.n, self.initial.on_ground),
                    status=self.status[0],
                    u0=point["u"], w0=point["w"],
                    theta0=point["theta"], x0=self.x0, y0=self.y0, z0=self.z0,
                    throttle_pct=self.throttle, elevator=self.elevator,
                    stabilizer=self.stabilizer, flap=self.flap, spoiler=self.spoiler,
                    residual_u_dot=self.residual[0], residual_w_dot=self.residual[1],
                    residual_q_dot=self.residual[2], residual_gamma=self.residual[3])
