// dds_peer's field-by-field checks of what Ros2Bridge published, against
// dds_expected.hpp, on the peer's own idlc types (with XTypes information).
// Each check appends one line per mismatch to `failures`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace aimbot::dds_test {

using Failures = std::vector<std::string>;

void check_scan(const sensor_msgs_msg_dds__LaserScan_& m, Failures& failures);
// The serialized rt/scan sample with its 4-byte encapsulation header, decoded
// by hand as plain little-endian CDR (ROS 2's wire layout), not through idlc.
void check_scan_cdr(const std::vector<std::uint8_t>& bytes, Failures& failures);
void check_odometry(const nav_msgs_msg_dds__Odometry_& m, Failures& failures);
void check_tf(const tf2_msgs_msg_dds__TFMessage_& m, Failures& failures);
void check_tf_static(const tf2_msgs_msg_dds__TFMessage_& m, Failures& failures);
void check_map(const nav_msgs_msg_dds__OccupancyGrid_& m, Failures& failures);
void check_cloud(const sensor_msgs_msg_dds__PointCloud2_& m, Failures& failures);

}  // namespace aimbot::dds_test
