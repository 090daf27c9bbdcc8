#include "aimbot/hal/dds/ros2_bridge_yaml.hpp"

#include "aimbot/hal/dds/ros2_convert.hpp"
#include "aimbot/hal/error.hpp"

namespace aimbot::hal::dds {

void read_ros2_config(const io::CheckedYaml& y, Ros2Config& c) {
  c.enabled = y.boolean("enabled", c.enabled);
  c.bridge.domain_id = y.integer("domain_id", c.bridge.domain_id, 0, 232);
  c.bridge.namespace_prefix = y.string("namespace", c.bridge.namespace_prefix);
  if (ros2_topic_name(c.bridge.namespace_prefix, "scan").empty())
    throw input_error(y.file(), y.where("namespace"),
                      "'" + c.bridge.namespace_prefix + "' is not a ROS 2 namespace (tokens of [A-Za-z0-9_] separated by '/')");
  y.reject_unknown_keys();
}

}  // namespace aimbot::hal::dds
