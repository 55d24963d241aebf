"""A picture of a run made from its bag alone: the aircraft's path and attitude as /tf gives
them, in the map frame, with the runway from /tf_static (docs/visualise.md).

    .venv/bin/python tools/tf_picture.py runs/<run> docs/img/visualise.png [--every-s 4]
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fspk_core.recording.bag import deserialize, read_messages  # noqa: E402


def matrix(q) -> np.ndarray:
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bag")
    ap.add_argument("out")
    ap.add_argument("--every-s", type=float, default=4.0)
    a = ap.parse_args()
    poses, runway, config = [], None, {}
    for topic, _, raw in read_messages(Path(a.bag)):
        if topic == "/tf":
            for tf in deserialize(raw, "tf2_msgs/msg/TFMessage").transforms:
                if tf.child_frame_id.endswith("/base_link"):
                    t = tf.header.stamp.sec + 1e-9 * tf.header.stamp.nanosec
                    p = tf.transform.translation
                    poses.append((t, np.array([p.x, p.y, p.z]), matrix(tf.transform.rotation)))
        elif topic == "/tf_static":
            for tf in deserialize(raw, "tf2_msgs/msg/TFMessage").transforms:
                if tf.child_frame_id.endswith("/runway_ned"):
                    runway = matrix(tf.transform.rotation)
        elif topic.endswith("/run_config"):
            config = json.loads(deserialize(raw, "std_msgs/msg/String").data)
    poses.sort(key=lambda x: x[0])
    xyz = np.array([p for _, p, _ in poses])
    fig = plt.figure(figsize=(11, 6.5))
    ax = fig.add_subplot(projection="3d")
    ax.plot(*xyz.T, color="tab:blue", lw=1.5, label="base_link in map (from /tf)")
    # the aircraft as a fuselage line, a wing and a fin, every few seconds (FLU body axes)
    shape = {"fuselage": np.array([[14, 0, 0], [-15, 0, 0]]),
             "wing": np.array([[0, 15.3, 1.6], [0, -15.3, 1.6]]),
             "fin": np.array([[-13, 0, 0], [-14, 0, 6]])}
    scale, last = 6.0, -1e9
    for t, p, r in poses:
        if t - last < a.every_s:
            continue
        last = t
        for pts in shape.values():
            w = p + scale * (r @ pts.T).T
            ax.plot(*w.T, color="k", lw=1)
    if runway is not None:                       # 1500 m x 45 m from the threshold
        corners = np.array([[0, -22.5, 0], [1500, -22.5, 0], [1500, 22.5, 0], [0, 22.5, 0],
                            [0, -22.5, 0]])
        ax.plot(*(runway @ corners.T), color="tab:gray", lw=2, label="runway (/tf_static)")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_zlabel("up [m]")
    span = np.ptp(xyz[:, :2], axis=0).max()
    mid = xyz[:, :2].mean(axis=0)
    ax.set_xlim(mid[0] - span / 2, mid[0] + span / 2)
    ax.set_ylim(mid[1] - span / 2, mid[1] + span / 2)
    ax.set_zlim(0, max(xyz[:, 2].max() * 1.2, 10))
    ax.set_box_aspect((1, 1, 0.35))
    ax.view_init(elev=18, azim=-120)
    ax.set_title(f"{config.get('scenario_path', a.bag)}: the flight as TF shows it "
                 f"(aircraft drawn x{scale:g}, every {a.every_s:g} s)")
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out} ({len(poses)} poses)")


if __name__ == "__main__":
    main()
