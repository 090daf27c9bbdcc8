// Human-readable run reports: a map image with trajectories, and an HTML page.
// No OpenCV types here: rendering is an implementation detail of report.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

// One trajectory to draw, in the grid's map frame (only x, y are used).
struct TrajectoryLayer {
  std::string label;
  std::vector<hal::StampedPose> poses;
  std::array<std::uint8_t, 3> rgb{0, 0, 0};
};

// Draws the grid (free white, occupied black, unknown grey, in-between
// shades of grey), y axis up (grid row height-1 at the top), scaled so the
// longer side is max_side_px pixels. Each layer becomes an anti-aliased
// polyline with a hollow circle at its first pose and a filled square at its
// last; a legend (top left), a scale bar (1 m, or the nearest 1-2-5 length
// that is readable) and x/y axis arrows are added. An empty grid (width or
// height 0) is replaced by a white canvas around the trajectories.
// Writes a PNG via temporary file + rename; throws InputError if it cannot.
// `cell_rgb` (row-major like grid.cells), when given, colours the cells
// instead of the grey shades (map comparisons); a layer without poses is a
// legend entry only (what a colour means).
void render_map_png(const hal::OccupancyGrid& grid, const std::vector<TrajectoryLayer>& layers,
                    const std::string& png_path, int max_side_px = 1200,
                    const std::vector<std::array<std::uint8_t, 3>>* cell_rgb = nullptr);

// Writes a self-contained HTML page (inline CSS, images embedded as data
// URIs; one line of script appends "| images decoded: N/M" to the title once
// loaded, for browser tests): title, overall PASS/FAIL banner, criteria table
// (pass green, fail red), the images (paths relative to html_path's folder;
// one not written is shown as such), then the metrics in insertion order.
// Text is HTML-escaped. Throws InputError if the file cannot be written.
void write_report_html(const std::string& html_path, const MetricsReport& report,
                       const std::vector<std::string>& png_files_relative, const std::string& title);

}  // namespace aimbot::eval
