// Worlds: the shipped ones load and export sane ground truth; malformed SDF,
// URDF, meshes and textures give one-line InputErrors naming file and element.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/world.hpp"
#include "test_util.hpp"

namespace aimbot::sim {
namespace {

const std::string kWorlds = std::string(AIMBOT_SOURCE_DIR) + "/worlds/";

// Runs f, expects an InputError whose one-line message contains every needle.
template <typename F>
void expect_input_error(F f, const std::vector<std::string>& needles) {
  try {
    f();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, LoadsWithTexturesAndAClosedFreeInterior) {
  const World w = load_world(kWorlds + GetParam() + ".sdf");
  EXPECT_GT(w.visuals.size(), 5u);
  EXPECT_GT(w.collisions.size(), 5u);
  const Scene scene(w, {});
  const hal::OccupancyGrid g = occupancy_slice(scene, 0.30, 0.05);
  int free = 0, occupied = 0, unknown = 0;
  for (auto c : g.cells) (c == 0 ? free : c == 100 ? occupied : unknown)++;
  // A closed building: free interior, walls, and unknown outside it.
  EXPECT_GT(free * 0.05 * 0.05, 10.0) << "free area in m^2";
  EXPECT_GT(occupied, 100);
  EXPECT_GT(unknown, 100);
  // The border of the grid is outside the building.
  EXPECT_EQ(g.at(0, 0), -1);
  EXPECT_EQ(g.at(g.width - 1, g.height - 1), -1);
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld,
                         ::testing::Values("seed_lab", "corridor_loop", "island", "office_tables", "apartment"));

TEST(WorldLoading, SeedLabHasTexturedPosters) {
  const World w = load_world(kWorlds + "seed_lab.sdf");
  int textured = 0;
  for (const Shape& s : w.visuals) textured += !s.material.texture_path.empty();
  EXPECT_GE(textured, 4);
}

TEST(WorldLoading, OccupancySliceOfABoxRoomIsExact) {
  const std::string dir = test::temp_dir("w");
  const World w = load_world(test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models() +
                                              test::sdf_box("pillar", 5.025, 4.025, 1, 0.5, 0.5, 2))));
  const Scene scene(w, {});
  const hal::OccupancyGrid g = occupancy_slice(scene, 0.3, 0.05, 0.5);
  auto cell = [&](double x, double y) {
    return g.at(static_cast<int>(std::floor((x - g.origin.x_m) / 0.05)), static_cast<int>(std::floor((y - g.origin.y_m) / 0.05)));
  };
  EXPECT_EQ(cell(1.0, 1.0), 0);     // free inside
  EXPECT_EQ(cell(-0.1, 4.0), 100);  // in the west wall
  EXPECT_EQ(cell(5.0, 4.0), 100);   // inside the pillar (interior fill)
  EXPECT_EQ(cell(5.33, 4.0), 0);    // just beside it
  EXPECT_EQ(cell(-0.4, 4.0), -1);   // outside the building
  // The surface sampling covers the walls at the requested density.
  const auto pts = sample_surface(scene, 0.05, 1);
  EXPECT_GT(pts.size(), 30000u);
}

TEST(WorldLoading, BadInputNamesTheFileAndTheElement) {
  const std::string dir = test::temp_dir("bad");
  expect_input_error([&] { load_world(dir + "/missing.sdf"); }, {"missing.sdf", "not found"});
  const std::string broken = test::write_file(dir + "/broken.sdf", "<sdf version='1.8'><world name='x'><model");
  expect_input_error([&] { load_world(broken); }, {"broken.sdf"});
  const std::string sphere = test::write_file(dir + "/sphere.sdf", test::sdf_world(
      "<model name='ball'><static>true</static><link name='l'><visual name='v'><geometry><sphere><radius>1</radius>"
      "</sphere></geometry></visual></link></model>"));
  expect_input_error([&] { load_world(sphere); }, {"sphere.sdf", "ball/l/v", "unsupported geometry"});
  const std::string no_tex = test::write_file(dir + "/notex.sdf", test::sdf_world(test::sdf_box(
      "poster", 0, 0, 1, 0.01, 1, 1, 0, "<pbr><metal><albedo_map>textures/nope.png</albedo_map></metal></pbr>")));
  expect_input_error([&] { load_world(no_tex); }, {"notex.sdf", "poster/link/visual", "albedo_map", "nope.png"});
  const std::string neg = test::write_file(dir + "/neg.sdf", test::sdf_world(test::sdf_box("slab", 0, 0, 0, 1, -2, 1)));
  expect_input_error([&] { load_world(neg); }, {"neg.sdf", "slab/link/visual", "size"});
  const std::string mesh = test::write_file(dir + "/mesh.sdf", test::sdf_world(
      "<model name='statue'><static>true</static><link name='l'><visual name='v'><geometry><mesh><uri>gone.obj</uri>"
      "</mesh></geometry></visual></link></model>"));
  expect_input_error([&] { load_world(mesh); }, {"mesh.sdf", "statue/l/v", "gone.obj"});
  const std::string empty = test::write_file(dir + "/empty.sdf", test::sdf_world(""));
  expect_input_error([&] { load_world(empty); }, {"empty.sdf", "no visuals"});
}

TEST(WorldLoading, BadTextureImageIsAnInputError) {
  const std::string dir = test::temp_dir("tex");
  test::write_file(dir + "/textures/junk.png", "this is not a png");
  const std::string sdf = test::write_file(dir + "/w.sdf", test::sdf_world(test::sdf_box(
      "poster", 0, 0, 1, 0.01, 1, 1, 0, "<pbr><metal><albedo_map>textures/junk.png</albedo_map></metal></pbr>")));
  const World w = load_world(sdf);
  expect_input_error([&] { Scene s(w, {}); }, {"junk.png", "texture"});
}

TEST(RobotDescription, ShippedUrdfHasTheOriginalRobotsGeometry) {
  const auto r = hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  EXPECT_DOUBLE_EQ(r.wheel_radius_m, 0.15);
  EXPECT_NEAR(r.track_m, 0.5, 1e-12);
  EXPECT_NEAR(r.pan_max_rad, M_PI / 2, 1e-6);
  EXPECT_NEAR(r.ptu_speed_radps, (M_PI / 3) / 0.21, 0.01);
  // The optical frame looks along base +x at zero pan/tilt; pan +90 looks left.
  EXPECT_NEAR((r.T_base_camera(0, 0).linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 0, 1e-6);
  EXPECT_NEAR((r.T_base_camera(M_PI / 2, 0).linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-6);
  // Positive tilt looks down (REP-103 pitch).
  EXPECT_LT((r.T_base_camera(0, 0.5).linear() * Eigen::Vector3d::UnitZ()).z(), -0.4);
  // Robot facts from <aimbot_base>, not simulator settings.
  EXPECT_EQ(r.encoder_counts_per_rev, 4000);
  EXPECT_DOUBLE_EQ(r.limits.max_linear_mps, 0.6);
  EXPECT_DOUBLE_EQ(r.limits.max_angular_accel_radps2, 3.0);
}

TEST(RobotDescription, ValuesOutOfRangeAndMissingBaseFactsNameTheElement) {
  const std::string dir = test::temp_dir("urdf_range");
  std::ifstream in(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  struct Case { std::string from, to; std::vector<std::string> needles; };
  for (const Case& c : std::vector<Case>{
           {"<cylinder radius=\"0.15\"", "<cylinder radius=\"1e308\"", {"left_wheel", "radius"}},
           {"xyz=\"0.20 0 0.15\"", "xyz=\"-1e308 0 0.15\"", {"laser_joint"}},
           {"encoder_counts_per_rev=\"4000\"", "encoder_counts_per_rev=\"0\"", {"aimbot_base encoder_counts_per_rev"}},
           {"max_linear_mps=\"0.6\"", "max_linear_mps=\"fast\"", {"aimbot_base max_linear_mps"}},
           {"<aimbot_base", "<other_base", {"aimbot_base", "missing"}},
       }) {
    std::string text = good;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const std::string path = test::write_file(dir + "/r.urdf", text);
    expect_input_error([&] { hal::load_robot_description(path); }, [&] {
      std::vector<std::string> n = c.needles;
      n.push_back("r.urdf");
      return n;
    }());
  }
}

TEST(RobotDescription, BadUrdfNamesFileAndJoint) {
  const std::string dir = test::temp_dir("urdf");
  expect_input_error([&] { hal::load_robot_description(dir + "/none.urdf"); }, {"none.urdf"});
  const std::string junk = test::write_file(dir + "/junk.urdf", "<robot name='x'><link name=");
  expect_input_error([&] { hal::load_robot_description(junk); }, {"junk.urdf", "URDF"});
  const std::string partial = test::write_file(dir + "/partial.urdf",
      "<robot name='x'><link name='base_footprint'/><link name='base_link'/><joint name='base_footprint_joint' "
      "type='fixed'><parent link='base_footprint'/><child link='base_link'/></joint></robot>");
  expect_input_error([&] { hal::load_robot_description(partial); }, {"partial.urdf", "left_wheel_joint", "missing"});
}

}  // namespace
}  // namespace aimbot::sim
