// The depth-camera layer on frames the simulator renders (ASUS Xtion model):
// a table top the 2D LiDAR passes under becomes lethal, the floor does not, a
// person who walked away is cleared, marks decay; and the layer agrees with
// a per-ray reference of its contract.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/stack/costmap/layered_costmap.hpp"
#include "test_util.hpp"

namespace aimbot::stack::costmap {
namespace {

// The 10 x 8 m test room with a table: top 1.6 x 0.8 m at z 0.72-0.76
// centred on (3, 2), four 4 cm legs 5 cm in from the corners.
std::string table_models() {
  std::string m = test::room_models() + test::sdf_box("top", 3.0, 2.0, 0.74, 1.6, 0.8, 0.04);
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
      m += test::sdf_box("leg" + std::to_string(static_cast<int>(2 * sx + sy + 3)), 3.0 + sx * 0.75, 2.0 + sy * 0.35, 0.36,
                         0.04, 0.04, 0.72);
  return m;
}
bool in_table(const Eigen::Vector2d& p, double margin_m) {
  return std::abs(p.x() - 3.0) <= 0.8 + margin_m && std::abs(p.y() - 2.0) <= 0.4 + margin_m;
}

sim::World world_of(const std::string& models) {
  return sim::load_world(test::write_file(test::temp_dir("world") + "/w.sdf", test::sdf_world(models)));
}

// Optical frame at (x, y, z) looking along yaw, pitched down by pitch_rad.
Eigen::Isometry3d camera(double x, double y, double yaw_rad, double pitch_rad, double z_m = 1.1) {
  Eigen::Matrix3d R_camlink_optical;
  R_camlink_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_camlink_optical;
  T.translation() = Eigen::Vector3d(x, y, z_m);
  return T;
}
const double kPitch = 25.0 * M_PI / 180.0;

hal::RgbdFrame render(const sim::Scene& scene, const Eigen::Isometry3d& T, hal::Stamp stamp, std::uint64_t seed = 1) {
  const sim::RgbdModel cam{sim::CameraConfig{}};
  sim::Rng rng(seed);
  return cam.render(scene, T, stamp, rng);
}

GridFrame room_frame() {
  GridFrame f;
  f.width = 200;
  f.height = 160;
  f.resolution_m = 0.05;
  return f;
}

// Seen from (3, 0.9) looking along +y, 25 deg down: the part of the top the
// Xtion sees (closer than about 1.5 m, where its incidence is under the
// sensor's 78 deg grazing limit, and within the field of view).
const Eigen::Isometry3d kTableView = camera(3.0, 0.9, M_PI / 2, kPitch);
bool in_seen_top(const Eigen::Vector2d& p) { return std::abs(p.x() - 3.0) <= 0.3 && std::abs(p.y() - 2.0) <= 0.35; }

struct Counts {
  int seen = 0, seen_lethal = 0, outside_lethal = 0;
};
// Lethal cells in the part of the top the camera sees, and outside the
// table's footprint grown by 10 cm (the floor, nothing else is in range).
Counts table_counts(const Costmap& c) {
  Counts k;
  for (int r = 0; r < c.frame().height; ++r)
    for (int col = 0; col < c.frame().width; ++col) {
      const Eigen::Vector2d p = c.frame().center_of(col, r);
      const bool lethal = c.at(col, r) == kLethalObstacle;
      if (in_seen_top(p)) {
        ++k.seen;
        k.seen_lethal += lethal;
      }
      if (!in_table(p, 0.10)) k.outside_lethal += lethal;
    }
  return k;
}

TEST(DepthLayer, TableTopBecomesLethalWhileTheLidarSeesOnlyLegs) {
  const sim::World w = world_of(table_models());
  const sim::Scene scene(w, {});
  const Eigen::Isometry3d& T = kTableView;
  DepthLayer depth(room_frame(), DepthLayerOptions{});
  depth.add_frame(render(scene, T, 0.0), T);
  const Counts k = table_counts(depth.costs());
  EXPECT_GE(k.seen_lethal, 0.9 * k.seen) << k.seen_lethal << " of " << k.seen;
  EXPECT_EQ(k.outside_lethal, 0);  // the floor around (and under) the table is not marked
  // The LMS100 at 0.30 m sees the legs and the far wall, nothing of the top.
  sim::LidarConfig lc;
  lc.noise_std_m = 0.0;
  lc.dropout_prob = lc.max_range_prob = 0.0;
  sim::Rng rng(2);
  const hal::LaserScan scan = sim::LidarModel(lc).scan(scene, Eigen::Isometry3d(Eigen::Translation3d(3.0, 0.9, 0.3)), 0.0, rng);
  ObstacleLayer lidar(room_frame(), ObstacleLayerOptions{});
  lidar.add_scan(scan, hal::Pose2{3.0, 0.9, 0.0});
  int leg_cells = 0;
  for (int r = 0; r < room_frame().height; ++r)
    for (int c = 0; c < room_frame().width; ++c) {
      const Eigen::Vector2d p = room_frame().center_of(c, r);
      if (lidar.costs().at(c, r) != kLethalObstacle || !in_table(p, 0.05)) continue;
      ++leg_cells;
      const Eigen::Vector2d leg(3.0 + std::copysign(0.75, p.x() - 3.0), 2.0 + std::copysign(0.35, p.y() - 2.0));
      EXPECT_LT((p - leg).cwiseAbs().maxCoeff(), 0.08) << "LiDAR cell at " << p.transpose() << " is not a leg";
    }
  EXPECT_GE(leg_cells, 2);
  EXPECT_EQ(lidar.costs().cost_at(Eigen::Vector2d(3.0, 2.0)), kFreeSpace);
  EXPECT_EQ(depth.costs().cost_at(Eigen::Vector2d(3.0, 2.0)), kLethalObstacle);
}

TEST(DepthLayer, FloorIsNotMarkedInvalidPixelsDoNothing) {
  const sim::World w = world_of(test::room_models());
  const sim::Scene scene(w, {});
  const Eigen::Isometry3d T = camera(2.0, 4.0, 0.3, kPitch);
  for (const int stride : {1, 2}) {
    DepthLayerOptions o;
    o.stride_px = stride;
    DepthLayer depth(room_frame(), o);
    depth.add_frame(render(scene, T, 0.0), T);
    EXPECT_EQ(std::count(depth.costs().cells().begin(), depth.costs().cells().end(), kLethalObstacle), 0);
  }
  const sim::World tw = world_of(table_models());
  const sim::Scene table_scene(tw, {});
  const Eigen::Isometry3d& Tt = kTableView;
  DepthLayer depth(room_frame(), DepthLayerOptions{});
  hal::RgbdFrame f = render(table_scene, Tt, 0.0);
  depth.add_frame(f, Tt);
  const Costmap before = depth.costs();
  std::fill(f.depth_m.begin(), f.depth_m.end(), 0.0f);
  depth.add_frame(f, Tt);
  EXPECT_EQ(depth.costs().cells(), before.cells());
}

TEST(DepthLayer, MarksOnlyWithinMaxRange) {
  // The east wall 3.8 m ahead: within the Xtion's 4 m, beyond the layer's 3.5 m.
  const sim::World w = world_of(test::room_models());
  const sim::Scene scene(w, {});
  const Eigen::Isometry3d T = camera(6.2, 4.0, 0.0, 5.0 * M_PI / 180.0);
  const hal::RgbdFrame f = render(scene, T, 0.0);
  GridFrame g = room_frame();
  g.width = 220;  // past the wall's face at x = 10
  auto wall_cells = [&](const DepthLayer& d) {
    int n = 0;
    for (int r = 0; r < g.height; ++r) n += d.costs().at(200, r) == kLethalObstacle || d.costs().at(199, r) == kLethalObstacle;
    return n;
  };
  DepthLayer near_layer(g, DepthLayerOptions{});
  near_layer.add_frame(f, T);
  EXPECT_EQ(std::count(near_layer.costs().cells().begin(), near_layer.costs().cells().end(), kLethalObstacle), 0);
  DepthLayerOptions o;
  o.max_range_m = 4.5;
  DepthLayer far_layer(g, o);
  far_layer.add_frame(f, T);
  EXPECT_GT(wall_cells(far_layer), 20);
}

TEST(DepthLayer, PersonWhoWalkedAwayIsCleared) {
  const sim::World w = world_of(test::room_models());
  sim::Scene scene(w, {sim::ObstacleShape{}});
  auto place = [&](double x, double y) {
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.translation() = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), 0.0f);
    scene.raycaster().set_obstacle_pose(0, T);
    scene.raycaster().commit();
  };
  const Eigen::Isometry3d T = camera(1.0, 4.0, 0.0, kPitch);
  DepthLayer depth(room_frame(), DepthLayerOptions{});
  place(2.8, 4.2);
  depth.add_frame(render(scene, T, 0.0), T);
  auto person_cells = [&] {
    int n = 0;
    for (int r = 0; r < room_frame().height; ++r)
      for (int c = 0; c < room_frame().width; ++c)
        n += depth.costs().at(c, r) == kLethalObstacle && (room_frame().center_of(c, r) - Eigen::Vector2d(2.8, 4.2)).norm() < 0.4;
    return n;
  };
  EXPECT_GT(person_cells(), 5);
  place(20.0, 20.0);  // gone: the camera now sees the floor behind
  depth.add_frame(render(scene, T, 0.2, 2), T);
  EXPECT_EQ(person_cells(), 0);
  EXPECT_EQ(std::count(depth.costs().cells().begin(), depth.costs().cells().end(), kLethalObstacle), 0);
}

// A frame with one valid pixel (u, v) at depth z; the rest invalid.
hal::RgbdFrame one_pixel(int u, int v, float z) {
  hal::RgbdFrame f;
  f.intrinsics = sim::RgbdModel(sim::CameraConfig{}).intrinsics();
  f.depth_m.assign(static_cast<std::size_t>(f.intrinsics.width_px * f.intrinsics.height_px), 0.0f);
  f.depth_m[static_cast<std::size_t>(v * f.intrinsics.width_px + u)] = z;
  return f;
}

TEST(DepthLayer, ARayToTheFloorClearsUpToItsHit) {
  // Camera at (1, 2, 1.1) looking along +x, 30 deg down. Pixel column 320.
  const Eigen::Isometry3d T = camera(1.0, 2.0, 0.0, 30.0 * M_PI / 180.0);
  const hal::CameraIntrinsics k = sim::RgbdModel(sim::CameraConfig{}).intrinsics();
  auto ray = [&](int v) -> Eigen::Vector3d { return T.linear() * Eigen::Vector3d((320 - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0); };
  DepthLayerOptions o;
  o.stride_px = 1;
  DepthLayer depth(room_frame(), o);
  // Frame A: pixel row 150 hits something 0.3 m above the floor: marked.
  const Eigen::Vector3d dA = ray(150);
  const double zA = (0.3 - 1.1) / dA.z();
  depth.add_frame(one_pixel(320, 150, static_cast<float>(zA)), T);
  const Eigen::Vector3d pA = T.translation() + zA * dA;
  const Eigen::Vector2i cA = room_frame().cell_of(pA.head<2>());
  ASSERT_EQ(depth.costs().at(cA.x(), cA.y()), kLethalObstacle);
  EXPECT_EQ(std::count(depth.costs().cells().begin(), depth.costs().cells().end(), kLethalObstacle), 1);
  // Frame B: the steepest row whose floor hit lies in that cell: it crosses
  // the cell below min_height_m only, yet a floor hit clears up to its point.
  int vB = -1;
  for (int v = 150; v < k.height_px && vB < 0; ++v) {
    const Eigen::Vector3d d = ray(v);
    const Eigen::Vector3d hit = T.translation() + (-1.1 / d.z()) * d;
    const Eigen::Vector3d enter = T.translation() + ((pA.x() - std::fmod(pA.x(), 0.05) - 1.0) / d.x()) * d;
    if (room_frame().cell_of(hit.head<2>()) == cA && enter.z() < o.min_height_m) vB = v;
  }
  ASSERT_GE(vB, 0);
  const Eigen::Vector3d dB = ray(vB);
  depth.add_frame(one_pixel(320, vB, static_cast<float>(-1.1 / dB.z())), T);
  EXPECT_EQ(depth.costs().at(cA.x(), cA.y()), kFreeSpace);
}

TEST(DepthLayer, MarksDecayUnlessSeenAgain) {
  const sim::World w = world_of(table_models());
  const sim::Scene scene(w, {});
  const Eigen::Isometry3d& T = kTableView;
  const Eigen::Isometry3d away = camera(3.0, 0.9, 0.0, kPitch);  // sees the floor toward x = 10
  DepthLayerOptions o;
  o.decay_s = 1.0;
  DepthLayer depth(room_frame(), o);
  depth.add_frame(render(scene, T, 0.0), T);
  const int marked = table_counts(depth.costs()).seen_lethal;
  ASSERT_GT(marked, 100);
  depth.add_frame(render(scene, away, 0.5), away);
  depth.decay(0.9);
  EXPECT_EQ(table_counts(depth.costs()).seen_lethal, marked);
  depth.decay(1.01);
  EXPECT_EQ(table_counts(depth.costs()).seen_lethal, 0);
  depth.add_frame(render(scene, T, 2.0), T);  // seen again at t = 2: kept at t = 2.9
  depth.decay(2.9);
  EXPECT_GT(table_counts(depth.costs()).seen_lethal, 0.9 * marked);
  // The rolling window keeps the marks' times.
  depth.move_origin(Eigen::Vector2d(0.52, -0.31));
  depth.decay(2.95);
  EXPECT_GT(table_counts(depth.costs()).seen_lethal, 0.9 * marked);
  depth.decay(3.05);
  EXPECT_EQ(table_counts(depth.costs()).seen_lethal, 0);
  DepthLayerOptions bad;
  bad.min_height_m = 1.5;
  EXPECT_THROW(DepthLayer(room_frame(), bad), LogicError);
}

TEST(DepthLayer, CostmapsCombineAndInflateIt) {
  const sim::World w = world_of(table_models());
  const sim::Scene scene(w, {});
  const Eigen::Isometry3d& T = kTableView;
  const hal::RgbdFrame f = render(scene, T, 0.0);
  CostmapOptions o;
  LocalCostmap local(o);
  local.recenter(Eigen::Vector2d(3.0, 0.9));
  local.add_depth(f, T, 0.0);
  local.update();
  EXPECT_EQ(local.inflated().cost_at(Eigen::Vector2d(3.0, 2.0)), kLethalObstacle);
  EXPECT_EQ(local.inflated().cost_at(Eigen::Vector2d(3.0, 1.4)), kInscribedObstacle);  // 0.2 m off the edge
  hal::OccupancyGrid map;
  map.width = 200;
  map.height = 160;
  map.cells.assign(200 * 160, 0);
  for (const bool use_depth : {true, false}) {
    o.use_depth = use_depth;
    GlobalCostmap global(o);
    global.set_static_map(map);
    global.add_depth(f, T, 0.0);
    global.update();
    EXPECT_EQ(global.combined().cost_at(Eigen::Vector2d(3.0, 2.0)), use_depth ? kLethalObstacle : kFreeSpace);
  }
}

// The contract evaluated per ray: cells under the ray's cleared part (dense
// samples along it), then the marks. Independent of the layer's binning.
class ReferenceDepthLayer {
 public:
  ReferenceDepthLayer(const GridFrame& f, const DepthLayerOptions& o) : cells_(f, kFreeSpace), o_(o) {}
  void add_frame(const hal::RgbdFrame& fr, const Eigen::Isometry3d& T) {
    const auto& k = fr.intrinsics;
    const GridFrame& g = cells_.frame();
    const Eigen::Vector3d o = T.translation();
    std::vector<Eigen::Vector2i> marks;
    for (int v = 0; v < k.height_px; v += o_.stride_px)
      for (int u = 0; u < k.width_px; u += o_.stride_px) {
        const double z = fr.depth_m[static_cast<std::size_t>(v) * k.width_px + u];
        if (!(z > 0.0)) continue;
        const Eigen::Vector3d q((u - k.cx_px) / k.fx_px * z, (v - k.cy_px) / k.fy_px * z, z);
        const Eigen::Vector3d p = T * q;
        if (p.z() >= o_.min_height_m && p.z() <= o_.max_height_m && q.norm() <= o_.max_range_m) marks.push_back(g.cell_of(p.head<2>()));
        const double len_xy = (p - o).head<2>().norm();
        const int n = 1 + static_cast<int>(len_xy / (g.resolution_m / 16.0));
        for (int i = 0; i <= n; ++i) {
          const double t = static_cast<double>(i) / n;
          const Eigen::Vector3d s = o + t * (p - o);
          const bool in_band = s.z() >= o_.min_height_m && s.z() <= o_.max_height_m;
          const bool floor_tail = p.z() < o_.min_height_m && s.z() < o_.min_height_m && o.z() >= o_.min_height_m;
          if (!(in_band || floor_tail) || t * q.norm() > o_.max_range_m) continue;
          const Eigen::Vector2i c = g.cell_of(s.head<2>());
          if (g.contains(c.x(), c.y())) cells_.at(c.x(), c.y()) = kFreeSpace;
        }
      }
    for (const auto& c : marks)
      if (g.contains(c.x(), c.y())) cells_.at(c.x(), c.y()) = kLethalObstacle;
  }
  const Costmap& costs() const { return cells_; }

 private:
  Costmap cells_;
  DepthLayerOptions o_;
};

TEST(DepthLayer, AgreesWithAPerRayReference) {
  // Frame 1 sees 40 posts (many marks); in frame 2, from another pose, they
  // are gone and the rays over them clear what they cross.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(1.6, 4.0), uy(1.0, 4.0), uh(0.1, 1.6);
  std::string posts;
  for (int i = 0; i < 40; ++i) {
    const double h = uh(rng);
    posts += test::sdf_box("post" + std::to_string(i), ux(rng), uy(rng), h / 2, 0.08, 0.08, h);
  }
  const sim::World cluttered = world_of(test::room_models() + posts), empty = world_of(test::room_models());
  const sim::Scene before_scene(cluttered, {}), after_scene(empty, {});
  const Eigen::Isometry3d T1 = camera(1.0, 2.5, 0.1, kPitch), T2 = camera(1.1, 2.4, -0.05, 0.8 * kPitch);
  const hal::RgbdFrame f1 = render(before_scene, T1, 0.0), f2 = render(after_scene, T2, 0.1, 2);
  // Camera inside the band (every ray starts in it: the binned path), then
  // above it (each ray traced on its own).
  for (const double max_height_m : {1.2, 0.9}) {
    DepthLayerOptions o;
    o.stride_px = 4;
    o.max_height_m = max_height_m;
    DepthLayer layer(room_frame(), o);
    ReferenceDepthLayer ref(room_frame(), o);
    layer.add_frame(f1, T1);
    ref.add_frame(f1, T1);
    const int marked = static_cast<int>(std::count(ref.costs().cells().begin(), ref.costs().cells().end(), kLethalObstacle));
    EXPECT_GT(marked, 80) << "max_height " << max_height_m;
    EXPECT_EQ(layer.costs().cells(), ref.costs().cells()) << "max_height " << max_height_m;
    layer.add_frame(f2, T2);
    ref.add_frame(f2, T2);
    const int left = static_cast<int>(std::count(ref.costs().cells().begin(), ref.costs().cells().end(), kLethalObstacle));
    EXPECT_LT(left, marked / 2) << "max_height " << max_height_m;  // frame 2 cleared most of them
    int mismatched = 0;
    for (std::size_t i = 0; i < layer.costs().cells().size(); ++i) mismatched += layer.costs().cells()[i] != ref.costs().cells()[i];
    EXPECT_LE(mismatched, 1 + (marked - left) / 100) << "max_height " << max_height_m << ": " << marked << " marked, " << left << " left";
  }
}

}  // namespace
}  // namespace aimbot::stack::costmap
