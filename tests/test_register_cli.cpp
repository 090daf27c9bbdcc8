// `aimbot register`: a registration written as four lines, bad input as one
// line naming the file and key or line (exit 2), a failed registration
// reported with exit 1 while the fallback (the initial guess) is still
// written, and never exit 0 on a wrong result: pairs that cannot be
// registered (unrelated, no overlap, a plane, a start out of reach) exit 1
// with the reason; the Stanford bunny with the scales chosen from the data
// lands on the truth.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/stanford_conf.hpp"
#include "cli_util.hpp"
#include "registration_test_util.hpp"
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

// A sphere (Fibonacci lattice, about 1 cm apart): nothing in it fixes a rotation.
aimbot::hal::PointCloud sphere(double radius_m, const Eigen::Vector3f& centre) {
  aimbot::hal::PointCloud c;
  const int n = static_cast<int>(4 * M_PI * radius_m * radius_m / 1e-4);
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z), a = i * M_PI * (3.0 - std::sqrt(5.0));
    c.points.push_back(centre + static_cast<float>(radius_m) * Eigen::Vector3f(static_cast<float>(r * std::cos(a)),
                                                                               static_cast<float>(r * std::sin(a)), static_cast<float>(z)));
  }
  return c;
}

// A bare floor, 2 x 2 m at 1 cm, with 1 mm noise.
aimbot::hal::PointCloud plane(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.001f);
  aimbot::hal::PointCloud c;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) c.points.emplace_back(0.01f * i, 0.01f * j, noise(rng));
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

// Each pair exits 1 with a reason and the initial guess written: the
// registration cannot be right, whatever the method reaches.
TEST(RegisterCli, PairsThatCannotBeRegisteredExitOneWithTheReason) {
  const std::string d = aimbot::test::temp_dir("must_fail");
  const Eigen::Isometry3d small = aimbot::test::pose(2, -1, 4, 0.03, -0.02, 0.01);
  aimbot::io::write_ply(d + "/scene.ply", scene());
  aimbot::io::write_ply(d + "/sphere.ply", sphere(0.5, {0.7f, 0.7f, 0.5f}));
  aimbot::io::write_ply(d + "/far.ply", aimbot::hal::transformed(scene(), aimbot::test::pose(0, 0, 0, 6.0, 0, 0)));
  aimbot::io::write_ply(d + "/plane_t.ply", plane(1));
  aimbot::io::write_ply(d + "/plane_s.ply", aimbot::hal::transformed(plane(2), small.inverse()));
  // 1.2 m and 40 deg away: beyond a 5 cm search and the Fast method's 30 deg starts.
  aimbot::io::write_ply(d + "/moved.ply", aimbot::hal::transformed(scene(), aimbot::test::pose(0, 0, 40, 1.0, -0.7, 0).inverse()));
  aimbot::test::write_file(d + "/init.txt", "1 0 0 0.01\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  struct Case {
    const char *name, *source, *target, *extra;
    bool gicp;  // PCL GICP too (it takes seconds on the larger pairs)
  };
  const Case cases[] = {
      {"unrelated clouds", "sphere.ply", "scene.ply", "", false},
      {"no overlap", "far.ply", "scene.ply", "", true},
      {"a plane", "plane_s.ply", "plane_t.ply", "", true},
      {"a sphere on itself", "sphere.ply", "sphere.ply", "", true},
      {"a start out of reach", "moved.ply", "scene.ply", "--max-distance 0.05", false},
  };
  for (const auto& c : cases)
    for (const std::string method : {"fast", "color_icp", "gicp"}) {
      if (method == "gicp" && !c.gicp) continue;
      const CliRun r = run(d + "/" + c.source + " " + d + "/" + c.target + " --init " + d + "/init.txt --method " + method + " " +
                               c.extra + " --out " + d + "/T.txt",
                           d);
      EXPECT_EQ(r.status, 1) << c.name << ", " << method << ":\n" << r.out << r.err;
      EXPECT_NE(r.out.find("converged no"), std::string::npos) << c.name << ", " << method;
      EXPECT_NE(r.out.find("failure "), std::string::npos) << c.name << ", " << method << ":\n" << r.out;
      EXPECT_TRUE(read_matrix(d + "/T.txt").isApprox(read_matrix(d + "/init.txt"), 1e-9)) << c.name << ", " << method;
    }
  // The reasons name the cause (fast).
  auto failure = [&](const Case& c) {
    const CliRun r = run(d + "/" + c.source + " " + d + "/" + c.target + " --init " + d + "/init.txt " + c.extra + " --out " + d + "/T.txt", d);
    return r.out.substr(r.out.find("failure "));
  };
  EXPECT_NE(failure(cases[1]).find("pairs"), std::string::npos) << failure(cases[1]);  // none within reach
  EXPECT_NE(failure(cases[2]).find("degenerate"), std::string::npos) << failure(cases[2]);
  EXPECT_NE(failure(cases[3]).find("degenerate"), std::string::npos) << failure(cases[3]);
}

// The bunny (bun045 -> bun000, truth from bun.conf) from starts 10 deg and
// 4 cm off the truth, with nothing but the clouds: the scales come from the
// data (the old fixed 2 cm voxel was made for rooms) and every method that
// exits 0 is right.
TEST(RegisterCli, BunnyWithScalesFromTheDataLandsOnTheTruth) {
  const auto reg = aimbot::test::data_dir() / "registration";
  if (!std::filesystem::exists(reg / "bun045.ply") || !std::filesystem::exists(reg / "bun.conf"))
    GTEST_SKIP() << "no bunny data in " << reg << " (set AIMBOT_DATA_DIR)";
  const auto conf = aimbot::io::read_stanford_conf((reg / "bun.conf").string());
  const Eigen::Isometry3d gt = conf.at("bun000.ply").inverse() * conf.at("bun045.ply");
  const std::string d = aimbot::test::temp_dir("bunny");
  const std::string clouds = (reg / "bun045.ply").string() + " " + (reg / "bun000.ply").string();
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Vector3d dir = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Isometry3d init = Eigen::Translation3d(0.04 * dir) * Eigen::AngleAxisd(10.0 * M_PI / 180, axis) * gt;
    std::ofstream(d + "/init.txt") << init.matrix() << "\n";
    for (const char* method : {"fast", "color_icp"}) {
      const CliRun r = run(clouds + " --init " + d + "/init.txt --method " + method + " --out " + d + "/T.txt", d);
      Eigen::Isometry3d T;
      T.matrix() = read_matrix(d + "/T.txt");
      if (std::string(method) == "fast") {
        EXPECT_EQ(r.status, 0) << r.out;
        EXPECT_NE(r.out.find("(from the data)"), std::string::npos) << r.out;
      }
      if (r.status != 0) continue;  // an honest failure is allowed for color_icp
      EXPECT_LT(aimbot::test::rot_err_deg(T, gt), 0.5) << method << "\n" << r.out;
      EXPECT_LT(aimbot::test::trans_err_m(T, gt), 0.001) << method << "\n" << r.out;
    }
  }
}

// A textured plane slid along itself: geometry leaves the slide free (exit
// 1, degenerate), the Fast method's colour term pins it (exit 0, right) with
// a search radius for its start. (With the radius from the data, half
// of the plane, the coarse levels, where the texture averages out, let the
// plane drift: the restart then finds the result depends on the start.)
TEST(RegisterCli, ColourPinsWhatAPlaneLeavesFree) {
  const std::string d = aimbot::test::temp_dir("textured_plane");
  const Eigen::Isometry3d T_true = aimbot::test::pose(0, 0, 1.5, 0.04, -0.025, 0.0);
  aimbot::io::write_ply(d + "/target.ply", aimbot::test::textured_plane(-1.0f, 1.0f, -1.0f, 1.0f, 1));
  aimbot::io::write_ply(d + "/source.ply", aimbot::hal::transformed(aimbot::test::textured_plane(-0.6f, 0.6f, -0.5f, 0.5f, 2), T_true.inverse()));
  const std::string clouds = d + "/source.ply " + d + "/target.ply ";
  const CliRun geometric = run(clouds + "--max-distance 0.1 --colour-weight 0 --out " + d + "/T.txt", d);
  EXPECT_EQ(geometric.status, 1) << geometric.out;
  EXPECT_NE(geometric.out.find("degenerate"), std::string::npos) << geometric.out;
  const CliRun coloured = run(clouds + "--max-distance 0.1 --out " + d + "/T.txt", d);
  ASSERT_EQ(coloured.status, 0) << coloured.out;
  Eigen::Isometry3d T;
  T.matrix() = read_matrix(d + "/T.txt");
  EXPECT_LT(aimbot::test::rot_err_deg(T, T_true), 0.2);
  EXPECT_LT(aimbot::test::trans_err_m(T, T_true), 0.003);
}

}  // namespace
