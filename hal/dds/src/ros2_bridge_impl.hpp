// Private to hal/dds/src: the DDS entities behind Ros2Bridge and the
// helpers its two .cpp files share. The only header of ours that includes
// Cyclone DDS; it is not installed or included outside this folder.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <dds/dds.h>

#include "aimbot/hal/dds/ros2_bridge.hpp"

namespace aimbot::hal::dds {

struct Ros2Bridge::Impl {
  Ros2BridgeOptions options;
  dds_entity_t participant = 0;
  dds_entity_t scan_writer = 0;
  dds_entity_t cloud_writer = 0;
  dds_entity_t odom_writer = 0;
  dds_entity_t tf_writer = 0;
  dds_entity_t tf_static_writer = 0;
  dds_entity_t map_writer = 0;
  dds_entity_t cmd_vel_reader = 0;
  dds_entity_t goal_reader = 0;
  std::map<std::string, StaticTransform> static_transforms;  // by child frame
  std::uint64_t rejected_cmd_vel = 0;
  std::uint64_t rejected_goal_pose = 0;
  std::uint64_t write_failures = 0;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (participant > 0) dds_delete(participant);  // deletes every child entity
  }

  // dds_write, counting a failure instead of throwing.
  void write(dds_entity_t writer, const void* sample) {
    if (dds_write(writer, sample) < 0) ++write_failures;
  }
};

}  // namespace aimbot::hal::dds
