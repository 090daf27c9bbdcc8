// Map rendering and the HTML report (see report.hpp).
#include "aimbot/eval/report.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/png.hpp"

namespace aimbot::eval {
namespace {


// Without a map, draw on a white canvas that frames all trajectories.
hal::OccupancyGrid canvas_for(const std::vector<TrajectoryLayer>& layers) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& l : layers)
    for (const auto& p : l.poses) {
      x0 = std::min(x0, p.T.translation().x());
      x1 = std::max(x1, p.T.translation().x());
      y0 = std::min(y0, p.T.translation().y());
      y1 = std::max(y1, p.T.translation().y());
    }
  if (!(x0 <= x1)) x0 = y0 = -5.0, x1 = y1 = 5.0;
  const double margin = std::max(0.1, 0.1 * std::max(x1 - x0, y1 - y0));
  hal::OccupancyGrid g;
  g.resolution_m = std::max(x1 - x0 + 2 * margin, y1 - y0 + 2 * margin) / 600.0;
  g.origin = {x0 - margin, y0 - margin, 0.0};
  g.width = std::max(1, static_cast<int>(std::ceil((x1 - x0 + 2 * margin) / g.resolution_m)));
  g.height = std::max(1, static_cast<int>(std::ceil((y1 - y0 + 2 * margin) / g.resolution_m)));
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  return g;
}

// Map-frame metres -> image pixels (sub-pixel, y flipped: image rows grow down).
struct Projection {
  hal::Pose2 origin;
  double px_per_m = 1.0;
  int image_height = 0;
  cv::Point2d operator()(const Eigen::Vector3d& p) const {
    const double dx = p.x() - origin.x_m, dy = p.y() - origin.y_m;
    const double c = std::cos(origin.yaw_rad), s = std::sin(origin.yaw_rad);
    const double gx = c * dx + s * dy, gy = -s * dx + c * dy;  // into the grid frame
    return {gx * px_per_m, image_height - gy * px_per_m};
  }
};

constexpr int kShift = 4;  // OpenCV fixed-point bits for sub-pixel drawing
cv::Point fixed(cv::Point2d p) { return {cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift))}; }
cv::Scalar bgr(const std::array<std::uint8_t, 3>& rgb) { return {double(rgb[2]), double(rgb[1]), double(rgb[0])}; }

void draw_start(cv::Mat& img, cv::Point2d p, int r, const cv::Scalar& color, int thick) {
  cv::circle(img, fixed(p), r << kShift, color, thick, cv::LINE_AA, kShift);
}
void draw_end(cv::Mat& img, cv::Point2d p, int r, const cv::Scalar& color) {
  cv::rectangle(img, fixed(p - cv::Point2d(r, r)), fixed(p + cv::Point2d(r, r)), color, cv::FILLED, cv::LINE_AA, kShift);
}

// Largest 1-2-5 length whose bar is at most a quarter of the width, preferring 1 m.
double scale_bar_m(double px_per_m, int width_px) {
  if (px_per_m >= 40.0 && px_per_m <= width_px / 4.0) return 1.0;
  double best = 0.001;
  for (double decade = 0.001; decade <= 1e5; decade *= 10)
    for (double f : {1.0, 2.0, 5.0})
      if (f * decade * px_per_m <= width_px / 4.0) best = f * decade;
  return best;
}

std::string format_length(double m) {
  char buf[32];
  if (m >= 1.0) std::snprintf(buf, sizeof buf, "%g m", m);
  else std::snprintf(buf, sizeof buf, "%g cm", m * 100.0);
  return buf;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string format_value(double v) {
  if (std::isnan(v)) return "<span class=\"missing\">NaN</span>";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

void render_map_png(const hal::OccupancyGrid& grid_in, const std::vector<TrajectoryLayer>& layers,
                    const std::string& png_path, int max_side_px, const std::vector<std::array<std::uint8_t, 3>>* cell_rgb) {
  AIMBOT_CHECK(max_side_px >= 64, "max_side_px must be >= 64");
  const bool empty = grid_in.width <= 0 || grid_in.height <= 0;
  const hal::OccupancyGrid grid = empty ? canvas_for(layers) : grid_in;
  AIMBOT_CHECK(grid.cells.size() == static_cast<std::size_t>(grid.width) * grid.height, "cells.size() != width*height");

  const bool coloured = cell_rgb && !empty;
  AIMBOT_CHECK(!coloured || cell_rgb->size() == grid.cells.size(), "cell_rgb.size() != width*height");
  // Cells -> grey (or the given colours), flipping rows so the highest y is
  // the top image row.
  cv::Mat cells(grid.height, grid.width, CV_8UC3);
  for (int row = 0; row < grid.height; ++row)
    for (int col = 0; col < grid.width; ++col) {
      const int v = grid.at(col, row);
      const auto grey = static_cast<std::uint8_t>(v < 0 ? 205 : 255 - std::min(v, 100) * 255 / 100);
      const std::array<std::uint8_t, 3> rgb =
          coloured ? (*cell_rgb)[static_cast<std::size_t>(row) * grid.width + col] : std::array<std::uint8_t, 3>{grey, grey, grey};
      cells.at<cv::Vec3b>(grid.height - 1 - row, col) = cv::Vec3b(rgb[2], rgb[1], rgb[0]);
    }
  const double px_per_cell = static_cast<double>(max_side_px) / std::max(grid.width, grid.height);
  const cv::Size size(std::max(1, cvRound(grid.width * px_per_cell)), std::max(1, cvRound(grid.height * px_per_cell)));
  cv::Mat img;
  // Nearest keeps cells crisp when enlarging; area averaging keeps thin walls when shrinking.
  cv::resize(cells, img, size, 0, 0, px_per_cell >= 1.0 ? cv::INTER_NEAREST : cv::INTER_AREA);

  const Projection proj{grid.origin, px_per_cell / grid.resolution_m, size.height};
  const double font = std::clamp(size.width / 1600.0, 0.45, 1.2);
  const int thick = std::max(2, cvRound(size.width / 500.0));
  const int marker = 3 * thick + 2;

  for (const TrajectoryLayer& l : layers) {
    if (l.poses.empty()) continue;  // a legend entry only
    std::vector<cv::Point> pts;
    pts.reserve(l.poses.size());
    for (const auto& p : l.poses) pts.push_back(fixed(proj(p.T.translation())));
    const cv::Scalar color = bgr(l.rgb);
    cv::polylines(img, pts, false, color, thick, cv::LINE_AA, kShift);
    draw_start(img, proj(l.poses.front().T.translation()), marker, color, thick);
    draw_end(img, proj(l.poses.back().T.translation()), marker - 1, color);
  }

  // Legend: one row per layer plus a row explaining the markers.
  const int row_h = cvRound(28 * font / 0.6);
  const int pad = row_h / 3, swatch = 2 * row_h;
  int text_w = cv::getTextSize("start   end", cv::FONT_HERSHEY_SIMPLEX, font, 1, nullptr).width + swatch;
  for (const auto& l : layers)
    text_w = std::max(text_w, cv::getTextSize(l.label, cv::FONT_HERSHEY_SIMPLEX, font, 1, nullptr).width);
  const cv::Rect box(pad, pad, swatch + text_w + 3 * pad, static_cast<int>(layers.size() + 1) * row_h + pad);
  {
    cv::Mat roi = img(box & cv::Rect(0, 0, img.cols, img.rows));
    cv::Mat white(roi.size(), roi.type(), cv::Scalar(255, 255, 255));
    cv::addWeighted(roi, 0.2, white, 0.8, 0.0, roi);  // translucent so the map stays visible
    cv::rectangle(img, box, cv::Scalar(60, 60, 60), 1);
  }
  auto text = [&](const std::string& s, cv::Point at) {
    cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  };
  int y = box.y + row_h;
  for (const auto& l : layers) {
    const int mid = y - row_h / 3;
    cv::line(img, {box.x + pad, mid}, {box.x + pad + swatch, mid}, bgr(l.rgb), thick, cv::LINE_AA);
    text(l.label, {box.x + 2 * pad + swatch, y});
    y += row_h;
  }
  const cv::Scalar dark(40, 40, 40);
  draw_start(img, cv::Point2d(box.x + pad + marker, y - row_h / 3.0), marker, dark, thick);
  text("start", {box.x + 2 * pad + 2 * marker, y});
  const int end_x = box.x + 3 * pad + 2 * marker +
                    cv::getTextSize("start", cv::FONT_HERSHEY_SIMPLEX, font, 1, nullptr).width + marker;
  draw_end(img, cv::Point2d(end_x, y - row_h / 3.0), marker - 1, dark);
  text("end", {end_x + marker + pad, y});

  // Scale bar (bottom left) and axis arrows (bottom right), on white plates.
  const double bar_m = scale_bar_m(proj.px_per_m, size.width);
  const int bar_px = std::max(1, cvRound(bar_m * proj.px_per_m));
  const int base = size.height - 2 * pad;
  const cv::Rect plate(pad, base - row_h - pad, bar_px + 2 * pad, row_h + 2 * pad);
  cv::rectangle(img, plate & cv::Rect(0, 0, img.cols, img.rows), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, {2 * pad, base - thick}, {2 * pad + bar_px, base}, cv::Scalar(0, 0, 0), cv::FILLED);
  text(format_length(bar_m), {2 * pad, base - thick - pad});
  const int len = 2 * row_h;
  const cv::Point o(size.width - len - 2 * pad - row_h, base);
  cv::rectangle(img, cv::Rect(o.x - pad, o.y - len - 2 * pad, len + row_h + 2 * pad, len + 3 * pad) &
                         cv::Rect(0, 0, img.cols, img.rows),
                cv::Scalar(255, 255, 255), cv::FILLED);
  cv::arrowedLine(img, o, o + cv::Point(len, 0), cv::Scalar(0, 0, 200), thick, cv::LINE_AA, 0, 0.25);
  cv::arrowedLine(img, o, o - cv::Point(0, len), cv::Scalar(0, 160, 0), thick, cv::LINE_AA, 0, 0.25);
  text("x", o + cv::Point(len + pad / 2, row_h / 4));
  text("y", o + cv::Point(pad, -len + row_h / 4));

  io::write_file_atomic(png_path, io::encode_png(io::PngPixels{img.cols, img.rows, img.channels(), img.depth() == CV_16U ? 16 : 8, img.channels() >= 3, img.data, img.step}));
}

namespace {

std::optional<std::string> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = static_cast<unsigned char>(bytes[i]);
    const std::uint32_t b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0u;
    const std::uint32_t b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0u;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

}  // namespace

void write_report_html(const std::string& html_path, const MetricsReport& report,
                       const std::vector<std::string>& png_files_relative, const std::string& title) {
  const bool ok = report.passed();
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + html_escape(title) +
       "</title>\n<style>\n"
       "body{font-family:system-ui,sans-serif;max-width:1280px;margin:2em auto;padding:0 1em;color:#222}\n"
       "h1{margin-bottom:.2em} .sub{color:#666;margin-top:0}\n"
       ".banner{padding:.6em 1em;border-radius:6px;font-weight:bold;font-size:1.2em;color:#fff}\n"
       ".ok{background:#2e7d32} .bad{background:#c62828}\n"
       "table{border-collapse:collapse;margin:1em 0;min-width:50%}\n"
       "th,td{border:1px solid #ccc;padding:.35em .8em;text-align:left}\n"
       "th{background:#f0f0f0} td.num{text-align:right;font-family:monospace}\n"
       "td.pass{color:#2e7d32;font-weight:bold} td.fail{color:#c62828;font-weight:bold}\n"
       ".missing{color:#c62828;font-style:italic}\n"
       "figure{margin:1em 0} img{max-width:100%;border:1px solid #ccc}\n"
       "</style></head><body>\n";
  h += "<h1>" + html_escape(title) + "</h1>\n<p class=\"sub\">scenario: " + html_escape(report.scenario) + "</p>\n";
  h += std::string("<div class=\"banner ") + (ok ? "ok\">PASSED" : "bad\">FAILED") + "</div>\n";

  h += "<h2>Criteria</h2>\n";
  if (report.criteria.empty()) {
    h += "<p>No criteria.</p>\n";
  } else {
    h += "<table><tr><th>metric</th><th>criterion</th><th>value</th><th>result</th></tr>\n";
    for (const Criterion& c : report.criteria) {
      h += "<tr><td>" + html_escape(c.metric) + "</td><td class=\"num\">" + html_escape(c.op) + " " +
           format_value(c.threshold) + "</td><td class=\"num\">" +
           (report.get(c.metric) ? format_value(c.value) : "<span class=\"missing\">missing</span>") + "</td>" +
           (c.passed ? "<td class=\"pass\">pass</td>" : "<td class=\"fail\">FAIL</td>") + "</tr>\n";
    }
    h += "</table>\n";
  }

  // The images first (what a person opens the report for), embedded so the
  // page is one file that opens from anywhere.
  if (!png_files_relative.empty()) h += "<h2>Images</h2>\n";
  const std::string dir = std::filesystem::path(html_path).parent_path().string();
  for (const std::string& png : png_files_relative) {
    const std::optional<std::string> bytes = read_bytes((dir.empty() ? "" : dir + "/") + png);
    h += "<figure>" +
         (bytes ? "<img src=\"data:image/png;base64," + base64(*bytes) + "\" alt=\"" + html_escape(png) + "\">"
                : "<p class=\"missing\">" + html_escape(png) + ": not written</p>") +
         "<figcaption>" + html_escape(png) + "</figcaption></figure>\n";
  }
  // For browser tests: the title says how many images the browser decoded.
  h += "<script>addEventListener('load',()=>{const i=[...document.images];"
       "document.title+=' | images decoded: '+i.filter(x=>x.complete&&x.naturalWidth>0).length+'/'+i.length;});</script>\n";

  h += "<h2>Metrics</h2>\n<table><tr><th>metric</th><th>value</th></tr>\n";
  for (const auto& [name, value] : report.metrics)
    h += "<tr><td>" + html_escape(name) + "</td><td class=\"num\">" + format_value(value) + "</td></tr>\n";
  h += "</table>\n";

  h += "</body></html>\n";
  io::write_file_atomic(html_path, h);
}

}  // namespace aimbot::eval
