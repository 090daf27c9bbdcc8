// Robot bag messages into our types (robot_bag_decode.hpp).
#include "robot_bag_decode.hpp"

#include <cmath>
#include <cstring>

#include "aimbot/hal/error.hpp"

namespace aimbot::io::detail {

void Where::fail(const std::string& what) const {
  throw input_error(path, "message " + std::to_string(index) + " on " + topic, what);
}

namespace {

bool finite(double v) { return std::isfinite(v); }

template <class V>
bool finite3(const V& v) {
  return finite(v.x) && finite(v.y) && finite(v.z);
}

}  // namespace

hal::LaserScan decode_scan(const Where& w, const ScanMsg& m, hal::Stamp stamp) {
  if (m.ranges.empty()) w.fail("scan has no beams");
  if (!m.intensities.empty() && m.intensities.size() != m.ranges.size())
    w.fail(std::to_string(m.intensities.size()) + " intensities for " + std::to_string(m.ranges.size()) + " beams");
  if (!std::isfinite(m.angle_min) || !std::isfinite(m.angle_increment)) w.fail("non-finite beam angles");
  return scan_fields(m, stamp);
}

hal::ImuSample decode_imu(const Where& w, const ImuMsg& m, hal::Stamp stamp) {
  if (!finite3(m.angular_velocity) || !finite3(m.linear_acceleration) || !finite3(m.orientation) || !finite(m.orientation.w))
    w.fail("non-finite IMU reading");
  hal::ImuSample s;
  s.stamp = stamp;
  s.angular_velocity_radps = {m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z};
  s.linear_acceleration_mps2 = {m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z};
  s.orientation = Eigen::Quaterniond(m.orientation.w, m.orientation.x, m.orientation.y, m.orientation.z);
  return s;
}

std::vector<float> decode_depth(const Where& w, const ImageMsg& m) {
  if (m.encoding != "32FC1") w.fail("depth image encoding " + std::string(m.encoding.c_str()) + ", expected 32FC1");
  if (m.is_bigendian) w.fail("big-endian depth image");
  if (m.width == 0 || m.height == 0) w.fail("empty depth image");
  const std::size_t pixels = std::size_t{m.width} * m.height;
  if (m.step != std::size_t{m.width} * 4 || m.data.size() != pixels * 4)
    w.fail("depth image of " + std::to_string(m.data.size()) + " bytes for " + std::to_string(m.width) + " x " +
           std::to_string(m.height) + " px, step " + std::to_string(m.step));
  std::vector<float> depth(pixels);
  std::memcpy(depth.data(), m.data.data(), pixels * 4);
  for (float& d : depth)
    if (!std::isfinite(d) || d <= 0.0f) d = 0.0f;  // REP-118 NaN: the HAL's 0
  return depth;
}

std::vector<std::uint8_t> decode_rgb(const Where& w, const ImageMsg& m, std::uint32_t width, std::uint32_t height) {
  if (m.encoding != "rgb8") w.fail("colour image encoding " + std::string(m.encoding.c_str()) + ", expected rgb8");
  if (m.width != width || m.height != height)
    w.fail("colour image " + std::to_string(m.width) + " x " + std::to_string(m.height) + " px, depth image " +
           std::to_string(width) + " x " + std::to_string(height));
  if (m.step != std::size_t{m.width} * 3 || m.data.size() != std::size_t{m.step} * m.height)
    w.fail("colour image of " + std::to_string(m.data.size()) + " bytes, step " + std::to_string(m.step));
  return std::vector<std::uint8_t>(m.data.begin(), m.data.end());
}

hal::CameraIntrinsics decode_camera_info(const Where& w, const CameraInfoMsg& m) {
  hal::CameraIntrinsics c;
  c.width_px = static_cast<int>(m.width);
  c.height_px = static_cast<int>(m.height);
  c.fx_px = m.K[0];
  c.fy_px = m.K[4];
  c.cx_px = m.K[2];
  c.cy_px = m.K[5];
  if (m.width == 0 || m.height == 0 || m.width > 100000 || m.height > 100000) w.fail("camera_info size out of range");
  if (!(c.fx_px > 0.0) || !(c.fy_px > 0.0) || !finite(c.fx_px) || !finite(c.fy_px) || !finite(c.cx_px) || !finite(c.cy_px))
    w.fail("camera_info K is not a pinhole matrix (fx, fy > 0, finite)");
  return c;
}

Eigen::Isometry3d decode_transform(const Where& w, const TransformStampedMsg& m) {
  const auto& t = m.transform.translation;
  const auto& r = m.transform.rotation;
  if (!finite3(t) || !finite3(r) || !finite(r.w)) w.fail("non-finite transform");
  const Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  if (std::abs(q.norm() - 1.0) > 1e-6) w.fail("transform rotation is not a unit quaternion");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = Eigen::Vector3d(t.x, t.y, t.z);
  return T;
}

std::pair<double, double> decode_joints(const Where& w, const JointStateMsg& m, const char* a, const char* b) {
  if (m.name.size() != 2 || m.position.size() != 2)
    w.fail("expected joints " + std::string(a) + " and " + b + " with a position each");
  const bool ab = m.name[0] == a && m.name[1] == b, ba = m.name[0] == b && m.name[1] == a;
  if (!ab && !ba) w.fail("joints " + std::string(m.name[0].c_str()) + ", " + m.name[1].c_str() + ", expected " + a + " and " + b);
  if (!finite(m.position[0]) || !finite(m.position[1])) w.fail("non-finite joint position");
  return ab ? std::make_pair(m.position[0], m.position[1]) : std::make_pair(m.position[1], m.position[0]);
}

hal::WheelTicks decode_ticks(const Where& w, const JointStateMsg& m, hal::Stamp stamp) {
  const auto [left, right] = decode_joints(w, m, "left_wheel", "right_wheel");
  constexpr double kExact = 9007199254740992.0;  // 2^53
  for (const double v : {left, right})
    if (v != std::floor(v) || std::abs(v) > kExact) w.fail("wheel position " + std::to_string(v) + " is not a whole encoder count");
  return hal::WheelTicks{stamp, static_cast<std::int64_t>(left), static_cast<std::int64_t>(right)};
}

hal::Pose2 decode_odometry(const Where& w, const OdomMsg& m) {
  const auto& p = m.pose.pose.position;
  const auto& q = m.pose.pose.orientation;
  if (!finite3(p) || !finite3(q) || !finite(q.w)) w.fail("non-finite odometry pose");
  return hal::Pose2{p.x, p.y, std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))};
}

hal::Twist2 decode_twist(const Where& w, const TwistMsg& m) {
  if (!finite(m.linear.x) || !finite(m.angular.z)) w.fail("non-finite velocity command");
  return hal::Twist2{m.linear.x, m.angular.z};
}

}  // namespace aimbot::io::detail
