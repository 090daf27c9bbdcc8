// Tests for the seeded BSP world generator: determinism, well-formed output,
// geometry inside the building, reachability of every room through doors,
// and furniture kept away from doors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aimbot/sim/world_generator.hpp"

namespace {

using aimbot::sim::GeneratedRect;
using aimbot::sim::GeneratedWorld;
using aimbot::sim::WorldGeneratorParams;
using aimbot::sim::generate_world;
using aimbot::sim::generate_world_sdf;

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) ++n;
  return n;
}

// Every "<tag>...</tag>" payload as a list of numbers.
std::vector<std::vector<double>> numbers_in(const std::string& text, const std::string& tag) {
  std::vector<std::vector<double>> out;
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  for (std::size_t pos = text.find(open); pos != std::string::npos; pos = text.find(open, pos + 1)) {
    const std::size_t begin = pos + open.size(), end = text.find(close, begin);
    std::istringstream in(text.substr(begin, end - begin));
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    out.push_back(v);
  }
  return out;
}

bool inside(const GeneratedRect& inner, const GeneratedRect& outer, double tol) {
  return inner.x_min_m >= outer.x_min_m - tol && inner.y_min_m >= outer.y_min_m - tol &&
         inner.x_max_m <= outer.x_max_m + tol && inner.y_max_m <= outer.y_max_m + tol;
}

bool contains(const GeneratedRect& r, double x, double y) {
  return x > r.x_min_m && x < r.x_max_m && y > r.y_min_m && y < r.y_max_m;
}

double distance_to_rect(const GeneratedRect& r, double x, double y) {
  const double dx = std::max({r.x_min_m - x, 0.0, x - r.x_max_m});
  const double dy = std::max({r.y_min_m - y, 0.0, y - r.y_max_m});
  return std::hypot(dx, dy);
}

TEST(WorldGenerator, SameSeedSameText) {
  const WorldGeneratorParams params;
  EXPECT_EQ(generate_world_sdf(params, 7), generate_world_sdf(params, 7));
  EXPECT_EQ(generate_world_sdf(params, 0), generate_world(params, 0).sdf);
}

TEST(WorldGenerator, DifferentSeedsDifferentText) {
  const WorldGeneratorParams params;
  EXPECT_NE(generate_world_sdf(params, 1), generate_world_sdf(params, 2));
  EXPECT_NE(generate_world_sdf(params, 3), generate_world_sdf(params, 4));
}

TEST(WorldGenerator, WellFormedSdf) {
  const std::string sdf = generate_world_sdf(WorldGeneratorParams{}, 11);
  EXPECT_EQ(sdf.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(sdf, "<sdf version=\"1.8\">"), 1u);
  EXPECT_EQ(count(sdf, "</sdf>"), 1u);
  EXPECT_EQ(count(sdf, "<world name="), 1u);
  EXPECT_EQ(count(sdf, "</world>"), 1u);
  for (const std::string tag : {"model", "link", "visual", "collision", "geometry", "material"}) {
    EXPECT_EQ(count(sdf, "<" + tag + " name=") + count(sdf, "<" + tag + ">"), count(sdf, "</" + tag + ">")) << tag;
  }
  EXPECT_GT(count(sdf, "<model "), 5u);
  EXPECT_EQ(count(sdf, "<model "), count(sdf, "<static>true</static>"));
  EXPECT_EQ(count(sdf, "<visual "), count(sdf, "<collision "));  // every solid both seen and felt
  EXPECT_EQ(count(sdf, "<model name=\"floor\">"), 1u);
  EXPECT_EQ(sdf.find("--", sdf.find("<!--") + 4), sdf.find("-->"));  // no "--" inside the comment
}

TEST(WorldGenerator, GeometryWithinBounds) {
  const WorldGeneratorParams p;
  const double t = p.wall_thickness_m;
  const GeneratedRect building{0.0, 0.0, p.width_m, p.depth_m};
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const GeneratedWorld g = generate_world(p, seed);
    ASSERT_GE(static_cast<int>(g.rooms.size()), p.min_rooms) << "seed " << seed;
    ASSERT_LE(static_cast<int>(g.rooms.size()), p.max_rooms) << "seed " << seed;
    for (const auto& room : g.rooms) {
      EXPECT_TRUE(inside(room.free_m, building, 1e-9)) << "seed " << seed;
      const double min_side = room.is_corridor ? 1.6 : 2.4;
      EXPECT_GE(room.free_m.x_max_m - room.free_m.x_min_m, min_side - 1e-9) << "seed " << seed;
      EXPECT_GE(room.free_m.y_max_m - room.free_m.y_min_m, min_side - 1e-9) << "seed " << seed;
    }
    for (const auto& pose : numbers_in(g.sdf, "pose")) {
      ASSERT_EQ(pose.size(), 6u);
      EXPECT_GE(pose[0], -t - 1e-9);
      EXPECT_LE(pose[0], p.width_m + t + 1e-9);
      EXPECT_GE(pose[1], -t - 1e-9);
      EXPECT_LE(pose[1], p.depth_m + t + 1e-9);
      EXPECT_GE(pose[2], -0.05 - 1e-9);
      EXPECT_LE(pose[2], p.wall_height_m / 2 + 1e-9);
    }
    for (const auto& size : numbers_in(g.sdf, "size")) {
      ASSERT_EQ(size.size(), 3u);
      for (double s : size) EXPECT_GT(s, 0.0);
      EXPECT_LE(size[0], p.width_m + 2 * t + 1e-9);
      EXPECT_LE(size[1], p.depth_m + 2 * t + 1e-9);
      EXPECT_LE(size[2], p.wall_height_m + 1e-9);
    }
  }
}

TEST(WorldGenerator, EveryRoomReachableThroughDoors) {
  const WorldGeneratorParams p;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const GeneratedWorld g = generate_world(p, seed);
    const std::size_t n = g.rooms.size();
    std::vector<std::vector<std::size_t>> adjacent(n);
    const double step = p.wall_thickness_m / 2 + 0.1;  // from the door centre into each side
    for (const auto& d : g.doors) {
      const double ax = d.wall_along_x ? 0.0 : step, ay = d.wall_along_x ? step : 0.0;
      std::size_t a = n, b = n;
      for (std::size_t i = 0; i < n; ++i) {
        if (contains(g.rooms[i].free_m, d.x_m - ax, d.y_m - ay)) a = i;
        if (contains(g.rooms[i].free_m, d.x_m + ax, d.y_m + ay)) b = i;
      }
      ASSERT_LT(a, n) << "door leads nowhere, seed " << seed;
      ASSERT_LT(b, n) << "door leads nowhere, seed " << seed;
      adjacent[a].push_back(b);
      adjacent[b].push_back(a);
    }
    std::vector<bool> seen(n, false);
    std::queue<std::size_t> todo;
    todo.push(0);
    seen[0] = true;
    while (!todo.empty()) {
      const std::size_t i = todo.front();
      todo.pop();
      for (std::size_t j : adjacent[i]) {
        if (!seen[j]) seen[j] = true, todo.push(j);
      }
    }
    for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(seen[i]) << "room " << i << " unreachable, seed " << seed;
  }
}

// Footprints of every solid in the SDF except the floor. Generated models are
// axis-aligned with one geometry each, so pose x/y plus box size (or cylinder
// radius, taken as a square) is the footprint.
std::vector<GeneratedRect> solids_in(const std::string& sdf) {
  std::vector<GeneratedRect> out;
  const std::string open = "<model name=\"";
  for (std::size_t pos = sdf.find(open); pos != std::string::npos; pos = sdf.find(open, pos + 1)) {
    const std::string model = sdf.substr(pos, sdf.find("</model>", pos) - pos);
    if (model.rfind(open + "floor\"", 0) == 0) continue;
    const std::vector<double> pose = numbers_in(model, "pose").at(0);
    double hx = 0.0, hy = 0.0;
    if (model.find("<box>") != std::string::npos) {
      const std::vector<double> size = numbers_in(model, "size").at(0);
      hx = size[0] / 2, hy = size[1] / 2;
    } else {
      hx = hy = numbers_in(model, "radius").at(0).at(0);
    }
    out.push_back({pose[0] - hx, pose[1] - hy, pose[0] + hx, pose[1] + hy});
  }
  return out;
}

TEST(WorldGenerator, DoorwaysArePassable) {
  // A robot centre walking straight through each opening, 0.8 m either side,
  // keeps door_width/2 - 0.01 m from every wall and piece of furniture.
  const WorldGeneratorParams p;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const GeneratedWorld g = generate_world(p, seed);
    const std::vector<GeneratedRect> solids = solids_in(g.sdf);
    ASSERT_GT(solids.size(), 4u);
    for (const auto& d : g.doors) {
      for (double u = -0.8; u <= 0.8; u += 0.02) {
        const double x = d.x_m + (d.wall_along_x ? 0.0 : u), y = d.y_m + (d.wall_along_x ? u : 0.0);
        for (const auto& r : solids) {
          ASSERT_GE(distance_to_rect(r, x, y), p.door_width_m / 2 - 0.01)
              << "seed " << seed << " at " << x << ", " << y;
        }
      }
    }
  }
}

TEST(WorldGenerator, FurnitureInRoomsAwayFromDoorsAndStartIsClear) {
  const WorldGeneratorParams p;
  std::size_t pieces = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const GeneratedWorld g = generate_world(p, seed);
    pieces += g.furniture_m.size();
    for (const auto& f : g.furniture_m) {
      bool in_room = false;
      for (const auto& room : g.rooms) in_room = in_room || (!room.is_corridor && inside(f, room.free_m, 1e-9));
      EXPECT_TRUE(in_room) << "seed " << seed;
      for (const auto& d : g.doors) EXPECT_GE(distance_to_rect(f, d.x_m, d.y_m), 0.8) << "seed " << seed;
      EXPECT_GE(distance_to_rect(f, g.start_x_m, g.start_y_m), 0.6) << "seed " << seed;
    }
    bool start_in_room = false;
    for (const auto& room : g.rooms) {
      start_in_room = start_in_room || (!room.is_corridor && contains(room.free_m, g.start_x_m, g.start_y_m));
    }
    EXPECT_TRUE(start_in_room) << "seed " << seed;
  }
  EXPECT_GT(pieces, 40u);  // furniture is actually placed
}

TEST(WorldGenerator, CustomParamsAreHonoured) {
  WorldGeneratorParams p;
  p.width_m = 20.0;
  p.depth_m = 8.0;
  p.min_rooms = 5;
  p.max_rooms = 7;
  p.furniture_per_room = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const GeneratedWorld g = generate_world(p, seed);
    EXPECT_GE(g.rooms.size(), 5u);
    EXPECT_LE(g.rooms.size(), 7u);
    EXPECT_TRUE(g.furniture_m.empty());
    EXPECT_NE(g.sdf.find("<size>20.300 8.300 0.100</size>"), std::string::npos);  // floor
  }
}

TEST(WorldGenerator, SmallFootprintGivesFewerRoomsNotAnError) {
  WorldGeneratorParams p;
  p.width_m = 4.0;
  p.depth_m = 3.5;
  p.min_rooms = 3;
  p.max_rooms = 6;
  const GeneratedWorld g = generate_world(p, 5);
  EXPECT_EQ(g.rooms.size(), 1u);
  EXPECT_TRUE(g.doors.empty());
}

TEST(WorldGenerator, InvalidParamsThrow) {
  WorldGeneratorParams p;
  p.min_rooms = 4;
  p.max_rooms = 3;
  EXPECT_THROW(generate_world_sdf(p, 0), std::invalid_argument);
  p = WorldGeneratorParams{};
  p.width_m = 1.0;
  EXPECT_THROW(generate_world_sdf(p, 0), std::invalid_argument);
  p = WorldGeneratorParams{};
  p.door_width_m = std::nan("");
  EXPECT_THROW(generate_world_sdf(p, 0), std::invalid_argument);
  p = WorldGeneratorParams{};
  p.furniture_per_room = -1;
  EXPECT_THROW(generate_world_sdf(p, 0), std::invalid_argument);
}

}  // namespace
