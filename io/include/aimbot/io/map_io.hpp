// ROS map_server / map_saver occupancy maps: a YAML file plus a PGM image.
//
// YAML keys (as map_server reads them): image (path, relative to the YAML's
// folder unless absolute), resolution (m/cell, > 0), origin [x_m, y_m, yaw_rad]
// (pose of the lower-left pixel's lower-left corner), negate (0/1),
// occupied_thresh, free_thresh (0..1, free < occupied), mode (optional:
// trinary (default) | scale | raw).
//
// Pixel -> cell (map_server): p = pixel value (255 - p if negate);
//   raw:     cell = p (as int8, so 255 -> -1)
//   occ = (255 - p) / 255;  occ > occupied_thresh -> 100,
//   occ < free_thresh -> 0, otherwise trinary -> -1 (unknown),
//   scale -> 1 + 98 * (occ - free) / (occupied - free), truncated.
// Cell -> pixel (map_saver, always trinary): 0..25 -> 254 (free),
//   65..100 -> 0 (occupied), anything else (-1, 26..64) -> 205 (unknown).
// The PGM's top row is the highest y, i.e. OccupancyGrid row height-1.
#pragma once

#include <string>

#include "aimbot/hal/types.hpp"

namespace aimbot::io {

// Reads a map. Accepts binary (P5) and ASCII (P2) PGM with any maxval
// (values are rescaled to 0..255 first).
// Throws InputError "FILE: KEY-or-LINE: what" for a missing or unreadable
// file, a missing or invalid key (e.g. "resolution"), an unsupported image
// format, or a malformed/truncated PGM.
hal::OccupancyGrid read_map(const std::string& yaml_path);

// Writes yaml_path and an image with the same stem and extension .pgm beside
// it (the YAML names the image by file name only, so the pair can be moved).
// Each file is written to a temporary name in the same folder and renamed, so
// readers never see a half-written map. Thresholds written: 0.65 / 0.196.
// Throws InputError if a file cannot be written; LogicError if the grid is
// inconsistent (cells.size() != width*height, empty, or resolution <= 0).
void write_map(const hal::OccupancyGrid& grid, const std::string& yaml_path);

}  // namespace aimbot::io
