// Trajectory metrics against cases with known answers, plus a real TUM pair.
#include <gtest/gtest.h>

#include "test_util.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/io/tum.hpp"

namespace ev = aimbot::eval;
using aimbot::hal::StampedPose;
using Traj = std::vector<StampedPose>;

namespace {

// A 3D Lissajous-like path with a changing orientation, 10 Hz.
Traj curvy(int n) {
  Traj t;
  for (int i = 0; i < n; ++i) {
    const double s = 0.1 * i;
    StampedPose p;
    p.stamp = 100.0 + s;
    p.T = Eigen::Translation3d(2.0 * std::sin(0.7 * s), 1.5 * std::cos(0.3 * s), 0.4 * std::sin(1.1 * s)) *
          Eigen::AngleAxisd(0.2 * s, Eigen::Vector3d(0.2, 0.3, 1.0).normalized());
    t.push_back(p);
  }
  return t;
}

// Straight line along +x, `step_m` per frame, frames dt_s apart.
Traj line(int n, double step_m, double dt_s) {
  Traj t;
  for (int i = 0; i < n; ++i) {
    StampedPose p;
    p.stamp = i * dt_s;
    p.T = Eigen::Translation3d(step_m * i, 0.0, 0.0) * Eigen::Isometry3d::Identity();
    t.push_back(p);
  }
  return t;
}

ev::MatchedTrajectories same_stamps(const Traj& ref, const Traj& est) { return ev::associate(ref, est, 1e-9); }

Eigen::Isometry3d some_rigid_transform() {
  return Eigen::Translation3d(3.0, -1.0, 0.5) *
         Eigen::AngleAxisd(0.9, Eigen::Vector3d(1.0, -0.5, 2.0).normalized()) * Eigen::Isometry3d::Identity();
}

}  // namespace

TEST(TrajectoryMetrics, PathLengthOfASquare) {
  Traj t;
  const std::vector<std::pair<double, double>> corners = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (auto [x, y] : corners) {
    StampedPose p;
    p.T.translation() = Eigen::Vector3d(x, y, 0.0);
    t.push_back(p);
  }
  EXPECT_DOUBLE_EQ(ev::path_length_m(t), 4.0);
  EXPECT_DOUBLE_EQ(ev::path_length_m({}), 0.0);
}

TEST(TrajectoryMetrics, AteSe3OfRigidlyMovedCopyIsZeroAndRecoversTransform) {
  const Traj ref = curvy(200);
  const Eigen::Isometry3d G = some_rigid_transform();
  const ev::MatchedTrajectories m = same_stamps(ref, ev::transform(G, ref));
  ASSERT_EQ(m.size(), 200u);
  double unaligned_max = 0.0;  // guards against a test that passes because nothing moved
  for (std::size_t i = 0; i < m.size(); ++i)
    unaligned_max = std::max(unaligned_max, (m.reference[i].T.translation() - m.estimate[i].T.translation()).norm());
  ASSERT_GT(unaligned_max, 1.0);
  const ev::AteResult a = ev::ate_se3(m);
  EXPECT_EQ(a.matched, 200);
  EXPECT_LT(a.rmse_m, 1e-9);
  EXPECT_LT(a.max_m, 1e-9);
  EXPECT_TRUE(a.T_ref_est.isApprox(G.inverse(), 1e-9));
}

// A mirrored estimate must not be "aligned" by a reflection: alignment is a
// proper rotation (det +1), so the mirror image keeps a large error.
TEST(TrajectoryMetrics, AlignmentNeverReflects) {
  const Traj ref = curvy(200);
  Traj mirrored = ref;
  for (StampedPose& p : mirrored) p.T.translation().y() *= -1.0;
  const ev::AteResult a = ev::ate_se3(same_stamps(ref, mirrored));
  EXPECT_NEAR(a.T_ref_est.linear().determinant(), 1.0, 1e-9);
  EXPECT_GT(a.rmse_m, 0.1);
  // Planar data: a mirror through the plane fits as well as the truth; the
  // result must still be a rotation.
  Traj flat = ref;
  for (StampedPose& p : flat) p.T.translation().z() = 0.0;
  const ev::AteResult f = ev::ate_se3(same_stamps(flat, ev::transform(some_rigid_transform(), flat)));
  EXPECT_LT(f.rmse_m, 1e-9);
  EXPECT_NEAR(f.T_ref_est.linear().determinant(), 1.0, 1e-9);
  EXPECT_TRUE(f.T_ref_est.isApprox(some_rigid_transform().inverse(), 1e-9));
}

// Each reference pose appears twice (two stamps); the estimate puts one copy
// +sigma and the other -sigma along a fixed direction. The offsets have zero
// mean and zero correlation with the positions, so the best alignment is
// exactly the applied transform and every residual is exactly sigma.
TEST(TrajectoryMetrics, AteOfSymmetricKnownNoiseIsSigma) {
  const double sigma = 0.03;
  const Eigen::Vector3d dir = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const Eigen::Isometry3d G = some_rigid_transform();
  Traj ref, est;
  for (const StampedPose& p : curvy(150)) {
    for (int sign : {+1, -1}) {
      StampedPose r = p;
      r.stamp += sign > 0 ? 0.0 : 0.05;
      StampedPose e = r;
      e.T.translation() += sign * sigma * dir;
      ref.push_back(r);
      est.push_back(e);
    }
  }
  const ev::AteResult a = ev::ate_se3(same_stamps(ref, ev::transform(G, est)));
  EXPECT_EQ(a.matched, 300);
  EXPECT_NEAR(a.rmse_m, sigma, 1e-9);
  EXPECT_NEAR(a.mean_m, sigma, 1e-9);
  EXPECT_NEAR(a.median_m, sigma, 1e-9);
  EXPECT_NEAR(a.max_m, sigma, 1e-9);
}

// Same construction with a different sigma per position: exact statistics.
TEST(TrajectoryMetrics, AteStatisticsOfUnequalErrors) {
  const std::vector<Eigen::Vector3d> where = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<double> sigma = {0.01, 0.02, 0.03, 0.05};
  Traj ref, est;
  for (std::size_t k = 0; k < where.size(); ++k)
    for (int sign : {+1, -1}) {
      StampedPose r;
      r.stamp = static_cast<double>(2 * k) + (sign > 0 ? 0 : 1);
      r.T.translation() = where[k];
      StampedPose e = r;
      e.T.translation() += sign * sigma[k] * Eigen::Vector3d(0, 0.6, 0.8);
      ref.push_back(r);
      est.push_back(e);
    }
  const ev::AteResult a = ev::ate_se3(same_stamps(ref, est));
  EXPECT_NEAR(a.rmse_m, std::sqrt((1 + 4 + 9 + 25) * 1e-4 / 4), 1e-9);
  EXPECT_NEAR(a.mean_m, 0.0275, 1e-9);
  EXPECT_NEAR(a.median_m, 0.025, 1e-9);  // even count: mean of the two middle values
  EXPECT_NEAR(a.max_m, 0.05, 1e-9);
}

TEST(TrajectoryMetrics, AteSe2AlignsYawAndXyAndIgnoresZ) {
  Traj ref, est;
  const double sigma = 0.02;
  const Eigen::Isometry3d G = Eigen::Translation3d(2.0, -3.0, 0.0) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                              Eigen::Isometry3d::Identity();
  for (int i = 0; i < 100; ++i) {
    const double s = 0.1 * i;
    const StampedPose p = aimbot::io::pose2_to_stamped(s, {3.0 * std::cos(0.5 * s), 2.0 * std::sin(s), 0.3 * s});
    for (int sign : {+1, -1}) {
      StampedPose r = p;
      r.stamp += sign > 0 ? 0.0 : 0.05;
      StampedPose e = r;
      const double dz = 0.25 + 0.1 * std::sin(3.0 * s);  // z error: SE(2) ignores it, SE(3) cannot absorb it
      e.T.translation() += Eigen::Vector3d(0.6 * sign * sigma, -0.8 * sign * sigma, dz);
      ref.push_back(r);
      est.push_back(e);
    }
  }
  const ev::MatchedTrajectories m = same_stamps(ref, ev::transform(G, est));
  const ev::AteResult a = ev::ate_se2(m);
  EXPECT_EQ(a.matched, 200);
  EXPECT_NEAR(a.rmse_m, sigma, 1e-9);
  EXPECT_NEAR(a.max_m, sigma, 1e-9);
  EXPECT_TRUE(a.T_ref_est.linear().isApprox(G.linear().transpose(), 1e-9));
  EXPECT_DOUBLE_EQ(a.T_ref_est.translation().z(), 0.0);
  EXPECT_GT(ev::ate_se3(m).rmse_m, 2.0 * sigma);
}

TEST(TrajectoryMetrics, DriftOfKnownFinalOffsetIgnoresStartFrame) {
  // Reference starts away from its origin so "relative to the first pose" matters.
  const Eigen::Isometry3d start = Eigen::Translation3d(5.0, 2.0, 0.0) *
                                  Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) * Eigen::Isometry3d::Identity();
  const Traj ref = ev::transform(start, line(101, 0.1, 0.1));  // 10 m
  const Traj est = line(101, 0.102, 0.1);                      // ends 0.2 m too far
  const ev::DriftResult d = ev::drift_percent(same_stamps(ref, est));
  EXPECT_NEAR(d.ref_path_length_m, 10.0, 1e-12);
  EXPECT_NEAR(d.final_error_m, 0.2, 1e-12);
  EXPECT_NEAR(d.percent, 2.0, 1e-10);
  // An estimate in another world frame (started elsewhere) drifts the same.
  const ev::DriftResult moved = ev::drift_percent(same_stamps(ref, ev::transform(some_rigid_transform(), est)));
  EXPECT_NEAR(moved.percent, 2.0, 1e-9);
  // No motion: percent is undefined, not infinite.
  EXPECT_TRUE(std::isnan(ev::drift_percent(same_stamps(line(5, 0.0, 0.1), line(5, 0.0, 0.1))).percent));
}

TEST(TrajectoryMetrics, RpeOfScaledMotionAndRotationRate) {
  const Traj ref = line(51, 0.1, 0.1);
  const Traj est = ev::transform(some_rigid_transform(), line(51, 0.11, 0.1));  // RPE ignores the world frame
  const ev::MatchedTrajectories m = same_stamps(ref, est);
  const ev::RpeResult r1 = ev::rpe_frames(m, 1);
  EXPECT_EQ(r1.pairs, 50);
  EXPECT_NEAR(r1.trans_rmse_m, 0.01, 1e-9);
  EXPECT_NEAR(r1.trans_max_m, 0.01, 1e-9);
  EXPECT_NEAR(r1.rot_rmse_deg, 0.0, 1e-6);
  const ev::RpeResult r10 = ev::rpe_seconds(m, 0.95);  // first pair >= 0.95 s later: 10 frames
  EXPECT_EQ(r10.pairs, 41);
  EXPECT_NEAR(r10.trans_rmse_m, 0.1, 1e-9);
  EXPECT_NEAR(ev::rpe_frames(m, 10).trans_mean_m, 0.1, 1e-9);

  Traj spin = line(20, 0.0, 0.1);
  for (std::size_t i = 0; i < spin.size(); ++i)
    spin[i].T.linear() = Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const ev::RpeResult rs = ev::rpe_frames(same_stamps(line(20, 0.0, 0.1), spin), 1);
  EXPECT_NEAR(rs.rot_rmse_deg, 0.01 * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(rs.trans_rmse_m, 0.0, 1e-12);

  // Estimate: each step 0.1 m forward then a 0.05 rad turn, so it circles
  // while the reference goes straight. Relative to the body the step is right
  // and only the turn is wrong: zero translational error, 0.05 rad rotational.
  Traj arc = line(30, 0.0, 0.1);
  for (std::size_t i = 1; i < arc.size(); ++i)
    arc[i].T = arc[i - 1].T * Eigen::Translation3d(0.1, 0.0, 0.0) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ());
  const ev::RpeResult ra = ev::rpe_frames(same_stamps(line(30, 0.1, 0.1), arc), 1);
  EXPECT_NEAR(ra.trans_rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(ra.rot_rmse_deg, 0.05 * 180.0 / M_PI, 1e-9);
}

TEST(TrajectoryMetrics, AssociationNearestWithinWindowOffsetAndUniqueness) {
  Traj ref;  // 100 Hz, 0..10 s
  for (int i = 0; i <= 1000; ++i) ref.push_back({i * 0.01, Eigen::Isometry3d::Identity()});
  Traj est;  // 30 Hz, 3 ms late; nearest reference is at most 3.67 ms away
  for (int k = 0; k < 300; ++k) est.push_back({0.003 + k / 30.0, Eigen::Isometry3d::Identity()});
  std::swap(est[10], est[200]);  // unsorted input is fine
  const ev::MatchedTrajectories m = ev::associate(ref, est, 0.005);
  ASSERT_EQ(m.size(), 300u);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double t = 0.003 + static_cast<double>(i) / 30.0;
    EXPECT_NEAR(m.estimate[i].stamp, t, 1e-12);  // ordered by estimate stamp
    EXPECT_NEAR(m.reference[i].stamp, std::round(t * 100.0) / 100.0, 1e-9) << i;
  }
  // The same estimate on a clock running 0.5 s ahead, corrected by the offset.
  Traj late = est;
  for (StampedPose& p : late) p.stamp += 0.5;
  EXPECT_NEAR(ev::associate(ref, late, 0.005).reference.front().stamp, 0.50, 1e-9);  // uncorrected: 0.5 s off
  const ev::MatchedTrajectories back = ev::associate(ref, late, 0.005, -0.5);
  ASSERT_EQ(back.size(), 300u);
  EXPECT_NEAR(back.reference[5].stamp, m.reference[5].stamp, 1e-12);

  // Two estimates compete for the reference at 1.00; the closer one wins, the
  // other takes 1.01. Nothing is matched beyond max_dt.
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Traj r2 = {{1.00, I}, {1.01, I}, {5.0, I}};
  const Traj e2 = {{1.002, I}, {1.001, I}, {4.97, I}};  // 4.97: outside 0.02 s of 5.0
  const ev::MatchedTrajectories u = ev::associate(r2, e2, 0.02);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_DOUBLE_EQ(u.estimate[0].stamp, 1.001);
  EXPECT_DOUBLE_EQ(u.reference[0].stamp, 1.00);
  EXPECT_DOUBLE_EQ(u.estimate[1].stamp, 1.002);
  EXPECT_DOUBLE_EQ(u.reference[1].stamp, 1.01);
}

TEST(TrajectoryMetrics, EmptyInputGivesNaNNotCrash) {
  const ev::MatchedTrajectories none;
  EXPECT_TRUE(std::isnan(ev::ate_se3(none).rmse_m));
  EXPECT_EQ(ev::ate_se2(none).matched, 0);
  EXPECT_TRUE(std::isnan(ev::rpe_frames(none, 1).trans_rmse_m));
  EXPECT_TRUE(std::isnan(ev::drift_percent(none).percent));
}

// Real data: RGBD-SLAM's estimate of TUM freiburg1_xyz against motion-capture
// ground truth (evo's test data). Expected 0.013473468 m, 786 pairs: computed
// independently by a plain-Python script (no numpy) that associates each
// estimate with its nearest ground-truth stamp within 0.02 s (evo's rule) and
// aligns with Horn's closed-form quaternion method (largest eigenvector of the
// 4x4 matrix via Jacobi rotations); 200 random small perturbations of its
// rotation and translation all gave a larger RMSE. evo reports about 0.0134 m.
TEST(TrajectoryMetrics, RealTumFreiburg1XyzAteMatchesIndependentComputation) {
  const std::filesystem::path data = aimbot::test::data_dir();
  const auto gt_path = data / "trajectories" / "freiburg1_xyz-groundtruth.txt";
  const auto est_path = data / "trajectories" / "freiburg1_xyz-rgbdslam.txt";
  if (!std::filesystem::exists(gt_path) || !std::filesystem::exists(est_path))
    GTEST_SKIP() << "TUM pair not found under " << data << " (set AIMBOT_DATA_DIR)";
  const Traj gt = aimbot::io::read_tum(gt_path.string());
  const Traj est = aimbot::io::read_tum(est_path.string());
  ASSERT_EQ(gt.size(), 3000u);
  ASSERT_EQ(est.size(), 788u);
  const ev::MatchedTrajectories m = ev::associate(gt, est, 0.02);
  const ev::AteResult a = ev::ate_se3(m);
  EXPECT_EQ(a.matched, 786);
  EXPECT_NEAR(a.rmse_m, 0.013473468, 1e-4);
  EXPECT_NEAR(a.rmse_m, 0.013473468, 1e-8);  // same optimum, so agreement is far tighter than required
  EXPECT_NEAR(a.mean_m, 0.012029476, 1e-8);
  EXPECT_NEAR(a.max_m, 0.034727202, 1e-8);
}
