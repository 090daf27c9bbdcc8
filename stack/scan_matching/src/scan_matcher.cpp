// Point-to-line ICP; the header gives the method, frames, units and failure modes.
#include "aimbot/stack/scan_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace aimbot::stack {
namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

Eigen::Matrix2d rotation(double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

// Least-squares line through points[lo..hi]: returns the unit normal and sets
// offset so that normal . x = offset on the line.
Eigen::Vector2d fit_line(const std::vector<Eigen::Vector2d>& points, int lo, int hi, double& offset) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int k = lo; k <= hi; ++k) c += points[k];
  c /= static_cast<double>(hi - lo + 1);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int k = lo; k <= hi; ++k) {
    const Eigen::Vector2d d = points[k] - c;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  // Principal direction of the 2x2 scatter in closed form; the normal is
  // perpendicular to it. Exact for two points (the line through them).
  const double dir = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const Eigen::Vector2d n(-std::sin(dir), std::cos(dir));
  offset = n.dot(c);
  return n;
}

// A cheap strictly increasing function of atan2(y, x) on (-pi, pi] with
// values in (-2, 2] ("diamond angle"): orders bearings without trigonometry.
double pseudo_angle(const Eigen::Vector2d& v) {
  const double t = v.y() / (std::abs(v.x()) + std::abs(v.y()) + 1e-300);
  return v.x() >= 0.0 ? t : (v.y() >= 0.0 ? 2.0 - t : -2.0 - t);
}

}  // namespace

ScanMatcher::ScanMatcher(const ScanMatcherConfig& config) : config_(config) {}

void ScanMatcher::set_reference(const hal::LaserScan& reference) {
  ref_ = scan_to_points(reference);
  const auto& p = ref_.xy_m;
  const int n = static_cast<int>(p.size());
  const int segs = std::max(0, n - 1);
  seg_normal_.assign(segs, Eigen::Vector2d::UnitX());
  seg_offset_m_.assign(segs, 0.0);
  seg_valid_.assign(segs, 0);
  const double max_len2 = config_.max_segment_length_m * config_.max_segment_length_m;
  for (int s = 0; s < segs; ++s) seg_valid_[s] = (p[s + 1] - p[s]).squaredNorm() <= max_len2;
  auto connected = [&](int k) { return seg_valid_[k] != 0; };
  const double fit_r2 = config_.line_fit_radius_m * config_.line_fit_radius_m;
  for (int s = 0; s < segs; ++s) {
    if (!connected(s)) continue;
    // Grow the fit window along the surface while it stays connected and
    // near the segment: averages range noise without crossing gaps.
    const Eigen::Vector2d mid = 0.5 * (p[s] + p[s + 1]);
    int lo = s, hi = s + 1;
    while (lo > 0 && connected(lo - 1) && (p[lo - 1] - mid).squaredNorm() <= fit_r2) --lo;
    while (hi + 1 < n && connected(hi) && (p[hi + 1] - mid).squaredNorm() <= fit_r2) ++hi;
    seg_normal_[s] = fit_line(p, lo, hi, seg_offset_m_[s]);
  }
  ref_pseudo_angle_.resize(n);
  for (int i = 0; i < n; ++i) ref_pseudo_angle_[i] = pseudo_angle(p[i]);
  // Censi's jump tables, each built in amortized O(n) by following the
  // tables already built (like a "next greater element" chain).
  const auto& rg = ref_.range_m;
  up_bigger_.assign(n, n);
  up_smaller_.assign(n, n);
  down_bigger_.assign(n, -1);
  down_smaller_.assign(n, -1);
  for (int i = n - 2; i >= 0; --i) {
    int j = i + 1;
    while (j < n && rg[j] <= rg[i]) j = up_bigger_[j];
    up_bigger_[i] = j;
    j = i + 1;
    while (j < n && rg[j] >= rg[i]) j = up_smaller_[j];
    up_smaller_[i] = j;
  }
  for (int i = 1; i < n; ++i) {
    int j = i - 1;
    while (j >= 0 && rg[j] <= rg[i]) j = down_bigger_[j];
    down_bigger_[i] = j;
    j = i - 1;
    while (j >= 0 && rg[j] >= rg[i]) j = down_smaller_[j];
    down_smaller_[i] = j;
  }
}

int ScanMatcher::closest_reference(const Eigen::Vector2d& q) const {
  const int n = static_cast<int>(ref_.xy_m.size());
  double best = config_.max_correspondence_dist_m * config_.max_correspondence_dist_m;
  int best_j = -1;
  if (config_.search == CorrespondenceSearch::kExhaustive) {
    for (int j = 0; j < n; ++j) {
      const double d2 = (ref_.xy_m[j] - q).squaredNorm();
      if (d2 < best) best = d2, best_j = j;
    }
    return best_j;
  }
  const double rho2 = q.squaredNorm();
  const auto& rg = ref_.range_m;
  const auto& pa = ref_pseudo_angle_;
  const int start = static_cast<int>(std::lower_bound(pa.begin(), pa.end(), pseudo_angle(q)) - pa.begin());
  // Walk up, then down, from the bearing of q; past an end the walk wraps
  // around so 360-degree scans have no blind seam. Two exact prunings:
  //  - a point at bearing offset D (in the walk direction) from q is at least
  //    |q| sin D away, |q| for D >= 90 deg, growing with D: once that exceeds
  //    the best, nothing further this way can win. With sin D = (q x p)/(|q||p|)
  //    and cos D ~ q . p it costs no trigonometry. Points on the other side
  //    of q (D < 0, only near the start when rounding misplaced it) never stop
  //    a walk, so the start need not be exact;
  //  - |p_k - q| >= |r_k - |q||, so a run of points all shorter (longer) than
  //    one already too short (too long) is skipped in one jump (Censi 2008).
  const double rho = std::sqrt(rho2);
  for (const int dir : {+1, -1}) {
    const std::vector<int>& bigger = dir > 0 ? up_bigger_ : down_bigger_;
    const std::vector<int>& smaller = dir > 0 ? up_smaller_ : down_smaller_;
    int j = dir > 0 ? start : start - 1;
    bool wrapped = false;
    while (true) {
      if (j >= n || j < 0) {
        if (wrapped) break;
        wrapped = true;
        j = dir > 0 ? 0 : n - 1;
      }
      if (wrapped && (dir > 0 ? j >= start : j < start)) break;
      const Eigen::Vector2d& p = ref_.xy_m[j];
      const double cross = dir * (q.x() * p.y() - q.y() * p.x());
      if (q.dot(p) > 0.0 ? cross >= 0.0 && cross * cross > best * rg[j] * rg[j] : rho2 > best) break;
      const double d2 = (p - q).squaredNorm();
      if (d2 < best) best = d2, best_j = j;
      const double dr = rg[j] - rho;
      if (dr < 0.0 && dr * dr > best) j = bigger[j];
      else if (dr > 0.0 && dr * dr > best) j = smaller[j];
      else j += dir;
    }
  }
  return best_j;
}

void ScanMatcher::associate(const ScanPoints& cur, const hal::Pose2& delta, std::vector<Pair>& pairs) const {
  pairs.clear();
  const Eigen::Matrix2d R = rotation(delta.yaw_rad);
  const Eigen::Vector2d t(delta.x_m, delta.y_m);
  const int segs = static_cast<int>(seg_valid_.size());
  for (const Eigen::Vector2d& p : cur.xy_m) {
    const Eigen::Vector2d q = R * p + t;
    const int j1 = closest_reference(q);
    if (j1 < 0) continue;
    // j2: the closer neighbour of j1 whose segment lies on one surface.
    int s = -1;
    double best = std::numeric_limits<double>::infinity();
    for (const int cand : {j1 - 1, j1}) {
      if (cand < 0 || cand >= segs || !seg_valid_[cand]) continue;
      const int other = cand == j1 ? j1 + 1 : j1 - 1;
      const double d2 = (ref_.xy_m[other] - q).squaredNorm();
      if (d2 < best) best = d2, s = cand;
    }
    if (s < 0) continue;
    pairs.push_back({p, seg_normal_[s], seg_offset_m_[s], seg_normal_[s].dot(q) - seg_offset_m_[s]});
  }
  // Trimmed ICP: keep the best (1 - trim) share of all valid current points.
  const auto keep = std::min(
      pairs.size(), static_cast<std::size_t>(std::ceil((1.0 - config_.trim_fraction) * cur.xy_m.size())));
  auto by_residual = [](const Pair& l, const Pair& r) { return std::abs(l.residual_m) < std::abs(r.residual_m); };
  if (keep < pairs.size()) {
    std::nth_element(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(keep), pairs.end(), by_residual);
    pairs.resize(keep);
  }
}

double ScanMatcher::cost(const hal::LaserScan& current, const hal::Pose2& delta) const {
  std::vector<Pair> pairs;
  const ScanPoints cur = scan_to_points(current);
  const auto min_pts = static_cast<std::size_t>(std::max(3, config_.min_valid_points));
  if (ref_.xy_m.size() >= min_pts && cur.xy_m.size() >= min_pts) associate(cur, delta, pairs);
  if (pairs.empty()) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const Pair& pr : pairs) sum += pr.residual_m * pr.residual_m;
  return sum / static_cast<double>(pairs.size());
}

ScanMatchResult ScanMatcher::match(const hal::LaserScan& current, const hal::Pose2& initial_guess) const {
  ScanMatchResult res;
  res.delta = initial_guess;
  res.covariance = Eigen::Matrix3d::Identity() * config_.degenerate_variance;
  const ScanPoints cur = scan_to_points(current);
  const auto n_cur = static_cast<double>(cur.xy_m.size());
  const int min_pts = std::max(3, config_.min_valid_points);
  if (static_cast<int>(ref_.xy_m.size()) < min_pts || static_cast<int>(cur.xy_m.size()) < min_pts) return res;
  // Rotation is scaled to metres by the RMS range so that one eigenvalue
  // ratio compares translation and rotation fairly.
  double r2 = 0.0;
  for (const double r : cur.range_m) r2 += r * r;
  const double L = std::max(1e-3, std::sqrt(r2 / n_cur));
  const Eigen::Vector3d D(1.0, 1.0, 1.0 / L);  // x = D .* z, z in metres
  const Eigen::Vector3d z_init(initial_guess.x_m, initial_guess.y_m, initial_guess.yaw_rad * L);
  hal::Pose2 pose = initial_guess;
  Eigen::Vector3d z_prev1 = z_init, z_prev2 = z_init;  // the last two estimates
  std::vector<Pair> pairs;
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity(), P = Eigen::Matrix3d::Identity();
  bool converged = false;
  int it = 0;
  while (it < config_.max_iterations && !converged) {
    res.iterations = ++it;
    associate(cur, pose, pairs);
    if (pairs.size() < 3 || static_cast<double>(pairs.size()) < config_.min_inlier_ratio * n_cur) return res;
    // Gauss-Newton on the point-to-line residuals with R(yaw) linearized:
    // d(R p)/d yaw = perp(R p).
    const Eigen::Matrix2d R = rotation(pose.yaw_rad);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const Pair& pr : pairs) {
      const Eigen::Vector3d J(pr.normal.x(), pr.normal.y(), pr.normal.dot(perp(R * pr.p_cur)));
      H.noalias() += J * J.transpose();
      g += J * pr.residual_m;
    }
    const Eigen::Matrix3d Hz = D.asDiagonal() * H * D.asDiagonal();
    const Eigen::Vector3d gz = D.cwiseProduct(g);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Hz);
    const double lmax = eig.eigenvalues()(2);
    if (!(lmax > 0.0)) return res;
    // Degenerate directions, snapped to pure translation or pure rotation so
    // that "keep the guess along them" means exactly that; P projects them out.
    P.setIdentity();
    res.degenerate = false;
    res.degenerate_direction.setZero();
    for (int k = 0; k < 3; ++k) {
      if (eig.eigenvalues()(k) >= config_.degeneracy_eigenvalue_ratio * lmax) continue;
      const Eigen::Vector3d v = eig.eigenvectors().col(k);
      Eigen::Vector3d c = v.head<2>().squaredNorm() >= 0.5 ? Eigen::Vector3d(v.x(), v.y(), 0.0) : Eigen::Vector3d::UnitZ();
      c = P * c;  // orthogonal to the directions already removed
      if (c.norm() < 1e-6) continue;
      c.normalize();
      P -= c * c.transpose();
      if (!res.degenerate && c.z() == 0.0) res.degenerate_direction = c.head<2>();
      res.degenerate = true;
    }
    // Constrained step: minimize over the observable subspace range(P) only.
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    M = P * Hz * P + (I - P);
    const Eigen::Vector3d dz = -M.ldlt().solve(P * gz);
    if (!dz.allFinite()) return res;
    Eigen::Vector3d z(pose.x_m + dz.x(), pose.y_m + dz.y(), (pose.yaw_rad + D.z() * dz.z()) * L);
    auto near = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return (a - b).head<2>().norm() < config_.converge_translation_m &&
             std::abs(D.z() * (a - b).z()) < config_.converge_rotation_rad;
    };
    converged = near(z, z_prev1);
    // Two correspondence sets can alternate forever, bouncing between two
    // nearby poses (csm calls it a loop): stop half-way between them.
    if (!converged && it >= 2 && near(z, z_prev2)) z = 0.5 * (z + z_prev1), converged = true;
    z -= (I - P) * (z - z_init);  // along degenerate directions: the initial guess
    z_prev2 = z_prev1;
    z_prev1 = z;
    pose = {z.x(), z.y(), z.z() / L};
  }
  if (!converged) return res;
  associate(cur, pose, pairs);
  if (pairs.size() < 3) return res;
  double sum2 = 0.0;
  for (const Pair& pr : pairs) sum2 += pr.residual_m * pr.residual_m;
  res.inlier_ratio = static_cast<double>(pairs.size()) / n_cur;
  res.rmse_m = std::sqrt(sum2 / static_cast<double>(pairs.size()));
  if (res.inlier_ratio < config_.min_inlier_ratio) return res;
  // Observable block: sigma^2 (P Hz P)^+ = sigma^2 (M^-1 - (I - P)), back in
  // (x, y, yaw) units; degenerate block: the configured large variance.
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const double sigma2 = sum2 / std::max(1.0, static_cast<double>(pairs.size()) - 3.0);
  const Eigen::Matrix3d cov_z = sigma2 * (M.inverse() - (I - P));
  res.covariance = D.asDiagonal() * cov_z * D.asDiagonal() + config_.degenerate_variance * (I - P);
  res.converged = true;
  pose.yaw_rad = std::remainder(pose.yaw_rad, 2.0 * M_PI);
  res.delta = pose;
  return res;
}

ScanMatchResult match_scans(const hal::LaserScan& reference, const hal::LaserScan& current,
                            const hal::Pose2& initial_guess, const ScanMatcherConfig& config) {
  ScanMatcher matcher(config);
  matcher.set_reference(reference);
  return matcher.match(current, initial_guess);
}

namespace {

// d R(yaw) / d yaw.
Eigen::Matrix2d rotation_derivative(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return (Eigen::Matrix2d() << -s, -c, c, -s).finished();
}

}  // namespace

BaseIncrement laser_increment_to_base(const hal::Pose2& delta_laser, const Eigen::Matrix3d& covariance_laser,
                                      const hal::Pose2& base_T_laser) {
  // base_prev -> base_cur = mount (+) delta (+) mount^-1; with t_m the mount's
  // offset that is t = t_m + R(phi) t_d - R(yaw_d) t_m, yaw = yaw_d.
  const Eigen::Vector2d t_m(base_T_laser.x_m, base_T_laser.y_m);
  const Eigen::Vector2d t_d(delta_laser.x_m, delta_laser.y_m);
  const Eigen::Vector2d t = t_m + rotation(base_T_laser.yaw_rad) * t_d - rotation(delta_laser.yaw_rad) * t_m;
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J.topLeftCorner<2, 2>() = rotation(base_T_laser.yaw_rad);
  J.topRightCorner<2, 1>() = -rotation_derivative(delta_laser.yaw_rad) * t_m;
  BaseIncrement out;
  out.delta_base = {t.x(), t.y(), delta_laser.yaw_rad};
  out.covariance = J * covariance_laser * J.transpose();
  return out;
}

}  // namespace aimbot::stack
