"""エンジン・モデル部 (report §7): tasks ENGINE (7.1.1-7.1.6) and EFORCE (7.2.1-7.2.2).

Engines are numbered 1..n_e from the left wing tip to the right; with an odd count the
middle engine counts half to each side. One engine may be failed at a time (the aero data
describe one engine out); failure cuts its fuel, its thrust level then decays along its own
tau_down, and K_EF = delta_T_m / delta_th_m (7.1.6) carries the transition to the aero model.
"""
from __future__ import annotations

import numpy as np
from fspk_core.numerics.limits import clamp

from fspk_core.data.aircraft import Constants, load_tables
from fspk_core.contract.model import CommandError, FrameInfo, SectionModel, ServiceSpec, switch
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.stacking import columns

MAX_ENGINES = 4
CJ_CAP_FACTOR = 2.0        # C_j is capped at this times CJBND (finite at q = 0)


def side_weights(n_e: int):
    """(left, right) share of each engine slot 0..3 for n_e engines."""
    left, right = np.zeros(MAX_ENGINES), np.zeros(MAX_ENGINES)
    for i in range(n_e):
        pos = i - (n_e - 1) / 2.0
        if pos < 0:
            left[i] = 1.0
        elif pos > 0:
            right[i] = 1.0
        else:
            left[i] = right[i] = 0.5
    return left, right


class EngineModel(SectionModel):
    name = "engine"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("cockpit", "cockpit/controls", 0),
              InputSpec("forces", "airframe/forces", 1))
    outputs = ("engine/outputs",)
    commands = ("engine_failure",)
    services = (ServiceSpec("engine/failure", "fspk_msgs/srv/EngineFailure", "engine_failure"),)
    state_attrs = ("level", "running", "failed")

    def __init__(self, constants: Constants, n: int = 1, tables=None):
        self.c = constants
        self.n = n
        self.n_e = int(constants["NENG"])
        t = tables or load_tables(constants.directory, "engine.json")
        t.require({"F_MAX": ("mach", "altitude"), "IDLE": ("mach",), "BLEED": ("flap",)})
        t.within("IDLE", 0.0, 1.0, "the idle thrust level (F:TIDL)")
        t.within("BLEED", 0.0, 1.0, "the bleed fraction k_B (F:BLEED)")
        self.f_max = t["F_MAX"]
        self.idle = t["IDLE"]                 # F:TIDL(M): delta_T at the throttle's stop
        self.bleed = t["BLEED"]               # F:BLEED(delta_f): k_B of (7.1.3), USB input
        self.level = np.zeros((n, MAX_ENGINES))           # delta_T_i, 0..1
        self.running = np.zeros((n, MAX_ENGINES), dtype=bool)
        self.running[:, :self.n_e] = True
        self.failed = np.zeros(n, dtype=int)               # m (1..n_e), 0 = none
        self.left, self.right = side_weights(self.n_e)
        self.slots = np.arange(MAX_ENGINES) < self.n_e

    def check_command(self, kind, args):
        super().check_command(kind, args)
        e = args.get("engine")
        if isinstance(e, bool) or not isinstance(e, int) or not 1 <= e <= self.n_e:
            raise CommandError(f"engine_failure: engine must be 1..{self.n_e}, got {e!r}")
        if switch("engine_failure: fail", args.get("fail", True)) and np.any(
                (self.failed != 0) & (self.failed != e)):
            raise CommandError("engine_failure: one engine out at a time (the aero data "
                               "describe one engine inoperative); relight the other first")

    def apply_command(self, kind, args):
        e = int(args["engine"])
        if args.get("fail", True):
            self.running[:, e - 1] = False
            self.failed[:] = e
        else:
            self.running[:, e - 1] = True
            self.failed[self.failed == e] = 0

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        c = self.c
        air, cockpit = inputs["air"], inputs["cockpit"]
        throttle = np.asarray(cockpit["throttle_engine_pct"], dtype=float).reshape(-1, 4) / 100.0
        throttle = np.where(self.slots, clamp(throttle, 0.0, 1.0), 0.0)
        # the lever's travel spans idle (F:TIDL) to full thrust; a failed engine has no fuel
        idle = np.asarray(self.idle(air["mach"]), dtype=float).reshape(-1, 1)
        throttle = np.where(self.slots, idle + (1.0 - idle) * throttle, 0.0)
        demand = np.where(self.running, throttle, 0.0)
        if frame.drive == 0:
            self.level = demand.copy()                       # DRIVE = 0: initial value
        else:                                                # (7.1.1)-(7.1.2), exact lag
            tau = np.where(demand > self.level, c["TE:UP"], c["TE:DN"])
            self.level = self.level + (1.0 - np.exp(-frame.dt / tau)) * (demand - self.level)
        h = -np.asarray(inputs["state"]["z_e"])
        k_b = self.bleed(np.asarray(cockpit["flap"], dtype=float))
        f_gmax = (1.0 - k_b) * self.f_max(air["mach"], h)                  # (7.1.3)
        f_gi = f_gmax[:, None] * self.level                                # (7.1.4)
        f_g = f_gi.sum(axis=1)                                             # (7.1.5)
        k_ef = np.ones(self.n)                                             # (7.1.6)
        has = self.failed > 0
        if has.any():
            m = np.maximum(self.failed - 1, 0)
            rows = np.arange(self.n)
            th_m = throttle[rows, m]
            ratio = np.where(th_m > 1e-6, self.level[rows, m] / np.maximum(th_m, 1e-6), 0.0)
            k_ef = np.where(has, clamp(ratio, 0.0, 1.0), 1.0)
        qs = np.asarray(air["qbar_s"], dtype=float)
        cap = CJ_CAP_FACTOR * c["CJBND"]

        def coef(force, area_share=1.0):       # C = F / (q S_share), finite at q = 0
            return np.where(force > cap * qs * area_share, cap,
                            force / np.maximum(qs * area_share, 1e-9))
        cj_i = columns([coef(f_gi[:, i]) for i in range(MAX_ENGINES)])
        cj = np.minimum(cj_i.sum(axis=1), cap)
        f_left, f_right = f_gi @ self.left, f_gi @ self.right
        cj_l, cj_r = coef(f_left, 0.5), coef(f_right, 0.5)        # per wing half
        failed_right = self.right[np.maximum(self.failed - 1, 0)] > 0
        cj_aeo = np.where(~has, cj, np.where(failed_right, cj_l, cj_r))
        # EFORCE (7.2.1)-(7.2.2) with X_A, Z_A of the frame before
        forces = inputs["forces"]
        x_t = np.zeros(self.n)
        z_t = np.zeros(self.n)
        if forces is not None:
            qs_min = f_g / c["CJBND"]
            k_t = np.where(qs_min > 0, qs / np.maximum(qs_min, 1e-9), 2.0)
            low = k_t <= 1.0
            x_t = np.where(low, (k_t - 1.0) * (forces["x_a"] - f_g), 0.0)
            z_t = np.where(low, (k_t - 1.0) * forces["z_a"], 0.0)
        return {"engine/outputs": dict(
            n_engines=self.n_e, k_ef=k_ef, failed_engine=self.failed.copy(), c_j=cj,
            c_j_engine=cj_i, c_j_aeo=cj_aeo, c_j_left=cj_l, c_j_right=cj_r, thrust=f_g,
            thrust_engine=f_gi, thrust_level=self.level.copy(), f_g_max=f_gmax,
            running=self.running & self.slots, x_t=x_t, z_t=z_t)}
