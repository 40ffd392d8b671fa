#include "node_shell.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <std_msgs/String.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/exceptions.h>
#include <visualization_msgs/MarkerArray.h>

#include "ros_messages.hpp"

namespace foresight::ros_node {

namespace {

// tf2 refuses frame ids with a leading slash (tf1's spelling); accept both.
std::string frame_name(const std::string& frame) {
  return !frame.empty() && frame.front() == '/' ? frame.substr(1) : frame;
}

tf2::Transform to_tf2(const geometry_msgs::Transform& t) {
  return tf2::Transform(tf2::Quaternion(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w),
                        tf2::Vector3(t.translation.x, t.translation.y, t.translation.z));
}

constexpr double kWarnEveryS = 5.0;
// How long (wall clock) a cycle or a detection waits for a transform that is
// on its way: on a fast simulated clock the TF of a tick can arrive just
// after the /clock message that fires the cycle.
constexpr double kTransformWaitS = 0.02;

void pause_briefly() { ros::WallDuration(0.001).sleep(); }

}  // namespace

NodeShell::NodeShell(ros::NodeHandle node, ros::NodeHandle private_node, NodeParameters parameters,
                     robot::RobotLoop loop)
    : node_(std::move(node)),
      private_node_(std::move(private_node)),
      parameters_(std::move(parameters)),
      loop_(std::move(loop)),
      tf_listener_(tf_buffer_) {
  parameters_.map_frame = frame_name(parameters_.map_frame);
  parameters_.base_frame = frame_name(parameters_.base_frame);
  parameters_.person_frame = frame_name(parameters_.person_frame);
  goal_pub_ = node_.advertise<geometry_msgs::PoseStamped>("goal", 1);
  path_pub_ = node_.advertise<nav_msgs::Path>("path", 1);
  belief_pub_ = node_.advertise<visualization_msgs::MarkerArray>("belief", 1);
  state_pub_ = node_.advertise<std_msgs::String>("state", 1);
  if (parameters_.rotate_with_cmd_vel) cmd_vel_pub_ = node_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  // The map and the graph for RViz, once (latched), private so they never clash with a map_server's `map`.
  graph_pub_ = private_node_.advertise<visualization_msgs::MarkerArray>("graph", 1, true);
  map_pub_ = private_node_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  std_msgs::Header header;
  header.frame_id = parameters_.map_frame;
  header.stamp = ros::Time::now();
  graph_pub_.publish(graph_markers(loop_.map(), header));
  map_pub_.publish(to_grid_msg(loop_.map().grid, header));

  detections_sub_ = node_.subscribe("detections", 10, &NodeShell::on_detections, this);
  person_sub_ = node_.subscribe("person", 10, &NodeShell::on_person, this);
  reset_srv_ = node_.advertiseService("reset", &NodeShell::on_reset, this);
  if (parameters_.use_move_base) {
    move_base_ = std::make_unique<actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>>(
        node_, parameters_.move_base_action, false);
  }
  timer_ = node_.createTimer(ros::Duration(1.0 / parameters_.rate_hz), &NodeShell::on_cycle, this);
  ROS_INFO("foresight_node: %s session on %s, %zu nodes, one step every %.2f s, cycling at %.1f Hz (%s -> %s)",
           robot::to_string(loop_.options().session), loop_.options().artifact_path.c_str(), loop_.map().node_count(),
           loop_.step_seconds(), parameters_.rate_hz, parameters_.map_frame.c_str(), parameters_.base_frame.c_str());
}

std::optional<geometry_msgs::TransformStamped> NodeShell::lookup(const std::string& frame, const ros::Time& stamp) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(kTransformWaitS);
  for (;;) {
    try {
      return tf_buffer_.lookupTransform(parameters_.map_frame, frame, stamp);
    } catch (const tf2::ExtrapolationException& e) {
      // Not at the stamp: the nearest one may do, if it is recent enough.
      try {
        geometry_msgs::TransformStamped latest = tf_buffer_.lookupTransform(parameters_.map_frame, frame, ros::Time(0));
        if (latest.header.stamp.isZero() ||
            std::abs((stamp - latest.header.stamp).toSec()) <= loop_.options().max_pose_age_s) {
          return latest;
        }
      } catch (const tf2::TransformException&) {
      }
      if (ros::WallTime::now() < until) {  // perhaps on its way
        pause_briefly();
        continue;
      }
      loop_.reject(robot::RejectedInput::kStaleTransform);
      warn_rejected(frame + ": " + e.what());
    } catch (const tf2::TransformException& e) {
      loop_.reject(robot::RejectedInput::kUnknownFrame);
      warn_rejected("'" + frame + "': " + e.what());
    }
    return std::nullopt;
  }
}

std::optional<RobotPose> NodeShell::robot_pose_at(const ros::Time& stamp) {
  const std::optional<geometry_msgs::TransformStamped> t = lookup(parameters_.base_frame, stamp);
  if (!t) return std::nullopt;
  const geometry_msgs::Transform& g = t->transform;
  return RobotPose{g.translation.x, g.translation.y,
                   quaternion_to_yaw(g.rotation.x, g.rotation.y, g.rotation.z, g.rotation.w)};
}

void NodeShell::add_people(const std_msgs::Header& header, const std::vector<geometry_msgs::Pose>& poses) {
  const ros::Time stamp = header.stamp.isZero() ? ros::Time::now() : header.stamp;
  const std::string frame = frame_name(header.frame_id);
  std::optional<tf2::Transform> to_map;
  if (frame != parameters_.map_frame) {
    const std::optional<geometry_msgs::TransformStamped> t = lookup(frame, stamp);
    if (!t) return;
    to_map = to_tf2(t->transform);
  }
  const std::optional<RobotPose> robot = robot_pose_at(stamp);
  if (!robot) return;
  std::vector<Point2> people;
  people.reserve(poses.size());
  for (const geometry_msgs::Pose& pose : poses) {
    tf2::Vector3 p(pose.position.x, pose.position.y, pose.position.z);
    if (to_map) p = *to_map * p;
    people.push_back({p.x(), p.y()});
  }
  loop_.add_detections(stamp.toSec(), *robot, people);
  warn_rejected();
}

void NodeShell::on_detections(const geometry_msgs::PoseArray::ConstPtr& msg) { add_people(msg->header, msg->poses); }

void NodeShell::on_person(const geometry_msgs::PoseStamped::ConstPtr& msg) { add_people(msg->header, {msg->pose}); }

void NodeShell::on_cycle(const ros::TimerEvent& /*event*/) {
  const auto started = std::chrono::steady_clock::now();
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return;  // simulated time before the first /clock
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(kTransformWaitS);
  try {
    geometry_msgs::TransformStamped t;
    for (;;) {  // the latest pose; a stale one only after a short wait for a newer one
      t = tf_buffer_.lookupTransform(parameters_.map_frame, parameters_.base_frame, ros::Time(0));
      const bool fresh = t.header.stamp.isZero() || (now - t.header.stamp).toSec() <= loop_.options().max_pose_age_s;
      if (fresh || ros::WallTime::now() >= until) break;
      pause_briefly();
    }
    const geometry_msgs::Transform& g = t.transform;
    loop_.add_pose(
        t.header.stamp.isZero() ? now.toSec() : t.header.stamp.toSec(),
        {g.translation.x, g.translation.y, quaternion_to_yaw(g.rotation.x, g.rotation.y, g.rotation.z, g.rotation.w)});
  } catch (const tf2::TransformException&) {
    // No robot pose yet: the loop waits for one.
  }
  if (!parameters_.person_frame.empty()) {
    // A tracker's person frame: a detection whenever it has a newer, recent transform.
    try {
      const geometry_msgs::TransformStamped t =
          tf_buffer_.lookupTransform(parameters_.map_frame, parameters_.person_frame, ros::Time(0));
      if (t.header.stamp > last_person_frame_stamp_ &&
          (now - t.header.stamp).toSec() <= loop_.options().max_pose_age_s) {
        last_person_frame_stamp_ = t.header.stamp;
        if (const std::optional<RobotPose> robot = robot_pose_at(t.header.stamp)) {
          loop_.add_detections(t.header.stamp.toSec(), *robot,
                               {{t.transform.translation.x, t.transform.translation.y}});
        }
      }
    } catch (const tf2::TransformException&) {
      // Not tracked now: no look this cycle.
    }
  }
  const robot::LoopOutput out = loop_.tick(now.toSec());
  publish(out, now);
  warn_rejected();
  loop_.record_cycle(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
}

void NodeShell::publish(const robot::LoopOutput& out, const ros::Time& now) {
  std_msgs::Header header;
  header.frame_id = parameters_.map_frame;
  header.stamp = now;
  if (out.has_pose) {
    path_pub_.publish(to_path_msg(out.path, out.pose.heading_rad, header));
    if (out.goal_changed && out.goal) goal_pub_.publish(to_pose_msg(*out.goal, header));
    drive_move_base(out);
    if (parameters_.rotate_with_cmd_vel) {
      if (out.turn_rate_radps > 0.0 || turning_) {
        geometry_msgs::Twist twist;
        twist.angular.z = out.turn_rate_radps;
        cmd_vel_pub_.publish(twist);
      }
      turning_ = out.turn_rate_radps > 0.0;
    }
  }
  if (out.stepped && belief_pub_.getNumSubscribers() > 0) {
    belief_pub_.publish(belief_markers(loop_.map(), loop_.belief(), loop_.decision(), header));
  }
  std_msgs::String state;
  state.data = robot::to_json(loop_.state());
  state_pub_.publish(state);
}

void NodeShell::drive_move_base(const robot::LoopOutput& out) {
  if (!move_base_ || !out.goal_changed) return;
  if (!move_base_->isServerConnected()) {
    ROS_WARN_THROTTLE(kWarnEveryS, "foresight_node: no move_base action server at '%s' yet",
                      parameters_.move_base_action.c_str());
    return;
  }
  if (out.goal) {
    move_base_msgs::MoveBaseGoal goal;
    std_msgs::Header header;
    header.frame_id = parameters_.map_frame;
    header.stamp = ros::Time::now();
    goal.target_pose = to_pose_msg(*out.goal, header);
    move_base_->sendGoal(goal);
    move_base_goal_active_ = true;
  } else if (move_base_goal_active_) {
    move_base_->cancelGoal();  // observe, wait or finished: stand
    move_base_goal_active_ = false;
  }
}

void NodeShell::stop_motion() {
  if (move_base_ && move_base_goal_active_ && move_base_->isServerConnected()) move_base_->cancelGoal();
  move_base_goal_active_ = false;
  if (parameters_.rotate_with_cmd_vel && turning_) cmd_vel_pub_.publish(geometry_msgs::Twist());
  turning_ = false;
}

bool NodeShell::on_reset(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response) {
  loop_.reset();
  stop_motion();
  std_msgs::String state;
  state.data = robot::to_json(loop_.state());
  state_pub_.publish(state);
  response.success = true;
  response.message = std::string("a fresh ") + robot::to_string(loop_.options().session) + " session";
  ROS_INFO("foresight_node: reset: %s", response.message.c_str());
  return true;
}

void NodeShell::warn_rejected(const std::string& detail) {
  const robot::RejectedInputCounts& now = loop_.state().rejected;
  const ros::WallTime wall = ros::WallTime::now();
  for (std::size_t i = 0; i < robot::kRejectedInputKinds; ++i) {
    if (now.counts[i] == warned_.counts[i]) continue;
    if (!last_warned_[i].isZero() && (wall - last_warned_[i]).toSec() < kWarnEveryS) continue;
    const auto kind = static_cast<robot::RejectedInput>(i);
    ROS_WARN("foresight_node: dropped input (%s, %llu so far)%s%s", robot::to_string(kind),
             static_cast<unsigned long long>(now.counts[i]), detail.empty() ? "" : ": ", detail.c_str());
    warned_.counts[i] = now.counts[i];
    last_warned_[i] = wall;
  }
}

}  // namespace foresight::ros_node
