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
#include "aimbot/io/numeric_fields.hpp"

namespace aimbot::io {
namespace {

constexpr std::array<const char*, 8> kColumns = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};

}  // namespace

std::vector<hal::StampedPose> read_tum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error(path, "", std::string("cannot open: ") + std::strerror(errno));
  std::vector<hal::StampedPose> poses;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = "line " + std::to_string(line_no);

    const std::array<double, 8> v = parse_numeric_fields(
        line, kColumns, path, where, "expected 8 columns (timestamp tx ty tz qx qy qz qw)", true);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > 0.05)
      throw input_error(path, where, "quaternion norm " + std::to_string(norm) + " is not 1 (columns swapped?)");
    q.normalize();

    hal::StampedPose p;
    p.stamp = v[0];
    p.T = Eigen::Isometry3d::Identity();
    p.T.linear() = q.toRotationMatrix();
    p.T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    poses.push_back(p);
  }
  if (in.bad()) throw input_error(path, "line " + std::to_string(line_no + 1), "read error");
  return poses;
}

void write_tum(const std::string& path, const std::vector<hal::StampedPose>& poses) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  text.reserve(text.size() + poses.size() * 96);
  char buf[256];
  for (const hal::StampedPose& p : poses) {
    const Eigen::Quaterniond q(p.T.rotation());
    const Eigen::Vector3d t = p.T.translation();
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
