#include "aimbot/stack/amcl.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "aimbot/hal/error.hpp"
#include "particle_sampling.hpp"

namespace aimbot::stack {

using amcl_detail::between;
using amcl_detail::compose;
using amcl_detail::wrap_angle;

hal::Pose2 planar_pose(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  return {T.translation().x(), T.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

Amcl::Amcl(const hal::OccupancyGrid& map, const hal::Pose2& T_base_laser, const AmclConfig& config)
    : field_(map, config.sensor), T_base_laser_(T_base_laser), config_(config), rng_(config.seed) {
  const AmclConfig& c = config;
  AIMBOT_CHECK(c.min_particles >= 1 && c.max_particles >= c.min_particles, "need 1 <= min_particles <= max_particles");
  AIMBOT_CHECK(c.kld_epsilon > 0.0 && c.kld_delta > 0.0 && c.kld_delta < 0.5,
               "need kld_epsilon > 0, 0 < kld_delta < 0.5");
  AIMBOT_CHECK(c.bin_xy_m > 0.0 && c.bin_yaw_rad > 0.0, "histogram bins must be positive");
  AIMBOT_CHECK(c.alpha1 >= 0 && c.alpha2 >= 0 && c.alpha3 >= 0 && c.alpha4 >= 0, "motion noise must be >= 0");
  AIMBOT_CHECK(c.update_min_d_m >= 0 && c.update_min_yaw_rad >= 0, "update thresholds must be >= 0");
  AIMBOT_CHECK(c.resample_ess_fraction >= 0 && c.resample_ess_fraction <= 1, "resample_ess_fraction must be in [0, 1]");
  AIMBOT_CHECK(c.min_ess_fraction_per_update >= 0 && c.min_ess_fraction_per_update <= 1,
               "min_ess_fraction_per_update must be in [0, 1]");
  AIMBOT_CHECK(c.alpha_slow >= 0 && c.alpha_fast >= c.alpha_slow && c.alpha_fast <= 1,
               "need 0 <= alpha_slow <= alpha_fast <= 1");
  AIMBOT_CHECK(!field_.free_cells().empty(), "the map has no free cell to put a particle in");
  kld_z_ = amcl_detail::upper_normal_quantile(c.kld_delta);
  yaw_bins_ = std::max(1, static_cast<int>(std::lround(2.0 * M_PI / c.bin_yaw_rad)));
}

hal::Pose2 Amcl::random_free_pose() {
  const std::vector<int>& free = field_.free_cells();
  const int cell = free[rng_.below(free.size())];
  const int w = field_.map().width;
  const Eigen::Vector2d p = field_.map_point(cell % w + rng_.uniform(), cell / w + rng_.uniform());
  return {p.x(), p.y(), rng_.uniform(-M_PI, M_PI)};
}

void Amcl::initialize_global() {
  particles_.assign(static_cast<std::size_t>(config_.max_particles), {});
  for (Particle& p : particles_) p = {random_free_pose(), 1.0 / config_.max_particles};
  T_odom_at_update_.reset();
  w_slow_ = w_fast_ = 0.0;  // the first measurement sets them (as ROS amcl does)
  estimate_ = {};
  estimate_.covariance = Eigen::Matrix3d::Identity() * 1e6;
  estimate_.particles = config_.max_particles;
  carried_ = estimate_;
}

void Amcl::initialize(const hal::Pose2& T_map_base, const Eigen::Matrix3d& covariance) {
  const Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  AIMBOT_CHECK(llt.info() == Eigen::Success, "initial covariance must be positive definite");
  const Eigen::Matrix3d L = llt.matrixL();
  particles_.assign(static_cast<std::size_t>(config_.max_particles), {});
  for (Particle& p : particles_) {
    const Eigen::Vector3d d = L * Eigen::Vector3d(rng_.normal(), rng_.normal(), rng_.normal());
    p = {{T_map_base.x_m + d.x(), T_map_base.y_m + d.y(), wrap_angle(T_map_base.yaw_rad + d.z())},
         1.0 / config_.max_particles};
  }
  T_odom_at_update_.reset();
  w_slow_ = w_fast_ = 0.0;
  estimate_ = {T_map_base, covariance, config_.max_particles, false};
  carried_ = estimate_;
}

LocalizationEstimate Amcl::update(const hal::Pose2& T_odom_base, const hal::LaserScan& scan) {
  AIMBOT_CHECK(!particles_.empty(), "call initialize() or initialize_global() before update()");
  if (T_odom_at_update_) {
    const hal::Pose2 delta = between(*T_odom_at_update_, T_odom_base);
    // Updating on every scan while standing still would count the same view
    // as new evidence again and again; ROS amcl gates likewise.
    if (std::hypot(delta.x_m, delta.y_m) < config_.update_min_d_m &&
        std::abs(delta.yaw_rad) < config_.update_min_yaw_rad) {
      carried_ = estimate_;
      carried_.T_map_base = compose(estimate_.T_map_base, delta);
      return carried_;
    }
    predict(*T_odom_at_update_, T_odom_base);
  }
  T_odom_at_update_ = T_odom_base;
  ++filter_updates_;
  const bool measured = correct(scan);

  // The estimate comes from the weighted cloud before resampling: particles
  // injected at the last resampling have been weighed by now, so the ones in
  // the wrong place carry no weight instead of an equal share.
  const amcl_detail::Bins bins{config_.bin_xy_m, yaw_bins_};
  const amcl_detail::ClusterEstimate best = amcl_detail::best_cluster(particles_, bins);
  const Eigen::Matrix3d& C = best.covariance;
  const double xy_var_max = 0.5 * (C(0, 0) + C(1, 1)) + std::hypot(0.5 * (C(0, 0) - C(1, 1)), C(0, 1));
  estimate_.T_map_base = best.mean;
  estimate_.covariance = C;
  const bool recovery = measured && config_.alpha_fast > 0.0 && w_slow_ > 0.0;
  const double inject = recovery ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  // A tight cloud in the wrong place (just after a kidnapping) is betrayed by
  // the scan fitting far worse than usual. The current scan, not w_fast, is
  // compared: w_fast lags a recovery by ~10 updates.
  estimate_.converged = best.weight >= config_.converged_min_weight &&
                        std::sqrt(xy_var_max) <= config_.converged_xy_std_m &&
                        std::sqrt(C(2, 2)) <= config_.converged_yaw_std_rad &&
                        (!measured || last_w_avg_ >= config_.converged_min_fit_ratio * w_slow_);

  double sum_sq = 0.0;
  for (const Particle& p : particles_) sum_sq += p.weight * p.weight;
  const double ess = 1.0 / sum_sq;
  // A kidnapped filter's particles are all equally wrong, so the ESS stays
  // high: recovery must be able to force the resampling that injects.
  last_injection_ = 0.0;
  if (measured && (ess < config_.resample_ess_fraction * static_cast<double>(particles_.size()) || inject > 0.0))
    resample(inject);
  estimate_.particles = static_cast<int>(particles_.size());
  carried_ = estimate_;
  return estimate_;
}

void Amcl::predict(const hal::Pose2& T_odom_prev, const hal::Pose2& T_odom_now) {
  // Thrun table 5.6 with ROS amcl's two guards: no rot1 for a near-zero
  // translation (atan2 of noise), and driving backwards counts as a small
  // rotation, not as a half turn, when scaling the noise.
  const double dx = T_odom_now.x_m - T_odom_prev.x_m, dy = T_odom_now.y_m - T_odom_prev.y_m;
  const double trans = std::hypot(dx, dy);
  const double rot1 = trans < 0.01 ? 0.0 : wrap_angle(std::atan2(dy, dx) - T_odom_prev.yaw_rad);
  const double rot2 = wrap_angle(T_odom_now.yaw_rad - T_odom_prev.yaw_rad - rot1);
  auto noise_angle = [](double a) { return std::min(std::abs(a), std::abs(wrap_angle(a - M_PI))); };
  const double r1 = noise_angle(rot1), r2 = noise_angle(rot2);
  const AmclConfig& c = config_;
  const double sd_rot1 = std::sqrt(c.alpha1 * r1 * r1 + c.alpha2 * trans * trans);
  const double sd_trans = std::sqrt(c.alpha3 * trans * trans + c.alpha4 * (r1 * r1 + r2 * r2));
  const double sd_rot2 = std::sqrt(c.alpha1 * r2 * r2 + c.alpha2 * trans * trans);
  for (Particle& p : particles_) {
    const double rot1_hat = rot1 - sd_rot1 * rng_.normal();
    const double trans_hat = trans - sd_trans * rng_.normal();
    const double rot2_hat = rot2 - sd_rot2 * rng_.normal();
    hal::Pose2& x = p.T_map_base;
    x.x_m += trans_hat * std::cos(x.yaw_rad + rot1_hat);
    x.y_m += trans_hat * std::sin(x.yaw_rad + rot1_hat);
    x.yaw_rad = wrap_angle(x.yaw_rad + rot1_hat + rot2_hat);
  }
}

bool Amcl::correct(const hal::LaserScan& scan) {
  const ScanEndpoints endpoints = field_.endpoints(scan, T_base_laser_);
  if (endpoints.points_base_m.empty()) return false;
  // Log domain: a product of 60 beam likelihoods under- or overflows doubles.
  std::vector<double> log_prior(particles_.size()), log_lik(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    log_prior[i] = std::log(particles_[i].weight);
    log_lik[i] = field_.log_likelihood(endpoints, particles_[i].T_map_base);
  }
  // Dozens of independent beams make the likelihood far narrower than the gaps
  // between sparse particles (global localization, recovery): one scan would
  // leave one particle, in whichever place fits best at that coarse spacing.
  // So the likelihood is tempered just enough to keep the ESS (Pfaff et al.'s
  // point, with the adaptive exponent of tempered SMC); a tight cloud gets
  // the full likelihood (exponent 1).
  const double min_ess = config_.min_ess_fraction_per_update * static_cast<double>(particles_.size());
  last_exponent_ = amcl_detail::tempering_exponent(log_prior, log_lik, min_ess);
  double max_log = -HUGE_VAL, max_post = -HUGE_VAL;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    max_log = std::max(max_log, log_prior[i] + log_lik[i]);
    max_post = std::max(max_post, log_prior[i] + last_exponent_ * log_lik[i]);
  }
  double total = 0.0, total_post = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    total += std::exp(log_prior[i] + log_lik[i] - max_log);
    total_post += (particles_[i].weight = std::exp(log_prior[i] + last_exponent_ * log_lik[i] - max_post));
  }
  for (Particle& p : particles_) p.weight /= total_post;

  // w_avg of Augmented_MCL: the scan's marginal likelihood sum_i w_i p(z|x_i)
  // (prior weights sum to 1; with equal weights it is Thrun's mean). Taken per
  // beam (geometric mean) so that it does not swing with the number of valid
  // beams, which dropouts and open doors change from scan to scan.
  const double log_marginal = max_log + std::log(total);
  const double w_avg = std::exp(log_marginal / static_cast<double>(endpoints.points_base_m.size()));
  last_w_avg_ = w_avg;
  if (w_slow_ == 0.0) {
    w_slow_ = w_fast_ = w_avg;
  } else {
    w_slow_ += config_.alpha_slow * (w_avg - w_slow_);
    w_fast_ += config_.alpha_fast * (w_avg - w_fast_);
  }
  return true;
}

void Amcl::resample(double inject_fraction) {
  const amcl_detail::KldSettings kld{config_.min_particles, config_.max_particles, config_.kld_epsilon, kld_z_,
                                {config_.bin_xy_m, yaw_bins_}};
  particles_ = amcl_detail::kld_resample(particles_, inject_fraction, kld, rng_, [this] { return random_free_pose(); });
  last_injection_ = inject_fraction;
}

}  // namespace aimbot::stack
