// Helpers shared by the registration tests (test_registration.cpp,
// test_colour_registration.cpp): poses from degrees and metres, pose errors,
// and the starts a known pose is recovered from.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

namespace aimbot::test {

// Rotation yaw (z) * pitch (y) * roll (x), then the translation (m).
inline Eigen::Isometry3d pose(double roll_deg, double pitch_deg, double yaw_deg, double x, double y, double z) {
  const double k = M_PI / 180.0;
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw_deg * k, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch_deg * k, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll_deg * k, Eigen::Vector3d::UnitX());
}
inline double rot_err_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd((a.inverse() * b).linear()).angle() * 180.0 / M_PI;
}
inline double trans_err_m(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

// Identity and two starts 8-10 deg and 10-12 cm from the truth.
inline std::vector<Eigen::Isometry3d> perturbed_starts(const Eigen::Isometry3d& T_true) {
  return {Eigen::Isometry3d::Identity(), T_true * pose(4, 4, -8, 0.1, 0.05, -0.05), T_true * pose(-5, 3, 10, -0.1, 0.1, 0.05)};
}

}  // namespace aimbot::test
