// Registration on RGB-D pairs degraded by the ICL-NUIM Kinect model instead
// of our simulator's own (bench/icl_nuim_pairs.hpp; the benchmark is
// `bench_registration icl`): the model's depth is ICL-NUIM's quantized
// disparity, and coloured Fast from identity is within 2 mm on two of the
// seven pairs. Pair 2 (a frontal postered wall, 2.3 m) is the one the
// disparity terraces biased: 5.8 mm before Fast denoised raw depth
// (RegistrationOptions::fast_denoise_thickness_ratio), 1.0 mm after; pair 5
// 1.5 -> 0.8 mm.
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "aimbot/sim/world.hpp"
#include "aimbot/stack/registration.hpp"
#include "../bench/icl_nuim_pairs.hpp"

namespace {

namespace st = aimbot::stack;
namespace bench = aimbot::bench;

const aimbot::sim::Scene& living_room() {
  static const aimbot::sim::World world = aimbot::sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/apartment.sdf");
  static const aimbot::sim::Scene scene(world, {});
  return scene;
}

TEST(IclRegistration, DepthIsIclNuimQuantizedDisparity) {
  const auto pairs = bench::icl_pairs();
  ASSERT_EQ(pairs.size(), 7u);
  const bench::IclNoise noise;
  const auto f = bench::icl_frame(living_room(), pairs[0].T_world_target, noise, 1.0, 1);
  int valid = 0, off_step = 0;
  for (const float z : f.depth_m) {
    if (!(z > 0)) continue;
    ++valid;
    // depth = 35130 / k (cm) for an integer number k of 1/8-pixel steps
    const double k = noise.fb_steps_cm / (100.0 * z);
    if (std::abs(k - std::round(k)) > 1e-3 * k) ++off_step;
  }
  EXPECT_GT(valid, 200000);
  EXPECT_EQ(off_step, 0);
}

TEST(IclRegistration, ColouredFastFromIdentityOnTwoPairs) {
  const auto pairs = bench::icl_pairs();
  for (const int p : {2, 5}) {
    const auto [target, source] = bench::icl_pair_clouds(living_room(), pairs[static_cast<std::size_t>(p)], bench::IclNoise{});
    const Eigen::Isometry3d gt = pairs[static_cast<std::size_t>(p)].T_world_target.inverse() *
                                 pairs[static_cast<std::size_t>(p)].T_world_source;
    st::RegistrationOptions o;
    o.voxel_m = 0.02;
    o.max_correspondence_m = 0.3;
    const auto r = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
    ASSERT_TRUE(r.converged) << "pair " << p << ": " << r.failure;
    const Eigen::Isometry3d d = gt.inverse() * r.T_target_source;
    // The true motions: 29 mm, 1.4 deg and 44 mm, 3.7 deg.
    EXPECT_LT((r.T_target_source.translation() - gt.translation()).norm(), 0.002) << "pair " << p;
    EXPECT_LT(Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI, 0.1) << "pair " << p;
  }
}

// The cause: with the finest level left as plain voxel centroids (the
// terraces kept), pair 2 ends more than 3 mm off.
TEST(IclRegistration, WithoutDenoisingTheTerracesBiasPairTwo) {
  const auto pair = bench::icl_pairs()[2];
  const auto [target, source] = bench::icl_pair_clouds(living_room(), pair, bench::IclNoise{});
  const Eigen::Isometry3d gt = pair.T_world_target.inverse() * pair.T_world_source;
  st::RegistrationOptions o;
  o.voxel_m = 0.02;
  o.max_correspondence_m = 0.3;
  o.fast_denoise_thickness_ratio = -1.0;
  const auto r = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
  EXPECT_GT((r.T_target_source.translation() - gt.translation()).norm(), 0.003);
}

}  // namespace
