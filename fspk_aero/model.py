"""空力モデル部 (report §6): the component build-up of Table 6.1.

Order of work in a frame: WINGBODY (6.3), AERO:DYN (6.4), GROUND (6.9) and the downwash sum
(6.1.5), then HTAIL (6.5) with the downwash that left the wing Delta T_H ago, VTAIL (6.6) with
the sidewash of Delta T_V ago, SPOILER (6.7), AILERON (6.8), and the sums with the CG
corrections AERO:LNG (6.1.1-6.1.4) and AERO:LTD (6.2.1-6.2.5). Tables take SI arguments and
return SI (fspk_core.data.aircraft.UnitTable); the report's tables are in degrees.
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.aircraft import Constants, load_tables
from fspk_core.contract.model import FrameInfo, SectionModel, flag_values
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import DEG
from fspk_core.numerics.limits import clamp
from fspk_core.numerics.stacking import columns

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
        # the tables each frame looks up at one point, by their axes (TableSet.group: the
        # cell found once for all; every value the bits of its own table)
        by_axes: dict[tuple, list] = {}
        for name, axes in REQUIRED.items():
            by_axes.setdefault(axes, []).append(name)
        self.at = {axes: self.t.group(*names) for axes, names in by_axes.items()}
        self.eps_line = None
        self.sigma_line = None
        c = constants
        self.omega_h = np.arctan2(c["ZH"], c["XH"])                      # (6.5.4)
        self.omega_v = np.arctan2(c["ZV"], c["XV"])                      # (6.6.3)
        self.delta_alpha_h = 0.0       # DALPT, Delta alpha_H (data: none for qstol)
        self.delta_beta_v = 0.0        # DBETV

    # ---- tasks ----------------------------------------------------------------------
    def prime_downwash_rate(self, rate):
        """The tail's delayed downwash (6.5.5) as if epsilon had been changing at `rate`
        [rad/s] per aircraft: the delay line's past values moved along that ramp (the linear
        model's alpha-dot column, fspk_core/commands/linear.py; INIT frames hold it steady)."""
        self.eps_line.as_if_changing(rate)

    def wingbody(self, a, a_oei, j, m, flap, cj_aeo, alpha, beta, beta_a, k_ef, failed_left):
        """TASK WINGBODY (6.3.1)-(6.3.17) with the engine-failure transition (6.3 (iii)).
        a, a_oei, j, m: the tables' values at (flap, C_J, alpha), (flap, C_J,AEO, alpha),
        (flap, C_J,AEO) and Mach."""
        aeo = [a["CL_WB"], a["CD_WB"], a["CM_WB"], a["CY_WB"], a["CR_WB"], a["CN_WB"]]
        amax_aeo = j["ALPHA_MAX"]
        dsig_aeo = j["DSIGMA_J"]
        w = 1.0 - k_ef
        if (w > 0).any():
            # right-engine-out data, mirrored for a left engine (beta -> -beta, lateral sign)
            sgn = np.where(failed_left, -1.0, 1.0)
            b = self.at[("flap", "cj_aeo", "alpha", "beta")](flap, cj_aeo, alpha, beta * sgn)
            oei = [a_oei["CL_WB_OEI"], a_oei["CD_WB_OEI"], a_oei["CM_WB_OEI"],
                   sgn * b["CY_WB_OEI"], sgn * b["CR_WB_OEI"], sgn * b["CN_WB_OEI"]]
            coef = [x + w * (o - x) for x, o in zip(aeo, oei)]
            amax = amax_aeo + w * (j["ALPHA_MAX_OEI"] - amax_aeo)
            dsig = dsig_aeo + w * (sgn * j["DSIGMA_J_OEI"] - dsig_aeo)
        else:
            coef, amax, dsig = aeo, amax_aeo, dsig_aeo
        # Mach corrections, flaps up only (6.3.7)-(6.3.12); faded out by the 2nd flap setting
        up = self._flaps_up(flap)
        cl, cd, cm, cy, cr, cn = coef
        cl = (1 + up * m["DK_CL_M"]) * cl + up * m["D_CL_M"]                   # (6.3.7)
        cd = cd + up * m["D_CD_M"]                                              # (6.3.8)
        cm = cm + up * (m["DK_CM_M"] * alpha / DEG + m["D_CM_M"])               # (6.3.9)
        cy = (1 + up * m["DK_CY_M"]) * cy                                       # (6.3.10)
        cr = (1 + up * m["DK_CR_M"]) * cr                                       # (6.3.11)
        cn = (1 + up * m["DK_CN_M"]) * cn                                       # (6.3.12)
        eps = a["EPS_WB"]                                                       # (6.3.13)
        sigma = j["SIGMA_BETA"] * beta_a + dsig                                 # (6.3.14)-(6.3.16)
        return [cl, cd, cm, cy, cr, cn], eps, sigma, amax                       # (6.3.17)

    def _flaps_up(self, flap):
        return clamp(1.0 - flap / self.c["USB20"], 0.0, 1.0)

    def dynamic(self, a, m, flap, air):
        """TASK AERO:DYN (6.4.1)-(6.4.21). a, m: the tables at (flap, C_J, alpha), Mach."""
        up = self._flaps_up(flap)
        clq, clad = m["CLQ"], m["CLAD"]                                         # (6.4.1)-(6.4.2)
        cmq, cmad = m["CMQ"], m["CMAD"]                                         # (6.4.3)-(6.4.4)
        lat = {}
        for name in ("CYP", "CRP", "CNP", "CYR", "CRR", "CNR"):                  # (6.4.5)-(6.4.16)
            lat[name] = (1 + up * m[f"DK_{name}_M"]) * a[name]
        ph, qh, rh, ah = air["p_hat"], air["q_hat"], air["r_hat"], air["alpha_hat"]
        return [clq * qh + clad * ah,                                           # (6.4.17)
                np.zeros_like(qh),
                cmq * qh + cmad * ah,                                           # (6.4.18)
                lat["CYP"] * ph + lat["CYR"] * rh,                              # (6.4.19)
                lat["CRP"] * ph + lat["CRR"] * rh,                              # (6.4.20)
                lat["CNP"] * ph + lat["CNR"] * rh]                              # (6.4.21)

    def ground(self, h, cj, alpha, on):
        """TASK GROUND (6.9.1)-(6.9.5), switched by GRNSW."""
        c = self.c
        hbar = (h + c["ZWING"] - c["ZCG"]) / c["MAC"]                            # (6.9.5)
        hbar = np.maximum(hbar, 0.0)
        g = self.at[("hbar", "cj", "alpha")](hbar, cj, alpha)
        out = [g["CL_GE"], g["CD_GE"], g["CM_GE"]]                               # (6.9.1)-(6.9.3)
        eps = g["EPS_GE"]                                                        # (6.9.4)
        if not on:
            out = [np.zeros_like(x) for x in out]
            eps = np.zeros_like(eps)
        return out, eps

    def htail(self, a, m, alpha_a, eps_h, air, elevator, stabilizer, on):
        """TASK HTAIL (6.5.1)-(6.5.14). eps_h: the downwash at the tail (delayed); a, m: the
        tables at (flap, C_J, alpha), Mach."""
        c, t = self.c, self.t
        x_ha = c["XH"] * np.cos(self.omega_h - alpha_a) / np.cos(self.omega_h)     # (6.5.2)
        z_ha = c["XH"] * np.sin(self.omega_h - alpha_a) / np.cos(self.omega_h)     # (6.5.3)
        v = np.maximum(air["tas"], 1.0)
        alpha_h = (stabilizer + alpha_a - eps_h + np.arctan(x_ha * air["q_a"] / v)
                   + self.delta_alpha_h)                                           # (6.5.1)
        clt0 = t["CLT"](np.zeros_like(elevator), alpha_h)
        clt_de = t["CLT"](elevator, alpha_h)                                       # (6.5.6)
        clt = ((1 + m["DK_CLELV_M"]) * (clt_de - clt0)
               + (1 + m["DK_CLH_M"]) * clt0)                                       # (6.5.10)
        e = self.at[("elevator",)](elevator)
        cdt = e["CD0_T"] + e["KIND_T"] * clt * clt                                 # (6.5.7)-(6.5.9)
        qh = a["QH_RATIO"]                                                         # (6.5.14)
        k = qh * c["SH"] / c["S"] * (1.0 if on else 0.0)
        ce, se = np.cos(eps_h), np.sin(eps_h)
        d_cl = (clt * ce - cdt * se) * k                                           # (6.5.11)
        d_cd = (cdt * ce + clt * se) * k                                           # (6.5.12)
        d_cm = (d_cd * z_ha - d_cl * x_ha) / c["MAC"]                              # (6.5.13)
        return [d_cl, d_cd, d_cm], qh, alpha_h, x_ha

    def vtail(self, a_oei, m, flap, beta, beta_a, sigma_v, air, rudder, on):
        """TASK VTAIL (6.6.1)-(6.6.18). sigma_v: the sidewash at the fin (delayed); a_oei, m:
        the tables at (flap, C_J,AEO, alpha), Mach."""
        c, t = self.c, self.t
        x_va = c["XV"] * np.cos(self.omega_v - air["alpha_body"]) / np.cos(self.omega_v)  # (6.6.2)
        # (6.6.3) as printed reads z_V sin(...); x_V sin(...) is the rotation (cf. 6.5.3)
        z_va = c["XV"] * np.sin(self.omega_v - air["alpha_body"]) / np.cos(self.omega_v)
        z_vc = t["ZVC"](flap, beta)                                                # (6.6.5)
        v = np.maximum(air["tas"], 1.0)
        alpha_v = (-beta_a + sigma_v + np.arctan(x_va * air["r_a"] / v)
                   - np.arctan((z_va - z_vc) * air["p_a"] / v) - self.delta_beta_v)  # (6.6.1)
        pos = rudder >= 0
        mag = np.abs(rudder)
        sgn = np.where(pos, 1.0, -1.0)
        cnv = sgn * t["CNV"](mag, sgn * alpha_v)                                   # (6.6.7)-(6.6.8)
        cnv0 = t["CNV"](np.zeros_like(mag), alpha_v)
        cnv = (1 + m["DK_CNRUD_M"]) * (cnv - cnv0) + cnv0                          # (6.6.9)
        qv = a_oei["QV_RATIO"]                                                     # (6.6.13)
        k = qv * c["SV"] / c["S"] * (1.0 if on else 0.0)
        d_cy = cnv * k                                                             # (6.6.10)
        d_cl = d_cy * z_va / c["SPAN"]                                             # (6.6.11)
        d_cn = -d_cy * x_va / c["SPAN"]                                            # (6.6.12)
        clv = cnv * np.cos(alpha_v)                                                # (6.6.18)
        r = self.at[("rudder",)](mag)
        cxv = (-(r["CD0_V"] + r["KIND_V"] * clv * clv) * np.cos(alpha_v)
               + clv * np.sin(alpha_v))                                            # (6.6.15)-(6.6.17)
        d_cd = -cxv * k                                                            # (6.6.14)
        return [d_cd, d_cy, d_cl, d_cn], qv, alpha_v, x_va

    def spoiler(self, m, flap, cj_l, cj_r, alpha, sp_l, sp_r, stalled):
        """TASK SPOILER (6.7.1)-(6.7.12): left-spoiler data for both sides; m: the tables
        at Mach."""
        up = self._flaps_up(flap)
        side = self.at[("flap", "cj_side", "alpha", "spoiler")]
        left, right = side(flap, cj_l, alpha, sp_l), side(flap, cj_r, alpha, sp_r)
        out = []
        for name, sign in (("CL_SP", 1), ("CD_SP", 1), ("CM_SP", 1), ("CY_SP", -1),
                           ("CR_SP", -1), ("CN_SP", -1)):
            v = left[name] + sign * right[name]                                    # (6.7.1)-(6.7.6)
            v = (1 + up * m[f"DK_{name}_M"]) * v                                   # (6.7.7)-(6.7.12)
            out.append(v)
        out[4] = np.where(stalled, 0.0, out[4])     # rolling and yawing zeroed past alpha_max
        out[5] = np.where(stalled, 0.0, out[5])
        return out

    def aileron(self, m, cj_aeo, alpha, ail):
        """TASK AILERON (6.8.1)-(6.8.7); m: the tables at Mach."""
        v = self.at[("cj_aeo", "alpha", "aileron")](cj_aeo, alpha, ail)
        return [v["CD_AIL"],                                                       # (6.8.1)
                (1 + m["DK_CYAIL_M"]) * v["CY_AIL"],                               # (6.8.2), (6.8.5)
                (1 + m["DK_CRAIL_M"]) * v["CR_AIL"],                               # (6.8.3), (6.8.6)
                (1 + m["DK_CNAIL_M"]) * v["CN_AIL"]]                               # (6.8.4), (6.8.7)

    # ---- the frame ------------------------------------------------------------------
    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        c = self.c
        air, eng, ck = inputs["air"], inputs["engine"], inputs["cockpit"]
        flags = flag_values(inputs["flags"])
        n = np.shape(air["tas"])[0]
        alpha = air["alpha_ref_deg"] * DEG
        beta = air["beta_ref_deg"] * DEG
        alpha_a, beta_a = air["alpha_body"], air["beta_body"]
        mach = air["mach"]
        flap = ck["flap"]
        cj, cj_aeo = eng["c_j"], eng["c_j_aeo"]
        failed = np.asarray(eng["failed_engine"]).astype(int)
        n_e = np.asarray(eng["n_engines"]).astype(int)
        failed_left = (failed > 0) & (failed - 1 < (n_e - 1) / 2.0)
        at = self.at
        m = at[("mach",)](mach)
        a = at[("flap", "cj", "alpha")](flap, cj, alpha)
        a.update(at[("flap", "cj", "alpha", "beta")](flap, cj, alpha, beta))
        a_oei = at[("flap", "cj_aeo", "alpha")](flap, cj_aeo, alpha)
        j = at[("flap", "cj_aeo")](flap, cj_aeo)
        wb, eps_wb, sigma, amax = self.wingbody(a, a_oei, j, m, flap, cj_aeo, alpha, beta,
                                                beta_a, eng["k_ef"], failed_left)
        dyn = self.dynamic(a, m, flap, air)
        ge, eps_ge = self.ground(inputs["state"]["h"], cj, alpha, flags.get("GRNSW", 1) == 1)
        eps = eps_wb + eps_ge                                                   # (6.1.5)
        self._carry_to_tails(frame, eps, sigma)
        v = np.maximum(air["tas"], 1.0)
        ht, qh, alpha_h, x_ha = self.htail(
            a, m, alpha_a, self.eps_line.at(self._delay_h(alpha_a, v)), air,
            ck["elevator"], ck["stabilizer"], c["J:HRZ"] == 1)
        vt, qv, alpha_v, x_va = self.vtail(
            a_oei, m, flap, beta, beta_a, self.sigma_line.at(
                self._delay_v(air["alpha_body"], v)), air, ck["rudder"], c["J:VRT"] == 1)
        stalled = alpha > amax
        sp = self.spoiler(m, flap, eng["c_j_left"], eng["c_j_right"], alpha,
                          ck["spoiler_left"], ck["spoiler_right"], stalled)
        ail = self.aileron(m, cj_aeo, alpha, ck["aileron"])
        user = inputs.get("user")
        u = [user[k] if user is not None else 0.0 for k in
             ("d_c_l", "d_c_d", "d_c_m", "d_c_y", "d_c_roll", "d_c_n")]
        z = np.zeros(n)
        c_l, c_d, c_m, c_y, c_roll, c_n, dcm_cg, dcl_cg, dcn_cg = self._totals(
            wb, dyn, ht, vt, sp, ail, ge, u, air)

        def six(cl=z, cd=z, cm=z, cy=z, cr=z, cn=z):
            return columns([cl, cd, cm, cy, cr, cn])
        return {"aero/coefficients": dict(
            c_l=c_l, c_d=c_d, c_m=c_m, c_y=c_y, c_roll=c_roll, c_n=c_n, epsilon=eps,
            alpha_max_deg=amax / DEG, sidewash_deg=sigma / DEG, q_h_ratio=qh,
            alpha_h_deg=alpha_h / DEG, q_v_ratio=qv, alpha_v_deg=alpha_v / DEG,
            wing_body=six(*wb), dynamic=six(dyn[0], z, dyn[2], dyn[3], dyn[4], dyn[5]),
            htail=six(ht[0], ht[1], ht[2]), vtail=six(z, vt[0], z, vt[1], vt[2], vt[3]),
            spoiler=six(*sp), aileron=six(z, ail[0], z, ail[1], ail[2], ail[3]),
            ground=six(ge[0], ge[1], ge[2]), user=six(*[z + x for x in u]),
            cg_correction=six(z, z, dcm_cg, z, dcl_cg, dcn_cg),
            epsilon_wb_deg=eps_wb / DEG, epsilon_ge_deg=eps_ge / DEG)}

    def _carry_to_tails(self, frame, eps, sigma):
        """The downwash and sidewash at the wing into their delay lines (the tails read
        them as they were a flow's travel time ago, _delay_h, _delay_v)."""
        if self.eps_line is None or frame.init:
            self.eps_line = DelayLine(frame.dt, MAX_TAIL_DELAY_S, eps)
            self.sigma_line = DelayLine(frame.dt, MAX_TAIL_DELAY_S, sigma)
        elif frame.drive:
            self.eps_line.push(eps)
            self.sigma_line.push(sigma)

    def _totals(self, wb, dyn, ht, vt, sp, ail, ge, u, air):
        """The six coefficients summed over the parts (6.1.1)-(6.2.3), moments moved to the
        CG (6.1.4), (6.2.4), (6.2.5); returns them and the three CG corrections."""
        c = self.c
        c_l = wb[0] + dyn[0] + ht[0] + sp[0] + ge[0] + u[0]                      # (6.1.1)
        c_d = wb[1] + ht[1] + vt[0] + sp[1] + ail[0] + ge[1] + u[1]              # (6.1.2)
        ca, sa = air["cos_alpha"], air["sin_alpha"]
        xcg, zcg = c["XCG"], c["ZCG"]
        dcm_cg = (c_l * (xcg * ca + zcg * sa) - c_d * (zcg * ca - xcg * sa)) / c["MAC"]  # (6.1.4)
        c_m = wb[2] + dyn[2] + ht[2] + sp[2] + ge[2] + u[2] + dcm_cg             # (6.1.3)
        c_y = wb[3] + dyn[3] + vt[1] + sp[3] + ail[1] + u[3]                     # (6.2.1)
        dcl_cg = -c_y * (zcg * ca - xcg * sa) / c["SPAN"]                        # (6.2.4)
        dcn_cg = c_y * (xcg * ca + zcg * sa) / c["SPAN"]                         # (6.2.5)
        c_roll = wb[4] + dyn[4] + vt[2] + sp[4] + ail[2] + u[4] + dcl_cg         # (6.2.2)
        c_n = wb[5] + dyn[5] + vt[3] + sp[5] + ail[3] + u[5] + dcn_cg            # (6.2.3)
        return c_l, c_d, c_m, c_y, c_roll, c_n, dcm_cg, dcl_cg, dcn_cg

    def _delay_h(self, alpha_a, v):
        """Delta T_H (6.5.5): the time the flow takes from the CG to the tail."""
        x_ha = self.c["XH"] * np.cos(self.omega_h - alpha_a) / np.cos(self.omega_h)
        return x_ha / v

    def _delay_v(self, alpha_a, v):
        """Delta T_V (6.6.4)."""
        x_va = self.c["XV"] * np.cos(self.omega_v - alpha_a) / np.cos(self.omega_v)
        return x_va / v

