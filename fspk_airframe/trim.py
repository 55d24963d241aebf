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
import yaml

from fspk_core.data.aircraft import Constants
from fspk_core.contract.model import CommandError
from fspk_core.paths import CONFIG
from fspk_core.numerics.units import DEG, FT, G0, KT, NM

GROUND_START_KT = 30.0


def load_trim_gains(path=CONFIG / "trim.yaml") -> dict:
    doc = yaml.safe_load(open(path))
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

    RANGES = {"tas_kt": (0.0, 400.0), "gamma_deg": (-15.0, 15.0), "x0_nm": (-50.0, 50.0),
              "y0_m": (-5000.0, 5000.0), "h0_ft": (0.0, 40000.0), "flap_deg": (0.0, 80.0),
              "spoiler_deg": (0.0, 60.0)}

    @classmethod
    def from_request(cls, args: dict, where: str = "trim") -> "InitialValues":
        values = {}
        for key, (lo, hi) in cls.RANGES.items():
            v = args.get(key, 0.0 if key != "tas_kt" else None)
            if v is None:
                raise CommandError(f"{where}: tas_kt is required")
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise CommandError(f"{where}: {key} must be a finite number, got {v!r}")
            if not lo <= v <= hi:
                raise CommandError(f"{where}: {key} = {v:g} outside [{lo:g}, {hi:g}]")
            values[key] = float(v)
        fc = args.get("from_cockpit", False)
        if not isinstance(fc, (bool, np.bool_)):
            raise CommandError(f"{where}: from_cockpit must be true or false, got {fc!r}")
        values["from_cockpit"] = bool(fc)
        unknown = set(args) - set(cls.RANGES) - {"from_cockpit"}
        if unknown:
            raise CommandError(f"{where}: unknown key(s) {', '.join(sorted(unknown))}")
        return cls(**values)

    @property
    def on_ground(self) -> bool:
        return self.tas_kt < GROUND_START_KT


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
        self.initial = iv = ivs[0]
        self.initials = ivs

        def col(f):
            return np.array([f(x) for x in ivs], dtype=float)
        n = self.n
        self.v = col(lambda x: x.tas_kt * KT)
        self.gamma = np.zeros(n) if iv.on_ground else col(lambda x: x.gamma_deg * DEG)
        self.alpha = np.zeros(n) if iv.on_ground else np.full(n, 4.0 * DEG)
        self.throttle = np.zeros(n) if iv.on_ground else np.full(n, 50.0)
        self.elevator = np.zeros(n)
        self.stabilizer = np.zeros(n)
        self.x0 = col(lambda x: x.x0_nm * NM)
        self.y0 = col(lambda x: x.y0_m)
        self.z0 = np.full(n, -self.c["H:MIN"]) if iv.on_ground else col(lambda x: -x.h0_ft * FT)
        self.flap = col(lambda x: x.flap_deg * DEG)
        self.spoiler = col(lambda x: x.spoiler_deg * DEG)
        self.theta_ground = np.zeros(n)
        self.settled = np.zeros(n, dtype=int)
        self.residual = np.zeros((4, n))
        self.status = ["trimming"] * n

    @property
    def converged(self) -> np.ndarray:
        return self.settled >= self.g["settle_frames"]

    def state(self) -> dict:
        """The aircraft at the current trim point (wings level, heading along the runway)."""
        z = np.zeros(self.n)
        if self.initial.on_ground:
            u, w, theta = self.v.copy(), z.copy(), self.theta_ground.copy()
            v = z.copy()
        else:
            # TRIM:SET trims at the true airspeed V_TAS on the air path gamma (§4.9 (ii)):
            # the body velocity is the air-relative one plus the steady wind, wings level,
            # heading along the runway (psi = 0, so earth x, y, z -> body by theta alone)
            theta = self.gamma + self.alpha
            xw, yw, zw = self.steady_wind
            ct, st = np.cos(theta), np.sin(theta)
            u = self.v * np.cos(self.alpha) + xw * ct - zw * st
            v = z + yw
            w = self.v * np.sin(self.alpha) + xw * st + zw * ct
        return dict(u=u, v=v, w=w, p=z.copy(), q=z.copy(), r=z.copy(), phi=z.copy(),
                    theta=theta, psi=z.copy(), x_e=self.x0.copy(), y_e=self.y0.copy(),
                    z_e=self.z0.copy())

    def update(self, deriv: dict, air: dict, aero: dict, fixed_point: bool = False):
        """One feedback step from the derivatives the trim point gave in the frame before."""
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
        self.alpha = np.where(moving, np.clip(
            self.alpha + g["K_wO"] * (a_zw / G0) / np.maximum(self.v, 1.0), lo, hi), self.alpha)
        self.throttle = np.where(moving, np.clip(self.throttle - g["K_dT"] * a_xw / G0,
                                                 c["DT:MIN"], c["DT:MAX"]), self.throttle)
        step = np.where(moving, g["K_cm"] * cm_res * DEG, 0.0)
        if c["T:MODE"] == 1.0:
            self.stabilizer = np.clip(self.stabilizer + step, c["DH:MIN"], c["DH:MAX"])
        else:
            self.elevator = np.clip(self.elevator + step, c["DE:MIN"], c["DE:MAX"])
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
        return dict(converged=conv, on_ground=np.full(self.n, self.initial.on_ground),
                    status=self.status[0],
                    u0=self.state()["u"], w0=self.state()["w"],
                    theta0=self.state()["theta"], x0=self.x0, y0=self.y0, z0=self.z0,
                    throttle_pct=self.throttle, elevator=self.elevator,
                    stabilizer=self.stabilizer, flap=self.flap, spoiler=self.spoiler,
                    residual_u_dot=self.residual[0], residual_w_dot=self.residual[1],
                    residual_q_dot=self.residual[2], residual_gamma=self.residual[3])
