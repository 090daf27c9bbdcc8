#include "dds_peer_checks.hpp"

#include <cmath>
#include <cstring>

#include "dds_expected.hpp"

namespace aimbot::dds_test {
namespace {

void expect(bool ok, const std::string& what, Failures& f) {
  if (!ok) f.push_back(what);
}

bool near(double a, double b) { return std::abs(a - b) < 1e-9; }

void check_header(const std_msgs_msg_dds__Header_& h, const std::string& frame, const std::string& where, Failures& f) {
  expect(h.stamp.sec == kStampSec && h.stamp.nanosec == kStampNanosec, where + ".header.stamp", f);
  expect(h.frame_id && frame == h.frame_id, where + ".header.frame_id '" + (h.frame_id ? h.frame_id : "") + "'", f);
}

// A planar pose as ROS carries it: z = 0, quaternion (0, 0, sin(yaw/2), cos(yaw/2)).
void check_planar(const geometry_msgs_msg_dds__Point_& p, const geometry_msgs_msg_dds__Quaternion_& q,
                  const hal::Pose2& e, const std::string& where, Failures& f) {
  expect(near(p.x, e.x_m) && near(p.y, e.y_m) && p.z == 0.0, where + " position", f);
  expect(near(q.x, 0.0) && near(q.y, 0.0) && near(q.z, std::sin(e.yaw_rad / 2)) && near(q.w, std::cos(e.yaw_rad / 2)),
         where + " orientation", f);
}

const geometry_msgs_msg_dds__TransformStamped_* find_child(const tf2_msgs_msg_dds__TFMessage_& m, const std::string& child) {
  for (std::uint32_t i = 0; i < m.transforms._length; ++i)
    if (m.transforms._buffer[i].child_frame_id && child == m.transforms._buffer[i].child_frame_id) return &m.transforms._buffer[i];
  return nullptr;
}

template <typename T>
T read_le(const std::vector<std::uint8_t>& b, std::size_t at) {
  T v{};
  if (at + sizeof v <= b.size()) std::memcpy(&v, &b[at], sizeof v);
  return v;
}

}  // namespace

void check_scan(const sensor_msgs_msg_dds__LaserScan_& m, Failures& f) {
  const hal::LaserScan e = scan();
  check_header(m.header, "laser", "scan", f);
  expect(m.angle_min == e.angle_min_rad && m.angle_max == e.angle_max_rad && m.angle_increment == e.angle_increment_rad,
         "scan angles", f);
  expect(m.time_increment == e.time_increment_s && m.scan_time == e.scan_time_s, "scan times", f);
  expect(m.range_min == e.range_min_m && m.range_max == e.range_max_m, "scan range limits", f);
  expect(m.ranges._length == 5 && m.intensities._length == 5, "scan lengths", f);
  if (m.ranges._length != 5 || m.intensities._length != 5) return;
  const float* r = m.ranges._buffer;
  expect(r[0] == 1.0f && r[1] == 2.5f && std::isinf(r[2]) && r[2] > 0 && std::isnan(r[3]) && r[4] == 4.0f, "scan ranges", f);
  for (int i = 0; i < 5; ++i) expect(m.intensities._buffer[i] == e.intensities[i], "scan intensities", f);
}

void check_scan_cdr(const std::vector<std::uint8_t>& b, Failures& f) {
  // Encapsulation CDR_LE (0x0001), options 0: XCDR1, as ROS 2 writes.
  expect(b.size() == 4 + 96, "scan CDR size " + std::to_string(b.size()), f);
  expect(b.size() >= 4 && b[0] == 0x00 && b[1] == 0x01 && b[2] == 0 && b[3] == 0, "scan CDR encapsulation header", f);
  auto at = [](std::size_t payload_offset) { return 4 + payload_offset; };
  expect(read_le<std::int32_t>(b, at(0)) == kStampSec && read_le<std::uint32_t>(b, at(4)) == kStampNanosec, "scan CDR stamp", f);
  expect(read_le<std::uint32_t>(b, at(8)) == 6 && b.size() > at(17) && std::memcmp(&b[at(12)], "laser", 6) == 0,
         "scan CDR frame_id (length incl. NUL, then chars)", f);
  // 2 bytes of padding after the string, then seven float32 at 20..44.
  expect(read_le<float>(b, at(20)) == -1.0f && read_le<float>(b, at(28)) == 0.5f && read_le<float>(b, at(44)) == 30.0f,
         "scan CDR float fields", f);
  expect(read_le<std::uint32_t>(b, at(48)) == 5 && read_le<float>(b, at(56)) == 2.5f && read_le<float>(b, at(68)) == 4.0f,
         "scan CDR ranges", f);
  expect(read_le<std::uint32_t>(b, at(72)) == 5 && read_le<float>(b, at(92)) == 50.0f, "scan CDR intensities", f);
}

void check_odometry(const nav_msgs_msg_dds__Odometry_& m, Failures& f) {
  check_header(m.header, "odom", "odom", f);
  expect(m.child_frame_id && std::string(m.child_frame_id) == "base_footprint", "odom.child_frame_id", f);
  check_planar(m.pose.pose.position, m.pose.pose.orientation, kOdomBase, "odom.pose", f);
  const auto& t = m.twist.twist;
  expect(t.linear.x == kTwistBase.linear_mps && t.linear.y == 0 && t.linear.z == 0, "odom.twist.linear", f);
  expect(t.angular.x == 0 && t.angular.y == 0 && t.angular.z == kTwistBase.angular_radps, "odom.twist.angular", f);
  // Row-major 6x6 over (x y z roll pitch yaw): only the diagonal, index i * 7.
  const double pose_diag[6] = {kXyVar, kXyVar, kUnmeasuredVar, kUnmeasuredVar, kUnmeasuredVar, kYawVar};
  const double twist_diag[6] = {kLinearVar, kUnmeasuredVar, kUnmeasuredVar, kUnmeasuredVar, kUnmeasuredVar, kAngularVar};
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      const int i = r * 6 + c;
      if (m.pose.covariance[i] != (r == c ? pose_diag[r] : 0.0)) f.push_back("odom.pose.covariance " + std::to_string(i));
      if (m.twist.covariance[i] != (r == c ? twist_diag[r] : 0.0)) f.push_back("odom.twist.covariance " + std::to_string(i));
    }
}

void check_tf(const tf2_msgs_msg_dds__TFMessage_& m, Failures& f) {
  expect(m.transforms._length == 2, "tf: " + std::to_string(m.transforms._length) + " transforms", f);
  const auto* odom = find_child(m, "odom");
  const auto* base = find_child(m, "base_footprint");
  expect(odom && base, "tf children odom and base_footprint", f);
  if (!odom || !base) return;
  check_header(odom->header, "map", "tf map->odom", f);
  check_header(base->header, "odom", "tf odom->base", f);
  const auto as_point = [](const geometry_msgs_msg_dds__Vector3_& v) { return geometry_msgs_msg_dds__Point_{v.x, v.y, v.z}; };
  check_planar(as_point(odom->transform.translation), odom->transform.rotation, kMapOdom, "tf map->odom", f);
  check_planar(as_point(base->transform.translation), base->transform.rotation, kOdomBase, "tf odom->base", f);
}

void check_tf_static(const tf2_msgs_msg_dds__TFMessage_& m, Failures& f) {
  expect(m.transforms._length == 2, "tf_static: " + std::to_string(m.transforms._length) + " transforms", f);
  const auto* laser = find_child(m, "laser");
  const auto* camera = find_child(m, "camera");
  expect(laser && camera, "tf_static children laser and camera", f);
  if (!laser || !camera) return;
  check_header(laser->header, "base_footprint", "tf_static laser", f);
  check_header(camera->header, "base_footprint", "tf_static camera", f);
  const auto& lt = laser->transform;
  expect(near(lt.translation.x, kLaserX_m) && lt.translation.y == 0 && near(lt.translation.z, kLaserZ_m) &&
             near(lt.rotation.w, 1.0),
         "tf_static laser transform", f);
  const auto& ct = camera->transform;
  expect(ct.translation.x == 0 && near(ct.translation.y, kCameraY_m) && near(ct.translation.z, kCameraZ_m) &&
             near(ct.rotation.z, std::sin(kCameraYaw_rad / 2)) && near(ct.rotation.w, std::cos(kCameraYaw_rad / 2)),
         "tf_static camera transform", f);
}

void check_map(const nav_msgs_msg_dds__OccupancyGrid_& m, Failures& f) {
  const hal::OccupancyGrid e = map();
  check_header(m.header, "map", "map", f);
  expect(m.info.map_load_time.sec == kStampSec && m.info.map_load_time.nanosec == kStampNanosec, "map.info.map_load_time", f);
  expect(m.info.resolution == 0.05f && m.info.width == 3 && m.info.height == 2, "map.info resolution/size", f);
  check_planar(m.info.origin.position, m.info.origin.orientation, e.origin, "map.info.origin", f);
  expect(m.data._length == 6, "map.data length", f);
  for (std::uint32_t i = 0; i < m.data._length && i < 6; ++i)
    expect(m.data._buffer[i] == e.cells[i], "map.data[" + std::to_string(i) + "]", f);
}

void check_cloud(const sensor_msgs_msg_dds__PointCloud2_& m, Failures& f) {
  check_header(m.header, "camera", "cloud", f);
  expect(m.height == 1 && m.width == 3, "cloud height/width", f);
  const char* names[4] = {"x", "y", "z", "rgb"};
  expect(m.fields._length == 4, "cloud: 4 fields", f);
  for (std::uint32_t i = 0; i < m.fields._length && i < 4; ++i) {
    const auto& p = m.fields._buffer[i];
    expect(p.name && std::string(p.name) == names[i] && p.offset == 4 * i && p.datatype == 7 && p.count == 1,
           "cloud.fields[" + std::to_string(i) + "]", f);
  }
  expect(!m.is_bigendian && m.point_step == 16 && m.row_step == 48 && m.is_dense, "cloud layout flags", f);
  expect(m.data._length == 48, "cloud.data length", f);
  if (m.data._length != 48) return;
  const auto points = cloud_points();
  const auto colours = cloud_colours();
  for (std::size_t i = 0; i < 3; ++i) {
    float xyz[3];
    std::uint32_t rgb;
    std::memcpy(xyz, &m.data._buffer[i * 16], 12);
    std::memcpy(&rgb, &m.data._buffer[i * 16 + 12], 4);
    expect(xyz[0] == points[i].x() && xyz[1] == points[i].y() && xyz[2] == points[i].z(), "cloud point " + std::to_string(i), f);
    const std::uint32_t want = (std::uint32_t{colours[i][0]} << 16) | (std::uint32_t{colours[i][1]} << 8) | colours[i][2];
    expect(rgb == want, "cloud rgb " + std::to_string(i), f);
  }
}

}  // namespace aimbot::dds_test
