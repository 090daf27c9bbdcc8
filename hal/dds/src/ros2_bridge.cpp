// Ros2Bridge's life cycle (participant, topics, QoS as ROS 2 sets them) and
// its two subscriptions. Publishing is in ros2_publish.cpp.
#include <cmath>
#include <functional>
#include <string>

#include "aimbot/hal/dds/ros2_convert.hpp"
#include "aimbot/hal/error.hpp"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "ros2_bridge_impl.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace aimbot::hal::dds {
namespace {

// ROS 2's QoS profiles: sensor data (best effort, keep last 5), default
// (reliable, keep last 10), and the latched tf_static/map pattern
// (reliable, transient local, keep last 1). Data representation XCDR1 as
// rmw_cyclonedds writes it. A reliable write blocks at most 100 ms.
struct RosQos {
  bool reliable;
  bool transient_local;
  int depth;
};
constexpr RosQos kSensorData{false, false, 5};
constexpr RosQos kDefault{true, false, 10};
constexpr RosQos kTf{true, false, 100};
constexpr RosQos kLatched{true, true, 1};

dds_qos_t* make_qos(const RosQos& r) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, r.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_MSECS(100));
  dds_qset_durability(q, r.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, r.depth);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  return q;
}

[[noreturn]] void fail(const Ros2BridgeOptions& o, const std::string& what, dds_return_t rc) {
  throw InputError("ros2: domain " + std::to_string(o.domain_id) + ": " + what + ": " + dds_strretcode(rc));
}

// Creates the topic and a writer (or reader) on it with the same QoS.
dds_entity_t make_endpoint(const Ros2Bridge::Impl& impl, const dds_topic_descriptor_t* type, const std::string& name,
                           const RosQos& r, bool writer) {
  const std::string topic_name = ros2_topic_name(impl.options.namespace_prefix, name);
  dds_qos_t* qos = make_qos(r);
  const dds_entity_t topic = dds_create_topic(impl.participant, type, topic_name.c_str(), qos, nullptr);
  dds_entity_t e = topic;
  if (topic >= 0) e = writer ? dds_create_writer(impl.participant, topic, qos, nullptr) : dds_create_reader(impl.participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (e < 0) fail(impl.options, "cannot create " + std::string(writer ? "writer" : "reader") + " for " + topic_name, e);
  return e;
}

void check_options(const Ros2BridgeOptions& o) {
  auto bad = [&](const std::string& what) { throw InputError("ros2: " + what); };
  if (o.domain_id < 0 || o.domain_id > 232) bad("domain_id " + std::to_string(o.domain_id) + " is outside [0, 232]");
  if (ros2_topic_name(o.namespace_prefix, "scan").empty()) bad("namespace '" + o.namespace_prefix + "' is not a ROS 2 namespace");
  for (const std::string* f : {&o.map_frame, &o.odom_frame, &o.base_frame, &o.laser_frame, &o.camera_frame})
    if (f->empty()) bad("a frame name is empty");
  if (!std::isfinite(o.stamp_offset_s)) bad("stamp_offset_s is not finite");
  for (double v : {o.odom_xy_variance_m2, o.odom_yaw_variance_rad2, o.odom_linear_variance_m2ps2,
                   o.odom_angular_variance_rad2ps2, o.unmeasured_variance})
    if (!std::isfinite(v) || v < 0.0) bad("an odometry variance is negative or not finite");
}

// Takes every sample waiting in `reader` (loaned, returned), oldest first.
void take_all(dds_entity_t reader, const std::function<void(const void*)>& on_sample) {
  constexpr int kBatch = 16;
  for (;;) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (int i = 0; i < n; ++i)
      if (infos[i].valid_data) on_sample(samples[i]);
    dds_return_loan(reader, samples, n);
    if (n < kBatch) return;
  }
}

}  // namespace

std::unique_ptr<Ros2Bridge> Ros2Bridge::create(const Ros2BridgeOptions& options) {
  check_options(options);
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->participant = dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), nullptr, nullptr);
  if (impl->participant < 0) fail(options, "cannot start DDS (check CYCLONEDDS_URI)", impl->participant);
  impl->scan_writer = make_endpoint(*impl, &sensor_msgs_msg_dds__LaserScan__desc, "scan", kSensorData, true);
  impl->cloud_writer = make_endpoint(*impl, &sensor_msgs_msg_dds__PointCloud2__desc, "camera/points", kSensorData, true);
  impl->odom_writer = make_endpoint(*impl, &nav_msgs_msg_dds__Odometry__desc, "odom", kDefault, true);
  impl->tf_writer = make_endpoint(*impl, &tf2_msgs_msg_dds__TFMessage__desc, "tf", kTf, true);
  impl->tf_static_writer = make_endpoint(*impl, &tf2_msgs_msg_dds__TFMessage__desc, "tf_static", kLatched, true);
  impl->map_writer = make_endpoint(*impl, &nav_msgs_msg_dds__OccupancyGrid__desc, "map", kLatched, true);
  impl->cmd_vel_reader = make_endpoint(*impl, &geometry_msgs_msg_dds__Twist__desc, "cmd_vel", kDefault, false);
  impl->goal_reader = make_endpoint(*impl, &geometry_msgs_msg_dds__PoseStamped__desc, "goal_pose", kDefault, false);
  return std::unique_ptr<Ros2Bridge>(new Ros2Bridge(std::move(impl)));
}

Ros2Bridge::Ros2Bridge(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Ros2Bridge::~Ros2Bridge() = default;

std::optional<Twist2> Ros2Bridge::take_cmd_vel() {
  std::optional<Twist2> newest;
  take_all(impl_->cmd_vel_reader, [&](const void* s) {
    const auto& m = *static_cast<const geometry_msgs_msg_dds__Twist_*>(s);
    if (std::isfinite(m.linear.x) && std::isfinite(m.angular.z))
      newest = Twist2{m.linear.x, m.angular.z};
    else
      ++impl_->rejected_cmd_vel;
  });
  return newest;
}

std::optional<Pose2> Ros2Bridge::take_goal_pose() {
  std::optional<Pose2> newest;
  take_all(impl_->goal_reader, [&](const void* s) {
    const auto& m = *static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(s);
    const auto& p = m.pose.position;
    const auto& o = m.pose.orientation;
    const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
    const std::string frame = m.header.frame_id ? m.header.frame_id : "";
    const bool ok = std::isfinite(p.x) && std::isfinite(p.y) && q.coeffs().allFinite() && q.norm() > 1e-9 &&
                    (frame.empty() || frame == impl_->options.map_frame);
    if (ok)
      newest = Pose2{p.x, p.y, quaternion_yaw(q.normalized())};
    else
      ++impl_->rejected_goal_pose;
  });
  return newest;
}

std::uint64_t Ros2Bridge::rejected_cmd_vel() const { return impl_->rejected_cmd_vel; }
std::uint64_t Ros2Bridge::rejected_goal_pose() const { return impl_->rejected_goal_pose; }
std::uint64_t Ros2Bridge::write_failures() const { return impl_->write_failures; }
const Ros2BridgeOptions& Ros2Bridge::options() const { return impl_->options; }

}  // namespace aimbot::hal::dds
