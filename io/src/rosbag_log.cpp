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
// One gap remains in rosbag_storage: it trusts the message offsets in a
// bag's INDEX_DATA records and reads outside the decompressed chunk when one
// is corrupt (SIGSEGV in Bag::readHeaderFromBuffer). Overwriting random bytes
// of the Intel bag (300 trials) crashed it 23 times, every time in such a
// record; corrupt chunk data is caught by the bz2 checksum and truncation by
// rosbag itself. check_index_offsets closes that gap before rosbag opens the
// file: it walks only the record framing, never decodes a message.
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/constants.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <string_view>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/io/laser_log.hpp"

namespace aimbot::io {
namespace {

// Noetic-era generated headers name `ContainerAllocator::template
// rebind<T>::other`, which C++20 removed from std::allocator. This allocator
// still has it, so the official headers and serializers compile unchanged.
template <class T>
struct RebindAllocator : std::allocator<T> {
  RebindAllocator() = default;
  template <class U>
  RebindAllocator(const RebindAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = RebindAllocator<U>;
  };
};

using ScanMsg = sensor_msgs::LaserScan_<RebindAllocator<void>>;
using OdomMsg = nav_msgs::Odometry_<RebindAllocator<void>>;

std::uint32_t u32_le(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

std::uint32_t read_u32(std::ifstream& in, const std::string& path, std::uint64_t record_at) {
  unsigned char b[4];
  if (!in.read(reinterpret_cast<char*>(b), 4))
    throw input_error(path, "", "truncated bag: record at byte " + std::to_string(record_at) + " is cut off");
  return u32_le(b);
}

// Value of field `name` in a record header ({u32 len, "name=value"}...);
// empty if absent. Not ros::Header::parse: that one logs to stderr.
std::string header_field(const std::string& header, const std::string& name) {
  std::size_t i = 0;
  while (i + 4 <= header.size()) {
    const std::uint32_t len = u32_le(reinterpret_cast<const unsigned char*>(header.data() + i));
    if (len > header.size() - i - 4) break;
    const std::string_view f(header.data() + i + 4, len);
    if (f.size() > name.size() && f.substr(0, name.size()) == name && f[name.size()] == '=')
      return std::string(f.substr(name.size() + 1));
    i += 4 + len;
  }
  return {};
}

// Bag v2.0 = "#ROSBAG V2.0\n" then records {u32 header_len, header, u32
// data_len, data}. A chunk record's "size" is its uncompressed size; the
// INDEX_DATA records after it hold `count` entries {u32 sec, u32 nsec, u32
// offset into that chunk}. Other versions are left to rosbag_storage.
void check_index_offsets(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;  // rosbag reports it
  const std::uint64_t file_size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  const std::string magic = "#ROSBAG V" + rosbag::VERSION + "\n";
  std::string first(magic.size(), '\0');
  if (!in.read(first.data(), static_cast<std::streamsize>(first.size())) || first != magic) return;
  const auto corrupt = [&](std::uint64_t at, const std::string& what) {
    return input_error(path, "", "corrupt or truncated bag: record at byte " + std::to_string(at) + ": " + what);
  };
  std::uint64_t chunk_size = 0;
  std::string header;
  for (std::uint64_t pos = magic.size(); pos < file_size;) {
    const std::uint32_t header_len = read_u32(in, path, pos);
    if (header_len > file_size - pos - 4) throw corrupt(pos, "header overruns the file");
    header.resize(header_len);
    in.read(header.data(), header_len);
    const std::uint32_t data_len = read_u32(in, path, pos);
    const std::uint64_t data_at = pos + 8 + header_len;
    if (data_at > file_size || data_len > file_size - data_at) throw corrupt(pos, "data overruns the file");
    const std::string op = header_field(header, rosbag::OP_FIELD_NAME);
    const auto u32_field = [&](const std::string& name) {
      const std::string v = header_field(header, name);
      return v.size() == 4 ? u32_le(reinterpret_cast<const unsigned char*>(v.data())) : 0u;
    };
    if (op.size() == 1 && static_cast<unsigned char>(op[0]) == rosbag::OP_CHUNK) {
      chunk_size = u32_field(rosbag::SIZE_FIELD_NAME);
    } else if (op.size() == 1 && static_cast<unsigned char>(op[0]) == rosbag::OP_INDEX_DATA) {
      const std::uint32_t count = u32_field(rosbag::COUNT_FIELD_NAME);
      if (static_cast<std::uint64_t>(count) * 12 != data_len)
        throw corrupt(pos, "index of " + std::to_string(count) + " entries in " + std::to_string(data_len) + " bytes");
      for (std::uint32_t i = 0; i < count; ++i) {
        read_u32(in, path, pos);  // sec
        read_u32(in, path, pos);  // nsec
        const std::uint32_t offset = read_u32(in, path, pos);
        // A message record needs at least its two length fields inside the chunk.
        if (static_cast<std::uint64_t>(offset) + 8 > chunk_size)
          throw corrupt(pos, "index points to offset " + std::to_string(offset) + " of a " +
                                 std::to_string(chunk_size) + "-byte chunk");
      }
    }
    pos = data_at + data_len;
    in.seekg(static_cast<std::streamoff>(pos));
  }
}

template <class Msg>
void check_connections(const std::string& path, rosbag::View& view, const std::string& topic) {
  const std::string want_type = ros::message_traits::DataType<Msg>::value();
  const std::string want_md5 = ros::message_traits::MD5Sum<Msg>::value();
  for (const rosbag::ConnectionInfo* c : view.getConnections()) {
    if (c->topic != topic) continue;
    if (c->datatype != want_type)
      throw input_error(path, "", "topic " + topic + " carries " + c->datatype + ", expected " + want_type);
    if (c->md5sum != want_md5 && c->md5sum != "*")
      throw input_error(path, "",
                        "topic " + topic + ": " + want_type + " definition differs (md5sum " + c->md5sum +
                            ", expected " + want_md5 + ")");
  }
}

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
  hal::LaserScan& s = r.scan;
  s.stamp = m.header.stamp.toSec();
  if (!std::isfinite(s.stamp) || s.stamp <= 0.0) throw input_error(path, where(topic, index), "bad header stamp");
  s.frame_id = m.header.frame_id;
  s.angle_min_rad = m.angle_min;
  s.angle_max_rad = m.angle_max;
  s.angle_increment_rad = m.angle_increment;
  s.time_increment_s = m.time_increment;
  s.scan_time_s = m.scan_time;
  s.range_min_m = m.range_min;
  s.range_max_m = m.range_max;
  s.ranges_m.assign(m.ranges.begin(), m.ranges.end());
  for (float& v : s.ranges_m) {
    if (std::isnan(v) || v < 0.0f) {
      v = std::numeric_limits<float>::quiet_NaN();
      ++log.invalid_beams;
    } else if (v >= s.range_max_m) {
      v = std::numeric_limits<float>::infinity();  // the Intel bag writes 81.83 m for "no return"
    }
  }
  s.intensities.assign(m.intensities.begin(), m.intensities.end());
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
  check_index_offsets(path);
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
      const boost::shared_ptr<ScanMsg> msg = m.instantiate<ScanMsg>();
      if (!msg) throw input_error(path, where(topic, scan_index), "cannot be read as " + m.getDataType());
      add_scan(path, topic, scan_index++, *msg, log);
    } else if (topic == odom_topic) {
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
  try {
    return read_bag(path, scan_topic, odom_topic, max_odom_gap_s);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // rosbag::BagException, ros::Exception (stream overrun), bz2/lz4 errors,
    // std::bad_alloc from a corrupt length field: all mean "not a readable bag".
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw input_error(path, "", "cannot read ROS bag: " + what);
  }
}

}  // namespace aimbot::io
