"""計器信号発生部 (report §9): UNIT:CNV, ADI:HSI, FLOW:IND, TRIM:IND, switched by INSTSW.

Accelerations (a_y, a_z, Q-dot, R-dot) are those MOTION evaluated at state k-1, published
in frame k (airframe/forces stamped k-1): the latest the report's program would hold too.
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.files import read_document
from fspk_core.data.aircraft import Constants, DataError
from fspk_core.contract.model import FrameInfo, SectionModel, flag_values
from fspk_core.paths import CONFIG
from fspk_core.contract.protocol import InputSpec
from fspk_core.numerics.units import FT, G0, KT, NM, RAD2DEG
from fspk_core.numerics.limits import clamp
from fspk_core.numerics.stacking import columns

from .gyro_horizon import GyroHorizon

P0, A0 = 101325.0, 340.294     # sea-level pressure [Pa], speed of sound [m/s]


def load_settings(path=CONFIG / "instruments.yaml") -> dict:
    doc = read_document(path, DataError)
    if doc.get("glide_slope_deg") not in (2.5, 6.0, 10.0):
        raise ValueError(f"{path}: glide_slope_deg must be 2.5, 6.0 or 10.0 (9.2.3)")
    return doc


def calibrated_airspeed(p, mach):
    """F:VIAS: the airspeed a pitot-static indicator shows (subsonic, from impact pressure)."""
    qc = p * ((1.0 + 0.2 * mach * mach) ** 3.5 - 1.0)
    return A0 * np.sqrt(5.0 * ((qc / P0 + 1.0) ** (2.0 / 7.0) - 1.0))


class Lag:
    """First-order filters (LAG:1) over named signals, exact for the frame."""

    def __init__(self, taus: dict):
        self.taus = taus
        self.y = {}

    def __call__(self, name, x, dt, reset):
        if reset or name not in self.y:
            self.y[name] = np.array(x, dtype=float)
        else:
            a = 1.0 - np.exp(-dt / self.taus[name])
            self.y[name] = self.y[name] + a * (x - self.y[name])
        return self.y[name]


class InstrumentsModel(SectionModel):
    name = "instruments"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("air", "airframe/air", 0),
              InputSpec("gear", "gear/loads", 0),
              InputSpec("aero", "aero/coefficients", 0),
              InputSpec("engine", "engine/outputs", 0),
              InputSpec("cockpit", "cockpit/controls", 0),
              InputSpec("flags", "cockpit/flags", 0),
              InputSpec("forces", "airframe/forces", 1))
    outputs = ("instruments/signals", "instruments/imu")
    state_attrs = ("lag", "gyro")                  # the display lags, the gyro horizon

    def __init__(self, constants: Constants, n: int = 1, settings: dict | None = None):
        self.c = constants
        self.n = n
        self.s = settings or load_settings()
        self.lag = Lag(self.s["tau"])
        self.gyro = GyroHorizon(n) if self.s.get("gyro_horizon") else None
        self.scale = self.s["full_scale"]

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        st, air, forces = inputs["state"], inputs["air"], inputs["forces"]
        flags = flag_values(inputs["flags"])
        dt, reset = frame.dt, frame.init
        accel = self._accelerations(st, forces)
        out = self._unit_cnv(st, air)
        self._adi_hsi(out, st, accel, forces, dt, reset)
        self._flow_ind(out, st, air, inputs["aero"], flags, dt, reset)
        self._trim_ind(out, frame, st, air, inputs["engine"], inputs["gear"],
                       inputs["cockpit"], flags)
        self._analog(out, flags)
        return {"instruments/signals": out, "instruments/imu": self._imu(st, accel)}

    def _accelerations(self, st, forces) -> dict:
        """The specific force and angular accelerations of frame k-1 (the airframe's
        forces, lagged); before the first, 1 g along the body's vertical."""
        if forces is not None:
            return {k: forces[k] for k in ("a_x", "a_y", "a_z", "q_dot", "r_dot")}
        z = np.zeros(self.n)
        return {"a_x": z, "a_y": z, "a_z": -G0 * st["n3"], "q_dot": z, "r_dot": z}

    def _unit_cnv(self, st, air) -> dict:
        """UNIT:CNV (§9.1): the state in the cockpit's units, and the path angle (9.2.1)."""
        xed, yed, zed = st["x_e_dot"], st["y_e_dot"], st["z_e_dot"]
        gamma = np.arctan2(-zed, np.sqrt(xed * xed + yed * yed))           # (9.2.1)
        return dict(tas_kt=air["tas"] / KT, eas_kt=air["eas"] / KT, alt_ft=-st["z_e"] / FT,
                    gamma_deg=gamma * RAD2DEG, alpha_deg=air["alpha_body"] * RAD2DEG,
                    beta_deg=air["beta_body"] * RAD2DEG, p_deg_s=st["p"] * RAD2DEG,
                    q_deg_s=st["q"] * RAD2DEG, r_deg_s=st["r"] * RAD2DEG,
                    phi_deg=st["phi"] * RAD2DEG, theta_deg=st["theta"] * RAD2DEG,
                    psi_deg=st["psi"] * RAD2DEG, gamma=gamma)

    def _adi_hsi(self, out, st, accel, forces, dt, reset):
        """ADI:HSI (9.2.1)-(9.2.9): the ILS and DME, the ball, the load factor, the turn
        needle and the attitude indicator (the 1942 gyro horizon, if chosen)."""
        z = np.zeros(self.n)
        x, y, ze = st["x_e"], st["y_e"], st["z_e"]
        gs_x, loc_x, gs = self.s["glide_slope_x_m"], self.s["localizer_x_m"], \
            self.s["glide_slope_deg"]
        dist = np.sqrt((x - gs_x) ** 2 + y * y + ze * ze) / NM              # (9.2.2)
        # (9.2.4), (9.2.5) as receivers: the angles seen from the antennas (the report's
        # ratios z/(x - x_GS), y/(x_LC - x) are their small-angle forms, which grow without
        # bound at the antenna), valid inside the standard coverage (docs/report-gaps.md)
        to_gs, to_loc = gs_x - x, loc_x - x
        elevation = RAD2DEG * np.arctan2(-ze, np.maximum(to_gs, 1e-6))
        d_gs = elevation - gs                                               # (9.2.4)
        d_loc = RAD2DEG * np.arctan2(y, np.maximum(to_loc, 1e-6))           # (9.2.5)
        cov = self.s["coverage"]
        gs_azimuth = RAD2DEG * np.arctan2(np.abs(y), np.maximum(to_gs, 1e-6))
        gs_valid = ((to_gs > cov["gs_min_m"]) & (to_gs < cov["range_nm"] * NM)
                    & (gs_azimuth <= cov["gs_azimuth_deg"])
                    & (elevation >= cov["gs_elevation"][0] * gs)
                    & (elevation <= cov["gs_elevation"][1] * gs))
        loc_valid = ((to_loc > 0.0) & (to_loc < cov["range_nm"] * NM)
                     & (np.abs(d_loc) <= cov["loc_azimuth_deg"]))
        full = cov["full_scale_dots"]
        dots_gs = clamp(self.lag("beam", d_gs / 0.5, dt, reset), -full, full)   # (9.2.6)
        dots_loc = clamp(d_loc / 1.0, -full, full)                             # (9.2.7)
        xcp = self.c["X:CP"]
        ay, az, qd, rd = accel["a_y"], accel["a_z"], accel["q_dot"], accel["r_dot"]
        p, q, r = st["p"], st["q"], st["r"]
        # (9.2.8), (9.2.9) at the cockpit X_C/P ahead of the CG: a = a_CG + w' x r + w x (w x r)
        # gives a_z - (Q' - P R) X_C/P; the report prints (Q' - R Q), a slip
        # (docs/report-gaps.md)
        az_cp = az - (qd - p * r) * xcp
        ball = np.arctan((ay + (rd + p * q) * xcp) / np.maximum(np.abs(az_cp), 1e-6))  # (9.2.8)
        # (9.2.9), sign turned so that level flight reads +1 g (the report's z is down)
        nz = -az_cp / G0
        ball_f = self.lag("ball", ball, dt, reset)
        nz_f = self.lag("n_z", nz, dt, reset)
        # the turn needle's rate gyro senses the body yaw rate R (ADI:HSI reads P, Q, R, QD,
        # RD; no Euler rate): R = Omega cos(phi) cos(theta) in a steady turn
        needle = self.lag("turn_needle", r, dt, reset)
        pitch, bank = st["theta"], st["phi"]
        if self.gyro is not None:
            # the spin axis erects toward the apparent vertical: its lateral tilt from the
            # specific force in the turning horizontal frame, the turn rate couples x and y
            app_lat = bank + np.arctan2(ay, np.maximum(-az, 1e-6))
            app_lon = np.arctan2(forces["a_x"], np.maximum(-az, 1e-6)) if forces is not None \
                else z
            if reset:
                self.gyro.x, self.gyro.y = app_lat - bank, z + app_lon
            gx, gy = self.gyro.step(dt, app_lat, app_lon, st["psi_dot"])
            bank, pitch = bank - gx, pitch - gy
        out.update(distance_nm=dist, glide_slope_deg=z + gs, gs_error_deg=d_gs,
                   loc_error_deg=d_loc, gs_dots=dots_gs, loc_dots=dots_loc, gs_valid=gs_valid,
                   loc_valid=loc_valid, ball_angle=ball_f,
                   n_z=nz_f, turn_needle=needle, sin_psi=np.sin(st["psi"]),
                   cos_psi=np.cos(st["psi"]),
                   adi_pitch_deg=self.lag("adi", pitch, dt, reset) * RAD2DEG,
                   adi_bank_deg=bank * RAD2DEG)

    def _flow_ind(self, out, st, air, aero, flags, dt, reset):
        """FLOW:IND (§9.3): airspeed, climb rate, altitude, angle of attack against its
        maximum (the stall warning), sideslip and path angle, each through its lag."""
        ias = calibrated_airspeed(air["pressure"], air["mach"]) / KT
        ias_f = self.lag("ias", ias, dt, reset)
        roc = self.lag("roc", -st["z_e_dot"] / FT * 60.0, dt, reset)
        # ZO, UO (TRIM:SET's): in INIT the state is the trim point (X0, Y0, Z0, U0, W0), so
        # the altimeter's filter starts at -Z_E = -Z0 and the trim panel reads U0 as u
        alpha_ind = self.lag("alpha", air["alpha_ref_deg"], dt, reset)       # ALPR
        amax = self.lag("alpha_max", aero["alpha_max_deg"], dt, reset)      # ALPMX, filtered
        stall = (flags.get("STALL", 1) == 1) & (alpha_ind >= amax - self.s["stall_margin_deg"])
        out.update(ias_kt=ias_f, ias_digital_kt=np.rint(ias_f).astype(int), roc_ft_min=roc,
                   alt_ind_ft=self.lag("alt", -st["z_e"] / FT, dt, reset),
                   alpha_ind_deg=alpha_ind, alpha_max_ind_deg=amax, stall_warning=stall,
                   # BET:DG: the sideslip at the CG (UNIT:CNV's BETA), as Table 3.1 says
                   beta_ind_deg=self.lag("beta", out["beta_deg"], dt, reset),
                   gamma_ind_deg=self.lag("gamma", out["gamma"] * RAD2DEG, dt, reset))

    def _trim_ind(self, out, frame, st, air, eng, gear, ck, flags):
        """TRIM:IND (§9.4; Fig. 9.5's logic and F:LED are not in the text:
        docs/report-gaps.md): the power, surface and flap pointers, the gear lamps and the
        digital readout."""
        level = np.asarray(eng["thrust_level"]).reshape(self.n, -1)
        n_e = int(np.ravel(eng["n_engines"])[0])
        half = max(n_e // 2, 1)
        lamps = np.asarray(gear["tire_force"]) > 0.0                 # GLMP:N, GLMP:L, GLMP:R
        if frame.drive == 0 and flags.get("MASTER", 1) == 1:
            # INIT with the cockpit connected: the pointers show the cockpit's levers
            # (DT:CP, DE:CP, DF:CP, DH:CP), which the pilot brings to the trim before DRIVE
            lever = np.asarray(ck["throttle_cp_pct"]) / 100.0
            power_l = power_r = lever
            elv, stb, flp = ck["elevator_cp_deg"], ck["stabilizer_cp_deg"], ck["flap_cp_deg"]
        else:
            power_l = level[:, :half].mean(axis=1)
            power_r = level[:, n_e - half:n_e].mean(axis=1)
            elv, stb, flp = (ck[k] * RAD2DEG for k in ("elevator", "stabilizer", "flap"))
        # LED:AO, the trim panel's digital readout: the trim speed UO [kt] in INIT, the
        # turbulence's RMS sqrt(U:RMS) [m/s] in RUN
        if frame.drive == 0:
            led = np.asarray(st["u"]) / KT
        else:
            led = np.sqrt(np.maximum(np.asarray(air["u_rms"], dtype=float), 0.0))
        out.update(power_left=power_l, power_right=power_r, elevator_deg=elv,
                   stabilizer_deg=stb, flap_deg=flp, spoiler_deg=ck["speedbrake_deg"],
                   gear_lamp=lamps, led_ao=np.zeros(self.n) + led, ground=lamps.any(axis=1))

    def _analog(self, out, flags):
        """The normalised analog signals of the instrument panel; INSTSW = 0 cuts them off
        (§9)."""
        on = flags.get("INSTSW", 1) == 1
        raw = {"THEADI": out["adi_pitch_deg"], "PHIADI": out["adi_bank_deg"],
               "DEV:GS": out["gs_dots"], "DEV:LC": out["loc_dots"], "DME:AO": out["distance_nm"],
               "BALLIN": out["ball_angle"], "NEEDLE": out["turn_needle"], "NZ:AO": out["n_z"],
               "IAS:IN": out["ias_kt"], "ROC:IN": out["roc_ft_min"],
               "ALT:IN": out["alt_ind_ft"], "ALP:IN": out["alpha_ind_deg"],
               "AMX:IN": out["alpha_max_ind_deg"],
               "BET:IN": out["beta_ind_deg"], "GAM:IN": out["gamma_ind_deg"],
               "PWR:LH": out["power_left"], "PWR:RH": out["power_right"],
               "ELV:AO": out["elevator_deg"], "STB:AO": out["stabilizer_deg"],
               "USB:AO": out["flap_deg"], "SPB:AO": out["spoiler_deg"],
               "LED:AO": out["led_ao"]}
        names = list(raw)
        analog = clamp(columns([np.ravel(raw[k])[:self.n] / self.scale[k] for k in names]),
                       -1, 1) * (1.0 if on else 0.0)
        out.update(analog_names=names, analog=analog)

    def _imu(self, st, accel) -> dict:
        """sensor_msgs/Imu for ecosystem tools: body rates and specific force at the CG."""
        cr, sr = np.cos(st["phi"] / 2), np.sin(st["phi"] / 2)
        cp, sp = np.cos(st["theta"] / 2), np.sin(st["theta"] / 2)
        cy, sy = np.cos(st["psi"] / 2), np.sin(st["psi"] / 2)
        quat = columns([sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                        cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy])
        return {"orientation": quat, "angular_velocity": columns([st["p"], st["q"], st["r"]]),
                "linear_acceleration": columns([accel["a_x"], accel["a_y"], accel["a_z"]])}
