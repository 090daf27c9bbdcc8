// Seeded random indoor worlds: a rectangular single-storey building split into
// rooms by recursive binary space partitioning (BSP), written as an SDF 1.8
// world in exactly the subset load_world() accepts (see world.hpp): static
// models, one link each, box/cylinder geometry, <diffuse> colours, no textures.
//
// Layout contract (all lengths in metres, world frame, z up):
//   * Floor: a box whose top face is at z = 0. No ceiling.
//   * Outer walls: inner faces at x = 0, x = width_m, y = 0, y = depth_m, so the
//     building's lower-left inner corner is the origin. The outer shell is closed.
//   * Optional corridor (about half the seeds when max_rooms >= 3 and the
//     building is deep enough): a 1.6-2.2 m wide strip along the longer axis,
//     with a door into every room that borders it. It counts as one room.
//   * Every BSP split wall gets one door opening of door_width_m (full wall
//     height, no leaf), placed >= 0.3 m from any wall that meets it, so every
//     room is reachable from every other.
//   * Every room's free side is >= max(2.4, door_width_m + 1.2) m.
//   * Furniture (boxes and cylinders, 0.35-0.55 m deep) stands against room
//     walls, never in the corridor, never within 1.0 m (perpendicular) or
//     door_width_m/2 + 0.35 m (along the wall) of a door opening. A room's
//     centre is therefore >= 0.6 m from every obstacle.
//   * Room count is uniform in [min_rooms, max_rooms], reduced only when the
//     footprint cannot hold that many rooms of the minimum side.
//
// Determinism: the same params and seed give byte-identical text on every
// platform. Randomness is std::mt19937_64 (fully specified by the standard)
// mapped to reals with explicit arithmetic; numbers are printed with integer
// arithmetic (3 decimals), independent of the C/C++ locale.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aimbot::sim {

struct WorldGeneratorParams {
  double width_m = 14.0;  // inner size along x, in [3, 200]
  double depth_m = 10.0;  // inner size along y, in [3, 200]
  int min_rooms = 3;      // 1 <= min_rooms <= max_rooms <= 64
  int max_rooms = 6;
  double wall_height_m = 2.5;      // in (0, 10]
  double wall_thickness_m = 0.15;  // in [0.02, 0.5]
  double door_width_m = 0.9;       // in [0.6, 2.5]
  int furniture_per_room = 3;      // attempted pieces per room, in [0, 20]
};

// Axis-aligned rectangle in the floor plane.
struct GeneratedRect {
  double x_min_m = 0.0;
  double y_min_m = 0.0;
  double x_max_m = 0.0;
  double y_max_m = 0.0;
};

struct GeneratedRoom {
  GeneratedRect free_m;  // inner wall faces of the room
  bool is_corridor = false;
};

struct GeneratedDoor {
  double x_m = 0.0;  // centre of the opening, on the wall's centre line
  double y_m = 0.0;
  bool wall_along_x = true;  // the cut wall runs along x (robot passes along y)
};

struct GeneratedWorld {
  std::string sdf;                          // the complete SDF document
  std::vector<GeneratedRoom> rooms;         // BSP leaves, corridor included
  std::vector<GeneratedDoor> doors;         // every opening
  std::vector<GeneratedRect> furniture_m;   // footprint (bounding box) of each piece
  double start_x_m = 0.0;                   // centre of the largest non-corridor room
  double start_y_m = 0.0;
  double start_yaw_rad = 0.0;
};

// Builds the world and its layout description. Throws std::invalid_argument
// when a parameter is outside the ranges documented above.
GeneratedWorld generate_world(const WorldGeneratorParams& params, std::uint64_t seed);

// Deterministic: the same params and seed give the same text.
// Equivalent to generate_world(params, seed).sdf.
std::string generate_world_sdf(const WorldGeneratorParams& params, std::uint64_t seed);

}  // namespace aimbot::sim
