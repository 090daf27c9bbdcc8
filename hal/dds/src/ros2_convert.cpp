#include "aimbot/hal/dds/ros2_convert.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include "aimbot/hal/error.hpp"

namespace aimbot::hal::dds {

RosTime to_ros_time(Stamp t_s) {
  AIMBOT_CHECK(std::isfinite(t_s), "stamp is not finite");
  double whole = std::floor(t_s);
  double nanos = std::round((t_s - whole) * 1e9);
  if (nanos >= 1e9) {
    whole += 1.0;
    nanos = 0.0;
  }
  AIMBOT_CHECK(whole >= std::numeric_limits<std::int32_t>::min() && whole <= std::numeric_limits<std::int32_t>::max(),
               "stamp " + std::to_string(t_s) + " s does not fit builtin_interfaces/Time");
  return {static_cast<std::int32_t>(whole), static_cast<std::uint32_t>(nanos)};
}

Stamp from_ros_time(const RosTime& t) { return static_cast<double>(t.sec) + static_cast<double>(t.nanosec) * 1e-9; }

Eigen::Quaterniond yaw_quaternion(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

double quaternion_yaw(const Eigen::Quaterniond& q) {
  // The z-axis heading of the rotated x axis (REP-103 yaw of a ZYX rotation).
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

float pack_rgb_float(const Rgb8& rgb) {
  const std::uint32_t packed = (std::uint32_t{rgb[0]} << 16) | (std::uint32_t{rgb[1]} << 8) | std::uint32_t{rgb[2]};
  float f;
  std::memcpy(&f, &packed, sizeof f);
  return f;
}

Rgb8 unpack_rgb_float(float packed) {
  std::uint32_t u;
  std::memcpy(&u, &packed, sizeof u);
  return Rgb8(static_cast<std::uint8_t>((u >> 16) & 0xff), static_cast<std::uint8_t>((u >> 8) & 0xff),
              static_cast<std::uint8_t>(u & 0xff));
}

namespace {

bool valid_token(const std::string& t) {
  if (t.empty() || (t[0] >= '0' && t[0] <= '9')) return false;
  for (char c : t) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::string ros2_topic_name(const std::string& namespace_prefix, const std::string& name) {
  std::string ns = namespace_prefix;
  if (!ns.empty() && ns[0] == '/') ns.erase(0, 1);
  std::string out = "rt/";
  std::size_t start = 0;
  while (!ns.empty() && start <= ns.size()) {
    const std::size_t slash = ns.find('/', start);
    const std::string token = ns.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!valid_token(token)) return "";
    out += token + "/";
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return out + name;
}

}  // namespace aimbot::hal::dds
