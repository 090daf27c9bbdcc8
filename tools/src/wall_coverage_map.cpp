#include "wall_coverage_map.hpp"

#include <array>
#include <cmath>

#include "aimbot/eval/report.hpp"

namespace aimbot::tools {
namespace {

constexpr std::array<std::uint8_t, 3> kCovered{40, 160, 60}, kUnseen{220, 30, 30}, kNotFused{240, 150, 0};

// Background as the true map: walls dark grey, free white, unknown light.
std::array<std::uint8_t, 3> background(std::int8_t v) {
  if (v < 0) return {215, 215, 215};
  if (v >= 50) return {110, 110, 110};
  return {255, 255, 255};
}

}  // namespace

void write_wall_coverage_png(const WallCoverageInputs& in, const std::string& png_path) {
  const hal::OccupancyGrid& g = *in.truth_grid;
  const std::size_t cells = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  // Per cell: samples scannable, covered, and seen by a shot but not covered.
  std::vector<std::array<int, 3>> count(cells, {0, 0, 0});
  for (std::size_t i = 0; i < in.points->size() && i < in.scannable.size(); ++i) {
    if (!in.scannable[i]) continue;
    const Eigen::Vector3f& p = (*in.points)[i];
    const long col = std::lround(std::floor((p.x() - g.origin.x_m) / g.resolution_m));
    const long row = std::lround(std::floor((p.y() - g.origin.y_m) / g.resolution_m));
    if (col < 0 || row < 0 || col >= g.width || row >= g.height) continue;
    std::array<int, 3>& c = count[static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(col)];
    ++c[0];
    if (in.covered[i]) ++c[1];
    else if (in.seen[i]) ++c[2];
  }
  std::vector<std::array<std::uint8_t, 3>> rgb(cells);
  for (std::size_t k = 0; k < cells; ++k) {
    const std::array<int, 3>& c = count[k];
    if (c[0] == 0) rgb[k] = background(g.cells[k]);
    // A cell is covered when nine in ten of its samples are; else it shows
    // the larger of the two misses.
    else if (10 * c[1] >= 9 * c[0]) rgb[k] = kCovered;
    else rgb[k] = (c[0] - c[1] - c[2] >= c[2]) ? kUnseen : kNotFused;
  }
  eval::render_map_png(g,
                       {{"scannable wall in the model (2 cm)", {}, kCovered},
                        {"scannable wall no shot saw (the plan's miss)", {}, kUnseen},
                        {"seen by a shot, not in the model (the fusion's miss)", {}, kNotFused}},
                       png_path, 1200, &rgb);
}

}  // namespace aimbot::tools
