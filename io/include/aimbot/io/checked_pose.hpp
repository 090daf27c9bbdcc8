// A 3D pose read from a file (PCD VIEWPOINT, TUM trajectory line): one rule
// for what is accepted, so no reader passes on a NaN or a non-rotation.
//
// Accepted: every value finite; the translation's length at most
// kMaxFilePositionM (no robot or scan is 1000 km from its origin: a larger
// value is a corrupt field, and would overflow grid indices downstream); a
// quaternion whose norm is within kQuaternionNormTolerance of 1, which is then
// normalised (files store a handful of digits, so the norm is rarely exactly
// 1; one further off, e.g. all zeros, usually means swapped or garbled
// columns and is refused rather than guessed at).
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "aimbot/hal/error.hpp"

namespace aimbot::io {

inline constexpr double kMaxFilePositionM = 1e6;
inline constexpr double kQuaternionNormTolerance = 0.01;

// T = translation(t_m) * rotation(q); throws InputError "FILE: WHERE: what"
// naming the offending part (translation, quaternion norm) otherwise.
inline Eigen::Isometry3d checked_pose(const Eigen::Vector3d& t_m, const Eigen::Quaterniond& q, const std::string& file,
                                      const std::string& where) {
  if (!t_m.allFinite()) throw input_error(file, where, "translation is not finite");
  if (!q.coeffs().allFinite()) throw input_error(file, where, "quaternion is not finite");
  if (!(t_m.norm() <= kMaxFilePositionM))
    throw input_error(file, where, "translation of " + std::to_string(t_m.norm()) + " m is beyond 1000 km: a corrupt value");
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance))
    throw input_error(file, where, "quaternion norm " + std::to_string(norm) + " is not 1 (columns swapped or garbled?)");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = t_m;
  return T;
}

}  // namespace aimbot::io
