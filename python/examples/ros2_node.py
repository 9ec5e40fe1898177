"""A ROS 2 control node around brio: it follows a target pose and publishes joint states at 60 Hz.

NEEDS A ROS 2 INSTALLATION (rclpy, geometry_msgs, sensor_msgs; e.g. ROS 2 Jazzy sourced in the
shell) and is therefore not run by the project's tests, which have no ROS. The same loop without
ROS is ur3e_pick_and_place.py beside this file, which the tests do run.

    source /opt/ros/jazzy/setup.bash
    python python/examples/ros2_node.py --ros-args -p urdf_path:=robots/ur3e/ur3e.urdf -p end_effector:=tool0

Subscribes to `target_pose` (geometry_msgs/PoseStamped, robot base frame) and publishes
`joint_states` (sensor_msgs/JointState, every movable joint, mimics included).
"""
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from sensor_msgs.msg import JointState

import brio

RATE = 60.0


class BrioNode(Node):
    def __init__(self):
        super().__init__("brio")
        urdf_path = self.declare_parameter("urdf_path", "robots/ur3e/ur3e.urdf").value
        end_effector = self.declare_parameter("end_effector", "tool0").value
        with open(urdf_path) as f:
            urdf = f.read()
        self.solver = brio.Solver(
            urdf=urdf,
            objectives=[
                brio.PositionMatch(name="reach", link=end_effector, weight=50),
                brio.OrientationMatch(name="orient", link=end_effector, weight=25),
                brio.PositionLiveliness(name="alive", link=end_effector, frequency=0.3, weight=5, goal=brio.Size(0.01, 0.01, 0.01)),
                brio.SmoothnessMacro(name="smooth", weight=10),
                brio.JointLimits(name="limits", weight=10),
                brio.CollisionAvoidance(name="avoid", weight=20),
            ],
        )
        self.goals = {}
        self.start = self.get_clock().now()
        self.publisher = self.create_publisher(JointState, "joint_states", 10)
        self.create_subscription(PoseStamped, "target_pose", self.on_target, 10)
        self.create_timer(1.0 / RATE, self.on_tick)

    def on_target(self, msg: PoseStamped):
        p, q = msg.pose.position, msg.pose.orientation
        # Goals persist in the solver once given: only new ones need sending.
        self.goals = {"reach": brio.Translation(p.x, p.y, p.z), "orient": brio.Rotation(q.x, q.y, q.z, q.w)}

    def on_tick(self):
        now = self.get_clock().now()
        try:
            state = self.solver.solve((now - self.start).nanoseconds * 1e-9, goals=self.goals)
        except brio.BrioError as e:  # e.g. a zero quaternion from a publisher: nothing changed
            self.get_logger().warning(f"{e.kind}: {e}")
            self.goals = {}
            return
        self.goals = {}
        msg = JointState()
        msg.header.stamp = now.to_msg()
        msg.name = list(state.joints)
        msg.position = list(state.joints.values())
        self.publisher.publish(msg)


def main():
    rclpy.init()
    node = BrioNode()
    try:
        rclpy.spin(node)
    finally:
        node.destroy_node()
        rclpy.shutdown()


if __name__ == "__main__":
    main()
