#include "aimbot/stack/mapping_pipeline.hpp"

#include <cmath>

namespace aimbot::stack {

GraphSlamOptions MappingPipelineOptions::default_slam_options() {
  GraphSlamOptions o;
  // The EKF's pose is the prediction for scan-to-submap matching.
  o.local_matching = true;
  o.odom_sigma_xy_floor_m = 0.005;
  o.odom_sigma_xy_per_m = 0.01;
  o.odom_sigma_yaw_floor_rad = 0.002;
  o.odom_sigma_yaw_per_rad = 0.01;
  // With EKF-grade drift the loop search can be narrow, and closures that fix
  // translation in one direction only (a corridor seen again) are left out.
  o.loop_window = {0.5, 0.1, 0.0};
  o.loop_min_conditioning = 0.02;
  o.loop_max_correction_m = 0.25;
  o.loop_max_correction_rad = 0.05;
  // Only places visited again after a while close loops: the EKF already
  // ties consecutive submaps together, and re-matching them adds only their
  // discretisation error.
  o.loop_min_node_gap = 3 * o.keyframes_per_submap;
  // Rooms and flats, not hospitals: the EKF's drift never outgrows the
  // narrow window there, and a wide search would only add aliases.
  o.global_loop_closure = false;
  // Live, a kidnapped robot must notice (graph_slam.hpp, lost and found).
  o.lost_after_failed_matches = 3;
  return o;
}

MappingPipeline::MappingPipeline(const hal::Pose2& T_base_laser, const MappingPipelineOptions& options)
    : options_(options), mount_(T_base_laser), ekf_([&] {
        PoseEkfConfig c = options.ekf;
        c.mode = options.use_odometry ? PoseEkfMode::kOdometryAndScanMatcher : PoseEkfMode::kScanMatcherOnly;
        return c;
      }()),
      matcher_(options.scan_matcher), slam_(options.slam) {}

void MappingPipeline::add_odometry(const hal::Pose2& T_odom_base, hal::Stamp stamp) {
  if (!options_.use_odometry) return;
  if (odom_last_) ekf_.predict_odometry(between(*odom_last_, T_odom_base), stamp);
  else odom_at_scan_ = T_odom_base;
  odom_last_ = T_odom_base;
}

void MappingPipeline::add_imu(const hal::ImuSample& s) {
  if (!options_.use_imu) return;
  if (imu_last_ >= 0) ekf_.update_gyro(s.angular_velocity_radps.z(), s.stamp - imu_last_);
  imu_last_ = s.stamp;
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
  ekf_.update_magnetometer(std::atan2(R(1, 0), R(0, 0)), s.stamp);
}

void MappingPipeline::add_scan(const hal::LaserScan& scan) {
  const hal::Pose2 odom_now = odom_last_.value_or(hal::Pose2{});
  if (have_reference_) {
    // Odometry's increment since the reference scan, in the laser frame.
    const hal::Pose2 guess = options_.use_odometry
                                 ? compose(compose(inverse(mount_), between(odom_at_scan_, odom_now)), mount_)
                                 : hal::Pose2{};
    const ScanMatchResult r = matcher_.match(scan, guess);
    if (r.converged) {
      const BaseIncrement b = laser_increment_to_base(r.delta, r.covariance, mount_);
      ekf_.update_scan_match(b.delta_base, b.covariance, scan.stamp);
    } else {
      ekf_.mark_scan_reference(scan.stamp);
    }
  } else {
    ekf_.mark_scan_reference(scan.stamp);
  }
  matcher_.set_reference(scan);
  have_reference_ = true;
  odom_at_scan_ = odom_now;
  if (options_.run_slam) slam_.add_scan(scan, mount_, ekf_.pose());
}

}  // namespace aimbot::stack
