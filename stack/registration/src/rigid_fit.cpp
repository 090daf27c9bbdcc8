// Arun et al. 1987: centre both sets, SVD of the 3x3 correlation
// H = sum (p - c_p)(q - c_q)^T = U S V^T, R = V U^T, t = c_q - R c_p; a
// negative determinant (reflection) flips the last column of V (Umeyama 1991).
#include "aimbot/stack/rigid_fit.hpp"

#include <Eigen/SVD>

namespace aimbot::stack {

Eigen::Isometry3d fit_rigid_svd(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q, bool* ok) {
  if (ok) *ok = false;
  if (p.size() != q.size() || p.size() < 3) return Eigen::Isometry3d::Identity();
  Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    cp += p[i];
    cq += q[i];
  }
  cp /= static_cast<double>(p.size());
  cq /= static_cast<double>(q.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) H += (p[i] - cp) * (q[i] - cq).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Rank < 2 (collinear or coincident points): rotation not determined.
  if (svd.singularValues()(1) <= 1e-12 * std::max(1.0, svd.singularValues()(0))) return Eigen::Isometry3d::Identity();
  Eigen::Matrix3d V = svd.matrixV();
  const Eigen::Matrix3d U = svd.matrixU();
  if ((V * U.transpose()).determinant() < 0) V.col(2) = -V.col(2);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = V * U.transpose();
  T.translation() = cq - T.linear() * cp;
  if (ok) *ok = true;
  return T;
}

}  // namespace aimbot::stack
