// Internals of the particle filter shared by amcl.cpp and particle_sampling.cpp:
// histogram bins, KLD-sampling (Fox 2003) with a low-variance comb, and the
// best-cluster estimate. Not part of the module's interface.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/amcl.hpp"
#include "aimbot/hal/pose2.hpp"
#include "aimbot/stack/particle_rng.hpp"

namespace aimbot::stack::amcl_detail {

// Planar pose algebra shared with the rest of the project.
using hal::between;
using hal::compose;
using hal::wrap_angle;

// (x, y, yaw) histogram bins of Fox's KLD-sampling, packed in 64 bits.
struct Bins {
  double xy_m;
  int yaw_count;  // bins per turn (the yaw bin is 2 pi / yaw_count wide)
  std::uint64_t key(const hal::Pose2& p) const;
  std::uint64_t key(std::int64_t ix, std::int64_t iy, std::int64_t iyaw) const;
  void unpack(std::uint64_t key, std::int64_t& ix, std::int64_t& iy, std::int64_t& iyaw) const;
};

// Upper standard normal quantile z_{1-delta} (Abramowitz & Stegun 26.2.23,
// |error| < 4.5e-4), for 0 < delta < 0.5.
double upper_normal_quantile(double delta);
// Fox's bound: particles needed for k occupied bins.
double kld_particle_bound(int k, double epsilon, double z);

// The largest exponent lambda in [0, 1] for which weights prior * lik^lambda
// (given as logs) keep an effective sample size >= min_ess (bisection, as in
// adaptive tempered SMC: A. Jasra, D. A. Stephens, A. Doucet, T. Tsagaris,
// Scand. J. Statistics 38, 2011). 1 when the full likelihood already does.
double tempering_exponent(const std::vector<double>& log_prior, const std::vector<double>& log_lik, double min_ess);

struct KldSettings {
  int min_particles, max_particles;
  double epsilon, z;
  Bins bins;
};

// Draws a new, equally weighted cloud: each particle is, with probability
// inject_fraction, `random_pose()`, else a copy of an old particle picked by a
// low-variance comb; draws stop once Fox's bound for the bins hit so far (and
// min_particles) is reached, or at max_particles. Weights must sum to 1.
std::vector<Particle> kld_resample(const std::vector<Particle>& cloud, double inject_fraction, const KldSettings& kld,
                                   ParticleRng& rng, const std::function<hal::Pose2()>& random_pose);

// Mean and covariance of the heaviest cluster (connected occupied bins,
// 26-neighbourhood, yaw wrapping) and the cluster's share of the weight.
struct ClusterEstimate {
  hal::Pose2 mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double weight = 0.0;
};
ClusterEstimate best_cluster(const std::vector<Particle>& cloud, const Bins& bins);

}  // namespace aimbot::stack::amcl_detail
