#include "registration_information.hpp"

#include <Eigen/Eigenvalues>

#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/colour_gradient.hpp"

namespace aimbot::stack::detail {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Left increment [rotation; translation] -> pose, as the registration applies it.
Eigen::Isometry3d exp_left(const Vec6& d) {
  Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
  const double a = d.head<3>().norm();
  if (a > 0) D.linear() = Eigen::AngleAxisd(a, d.head<3>() / a).toRotationMatrix();
  D.translation() = d.tail<3>();
  return D;
}

Vec6 log_left(const Eigen::Isometry3d& D) {
  const Eigen::AngleAxisd aa(D.linear());
  Vec6 d;
  d.head<3>() = aa.angle() * aa.axis();
  d.tail<3>() = D.translation();
  return d;
}

}  // namespace

TargetWithNormals prepare_normals(const hal::PointCloud& cloud, bool colour) {
  TargetWithNormals t{cloud, KdTree(cloud.points), {}, {}};
  if (!t.cloud.has_normals()) estimate_normals(t.cloud, 10);
  if (colour && cloud.has_colors()) {
    t.intensity = intensities(t.cloud);
    if (has_texture(t.intensity)) t.gradient = colour_gradients_from_normals(t.cloud.points, t.intensity, t.cloud.normals, t.tree, 10, 1e30f);
    else t.intensity.clear();
  }
  return t;
}

RegistrationInformation registration_information(const hal::PointCloud& source, const TargetWithNormals& target,
                                                 const Eigen::Isometry3d& T, double inlier_m, double colour_gradient_floor,
                                                 double effective_pairs) {
  Mat6 H = Mat6::Zero(), H_colour = Mat6::Zero();
  double sum_sq = 0;
  BrightnessFit brightness;  // the exposure change between the views is not texture
  int pairs = 0;
  const bool colour = !target.gradient.empty() && source.has_colors();
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector3f q = R * source.points[i] + t;
    const int j = target.tree.nearest(q, static_cast<float>(inlier_m));
    if (j < 0) continue;
    const Eigen::Vector3d n = target.cloud.normals[static_cast<std::size_t>(j)].cast<double>();
    const Eigen::Vector3d qd = q.cast<double>();
    const double r = n.dot(qd - target.cloud.points[static_cast<std::size_t>(j)].cast<double>());
    // d(n.q)/d[rot; trans] for q' = exp(w) q + v: [ (q x n)^T, n^T ].
    Vec6 J;
    J.head<3>() = qd.cross(n);
    J.tail<3>() = n;
    H.noalias() += J * J.transpose();
    sum_sq += r * r;
    ++pairs;
    if (colour) {
      // The photometric residual of coloured ICP and its Jacobian (gicp.cpp).
      const Eigen::Vector3d g = target.gradient[static_cast<std::size_t>(j)].cast<double>();
      const double predicted = target.intensity[static_cast<std::size_t>(j)] + g.dot(qd - target.cloud.points[static_cast<std::size_t>(j)].cast<double>());
      // In metres, as the registration weighs it (colour_gradient.hpp).
      const double w = photometric_weight(g, colour_gradient_floor);
      brightness.add(intensity_of(source.colors[i]), predicted, w);
      Vec6 Jc;
      Jc.head<3>() = qd.cross(g);
      Jc.tail<3>() = g;
      H_colour.noalias() += w * Jc * Jc.transpose();
    }
  }
  RegistrationInformation info;
  if (pairs < 6) return info;
  const double sigma2 = std::max(sum_sq / pairs, 1e-6);  // at least 1 mm
  info.geometric = H * ((effective_pairs / pairs) / sigma2);
  if (colour) {
    // The photometric residuals' mean square in m^2, after the exposure
    // change is fitted out; at least 1 mm as for the geometry. (A floor of
    // one grey level instead, i.e. more trust in the colour, drifted more:
    // see the header.)
    const double sigma2_colour =
        std::max(brightness.mean_squared_residual(brightness.solve()) * brightness.weight_sum() / pairs, 1e-6);
    info.photometric = H_colour * ((effective_pairs / pairs) / sigma2_colour);
  }
  return info;
}

Mat6 edge_information(const Mat6& H_left, const Eigen::Isometry3d& Z) {
  // Reorder [rot; trans] -> [trans; rot], then r = Ad_Z^-1 delta (see the
  // pose graph's residual), so info_r = Ad_Z^T H Ad_Z.
  Mat6 P = Mat6::Zero();
  P.block<3, 3>(0, 3).setIdentity();
  P.block<3, 3>(3, 0).setIdentity();
  const Mat6 H = P * H_left * P.transpose();
  Mat6 Ad = Mat6::Zero();
  const Eigen::Matrix3d R = Z.linear();
  Ad.block<3, 3>(0, 0) = R;
  Ad.block<3, 3>(0, 3) = skew(Z.translation()) * R;
  Ad.block<3, 3>(3, 3) = R;
  return Ad.transpose() * H * Ad;
}

Eigen::Isometry3d combine_with_prior(const Eigen::Isometry3d& registered, const Mat6& H_left, const Eigen::Isometry3d& prior,
                                     double ratio, int* degenerate_directions) {
  const Eigen::SelfAdjointEigenSolver<Mat6> es(H_left);
  const double strongest = H_left.block<3, 3>(3, 3).eigenvalues().real().maxCoeff();
  // The prior's increment relative to the registration, left-perturbed.
  const Vec6 d = log_left(prior * registered.inverse());
  Vec6 correction = Vec6::Zero();
  int degenerate = 0;
  for (int k = 0; k < 6; ++k) {
    if (es.eigenvalues()[k] >= ratio * strongest) continue;
    const Vec6 v = es.eigenvectors().col(k);
    correction += v * v.dot(d);
    ++degenerate;
  }
  if (degenerate_directions) *degenerate_directions = degenerate;
  return exp_left(correction) * registered;
}

}  // namespace aimbot::stack::detail
