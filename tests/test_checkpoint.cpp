// A mission's checkpoint (issue 12's --resume), the robot's side: the
// checkpoint file round-trips and refuses malformed input with the file and
// key; a resumed tour takes the shots it had left; the localizer log replays
// into a fresh localizer to exactly the state the live one had, and a
// truncated or foreign log is refused.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/checkpoint.hpp"
#include "aimbot/stack/robot/localizer_log.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "test_util.hpp"

namespace aimbot::stack::robot {
namespace {

namespace fs = std::filesystem;

RobotCheckpoint sample(int sequence) {
  RobotCheckpoint c;
  c.sequence = sequence;
  c.stamp_s = 123.456789012345;
  c.T_map_base = {1.0 / 3.0, -2.5, 0.1};
  c.exploration.status = exploration::ExplorationStatus::kUnreachable;
  c.exploration.stop_reason = "2 frontiers left, \"none\" reachable\\\n";
  c.exploration.goals_issued = {{1, 2}, {3.25, -4}};
  c.exploration.failed_at = {{0.5, 0.5}};
  c.exploration.blacklist = {{{1, 1}, "navigation failed twice: no path"}};
  c.exploration.left_unexplored = {{{2, 2}, "no path to it on the robot's map"}};
  c.exploration.started_s = 8.0;
  c.exploration.ended_s = 42.5;
  ScanStop s;
  s.position_m = {1.5, 2.5};
  s.shots = {{0.1, 0.2, 0.3}, {0.4, -0.5, 0.6}};
  c.stops = {s, s};
  c.tour.stop = 1;
  c.tour.shot = 1;
  c.tour.stats.shots_taken = 3;
  c.tour.stats.stops_reached = 2;
  c.tour.stats.skipped = {"stop 0: aborted"};
  c.scans_saved = 3;
  c.log_bytes = 123456789;
  c.resumes = 1;
  return c;
}

TEST(RobotCheckpoint, RoundTripsExactlyAndKeepsTheTwoNewest) {
  const std::string dir = test::temp_dir("ckpt");
  for (int i = 1; i <= 4; ++i) write_robot_checkpoint(dir, sample(i));
  EXPECT_FALSE(fs::exists(dir + "/robot_000002.yaml"));
  EXPECT_TRUE(fs::exists(dir + "/robot_000003.yaml"));
  const auto c = read_robot_checkpoint(dir, -1);
  ASSERT_TRUE(c);
  const RobotCheckpoint want = sample(4);
  EXPECT_EQ(c->sequence, 4);
  EXPECT_EQ(c->stamp_s, want.stamp_s);
  EXPECT_EQ(c->T_map_base.x_m, want.T_map_base.x_m);
  EXPECT_EQ(c->exploration.status, want.exploration.status);
  EXPECT_EQ(c->exploration.stop_reason, want.exploration.stop_reason);
  EXPECT_EQ(c->exploration.goals_issued.size(), 2u);
  EXPECT_EQ(c->exploration.failed_at.size(), 1u);
  EXPECT_EQ(c->exploration.blacklist.at(0).reason, want.exploration.blacklist[0].reason);
  EXPECT_EQ(c->stops.size(), 2u);
  EXPECT_EQ(c->stops[1].shots[1].pan_rad, -0.5);
  EXPECT_EQ(c->tour.stop, 1u);
  EXPECT_EQ(c->tour.shot, 1u);
  EXPECT_EQ(c->tour.stats.shots_taken, 3);
  EXPECT_EQ(c->tour.stats.skipped, want.tour.stats.skipped);
  EXPECT_EQ(c->log_bytes, want.log_bytes);
  EXPECT_EQ(c->resumes, 1);
  EXPECT_TRUE(read_robot_checkpoint(dir, 3));
  EXPECT_FALSE(read_robot_checkpoint(dir, 2));
  EXPECT_FALSE(read_robot_checkpoint(dir + "/none", -1));
}

void expect_refused(const std::string& text, const std::string& needle) {
  const std::string dir = test::temp_dir("bad");
  test::write_file(dir + "/robot_000001.yaml", text);
  try {
    read_robot_checkpoint(dir, 1);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot_000001.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(RobotCheckpoint, RefusesAMalformedFileNamingTheKey) {
  const std::string dir = test::temp_dir("good");
  write_robot_checkpoint(dir, sample(1));
  std::ifstream in(dir + "/robot_000001.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  expect_refused(replaced("resumes: 1", "resumes: 1\nresumez: 2"), "resumez");
  expect_refused(replaced("  stop: 1\n", "  stop: 7\n"), "past the tour");
  expect_refused(replaced("log_bytes: 123456789", "log_bytes: 1.5"), "log_bytes");
  expect_refused(replaced("status: unreachable", "status: lost"), "exploration.status");
  expect_refused(replaced("exploring: false\n", ""), "exploring");
  expect_refused(good.substr(0, good.size() / 2), "robot_000001.yaml");
}

// Drives succeed at once; every requested frame arrives.
class EagerRobot : public RobotActions {
 public:
  hal::Stamp t = 0.0;
  int navigations = 0;
  hal::Stamp now() const override { return t; }
  void navigate_to(const navigation::NavGoal&) override { ++navigations; }
  navigation::NavStatus navigation_status() const override { return navigation::NavStatus::kSucceeded; }
  navigation::NavFailure navigation_failure() const override { return navigation::NavFailure::kNone; }
  std::string navigation_message() const override { return ""; }
  std::optional<Eigen::Vector2d> standable_near(const Eigen::Vector2d& p_m, double) const override { return p_m; }
  void point_camera(double, double) override {}
  bool camera_still() const override { return true; }
  void capture_scan() override {}
  bool capture_pending() const override { return false; }
};

TEST(ScanTour, ResumedItTakesOnlyTheShotsItHadLeft) {
  const RobotCheckpoint c = sample(1);  // at stop 1, shot 1: one shot left
  ScanTour tour(c.stops, 0.3, c.tour);
  EagerRobot robot;
  for (int i = 0; i < 1000 && !tour.done(); ++i) {
    tour.step(robot);
    robot.t += 0.05;
  }
  ASSERT_TRUE(tour.done());
  EXPECT_EQ(tour.stats().shots_taken, 4);
  EXPECT_EQ(tour.stats().stops_reached, 2) << "the stop it stood at was counted before";
  EXPECT_GE(robot.navigations, 1) << "it drives back to the stop first";
  TourProgress past = c.tour;
  past.shot = 2;
  EXPECT_THROW(ScanTour(c.stops, 0.3, past), InputError);
}

// A stop under a desk top: the robot's costmap says where beside it it can
// stand; the shots are taken from there, the stop counted as moved.
class DeskRobot : public EagerRobot {
 public:
  std::vector<Eigen::Vector2d> goals;
  bool occupied_on_the_way = false;
  void navigate_to(const navigation::NavGoal& g) override { goals.emplace_back(g.T_map_goal.x_m, g.T_map_goal.y_m); }
  navigation::NavStatus navigation_status() const override {
    return occupied_on_the_way && goals.size() == 1 ? navigation::NavStatus::kFailed : navigation::NavStatus::kSucceeded;
  }
  navigation::NavFailure navigation_failure() const override { return navigation::NavFailure::kGoalOccupied; }
  std::optional<Eigen::Vector2d> standable_near(const Eigen::Vector2d& p, double) const override {
    // Known occupied only once the robot set off (the depth camera saw it).
    if (occupied_on_the_way && goals.empty()) return p;
    return p + Eigen::Vector2d(0.6, 0.0);
  }
};

TEST(ScanTour, AStopWhosePlaceIsOccupiedIsTakenFromBesideIt) {
  ScanStop stop;
  stop.position_m = {2.0, 1.0};
  stop.shots = {{0.0, 0.0, 0.0}, {1.0, 0.5, 0.0}};
  for (const bool on_the_way : {false, true}) {
    ScanTour tour({stop}, 0.3);
    DeskRobot robot;
    robot.occupied_on_the_way = on_the_way;
    for (int i = 0; i < 1000 && !tour.done(); ++i) {
      tour.step(robot);
      robot.t += 0.05;
    }
    ASSERT_TRUE(tour.done());
    EXPECT_EQ(tour.stats().shots_taken, 2) << on_the_way;
    EXPECT_EQ(tour.stats().stops_moved, 1);
    EXPECT_EQ(tour.stats().stops_skipped, 0);
    ASSERT_GE(robot.goals.size(), 2u);
    EXPECT_TRUE(robot.goals.back().isApprox(Eigen::Vector2d(2.6, 1.0))) << "the turn for the second shot is made where it stands";
  }
}

struct Room {
  sim::World world;
  hal::RobotDescription robot;
};

TEST(LocalizerLog, ReplayRebuildsTheSlamStateExactlyAndATruncatedLogIsRefused) {
  const std::string dir = test::temp_dir("log");
  const std::string sdf = test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models() + test::sdf_box("box", 5, 4, 0.5, 1.0, 3.0, 1.0)));
  const Room r{sim::load_world(sdf), hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf")};
  sim::Simulator sim(r.world, r.robot, sim::SimConfig{}, {2.0, 4.0, 0.0});
  RobotConfig cfg;
  cfg.localization.mode = LocalizationMode::kSlam;
  cfg.checkpoint_folder = dir + "/checkpoint";
  hal::Pose2 live;
  hal::OccupancyGrid live_map;
  {
    RobotProgram program(sim.interfaces(), r.robot, cfg);
    program.navigate_to({{7.0, 2.0, 0.0}, true});
    while (sim.time() < 15.0) {
      sim.advance();
      program.tick();
    }
    live = program.T_map_base();
    live_map = *program.current_map();
    program.finish();
  }
  const std::string log = localizer_log_path(cfg.checkpoint_folder);
  const auto bytes = static_cast<std::uint64_t>(fs::file_size(log));
  Localizer fresh(cfg.localization, planar_pose(r.robot.T_footprint_laser()), std::nullopt);
  const LocalizerReplay replay = replay_localizer_log(log, bytes, fresh);
  EXPECT_GT(replay.records, 300u);
  EXPECT_GT(std::hypot(live.x_m, live.y_m), 1.0) << "the robot moved";
  EXPECT_EQ(fresh.T_map_base().x_m, live.x_m);
  EXPECT_EQ(fresh.T_map_base().y_m, live.y_m);
  EXPECT_EQ(fresh.T_map_base().yaw_rad, live.yaw_rad);
  EXPECT_EQ(fresh.slam_map()->cells, live_map.cells);

  Localizer other(cfg.localization, planar_pose(r.robot.T_footprint_laser()), std::nullopt);
  EXPECT_THROW(replay_localizer_log(log, bytes - 3, other), InputError);
  EXPECT_THROW(replay_localizer_log(log, bytes + 1, other), InputError);

  // A program resumed on this log at a pose the log does not lead to
  // refuses it.
  sim::Simulator again(r.world, r.robot, sim::SimConfig{}, {2.0, 4.0, 0.0});
  RobotProgram resumed(again.interfaces(), r.robot, cfg);
  RobotCheckpoint c = sample(1);
  c.log_bytes = bytes;
  c.T_map_base = live;
  c.T_map_base.x_m += 0.01;
  try {
    resumed.resume_mission(MissionOptions{}, c);
    ADD_FAILURE() << "resumed at a pose its log does not reach";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not this run's log"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aimbot::stack::robot
