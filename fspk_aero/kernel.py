"""空力モデル部 (report §6) compiled: one frame of Table 6.1's component build-up for every
member in one call (fspk_aero.model holds the data and the delay lines, and calls it).

Each member is computed on its own, in the order of operations of the numpy model this
replaced, so one aircraft in the graph and the same aircraft as a batch member give the same
bits. The pack's tables are in the order of TABLE_NAMES, their indices named as the tables.
Those the numpy model looked up at the frame's inputs in groups (at flap, C_J, alpha; at
flap, C_J,AEO, alpha; at flap, C_J,AEO; at Mach) are looked up once a member into a row of
values indexed the same way; the others where they are used.
"""
from __future__ import annotations

import math

import numba

import numpy as np

from fspk_core.numerics.compiled import (BOOL, F1, F2, F3, FLOAT, INT, clamp, compiled, fields,
                                         kernel, maximum)
from fspk_core.numerics.packed_tables import TABLES, lookup1, lookup2, lookup3, lookup4
from fspk_core.numerics.units import DEG

from .delay import store, value_at

I1 = numba.int64[::1]

# the tables, by the axes they are looked up on
WING_BODY = ("CL_WB", "CD_WB", "CM_WB", "EPS_WB", "CYP", "CRP", "CNP", "CYR", "CRR", "CNR",
             "QH_RATIO")                                           # flap, C_J, alpha
WING_BODY_BETA = ("CY_WB", "CR_WB", "CN_WB")                       # ... and beta
OEI = ("CL_WB_OEI", "CD_WB_OEI", "CM_WB_OEI", "QV_RATIO")          # flap, C_J,AEO, alpha
JET = ("SIGMA_BETA", "DSIGMA_J", "DSIGMA_J_OEI", "ALPHA_MAX", "ALPHA_MAX_OEI")  # flap, C_J,AEO
MACH = ("DK_CL_M", "D_CL_M", "D_CD_M", "DK_CM_M", "D_CM_M", "DK_CY_M", "DK_CR_M", "DK_CN_M",
        "CLQ", "CLAD", "CMQ", "CMAD", "DK_CYP_M", "DK_CRP_M", "DK_CNP_M", "DK_CYR_M",
        "DK_CRR_M", "DK_CNR_M", "DK_CLELV_M", "DK_CLH_M", "DK_CNRUD_M", "DK_CL_SP_M",
        "DK_CD_SP_M", "DK_CM_SP_M", "DK_CY_SP_M", "DK_CR_SP_M", "DK_CN_SP_M", "DK_CYAIL_M",
        "DK_CRAIL_M", "DK_CNAIL_M")
OEI_BETA = ("CY_WB_OEI", "CR_WB_OEI", "CN_WB_OEI")  # flap, C_J,AEO, alpha, +-beta (mirrored)
TAILS = ("CLT", "CD0_T", "KIND_T", "ZVC", "CNV", "CD0_V", "KIND_V")
SPOILER = ("CL_SP", "CD_SP", "CM_SP", "CY_SP", "CR_SP", "CN_SP")   # flap, C_J side, alpha, sp
AILERON = ("CD_AIL", "CY_AIL", "CR_AIL", "CN_AIL")                 # C_J,AEO, alpha, aileron
GROUND = ("CL_GE", "CD_GE", "CM_GE", "EPS_GE")                     # hbar, C_J, alpha
TABLE_NAMES = (WING_BODY + WING_BODY_BETA + OEI + JET + MACH + OEI_BETA + TAILS + SPOILER
               + AILERON + GROUND)
(CL_WB, CD_WB, CM_WB, EPS_WB, CYP, CRP, CNP, CYR, CRR, CNR, QH_RATIO,
 CY_WB, CR_WB, CN_WB,
 CL_WB_OEI, CD_WB_OEI, CM_WB_OEI, QV_RATIO,
 SIGMA_BETA, DSIGMA_J, DSIGMA_J_OEI, ALPHA_MAX, ALPHA_MAX_OEI,
 DK_CL_M, D_CL_M, D_CD_M, DK_CM_M, D_CM_M, DK_CY_M, DK_CR_M, DK_CN_M, CLQ, CLAD, CMQ, CMAD,
 DK_CYP_M, DK_CRP_M, DK_CNP_M, DK_CYR_M, DK_CRR_M, DK_CNR_M, DK_CLELV_M, DK_CLH_M,
 DK_CNRUD_M, DK_CL_SP_M, DK_CD_SP_M, DK_CM_SP_M, DK_CY_SP_M, DK_CR_SP_M, DK_CN_SP_M,
 DK_CYAIL_M, DK_CRAIL_M, DK_CNAIL_M,
 CY_WB_OEI, CR_WB_OEI, CN_WB_OEI,
 CLT, CD0_T, KIND_T, ZVC, CNV, CD0_V, KIND_V,
 CL_SP, CD_SP, CM_SP, CY_SP, CR_SP, CN_SP,
 CD_AIL, CY_AIL, CR_AIL, CN_AIL,
 CL_GE, CD_GE, CM_GE, EPS_GE) = range(len(TABLE_NAMES))
# the row of values at the frame's inputs: the tables before OEI_BETA (by groups as above)
ROW = CY_WB_OEI

# `constants`: the aircraft's, in SI; HRZ, VRT: the tails' switches J:HRZ, J:VRT as 1.0 / 0.0
CONSTANTS = ("USB20", "ZWING", "ZCG", "MAC", "XH", "SH", "S", "XV", "SV", "SPAN", "XCG",
             "OMEGA_H", "OMEGA_V", "HRZ", "VRT")
(USB20, ZWING, ZCG, MAC, XH, SH, S, XV, SV, SPAN, XCG, OMEGA_H, OMEGA_V, HRZ,
 VRT) = range(len(CONSTANTS))

# the inputs' fields the kernel reads, in the order `step` takes them
AIR_FIELDS = ("alpha_ref_deg", "beta_ref_deg", "alpha_body", "beta_body", "mach", "tas", "p_a",
              "q_a", "r_a", "p_hat", "q_hat", "r_hat", "alpha_hat", "cos_alpha", "sin_alpha")
(ALPHA_REF_DEG, BETA_REF_DEG, ALPHA_BODY, BETA_BODY, MACH_NUMBER, TAS, P_A, Q_A, R_A, P_HAT,
 Q_HAT, R_HAT, ALPHA_HAT, COS_ALPHA, SIN_ALPHA) = range(len(AIR_FIELDS))
ENGINE_FIELDS = ("c_j", "c_j_aeo", "c_j_left", "c_j_right", "k_ef")
C_J, C_J_AEO, C_J_LEFT, C_J_RIGHT, K_EF = range(len(ENGINE_FIELDS))
COCKPIT_FIELDS = ("flap", "elevator", "stabilizer", "rudder", "spoiler_left", "spoiler_right",
                  "aileron")
FLAP, ELEVATOR, STABILIZER, RUDDER, SPOILER_LEFT, SPOILER_RIGHT, AILERON_DEFLECTION = range(
    len(COCKPIT_FIELDS))
# aero/user_terms, the rows of `user`
USER_FIELDS = ("d_c_l", "d_c_d", "d_c_m", "d_c_y", "d_c_roll", "d_c_n")

# the outputs: rows of `out`, one value a member, and of `parts`, six coefficients a member
OUT_FIELDS = ("c_l", "c_d", "c_m", "c_y", "c_roll", "c_n", "epsilon", "alpha_max_deg",
              "sidewash_deg", "q_h_ratio", "alpha_h_deg", "q_v_ratio", "alpha_v_deg",
              "epsilon_wb_deg", "epsilon_ge_deg")
(O_C_L, O_C_D, O_C_M, O_C_Y, O_C_ROLL, O_C_N, O_EPSILON, O_ALPHA_MAX_DEG, O_SIDEWASH_DEG,
 O_Q_H_RATIO, O_ALPHA_H_DEG, O_Q_V_RATIO, O_ALPHA_V_DEG, O_EPSILON_WB_DEG,
 O_EPSILON_GE_DEG) = range(len(OUT_FIELDS))
PART_FIELDS = ("wing_body", "dynamic", "htail", "vtail", "spoiler", "aileron", "ground", "user",
               "cg_correction")
(P_WING_BODY, P_DYNAMIC, P_HTAIL, P_VTAIL, P_SPOILER, P_AILERON, P_GROUND, P_USER,
 P_CG) = range(len(PART_FIELDS))


@compiled
def look_up_row(tables, row, flap, cj, cj_aeo, alpha, beta, mach):
    """The tables at the frame's inputs, into row (each table's index): at (flap, C_J,
    alpha), (flap, C_J, alpha, beta), (flap, C_J,AEO, alpha), (flap, C_J,AEO), Mach. (A
    lookup is called with the pack's arrays themselves: passing the pack down one more call
    costs as much as the lookup.)"""
    index, bp, values, scales = tables
    for t in range(CL_WB, CY_WB):
        row[t] = lookup3(index, bp, values, scales, t, flap, cj, alpha)
    for t in range(CY_WB, CL_WB_OEI):
        row[t] = lookup4(index, bp, values, scales, t, flap, cj, alpha, beta)
    for t in range(CL_WB_OEI, SIGMA_BETA):
        row[t] = lookup3(index, bp, values, scales, t, flap, cj_aeo, alpha)
    for t in range(SIGMA_BETA, DK_CL_M):
        row[t] = lookup2(index, bp, values, scales, t, flap, cj_aeo)
    for t in range(DK_CL_M, ROW):
        row[t] = lookup1(index, bp, values, scales, t, mach)


@compiled
def _put(parts, p, i, c0, c1, c2, c3, c4, c5):
    """Member i's six coefficients of part p (C_L, C_D, C_m, C_Y, C_l, C_n)."""
    parts[p, i, 0] = c0
    parts[p, i, 1] = c1
    parts[p, i, 2] = c2
    parts[p, i, 3] = c3
    parts[p, i, 4] = c4
    parts[p, i, 5] = c5


@compiled
def wingbody(tables, v, up, flap, cj_aeo, alpha, beta, beta_a, k_ef, failed_left):
    """TASK WINGBODY (6.3.1)-(6.3.17) with the engine-failure transition (6.3 (iii)) of one
    member; v: its row of values. Returns the six coefficients, epsilon, sigma, alpha_max."""
    cl, cd, cm, cy, cr, cn = v[CL_WB], v[CD_WB], v[CM_WB], v[CY_WB], v[CR_WB], v[CN_WB]
    amax = v[ALPHA_MAX]
    dsig = v[DSIGMA_J]
    w = 1.0 - k_ef
    index, bp, values, scales = tables
    # decided per member (the numpy model blended every member once any was failing: the
    # same values for w > 0, and for w = 0 the engine-out terms weighted by zero)
    if w > 0:
        # right-engine-out data, mirrored for a left engine (beta -> -beta, lateral sign)
        sgn = -1.0 if failed_left else 1.0
        cl = cl + w * (v[CL_WB_OEI] - cl)
        cd = cd + w * (v[CD_WB_OEI] - cd)
        cm = cm + w * (v[CM_WB_OEI] - cm)
        cy_oei = lookup4(index, bp, values, scales, CY_WB_OEI, flap, cj_aeo, alpha,
                         beta * sgn)
        cy = cy + w * (sgn * cy_oei - cy)
        cr_oei = lookup4(index, bp, values, scales, CR_WB_OEI, flap, cj_aeo, alpha,
                         beta * sgn)
        cr = cr + w * (sgn * cr_oei - cr)
        cn_oei = lookup4(index, bp, values, scales, CN_WB_OEI, flap, cj_aeo, alpha,
                         beta * sgn)
        cn = cn + w * (sgn * cn_oei - cn)
        amax = amax + w * (v[ALPHA_MAX_OEI] - amax)
        dsig = dsig + w * (sgn * v[DSIGMA_J_OEI] - dsig)
    # Mach corrections, flaps up only (6.3.7)-(6.3.12); faded out by the 2nd flap setting
    cl = (1 + up * v[DK_CL_M]) * cl + up * v[D_CL_M]                       # (6.3.7)
    cd = cd + up * v[D_CD_M]                                                # (6.3.8)
    cm = cm + up * (v[DK_CM_M] * alpha / DEG + v[D_CM_M])                   # (6.3.9)
    cy = (1 + up * v[DK_CY_M]) * cy                                         # (6.3.10)
    cr = (1 + up * v[DK_CR_M]) * cr                                         # (6.3.11)
    cn = (1 + up * v[DK_CN_M]) * cn                                         # (6.3.12)
    eps = v[EPS_WB]                                                         # (6.3.13)
    sigma = v[SIGMA_BETA] * beta_a + dsig                                   # (6.3.14)-(6.3.16)
    return cl, cd, cm, cy, cr, cn, eps, sigma, amax                         # (6.3.17)


@compiled
def dynamic(v, up, p_hat, q_hat, r_hat, alpha_hat):
    """TASK AERO:DYN (6.4.1)-(6.4.21) of one member: C_L, C_m, C_Y, C_l, C_n."""
    clq, clad = v[CLQ], v[CLAD]                                             # (6.4.1)-(6.4.2)
    cmq, cmad = v[CMQ], v[CMAD]                                             # (6.4.3)-(6.4.4)
    cyp = (1 + up * v[DK_CYP_M]) * v[CYP]                                   # (6.4.5)-(6.4.16)
    crp = (1 + up * v[DK_CRP_M]) * v[CRP]
    cnp = (1 + up * v[DK_CNP_M]) * v[CNP]
    cyr = (1 + up * v[DK_CYR_M]) * v[CYR]
    crr = (1 + up * v[DK_CRR_M]) * v[CRR]
    cnr = (1 + up * v[DK_CNR_M]) * v[CNR]
    return (clq * q_hat + clad * alpha_hat,                                 # (6.4.17)
            cmq * q_hat + cmad * alpha_hat,                                 # (6.4.18)
            cyp * p_hat + cyr * r_hat,                                      # (6.4.19)
            crp * p_hat + crr * r_hat,                                      # (6.4.20)
            cnp * p_hat + cnr * r_hat)                                      # (6.4.21)


@compiled
def ground(tables, c, h, cj, alpha, on):
    """TASK GROUND (6.9.1)-(6.9.5) of one member, switched by GRNSW: C_L, C_D, C_m,
    epsilon."""
    if not on:
        return 0.0, 0.0, 0.0, 0.0
    hbar = (h + c[ZWING] - c[ZCG]) / c[MAC]                                 # (6.9.5)
    hbar = maximum(hbar, 0.0)
    index, bp, values, scales = tables
    return (lookup3(index, bp, values, scales, CL_GE, hbar, cj, alpha),  # (6.9.1)-(6.9.3)
            lookup3(index, bp, values, scales, CD_GE, hbar, cj, alpha),
            lookup3(index, bp, values, scales, CM_GE, hbar, cj, alpha),
            lookup3(index, bp, values, scales, EPS_GE, hbar, cj, alpha))  # (6.9.4)


@compiled
def tail_arm(length, omega, alpha_a):
    """A tail's arm in the wind's axes: (6.5.2), (6.5.3) for the horizontal tail, (6.6.2),
    (6.6.3) for the fin ((6.6.3) as printed reads z_V sin(...); x_V sin(...) is the
    rotation, cf. 6.5.3)."""
    return (length * math.cos(omega - alpha_a) / math.cos(omega),      # (6.5.2), (6.6.2)
            length * math.sin(omega - alpha_a) / math.cos(omega))      # (6.5.3), (6.6.3)


@compiled
def htail(tables, c, v, alpha_a, eps_h, x_ha, z_ha, tas, q_a, elevator, stabilizer,
          delta_alpha_h):
    """TASK HTAIL (6.5.1)-(6.5.14) of one member; eps_h: the downwash at the tail (delayed).
    Returns C_L, C_D, C_m, q_H ratio, alpha_H."""
    speed = maximum(tas, 1.0)
    alpha_h = (stabilizer + alpha_a - eps_h + math.atan(x_ha * q_a / speed)
               + delta_alpha_h)                                             # (6.5.1)
    index, bp, values, scales = tables
    clt0 = lookup2(index, bp, values, scales, CLT, 0.0, alpha_h)
    clt_de = lookup2(index, bp, values, scales, CLT, elevator, alpha_h)  # (6.5.6)
    clt = ((1 + v[DK_CLELV_M]) * (clt_de - clt0)
           + (1 + v[DK_CLH_M]) * clt0)                                      # (6.5.10)
    cd0 = lookup1(index, bp, values, scales, CD0_T, elevator)
    kind = lookup1(index, bp, values, scales, KIND_T, elevator)
    cdt = cd0 + kind * clt * clt                                            # (6.5.7)-(6.5.9)
    qh = v[QH_RATIO]                                                        # (6.5.14)
    k = qh * c[SH] / c[S] * c[HRZ]
    ce, se = math.cos(eps_h), math.sin(eps_h)
    d_cl = (clt * ce - cdt * se) * k                                        # (6.5.11)
    d_cd = (cdt * ce + clt * se) * k                                        # (6.5.12)
    d_cm = (d_cd * z_ha - d_cl * x_ha) / c[MAC]                             # (6.5.13)
    return d_cl, d_cd, d_cm, qh, alpha_h


@compiled
def vtail(tables, c, v, flap, beta, beta_a, sigma_v, x_va, z_va, tas, p_a, r_a, rudder,
          delta_beta_v):
    """TASK VTAIL (6.6.1)-(6.6.18) of one member; sigma_v: the sidewash at the fin
    (delayed). Returns C_D, C_Y, C_l, C_n, q_V ratio, alpha_V."""
    index, bp, values, scales = tables
    z_vc = lookup2(index, bp, values, scales, ZVC, flap, beta)         # (6.6.5)
    speed = maximum(tas, 1.0)
    alpha_v = (-beta_a + sigma_v + math.atan(x_va * r_a / speed)
               - math.atan((z_va - z_vc) * p_a / speed) - delta_beta_v)     # (6.6.1)
    mag = abs(rudder)
    sgn = 1.0 if rudder >= 0 else -1.0
    cnv = sgn * lookup2(index, bp, values, scales, CNV, mag, sgn * alpha_v)  # (6.6.7)-(6.6.8)
    cnv0 = lookup2(index, bp, values, scales, CNV, 0.0, alpha_v)
    cnv = (1 + v[DK_CNRUD_M]) * (cnv - cnv0) + cnv0                         # (6.6.9)
    qv = v[QV_RATIO]                                                        # (6.6.13)
    k = qv * c[SV] / c[S] * c[VRT]
    d_cy = cnv * k                                                          # (6.6.10)
    d_cl = d_cy * z_va / c[SPAN]                                            # (6.6.11)
    d_cn = -d_cy * x_va / c[SPAN]                                           # (6.6.12)
    clv = cnv * math.cos(alpha_v)                                           # (6.6.18)
    cd0 = lookup1(index, bp, values, scales, CD0_V, mag)
    kind = lookup1(index, bp, values, scales, KIND_V, mag)
    cxv = (-(cd0 + kind * clv * clv) * math.cos(alpha_v)
           + clv * math.sin(alpha_v))                                       # (6.6.15)-(6.6.17)
    d_cd = -cxv * k                                                         # (6.6.14)
    return d_cd, d_cy, d_cl, d_cn, qv, alpha_v


@compiled
def spoiler(tables, v, up, flap, cj_l, cj_r, alpha, sp_l, sp_r, stalled, parts, i):
    """TASK SPOILER (6.7.1)-(6.7.12) of member i into parts: left-spoiler data for both
    sides (the right's lateral terms of opposite sign)."""
    index, bp, values, scales = tables
    for j in range(6):
        left = lookup4(index, bp, values, scales, CL_SP + j, flap, cj_l, alpha, sp_l)
        right = lookup4(index, bp, values, scales, CL_SP + j, flap, cj_r, alpha, sp_r)
        sign = 1.0 if j < 3 else -1.0
        value = left + sign * right                                         # (6.7.1)-(6.7.6)
        value = (1 + up * v[DK_CL_SP_M + j]) * value                        # (6.7.7)-(6.7.12)
        # rolling and yawing zeroed past alpha_max
        parts[P_SPOILER, i, j] = 0.0 if stalled and j >= 4 else value


@compiled
def aileron(tables, v, cj_aeo, alpha, ail):
    """TASK AILERON (6.8.1)-(6.8.7) of one member: C_D, C_Y, C_l, C_n."""
    index, bp, values, scales = tables
    cd = lookup3(index, bp, values, scales, CD_AIL, cj_aeo, alpha, ail)
    cy = lookup3(index, bp, values, scales, CY_AIL, cj_aeo, alpha, ail)
    cr = lookup3(index, bp, values, scales, CR_AIL, cj_aeo, alpha, ail)
    cn = lookup3(index, bp, values, scales, CN_AIL, cj_aeo, alpha, ail)
    return (cd,                                                             # (6.8.1)
            (1 + v[DK_CYAIL_M]) * cy,                                       # (6.8.2), (6.8.5)
            (1 + v[DK_CRAIL_M]) * cr,                                       # (6.8.3), (6.8.6)
            (1 + v[DK_CNAIL_M]) * cn)                                       # (6.8.4), (6.8.7)


@compiled
def totals(c, parts, i, user, ca, sa, out):
    """Member i's six coefficients summed over the parts (6.1.1)-(6.2.3), moments moved to
    the CG (6.1.4), (6.2.4), (6.2.5), into out and the CG corrections' part. The user's
    terms are added as they came (their part is 0.0 + them, a -0.0 made +0.0)."""
    p = parts[:, i]
    wb, dyn, ht, vt = p[P_WING_BODY], p[P_DYNAMIC], p[P_HTAIL], p[P_VTAIL]
    sp, ail, ge = p[P_SPOILER], p[P_AILERON], p[P_GROUND]
    u = user[:, i]
    c_l = wb[0] + dyn[0] + ht[0] + sp[0] + ge[0] + u[0]                     # (6.1.1)
    c_d = wb[1] + ht[1] + vt[1] + sp[1] + ail[1] + ge[1] + u[1]             # (6.1.2)
    xcg, zcg = c[XCG], c[ZCG]
    dcm_cg = (c_l * (xcg * ca + zcg * sa) - c_d * (zcg * ca - xcg * sa)) / c[MAC]  # (6.1.4)
    c_m = wb[2] + dyn[2] + ht[2] + sp[2] + ge[2] + u[2] + dcm_cg            # (6.1.3)
    c_y = wb[3] + dyn[3] + vt[3] + sp[3] + ail[3] + u[3]                    # (6.2.1)
    dcl_cg = -c_y * (zcg * ca - xcg * sa) / c[SPAN]                         # (6.2.4)
    dcn_cg = c_y * (xcg * ca + zcg * sa) / c[SPAN]                          # (6.2.5)
    c_roll = wb[4] + dyn[4] + vt[4] + sp[4] + ail[4] + u[4] + dcl_cg        # (6.2.2)
    c_n = wb[5] + dyn[5] + vt[5] + sp[5] + ail[5] + u[5] + dcn_cg           # (6.2.3)
    _put(parts, P_CG, i, 0.0, 0.0, dcm_cg, 0.0, dcl_cg, dcn_cg)
    out[O_C_L, i], out[O_C_D, i], out[O_C_M, i] = c_l, c_d, c_m
    out[O_C_Y, i], out[O_C_ROLL, i], out[O_C_N, i] = c_y, c_roll, c_n


# (over 60 lines: one member's frame in Table 6.1's order, each task's results put out)
@compiled
def member(c, tables, row, i, air, eng, failed, n_engines, ck, h, user, ground_on,
           delta_alpha_h, delta_beta_v, eps_line, sigma_line, fill, push, out, parts):
    """Member i's frame: the tables at its inputs, the tasks, its downwash and sidewash
    into the delay lines and read back for the tails, the sums."""
    alpha = air[ALPHA_REF_DEG][i] * DEG
    beta = air[BETA_REF_DEG][i] * DEG
    alpha_a, beta_a = air[ALPHA_BODY][i], air[BETA_BODY][i]
    flap, cj, cj_aeo = ck[FLAP][i], eng[C_J][i], eng[C_J_AEO][i]
    f, n_e = failed[i], n_engines[i]
    failed_left = f > 0 and f - 1 < (n_e - 1) / 2.0
    look_up_row(tables, row, flap, cj, cj_aeo, alpha, beta, air[MACH_NUMBER][i])
    up = clamp(1.0 - flap / c[USB20], 0.0, 1.0)        # the flaps-up weight of the Mach terms
    cl, cd, cm, cy, cr, cn, eps_wb, sigma, amax = wingbody(
        tables, row, up, flap, cj_aeo, alpha, beta, beta_a, eng[K_EF][i], failed_left)
    _put(parts, P_WING_BODY, i, cl, cd, cm, cy, cr, cn)
    d_l, d_m, d_y, d_roll, d_n = dynamic(row, up, air[P_HAT][i], air[Q_HAT][i], air[R_HAT][i],
                                         air[ALPHA_HAT][i])
    _put(parts, P_DYNAMIC, i, d_l, 0.0, d_m, d_y, d_roll, d_n)
    g_l, g_d, g_m, eps_ge = ground(tables, c, h[i], cj, alpha, ground_on)
    _put(parts, P_GROUND, i, g_l, g_d, g_m, 0.0, 0.0, 0.0)
    eps = eps_wb + eps_ge                                                   # (6.1.5)
    # the downwash and sidewash at the wing into their delay lines (the tails read them as
    # they were a flow's travel time ago)
    eps_buf, eps_head, eps_dt = eps_line
    sigma_buf, sigma_head, sigma_dt = sigma_line
    if push:
        store(eps_buf, eps_head, i, eps, fill)
        store(sigma_buf, sigma_head, i, sigma, fill)
    tas = air[TAS][i]
    speed = maximum(tas, 1.0)
    x_ha, z_ha = tail_arm(c[XH], c[OMEGA_H], alpha_a)
    eps_h = value_at(eps_buf, eps_head, eps_dt, i, x_ha / speed)            # Delta T_H (6.5.5)
    h_l, h_d, h_m, qh, alpha_h = htail(tables, c, row, alpha_a, eps_h, x_ha, z_ha, tas,
                                       air[Q_A][i], ck[ELEVATOR][i], ck[STABILIZER][i],
                                       delta_alpha_h)
    _put(parts, P_HTAIL, i, h_l, h_d, h_m, 0.0, 0.0, 0.0)
    x_va, z_va = tail_arm(c[XV], c[OMEGA_V], alpha_a)
    sigma_v = value_at(sigma_buf, sigma_head, sigma_dt, i, x_va / speed)    # Delta T_V (6.6.4)
    v_d, v_y, v_roll, v_n, qv, alpha_v = vtail(tables, c, row, flap, beta, beta_a, sigma_v,
                                               x_va, z_va, tas, air[P_A][i], air[R_A][i],
                                               ck[RUDDER][i], delta_beta_v)
    _put(parts, P_VTAIL, i, 0.0, v_d, 0.0, v_y, v_roll, v_n)
    spoiler(tables, row, up, flap, eng[C_J_LEFT][i], eng[C_J_RIGHT][i], alpha,
            ck[SPOILER_LEFT][i], ck[SPOILER_RIGHT][i], alpha > amax, parts, i)
    a_d, a_y, a_roll, a_n = aileron(tables, row, cj_aeo, alpha, ck[AILERON_DEFLECTION][i])
    _put(parts, P_AILERON, i, 0.0, a_d, 0.0, a_y, a_roll, a_n)
    _put(parts, P_USER, i, 0.0 + user[0, i], 0.0 + user[1, i], 0.0 + user[2, i],
         0.0 + user[3, i], 0.0 + user[4, i], 0.0 + user[5, i])
    totals(c, parts, i, user, air[COS_ALPHA][i], air[SIN_ALPHA][i], out)
    out[O_EPSILON, i] = eps
    out[O_ALPHA_MAX_DEG, i] = amax / DEG
    out[O_SIDEWASH_DEG, i] = sigma / DEG
    out[O_Q_H_RATIO, i] = qh
    out[O_ALPHA_H_DEG, i] = alpha_h / DEG
    out[O_Q_V_RATIO, i] = qv
    out[O_ALPHA_V_DEG, i] = alpha_v / DEG
    out[O_EPSILON_WB_DEG, i] = eps_wb / DEG
    out[O_EPSILON_GE_DEG, i] = eps_ge / DEG


LINE = numba.types.Tuple((F2, INT, FLOAT))       # a delay line: its rows, head and frame time


@kernel(F1, TABLES, fields(len(AIR_FIELDS)), fields(len(ENGINE_FIELDS)), I1, I1,
        fields(len(COCKPIT_FIELDS)), F1, F2, BOOL, FLOAT, FLOAT, LINE, LINE, BOOL, BOOL, F2, F3)
def step(c, tables, air, eng, failed, n_engines, ck, h, user, ground_on, delta_alpha_h,
         delta_beta_v, eps_line, sigma_line, fill, push, out, parts):
    """One frame of the aerodynamics for every member: the delay lines' rows written where
    push (every row where fill), the outputs written (out: OUT_FIELDS, parts: PART_FIELDS).
    user: the users' terms (USER_FIELDS, rows), zeros without them."""
    row = np.empty(ROW)
    for i in range(out.shape[1]):
        member(c, tables, row, i, air, eng, failed, n_engines, ck, h, user, ground_on,
               delta_alpha_h, delta_beta_v, eps_line, sigma_line, fill, push, out, parts)
