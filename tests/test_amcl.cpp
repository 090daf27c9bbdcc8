// Localization in a saved map: the likelihood field's distance transform
// against brute force, and AMCL in the simulated apartment (its ground-truth
// slice at the LiDAR height as the map) tracking from a known start, finding
// itself from an unknown start, and recovering from a kidnapping.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/amcl.hpp"
#include "aimbot/stack/likelihood_field.hpp"
#include "aimbot/stack/particle_rng.hpp"
#include "aimbot/stack/wheel_odometry.hpp"
#include "scripted_harness.hpp"

namespace aimbot {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMaxPositionError_m = 0.1;
constexpr double kMaxYawError_rad = 3.0 * kDeg;

TEST(LikelihoodField, DistanceTransformMatchesBruteForceOnARandomGrid) {
  stack::ParticleRng rng(7);
  for (const double p_occupied : {0.0, 0.004, 0.05, 0.3}) {
    const int w = 37, h = 23;
    std::vector<bool> obstacle(static_cast<std::size_t>(w) * h);
    for (std::size_t i = 0; i < obstacle.size(); ++i) obstacle[i] = rng.uniform() < p_occupied;
    const std::vector<double> d2 = stack::squared_distance_transform(obstacle, w, h);
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) {
        double best = std::numeric_limits<double>::infinity();
        for (int rr = 0; rr < h; ++rr)
          for (int cc = 0; cc < w; ++cc)
            if (obstacle[static_cast<std::size_t>(rr) * w + cc])
              best = std::min(best, static_cast<double>((rr - r) * (rr - r) + (cc - c) * (cc - c)));
        const double got = d2[static_cast<std::size_t>(r) * w + c];
        if (std::isinf(best)) EXPECT_GT(got, w * w + h * h) << "no obstacle, cell " << c << "," << r;
        else EXPECT_EQ(got, best) << "p " << p_occupied << " cell " << c << "," << r;
      }
  }
}

TEST(LikelihoodField, MetricDistancesAreClampedAndUnknownCellsScoreAsFar) {
  stack::ParticleRng rng(3);
  hal::OccupancyGrid g{30, 20, 0.1, {-1.0, 2.0, 0.0}, std::vector<std::int8_t>(600)};
  for (auto& v : g.cells) {
    const double u = rng.uniform();
    v = static_cast<std::int8_t>(u < 0.03 ? 100 : (u < 0.13 ? -1 : 0));
  }
  stack::LikelihoodFieldConfig cfg;
  cfg.max_distance_m = 0.8;
  const stack::LikelihoodField field(g, cfg);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      double best = cfg.max_distance_m;
      for (int rr = 0; rr < g.height; ++rr)
        for (int cc = 0; cc < g.width; ++cc)
          if (g.at(cc, rr) == 100) best = std::min(best, 0.1 * std::hypot(cc - c, rr - r));
      const double expected = g.at(c, r) < 0 ? cfg.max_distance_m : best;
      EXPECT_NEAR(field.distance_m(c, r), expected, 1e-9) << c << "," << r;
    }
  EXPECT_FALSE(field.cell_of(-1.01, 2.5).has_value());  // off the map
}

TEST(LikelihoodField, RotatedMapOriginMapsPointsToTheRightCells) {
  const hal::OccupancyGrid g{10, 5, 0.5, {1.0, 1.0, M_PI / 2}, std::vector<std::int8_t>(50, 0)};  // grid x = map +y
  const stack::LikelihoodField field(g, {});
  // Cell (col 2, row 1)'s centre: 1.25 m along the grid's x (map +y), 0.75 m along its y (map -x).
  const Eigen::Vector2d p = field.map_point(2.5, 1.5);
  EXPECT_NEAR(p.x(), 1.0 - 0.75, 1e-12);
  EXPECT_NEAR(p.y(), 1.0 + 1.25, 1e-12);
  EXPECT_EQ(field.cell_of(p.x(), p.y()), std::optional<Eigen::Vector2i>(Eigen::Vector2i(2, 1)));
}

using Route = std::vector<Eigen::Vector2d>;

// worlds/apartment.sdf's header: the drive route through every room.
const Route& apartment_route() {
  static const Route r = {{1.00, 4.75}, {2.50, 4.75}, {2.50, 6.30}, {3.20, 7.60}, {2.50, 6.30}, {2.50, 4.75},
                          {3.50, 4.75}, {3.50, 3.30}, {4.00, 2.20}, {6.30, 2.00}, {7.70, 2.00}, {9.50, 2.00},
                          {9.50, 3.30}, {9.50, 4.75}, {10.00, 4.75}, {10.00, 6.30}, {9.40, 7.60}, {10.00, 6.30},
                          {10.00, 4.75}, {6.50, 4.75}, {6.50, 6.40}, {6.50, 7.40}, {6.50, 6.40}, {6.50, 4.75},
                          {1.00, 4.75}};
  return r;
}

struct Apartment { sim::World world; hal::RobotDescription robot; hal::OccupancyGrid map; };

const Apartment& apartment() {
  static const Apartment a = [] {
    Apartment x;
    x.world = sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/apartment.sdf");
    x.robot = hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
    x.map = sim::occupancy_slice(sim::Scene(x.world, {}), 0.30, 0.05);
    return x;
  }();
  return a;
}

stack::Amcl make_filter(stack::AmclConfig config = {}) {
  return stack::Amcl(apartment().map, stack::planar_pose(apartment().robot.T_footprint_laser()), config);
}

hal::Pose2 compose(const hal::Pose2& a, const hal::Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, a.yaw_rad + b.yaw_rad};
}

struct Sample {
  double travel_m;  // true travel in this leg
  hal::Pose2 truth;
  stack::LocalizationEstimate estimate;
  double position_error_m() const {
    return std::hypot(estimate.T_map_base.x_m - truth.x_m, estimate.T_map_base.y_m - truth.y_m);
  }
  double yaw_error_rad() const {
    return std::abs(std::remainder(estimate.T_map_base.yaw_rad - truth.yaw_rad, 2 * M_PI));
  }
  bool localized() const {
    return estimate.converged && position_error_m() <= kMaxPositionError_m && yaw_error_rad() <= kMaxYawError_rad;
  }
};

struct Leg {
  std::vector<Sample> samples;  // one per scan
  hal::Pose2 T_odom_end;
  double update_s = 0.0, max_update_s = 0.0;  // wall time spent in filter updates
  int updates = 0;
};

// Start poses in every space, each with the route waypoint to drive to first.
struct Start { const char* name; hal::Pose2 pose; std::size_t first_waypoint; };
const Start kHallway{"hallway", {1.0, 4.75, 0.0}, 1};  // the world file's suggested start
const Start kStarts[] = {kHallway,
                         {"living room", {4.0, 2.2, -5.0 * kDeg}, 9},
                         {"kitchen door", {7.7, 2.0, 0.0}, 11},
                         {"kitchen", {9.5, 3.3, 90.0 * kDeg}, 13},
                         {"bedroom 1", {2.5, 6.3, 62.0 * kDeg}, 3},
                         {"bedroom 2", {10.0, 6.3, 115.0 * kDeg}, 16},
                         {"bathroom", {6.5, 6.4, 90.0 * kDeg}, 21},
                         {"hallway east", {10.0, 4.75, 180.0 * kDeg}, 19}};

// Drives the route on from `start` in a fresh simulator with the waypoint
// controller on ground truth and feeds the filter every scan with wheel
// odometry. The odometry continues from T_odom_start, so a robot that jumped
// between legs looks to the filter as if nothing happened.
Leg drive(stack::Amcl& amcl, const Start& start, const hal::Pose2& T_odom_start = {}, double max_travel_m = 1e9) {
  const Apartment& a = apartment();
  const Route route(apartment_route().begin() + static_cast<std::ptrdiff_t>(start.first_waypoint),
                    apartment_route().end());
  sim::SimConfig config;  // seed 1
  config.camera.enabled = false;
  sim::Simulator s(a.world, a.robot, config, start.pose);
  stack::WheelOdometry odometry({a.robot.wheel_radius_m, a.robot.track_m, a.robot.encoder_counts_per_rev});
  odometry.update(s.drive_base().ticks());
  Leg leg;
  leg.T_odom_end = T_odom_start;
  std::size_t waypoint = 0;
  while (waypoint < route.size() && s.true_distance_m() < max_travel_m && s.time() < 600.0) {
    const hal::Pose2 pose = s.true_pose();
    if ((route[waypoint] - Eigen::Vector2d(pose.x_m, pose.y_m)).norm() < 0.08) {
      ++waypoint;
      continue;
    }
    s.drive_base().command(tools::follow_waypoint(pose, route[waypoint], 0.4, 45.0 * kDeg));
    s.step();
    if (auto scan = s.laser().take_scan()) {
      leg.T_odom_end = compose(T_odom_start, odometry.update(s.drive_base().ticks()));
      const int before = amcl.filter_updates();
      const auto t0 = std::chrono::steady_clock::now();
      const stack::LocalizationEstimate e = amcl.update(leg.T_odom_end, *scan);
      if (amcl.filter_updates() > before) {
        const double dt_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        leg.update_s += dt_s;
        leg.max_update_s = std::max(leg.max_update_s, dt_s);
        ++leg.updates;
      }
      leg.samples.push_back({s.true_distance_m(), s.true_pose(), e});
    }
  }
  EXPECT_EQ(s.collisions(), 0);
  return leg;
}

// The first sample from which on the filter stays localized to the end, or
// nullopt. Requires at least `margin_m` of travel after it.
std::optional<Sample> localized_from(const Leg& leg, double margin_m) {
  std::optional<Sample> first;
  for (const Sample& s : leg.samples) {
    if (!s.localized()) first.reset();
    else if (!first) first = s;
  }
  if (first && leg.samples.back().travel_m - first->travel_m < margin_m) return std::nullopt;
  return first;
}

struct LegStats { double max_error_m = 0, max_yaw_error_rad = 0, rms_error_m = 0; int not_converged = 0; };
LegStats print_leg(const std::string& name, const Leg& leg) {
  LegStats st;
  int max_n = 0, min_n = 1 << 30;
  for (const Sample& s : leg.samples) {
    st.max_error_m = std::max(st.max_error_m, s.position_error_m());
    st.max_yaw_error_rad = std::max(st.max_yaw_error_rad, s.yaw_error_rad());
    st.rms_error_m += s.position_error_m() * s.position_error_m() / static_cast<double>(leg.samples.size());
    st.not_converged += !s.estimate.converged;
    max_n = std::max(max_n, s.estimate.particles);
    min_n = std::min(min_n, s.estimate.particles);
  }
  st.rms_error_m = std::sqrt(st.rms_error_m);
  std::printf("[%s] %.1f m, %d filter updates, %.2f ms mean / %.2f ms max, particles %d..%d, error max %.3f m / "
              "%.2f deg, RMS %.3f m\n", name.c_str(), leg.samples.back().travel_m, leg.updates,
              1e3 * leg.update_s / std::max(1, leg.updates), 1e3 * leg.max_update_s, min_n, max_n, st.max_error_m,
              st.max_yaw_error_rad / kDeg, st.rms_error_m);
  return st;
}

void initialize_known(stack::Amcl& amcl, const hal::Pose2& T_map_base) {
  amcl.initialize(T_map_base, Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, std::pow(2.0 * kDeg, 2)).asDiagonal());
}

TEST(Amcl, TracksTheApartmentRouteFromAKnownStart) {
  stack::Amcl amcl = make_filter();
  initialize_known(amcl, kHallway.pose);
  const Leg leg = drive(amcl, kHallway);
  const LegStats st = print_leg("tracking", leg);
  ASSERT_GT(leg.samples.back().travel_m, 35.0);  // the whole route
  EXPECT_LE(st.max_error_m, kMaxPositionError_m);
  EXPECT_LE(st.max_yaw_error_rad, kMaxYawError_rad);
  EXPECT_EQ(st.not_converged, 0);
}

TEST(Amcl, GlobalLocalizationConvergesWithinFiveMetresFromEverySpace) {
  for (const Start& start : kStarts) {
    stack::Amcl amcl = make_filter();
    amcl.initialize_global();
    const Leg leg = drive(amcl, start, {}, 8.0);
    print_leg(std::string("global, ") + start.name, leg);
    const std::optional<Sample> found = localized_from(leg, 2.0);
    ASSERT_TRUE(found.has_value()) << start.name << ": never localized for good";
    std::printf("[global, %s] converged after %.2f m of travel (error %.3f m / %.2f deg)\n", start.name,
                found->travel_m, found->position_error_m(), found->yaw_error_rad() / kDeg);
    EXPECT_LE(found->travel_m, 5.0) << start.name;
    // KLD-sampling: from the global maximum down to a few hundred once tight.
    EXPECT_EQ(leg.samples.front().estimate.particles > 1000, found->travel_m > 0.0) << start.name;
    EXPECT_LT(leg.samples.back().estimate.particles, 1000) << start.name;
  }
}

TEST(Amcl, RecoversFromAKidnappingWithinTenMetres) {
  for (const Start& to : {kStarts[3], kStarts[5], kStarts[6]}) {
    stack::Amcl amcl = make_filter();
    initialize_known(amcl, kHallway.pose);
    const Leg before = drive(amcl, kHallway, {}, 10.5);  // hallway, bedroom 1, into the living room
    ASSERT_TRUE(before.samples.back().localized()) << "lost before being carried to the " << to.name;
    // The robot is carried away; the filter's odometry goes on as if nothing happened.
    const Leg after = drive(amcl, to, before.T_odom_end, 12.0);
    print_leg(std::string("kidnapped to ") + to.name, after);
    EXPECT_GT(after.samples.front().position_error_m(), 3.0);
    const std::optional<Sample> found = localized_from(after, 2.0);
    ASSERT_TRUE(found.has_value()) << to.name << ": never recovered for good";
    // It noticed: converged dropped before the recovery.
    EXPECT_TRUE(std::any_of(after.samples.begin(), after.samples.end(), [&](const Sample& s) {
      return s.travel_m < found->travel_m && !s.estimate.converged;
    })) << to.name;
    std::printf("[kidnapped to %s] recovered after %.2f m of travel (error %.3f m / %.2f deg)\n", to.name,
                found->travel_m, found->position_error_m(), found->yaw_error_rad() / kDeg);
    EXPECT_LE(found->travel_m, 10.0) << to.name;
  }
}

TEST(Amcl, SameSeedGivesTheSameParticles) {
  auto run = [](std::uint64_t seed) {
    stack::AmclConfig config;
    config.seed = seed;
    stack::Amcl amcl = make_filter(config);
    amcl.initialize_global();
    drive(amcl, kHallway, {}, 1.5);
    std::vector<double> values;
    for (const stack::Particle& p : amcl.particles())
      values.insert(values.end(), {p.T_map_base.x_m, p.T_map_base.y_m, p.T_map_base.yaw_rad, p.weight});
    return values;
  };
  const std::vector<double> a = run(1);
  EXPECT_EQ(a, run(1));  // bit for bit
  EXPECT_NE(a, run(2));
}

}  // namespace
}  // namespace aimbot
