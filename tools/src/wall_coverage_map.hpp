// The scannable wall surface seen from above, for the report: each cell of
// the true grid that holds scannable samples is coloured by what became of
// them, so a reader sees where the plan's shots missed a wall (red) and where
// the shots saw it but the model does not hold it within 2 cm (orange).
// Evaluation code: it reads the truth. Frames: world, metres.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::tools {

struct WallCoverageInputs {
  const hal::OccupancyGrid* truth_grid = nullptr;  // world frame, origin yaw 0
  const std::vector<Eigen::Vector3f>* points = nullptr;  // surface samples
  std::vector<std::uint8_t> scannable, seen, covered;    // per sample, 0 / 1
};

// Writes the PNG (via eval::render_map_png: temporary file + rename).
// Throws InputError if it cannot be written; an empty grid gives a white
// canvas.
void write_wall_coverage_png(const WallCoverageInputs& in, const std::string& png_path);

}  // namespace aimbot::tools
