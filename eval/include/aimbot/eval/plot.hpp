// PNG line plots and bar charts for the HTML run report. No OpenCV types
// here: drawing is an implementation detail of plot.cpp.
//
// Contract shared by both writers:
//  - Values and axis labels are in the caller's units; nothing is converted.
//    Put the unit in the label, e.g. "error [m]".
//  - The image is width_px x height_px (white background): title at the top,
//    y_label above the y axis, axes with "nice" 1-2-5 tick values.
//  - y_limit (e.g. a criterion's threshold) is drawn as a horizontal dashed
//    line in kPlotLimitRgb, labelled y_limit_label (else its value) at its
//    right end; the y range always includes it. A non-finite y_limit is ignored.
//  - Written as PNG via PATH.tmp + rename, so a reader never sees half a file.
//    Throws aimbot::InputError naming png_path if it cannot be written.
//  - Caller bugs throw std::invalid_argument before anything is written:
//    mismatched lengths (x vs y, labels vs values), width_px < 200 or
//    height_px < 120.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aimbot::eval {

inline constexpr std::array<std::uint8_t, 3> kPlotLimitRgb{230, 120, 0};  // the dashed y_limit line
inline constexpr std::array<std::uint8_t, 3> kPlotBadRgb{210, 30, 30};    // bars below the limit

struct PlotSeries {
  std::string label;                      // legend entry; empty: not in the legend
  std::vector<double> x, y;               // same length; non-finite points are skipped (a gap in the line)
  std::array<std::uint8_t, 3> rgb{0, 0, 0};
};

struct LinePlot {
  std::string title, x_label, y_label;    // e.g. "pose error over time", "simulated time [s]", "error [m]"
  std::vector<PlotSeries> series;
  std::optional<double> y_limit;          // a horizontal dashed line (a criterion's threshold), labelled
  std::string y_limit_label;
  bool y_from_zero = true;                // y axis starts at 0 (or lower, for negative data), else at the data minimum
};

// Each series is an anti-aliased polyline through its points in order, broken
// at non-finite points (x or y); an isolated finite point is drawn as a dot.
// The x axis spans the finite data; the legend (series with a label) is at
// the top right. When no series has a finite point (including no series at
// all) the image shows the title and the text "no data" and is still a valid
// PNG of the requested size.
void write_line_plot_png(const LinePlot& plot, const std::string& png_path, int width_px = 900,
                         int height_px = 360);

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> labels;        // one bar per label (x axis; if crowded, shortened to "..end")
  std::vector<double> values;             // same length; non-finite bars are drawn as "n/a"
  std::optional<double> y_limit;          // as in LinePlot
  std::string y_limit_label;
  std::array<std::uint8_t, 3> rgb{40, 90, 200};
  bool below_limit_is_bad = false;        // bars below y_limit in kPlotBadRgb instead (e.g. coverage under its goal)
};

// Bars rise from 0 (the y axis includes 0), in label order, each with its
// value printed above it when it fits. No labels at all gives the "no data"
// image, as for line plots.
void write_bar_chart_png(const BarChart& chart, const std::string& png_path, int width_px = 900,
                         int height_px = 360);

}  // namespace aimbot::eval
