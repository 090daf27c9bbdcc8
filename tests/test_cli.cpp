// The `aimbot` command on bad input: one line on stderr naming the file and
// key, exit status 2, no crash; and `sense` writes every reading.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli_util.hpp"
#include "test_util.hpp"

namespace {

using Result = aimbot::test::CliRun;
using aimbot::test::expect_one_line_error;
Result run(const std::string& args, const std::string& dir) { return aimbot::test::run_cli(args, dir); }

TEST(Cli, BadInputExitsTwoWithOneLine) {
  const std::string dir = aimbot::test::temp_dir("cli");
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  expect_one_line_error(run("run " + dir + "/nothere.yaml --out " + dir + "/o", dir), {"nothere.yaml", "not found"});
  aimbot::test::write_file(dir + "/typo.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\nscripted_drive: {sped_mps: 1}\n");
  expect_one_line_error(run("run " + dir + "/typo.yaml --out " + dir + "/o", dir), {"typo.yaml", "scripted_drive.sped_mps", "unknown key"});
  aimbot::test::write_file(dir + "/noworld.yaml", "world: gone.sdf\nstart: {x_m: 1, y_m: 1}\n");
  expect_one_line_error(run("run " + dir + "/noworld.yaml --out " + dir + "/o", dir), {"gone.sdf"});
  aimbot::test::write_file(dir + "/bad.sdf", "<sdf version='1.8'><world name='w'><model name='m'><link name='l'>"
                                             "<visual name='v'><geometry><box><size>1 1</size></box></geometry></visual>");
  expect_one_line_error(run("sense " + dir + "/bad.sdf --pose 1 1 0 --out " + dir + "/s", dir), {"bad.sdf"});
  expect_one_line_error(run("sense " + dir + "/room.sdf --pose 1 x 0 --out " + dir + "/s", dir), {"--pose", "not a number"});
  expect_one_line_error(run("run", dir), {"run takes one"});
  aimbot::test::write_file(dir + "/ok.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\n");
  expect_one_line_error(run("run " + dir + "/ok.yaml --world " + dir + "/room.sdf --out " + dir + "/o", dir), {"--world needs --start"});
  expect_one_line_error(run("run " + dir + "/ok.yaml --start 1 1 0 --out " + dir + "/o", dir), {"--start goes with --world"});
  expect_one_line_error(run("fly", dir), {"unknown command"});

}

// The real backend: its devices named in the scenario, a file or --devices;
// what is missing or misspelt is one line naming it.
TEST(Cli, RealBackendDevicesAreCheckedBeforeAnythingMoves) {
  const std::string dir = aimbot::test::temp_dir("real");
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  const std::string mission = "start: {x_m: 1, y_m: 1}\nstack: {localization: {mode: slam}}\nmission: {scan: false}\n";
  aimbot::test::write_file(dir + "/real.yaml", "backend: real\n" + mission);
  expect_one_line_error(run("run " + dir + "/real.yaml --out " + dir + "/o", dir), {"real.yaml", "needs its devices"});
  aimbot::test::write_file(dir + "/typo.yaml", "backend: real\n" + mission + "devices: {lidar: {port: 2111}}\n");
  expect_one_line_error(run("run " + dir + "/typo.yaml --out " + dir + "/o", dir), {"typo.yaml", "devices.lidar", "unknown key"});
  aimbot::test::write_file(dir + "/port.yaml", "backend: real\n" + mission + "devices: {laser: {port: 70000}}\n");
  expect_one_line_error(run("run " + dir + "/port.yaml --out " + dir + "/o", dir), {"port.yaml", "devices.laser.port"});
  aimbot::test::write_file(dir + "/gone.yaml", "backend: real\n" + mission + "devices_file: nothere.yaml\n");
  expect_one_line_error(run("run " + dir + "/gone.yaml --out " + dir + "/o", dir), {"nothere.yaml"});
  aimbot::test::write_file(dir + "/devices.yaml", "startup_timeout_s: 0.3\nlaser: {host: 127.0.0.1, port: 1, connect_timeout_s: 0.1}\n");
  expect_one_line_error(run("run " + dir + "/real.yaml --devices " + dir + "/devices.yaml --out " + dir + "/o", dir),
                        {"devices.yaml", "devices.laser", "no scan"});
  aimbot::test::write_file(dir + "/sim.yaml", "world: room.sdf\n" + mission);
  expect_one_line_error(run("run " + dir + "/sim.yaml --devices " + dir + "/devices.yaml --out " + dir + "/o", dir), {"--devices goes with"});
  expect_one_line_error(run("run " + dir + "/sim.yaml --backend robot --out " + dir + "/o", dir), {"--backend", "unknown backend"});
  expect_one_line_error(run("emulate " + dir + "/sim.yaml --out " + dir + "/o", dir), {"sim.yaml", "backend: real"});
  expect_one_line_error(run("emulate " + dir + "/real.yaml --out " + dir + "/o", dir), {"real.yaml", "world"});
  aimbot::test::write_file(dir + "/goals.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\ngoals: {count: 2}\n");
  expect_one_line_error(run("run " + dir + "/goals.yaml --backend real --out " + dir + "/o", dir), {"goals.yaml", "not a scripted drive or goal harness"});
}

// `run --record` writes the robot's bag; a replay scenario plays it into the
// robot program; `slam`, which knows no robot mounts, refuses it by name.
TEST(Cli, ARecordedRunReplaysThroughTheRobotProgram) {
  const std::string dir = aimbot::test::temp_dir("record");
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  aimbot::test::write_file(dir + "/s.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\nduration_s: 2\nstack: {localization: {mode: slam}}\n");
  const Result rec = run("run " + dir + "/s.yaml --out " + dir + "/o --record --quiet", dir);
  ASSERT_EQ(rec.status, 0) << rec.err;
  ASSERT_TRUE(std::filesystem::is_regular_file(dir + "/o/robot.bag"));
  aimbot::test::write_file(dir + "/replay.yaml", "backend: replay\nlog: o/robot.bag\nstack: {localization: {mode: slam}}\n");
  const Result rep = run("run " + dir + "/replay.yaml --out " + dir + "/r --quiet", dir);
  EXPECT_EQ(rep.status, 0) << rep.err;
  EXPECT_EQ(aimbot::test::read_file(dir + "/o/slam_trajectory.tum"), aimbot::test::read_file(dir + "/r/slam_trajectory.tum"));
  expect_one_line_error(run("slam " + dir + "/o/robot.bag --out " + dir + "/slam", dir), {"robot.bag", "robot recording"});
  expect_one_line_error(run("run " + dir + "/s.yaml --out " + dir + "/o --record --resume", dir), {"s.yaml", "--resume"});
}

TEST(Cli, SlamCommandsRejectBadLogsAndRelations) {
  const std::string dir = aimbot::test::temp_dir("slam");
  expect_one_line_error(run("slam " + dir + "/none.clf --out " + dir + "/o", dir), {"none.clf"});
  aimbot::test::write_file(dir + "/bad.clf", "FLASER 3 1.0 2.0\n");
  expect_one_line_error(run("slam " + dir + "/bad.clf --out " + dir + "/o", dir), {"bad.clf", "line 1"});
  aimbot::test::write_file(dir + "/junk.bag", "not a bag at all");
  expect_one_line_error(run("slam " + dir + "/junk.bag --out " + dir + "/o", dir), {"junk.bag"});
  aimbot::test::write_file(dir + "/t.tum", "1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 1\n");
  aimbot::test::write_file(dir + "/r.txt", "1.0 2.0 1 0 0 0 0\n");
  expect_one_line_error(run("slam-eval " + dir + "/t.tum " + dir + "/r.txt", dir), {"r.txt", "line 1"});
  expect_one_line_error(run("slam-eval " + dir + "/t.tum " + dir + "/r.txt --max-span-s -5", dir), {"--max-span-s"});
  expect_one_line_error(run("slam-eval " + dir + "/t.tum " + dir + "/r.txt --min-span-s 9 --max-span-s 2", dir), {"--min-span-s"});
  expect_one_line_error(run("slam-eval " + dir + "/t.tum " + dir + "/r.txt --min-span-s abc", dir), {"--min-span-s"});
  expect_one_line_error(run("slam " + dir + "/bad.clf --out " + dir + "/o --front-end magic", dir), {"--front-end"});
}

TEST(Cli, TaskStackAndReconstructionKeysAreChecked) {
  const std::string dir = aimbot::test::temp_dir("scan_keys");
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  const std::string head = "world: room.sdf\nstart: {x_m: 2, y_m: 2}\n";
  auto check = [&](const std::string& name, const std::string& body, std::initializer_list<std::string> needles) {
    aimbot::test::write_file(dir + "/" + name, head + body);
    expect_one_line_error(run("run " + dir + "/" + name + " --out " + dir + "/o", dir), needles);
  };
  check("no_stops.yaml", "scripted_stops: {stops: []}\n", {"no_stops.yaml", "scripted_stops.stops", "at least one stop"});
  check("both.yaml", "scan_tour: {}\ngoals: {count: 3}\n", {"both.yaml", "one of"});
  check("no_shots.yaml", "scripted_stops: {stops: [{x_m: 1, y_m: 1}]}\n", {"no_shots.yaml", "shots"});
  check("pan.yaml", "scripted_stops: {stops: [{x_m: 1, y_m: 1, shots: [[200, 0]]}]}\n", {"pan.yaml", "pan"});
  check("gps.yaml", "reconstruction: {enabled: true, pose_source: slam}\n", {"gps.yaml", "reconstruction.pose_source", "unknown key"});
  check("mode.yaml", "stack: {localization: {mode: gps}}\n", {"mode.yaml", "stack.localization.mode", "gps", "odometry, slam, amcl"});
  check("feed.yaml", "stack: {localization: {feed: magic}}\n", {"feed.yaml", "stack.localization.feed"});
  check("planner.yaml", "stack: {navigation: {planner: {kind: dijkstra}}}\n", {"planner.yaml", "stack.navigation.planner.kind"});
  check("chain.yaml", "stack: {navigation: {recovery: {chain: [rotate, dance]}}}\n", {"chain.yaml", "stack.navigation.recovery.chain", "dance"});
  check("inflate.yaml", "stack: {costmap: {inflation: {inscribed_radius_m: 2, inflation_radius_m: 1}}}\n",
        {"inflate.yaml", "stack.costmap.inflation.inscribed_radius_m"});
  check("ctl.yaml", "stack: {navigation: {controller: {max_linear_mps: -1}}}\n", {"ctl.yaml", "stack.navigation.controller.max_linear_mps"});
  check("goals.yaml", "goals: {count: 0}\n", {"goals.yaml", "goals.count"});
  check("wall.yaml", "criteria:\n  - {metric: run_wall_s, op: '<', threshold: 5}\n", {"wall.yaml", "criteria[0].metric", "wall-clock"});
  check("key.yaml", "[a, b]: 1\n", {"key.yaml", "a key must be a plain name"});
  check("target.yaml", "reconstruction: {target: everything}\n", {"target.yaml", "reconstruction.target"});
  check("method.yaml", "reconstruction: {method: icp}\n", {"method.yaml", "reconstruction.method", "icp"});
  check("typo.yaml", "reconstruction: {refine: true, colour_corection: false}\n", {"typo.yaml", "reconstruction.colour_corection", "unknown key"});
}

TEST(Cli, SenseWritesEveryReading) {
  const std::string dir = aimbot::test::temp_dir("sense");
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  const Result r = run("sense " + dir + "/room.sdf --pose 3 3 45 --tilt 20 --out " + dir + "/out", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"scan.csv", "scan.png", "depth.png", "colour.png", "cloud.pcd", "imu.txt"})
    EXPECT_GT(std::filesystem::file_size(dir + "/out/" + f), 100u) << f;
}

TEST(Cli, WorldExportAndGenerate) {
  const std::string dir = aimbot::test::temp_dir("world");
  ASSERT_EQ(run("world generate --seed 3 --out " + dir + "/gen.sdf", dir).status, 0);
  const Result r = run("world export " + dir + "/gen.sdf --out " + dir + "/gt --spacing 0.05", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"map.yaml", "map.pgm", "surface.ply"}) EXPECT_TRUE(std::filesystem::exists(dir + "/gt/" + f)) << f;
}

TEST(Cli, ReconstructFusesSensedScansAndRejectsBadInput) {
  const std::string dir = aimbot::test::temp_dir("reconstruct");
  expect_one_line_error(run("reconstruct " + dir + "/none --out " + dir + "/o", dir), {"none", "not a folder"});
  std::filesystem::create_directories(dir + "/empty");
  expect_one_line_error(run("reconstruct " + dir + "/empty --out " + dir + "/o", dir), {"empty", "no pc_*.pcd"});
  // Two scans sensed in a room, renamed as the robot names them.
  aimbot::test::write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
  std::filesystem::create_directories(dir + "/scans");
  for (int k = 0; k < 2; ++k) {
    const std::string out = dir + "/s" + std::to_string(k);
    ASSERT_EQ(run("sense " + dir + "/room.sdf --pose " + std::to_string(3.0 + 0.1 * k) + " 3 " + std::to_string(30 + 5 * k) + " --out " + out, dir).status, 0);
    std::filesystem::copy_file(out + "/cloud.pcd", dir + "/scans/pc_20260101T00000" + std::to_string(k) + ".000000Z.pcd");
  }
  expect_one_line_error(run("reconstruct " + dir + "/scans --out " + dir + "/o --method magic", dir), {"--method", "magic"});
  aimbot::test::write_file(dir + "/bad.yaml", "refine: true\ncolour_corection: true\n");
  expect_one_line_error(run("reconstruct " + dir + "/scans --out " + dir + "/o --config " + dir + "/bad.yaml", dir), {"bad.yaml", "colour_corection", "unknown key"});
  const Result ok = run("reconstruct " + dir + "/scans --out " + dir + "/o", dir);
  ASSERT_EQ(ok.status, 0) << ok.err;
  for (const char* f : {"model.ply", "poses.tum", "poses_sequential.tum", "reconstruction.json"})
    EXPECT_GT(std::filesystem::file_size(dir + "/o/" + f), 50u) << f;
  // A malformed scan among good ones: named, exit 2, nothing half-written.
  aimbot::test::write_file(dir + "/scans/pc_20260101T000009.000000Z.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\n");
  expect_one_line_error(run("reconstruct " + dir + "/scans --out " + dir + "/o2", dir), {"pc_20260101T000009.000000Z.pcd"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/o2/model.ply"));
}

}  // namespace

namespace {

// As people expect of a command: --version, and --help on every command.
TEST(Cli, VersionAndHelpOnEveryCommand) {
  const std::string dir = aimbot::test::temp_dir("help");
  const Result v = run("--version", dir);
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("aimbot ", 0), 0u) << v.out;
  for (const char* cmd : {"run", "sweep", "report", "sense", "world", "slam", "slam-eval", "compare-pose", "plan", "reconstruct", "register"}) {
    const Result h = run(std::string(cmd) + " --help", dir);
    EXPECT_EQ(h.status, 0) << cmd << ": " << h.err;
    EXPECT_NE(h.out.find(std::string("aimbot ") + cmd + " "), std::string::npos) << cmd << ": " << h.out;
  }
  expect_one_line_error(run("fly --help", dir), {"unknown command"});
}

}  // namespace

namespace {

// `aimbot report DIR` renders report.html again from metrics.json; a broken
// metrics.json is a one-line error naming the file.
TEST(Cli, ReportRendersAgainFromMetricsJson) {
  const std::string dir = aimbot::test::temp_dir("report");
  aimbot::test::write_file(dir + "/metrics.json",
                           "{\"scenario\": \"x\", \"metrics\": {\"collisions\": 0, \"ate_rmse_m\": null},"
                           " \"criteria\": [{\"metric\": \"collisions\", \"op\": \"==\", \"threshold\": 0}], \"images\": [\"gone.png\"]}\n");
  const Result ok = run("report " + dir, dir);
  EXPECT_EQ(ok.status, 0) << ok.err;
  const std::string html = aimbot::test::slurp(dir + "/report.html");
  EXPECT_NE(html.find("PASSED"), std::string::npos);
  EXPECT_NE(html.find("gone.png: not written"), std::string::npos);
  aimbot::test::write_file(dir + "/metrics.json", "{\"scenario\": \"x\", \"metrics\": {\"collisions\": 1},"
                                                  " \"criteria\": [{\"metric\": \"collisions\", \"op\": \"==\", \"threshold\": 0}]}\n");
  EXPECT_EQ(run("report " + dir, dir).status, 1);
  aimbot::test::write_file(dir + "/metrics.json", "{\"metrics\": {\"collisions\": \"many\"}}\n");
  expect_one_line_error(run("report " + dir, dir), {"metrics.json", "metrics.collisions"});
  aimbot::test::write_file(dir + "/metrics.json", "{\"metrics\": ");
  expect_one_line_error(run("report " + dir, dir), {"metrics.json", "not JSON"});
}

}  // namespace
