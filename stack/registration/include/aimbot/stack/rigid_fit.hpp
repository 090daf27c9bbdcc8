// Closed-form rigid fit of paired points (Arun, Huang & Blostein 1987, with
// Umeyama's 1991 reflection fix; no scale).
#pragma once

#include <vector>

#include <Eigen/Geometry>

namespace aimbot::stack {

// The T minimising sum |q_i - T p_i|^2 over rotations and translations.
// Needs p.size() == q.size() >= 3, not all collinear; otherwise returns
// identity and sets *ok = false (when ok is given).
Eigen::Isometry3d fit_rigid_svd(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q,
                                bool* ok = nullptr);

}  // namespace aimbot::stack
