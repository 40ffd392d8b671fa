// foresight_node: find, follow, or find -> follow -> find a person on a ROS 1
// robot (docs/ros.md). Reads the private parameters, loads the session and
// hands it to the shell; a bad parameter or file is one fatal line and exit
// code 2.
#include <optional>

#include <ros/ros.h>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/robot/robot_loop.hpp"
#include "node_parameters.hpp"
#include "node_shell.hpp"

int main(int argc, char** argv) {
  using namespace foresight;
  ros::init(argc, argv, "foresight");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  std::optional<ros_node::NodeParameters> parameters;
  std::optional<robot::RobotLoop> loop;
  try {
    parameters = ros_node::read_parameters(private_node);
    loop = robot::RobotLoop::load(parameters->loop);
  } catch (const ros_node::ParameterError& e) {
    ROS_FATAL("foresight_node: %s", e.what());
    return 2;
  } catch (const ArtifactError& e) {
    ROS_FATAL("foresight_node: ~artifact: %s", e.what());
    return 2;
  } catch (const QTableFileError& e) {
    ROS_FATAL("foresight_node: ~policy: %s", e.what());
    return 2;
  } catch (const SessionError& e) {
    ROS_FATAL("foresight_node: %s", e.what());
    return 2;
  }
  ros_node::NodeShell shell(node, private_node, std::move(*parameters), std::move(*loop));
  ros::spin();
  return 0;
}
