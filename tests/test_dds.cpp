// Ros2Bridge (hal/dds) against dds_peer, a separate process standing in for
// a ROS 2 machine: discovery on loopback only (kLocalhostConfig through
// CYCLONEDDS_URI), one DDS domain per test so ctest -j runs them apart.
// Timeouts are failure guards only.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <iostream>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "aimbot/hal/dds/ros2_bridge.hpp"
#include "aimbot/hal/error.hpp"
#include "cli_util.hpp"
#include "dds_expected.hpp"
#include "test_util.hpp"

extern char** environ;

namespace aimbot::hal::dds {
namespace {

namespace t = aimbot::dds_test;
using Clock = std::chrono::steady_clock;

// dds_peer MODE DOMAIN, its stdout in a file; killed if it outlives the guard.
class Peer {
 public:
  Peer(const std::string& mode, int domain)
      : out_(testing::TempDir() + "dds_peer_" + mode + "_" + std::to_string(domain) + "_" + std::to_string(getpid()) + ".txt") {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const std::string d = std::to_string(domain);
    char* argv[] = {const_cast<char*>(DDS_PEER_EXE), const_cast<char*>(mode.c_str()), const_cast<char*>(d.c_str()), nullptr};
    spawned_ = posix_spawn(&pid_, DDS_PEER_EXE, &actions, nullptr, argv, environ) == 0;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Peer() {
    if (running()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool spawned() const { return spawned_; }
  // True once exited (status in exit_code()).
  bool poll() {
    if (!running()) return true;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return false;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
  }
  int exit_code() const { return exit_code_; }
  std::string output() const {
    std::ifstream in(out_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  bool running() const { return spawned_ && exit_code_ < 0; }
  std::string out_;
  pid_t pid_ = -1;
  bool spawned_ = false;
  int exit_code_ = -1;
};

class Ros2BridgeTest : public testing::Test {
 protected:
  void SetUp() override {
    if (const char* uri = std::getenv("CYCLONEDDS_URI")) saved_uri_ = uri;
    setenv("CYCLONEDDS_URI", t::kLocalhostConfig, 1);
  }
  void TearDown() override {
    if (saved_uri_)
      setenv("CYCLONEDDS_URI", saved_uri_->c_str(), 1);
    else
      unsetenv("CYCLONEDDS_URI");
  }
  std::optional<std::string> saved_uri_;

  static Ros2BridgeOptions options(int domain) {
    Ros2BridgeOptions o;
    o.domain_id = domain;
    o.odom_xy_variance_m2 = t::kXyVar;
    o.odom_yaw_variance_rad2 = t::kYawVar;
    o.odom_linear_variance_m2ps2 = t::kLinearVar;
    o.odom_angular_variance_rad2ps2 = t::kAngularVar;
    o.unmeasured_variance = t::kUnmeasuredVar;
    return o;
  }

  static std::vector<StaticTransform> static_transforms() {
    StaticTransform laser{"base_footprint", "laser", Eigen::Isometry3d::Identity()};
    laser.T_parent_child.translation() = Eigen::Vector3d(t::kLaserX_m, 0.0, t::kLaserZ_m);
    StaticTransform camera{"base_footprint", "camera", Eigen::Isometry3d::Identity()};
    camera.T_parent_child.translation() = Eigen::Vector3d(0.0, t::kCameraY_m, t::kCameraZ_m);
    camera.T_parent_child.linear() = Eigen::AngleAxisd(t::kCameraYaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return {laser, camera};
  }

  // Runs `step` every 20 ms until the peer exits (guard: 40 s, then killed).
  static void run_until_exit(Peer& peer, const std::function<void()>& step) {
    const auto guard = Clock::now() + std::chrono::seconds(40);
    while (!peer.poll() && Clock::now() < guard) {
      step();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(peer.poll()) << "peer still running after 40 s:\n" << peer.output();
  }
};

TEST_F(Ros2BridgeTest, PeerReceivesEveryTopicAndItsCommandsComeBack) {
  const auto bridge = Ros2Bridge::create(options(171));
  Peer peer("receive", 171);
  ASSERT_TRUE(peer.spawned());
  std::optional<Twist2> cmd;
  std::optional<Pose2> goal;
  auto take = [&] {
    if (auto c = bridge->take_cmd_vel()) cmd = c;
    if (auto g = bridge->take_goal_pose()) goal = g;
  };
  run_until_exit(peer, [&] {
    bridge->publish_scan(t::scan());
    bridge->publish_odometry(t::kStamp_s, t::kOdomBase, t::kTwistBase);
    bridge->publish_tf(t::kStamp_s, t::kMapOdom, t::kOdomBase);
    bridge->publish_tf_static(t::kStamp_s, static_transforms());
    bridge->publish_map(t::kStamp_s, t::map());
    const auto colours = t::cloud_colours();
    bridge->publish_cloud(t::kStamp_s, t::cloud_points(), colours);
    take();
  });
  take();
  const std::string out = peer.output();
  std::cout << out;
  EXPECT_EQ(peer.exit_code(), 0) << out;
  // The bridge's endpoints as discovered: ROS 2 type names and QoS.
  EXPECT_NE(out.find("discovered rt/scan sensor_msgs::msg::dds_::LaserScan_ best_effort volatile"), std::string::npos);
  EXPECT_NE(out.find("discovered rt/map nav_msgs::msg::dds_::OccupancyGrid_ reliable transient_local"), std::string::npos);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->linear_mps, t::kCmdVel.linear_mps);
  EXPECT_EQ(cmd->angular_radps, t::kCmdVel.angular_radps);
  ASSERT_TRUE(goal.has_value());
  EXPECT_NEAR(goal->x_m, t::kGoal.x_m, 1e-12);
  EXPECT_NEAR(goal->y_m, t::kGoal.y_m, 1e-12);
  EXPECT_NEAR(goal->yaw_rad, t::kGoal.yaw_rad, 1e-12);
  EXPECT_EQ(bridge->rejected_cmd_vel(), 0u);
  EXPECT_EQ(bridge->write_failures(), 0u);
}

TEST_F(Ros2BridgeTest, LateJoinerGetsTheLatchedMapAndStaticTransforms) {
  const auto bridge = Ros2Bridge::create(options(172));
  bridge->publish_map(t::kStamp_s, t::map());
  bridge->publish_tf_static(t::kStamp_s, {static_transforms()[0]});
  bridge->publish_tf_static(t::kStamp_s, {static_transforms()[1]});  // adds to the set, keeps laser
  Peer peer("late", 172);  // starts after every write; nothing is published again
  ASSERT_TRUE(peer.spawned());
  run_until_exit(peer, [] {});
  EXPECT_EQ(peer.exit_code(), 0) << peer.output();
}

TEST_F(Ros2BridgeTest, NonFiniteAndWrongFrameCommandsAreRefusedAndCounted) {
  const auto bridge = Ros2Bridge::create(options(173));
  Peer peer("bad_commands", 173);
  ASSERT_TRUE(peer.spawned());
  run_until_exit(peer, [] {});
  ASSERT_EQ(peer.exit_code(), 0) << peer.output();
  // The peer sent a valid cmd_vel then a NaN one; a valid goal, then one at
  // x = inf and one in the odom frame. All were acknowledged before it exited.
  const auto cmd = bridge->take_cmd_vel();
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->linear_mps, t::kCmdVel.linear_mps);
  EXPECT_EQ(bridge->rejected_cmd_vel(), 1u);
  const auto goal = bridge->take_goal_pose();
  ASSERT_TRUE(goal.has_value());
  EXPECT_NEAR(goal->x_m, t::kGoal.x_m, 1e-12);
  EXPECT_EQ(bridge->rejected_goal_pose(), 2u);
  EXPECT_FALSE(bridge->take_cmd_vel().has_value());  // nothing new since
  EXPECT_FALSE(bridge->take_goal_pose().has_value());
}

TEST_F(Ros2BridgeTest, BadOptionsAndABrokenDdsConfigAreInputErrors) {
  Ros2BridgeOptions o = options(174);
  o.domain_id = 233;
  EXPECT_THROW(Ros2Bridge::create(o), InputError);
  o = options(174);
  o.namespace_prefix = "robot//1";
  EXPECT_THROW(Ros2Bridge::create(o), InputError);
  o = options(174);
  o.base_frame = "";
  EXPECT_THROW(Ros2Bridge::create(o), InputError);
  setenv("CYCLONEDDS_URI", "<CycloneDDS><Domain><General><NoSuchSetting>1</NoSuchSetting></General></Domain></CycloneDDS>", 1);
  try {
    Ros2Bridge::create(options(174));
    ADD_FAILURE() << "a broken CYCLONEDDS_URI was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ros2: domain 174: cannot start DDS"), std::string::npos) << e.what();
  }
}

TEST_F(Ros2BridgeTest, MalformedInputIsALogicErrorNotAWrite) {
  const auto bridge = Ros2Bridge::create(options(175));
  OccupancyGrid g = t::map();
  g.cells.pop_back();
  EXPECT_THROW(bridge->publish_map(t::kStamp_s, g), LogicError);
  EXPECT_THROW(bridge->publish_odometry(std::numeric_limits<double>::quiet_NaN(), {}, {}), LogicError);
  const std::vector<Rgb8> one_colour = {Rgb8(1, 2, 3)};
  EXPECT_THROW(bridge->publish_cloud(t::kStamp_s, t::cloud_points(), one_colour), LogicError);
}

}  // namespace
}  // namespace aimbot::hal::dds

namespace aimbot::hal::dds {
namespace {

// `aimbot run --ros2-domain` (tools/src/ros2_link.hpp) against dds_peer's
// robot mode: a simulated SLAM run in a closed room with no task of its own,
// so the peer's cmd_vel (teleop) and then its goal_pose drive it.
class DdsRun : public Ros2BridgeTest {};

TEST_F(DdsRun, AimbotRunPublishesTheRobotAndDrivesToAGoalPose) {
  const std::string dir = aimbot::test::temp_dir("run");
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  aimbot::test::write_file(dir + "/ros2.yaml",
                           "world: room.sdf\nstart: {x_m: 2, y_m: 2}\nduration_s: 40\nsensors: {camera: {enabled: false}}\n"
                           "stack: {localization: {mode: slam}}\n");
  Peer peer("robot", 174);
  ASSERT_TRUE(peer.spawned());
  const aimbot::test::CliRun r = aimbot::test::run_cli("run " + dir + "/ros2.yaml --quiet --ros2-domain 174 --out " + dir + "/o", dir);
  run_until_exit(peer, [] {});
  const std::string out = peer.output();
  EXPECT_EQ(peer.exit_code(), 0) << out << "\naimbot:\n" << r.err;
  EXPECT_NE(r.err.find("ros2: goal_pose x 1.000 m, y 0.000 m, yaw 0.0 deg: navigating"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cmd_vel received: driving (teleop)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 goal_pose (1 applied)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 cmd_vel (1 applied)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0 DDS write failures"), std::string::npos) << r.err;
}

TEST_F(DdsRun, BadRos2KeyOrDomainIsOneLineExitTwo) {
  const std::string dir = aimbot::test::temp_dir("bad");
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  const std::string base = "world: room.sdf\nstart: {x_m: 2, y_m: 2}\nduration_s: 1\n";
  aimbot::test::write_file(dir + "/typo.yaml", base + "ros2: {enabld: true}\n");
  aimbot::test::expect_one_line_error(aimbot::test::run_cli("run " + dir + "/typo.yaml --out " + dir + "/o", dir),
                                      {"typo.yaml", "ros2.enabld", "unknown key"});
  aimbot::test::write_file(dir + "/domain.yaml", base + "ros2: {enabled: true, domain_id: 233}\n");
  aimbot::test::expect_one_line_error(aimbot::test::run_cli("run " + dir + "/domain.yaml --out " + dir + "/o", dir),
                                      {"domain.yaml", "ros2.domain_id"});
  aimbot::test::write_file(dir + "/ok.yaml", base);
  aimbot::test::expect_one_line_error(aimbot::test::run_cli("run " + dir + "/ok.yaml --ros2-domain 300 --out " + dir + "/o", dir),
                                      {"--ros2-domain"});
  aimbot::test::expect_one_line_error(aimbot::test::run_cli("run " + dir + "/ok.yaml --ros2-domain x --out " + dir + "/o", dir),
                                      {"--ros2-domain", "not a number"});
}

}  // namespace
}  // namespace aimbot::hal::dds
