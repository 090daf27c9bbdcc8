// `aimbot sweep`: the seed lists it takes, the summary it prints (mean,
// worst run, every failure with its seed), and a real sweep of child runs.
#include <gtest/gtest.h>

#include <string>

#include "aimbot/hal/error.hpp"
#include "cli_util.hpp"
#include "sweep_command.hpp"
#include "test_util.hpp"

namespace aimbot::tools {
namespace {

TEST(Sweep, NumberListsAreRangesAndCommas) {
  EXPECT_EQ(parse_number_list("1-4", "--seeds"), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(parse_number_list("7", "--seeds"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(parse_number_list("1,4,9-10", "--seeds"), (std::vector<std::uint64_t>{1, 4, 9, 10}));
  for (const char* bad : {"", "3-1", "a", "1,", "-2", "1-", "1-999999", "1.5"})
    EXPECT_THROW(parse_number_list(bad, "--seeds"), InputError) << bad;
}

SweepRun run_with(const std::string& label, double explored, int collisions) {
  SweepRun r;
  r.label = label;
  r.log = label + ".log";
  r.has_metrics = true;
  r.report.scenario = "m";
  r.report.set("explored_fraction", explored);
  r.report.set("collisions", collisions);
  r.report.criteria.push_back({"explored_fraction", ">=", 0.99, explored, explored >= 0.99});
  r.report.criteria.push_back({"collisions", "==", 0, double(collisions), collisions == 0});
  r.exit_status = r.report.passed() ? 0 : 1;
  return r;
}

TEST(Sweep, SummaryGivesMeanWorstRunAndEveryFailureWithItsSeed) {
  std::vector<SweepRun> runs = {run_with("seed 1", 1.0, 0), run_with("seed 2", 0.95, 0), run_with("seed 3", 0.999, 2)};
  SweepRun crashed;
  crashed.label = "seed 4";
  crashed.log = "seed_4.log";
  crashed.exit_status = 134;
  runs.push_back(crashed);
  const std::string s = summarize_sweep("m", runs);
  EXPECT_NE(s.find("sweep m: 1/4 runs passed"), std::string::npos) << s;
  EXPECT_NE(s.find("worst 0.95       (seed 2)"), std::string::npos) << s;
  EXPECT_NE(s.find("worst 2          (seed 3)"), std::string::npos) << s;
  EXPECT_NE(s.find("passed 2/3"), std::string::npos) << s;  // explored: 2 of the 3 that scored
  EXPECT_NE(s.find("seed 2: explored_fraction >= 0.99 (value 0.95)"), std::string::npos) << s;
  EXPECT_NE(s.find("seed 3: collisions == 0 (value 2)"), std::string::npos) << s;
  EXPECT_NE(s.find("seed 4: no metrics (exit 134)  [log seed_4.log]"), std::string::npos) << s;
  EXPECT_EQ(s.find("seed 1:"), std::string::npos) << "a passed run is not a failure";
}

TEST(Sweep, ChildRunsOverSeedsWriteTheTableAndFailWhenOneFails) {
  const std::string dir = test::temp_dir("sweep");
  test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models()));
  const std::string drive = "world: room.sdf\nduration_s: 6\nstart: {x_m: 2, y_m: 2, yaw_deg: 0}\n"
                            "scripted_drive:\n  speed_mps: 0.5\n  waypoints: [[4, 2]]\n";
  test::write_file(dir + "/ok.yaml", "name: ok\n" + drive + "criteria:\n  - {metric: collisions, op: '==', threshold: 0}\n");
  const test::CliRun ok = test::run_cli("sweep " + dir + "/ok.yaml --seeds 1-2 --jobs 2 --out " + dir + "/a", dir);
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("sweep ok: 2/2 runs passed"), std::string::npos) << ok.out;
  const std::string csv = test::slurp(dir + "/a/sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_NE(csv.find("seed 2,0,1,"), std::string::npos) << csv;
  // The drive is 2 m: a criterion of 3 m fails in every run, and each
  // failure names its seed.
  test::write_file(dir + "/far.yaml", "name: far\n" + drive + "criteria:\n  - {metric: path_length_m, op: '>=', threshold: 3}\n");
  const test::CliRun far = test::run_cli("sweep " + dir + "/far.yaml --seeds 3,5 --out " + dir + "/b", dir);
  EXPECT_EQ(far.status, 1) << far.out << far.err;
  EXPECT_NE(far.out.find("seed 3: path_length_m >= 3"), std::string::npos) << far.out;
  EXPECT_NE(far.out.find("seed 5: path_length_m >= 3"), std::string::npos) << far.out;
  test::expect_one_line_error(test::run_cli("sweep " + dir + "/none.yaml --out " + dir + "/c", dir), {"none.yaml"});
  test::expect_one_line_error(test::run_cli("sweep " + dir + "/ok.yaml --seeds 2-1 --out " + dir + "/c", dir), {"--seeds"});
}

}  // namespace
}  // namespace aimbot::tools
