// Pose EKF (issue 3): synthetic checks of each input's effect (heading bias vs a good magnetometer,
// interference gated, a degenerate scan direction left to odometry, relative scan increments, SPD
// covariance, burst stamps) and corridor_loop's first straight in simulation in every mode.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/pose_ekf.hpp"
#include "aimbot/stack/scan_matcher.hpp"
#include "aimbot/stack/wheel_odometry.hpp"
#include "scripted_harness.hpp"

namespace aimbot::stack {
namespace {

constexpr double kPi = M_PI, kDeg = M_PI / 180.0;

hal::Pose2 compose(const hal::Pose2& a, const hal::Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, std::remainder(a.yaw_rad + b.yaw_rad, 2 * kPi)};
}
hal::Pose2 inverse(const hal::Pose2& a) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, -a.yaw_rad};
}
hal::Pose2 between(const hal::Pose2& a, const hal::Pose2& b) { return compose(inverse(a), b); }
double yaw_err(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }
PoseEkfConfig config(PoseEkfMode mode, const hal::Pose2& start = {}) {
  PoseEkfConfig c;  // (designated initializers trip -Wmissing-field-initializers in g++ 12)
  c.mode = mode, c.initial_pose = start;
  return c;
}
double pos_err(const hal::Pose2& a, const hal::Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// 100 Hz synthetic drive: 10 m straight, a left 90 degree arc, 10 m straight (true increments).
std::vector<hal::Pose2> synthetic_increments() {
  std::vector<hal::Pose2> u(5000, {0.005, 0, 0});
  std::fill(u.begin() + 2000, u.begin() + 3000, hal::Pose2{0.003, 0, 0.5 * M_PI / 1000});
  return u;
}

TEST(PoseEkf, GoodMagnetometerCorrectsHeadingBiasedOdometry) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  PoseEkf ekf(config(PoseEkfMode::kOdometryOnly));
  hal::Pose2 truth, odo;
  double t = 0;
  for (const hal::Pose2& u : synthetic_increments()) {
    t += 0.01;
    truth = compose(truth, u);
    // Wheel-radius mismatch: 0.006 rad of spurious turn per metre (1.003 on 0.5 m track).
    const hal::Pose2 u_odo{u.x_m * (1 + 0.001 * n01(rng)), 0, u.yaw_rad + 0.006 * u.x_m + 1e-4 * n01(rng)};
    odo = compose(odo, u_odo);
    ekf.predict_odometry(u_odo, t);
    ekf.update_magnetometer(truth.yaw_rad + 0.5 * kDeg * n01(rng), t);
  }
  const double odo_yaw = yaw_err(odo.yaw_rad, truth.yaw_rad), ekf_yaw = yaw_err(ekf.pose().yaw_rad, truth.yaw_rad);
  std::printf("heading error: odometry %.2f deg, ekf %.2f deg; position error: odometry %.3f m, ekf %.3f m\n",
              odo_yaw / kDeg, ekf_yaw / kDeg, pos_err(odo, truth), pos_err(ekf.pose(), truth));
  EXPECT_GT(odo_yaw, 6 * kDeg);  // the bias is really there (0.006 rad/m * 23 m, less noise)
  EXPECT_LT(ekf_yaw, 0.5 * kDeg);
  EXPECT_LT(pos_err(ekf.pose(), truth), 0.25 * pos_err(odo, truth));
  EXPECT_EQ(ekf.counters().magnetometer_rejected, 0);
}

TEST(PoseEkf, MagnetometerOffsetInAZoneIsRejectedAndDoesNotPullTheHeading) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  PoseEkf ekf(config(PoseEkfMode::kOdometryOnly));
  hal::Pose2 truth;
  int in_zone = 0, applied_before_exit = 0;
  double worst_in_zone = 0;
  for (int i = 0; i < 4000; ++i) {  // 20 m straight, zone at x in [5, 12] m
    const double t = 0.01 * (i + 1);
    const hal::Pose2 u{0.005, 0, 0};
    truth = compose(truth, u);
    ekf.predict_odometry({u.x_m, 0, 1e-4 * n01(rng)}, t);
    const bool zone = truth.x_m > 5 && truth.x_m < 12;
    in_zone += zone;
    ekf.update_magnetometer(truth.yaw_rad + (zone ? 40 * kDeg : 0) + 0.5 * kDeg * n01(rng), t);
    if (zone) worst_in_zone = std::max(worst_in_zone, yaw_err(ekf.pose().yaw_rad, truth.yaw_rad));
    if (truth.x_m < 12) applied_before_exit = ekf.counters().magnetometer_applied;
  }
  std::printf("zone samples %d, rejected %d; worst heading error in the zone %.3f deg\n", in_zone,
              ekf.counters().magnetometer_rejected, worst_in_zone / kDeg);
  EXPECT_GE(ekf.counters().magnetometer_rejected, in_zone * 99 / 100);
  EXPECT_LT(worst_in_zone, 1 * kDeg);
  // After the zone the good readings pass the gate again.
  EXPECT_GT(ekf.counters().magnetometer_applied, applied_before_exit + 1500);
}

TEST(PoseEkf, ScanMatchWithHugeVarianceAlongXLeavesXToOdometry) {
  const hal::Pose2 start{2, 3, 0.7};
  auto run = [&](double var_x) {
    PoseEkfConfig cfg = config(PoseEkfMode::kOdometryAndScanMatcher, start);
    cfg.scan_covariance_scale = 1.0;  // take the covariance as given
    PoseEkf ekf(cfg);
    EXPECT_EQ(ekf.mark_scan_reference(0.0).status, UpdateStatus::kApplied);
    ekf.predict_odometry({1.0, 0, 0}, 1.0);  // odometry: 1 m forward
    // The matcher, blind along x (a corridor), kept a bad 0.5 m there.
    const Eigen::Matrix3d cov = Eigen::Vector3d(var_x, 1e-6, 1e-6).asDiagonal();
    const UpdateResult r = ekf.update_scan_match({var_x > 1 ? 0.5 : 1.02, 0.005, 0.004}, cov, 1.0);
    EXPECT_EQ(r.status, UpdateStatus::kApplied);
    return between(start, ekf.pose());
  };
  const hal::Pose2 degenerate = run(1e4), observed = run(1e-6);
  std::printf("x in the reference frame: %.5f m (degenerate), %.5f m (observed)\n", degenerate.x_m, observed.x_m);
  EXPECT_NEAR(degenerate.x_m, 1.0, 1e-3);   // odometry wins along x
  EXPECT_NEAR(degenerate.y_m, 0.005, 5e-4);  // the scan wins across and in yaw
  EXPECT_NEAR(degenerate.yaw_rad, 0.004, 1e-4);
  EXPECT_NEAR(observed.x_m, 1.02, 1e-3);  // control: an observed x is taken from the scan
}

TEST(PoseEkf, ScanIncrementIsRelativeAndDoesNotPinTheAbsolutePose) {
  // Stochastic cloning: a precise increment from an uncertain reference pose
  // says where we are relative to it, not where we are in odom.
  PoseEkfConfig cfg = config(PoseEkfMode::kOdometryAndScanMatcher, {1, 2, 0.3});
  cfg.initial_position_std_m = 1.0;
  PoseEkf ekf(cfg);
  ekf.mark_scan_reference(0.0);
  ekf.predict_odometry({1.0, 0, 0}, 1.0);
  const Eigen::Matrix3d tiny = Eigen::Vector3d(1e-8, 1e-8, 1e-8).asDiagonal();
  ASSERT_EQ(ekf.update_scan_match({1.01, 0.0, 0.0}, tiny, 1.0).status, UpdateStatus::kApplied);
  const Eigen::Matrix3d P = ekf.pose_covariance();
  std::printf("absolute x, y std after the increment: %.3f, %.3f m\n", std::sqrt(P(0, 0)), std::sqrt(P(1, 1)));
  EXPECT_GT(P(0, 0), 0.9);
  EXPECT_GT(P(1, 1), 0.9);
  // The increment itself was taken: 1.01 m along the reference heading.
  const hal::Pose2 p = ekf.pose();
  EXPECT_NEAR(p.x_m, 1 + 1.01 * std::cos(0.3), 1e-3);
  EXPECT_NEAR(p.y_m, 2 + 1.01 * std::sin(0.3), 1e-3);
}

bool spd(const Eigen::Matrix4d& P) {
  return P == P.transpose() && Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(P).eigenvalues().minCoeff() > 0;
}

TEST(PoseEkf, CovarianceStaysSymmetricPositiveDefinite) {
  using enum PoseEkfMode;
  for (PoseEkfMode mode : {kOdometryAndScanMatcher, kScanMatcherOnly, kOdometryOnly}) {
    std::mt19937 rng(11);
    std::normal_distribution<double> n01(0.0, 1.0);
    PoseEkf ekf(config(mode));
    ekf.mark_scan_reference(0.0);
    for (int i = 1; i <= 3000; ++i) {
      const double t = 0.01 * i;
      ekf.update_gyro(0.2 * n01(rng), 0.01);
      ekf.predict_odometry({0.005 * std::abs(n01(rng)), 1e-4 * n01(rng), 0.01 * n01(rng)}, t);
      ekf.update_magnetometer(ekf.pose().yaw_rad + (i % 7 == 0 ? 1.0 : 0.01 * n01(rng)), t);
      if (i % 4 == 0) {  // a scan match, degenerate along a random direction every other time
        const double a = M_PI * n01(rng);
        const Eigen::Matrix3d Rz = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Eigen::Vector3d var(i % 8 == 0 ? 1e4 : 1e-4, 1e-5, 1e-6);
        const Eigen::Matrix3d cov = Rz * var.asDiagonal() * Rz.transpose();
        ekf.update_scan_match({0.02 + 0.002 * n01(rng), 0.002 * n01(rng), 0.01 * n01(rng)}, cov, t);
      }
      ASSERT_TRUE(spd(ekf.covariance())) << "mode " << static_cast<int>(mode) << " step " << i;
      const auto& A = ekf.augmented_covariance();  // with the clone: semi-definite right after cloning
      ASSERT_GT(Eigen::SelfAdjointEigenSolver<PoseEkf::AugMatrix>(A).eigenvalues().minCoeff(), -1e-9 * A.norm());
    }
    EXPECT_GT(ekf.counters().magnetometer_rejected, 0);
  }
}

TEST(PoseEkf, BurstStampsGiveTheSameEstimateAsRegularOnes) {
  PoseEkf regular, burst;
  for (int i = 0; i < 500; ++i) {
    const hal::Pose2 u{0.004, 0.0001, 0.002 * std::sin(0.01 * i)};
    regular.update_gyro(0.01, 0.01);
    burst.update_gyro(0.01, 0.01);
    regular.predict_odometry(u, 0.01 * i);
    burst.predict_odometry(u, 0.1 * (i / 10));  // ten readings per stamp
  }
  EXPECT_DOUBLE_EQ(regular.pose().x_m, burst.pose().x_m);
  EXPECT_DOUBLE_EQ(regular.pose().yaw_rad, burst.pose().yaw_rad);
  EXPECT_TRUE(regular.covariance().isApprox(burst.covariance()));
  PoseEkf scan_only(config(PoseEkfMode::kScanMatcherOnly));
  EXPECT_EQ(scan_only.predict_odometry({1, 0, 0}, 1.0).status, UpdateStatus::kIgnoredByMode);
  EXPECT_EQ(scan_only.pose().x_m, 0.0);
}

// Drives corridor_loop's first straight (4,1) -> (29,1) on ground truth with a
// 1.003 right wheel (heading drift), magnetic interference, a real gyro bias
// and LMS100 scans, and runs the three modes side by side on the same data.
TEST(PoseEkfSim, CorridorStraightFusedHeadingBeatsOdometry) {
  const sim::World world = sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/corridor_loop.sdf");
  const auto robot = hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  sim::SimConfig cfg;
  cfg.camera.enabled = false;
  cfg.drive.right_wheel_radius_scale = 1.003;
  // The zone along the outer wall (y < 0.8) as in corridor_loop_full; the
  // centreline never enters it, so a second one covers the lane for 5 m.
  cfg.imu.zones = {{0, 30, 0, 0.8, 25}, {15, 20, 0.8, 1.2, 25}};
  const hal::Pose2 start{4, 1, 0}, goal_pose{29, 1, 0};
  sim::Simulator s(world, robot, cfg, start);
  sim::Rng imu_rng(cfg.seed, 4);  // the simulator's IMU stream: its first draw is the run's gyro bias
  const double true_bias = sim::ImuModel(cfg.imu, imu_rng).gyro_bias_radps();
  const Eigen::Isometry3d T_fl = robot.T_footprint_laser();
  const hal::Pose2 mount{T_fl.translation().x(), T_fl.translation().y(), std::atan2(T_fl(1, 0), T_fl(0, 0))};
  WheelOdometry odo({robot.wheel_radius_m, robot.track_m, 4000}, start);
  odo.update(s.drive_base().ticks());
  PoseEkf fused(config(PoseEkfMode::kOdometryAndScanMatcher, start));
  PoseEkf odo_imu(config(PoseEkfMode::kOdometryOnly, start));
  PoseEkf scan_only(config(PoseEkfMode::kScanMatcherOnly, start));
  // The same without the magnetometer: only the scan matcher bounds the heading.
  PoseEkf fused_nomag(config(PoseEkfMode::kOdometryAndScanMatcher, start));
  PoseEkf odo_gyro(config(PoseEkfMode::kOdometryOnly, start));
  PoseEkf* all[] = {&fused, &odo_imu, &scan_only, &fused_nomag, &odo_gyro};
  ScanMatcher matcher;
  bool have_reference = false;
  hal::Pose2 odo_last = odo.pose(), odo_at_scan = odo.pose();
  double imu_last = -1;
  int scans = 0, degenerate = 0, failed = 0;
  const Eigen::Vector2d goal(goal_pose.x_m, goal_pose.y_m);
  while (s.time() < 80 && pos_err(s.true_pose(), goal_pose) > 0.1) {
    s.drive_base().command(tools::follow_waypoint(s.true_pose(), goal, 0.5, 0.8));
    s.step();
    const std::optional<hal::ImuSample> imu = s.imu().take_sample();
    std::optional<hal::LaserScan> scan = s.laser().take_scan();
    if (!imu && !scan) continue;
    if (imu && imu_last >= 0)  // dt: the sample's own interval, bounded by the EKF
      for (PoseEkf* e : all) e->update_gyro(imu->angular_velocity_radps.z(), imu->stamp - imu_last);
    if (imu) imu_last = imu->stamp;
    const hal::Pose2 odo_now = odo.update(s.drive_base().ticks());
    for (PoseEkf* e : all) e->predict_odometry(between(odo_last, odo_now), s.time());
    odo_last = odo_now;
    if (imu) {
      const Eigen::Matrix3d R = imu->orientation.toRotationMatrix();
      const double mag_yaw = std::atan2(R(1, 0), R(0, 0));
      for (PoseEkf* e : {&fused, &odo_imu, &scan_only}) e->update_magnetometer(mag_yaw, imu->stamp);
    }
    if (!scan) continue;
    if (have_reference) {
      ++scans;
      // Fused: odometry's increment (laser frame) is the initial guess.
      // Scan only: no odometry, a zero-motion guess as Hector SLAM had.
      const hal::Pose2 guess = compose(compose(inverse(mount), between(odo_at_scan, odo_now)), mount);
      const ScanMatchResult r = matcher.match(*scan, guess), r0 = matcher.match(*scan, {});
      degenerate += r.degenerate;
      failed += !r.converged;
      const std::pair<PoseEkf*, const ScanMatchResult*> uses[] = {{&fused, &r}, {&scan_only, &r0}, {&fused_nomag, &r}};
      for (const auto& [e, m] : uses) {
        if (!m->converged) { e->mark_scan_reference(scan->stamp); continue; }
        const BaseIncrement b = laser_increment_to_base(m->delta, m->covariance, mount);
        e->update_scan_match(b.delta_base, b.covariance, scan->stamp);
      }
    } else {
      fused.mark_scan_reference(scan->stamp);
      fused_nomag.mark_scan_reference(scan->stamp);
    }
    matcher.set_reference(*scan);
    have_reference = true;
    odo_at_scan = odo_now;
  }
  const hal::Pose2 truth = s.true_pose();
  ASSERT_LT(pos_err(truth, goal_pose), 0.15) << "the drive did not reach (29, 1)";
  auto report = [&](const char* name, const hal::Pose2& p) {
    std::printf("%-22s heading error %6.3f deg, position error %6.3f m (along %+7.3f m)\n", name,
                yaw_err(p.yaw_rad, truth.yaw_rad) / kDeg, pos_err(p, truth), p.x_m - truth.x_m);
  };
  report("wheel odometry", odo.pose());
  report("EKF odometry+IMU", odo_imu.pose());
  report("EKF odometry+scan+IMU", fused.pose());
  report("EKF scan only+IMU", scan_only.pose());
  report("EKF odometry+gyro", odo_gyro.pose());
  report("EKF odometry+scan+gyro", fused_nomag.pose());
  std::printf("scans %d (degenerate %d, failed %d); fused: mag rejected %d applied %d, scan applied %d rejected %d; "
              "gyro bias true %.5f est %.5f rad/s\n", scans, degenerate, failed, fused.counters().magnetometer_rejected,
              fused.counters().magnetometer_applied, fused.counters().scan_applied, fused.counters().scan_rejected,
              true_bias, fused.gyro_bias_radps());
  const double odo_yaw = yaw_err(odo.pose().yaw_rad, truth.yaw_rad);
  EXPECT_GT(odo_yaw, 3 * kDeg);  // the drift is there
  EXPECT_LT(yaw_err(fused.pose().yaw_rad, truth.yaw_rad), 0.25 * odo_yaw);
  EXPECT_LT(yaw_err(odo_imu.pose().yaw_rad, truth.yaw_rad), 0.25 * odo_yaw);
  EXPECT_LT(pos_err(fused.pose(), truth), pos_err(odo.pose(), truth));
  EXPECT_GT(fused.counters().magnetometer_rejected, 200);  // the lane zone, 10 s at 100 Hz
  EXPECT_GT(fused.counters().scan_applied, scans * 9 / 10);
  EXPECT_NEAR(fused.gyro_bias_radps(), true_bias, 3e-4);
  // Without the magnetometer the scan increments carry the heading (and the bias).
  EXPECT_LT(yaw_err(fused_nomag.pose().yaw_rad, truth.yaw_rad),
            0.5 * yaw_err(odo_gyro.pose().yaw_rad, truth.yaw_rad));
  // Expected failure, asserted so that a change is noticed: with no odometry
  // the degenerate corridor leaves the position along it to the zero-motion
  // guess, and the estimate falls far behind the robot (Hector SLAM's failure).
  EXPECT_LT(scan_only.pose().x_m - truth.x_m, -5.0);
}

}  // namespace
}  // namespace aimbot::stack
