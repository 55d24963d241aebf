"""エンジン・モデル部 (report §7): tasks ENGINE (7.1.1-7.1.6) and EFORCE (7.2.1-7.2.2).

Engines are numbered 1..n_e from the left wing tip to the right; with an odd count the
middle engine counts half to each side. One engine may be failed at a time (the aero data
describe one engine out); failure cuts its fuel, its thrust level then decays along its own
tau_down, and K_EF = delta_T_m / delta_th_m (7.1.6) carries the transition to the aero model.
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.aircraft import Constants, load_tables
from fspk_core.contract.model import CommandError, FrameInfo, SectionModel, ServiceSpec, switch
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.compiled import floats
from fspk_core.numerics.packed_tables import pack

from . import kernel
from .kernel import MAX_ENGINES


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
        # the data as the kernel takes it (fspk_engine.kernel: its rows and tables by name)
        self._scalars = np.array([constants["TE:UP"], constants["TE:DN"], constants["CJBND"]],
                                 dtype=float)
        self._sides = np.array(side_weights(self.n_e))           # (left, right) by slot
        self._tables = pack([self.f_max, self.idle, self.bleed])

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
        """ENGINE and EFORCE (report §7) in one compiled call (fspk_engine.kernel)."""
        air, cockpit, forces = inputs["air"], inputs["cockpit"], inputs["forces"]
        n = self.n
        out = np.empty((kernel.OUT_ROWS, n))
        per_engine = np.empty((2, n, MAX_ENGINES))
        running = np.empty((n, MAX_ENGINES), dtype=bool)
        qs = floats(air["qbar_s"])
        has_forces = forces is not None
        x_a, z_a = ((floats(forces["x_a"]), floats(forces["z_a"])) if has_forces
                    else (qs, qs))                  # (no forces: not read)
        kernel.step(self._scalars, self._sides, *self._tables, self.n_e, frame.drive, frame.dt,
                    has_forces, floats(cockpit["throttle_engine_pct"]).reshape(-1, MAX_ENGINES),
                    floats(air["mach"]), floats(inputs["state"]["z_e"]),
                    floats(cockpit["flap"]), qs, x_a, z_a, self.level, self.running,
                    self.failed, out, per_engine, running)
        return {"engine/outputs": dict(
            n_engines=self.n_e, k_ef=out[kernel.K_EF], failed_engine=self.failed.copy(),
            c_j=out[kernel.C_J], c_j_engine=per_engine[kernel.C_J_ENGINE],
            c_j_aeo=out[kernel.C_J_AEO], c_j_left=out[kernel.C_J_LEFT],
            c_j_right=out[kernel.C_J_RIGHT], thrust=out[kernel.THRUST],
            thrust_engine=per_engine[kernel.THRUST_ENGINE], thrust_level=self.level.copy(),
            f_g_max=out[kernel.F_G_MAX], running=running, x_t=out[kernel.X_T],
            z_t=out[kernel.Z_T])}
