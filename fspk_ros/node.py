"""The ecosystem view as a participant: at config/ros.yaml's publish rate (on frames whose
index is a multiple of the frame rate over it), /tf (odom -> base_link and the moving
joints), `odom` (nav_msgs/Odometry), `fix` (sensor_msgs/NavSatFix) and `joint_states`,
stamped with the frame's simulated time; once, /tf_static (map -> runway_ned, map -> odom,
the fixed joints) and `robot_description` (the URDF). docs/visualise.md."""
from __future__ import annotations

import numpy as np

from fspk_core.contract.protocol import ParticipantSpec
from fspk_core.data.aircraft import Constants
from fspk_core.runtime import ros
from fspk_core.assembly import sections as assembly
from fspk_core.assembly.sections import VIEW
from fspk_core.runtime.section import SectionNode
from fspk_core.contract.topics import frame_id, full

from .model import EcosystemModel, JOINTS, quaternion
from .urdf import joint_transform, joints, urdf

# what it publishes: standard messages, recorded as they come
STANDARD_OUTPUTS = ("odom", "fix", "joint_states", "robot_description", "/tf", "/tf_static")


class EcosystemNode(SectionNode):
    def __init__(self, namespace, participant, options, context):
        from geometry_msgs.msg import TransformStamped
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import JointState, NavSatFix
        from std_msgs.msg import String
        from tf2_msgs.msg import TFMessage

        options = {k: v for k, v in options.items() if k not in ("events", "frame_events")}

        def build(msg):
            c = Constants.from_lists(msg.aircraft, msg.source, msg.names, msg.values)
            return assembly.build(VIEW, c, options)
        super().__init__(EcosystemModel, namespace=namespace, build=build,
                         participant=participant, context=context, options=options)
        self._msgs = (TransformStamped, Odometry, JointState, NavSatFix, String, TFMessage)
        self.f = {name: frame_id(namespace, name) for name in (
            "map", "runway_ned", "odom", "base_link")}
        pub = self.create_publisher
        self.tf_pub = pub(TFMessage, "/tf", ros.VOLATILE_QOS)
        self.static_pub = pub(TFMessage, "/tf_static", ros.LATCHED_QOS)
        self.odom_pub = pub(Odometry, full(namespace, "odom"), ros.DATA_QOS)
        self.fix_pub = pub(NavSatFix, full(namespace, "fix"), ros.DATA_QOS)
        self.joint_pub = pub(JointState, full(namespace, "joint_states"), ros.DATA_QOS)
        self.urdf_pub = pub(String, full(namespace, "robot_description"), ros.LATCHED_QOS)
        self._prefix = frame_id(namespace, "x")[:-1]
        self._moving = []

    def _on_constants(self, msg):
        super()._on_constants(msg)
        if self.model is None or self._moving:
            return
        m = self.model
        all_joints = joints(m.c, m.s)
        self._moving = [j for j in all_joints if j.kind != "fixed"]
        static = [self._transform(0, self.f["map"], self.f["runway_ned"], np.zeros(3),
                                  quaternion(m.r_enu_ned)),
                  self._transform(0, self.f["map"], self.f["odom"], np.zeros(3),
                                  np.array([0.0, 0.0, 0.0, 1.0]))]
        for name, x in m.antennas.items():       # the ILS on the ground (§9.2), in runway_ned
            static.append(self._transform(0, self.f["runway_ned"], self._prefix + name,
                                          np.array([x, 0.0, 0.0]), np.array([0, 0, 0, 1.0])))
        for j in all_joints:
            if j.kind == "fixed":
                t, r = joint_transform(j)
                static.append(self._transform(0, self._prefix + j.parent,
                                              self._prefix + j.child, t, quaternion(r)))
        self.static_pub.publish(self._msgs[5](transforms=static))
        self.urdf_pub.publish(self._msgs[4](data=urdf(m.c, m.s, self._prefix)))

    def _transform(self, t_ns, parent, child, t, q):
        tf = self._msgs[0]()
        ros.stamp(tf.header, t_ns, parent)
        tf.child_frame_id = child
        tf.transform.translation.x, tf.transform.translation.y, tf.transform.translation.z = (
            float(v) for v in t)
        (tf.transform.rotation.x, tf.transform.rotation.y, tf.transform.rotation.z,
         tf.transform.rotation.w) = (float(v) for v in q)
        return tf

    def after_frame(self, frame, t_ns: int):
        view = self.model.view
        every = max(1, int(round(1.0 / (self.model.s["publish_rate_hz"] * frame.dt))))
        if not view or frame.k % every:
            return
        _, odometry, joint_state, nav_sat_fix, _, tf_message = self._msgs
        tfs = [self._transform(t_ns, self.f["odom"], self.f["base_link"], view["position"],
                               view["orientation"])]
        angles = dict(zip(JOINTS, view["joints"]))
        for j in self._moving:
            t, r = joint_transform(j, angles[j.name])
            tfs.append(self._transform(t_ns, self._prefix + j.parent, self._prefix + j.child,
                                       t, quaternion(r)))
        self.tf_pub.publish(tf_message(transforms=tfs))
        od = odometry()
        ros.stamp(od.header, t_ns, self.f["odom"])
        od.child_frame_id = self.f["base_link"]
        p, q = view["position"], view["orientation"]
        od.pose.pose.position.x, od.pose.pose.position.y, od.pose.pose.position.z = map(float, p)
        (od.pose.pose.orientation.x, od.pose.pose.orientation.y, od.pose.pose.orientation.z,
         od.pose.pose.orientation.w) = map(float, q)
        tw = od.twist.twist
        tw.linear.x, tw.linear.y, tw.linear.z = map(float, view["linear"])
        tw.angular.x, tw.angular.y, tw.angular.z = map(float, view["angular"])
        self.odom_pub.publish(od)
        fix = nav_sat_fix()
        ros.stamp(fix.header, t_ns, self.f["base_link"])
        fix.status.status, fix.status.service = 0, 1          # a fix, GPS
        fix.latitude, fix.longitude, fix.altitude = view["fix"]
        self.fix_pub.publish(fix)
        js = joint_state()
        ros.stamp(js.header, t_ns, self.f["base_link"])
        js.name = [self._prefix + n for n in JOINTS]
        js.position = [float(v) for v in view["joints"]]
        self.joint_pub.publish(js)


def make_node(namespace, participant, options, context):
    return EcosystemNode(namespace, participant, options, context)


def participant_spec(participant, options):
    return ParticipantSpec(participant, tuple(EcosystemModel.inputs), STANDARD_OUTPUTS)
