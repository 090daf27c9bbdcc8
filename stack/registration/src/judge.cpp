// The judgement every method's result goes through (registration.hpp lists
// the checks). Why these and not the methods' own residuals alone: a wrong
// pose can have a low residual. On a small object a pose a few degrees off
// still has most of its points within 2 voxels of the other scan, but those
// pairs no longer lie on each other's tangent planes (point-to-plane RMS
// against the target's own roughness). On room-scale RGB-D a start too far
// off leaves the floor matched and everything else out of reach: many
// inliers, low RMS, but the pose directions that only the walls and
// furniture fix carry almost none of the inliers' information. That is
// measured as in Gelfand et al., "Geometrically stable sampling for the ICP
// algorithm" (3DIM 2003): the point-to-plane Hessian [(p - c) x n; n] with
// the rotations scaled by the RMS radius, over the source's points within
// reach of the target (what its geometry can constrain) against over its
// inliers (what the match does constrain); the smallest generalised
// eigenvalue, over the inliers' share of points, is 1 for a match spread
// evenly over the overlap. Degenerate directions (eigenvalues of the
// inliers' Hessian near zero) are those of Zhang, Kaess & Singh, ICRA 2016;
// with coloured GICP the photometric information (Park, Zhou & Koltun 2017)
// counts too, since a texture pins a slide along a wall.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "aimbot/stack/colour_gradient.hpp"
#include "registration_internal.hpp"

namespace aimbot::stack::detail {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

std::string fmt(const char* f, double a, double b, double c = 0, double d = 0) {
  char buf[400];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

}  // namespace

Judge::Judge(const JudgeCloud& source, const JudgeCloud& target, const Eigen::Isometry3d& init, const RegistrationOptions& o)
    : source_(source), target_(target), init_(init), o_(o) {
  inlier_m_ = inlier_distance(o, target.spacing_m);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double sq = 0;
  for (const auto& p : source.points) {
    sum += p.cast<double>();
    sq += p.cast<double>().squaredNorm();
  }
  const double n = std::max<double>(1.0, static_cast<double>(source.points.size()));
  source_radius_m_ = std::sqrt(std::max(0.0, sq / n - (sum / n).squaredNorm()));
  colour_ = !source.intensity.empty() && !target.gradient.empty();
}

Judgement Judge::operator()(const Eigen::Isometry3d& T, double search_rad) const {
  Judgement J;
  if (!T.matrix().allFinite()) {
    J.failure = "non-finite transform";
    return J;
  }
  const auto& src = source_.points;
  const std::size_t n = src.size();
  if (n == 0 || target_.points.empty()) {
    J.failure = "nothing to judge (an empty cloud at this voxel size)";
    return J;
  }
  const Eigen::Matrix3d R = T.linear();
  // Pass 1: motion from the start, and the centroid and RMS radius of the
  // moved points that have a normal (the Hessian's reference point and scale).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double motion2 = 0, sq = 0, with_normal = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = src[i].cast<double>(), q = T * p;
    motion2 += (q - init_ * p).squaredNorm();
    if (source_.normals[i].isZero()) continue;
    c += q;
    sq += q.squaredNorm();
    ++with_normal;
  }
  if (with_normal > 0) c /= with_normal;
  const double L = with_normal > 0 ? std::sqrt(std::max(1e-12, sq / with_normal - c.squaredNorm())) : 1.0;
  // The method's reach: max_motion_ratio search radii (plus the arc of
  // Fast's rotated starts), never more than the source's own size.
  J.allowed_motion_m = std::min(o_.max_motion_ratio * o_.max_correspondence_m + search_rad * source_radius_m_, 4.0 * source_radius_m_);
  // Pass 2: pairs, residuals and the two Hessians. H_all counts only the
  // source points with some target point within the reach: a part of the
  // source the target never saw (a new wall in a view registered to a
  // model) is no evidence against the match, a part it saw out of reach is.
  Mat6 H_all = Mat6::Zero(), H_in = Mat6::Zero(), H_colour = Mat6::Zero();
  BrightnessFit photo;  // the exposure change between the views, as the registration fits it
  double sum_d2 = 0, sum_pl2 = 0, inliers = 0, inliers_with_normal = 0, plane_pairs = 0, reachable_with_normal = 0;
  const float inlier_m = static_cast<float>(inlier_m_), reach_m = static_cast<float>(std::max(inlier_m_, J.allowed_motion_m));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = T * src[i].cast<double>();
    float d2 = 0;
    const int j = target_.tree.nearest(q.cast<float>(), inlier_m, &d2);
    const bool has_normal = !source_.normals[i].isZero();
    Vec6 Ji = Vec6::Zero();
    if (has_normal && (j >= 0 || target_.tree.nearest(q.cast<float>(), reach_m) >= 0)) {
      const Eigen::Vector3d nq = R * source_.normals[i].cast<double>();
      Ji << (q - c).cross(nq) / L, nq;
      H_all.noalias() += Ji * Ji.transpose();
      ++reachable_with_normal;
    }
    if (j < 0) continue;
    const auto ju = static_cast<std::size_t>(j);
    ++inliers;
    sum_d2 += d2;
    if (has_normal) {
      H_in.noalias() += Ji * Ji.transpose();
      ++inliers_with_normal;
    }
    const Eigen::Vector3d nt = target_.normals[ju].cast<double>();
    if (!nt.isZero()) {
      const double pl = nt.dot(q - target_.points[ju].cast<double>());
      sum_pl2 += pl * pl;
      ++plane_pairs;
    }
    if (colour_) {
      // The photometric residual in metres (colour_gradient.hpp): the
      // target's intensity at q's projection on its tangent plane against
      // the source's, Jacobian [(q - c) x g; g] / sqrt(|g|^2 + floor^2).
      const Eigen::Vector3d g = target_.gradient[ju].cast<double>();
      const double w = photometric_weight(g, o_.colour_gradient_floor);
      Vec6 Jc;
      Jc << (q - c).cross(g) / L, g;
      H_colour.noalias() += w * Jc * Jc.transpose();
      photo.add(source_.intensity[i], target_.intensity[ju] + g.dot(q - target_.points[ju].cast<double>()), w);
    }
  }
  J.inlier_ratio = inliers / static_cast<double>(n);
  J.rmse_m = inliers > 0 ? std::sqrt(sum_d2 / inliers) : 0.0;
  J.plane_rmse_m = plane_pairs > 0 ? std::sqrt(sum_pl2 / plane_pairs) : 0.0;
  J.motion_m = std::sqrt(motion2 / static_cast<double>(n));
  // Degenerate directions: of the inliers' information per inlier.
  J.degenerate_directions = 6;
  J.centroid = c;
  J.radius_m = L;
  Eigen::MatrixXd free_directions(6, 0);  // the inliers' constrained eigenvectors
  if (inliers_with_normal >= 6) {
    // Each term weighed by its own residual: colour per pair pins a slide
    // far less than a wall its normal, but its residuals are smaller too
    // (Censi 2007's covariance: information over the residual variance).
    // The photometric residual counts as at least 2 grey levels RMS: two
    // real views, sampled apart and quantised to 8 bits, do not match
    // better; the simulator's shading, fixed to the camera, does at a pose
    // that did not move, and would pin a bare floor to it.
    const double plane_var = std::pow(std::max(J.plane_rmse_m, 0.05 * o_.voxel_m), 2);
    const double mean_weight = inliers > 0 ? photo.weight_sum() / inliers : 0.0;
    const double photo_var = photo.weight_sum() > 0 ? std::max(photo.mean_squared_residual(photo.solve()) * mean_weight,
                                                               std::pow(2.0 / 255.0, 2) * mean_weight)
                                                    : 0.0;
    const double colour_scale = photo_var > 0 ? std::min(plane_var / photo_var, 1e4) : 0.0;
    const Eigen::SelfAdjointEigenSolver<Mat6> in((H_in + colour_scale * H_colour) / inliers_with_normal);
    J.weakest_direction = in.eigenvectors().col(0);
    std::vector<int> constrained;
    for (int k = 0; k < 6; ++k)
      if (in.eigenvalues()[k] >= o_.degenerate_information) constrained.push_back(k);
    J.degenerate_directions = 6 - static_cast<int>(constrained.size());
    free_directions.resize(6, static_cast<Eigen::Index>(constrained.size()));
    for (std::size_t a = 0; a < constrained.size(); ++a) free_directions.col(static_cast<Eigen::Index>(a)) = in.eigenvectors().col(constrained[a]);
  }
  // Balance: within the directions the inliers constrain at all (the
  // degenerate ones are judged above, or left to the caller's prior), in
  // those the reachable source also constrains. Smallest generalised
  // eigenvalue of (H_in, H_all) there, by whitening H_all.
  J.direction_share = 1.0;
  if (reachable_with_normal >= 6 && free_directions.cols() > 0) {
    const double share = inliers_with_normal / reachable_with_normal;
    const Eigen::MatrixXd A = free_directions.transpose() * (H_all / reachable_with_normal) * free_directions;
    const Eigen::MatrixXd B = free_directions.transpose() * (H_in / reachable_with_normal) * free_directions;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> all(A);
    std::vector<Eigen::Index> kept;
    for (Eigen::Index k = 0; k < A.rows(); ++k)
      if (all.eigenvalues()[k] >= o_.degenerate_information) kept.push_back(k);
    if (!kept.empty()) {
      Eigen::MatrixXd W(A.rows(), static_cast<Eigen::Index>(kept.size()));
      for (std::size_t a = 0; a < kept.size(); ++a)
        W.col(static_cast<Eigen::Index>(a)) = all.eigenvectors().col(kept[a]) / std::sqrt(all.eigenvalues()[kept[a]]);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> g(W.transpose() * B * W, Eigen::EigenvaluesOnly);
      J.direction_share = g.eigenvalues()[0] / share;
    }
  }
  const double scale_m = o_.voxel_m > 0 ? o_.voxel_m : 0.5 * inlier_m_;
  const double plane_limit_m = std::clamp(o_.roughness_ratio * target_.roughness_m, o_.min_plane_rmse_ratio * scale_m,
                                          o_.max_plane_rmse_ratio * scale_m);
  if (J.inlier_ratio < o_.min_inlier_ratio)
    J.failure = fmt("overlap: %.3f of the source within %.4f m of the target, below %.3f", J.inlier_ratio, inlier_m_, o_.min_inlier_ratio);
  else if (J.rmse_m > o_.max_rmse_m)
    J.failure = fmt("rmse %.4f m above %.4f m", J.rmse_m, o_.max_rmse_m);
  else if (J.plane_rmse_m > plane_limit_m)
    J.failure = fmt("fit: point-to-plane RMS %.5f m above %.5f m (%.2f voxels; the target's own roughness is %.5f m): the "
                    "surfaces do not lie on each other (a wrong pose, or noise beyond the voxel size)",
                    J.plane_rmse_m, plane_limit_m, plane_limit_m / scale_m, target_.roughness_m);
  else if (!o_.accept_degenerate && J.degenerate_directions > 0)
    J.failure = fmt("degenerate: the overlap leaves %.0f of 6 pose directions unconstrained (a plane, a corridor or a "
                    "symmetric shape)", J.degenerate_directions, 0);
  else if (J.direction_share < o_.min_direction_share)
    J.failure = fmt("unbalanced: in its weakest direction the overlap carries %.3f of the information its share of points "
                    "would (below %.2f): what fixes that direction finds no partner (a start too far off, or a partial match)",
                    J.direction_share, o_.min_direction_share);
  else if (J.motion_m > J.allowed_motion_m)
    J.failure = fmt("motion: the source moved %.4f m (RMS) from the initial guess, beyond the %.4f m the method can recover",
                    J.motion_m, J.allowed_motion_m);
  return J;
}

}  // namespace aimbot::stack::detail
