"""The offline trim solver: Newton's method on the section models, no graph.

The unknowns are those of TASK TRIM:SET (alpha, i.e. U0 and W0 for the given TAS; delta_th0;
delta_e0 or delta_H0) and the residuals the wind-axis accelerations and the pitching moment,
each evaluated by two INIT frames of the in-process loop (the same models the nodes run,
with the INIT-frame feedback switched off). It must agree with the trim the live graph
reaches through its INIT frames (tests/test_trim.py).
"""
from __future__ import annotations

import numpy as np

from fspk_core.numerics.units import DEG, G0, KT

from fspk_core.assembly.sections import section_models
from fspk_core.data.aircraft import load_constants
from fspk_core.runtime.core import MODE_INIT, CoreLoop


def trim_loop(aircraft, initial):
    """The section models in one in-process loop with TRIM:SET's INIT-frame feedback off:
    the caller sets the trim point's unknowns and reads the two INIT frames' forces."""
    from fspk_airframe.trim import load_trim_gains
    c = load_constants(aircraft) if isinstance(aircraft, str) else aircraft
    gains = {**load_trim_gains(), "K_wO": 0.0, "K_dT": 0.0, "K_cm": 0.0}
    loop = CoreLoop(section_models(c, {"airframe": {"initial": initial, "trim_gains": gains},
                                       "cockpit": {"flags": {"MASTER": 0}}}))
    return loop, loop.by_name["airframe"]


def _residual(loop, af, x, throttle_pct=None):
    """x = (alpha, throttle, elevator or stabilizer); with a fixed `throttle_pct` the second
    unknown is the path angle gamma instead."""
    tr = af.trim
    tr.alpha[:] = x[0]
    if throttle_pct is None:
        tr.throttle[:] = x[1]
    else:
        tr.throttle[:] = throttle_pct
        tr.gamma[:] = x[1]
    if af.c["T:MODE"] == 1.0:
        tr.stabilizer[:] = x[2]
    else:
        tr.elevator[:] = x[2]
    loop.frame(MODE_INIT)
    loop.frame(MODE_INIT)
    f = loop.get("airframe/forces")
    air = loop.get("airframe/air", loop.k - 2)
    a = x[0]
    a_xw = f["u_dot"][0] * np.cos(a) + f["w_dot"][0] * np.sin(a)
    a_zw = -f["u_dot"][0] * np.sin(a) + f["w_dot"][0] * np.cos(a)
    cm = f["q_dot"][0] * af.c["IY"] / max(air["qbar_s"][0] * af.c["MAC"], 1.0)
    return np.array([a_xw / G0, a_zw / G0, cm]), f


def solve_trim(aircraft: str, initial, max_iter: int = 30, tol: float = 2e-6,
               throttle_pct: float | None = None) -> dict:
    """Newton on the trim's unknowns at the request's TAS, gamma, height and configuration;
    with `throttle_pct` the throttle is held there and the path angle is found instead (a
    glide at idle, the steepest climb at full power)."""
    loop, af = trim_loop(aircraft, initial)
    c = af.c
    out = {"aircraft": aircraft, "method": "newton", "tas_kt": initial.tas_kt,
           "gamma_deg": initial.gamma_deg, "h_ft": initial.h0_ft, "flap_deg": initial.flap_deg}
    if initial.on_ground:
        st = af.trim.state()
        out.update(U0=float(st["u"][0]), W0=0.0, theta0=0.0, throttle=0.0, elevator=0.0,
                   residuals={}, converged=True, status="ground start (TAS < 30 kt)")
        return out
    fixed = throttle_pct is not None
    x = np.array([4.0 * DEG, initial.gamma_deg * DEG if fixed else 50.0, 0.0])
    steps = np.array([0.05 * DEG, 0.05 * DEG if fixed else 0.5, 0.05 * DEG])
    x, forces, status, iterations = _newton(loop, af, x, steps, throttle_pct, max_iter, tol)
    alpha_max = float(loop.get("aero/coefficients")["alpha_max_deg"][0])
    lever = "stabilizer" if c["T:MODE"] == 1.0 else "elevator"
    gamma = x[1] if fixed else initial.gamma_deg * DEG
    throttle = throttle_pct if fixed else x[1]
    converged, status = _feasible(c, x, fixed, gamma, alpha_max, lever, status)
    v = initial.tas_kt * KT
    out.update(U0=float(v * np.cos(x[0])), W0=float(v * np.sin(x[0])),
               theta0=float(gamma + x[0]), alpha_deg=float(x[0] / DEG),
               gamma_deg=float(gamma / DEG), throttle=float(throttle), **{lever: float(x[2])},
               alpha_max_deg=alpha_max,
               residuals={"u_dot": float(forces["u_dot"][0]), "w_dot": float(forces["w_dot"][0]),
                          "q_dot": float(forces["q_dot"][0])},
               iterations=iterations, converged=bool(converged), status=status)
    return out


def _newton(loop, af, x, steps, throttle_pct, max_iter: int, tol: float):
    """Newton's method with a finite-difference Jacobian and bounded steps; (x, the forces
    at x, status, iterations)."""
    fixed = throttle_pct is not None
    status = "did not converge"
    r, forces = _residual(loop, af, x, throttle_pct)
    for it in range(max_iter):
        if np.max(np.abs(r)) < tol:
            status = "converged"
            break
        jac = np.empty((3, 3))
        for j in range(3):
            dx = np.zeros(3)
            dx[j] = steps[j]
            jac[:, j] = (_residual(loop, af, x + dx, throttle_pct)[0] - r) / steps[j]
        try:
            delta = np.linalg.solve(jac, -r)
        except np.linalg.LinAlgError:
            status = "singular Jacobian: the controls have no effect here"
            break
        most = 5.0 * DEG if fixed else 20.0
        scale = min(1.0, 5.0 * DEG / max(abs(delta[0]), 1e-12), most / max(abs(delta[1]), 1e-12))
        x = x + scale * delta
        r, forces = _residual(loop, af, x, throttle_pct)
    return x, forces, status, it + 1


def _feasible(c, x, fixed: bool, gamma: float, alpha_max: float, lever: str, status: str):
    """(converged, status): a converged solution outside what the aircraft can fly is not
    a trim — no steady path, beyond the thrust, below the stall, a lever out of travel."""
    converged = status == "converged"
    lo, hi = (c["DH:MIN"], c["DH:MAX"]) if lever == "stabilizer" else (c["DE:MIN"], c["DE:MAX"])
    if fixed and abs(gamma) > 30.0 * DEG:
        converged, status = False, f"no steady path: gamma {gamma / DEG:.1f} deg"
    elif not fixed and x[1] > c["DT:MAX"]:
        converged, status = False, (f"beyond available thrust: needs {x[1]:.1f} % "
                                    f"(max {c['DT:MAX']:.0f} %)")
    elif not fixed and x[1] < c["DT:MIN"]:
        converged, status = False, f"too little drag: needs {x[1]:.1f} % throttle"
    elif x[0] / DEG >= alpha_max:
        converged, status = False, (f"below stall: alpha {x[0] / DEG:.1f} deg >= alpha_max "
                                    f"{alpha_max:.1f} deg")
    elif not lo <= x[2] <= hi:
        converged, status = False, (f"{lever} out of travel: {x[2] / DEG:.2f} deg")
    return converged, status
