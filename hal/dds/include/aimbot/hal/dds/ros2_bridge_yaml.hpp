// The `ros2:` block of a robot's YAML options:
//   ros2: {enabled: false, domain_id: 0, namespace: ""}
// Unknown keys are InputErrors naming the file and key (CheckedYaml).
#pragma once

#include "aimbot/hal/dds/ros2_bridge.hpp"
#include "aimbot/io/checked_yaml.hpp"

namespace aimbot::hal::dds {

struct Ros2Config {
  bool enabled = false;
  Ros2BridgeOptions bridge;
};

// Reads the keys of the block `y` (the mapping under `ros2:`) into c, keeping
// c's values for absent keys; checks ranges and the namespace's syntax and
// rejects unknown keys in the block.
void read_ros2_config(const io::CheckedYaml& y, Ros2Config& c);

}  // namespace aimbot::hal::dds
