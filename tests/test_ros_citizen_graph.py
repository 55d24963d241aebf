"""fspk as a ROS 2 citizen (docs/visualise.md, docs/frame-protocol.md): TF consistent with the
state, Odometry, every frame_id named, parameters listed / set in a run / refused / replayed,
bag QoS for `ros2 bag play`, two aircraft on one domain, HOLD stopping /clock and STEP N.
Real processes over Fast DDS."""
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from fspk_core.recording.bag import deserialize, read_messages

pytestmark = pytest.mark.graph

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
SCENARIO = str(REPO / "examples" / "level_pulse_plugin.yaml")


def fspk(*args, **kw):
    return subprocess.Popen([BIN / "fspk", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kw)


def stamp_of(msg) -> tuple[int, int]:
    return msg.header.stamp.sec, msg.header.stamp.nanosec


def bag_types(bag: Path) -> dict:
    md = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    return {t["topic_metadata"]["name"]: t["topic_metadata"]
            for t in md["topics_with_message_count"]}


# the tests of the module-scoped run share a worker of `pytest -n` (make test)
TUNED_GROUP = pytest.mark.xdist_group("tuned_run")


@pytest.fixture(scope="module")
def tuned_run(tmp_path_factory):
    """A run whose law's gains are set to zero by a ROS client while it flies; then what a
    set_parameters of a bad value, or of a fixed option, answers."""
    import rclpy
    from rclpy.parameter import Parameter
    from rclpy.parameter_client import AsyncParameterClient

    from fspk_core.runtime import ros
    from fspk_core.testing.harness import private_domain
    import os
    os.environ["ROS_DOMAIN_ID"] = str(private_domain())
    out = tmp_path_factory.mktemp("tuned") / "run"
    run = fspk("run", SCENARIO, "--no-plots", "--out", str(out))
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("tuner", context=ctx)
    executor = ros.make_executor(ctx)
    executor.add_node(node)
    answers = {}
    clients = {name: AsyncParameterClient(node, name)
               for name in ("/fspk/wing_leveler", "/fspk/cockpit")}

    def call(client_name, future_of):
        future = future_of(clients[client_name])
        executor.spin_until_future_complete(future, timeout_sec=30)
        return future.result()
    try:
        assert all(c.wait_for_services(timeout_sec=60) for c in clients.values())
        answers["list"] = call("/fspk/wing_leveler", lambda c: c.list_parameters())
        answers["sim_time"] = call("/fspk/wing_leveler",
                                   lambda c: c.get_parameters(["use_sim_time"]))
        answers["subscribed"] = {name for name, _ in
                                 node.get_subscriber_names_and_types_by_node("wing_leveler",
                                                                             "/fspk")}
        answers["describe"] = call("/fspk/wing_leveler",
                                   lambda c: c.describe_parameters(["k_phi"]))
        answers["bad"] = call("/fspk/wing_leveler", lambda c: c.set_parameters(
            [Parameter("k_phi", Parameter.Type.STRING, "strong")]))
        answers["nan"] = call("/fspk/wing_leveler", lambda c: c.set_parameters(
            [Parameter("k_phi", Parameter.Type.DOUBLE, math.nan)]))
        answers["fixed"] = call("/fspk/cockpit", lambda c: c.set_parameters(
            [Parameter("flags", Parameter.Type.STRING, "{}")]))
        answers["set"] = call("/fspk/wing_leveler", lambda c: c.set_parameters(
            [Parameter("k_phi", Parameter.Type.DOUBLE, 0.0),
             Parameter("k_p", Parameter.Type.DOUBLE, 0.0)]))
        # bad service requests while it flies (issue #22's): refused, the run goes on
        from fspk_msgs.srv import Pulse, Wind
        for name, srv, request in (
                ("pulse", Pulse, Pulse.Request(kind=10, amplitude=1e12, width_s=1.0)),
                ("wind_frame", Wind, Wind.Request(north_kt=5.0, frame=2**63)),
                ("wind_speed", Wind, Wind.Request(north_kt=1e9))):
            client = node.create_client(srv, {"pulse": "/fspk/cockpit/pulse"}.get(
                name, "/fspk/airframe/wind"))
            assert client.wait_for_service(timeout_sec=30)
            for _ in range(600):             # until the section has its aircraft data
                future = client.call_async(request)
                executor.spin_until_future_complete(future, timeout_sec=30)
                answers[name] = future.result()
                if "not ready" not in answers[name].message:
                    break
    finally:
        executor.remove_node(node)
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
    run.communicate(timeout=300)
    return out, answers, json.loads((out / "summary.json").read_text())


@TUNED_GROUP
def test_parameters_are_listed_set_in_a_run_refused_and_replayed(tuned_run, tmp_path):
    out, answers, summary = tuned_run
    assert {"k_phi", "k_p", "use_sim_time"} <= set(answers["list"].result.names)
    # on simulated time, kept from its frame ticks: no /clock subscription of its own
    assert answers["sim_time"].values[0].bool_value is True
    assert "/fspk/frame" in answers["subscribed"] and "/clock" not in answers["subscribed"]
    d = answers["describe"].descriptors[0]
    assert d.type == 3 and not d.read_only and "next frame" in d.description
    assert not answers["bad"].results[0].successful
    assert "expected 'Type.DOUBLE'" in answers["bad"].results[0].reason
    assert "finite" in answers["nan"].results[0].reason
    assert not answers["fixed"].results[0].successful
    assert answers["set"].results[0].successful
    changed = [e for e in summary["events"] if e["kind"] == "parameter"]
    assert {k: v for e in changed for k, v in e["detail"].items()} == {"k_phi": 0.0, "k_p": 0.0}
    assert {e["source"] for e in changed} == {"wing_leveler"}
    # from that frame on, with its gains at zero, the law commands nothing
    from fspk_core.commands.record import load_recording
    f = max(e["frame"] for e in changed)
    scas = load_recording(out).frames["autopilot/scas"]
    wheel = {k: deserialize(raw, "fspk_msgs/msg/AutopilotCommand").wheel_deg
             for k, raw in scas.items()}
    assert all(w == 0.0 for k, w in wheel.items() if k >= f)
    r = subprocess.run([BIN / "fspk", "replay", str(out), "--inputs", "--no-plots", "--out",
                        str(tmp_path / "re")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "identical" in r.stdout, r.stdout + r.stderr


@TUNED_GROUP
@TUNED_GROUP
def test_bad_service_requests_are_refused_and_the_run_goes_on(tuned_run):
    out, answers, summary = tuned_run
    assert not answers["pulse"].ok and "amplitude" in answers["pulse"].message
    assert not answers["wind_frame"].ok and "ahead" in answers["wind_frame"].message
    assert not answers["wind_speed"].ok and "north_kt" in answers["wind_speed"].message
    assert summary["run_frames"] == 400 and summary["ok"] is not None
    assert not [e for e in summary["events"] if e["kind"] in ("pulse", "wind")
                and e["frame"] > 100 and e["source"] in ("cockpit", "airframe")
                and e["detail"].get("amplitude", 0) > 90]


@TUNED_GROUP
def test_tf_odometry_and_frame_ids_agree_with_the_state(tuned_run):
    """A point through TF equals the state's earth position; Odometry is the same pose; no
    stamped message has an empty frame_id; the URDF is recorded."""
    from fspk_ros.model import FRD_TO_FLU, ned_to_enu
    out, _, _ = tuned_run
    types = bag_types(out)
    states, tfs, odoms, static, empty = {}, {}, {}, None, set()
    for topic, t_ns, raw in read_messages(out):
        msg = deserialize(raw, types[topic]["type"])
        header = getattr(msg, "header", None)
        if header is not None and not header.frame_id:
            empty.add(topic)
        # by the messages' own stamps (simulated time): the bag writes topics that carry
        # no frame index as they arrive
        if topic == "/fspk/airframe/state":
            states[stamp_of(msg)] = msg
        elif topic == "/tf":
            assert all(tf.header.frame_id for tf in msg.transforms)
            tfs[stamp_of(msg.transforms[0])] = {tf.child_frame_id: tf for tf in msg.transforms}
        elif topic == "/tf_static":
            static = {tf.child_frame_id: tf for tf in msg.transforms}
        elif topic == "/fspk/odom":
            odoms[stamp_of(msg)] = msg
    assert not empty, empty
    assert {"fspk/runway_ned", "fspk/odom", "fspk/base_link_frd", "fspk/eye_point",
            "fspk/wing_tip_left", "fspk/gs_antenna", "fspk/loc_antenna"} <= set(static)
    assert static["fspk/loc_antenna"].transform.translation.x == 3652.0
    assert static["fspk/runway_ned"].header.frame_id == "map"
    stamp = sorted(states)[300]
    s, tf, od = states[stamp], tfs[stamp]["fspk/base_link"], odoms[stamp]
    assert tf.header.frame_id == "fspk/odom" and od.child_frame_id == "fspk/base_link"

    def matrix(q):
        x, y, z, w = q.x, q.y, q.z, q.w
        return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    # the eye point: through TF (map <- odom <- base_link <- base_link_frd <- eye_point),
    # then map -> runway_ned, against the state's own CG position and direction cosines
    eye = static["fspk/eye_point"].transform.translation
    p_frd = np.array([eye.x, eye.y, eye.z])
    t = tf.transform.translation
    p_map = np.array([t.x, t.y, t.z]) + matrix(tf.transform.rotation) @ FRD_TO_FLU @ p_frd
    r_enu_ned = matrix(static["fspk/runway_ned"].transform.rotation)
    assert r_enu_ned == pytest.approx(ned_to_enu(100.0), abs=1e-9)
    p_ned = r_enu_ned.T @ p_map
    dcm = np.array([[s.l1, s.l2, s.l3], [s.m1, s.m2, s.m3], [s.n1, s.n2, s.n3]])
    expected = np.array([s.x_e, s.y_e, s.z_e]) + dcm @ p_frd
    assert p_ned == pytest.approx(expected, abs=1e-6)
    assert [od.pose.pose.position.x, od.pose.pose.position.y, od.pose.pose.position.z] == \
        pytest.approx([t.x, t.y, t.z])
    assert od.twist.twist.linear.x == pytest.approx(s.u) and \
        od.twist.twist.linear.z == pytest.approx(-s.w)


@TUNED_GROUP
def test_a_heartbeat_per_participant_in_simulated_time(tuned_run):
    out, _, summary = tuned_run
    beats = [deserialize(raw, "diagnostic_msgs/msg/DiagnosticArray")
             for _, _, raw in read_messages(out, ["/diagnostics"])]
    beats = [b for b in beats if any(s.name == "fspk/airframe" and s.level in (0, b"\x00")
                                     for s in b.status)]
    assert len(beats) >= int(summary["frames"] * 0.02) - 1          # one a simulated second
    status = {s.name: {kv.key: kv.value for kv in s.values} for s in beats[-1].status}
    assert {"fspk/airframe", "fspk/wing_leveler", "fspk/recorder", "fspk/ros"} <= set(status)
    assert float(status["fspk/airframe"]["frames_per_s"]) > 0
    assert float(status["fspk/airframe"]["compute_ms_max"]) > 0
    assert beats[-1].header.frame_id == "fspk/runway_ned"
    stamps = [b.header.stamp.sec + 1e-9 * b.header.stamp.nanosec for b in beats]
    assert stamps == sorted(stamps) and stamps[-1] <= summary["frames"] * 0.02


@TUNED_GROUP
def test_the_bag_offers_each_topics_qos_as_rosbag2_writes_it(tuned_run):
    from rosbags.interfaces import QosDurability
    from rosbags.rosbag2 import Reader
    out, _, _ = tuned_run
    md = bag_types(out)
    frame = md["/fspk/frame"]["offered_qos_profiles"][0]
    assert frame["durability"] == "transient_local" and frame["depth"] == 256
    assert frame["reliability"] == "reliable" and frame["history"] == "keep_last"
    with Reader(out) as reader:                      # parsed back by rosbags
        qos = {c.topic: c.ext.offered_qos_profiles[0] for c in reader.connections}
    assert all(qos.values())
    assert qos["/fspk/airframe/state"].durability == QosDurability.TRANSIENT_LOCAL
    assert qos["/clock"].durability == QosDurability.VOLATILE
    assert qos["/tf_static"].depth == 1


def test_two_aircraft_share_a_domain_each_in_its_namespace(tmp_path):
    runs = [fspk("run", SCENARIO, "--composed", "--no-plots", "--namespace", ns, "--out",
                 str(tmp_path / ns.strip("/"))) for ns in ("/ac1", "/ac2")]
    for r in runs:
        _, err = r.communicate(timeout=300)
        assert r.returncode == 0, err
    for ns in ("ac1", "ac2"):
        other = "ac2" if ns == "ac1" else "ac1"
        topics = bag_types(tmp_path / ns)
        assert f"/{ns}/airframe/state" in topics and f"/{ns}/clock" in topics
        assert not any(t.startswith(f"/{other}/") for t in topics)
        frames = [m for m in read_messages(tmp_path / ns, [f"/{ns}/frame"])]
        summary = json.loads((tmp_path / ns / "summary.json").read_text())
        assert len(frames) == summary["frames"] > summary["run_frames"]   # INIT and RUN
        static = [deserialize(raw, "tf2_msgs/msg/TFMessage")
                  for _, _, raw in read_messages(tmp_path / ns, ["/tf_static"])]
        # /tf_static is everyone's (ROS's multi-robot practice): the prefixes keep them apart
        assert ns in {tf.child_frame_id.split("/")[0] for m in static for tf in m.transforms}


def test_hold_stops_the_clock_and_step_advances_exactly_n_frames():
    """HOLD at RUN frame 10; five HOLD frames later STEP 3; then RESUME. Simulated time and
    /clock stand still in HOLD, the three steps are three RUN frames, and --duration's RUN
    frames are all flown."""
    from fspk_msgs.msg import Frame
    from fspk_msgs.srv import ClockControl
    from rclpy.node import Node
    from rosgraph_msgs.msg import Clock

    from fspk_core.runtime import ros
    from fspk_core.testing import Harness, NodeSpec, Script

    class Operator(Node):
        def __init__(self, ns, ctx):
            super().__init__("operator", context=ctx)
            self.client = self.create_client(ClockControl, f"{ns}/clock/control")
            self.create_subscription(Frame, f"{ns}/frame", self.tick, ros.PROTOCOL_QOS)
            self.plan = [("run", 10, ClockControl.Request.HOLD),
                         ("hold", 5, ClockControl.Request.STEP),
                         ("hold", 5, ClockControl.Request.RESUME)]
            self.count, self.last = 0, None

        def tick(self, msg):
            mode = "hold" if msg.mode == Frame.MODE_HOLD else "run"
            if mode != self.last:
                self.count, self.last = 0, mode
            self.count += 1
            if self.plan and (mode, self.count) == self.plan[0][:2]:
                command = self.plan.pop(0)[2]
                self.client.call_async(ClockControl.Request(command=command, steps=3))

    h = Harness(NodeSpec("scas", "scas"), watchers=[Operator], scripts=[
        Script("airframe/state", lambda k, seen: {"p": 0.01})])
    out = h.run(frames=41)                       # 1 INIT + 40 RUN frames
    frames = out["frame"]
    modes = "".join("H" if f.mode == 2 else "R" if f.mode == 1 else "I" for f in frames)
    stretch = modes.strip("I").split("H")
    runs = [len(s) for s in stretch if s]
    assert runs[1] == 3, modes                   # STEP 3: three RUN frames between HOLDs
    assert modes.count("R") == 40, modes         # --duration counts RUN time
    t = [f.t for f in frames]
    for i, m in enumerate(modes):
        if m == "H":
            assert t[i] == t[i - 1]              # simulated time stands still
        elif i:
            assert t[i] == pytest.approx(t[i - 1] + 0.02)
    clock = [deserialize(raw, "rosgraph_msgs/msg/Clock").clock for topic, raw in
             h.other_messages if topic == "/clock"]
    seconds = [c.sec + 1e-9 * c.nanosec for c in clock]
    assert seconds == sorted(seconds) and max(seconds) == pytest.approx(t[-1])
    assert max(seconds) == pytest.approx(0.02 * 40)


@TUNED_GROUP
def test_the_shipped_foxglove_layout_and_rviz_config_name_what_the_bag_has(tuned_run):
    """Every topic, field path and frame config/viz/ refers to is in a run's bag (no GUI
    here to open them: docs/visualise.md)."""
    out, _, _ = tuned_run
    topics = set(bag_types(out))
    layout = json.loads((REPO / "config" / "viz" / "foxglove_layout.json").read_text())
    referred, frames = set(), set()
    for panel in layout["configById"].values():
        for path in panel.get("paths", []):
            referred.add(path["value"].split(".")[0])
        referred.update(panel.get("topics", {}))
        for layer in panel.get("layers", {}).values():
            if "topic" in layer:
                referred.add(layer["topic"])
            if "frameId" in layer:
                frames.add(layer["frameId"])
        if "followTf" in panel:
            frames.add(panel["followTf"])
        if "topicToRender" in panel:
            referred.add(panel["topicToRender"])
    rviz = yaml.safe_load((REPO / "config" / "viz" / "fspk.rviz").read_text())
    manager = rviz["Visualization Manager"]
    frames.add(manager["Global Options"]["Fixed Frame"])
    frames.add(manager["Views"]["Current"]["Target Frame"])
    for display in manager["Displays"]:
        for key in ("Description Topic", "Topic"):
            if key in display:
                referred.add(display[key]["Value"])
    assert referred and referred <= topics, referred - topics
    tf_frames = {"map"}
    for _, _, raw in read_messages(out, ["/tf", "/tf_static"]):
        for tf in deserialize(raw, "tf2_msgs/msg/TFMessage").transforms:
            tf_frames |= {tf.header.frame_id, tf.child_frame_id}
    assert frames <= tf_frames, frames - tf_frames


def test_a_node_clock_from_frames_keeps_use_sim_time_without_a_clock_subscription():
    """ros.clock_from_frames / set_sim_time on a real rclpy node: the clock reads the time
    set, use_sim_time false gives wall time and true the simulated time again, and the node
    never subscribes to /clock."""
    import rclpy
    from rclpy.parameter import Parameter

    from fspk_core.runtime import ros
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        node = rclpy.create_node("timed", context=ctx, **ros.node_options("/fspk"))
        assert [s.topic_name for s in node.subscriptions] == ["/clock"]   # rclpy's own
        ros.clock_from_frames(node)
        assert not list(node.subscriptions)
        ros.set_sim_time(node, 12_340_000_000)
        assert node.get_clock().now().nanoseconds == 12_340_000_000
        node.set_parameters([Parameter("use_sim_time", Parameter.Type.BOOL, False)])
        assert node.get_clock().now().nanoseconds > 1_600_000_000 * 10 ** 9   # wall time
        node.set_parameters([Parameter("use_sim_time", Parameter.Type.BOOL, True)])
        assert node.get_clock().now().nanoseconds == 12_340_000_000
        assert not list(node.subscriptions)
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)
