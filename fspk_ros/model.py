"""The ecosystem view's model: from the airframe state, the controls and the gear, the
poses of REP 103/105's frames, the odometry, the geographic fix and the joint positions.
Plain numpy, no ROS (the node, fspk_ros/node.py, turns it into messages).

Frames (fspk_core/contract/topics.py): map (ENU, at the runway threshold) -> runway_ned (the
report's earth axes, x along the centre line at the runway heading) and -> odom (= map) ->
base_link (FLU) -> base_link_frd (the report's body axes) -> the fixed points and joints.
"""
from __future__ import annotations

import numpy as np

from fspk_core.data.files import read_document
from fspk_core.contract.model import FrameInfo, SectionModel
from fspk_core.contract.protocol import InputSpec
from fspk_core.data.aircraft import Constants, DataError
from fspk_core.paths import CONFIG

# The moving joints of the URDF (fspk_ros/urdf.py) and what drives each.
JOINTS = ("elevator", "aileron_left", "aileron_right", "rudder", "flap_left", "flap_right",
          "gear_nose", "gear_left", "gear_right")
FRD_TO_FLU = np.diag([1.0, -1.0, -1.0])          # the same in both directions


def load_settings(site: dict | None = None) -> dict:
    s = read_document(CONFIG / "ros.yaml", DataError)
    s["site"] = {**s["site"], **(site or {})}
    return s


def ned_to_enu(heading_deg: float) -> np.ndarray:
    """The rotation taking runway_ned coordinates to map (ENU): the runway's x axis points
    along heading (clockwise from north), its y axis to the right, z down."""
    h = np.radians(heading_deg)
    north = np.array([np.cos(h), np.sin(h)])      # runway x in (north, east)
    right = np.array([-np.sin(h), np.cos(h)])     # runway y in (north, east)
    # ENU rows: east, north, up
    return np.array([[north[1], right[1], 0.0],
                     [north[0], right[0], 0.0],
                     [0.0, 0.0, -1.0]])


def quaternion(r: np.ndarray) -> np.ndarray:
    """(x, y, z, w) of a rotation matrix (Shepperd's method, w >= 0)."""
    m = np.asarray(r, dtype=float)
    tr = np.trace(m)
    if tr > 0:
        s = 2.0 * np.sqrt(1.0 + tr)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
        q[i], q[j], q[k] = s / 4, (m[j, i] + m[i, j]) / s, (m[k, i] + m[i, k]) / s
    q = np.array(q)
    return q if q[3] >= 0 else -q


class EcosystemModel(SectionModel):
    """Inputs of frame k -> `view`: the base_link pose in map, its twist, the geographic fix
    and the joint positions of frame k. It publishes no topic of the report's: the node
    makes standard messages of the view (STANDARD_OUTPUTS)."""
    name = "ros"
    inputs = (InputSpec("state", "airframe/state", 0),
              InputSpec("controls", "cockpit/controls", 0),
              InputSpec("gear", "gear/loads", 0))
    state_attrs = ("view",)

    def __init__(self, constants: Constants, n: int = 1, site: dict | None = None,
                 instruments: dict | None = None):
        from fspk_instruments.model import load_settings as instrument_settings
        self.c = constants
        self.n = n
        self.s = load_settings(site)
        ils = {**instrument_settings(), **(instruments or {})}
        # the ground antennas of the ILS (9.2.3)-(9.2.5), on the centre line
        self.antennas = {"gs_antenna": float(ils["glide_slope_x_m"]),
                         "loc_antenna": float(ils["localizer_x_m"])}
        self.r_enu_ned = ned_to_enu(self.s["site"]["heading_deg"])
        self.view: dict = {}

    def step(self, frame: FrameInfo, inputs: dict) -> dict:
        st, ct, gr = inputs["state"], inputs["controls"], inputs["gear"]
        v = {k: float(np.ravel(st[k])[0]) for k in (
            "x_e", "y_e", "z_e", "u", "v", "w", "p", "q", "r", "l1", "l2", "l3", "m1", "m2",
            "m3", "n1", "n2", "n3")}
        r_ned_frd = np.array([[v["l1"], v["l2"], v["l3"]], [v["m1"], v["m2"], v["m3"]],
                              [v["n1"], v["n2"], v["n3"]]])
        r_map_flu = self.r_enu_ned @ r_ned_frd @ FRD_TO_FLU
        position = self.r_enu_ned @ np.array([v["x_e"], v["y_e"], v["z_e"]])
        # REP 103: the twist in the child frame (base_link, FLU)
        self.view = {"position": position, "orientation": quaternion(r_map_flu),
                     "linear": FRD_TO_FLU @ np.array([v["u"], v["v"], v["w"]]),
                     "angular": FRD_TO_FLU @ np.array([v["p"], v["q"], v["r"]]),
                     "fix": self._fix(position), "joints": self._joints(ct, gr)}
        return {}

    def _fix(self, enu: np.ndarray) -> tuple[float, float, float]:
        """The flat-earth position about the site as latitude, longitude and altitude."""
        site, radius = self.s["site"], self.s["earth_radius_m"]
        lat0 = np.radians(site["latitude_deg"])
        lat = site["latitude_deg"] + np.degrees(enu[1] / radius)
        lon = site["longitude_deg"] + np.degrees(enu[0] / (radius * np.cos(lat0)))
        return (float(lat), float(lon), float(site["elevation_m"] + enu[2]))

    @staticmethod
    def _joints(ct, gr) -> list[float]:
        """Surface angles [rad] about the URDF's hinge axes and oleo strokes [m]."""
        f = {k: float(np.ravel(ct[k])[0]) for k in ("elevator", "aileron", "rudder", "flap")}
        oleo = np.ravel(gr["oleo"])[:3]
        return [f["elevator"], f["aileron"], -f["aileron"], f["rudder"], f["flap"],
                f["flap"], *(float(x) for x in oleo)]
