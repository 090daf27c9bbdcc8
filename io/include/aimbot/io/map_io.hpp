// ROS map_server / map_saver occupancy maps: a YAML file plus a PGM image.
//
// YAML keys (as map_server reads them): image (path, relative to the YAML's
// folder unless absolute), resolution (m/cell, within [kMinMapResolutionM,
// kMaxMapResolutionM]), origin [x_m, y_m, yaw_rad] (pose of the lower-left
// pixel's lower-left corner, |x|, |y| <= kMaxMapOriginM), negate (0/1),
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

#include <cstddef>
#include <cstdint>
#include <string>

#include "aimbot/hal/types.hpp"

namespace aimbot::io {

// What read_map accepts. 0.1 mm to 100 m per cell covers every real map
// (map_server's are 0.01 to 0.1 m); a finer one makes code that converts
// metres to cells (kernels, images) allocate without bound. 2^28 cells is a
// 16384 x 16384 image, 8 km square at 0.5 m.
inline constexpr double kMinMapResolutionM = 1e-4;
inline constexpr double kMaxMapResolutionM = 100.0;
inline constexpr double kMaxMapOriginM = 1e6;
inline constexpr std::size_t kMaxMapCells = std::size_t{1} << 28;
inline constexpr std::uintmax_t kMaxMapYamlBytes = 1 << 20;
inline constexpr std::uintmax_t kMaxMapImageBytes = std::uintmax_t{1} << 30;

// Reads a map. Accepts binary (P5) and ASCII (P2) PGM with any maxval
// (values are rescaled to 0..255 first).
// Throws InputError "FILE: KEY-or-LINE: what" for a missing or unreadable
// file, or one that is not a regular file (folder, FIFO, device: refused
// before opening, see hal/input_file.hpp), a YAML over kMaxMapYamlBytes or
// an image over kMaxMapImageBytes, a missing or invalid key (e.g.
// "resolution"), an unsupported image format, a PGM of more than
// kMaxMapCells pixels, or a malformed/truncated PGM (its size is checked
// against the bytes in the file before any pixel is allocated).
hal::OccupancyGrid read_map(const std::string& yaml_path);

// Writes yaml_path and an image with the same stem and extension .pgm beside
// it (the YAML names the image by file name only, so the pair can be moved).
// Each file is written to a temporary name in the same folder and renamed, so
// readers never see a half-written map. Thresholds written: 0.65 / 0.196.
// Throws InputError if a file cannot be written; LogicError if the grid is
// inconsistent (cells.size() != width*height, empty, or resolution <= 0).
void write_map(const hal::OccupancyGrid& grid, const std::string& yaml_path);

}  // namespace aimbot::io
