"""空力モデル部 (report §6): the component build-up of Table 6.1.

Order of work in a frame: WINGBODY (6.3), AERO:DYN (6.4), GROUND (6.9) and the downwash sum
(6.1.5), then HTAIL (6.5) with the downwash that left the wing Delta T_H ago, VTAIL (6.6) with
the sidewash of Delta T_V ago, SPOILER (6.7), AILERON (6.8), and the sums with the CG
corrections AERO:LNG (6.1.1-6.1.4) and AERO:LTD (6.2.1-6.2.5). Tables take SI arguments and
return SI (fspk_core.data.aircraft.UnitTable); the report's tables are in degrees.
"""
from __future__ import annotations

from operator import itemgetter

import numpy as np

from fspk_core.data.aircraft import Constants, load_tables
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.packed_tables import pack

from . import kernel
from .delay import DelayLine

COEFS = ("c_l", "c_d", "c_m", "c_y", "c_roll", "c_n")

REQUIRED = {
    **{k: ("flap", "cj", "alpha") for k in ("CL_WB", "CD_WB", "CM_WB", "EPS_WB", "CYP", "CRP",
                                             "CNP", "CYR", "CRR", "CNR", "QH_RATIO")},
    **{k: ("flap", "cj", "alpha", "beta") for k in ("CY_WB", "CR_WB", "CN_WB")},
    **{k: ("flap", "cj_aeo", "alpha") for k in ("CL_WB_OEI", "CD_WB_OEI", "CM_WB_OEI",
                                                 "QV_RATIO")},
    **{k: ("flap", "cj_aeo", "alpha", "beta") for k in ("CY_WB_OEI", "CR_WB_OEI",
                                                         "CN_WB_OEI")},
    **{k: ("flap", "cj_aeo") for k in ("SIGMA_BETA", "DSIGMA_J", "DSIGMA_J_OEI", "ALPHA_MAX",
                                        "ALPHA_MAX_OEI")},
    **{k: ("mach",) for k in ("DK_CL_M", "D_CL_M", "D_CD_M", "DK_CM_M", "D_CM_M", "DK_CY_M",
                              "DK_CR_M", "DK_CN_M", "CLQ", "CLAD", "CMQ", "CMAD",
                              "DK_CYP_M", "DK_CRP_M", "DK_CNP_M", "DK_CYR_M", "DK_CRR_M",
                              "DK_CNR_M", "DK_CLELV_M", "DK_CLH_M", "DK_CNRUD_M",
                              "DK_CL_SP_M", "DK_CD_SP_M", "DK_CM_SP_M", "DK_CY_SP_M",
                              "DK_CR_SP_M", "DK_CN_SP_M", "DK_CYAIL_M", "DK_CRAIL_M",
                              "DK_CNAIL_M")},
    "CLT": ("elevator", "alpha_h"), "CD0_T": ("elevator",), "KIND_T": ("elevator",),
    "ZVC": ("flap", "beta"), "CNV": ("rudder", "alpha_v"), "CD0_V": ("rudder",),
    "KIND_V": ("rudder",),
    **{k: ("flap", "cj_side", "alpha", "spoiler") for k in ("CL_SP", "CD_SP", "CM_SP", "CY_SP",
                                                             "CR_SP", "CN_SP")},
    **{k: ("cj_aeo", "alpha", "aileron") for k in ("CD_AIL", "CY_AIL", "CR_AIL", "CN_AIL")},
    **{k: ("hbar", "cj", "alpha") for k in ("CL_GE", "CD_GE", "CM_GE", "EPS_GE")},
}
MAX_TAIL_DELAY_S = 3.0
# the inputs' float fields as the kernel's tuples (float64 (n,) arrays, as every runtime
# gives a message's fields: a call with another type is a TypeError naming it)
AIR, ENGINE, COCKPIT = (itemgetter(*names) for names in (
    kernel.AIR_FIELDS, kernel.ENGINE_FIELDS, kernel.COCKPIT_FIELDS))


class AeroModel(SectionModel):
    name = "aero"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("engine", "engine/outputs", 0),
              InputSpec("cockpit", "cockpit/controls", 0),
              InputSpec("flags", "cockpit/flags", 0),
              InputSpec("user", "aero/user_terms", 0, optional=True, untrusted=True))
    outputs = ("aero/coefficients",)
    state_attrs = ("eps_line", "sigma_line")      # the downwash and sidewash delay lines

    def __init__(self, constants: Constants, n: int = 1, tables=None):
        self.c = constants
        self.n = n
        self.t = tables or load_tables(constants.directory, "aero.json")
        self.t.require(REQUIRED)
        self.eps_line = None
        self.sigma_line = None
        self.delta_alpha_h = 0.0       # DALPT, Delta alpha_H (data: none for qstol)
        self.delta_beta_v = 0.0        # DBETV
        self._pack()

    def _pack(self):
        """The data as the kernel takes it (fspk_aero.kernel: its constants and tables by
        name)."""
        c = self.c
        values = {**{k: c[k] for k in kernel.CONSTANTS[:kernel.OMEGA_H]},
                  "OMEGA_H": np.arctan2(c["ZH"], c["XH"]),                # (6.5.4)
                  "OMEGA_V": np.arctan2(c["ZV"], c["XV"]),                # (6.6.3)
                  "HRZ": 1.0 if c["J:HRZ"] == 1 else 0.0, "VRT": 1.0 if c["J:VRT"] == 1 else 0.0}
        self._constants = np.array([values[k] for k in kernel.CONSTANTS], dtype=float)
        self._tables = pack([self.t[name] for name in kernel.TABLE_NAMES])

    # ---- tasks ----------------------------------------------------------------------
    def prime_downwash_rate(self, rate):
        """The tail's delayed downwash (6.5.5) as if epsilon had been changing at `rate`
        [rad/s] per aircraft: the delay line's past values moved along that ramp (the linear
        model's alpha-dot column, fspk_core/commands/linear.py; INIT frames hold it steady)."""
        self.eps_line.as_if_changing(rate)

    # ---- the frame ------------------------------------------------------------------
    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        """WINGBODY, AERO:DYN, GROUND, HTAIL, VTAIL, SPOILER, AILERON and the sums (Table
        6.1) in one compiled call (fspk_aero.kernel); the delay lines started or pushed
        here, their rows written there."""
        air, eng = inputs["air"], inputs["engine"]
        n = np.shape(air["tas"])[0]
        fill, push = self._carry_to_tails(frame, n)
        eps, sigma = self.eps_line, self.sigma_line
        out = np.empty((len(kernel.OUT_FIELDS), n))
        parts = np.empty((len(kernel.PART_FIELDS), n, 6))
        kernel.step(self._constants, self._tables, AIR(air), ENGINE(eng),
                    _ints(eng["failed_engine"]), _ints(eng["n_engines"]),
                    COCKPIT(inputs["cockpit"]), inputs["state"]["h"],
                    _user_terms(inputs.get("user"), n), _ground_effect(inputs["flags"]),
                    float(self.delta_alpha_h), float(self.delta_beta_v),
                    (eps.buf, eps.head, eps.dt), (sigma.buf, sigma.head, sigma.dt), fill, push,
                    out, parts)
        values = dict(zip(kernel.OUT_FIELDS, out))
        values.update(zip(kernel.PART_FIELDS, parts))
        return {"aero/coefficients": values}

    def _carry_to_tails(self, frame, n):
        """The delay lines for this frame's downwash and sidewash at the wing (the tails
        read them as they were a flow's travel time ago): (fill, push) for the kernel, a
        line started at this frame's values (INIT, or none yet) or pushed one (RUN)."""
        if self.eps_line is None or frame.init:
            self.eps_line = DelayLine(frame.dt, MAX_TAIL_DELAY_S, n)
            self.sigma_line = DelayLine(frame.dt, MAX_TAIL_DELAY_S, n)
            return True, True
        if frame.drive:
            self.eps_line.advance()
            self.sigma_line.advance()
            return False, True
        return False, False


def _ints(values) -> np.ndarray:
    """An integer field as the kernel takes it (int64; the same array when it is)."""
    return np.ascontiguousarray(values, dtype=np.int64)


def _user_terms(user, n: int) -> np.ndarray:
    """The users' terms (aero/user_terms; None: not given) as the kernel's rows."""
    terms = np.zeros((len(kernel.USER_FIELDS), n))
    if user is not None:
        for row, name in zip(terms, kernel.USER_FIELDS):
            row[...] = user[name]
    return terms


def _ground_effect(flags) -> bool:
    """GRNSW (1 when the flags do not name it): the ground effect on. The flag's value as
    flag_values reads it (the first member's), without its dict of every flag."""
    if flags is None:
        return True
    try:
        k = list(flags["names"]).index("GRNSW")
    except ValueError:
        return True
    return int(np.ravel(flags["values"])[k]) == 1
