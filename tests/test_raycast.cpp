// Raycasting against analytic distances: planes and boxes at many angles.
#include <cmath>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/sim/mesh.hpp"
#include "aimbot/sim/raycaster.hpp"
#include "aimbot/sim/rng.hpp"

namespace aimbot::sim {
namespace {

// Slab-method ray/box distance for an axis-aligned box (the reference).
double ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = 1e30;
  for (int i = 0; i < 3; ++i) {
    const double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

TEST(Raycast, PlaneDistancesMatchAnalyticAtManyAngles) {
  // A 200 x 200 m slab whose top face is the plane z = 0.
  Shape floor;
  floor.kind = ShapeKind::kBox;
  floor.box_size_m = Eigen::Vector3d(200, 200, 1);
  floor.T_world_shape.translation() = Eigen::Vector3d(0, 0, -0.5);
  Raycaster rc({shape_mesh(floor)}, {});
  Rng rng(7);
  std::vector<Eigen::Vector3f> o, d;
  std::vector<double> expected;
  for (int i = 0; i < 2000; ++i) {
    const double h = rng.uniform(0.1, 3.0);
    const double elev = rng.uniform(-89.0, -5.0) * M_PI / 180.0;  // looking down
    const double az = rng.uniform(-M_PI, M_PI);
    const Eigen::Vector3d dir(std::cos(elev) * std::cos(az), std::cos(elev) * std::sin(az), std::sin(elev));
    o.emplace_back(static_cast<float>(rng.uniform(-5, 5)), static_cast<float>(rng.uniform(-5, 5)), static_cast<float>(h));
    d.push_back(dir.cast<float>());
    expected.push_back(h / -dir.z());
  }
  std::vector<RayHit> hits(o.size());
  rc.cast(o.data(), d.data(), static_cast<int>(o.size()), 0.0f, 1000.0f, false, hits.data());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    ASSERT_NEAR(hits[i].distance_m, expected[i], 1e-4 * std::max(1.0, expected[i] / 10.0)) << "ray " << i;
    EXPECT_NEAR(hits[i].normal_world.z(), 1.0f, 1e-5f);
  }
}

TEST(Raycast, BoxDistancesMatchSlabMethodAndMissesAreInfinite) {
  const Eigen::Vector3d size(2.0, 1.0, 0.5), centre(3.0, -1.0, 0.25);
  Shape box;
  box.kind = ShapeKind::kBox;
  box.box_size_m = size;
  box.T_world_shape.translation() = centre;
  Raycaster rc({shape_mesh(box)}, {});
  Rng rng(11);
  int hits_seen = 0, misses_seen = 0;
  for (int i = 0; i < 3000; ++i) {
    // Aim at a random point of a region twice the box's size: about half hit.
    const Eigen::Vector3d origin(rng.uniform(-2, 0), rng.uniform(-3, 1), rng.uniform(0, 1));
    const Eigen::Vector3d target = centre + Eigen::Vector3d(rng.uniform(-1, 1) * size.x(), rng.uniform(-1, 1) * size.y(),
                                                            rng.uniform(-1, 1) * size.z());
    const Eigen::Vector3d dir = (target - origin).normalized();
    const double expected = ray_box(origin, dir, centre - 0.5 * size, centre + 0.5 * size);
    const Eigen::Vector3f of = origin.cast<float>(), df = dir.cast<float>();
    RayHit h;
    rc.cast(&of, &df, 1, 0.0f, 100.0f, false, &h);
    if (std::isinf(expected)) {
      EXPECT_TRUE(std::isinf(h.distance_m)) << "ray " << i;
      ++misses_seen;
    } else {
      ASSERT_NEAR(h.distance_m, expected, 1e-4) << "ray " << i;
      ++hits_seen;
    }
  }
  // The sampling must exercise both cases or the test proves little.
  EXPECT_GT(hits_seen, 300);
  EXPECT_GT(misses_seen, 300);
}

TEST(Raycast, RotatedBoxAndMovingObstacle) {
  Shape box;
  box.kind = ShapeKind::kBox;
  box.box_size_m = Eigen::Vector3d(1, 1, 1);
  box.T_world_shape = Eigen::Translation3d(5, 0, 0.5) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  TriangleMesh post = make_cylinder(0.25, 1.0, 64);
  for (auto& v : post.vertices) v.z() += 0.5f;
  Raycaster rc({shape_mesh(box)}, {post});
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  T.translation() = Eigen::Vector3f(2, 0, 0);
  rc.set_obstacle_pose(0, T);
  rc.commit();
  const Eigen::Vector3f o(0, 0, 0.5f), d(1, 0, 0);
  RayHit h;
  rc.cast(&o, &d, 1, 0.0f, 100.0f, false, &h);
  EXPECT_NEAR(h.distance_m, 1.75, 1e-3);  // cylinder facets within 0.1 mm at r = 0.25 with 64 segments
  EXPECT_EQ(h.surface, -1);
  T.translation() = Eigen::Vector3f(2, 3, 0);  // walk away
  rc.set_obstacle_pose(0, T);
  rc.commit();
  rc.cast(&o, &d, 1, 0.0f, 100.0f, false, &h);
  EXPECT_NEAR(h.distance_m, 5.0 - std::sqrt(0.5), 1e-4);  // the rotated box's corner
  EXPECT_EQ(h.surface, 0);
}

}  // namespace
}  // namespace aimbot::sim

namespace aimbot::sim {
namespace {

TEST(Raycast, ObjMeshFromTheShippedWorldIsHitWhereTheGeometrySays) {
  Shape s;
  s.kind = ShapeKind::kMesh;
  s.mesh_path = std::string(AIMBOT_SOURCE_DIR) + "/worlds/meshes/pyramid.obj";
  s.mesh_scale = Eigen::Vector3d(2, 2, 2);
  const TriangleMesh m = shape_mesh(s);
  EXPECT_EQ(m.triangles.size(), 6u);
  EXPECT_NEAR(mesh_area_m2(m), 4.0 + 4.0 * std::sqrt(5.0), 1e-5);  // base 2x2, four faces of slant height sqrt(5)
  Raycaster rc({m}, {});
  // Straight down onto the apex region: the surface at (x, 0) is z = 2 (1 - |x|).
  for (double x : {0.0, 0.2, 0.5, -0.7}) {
    const Eigen::Vector3f o(static_cast<float>(x), 0.0f, 5.0f), d(0, 0, -1);
    RayHit h;
    rc.cast(&o, &d, 1, 0.0f, 10.0f, false, &h);
    EXPECT_NEAR(h.distance_m, 5.0 - 2.0 * (1.0 - std::abs(x)), 1e-5) << x;
  }
}

TEST(Raycast, BadObjIsAnInputErrorNamingTheFile) {
  const std::string path = ::testing::TempDir() + "/aimbot_bad.obj";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("v 0 0 0\nv 1 0 0\nf 1 2 7\n", f);
  std::fclose(f);
  try {
    load_obj(path, Eigen::Vector3d::Ones());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("aimbot_bad.obj"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aimbot::sim
