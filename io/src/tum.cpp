// TUM trajectory reading and writing (see tum.hpp).
#include "aimbot/io/tum.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/checked_pose.hpp"
#include "aimbot/io/numeric_fields.hpp"

namespace aimbot::io {
namespace {

constexpr std::array<const char*, 8> kColumns = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};

}  // namespace

std::vector<hal::StampedPose> read_tum(const std::string& path) {
  std::vector<hal::StampedPose> poses;
  for_each_data_line(path, [&](const std::string& line, const std::string& where) {
    const std::array<double, 8> v = parse_numeric_fields(
        line, kColumns, path, where, "expected 8 columns (timestamp tx ty tz qx qy qz qw)", true);
    // Finite already (parse_numeric_fields); the translation's range and the
    // quaternion's norm by the rule every pose file follows.
    hal::StampedPose p;
    p.stamp = v[0];
    p.T = checked_pose(Eigen::Vector3d(v[1], v[2], v[3]), Eigen::Quaterniond(v[7], v[4], v[5], v[6]), path, where);
    poses.push_back(p);
  }, "TUM trajectory");
  return poses;
}

void write_tum(const std::string& path, const std::vector<hal::StampedPose>& poses) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  text.reserve(text.size() + poses.size() * 96);
  char buf[256];
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const hal::StampedPose& p = poses[i];
    const Eigen::Quaterniond q(p.T.rotation());
    const Eigen::Vector3d t = p.T.translation();
    // A pose that cannot be computed is the caller's failure, never a line
    // of "nan" in a file that reads as a result.
    if (!std::isfinite(p.stamp) || !t.allFinite() || !q.coeffs().allFinite())
      throw LogicError(path + ": pose " + std::to_string(i + 1) + " is not finite; nothing written");
    std::snprintf(buf, sizeof buf, "%.6f %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", p.stamp, t.x(), t.y(), t.z(), q.x(),
                  q.y(), q.z(), q.w());
    text += buf;
  }
  write_file_atomic(path, text);
}

hal::StampedPose pose2_to_stamped(double stamp, const hal::Pose2& pose) {
  hal::StampedPose p;
  p.stamp = stamp;
  p.T = Eigen::Translation3d(pose.x_m, pose.y_m, 0.0) * Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ());
  return p;
}

}  // namespace aimbot::io
