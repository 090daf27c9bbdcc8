// The "other machine" for test_dds: a separate process that talks to
// Ros2Bridge only through DDS, as a ROS 2 node would, using its own
// idlc-generated types (with XTypes information, unlike the bridge's).
//   dds_peer receive DOMAIN       check every published topic (data, type
//                                  names and QoS as discovered), send cmd_vel
//                                  and goal_pose
//   dds_peer late DOMAIN          check that rt/map and rt/tf_static, written
//                                  before this process started, arrive
//   dds_peer bad_commands DOMAIN  send a valid then a NaN cmd_vel; a valid,
//                                  a non-finite and a wrong-frame goal_pose
//   dds_peer robot DOMAIN         `aimbot run --ros2-domain` (tools/src/ros2_link.hpp):
//                                  its scan, odom, tf, tf_static and map in the
//                                  robot's frames; once the map came, a cmd_vel
//                                  and a goal_pose 1 m ahead (map frame), then
//                                  the odometry must show the robot drove there
// Prints one line per discovered endpoint and per failure; exit status 0 when
// every check passed, 1 on a failed check, 2 when something never arrived
// within 20 s (a failure guard, not a pass criterion).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "dds_expected.hpp"
#include "dds_peer_checks.hpp"

namespace t = aimbot::dds_test;

namespace {

dds_entity_t g_participant = 0;

dds_qos_t* ros_qos(bool reliable, bool transient_local, int depth) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(1));
  dds_qset_durability(q, transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  return q;
}

dds_entity_t endpoint(const dds_topic_descriptor_t* type, const char* name, bool reliable, bool latched, int depth,
                      bool writer) {
  dds_qos_t* q = ros_qos(reliable, latched, depth);
  const dds_entity_t topic = dds_create_topic(g_participant, type, name, nullptr, nullptr);
  const dds_entity_t e = writer ? dds_create_writer(g_participant, topic, q, nullptr) : dds_create_reader(g_participant, topic, q, nullptr);
  dds_delete_qos(q);
  if (topic < 0 || e < 0) {
    std::printf("FAIL cannot create endpoint on %s: %s\n", name, dds_strretcode(e));
    std::exit(1);
  }
  return e;
}

// Takes one valid sample (loaned) and hands it to `check`; true if one came.
bool take_one(dds_entity_t reader, const std::function<void(const void*)>& check) {
  void* samples[1] = {nullptr};
  dds_sample_info_t info;
  bool got = false;
  while (!got && dds_take(reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data) {
      check(samples[0]);
      got = true;
    }
    dds_return_loan(reader, samples, 1);
  }
  return got;
}

bool take_cdr(dds_entity_t reader, std::vector<std::uint8_t>& bytes) {
  ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  if (dds_takecdr(reader, &sd, 1, &info, 0) <= 0) return false;
  bytes.resize(ddsi_serdata_size(sd));
  ddsi_serdata_to_ser(sd, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(sd);
  return info.valid_data;
}

// What a ROS 2 node must see of each bridge endpoint in discovery.
struct Expected {
  const char* type_name;
  bool reliable;
  bool transient_local;
  int depth;
};

std::string qos_text(const dds_qos_t* q) {
  std::string s;
  dds_reliability_kind_t rel;
  dds_durability_kind_t dur;
  dds_history_kind_t hist;
  int32_t depth = 0;
  uint32_t n = 0;
  dds_data_representation_id_t* reps = nullptr;
  if (dds_qget_reliability(q, &rel, nullptr)) s += rel == DDS_RELIABILITY_RELIABLE ? " reliable" : " best_effort";
  if (dds_qget_durability(q, &dur)) s += dur == DDS_DURABILITY_TRANSIENT_LOCAL ? " transient_local" : (dur == DDS_DURABILITY_VOLATILE ? " volatile" : " other");
  if (dds_qget_history(q, &hist, &depth)) s += hist == DDS_HISTORY_KEEP_LAST ? " keep_last " + std::to_string(depth) : " keep_all";
  if (dds_qget_data_representation(q, &n, &reps)) {
    for (uint32_t i = 0; i < n; ++i) s += reps[i] == DDS_DATA_REPRESENTATION_XCDR1 ? " xcdr1" : " xcdr" + std::to_string(reps[i]);
    dds_free(reps);
  }
  return s;
}

// Reads the builtin topic (DCPSPublication or DCPSSubscription); for every
// endpoint of another participant on an expected topic, prints it and checks
// its type name and QoS. Marks seen topics in `seen`.
void check_discovery(dds_entity_t reader, const std::map<std::string, Expected>& expected, std::map<std::string, bool>& seen,
                     t::Failures& failures) {
  dds_guid_t self;
  dds_get_guid(g_participant, &self);
  void* samples[8] = {};
  dds_sample_info_t infos[8];
  const dds_return_t n = dds_take(reader, samples, infos, 8, 8);
  for (int i = 0; i < n; ++i) {
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
    if (!infos[i].valid_data || std::memcmp(&e->participant_key, &self, sizeof self) == 0) continue;
    const auto it = expected.find(e->topic_name);
    if (it == expected.end()) continue;
    const std::string qos = qos_text(e->qos);
    std::printf("discovered %s %s%s\n", e->topic_name, e->type_name, qos.c_str());
    const Expected& x = it->second;
    const std::string want = std::string(x.reliable ? " reliable" : " best_effort") +
                             (x.transient_local ? " transient_local" : " volatile") + " keep_last " +
                             std::to_string(x.depth) + " xcdr1";
    if (std::string(e->type_name) != x.type_name) failures.push_back(std::string(e->topic_name) + " type " + e->type_name);
    if (qos != want) failures.push_back(std::string(e->topic_name) + " QoS" + qos + ", want" + want);
    seen[e->topic_name] = true;
  }
  if (n > 0) dds_return_loan(reader, samples, n);
}

bool matched(dds_entity_t writer) {
  dds_publication_matched_status_t st;
  return dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK && st.current_count > 0;
}

geometry_msgs_msg_dds__PoseStamped_ goal(double x, const char* frame) {
  geometry_msgs_msg_dds__PoseStamped_ g{};
  g.header.frame_id = const_cast<char*>(frame);
  g.pose.position = {x, t::kGoal.y_m, 0.0};
  g.pose.orientation = {0.0, 0.0, std::sin(t::kGoal.yaw_rad / 2), std::cos(t::kGoal.yaw_rad / 2)};
  return g;
}

}  // namespace

int run_receive(t::Failures& failures, std::map<std::string, bool>& done, dds_time_t deadline);
int run_late(t::Failures& failures, std::map<std::string, bool>& done, dds_time_t deadline);
int run_bad_commands(t::Failures& failures, std::map<std::string, bool>& done, dds_time_t deadline);
int run_robot(t::Failures& failures, std::map<std::string, bool>& done, dds_time_t deadline);

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: dds_peer receive|late|bad_commands|robot DOMAIN\n");
    return 1;
  }
  const std::string mode = argv[1];
  g_participant = dds_create_participant(static_cast<dds_domainid_t>(std::atoi(argv[2])), nullptr, nullptr);
  if (g_participant < 0) {
    std::printf("FAIL cannot create participant: %s\n", dds_strretcode(g_participant));
    return 1;
  }
  t::Failures failures;
  std::map<std::string, bool> done;
  // The robot mode waits for a whole simulated run (a failure guard only).
  const dds_time_t deadline = dds_time() + (mode == "robot" ? DDS_SECS(60) : DDS_SECS(20));
  const int rc = mode == "receive" ? run_receive(failures, done, deadline)
                 : mode == "late"  ? run_late(failures, done, deadline)
                 : mode == "robot" ? run_robot(failures, done, deadline)
                                   : run_bad_commands(failures, done, deadline);
  for (const auto& [what, ok] : done)
    if (!ok) std::printf("MISSING %s\n", what.c_str());
  for (const std::string& f : failures) std::printf("FAIL %s\n", f.c_str());
  dds_delete(g_participant);
  std::fflush(stdout);
  return rc != 0 ? rc : (failures.empty() ? 0 : 1);
}


namespace {

bool all_done(const std::map<std::string, bool>& done) {
  for (const auto& [what, ok] : done)
    if (!ok) return false;
  return true;
}

// Polls until everything in `done` is true or the deadline passes (exit 2).
int poll(std::map<std::string, bool>& done, dds_time_t deadline, const std::function<void()>& step) {
  while (!all_done(done)) {
    if (dds_time() > deadline) return 2;
    step();
    dds_sleepfor(DDS_MSECS(10));
  }
  return 0;
}

template <typename T>
void take_checked(dds_entity_t reader, const char* what, void (*check)(const T&, t::Failures&), t::Failures& f,
                  std::map<std::string, bool>& done) {
  if (!done[what] && take_one(reader, [&](const void* s) { check(*static_cast<const T*>(s), f); })) done[what] = true;
}

}  // namespace

int run_receive(t::Failures& f, std::map<std::string, bool>& done, dds_time_t deadline) {
  const dds_entity_t scan = endpoint(&sensor_msgs_msg_dds__LaserScan__desc, "rt/scan", false, false, 5, false);
  const dds_entity_t scan_raw = endpoint(&sensor_msgs_msg_dds__LaserScan__desc, "rt/scan", false, false, 5, false);
  const dds_entity_t cloud = endpoint(&sensor_msgs_msg_dds__PointCloud2__desc, "rt/camera/points", false, false, 5, false);
  const dds_entity_t odom = endpoint(&nav_msgs_msg_dds__Odometry__desc, "rt/odom", true, false, 10, false);
  const dds_entity_t tf = endpoint(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf", true, false, 100, false);
  const dds_entity_t tf_static = endpoint(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf_static", true, true, 1, false);
  const dds_entity_t map = endpoint(&nav_msgs_msg_dds__OccupancyGrid__desc, "rt/map", true, true, 1, false);
  const dds_entity_t cmd_vel = endpoint(&geometry_msgs_msg_dds__Twist__desc, "rt/cmd_vel", true, false, 10, true);
  const dds_entity_t goal_pose = endpoint(&geometry_msgs_msg_dds__PoseStamped__desc, "rt/goal_pose", true, false, 10, true);
  const dds_entity_t pubs = dds_create_reader(g_participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  const dds_entity_t subs = dds_create_reader(g_participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  const std::map<std::string, Expected> writers = {
      {"rt/scan", {"sensor_msgs::msg::dds_::LaserScan_", false, false, 5}},
      {"rt/camera/points", {"sensor_msgs::msg::dds_::PointCloud2_", false, false, 5}},
      {"rt/odom", {"nav_msgs::msg::dds_::Odometry_", true, false, 10}},
      {"rt/tf", {"tf2_msgs::msg::dds_::TFMessage_", true, false, 100}},
      {"rt/tf_static", {"tf2_msgs::msg::dds_::TFMessage_", true, true, 1}},
      {"rt/map", {"nav_msgs::msg::dds_::OccupancyGrid_", true, true, 1}}};
  const std::map<std::string, Expected> readers = {
      {"rt/cmd_vel", {"geometry_msgs::msg::dds_::Twist_", true, false, 10}},
      {"rt/goal_pose", {"geometry_msgs::msg::dds_::PoseStamped_", true, false, 10}}};
  std::map<std::string, bool> seen;
  for (const char* what : {"scan", "scan_cdr", "cloud", "odom", "tf", "tf_static", "map", "sent cmd_vel", "sent goal_pose",
                           "discovered writers", "discovered readers"})
    done[what] = false;
  const int rc = poll(done, deadline, [&] {
    take_checked(scan, "scan", &t::check_scan, f, done);
    std::vector<std::uint8_t> bytes;
    if (!done["scan_cdr"] && take_cdr(scan_raw, bytes)) {
      t::check_scan_cdr(bytes, f);
      done["scan_cdr"] = true;
    }
    take_checked(cloud, "cloud", &t::check_cloud, f, done);
    take_checked(odom, "odom", &t::check_odometry, f, done);
    take_checked(tf, "tf", &t::check_tf, f, done);
    take_checked(tf_static, "tf_static", &t::check_tf_static, f, done);
    take_checked(map, "map", &t::check_map, f, done);
    check_discovery(pubs, writers, seen, f);
    check_discovery(subs, readers, seen, f);
    done["discovered writers"] = seen.size() >= writers.size();
    done["discovered readers"] = seen.size() == writers.size() + readers.size();
    if (!done["sent cmd_vel"] && matched(cmd_vel)) {
      const geometry_msgs_msg_dds__Twist_ m{{t::kCmdVel.linear_mps, 0, 0}, {0, 0, t::kCmdVel.angular_radps}};
      done["sent cmd_vel"] = dds_write(cmd_vel, &m) == DDS_RETCODE_OK;
    }
    if (!done["sent goal_pose"] && matched(goal_pose)) {
      const auto m = goal(t::kGoal.x_m, "map");
      done["sent goal_pose"] = dds_write(goal_pose, &m) == DDS_RETCODE_OK;
    }
  });
  if (dds_wait_for_acks(cmd_vel, DDS_SECS(5)) != 0 || dds_wait_for_acks(goal_pose, DDS_SECS(5)) != 0)
    f.push_back("commands not acknowledged by the bridge");
  return rc;
}

int run_late(t::Failures& f, std::map<std::string, bool>& done, dds_time_t deadline) {
  const dds_entity_t tf_static = endpoint(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf_static", true, true, 1, false);
  const dds_entity_t map = endpoint(&nav_msgs_msg_dds__OccupancyGrid__desc, "rt/map", true, true, 1, false);
  done["tf_static"] = done["map"] = false;
  return poll(done, deadline, [&] {
    take_checked(tf_static, "tf_static", &t::check_tf_static, f, done);
    take_checked(map, "map", &t::check_map, f, done);
  });
}

int run_bad_commands(t::Failures& f, std::map<std::string, bool>& done, dds_time_t deadline) {
  const dds_entity_t cmd_vel = endpoint(&geometry_msgs_msg_dds__Twist__desc, "rt/cmd_vel", true, false, 10, true);
  const dds_entity_t goal_pose = endpoint(&geometry_msgs_msg_dds__PoseStamped__desc, "rt/goal_pose", true, false, 10, true);
  done["matched"] = false;
  const int rc = poll(done, deadline, [&] { done["matched"] = matched(cmd_vel) && matched(goal_pose); });
  if (rc != 0) return rc;
  const double nan = std::nan("");
  const geometry_msgs_msg_dds__Twist_ good{{t::kCmdVel.linear_mps, 0, 0}, {0, 0, t::kCmdVel.angular_radps}};
  const geometry_msgs_msg_dds__Twist_ bad{{nan, 0, 0}, {0, 0, 0.1}};
  const auto good_goal = goal(t::kGoal.x_m, "map");
  const auto inf_goal = goal(INFINITY, "map");
  const auto odom_goal = goal(t::kGoal.x_m, "odom");
  bool ok = dds_write(cmd_vel, &good) == 0 && dds_write(cmd_vel, &bad) == 0;
  ok = ok && dds_write(goal_pose, &good_goal) == 0 && dds_write(goal_pose, &inf_goal) == 0 && dds_write(goal_pose, &odom_goal) == 0;
  if (!ok) f.push_back("write failed");
  if (dds_wait_for_acks(cmd_vel, DDS_SECS(5)) != 0 || dds_wait_for_acks(goal_pose, DDS_SECS(5)) != 0)
    f.push_back("commands not acknowledged by the bridge");
  return 0;
}

namespace {

bool frame_is(const char* frame, const char* want) { return frame && std::strcmp(frame, want) == 0; }

const geometry_msgs_msg_dds__TransformStamped_* find_transform(const tf2_msgs_msg_dds__TFMessage_& m, const char* parent,
                                                                const char* child) {
  for (std::uint32_t i = 0; i < m.transforms._length; ++i) {
    const auto& tr = m.transforms._buffer[i];
    if (frame_is(tr.header.frame_id, parent) && frame_is(tr.child_frame_id, child)) return &tr;
  }
  return nullptr;
}

}  // namespace

int run_robot(t::Failures& f, std::map<std::string, bool>& done, dds_time_t deadline) {
  const dds_entity_t scan = endpoint(&sensor_msgs_msg_dds__LaserScan__desc, "rt/scan", false, false, 5, false);
  const dds_entity_t odom = endpoint(&nav_msgs_msg_dds__Odometry__desc, "rt/odom", true, false, 10, false);
  const dds_entity_t tf = endpoint(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf", true, false, 100, false);
  const dds_entity_t tf_static = endpoint(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf_static", true, true, 1, false);
  const dds_entity_t map = endpoint(&nav_msgs_msg_dds__OccupancyGrid__desc, "rt/map", true, true, 1, false);
  const dds_entity_t cmd_vel = endpoint(&geometry_msgs_msg_dds__Twist__desc, "rt/cmd_vel", true, false, 10, true);
  const dds_entity_t goal_pose = endpoint(&geometry_msgs_msg_dds__PoseStamped__desc, "rt/goal_pose", true, false, 10, true);
  for (const char* what : {"scan", "odom", "tf", "tf_static", "map", "sent cmd_vel", "sent goal_pose", "drove to the goal"}) done[what] = false;
  constexpr double kGoalAheadM = 1.0;
  double odom_x_m = 0.0;
  const auto expect = [&](bool ok, const std::string& what) {
    if (!ok) f.push_back(what);
  };
  const int rc = poll(done, deadline, [&] {
    take_one(scan, [&](const void* s) {
      const auto& m = *static_cast<const sensor_msgs_msg_dds__LaserScan_*>(s);
      if (done["scan"]) return;
      expect(frame_is(m.header.frame_id, "laser"), "scan frame_id");
      expect(m.ranges._length > 100 && m.angle_increment > 0.0f && m.range_max > m.range_min, "scan geometry");
      std::printf("scan: %u ranges at t = %d.%09u\n", m.ranges._length, m.header.stamp.sec, m.header.stamp.nanosec);
      done["scan"] = true;
    });
    take_one(odom, [&](const void* s) {
      const auto& m = *static_cast<const nav_msgs_msg_dds__Odometry_*>(s);
      expect(frame_is(m.header.frame_id, "odom") && frame_is(m.child_frame_id, "base_footprint"), "odom frames");
      odom_x_m = m.pose.pose.position.x;
      done["odom"] = true;
      if (done["sent goal_pose"] && odom_x_m > 0.5 * kGoalAheadM && !done["drove to the goal"]) {
        std::printf("odom: x %.3f m after the goal\n", odom_x_m);
        done["drove to the goal"] = true;
      }
    });
    take_one(tf, [&](const void* s) {
      const auto& m = *static_cast<const tf2_msgs_msg_dds__TFMessage_*>(s);
      if (done["tf"]) return;
      expect(find_transform(m, "map", "odom") && find_transform(m, "odom", "base_footprint"), "tf: map -> odom and odom -> base_footprint");
      done["tf"] = true;
    });
    take_one(tf_static, [&](const void* s) {
      const auto* laser = find_transform(*static_cast<const tf2_msgs_msg_dds__TFMessage_*>(s), "base_footprint", "laser");
      expect(laser && laser->transform.translation.z > 0.0, "tf_static: base_footprint -> laser above the floor");
      done["tf_static"] = true;
    });
    take_one(map, [&](const void* s) {
      const auto& m = *static_cast<const nav_msgs_msg_dds__OccupancyGrid_*>(s);
      if (done["map"]) return;
      expect(frame_is(m.header.frame_id, "map"), "map frame_id");
      expect(m.info.width > 0 && m.info.height > 0 && m.data._length == m.info.width * m.info.height && m.info.resolution > 0.0f,
             "map size");
      std::printf("map: %u x %u cells of %.3f m\n", m.info.width, m.info.height, static_cast<double>(m.info.resolution));
      done["map"] = true;
    });
    // Commands once the robot has a map to plan in.
    if (done["map"] && !done["sent cmd_vel"] && matched(cmd_vel)) {
      const geometry_msgs_msg_dds__Twist_ m{{t::kCmdVel.linear_mps, 0, 0}, {0, 0, t::kCmdVel.angular_radps}};
      done["sent cmd_vel"] = dds_write(cmd_vel, &m) == DDS_RETCODE_OK;
    }
    if (done["map"] && !done["sent goal_pose"] && matched(goal_pose)) {
      geometry_msgs_msg_dds__PoseStamped_ g{};
      g.header.frame_id = const_cast<char*>("map");
      g.pose.position = {kGoalAheadM, 0.0, 0.0};
      g.pose.orientation = {0.0, 0.0, 0.0, 1.0};
      done["sent goal_pose"] = dds_write(goal_pose, &g) == DDS_RETCODE_OK;
    }
  });
  std::printf("last odom x %.3f m\n", odom_x_m);
  return rc;
}
