"""The aircraft as a URDF, and the transforms of its joints (docs/visualise.md).

One list of joints serves both: the URDF that rviz2 and Foxglove draw (`robot_description`)
and the transforms fspk_ros/node.py publishes for it (fixed joints on /tf_static, moving
ones — control surfaces, oleo strokes — on /tf), so the picture and TF cannot disagree.
Link names are unprefixed here; the node prefixes them with the aircraft's namespace.
Plain Python and numpy, no ROS.
"""
from __future__ import annotations

from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

import numpy as np

from fspk_core.data.aircraft import Constants, load_tables


@dataclass(frozen=True)
class Joint:
    name: str
    parent: str
    child: str
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    kind: str = "fixed"                       # fixed, revolute or prismatic
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    visual: str = ""                          # URDF <geometry> of the child, or none


def _box(x, y, z):
    return f'<box size="{x:g} {y:g} {z:g}"/>'


def joints(c: Constants, settings: dict) -> list[Joint]:
    """Every joint, in FLU under base_link (the report's FRD under base_link_frd)."""
    fus, wing = settings["fuselage"], settings["wing"]
    span, xh, zh, xv, zv = c["SPAN"], c["XH"], c["ZH"], c["XV"], c["ZV"]
    chord = wing["chord_m"]
    out = [Joint("body_frd", "base_link", "base_link_frd", (0, 0, 0), (np.pi, 0, 0)),
           Joint("fuselage", "base_link", "fuselage", (fus["nose_x_m"] - fus["length_m"] / 2,
                                                       0, 0), (0, np.pi / 2, 0),
                 visual=f'<cylinder radius="{fus["radius_m"]:g}" length="{fus["length_m"]:g}"/>'),
           Joint("wing", "base_link", "wing", (0, 0, c["ZWING"]),
                 visual=_box(chord, span, 0.4)),
           Joint("htail", "base_link", "htail", (-xh, 0, zh),
                 visual=_box(2.5, np.sqrt(c["SH"] * 5.0), 0.25)),
           Joint("vtail", "base_link", "vtail", (-xv, 0, zv / 2 + 0.5),
                 visual=_box(4.0, 0.3, zv)),
           Joint("elevator", "htail", "elevator", (-1.25, 0, 0), kind="revolute",
                 axis=(0, -1, 0), visual=_box(1.0, np.sqrt(c["SH"] * 5.0), 0.15)),
           Joint("rudder", "vtail", "rudder", (-2.0, 0, 0), kind="revolute", axis=(0, 0, 1),
                 visual=_box(1.2, 0.2, c["ZV"])),
           Joint("eye_point", "base_link_frd", "eye_point", (c["X:CP"], c["Y:CP"], c["Z:CP"]))]
    for side, y in (("left", 1.0), ("right", -1.0)):
        out += [Joint(f"aileron_{side}", "wing", f"aileron_{side}",
                      (-chord / 2, y * span * 0.4, 0), kind="revolute", axis=(0, -1, 0),
                      visual=_box(0.8, span * 0.2, 0.15)),
                Joint(f"flap_{side}", "wing", f"flap_{side}", (-chord / 2, y * span * 0.15, 0),
                      kind="revolute", axis=(0, -1, 0), visual=_box(1.2, span * 0.2, 0.15))]
    # the gear: each strut slides up by its oleo stroke (FRD z, down positive)
    for leg, key, y in (("nose", "N", 0.0), ("left", "L", c["LYGL"]), ("right", "R", c["LYGR"])):
        out.append(Joint(f"gear_{leg}", "base_link_frd", f"wheel_{leg}",
                         (c[f"LXG{key}"], y, c[f"LZG{key}"]), kind="prismatic", axis=(0, 0, -1),
                         visual=f'<cylinder radius="0.5" length="0.4"/>'))
    # the clearance points of the gear data (wing tips, nacelles, tail), moved to the CG as
    # the gear model moves them
    cg = np.array([c["XCG"], 0.0, c["ZCG"]])
    for name, xyz in load_tables(c.directory, "gear.json").points.items():
        out.append(Joint(name, "base_link_frd", name, tuple(float(v) for v in xyz + cg)))
    return out


def urdf(c: Constants, settings: dict, prefix: str = "") -> str:
    """The URDF of the aircraft; link names prefixed (the aircraft's namespace)."""
    links = {"base_link": ""} | {j.child: j.visual for j in joints(c, settings)}
    out = [f'<robot name={quoteattr(prefix + c.aircraft)}>']
    for name, visual in links.items():
        body = (f"<visual><geometry>{visual}</geometry><material name=\"grey\"><color "
                f"rgba=\"0.8 0.8 0.85 1\"/></material></visual>") if visual else ""
        out.append(f'  <link name={quoteattr(prefix + name)}>{body}</link>')
    for j in joints(c, settings):
        limit = ('<limit lower="-1" upper="1" effort="0" velocity="10"/>'
                 if j.kind != "fixed" else "")
        axis = f'<axis xyz="{" ".join(f"{v:g}" for v in j.axis)}"/>' if j.kind != "fixed" else ""
        out.append(f'  <joint name={quoteattr(prefix + j.name)} type="{j.kind}">'
                   f'<parent link={quoteattr(prefix + j.parent)}/>'
                   f'<child link={quoteattr(prefix + j.child)}/>'
                   f'<origin xyz="{" ".join(f"{v:g}" for v in j.xyz)}" '
                   f'rpy="{" ".join(f"{v:g}" for v in j.rpy)}"/>{axis}{limit}</joint>')
    out.append("</robot>")
    return "\n".join(out)


def rotation(rpy) -> np.ndarray:
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def joint_transform(j: Joint, position: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """(translation, rotation matrix) of the child in the parent at a joint position."""
    t, r = np.array(j.xyz, dtype=float), rotation(j.rpy)
    axis = np.array(j.axis, dtype=float)
    if j.kind == "prismatic":
        t = t + r @ axis * position
    elif j.kind == "revolute":
        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        r = r @ (np.eye(3) + np.sin(position) * k + (1 - np.cos(position)) * k @ k)
    return t, r
