// The Stanford 3D Scanning Repository's .conf files (bun.conf): lines
// `bmesh FILE tx ty tz qx qy qz qw` giving each scan's pose. Convention
// (checked numerically, see ../shared/data/README.md): p_common =
// R(q)^T p_scan + t, i.e. the conjugate of the listed quaternion. Other lines
// (camera, comments) are skipped; a missing file gives an empty map. A path
// that exists but is not a regular file (a folder, a FIFO, which would block,
// a device such as /dev/zero, which never ends) or cannot be resolved (a
// symlink loop, an over-long name) throws InputError naming it, and so does
// a bmesh pose that breaks checked_pose.hpp's rule (|t| beyond 1e6 m, a
// quaternion norm more than 1% from 1), naming its line.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>

#include <Eigen/Geometry>

#include "aimbot/hal/input_file.hpp"
#include "aimbot/io/checked_pose.hpp"

namespace aimbot::io {

// File name -> T_common_scan.
inline std::map<std::string, Eigen::Isometry3d> read_stanford_conf(const std::string& path) {
  std::map<std::string, Eigen::Isometry3d> poses;
  std::error_code ec;
  if (!path.empty() && std::filesystem::status(path, ec).type() == std::filesystem::file_type::not_found) return poses;
  require_regular_file(path, "Stanford .conf");
  std::ifstream in(path);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream ss(line);
    std::string kind, file;
    double tx, ty, tz, qx, qy, qz, qw;
    if (!(ss >> kind >> file >> tx >> ty >> tz >> qx >> qy >> qz >> qw) || kind != "bmesh") continue;
    // The rule every pose file follows: a 1e308 translation or an all-zero
    // quaternion (a zero "rotation") is refused, not passed on.
    const Eigen::Isometry3d T = checked_pose(Eigen::Vector3d(tx, ty, tz), Eigen::Quaterniond(qw, qx, qy, qz), path,
                                             "line " + std::to_string(line_no));
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    M.linear() = T.linear().transpose();
    M.translation() = T.translation();
    poses[file] = M;
  }
  return poses;
}

}  // namespace aimbot::io
