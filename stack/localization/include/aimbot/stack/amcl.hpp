// Adaptive Monte Carlo localization in a saved map (ROS amcl's algorithm):
//  - MCL: F. Dellaert, D. Fox, W. Burgard, S. Thrun, "Monte Carlo
//    Localization for Mobile Robots", ICRA 1999;
//  - prediction: sample_motion_model_odometry (Thrun, Burgard, Fox,
//    "Probabilistic Robotics", 2005, table 5.6, noise alpha1..alpha4), driven
//    by the odometry pose increment between filter updates;
//  - correction: the likelihood field (likelihood_field.hpp), tempered
//    (raised to a power < 1) when the full product of beam likelihoods would
//    leave too few particles with weight: sparse clouds (global localization,
//    recovery) otherwise collapse onto whichever particle fits best at their
//    coarse spacing, often in the wrong room. The motivation is that of
//    P. Pfaff, W. Burgard, D. Fox, "Robust Monte-Carlo Localization using
//    Adaptive Likelihood Models", EUROS 2006; the exponent is chosen as in
//    adaptive tempered SMC (see particle_sampling.hpp);
//  - adaptive particle count: KLD-sampling, D. Fox, "Adapting the Sample Size
//    in Particle Filters Through KLD-Sampling", IJRR 22(12), 2003: draw until
//    the count bounds the K-L error by epsilon with probability 1 - delta for
//    the number of (x, y, yaw) bins the new particles occupy;
//  - resampling: the low-variance sampler (table 4.4), only when the effective
//    sample size 1 / sum w^2 (A. Kong, J. S. Liu, W. H. Wong, JASA 1994)
//    drops below a fraction of the count, or when recovery asks for it;
//  - recovery: Augmented_MCL (table 8.3): short- and long-term averages of the
//    measurement likelihood, w_fast and w_slow; while w_fast < w_slow a fraction
//    1 - w_fast / w_slow of the new particles is drawn uniformly over the free
//    cells, so a kidnapped robot is found again.
// Global localization starts with max_particles uniform over the free cells.
//
// Frames (REP-105): map (the grid's frame), odom (wheel odometry; drifts, and
// only its increments are used), base_footprint (base), laser. Units: m, rad.
// Input: update() takes the odometry pose T_odom_base and a scan taken at
// that pose. It never uses stamps or velocities. The filter updates when the
// odometry moved update_min_d_m or turned update_min_yaw_rad since its last
// update (and on the first scan); in between the estimate is the last one
// carried forward by odometry.
// Determinism: one ParticleRng seeded from the config; the same inputs give
// the same particles with any standard library.
// Failure: the constructor throws LogicError on an inconsistent map or config,
// or a map without free cells; update() before initialize_*() throws
// LogicError. Scans without usable beams only predict. A lost filter shows
// as converged = false (a wide or split cloud, or scans fitting worse than
// usual) and is repaired by recovery; it never throws on data.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/likelihood_field.hpp"
#include "aimbot/stack/particle_rng.hpp"

namespace aimbot::stack {

// Defaults follow ROS amcl where it has the parameter (names in comments).
struct AmclConfig {
  int min_particles = 200;        // min_particles 100
  int max_particles = 10000;      // max_particles 5000 (2 of 70 apartment starts then locked onto a wrong room)
  double kld_epsilon = 0.05;      // kld_err 0.01 (ROS's 0.01 keeps ~5x more particles)
  double kld_delta = 0.01;        // z_{1-delta} = 2.33 (ROS passes kld_z 0.99 as the quantile itself)
  double bin_xy_m = 0.5;          // ROS histogram bins: 0.5 m,
  double bin_yaw_rad = 10.0 * M_PI / 180.0;  // 10 degrees
  // Odometry noise, Thrun's alpha1..4 (odom_alpha1..4 are 0.2 for unknown
  // odometry; encoders with 1-3 % drift warrant far less). Variances:
  // rot: alpha1 rot^2 + alpha2 trans^2; trans: alpha3 trans^2 + alpha4 rot^2.
  double alpha1 = 0.05;  // rad^2/rad^2
  double alpha2 = 0.05;  // rad^2/m^2
  double alpha3 = 0.05;  // m^2/m^2
  double alpha4 = 0.01;  // m^2/rad^2
  double update_min_d_m = 0.2;                 // update_min_d 0.2
  double update_min_yaw_rad = M_PI / 6.0;      // update_min_a pi/6
  double resample_ess_fraction = 0.5;          // resample when ESS < this * count
  // One scan may not leave fewer than this fraction of the particles carrying
  // the weight: the likelihood is tempered (raised to a power < 1) as needed.
  // 0 = Thrun's plain product of beam likelihoods.
  double min_ess_fraction_per_update = 0.1;
  double alpha_slow = 0.001;  // recovery_alpha_slow (ROS suggests 0.001; both 0: no recovery)
  double alpha_fast = 0.1;    // recovery_alpha_fast (ROS suggests 0.1)
  // converged when the heaviest cluster holds this much weight, its standard
  // deviations (largest axis in x-y; yaw) are below these (a well-localized
  // cloud spreads 3-6 cm and 1-4 degrees, more while turning), and the scan's
  // w_avg is at least this fraction of w_slow (>= 0.97 while tracking the
  // apartment, ~0.06 at the first scan after a kidnapping; 0.5 tolerates
  // about 10 % of the beams hitting unmapped things).
  double converged_min_weight = 0.9;
  double converged_xy_std_m = 0.15;
  double converged_yaw_std_rad = 6.0 * M_PI / 180.0;
  double converged_min_fit_ratio = 0.5;
  std::uint64_t seed = 1;
  LikelihoodFieldConfig sensor;
};

struct Particle {
  hal::Pose2 T_map_base;
  double weight = 0.0;  // normalized: the cloud's weights sum to 1
};

// The filter's answer. T_map_base and covariance (x, y, yaw; m^2, rad^2) are
// those of the heaviest cluster of particles (clusters: connected occupied
// histogram bins, as ROS amcl reports its best hypothesis).
struct LocalizationEstimate {
  hal::Pose2 T_map_base;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int particles = 0;
  bool converged = false;
};

// The planar part (x, y, yaw about z) of a 3D mount, e.g. T_footprint_laser().
hal::Pose2 planar_pose(const Eigen::Isometry3d& T);

class Amcl {
 public:
  Amcl(const hal::OccupancyGrid& map, const hal::Pose2& T_base_laser, const AmclConfig& config = {});

  // Uniform over free cells (position) and [-pi, pi) (yaw), max_particles.
  void initialize_global();
  // Gaussian around T_map_base with `covariance` (x, y, yaw), max_particles.
  void initialize(const hal::Pose2& T_map_base, const Eigen::Matrix3d& covariance);

  // One odometry pose + scan; see the header comment for when it updates.
  LocalizationEstimate update(const hal::Pose2& T_odom_base, const hal::LaserScan& scan);
  // The estimate at the last update() (carried forward by odometry).
  const LocalizationEstimate& estimate() const { return carried_; }

  const std::vector<Particle>& particles() const { return particles_; }
  int filter_updates() const { return filter_updates_; }
  double w_slow() const { return w_slow_; }
  double w_fast() const { return w_fast_; }
  // The last scan's w_avg (per-beam geometric mean of its marginal likelihood).
  double last_w_avg() const { return last_w_avg_; }
  // Exponent applied to the last scan's likelihood (1 = untempered).
  double last_likelihood_exponent() const { return last_exponent_; }
  // Fraction of uniform particles injected at the last resampling.
  double last_injection_fraction() const { return last_injection_; }
  const LikelihoodField& field() const { return field_; }

 private:
  void predict(const hal::Pose2& T_odom_prev, const hal::Pose2& T_odom_now);
  // Returns false when the scan had no usable beam (weights unchanged).
  bool correct(const hal::LaserScan& scan);
  void resample(double inject_fraction);
  hal::Pose2 random_free_pose();

  LikelihoodField field_;
  hal::Pose2 T_base_laser_;
  AmclConfig config_;
  double kld_z_ = 0.0;  // z_{1-delta}
  int yaw_bins_ = 36;   // bins per turn
  ParticleRng rng_;
  std::vector<Particle> particles_;
  LocalizationEstimate estimate_;       // at the last filter update
  LocalizationEstimate carried_;        // estimate_ moved by odometry since
  std::optional<hal::Pose2> T_odom_at_update_;  // odometry at the last filter update
  double w_slow_ = 0.0, w_fast_ = 0.0, last_injection_ = 0.0, last_exponent_ = 1.0, last_w_avg_ = 0.0;
  int filter_updates_ = 0;
};

}  // namespace aimbot::stack
