// `aimbot plan`: writes plan.json and plan.png; bad input (missing map, a map
// with no free cell, unknown or bad config keys, bad numbers) gives one line
// naming the file and key, exit status 2.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "aimbot/io/map_io.hpp"
#include "planning_test_maps.hpp"
#include "cli_util.hpp"
#include "test_util.hpp"

namespace {

using aimbot::hal::OccupancyGrid;
using aimbot::test::rooms_map;

using aimbot::test::CliRun;
using aimbot::test::expect_one_line_error;
CliRun run(const std::string& args, const std::string& dir) { return aimbot::test::run_cli(args, dir); }

TEST(PlanCli, WritesThePlanAndRejectsBadInput) {
  const std::string dir = aimbot::test::temp_dir("plan_cli");
  aimbot::io::write_map(rooms_map(6, 5, 0.05, {{0.5, 0.5, 5.5, 4.5}}), dir + "/room.yaml");
  const CliRun ok = run("plan " + dir + "/room.yaml --out " + dir + "/out --start 1.5 1.5", dir);
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/plan.png"));
  std::ifstream json(dir + "/out/plan.json");
  const std::string text((std::istreambuf_iterator<char>(json)), {});
  EXPECT_NE(text.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(text.find("\"brute_force_dgsp\""), std::string::npos);
  EXPECT_NE(text.find("\"pan_deg\""), std::string::npos);

  expect_one_line_error(run("plan " + dir + "/none.yaml --out " + dir + "/o", dir), {"none.yaml"});
  OccupancyGrid unknown = rooms_map(4, 4, 0.05, {});
  std::fill(unknown.cells.begin(), unknown.cells.end(), -1);
  aimbot::io::write_map(unknown, dir + "/unknown.yaml");
  expect_one_line_error(run("plan " + dir + "/unknown.yaml --out " + dir + "/u", dir), {"unknown.yaml", "no_free_cell"});
  std::ifstream failed(dir + "/u/plan.json");
  const std::string ftext((std::istreambuf_iterator<char>(failed)), {});
  EXPECT_NE(ftext.find("\"status\": \"no_free_cell\""), std::string::npos);
  aimbot::test::write_file(dir + "/typo.yaml", "goals: {method: coverage, spacing_m: 1}\n");
  expect_one_line_error(run("plan " + dir + "/room.yaml --out " + dir + "/o --config " + dir + "/typo.yaml", dir),
                        {"typo.yaml", "goals.spacing_m", "unknown key"});
  aimbot::test::write_file(dir + "/bad.yaml", "goals: {method: greedy}\n");
  expect_one_line_error(run("plan " + dir + "/room.yaml --out " + dir + "/o --config " + dir + "/bad.yaml", dir),
                        {"bad.yaml", "goals.method"});
  expect_one_line_error(run("plan " + dir + "/room.yaml --out " + dir + "/o --start 1 x", dir), {"--start", "not a number"});
}

}  // namespace
