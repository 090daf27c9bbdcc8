// `aimbot register`: a registration written as four lines, bad input as one
// line naming the file and key or line (exit 2), and a failed registration
// reported with exit 1 while the fallback (the initial guess) is still written.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "aimbot/io/cloud_io.hpp"
#include "cli_util.hpp"
#include "test_util.hpp"

namespace {

using aimbot::test::CliRun;
using aimbot::test::slurp;
CliRun run(const std::string& args, const std::string& dir) { return aimbot::test::run_cli("register " + args, dir); }
void expect_bad_input(const CliRun& r, std::initializer_list<std::string> needles) { aimbot::test::expect_one_line_error(r, needles); }

// A box room corner with a step, 1 cm spacing.
aimbot::hal::PointCloud scene() {
  aimbot::hal::PointCloud c;
  for (int i = 0; i < 150; ++i)
    for (int j = 0; j < 150; ++j) {
      const float u = 0.01f * i, v = 0.01f * j;
      c.points.emplace_back(u, v, u > 0.8f && v > 0.8f ? 0.2f : 0.0f);
      c.points.emplace_back(0.0f, u, v);
      c.points.emplace_back(u, 0.0f, v);
    }
  return c;
}

Eigen::Matrix4d read_matrix(const std::string& path) {
  std::ifstream in(path);
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) in >> M(r, c);
  EXPECT_TRUE(in) << path;
  return M;
}

TEST(RegisterCli, WritesTheTransformAndRejectsBadInput) {
  const std::string d = aimbot::test::temp_dir("register");
  const Eigen::Isometry3d T = Eigen::Translation3d(0.05, -0.03, 0.02) * Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitZ());
  aimbot::io::write_ply(d + "/target.ply", scene());
  aimbot::io::write_pcd(d + "/source.pcd", aimbot::hal::transformed(scene(), T.inverse()));
  const CliRun ok = run(d + "/source.pcd " + d + "/target.ply --out " + d + "/T.txt", d);
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("converged yes"), std::string::npos) << ok.out;
  EXPECT_TRUE(read_matrix(d + "/T.txt").isApprox(T.matrix(), 2e-3)) << slurp(d + "/T.txt");

  // --init in the same format; a good guess still converges.
  const CliRun with_init = run(d + "/source.pcd " + d + "/target.ply --init " + d + "/T.txt --method gicp --out " + d + "/T2.txt", d);
  EXPECT_EQ(with_init.status, 0) << with_init.out;

  expect_bad_input(run(d + "/none.pcd " + d + "/target.ply --out " + d + "/o.txt", d), {"none.pcd", "not found"});
  aimbot::test::write_file(d + "/bad.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expect_bad_input(run(d + "/bad.pcd " + d + "/target.ply --out " + d + "/o.txt", d), {"bad.pcd", "SIZE"});
  aimbot::test::write_file(d + "/init.txt", "1 0 0 0\n0 1 0 0\n0 0 1\n0 0 0 1\n");
  expect_bad_input(run(d + "/source.pcd " + d + "/target.ply --init " + d + "/init.txt --out " + d + "/o.txt", d),
                   {"init.txt", "line 3"});
  aimbot::test::write_file(d + "/skew.txt", "1 0.5 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  expect_bad_input(run(d + "/source.pcd " + d + "/target.ply --init " + d + "/skew.txt --out " + d + "/o.txt", d),
                   {"skew.txt", "not a rotation"});
  expect_bad_input(run(d + "/source.pcd " + d + "/target.ply --method icp --out " + d + "/o.txt", d), {"--method", "icp"});
  expect_bad_input(run(d + "/source.pcd " + d + "/target.ply --voxel x --out " + d + "/o.txt", d), {"--voxel"});
  expect_bad_input(run(d + "/source.pcd --out " + d + "/o.txt", d), {"SOURCE and TARGET"});

  // All-NaN source: not a crash, a reported fallback (exit 1, guess written).
  aimbot::test::write_file(d + "/nan.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\nnan nan nan\n");
  const CliRun nan = run(d + "/nan.pcd " + d + "/target.ply --init " + d + "/T.txt --out " + d + "/fallback.txt", d);
  EXPECT_EQ(nan.status, 1) << nan.out << nan.err;
  EXPECT_NE(nan.out.find("empty source"), std::string::npos) << nan.out;
  EXPECT_TRUE(read_matrix(d + "/fallback.txt").isApprox(read_matrix(d + "/T.txt"), 1e-9));
}

}  // namespace
