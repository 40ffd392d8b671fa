#pragma once
// The ROS side of foresight_node: subscriptions, transforms, publishers, the
// `reset` service and the cycle timer around one robot::RobotLoop, which
// does the real work (runtime/include/foresight/runtime/robot/robot_loop.hpp).
// Names are relative to the node's namespace; the parameters are private
// (docs/ros.md).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "foresight/runtime/robot/robot_loop.hpp"
#include "node_parameters.hpp"

namespace foresight::ros_node {

class NodeShell {
 public:
  // `node` is the node's namespace, `private_node` its "~".
  NodeShell(ros::NodeHandle node, ros::NodeHandle private_node, NodeParameters parameters, robot::RobotLoop loop);

 private:
  void on_detections(const geometry_msgs::PoseArray::ConstPtr& msg);
  void on_person(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void on_cycle(const ros::TimerEvent& event);
  bool on_reset(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);

  // Looks up map_frame <- frame at stamp (the latest when stamp is zero). A
  // transform that is not there at stamp but within max_tf_age_s of it is
  // used, and one that is not there yet is waited for briefly (wall clock);
  // otherwise the input is refused and counted: kUnknownFrame for a frame TF
  // does not connect to the map, kStaleTransform for one too old.
  std::optional<geometry_msgs::TransformStamped> lookup(const std::string& frame, const ros::Time& stamp);
  // The robot's pose at stamp (map_frame <- base_frame).
  std::optional<RobotPose> robot_pose_at(const ros::Time& stamp);
  void add_people(const std_msgs::Header& header, const std::vector<geometry_msgs::Pose>& poses);
  void publish(const robot::LoopOutput& out, const ros::Time& now);
  void drive_move_base(const robot::LoopOutput& out);
  void stop_motion();
  // Logs what the loop refused since the last call, at most every 5 s per cause.
  void warn_rejected(const std::string& detail = {});

  ros::NodeHandle node_, private_node_;
  NodeParameters parameters_;
  robot::RobotLoop loop_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber detections_sub_, person_sub_;
  ros::Publisher goal_pub_, path_pub_, belief_pub_, state_pub_, cmd_vel_pub_, graph_pub_, map_pub_;
  ros::ServiceServer reset_srv_;
  ros::Timer timer_;
  std::unique_ptr<actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>> move_base_;
  bool move_base_goal_active_ = false;
  bool turning_ = false;
  ros::Time last_person_frame_stamp_;
  robot::RejectedInputCounts warned_;  // the counts at the last warning
  std::array<ros::WallTime, robot::kRejectedInputKinds> last_warned_{};
};

}  // namespace foresight::ros_node
