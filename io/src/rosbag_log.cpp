// ROS 1 bag reading through Debian's rosbag_storage (see laser_log.hpp).
//
// Why rosbag_storage + the generated message headers (libsensor-msgs-dev,
// libnav-msgs-dev) and not our own byte parser: rosbag_storage handles the
// bag format (chunks, bz2/lz4, index) and MessageInstance::instantiate<T>()
// refuses a message whose datatype or md5sum differs from the definition we
// compiled against, and the generated deserializers bounds-check every read
// (ros::serialization::StreamOverrunException). A hand-written decoder would
// have neither check. Every exception from the library becomes InputError.
//
// One gap remains in rosbag_storage: it trusts the bag's framing. A corrupt
// message offset in an INDEX_DATA record makes it read outside the
// decompressed chunk (SIGSEGV in Bag::readHeaderFromBuffer: overwriting random
// bytes of the Intel bag, 300 trials, crashed it 23 times, every time in such
// a record); the fuzzers (tests/fuzz) found more: a header field longer than
// its header (heap overflow in ros::Header::parse), an index_pos inside a
// record (a 4 GB allocation, then an assert), a garbled first line taken for
// v2.0. Corrupt compressed data is caught by the bz2 checksum and truncation
// by rosbag itself. check_framing closes the gap before rosbag opens the
// file: it walks only the record framing, never decodes a message. Inside a
// message, a corrupt array length is refused by RebindAllocator
// (ros1_messages.hpp).
#include <rosbag/bag.h>
#include <rosbag/constants.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string_view>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/io/laser_log.hpp"
#include "ros1_messages.hpp"
#include "rosbag_framing.hpp"

namespace aimbot::io {
namespace {

using detail::check_connections;
using detail::DecodeLimit;
using detail::OdomMsg;
using detail::ScanMsg;

std::string where(const std::string& topic, std::size_t index) {
  return "message " + std::to_string(index) + " on " + topic;
}

double yaw_of(const OdomMsg& m) {
  const auto& q = m.pose.pose.orientation;
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

void add_scan(const std::string& path, const std::string& topic, std::size_t index, const ScanMsg& m, LaserLog& log) {
  if (m.ranges.empty()) throw input_error(path, where(topic, index), "scan has no beams");
  LaserLogRecord r;
  const double stamp = m.header.stamp.toSec();
  if (!std::isfinite(stamp) || stamp <= 0.0) throw input_error(path, where(topic, index), "bad header stamp");
  r.scan = scan_fields(m, stamp);
  hal::LaserScan& s = r.scan;
  for (float& v : s.ranges_m) {
    if (std::isnan(v) || v < 0.0f) {
      v = std::numeric_limits<float>::quiet_NaN();
      ++log.invalid_beams;
    } else if (v >= s.range_max_m) {
      v = std::numeric_limits<float>::infinity();  // the Intel bag writes 81.83 m for "no return"
    }
  }
  log.records.push_back(std::move(r));
}

void add_odom(const std::string& path, const std::string& topic, std::size_t index, const OdomMsg& m, LaserLog& log) {
  StampedPose2 o;
  o.stamp = m.header.stamp.toSec();
  o.pose = hal::Pose2{m.pose.pose.position.x, m.pose.pose.position.y, yaw_of(m)};
  if (!std::isfinite(o.stamp) || !std::isfinite(o.pose.x_m) || !std::isfinite(o.pose.y_m) ||
      !std::isfinite(o.pose.yaw_rad))
    throw input_error(path, where(topic, index), "non-finite stamp or pose");
  if (std::abs(o.pose.x_m) > kMaxLogPositionM || std::abs(o.pose.y_m) > kMaxLogPositionM)
    throw input_error(path, where(topic, index), "odometry position beyond 1000 km: a corrupt message");
  log.odometry.push_back(o);
}

LaserLog read_bag(const std::string& path, const std::string& scan_topic, const std::string& odom_topic,
                  double max_odom_gap_s) {
  // Before any open: a FIFO would block, /dev/zero be walked for ever.
  require_regular_file(path, "ROS bag");
  detail::check_framing(path);
  rosbag::Bag bag;
  bag.open(path, rosbag::bagmode::Read);
  rosbag::View view(bag);  // not const: its accessors are not
  check_connections<ScanMsg>(path, view, scan_topic);
  check_connections<OdomMsg>(path, view, odom_topic);

  LaserLog log;
  std::size_t scan_index = 0;
  std::size_t odom_index = 0;
  for (const rosbag::MessageInstance& m : view) {
    const std::string& topic = m.getTopic();
    if (topic == scan_topic) {
      const DecodeLimit limit(m.size());
      const boost::shared_ptr<ScanMsg> msg = m.instantiate<ScanMsg>();
      if (!msg) throw input_error(path, where(topic, scan_index), "cannot be read as " + m.getDataType());
      add_scan(path, topic, scan_index++, *msg, log);
    } else if (topic == odom_topic) {
      const DecodeLimit limit(m.size());
      const boost::shared_ptr<OdomMsg> msg = m.instantiate<OdomMsg>();
      if (!msg) throw input_error(path, where(topic, odom_index), "cannot be read as " + m.getDataType());
      add_odom(path, topic, odom_index++, *msg, log);
    } else {
      ++log.skipped_messages;
    }
  }
  if (log.records.empty()) {
    std::set<std::string> topics;
    for (const rosbag::ConnectionInfo* c : view.getConnections()) topics.insert(c->topic);
    std::string list;
    for (const std::string& t : topics) list += (list.empty() ? "" : ", ") + t;
    throw input_error(path, "", "no sensor_msgs/LaserScan on " + scan_topic + " (topics: " + list + ")");
  }

  // The view is in bag (receive) time; interpolation needs header-stamp order.
  std::stable_sort(log.odometry.begin(), log.odometry.end(),
                   [](const StampedPose2& a, const StampedPose2& b) { return a.stamp < b.stamp; });
  for (LaserLogRecord& r : log.records) {
    const std::optional<hal::Pose2> p = interpolate_odometry(log.odometry, r.scan.stamp, max_odom_gap_s);
    r.has_odom = p.has_value();
    if (p) r.odom = *p;
  }
  return log;
}

}  // namespace

LaserLog read_rosbag_log(const std::string& path, const std::string& scan_topic, const std::string& odom_topic,
                         double max_odom_gap_s) {
  return detail::guarded_bag_read(path, [&] { return read_bag(path, scan_topic, odom_topic, max_odom_gap_s); });
}

}  // namespace aimbot::io
