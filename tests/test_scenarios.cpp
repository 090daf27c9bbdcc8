// Scenario loading and running: determinism, unknown keys, out-of-range values.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/sim/world.hpp"
#include "mission_timeline.hpp"
#include "run_scenario.hpp"
#include "scenario.hpp"
#include "test_util.hpp"

namespace aimbot::tools {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// A 12 s drive in the test room with every sensor on.
std::string small_scenario(const std::string& dir, const std::string& extra = "", const std::string& sensors_extra = "") {
  test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models()));
  return test::write_file(dir + "/s.yaml",
      "name: tiny\nworld: room.sdf\nseed: 7\nduration_s: 12\nstart: {x_m: 2, y_m: 2, yaw_deg: 0}\n"
      "scripted_drive:\n  speed_mps: 0.5\n  waypoints: [[5, 2], [5, 5]]\n" +
      extra + "criteria:\n  - {metric: collisions, op: '==', threshold: 0}\n" +
      "sensors:\n  camera: {rate_hz: 1, width_px: 160, height_px: 120}\n" + sensors_extra);
}

template <typename F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, SameSeedGivesBitIdenticalLogsAndAnotherSeedDoesNot) {
  const std::string dir = test::temp_dir("s");
  const Scenario sc = load_scenario(small_scenario(dir));
  auto run = [&](const std::string& out, std::optional<std::uint64_t> seed) {
    RunOptions o;
    o.out_dir = dir + "/" + out;
    o.seed = seed;
    const auto report = run_scenario(sc, o);
    EXPECT_TRUE(report.passed());
    return std::make_pair(slurp(o.out_dir + "/groundtruth.tum") + slurp(o.out_dir + "/odometry.tum"),
                          *report.get("sensor_digest_lo") + 4294967296.0 * *report.get("sensor_digest_hi"));
  };
  const auto a = run("a", std::nullopt), b = run("b", std::nullopt), c = run("c", 8);
  EXPECT_GT(a.first.size(), 1000u);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
  EXPECT_NE(a.second, c.second);
  for (const char* f : {"metrics.json", "report.html", "trajectories.png", "groundtruth_map.yaml", "groundtruth_map.pgm"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/a/" + f)) << f;
}

TEST(Scenario, UnknownKeysAreRejectedWithTheirPath) {
  const std::string dir = test::temp_dir("s");
  const std::string top = small_scenario(dir, "colour_mode: fancy\n");
  const std::string top_msg = input_error_of([&] { load_scenario(top); });
  EXPECT_NE(top_msg.find("colour_mode"), std::string::npos) << top_msg;
  EXPECT_NE(top_msg.find("unknown key"), std::string::npos) << top_msg;
  const std::string nested = small_scenario(dir, "base: {slipstd: 0.1}\n");
  const std::string msg = input_error_of([&] { load_scenario(nested); });
  EXPECT_NE(msg.find("s.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("base.slipstd"), std::string::npos) << msg;
}

TEST(Scenario, OutOfRangeAndMalformedValuesNameTheKey) {
  const std::string dir = test::temp_dir("s");
  struct Case { std::string extra, sensors_extra, needle; };
  for (const Case& c : std::vector<Case>{
           {"base: {slip_std: 3}\n", "", "base.slip_std"},
           {"", "  lidar: {rate_hz: -1}\n", "sensors.lidar.rate_hz"},
           {"", "  imu: {magnetic_zones: [{x_min_m: 1}]}\n", "sensors.imu.magnetic_zones[0].x_max_m"},
           {"physics_rate_hz: fast\n", "", "physics_rate_hz"},
           {"obstacles:\n  - {radius_m: 0.2}\n", "", "obstacles[0].waypoints"},
           {"stack: {scans: {depth_smoothing_px: 40}}\n", "", "stack.scans.depth_smoothing_px"},
           {"stack: {scans: {depth_smoothing_sigma_k: -1}}\n", "", "stack.scans.depth_smoothing_sigma_k"},
           {"stack: {lost_turn_rate_deg_s: 500}\n", "", "stack.lost_turn_rate_deg_s"},
       }) {
    const std::string msg = input_error_of([&] { load_scenario(small_scenario(dir, c.extra, c.sensors_extra)); });
    EXPECT_NE(msg.find(c.needle), std::string::npos) << c.extra << " -> '" << msg << "'";
  }
  test::write_file(dir + "/bad.yaml", "name: x\nworld: [unclosed\n");
  EXPECT_NE(input_error_of([&] { load_scenario(dir + "/bad.yaml"); }).find("bad.yaml: line"), std::string::npos);
  test::write_file(dir + "/op.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\ncriteria:\n  - {metric: a, op: '~', threshold: 1}\n");
  EXPECT_NE(input_error_of([&] { load_scenario(dir + "/op.yaml"); }).find("criteria[0].op"), std::string::npos);
}

// A wall-clock time depends on the machine's load, not on the code: it is
// reported in metrics.json but can never decide whether a run passes.
TEST(Scenario, WallClockFiguresAreRefusedAsCriteria) {
  const std::string dir = test::temp_dir("s");
  for (const char* metric : {"recon_per_scan_wall_s", "run_wall_s", "wall_time_s", "real_time_factor"}) {
    test::write_file(dir + "/wall.yaml", std::string("world: room.sdf\nstart: {x_m: 1, y_m: 1}\ncriteria:\n  - {metric: ") + metric +
                                             ", op: '<', threshold: 1}\n");
    const std::string msg = input_error_of([&] { load_scenario(dir + "/wall.yaml"); });
    EXPECT_NE(msg.find("criteria[0].metric"), std::string::npos) << msg;
    EXPECT_NE(msg.find("wall-clock"), std::string::npos) << msg;
  }
  EXPECT_FALSE(eval::is_wall_clock_metric("collisions"));
  EXPECT_FALSE(eval::is_wall_clock_metric("sim_time_s"));
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const auto& e : std::filesystem::directory_iterator(std::string(AIMBOT_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scenario(e.path().string())) << e.path();
  }
}

}  // namespace
}  // namespace aimbot::tools

namespace aimbot::tools {
namespace {

// A mission explores an unknown building: it needs SLAM, and its blocks
// are checked key by key like the rest of the scenario.
TEST(Scenario, MissionNeedsSlamAndItsKeysAreChecked) {
  const std::string dir = test::temp_dir("m");
  const std::string head = "world: room.sdf\nstart: {x_m: 1, y_m: 1}\n";
  test::write_file(dir + "/odo.yaml", head + "mission: {}\n");
  EXPECT_NE(input_error_of([&] { load_scenario(dir + "/odo.yaml"); }).find("needs stack.localization.mode: slam"), std::string::npos);
  test::write_file(dir + "/key.yaml", head + "stack: {localization: {mode: slam}}\nmission: {exploration: {time_budget: 5}}\n");
  EXPECT_NE(input_error_of([&] { load_scenario(dir + "/key.yaml"); }).find("mission.exploration.time_budget"), std::string::npos);
  test::write_file(dir + "/lost.yaml", head + "stack: {localization: {mode: slam}}\nmission: {lost_timeout_s: 0}\n");
  EXPECT_NE(input_error_of([&] { load_scenario(dir + "/lost.yaml"); }).find("mission.lost_timeout_s"), std::string::npos);
  test::write_file(dir + "/two.yaml", head + "stack: {localization: {mode: slam}}\nmission: {}\ngoals: {count: 3}\n");
  EXPECT_NE(input_error_of([&] { load_scenario(dir + "/two.yaml"); }).find("give one of"), std::string::npos);
  test::write_file(dir + "/ok.yaml", head + "stack: {localization: {mode: slam}}\nmission: {exploration: {time_budget_s: 60}, scan: false}\n");
  const Scenario s = load_scenario(dir + "/ok.yaml");
  EXPECT_TRUE(s.mission.enabled);
  EXPECT_FALSE(s.mission.options.scan);
  EXPECT_EQ(s.mission.options.exploration.time_budget_s, 60.0);
  EXPECT_TRUE(s.robot_drives());
}

}  // namespace
}  // namespace aimbot::tools

// Issue 14: a door shut for good during a mission closes what lies behind it
// in the area a complete exploration is scored against; one shut for a while
// does not (the robot can come back for it).
TEST(ReachableArea, ADoorShutForGoodClosesTheRoomBehindIt) {
  const auto world = aimbot::sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/apartment.sdf");
  const auto robot = aimbot::hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  const aimbot::hal::Pose2 start{1.0, 4.75, 0.0};
  auto area_with = [&](double duration_s) {
    aimbot::sim::SimConfig config;
    aimbot::sim::Fault door;
    door.kind = aimbot::sim::FaultKind::kDoorClosed;
    door.at_s = 30.0;
    door.duration_s = duration_s;
    door.at_m = Eigen::Vector2d(6.5, 5.5);  // hallway-bathroom
    config.faults.faults.push_back(door);
    const aimbot::sim::Simulator sim(world, robot, config, start);
    return aimbot::tools::reachable_free_area(sim, robot, start);
  };
  auto in_area = [](const aimbot::hal::OccupancyGrid& g, double x, double y) {
    const int c = static_cast<int>(std::floor((x - g.origin.x_m) / g.resolution_m));
    const int r = static_cast<int>(std::floor((y - g.origin.y_m) / g.resolution_m));
    return g.at(c, r) == 0;
  };
  const auto shut = area_with(0.0), for_a_while = area_with(60.0);
  EXPECT_FALSE(in_area(shut, 6.5, 7.4));       // the bathroom
  EXPECT_TRUE(in_area(shut, 10.0, 7.6));       // bedroom 2, through its own door
  EXPECT_TRUE(in_area(for_a_while, 6.5, 7.4));
}
