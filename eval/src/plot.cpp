// PNG line plots and bar charts for the run report (see plot.hpp), drawn with
// OpenCV in the style of report.cpp's map image.
#include "aimbot/eval/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/png.hpp"

namespace aimbot::eval {
namespace {

using Rgb = std::array<std::uint8_t, 3>;
constexpr int kShift = 4;  // OpenCV fixed-point bits for sub-pixel drawing
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kSmall = 0.42, kTitle = 0.6;  // font scales: ticks and labels, title
const cv::Scalar kInk(40, 40, 40), kGrid(228, 228, 228), kWhite(255, 255, 255);

cv::Scalar bgr(const Rgb& rgb) { return {double(rgb[2]), double(rgb[1]), double(rgb[0])}; }
cv::Point fixed(cv::Point2d p) { return {cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift))}; }
int text_width(const std::string& s, double scale) { return cv::getTextSize(s, kFont, scale, 1, nullptr).width; }

// Text with its baseline at `at`; align 0 = left, 0.5 = centred, 1 = right.
void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour, double align = 0) {
  at.x -= cvRound(align * text_width(s, scale));
  cv::putText(img, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// "%.4g", or with decimals >= 0 that many fixed decimals.
std::string format_number(double v, int decimals = -1) {
  char buf[32];
  if (decimals < 0) std::snprintf(buf, sizeof buf, "%.4g", v);
  else std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A tick value with as many decimals as the step needs.
std::string format_tick(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;  // no "-0"
  if (std::abs(v) >= 1e5 || step < 1e-4) return format_number(v);
  return format_number(v, std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9))));
}

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return !(lo <= hi); }
};

// A value range with ticks at the multiples of a 1-2-5 step inside it.
struct Axis { double lo = 0.0, hi = 1.0, step = 0.2; };

double nice_step(double range, int max_ticks) {
  const double raw = range / std::max(1, max_ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * mag;
}

// snap (y axes): a little headroom, then lo/hi widened to whole steps.
// Otherwise (x axes) the axis spans exactly lo..hi.
Axis make_axis(double lo, double hi, int max_ticks, bool snap) {
  if (!(hi > lo)) {  // one value: widen around it (from 0 if it is 0)
    const double pad = lo == 0.0 ? 1.0 : 0.5 * std::abs(lo);
    if (lo != 0.0) lo -= pad;
    hi += pad;
  }
  if (snap) hi += 0.01 * (hi - lo);  // data on a tick get the next one
  const double step = nice_step(hi - lo, max_ticks);
  if (snap) lo = std::floor(lo / step + 1e-9) * step, hi = std::ceil(hi / step - 1e-9) * step;
  return {lo, hi, step};
}

std::vector<double> ticks(const Axis& a) {
  std::vector<double> t;
  for (double k = std::ceil(a.lo / a.step - 1e-9); k * a.step <= a.hi + 1e-9 * a.step; k += 1.0)
    t.push_back(k * a.step);
  return t;
}

// The plot area in pixels and the value ranges it shows.
struct Frame {
  cv::Rect area;
  Axis x, y;
  double px(double v) const { return area.x + (v - x.lo) / (x.hi - x.lo) * area.width; }
  double py(double v) const { return area.y + area.height - (v - y.lo) / (y.hi - y.lo) * area.height; }
};

void check_size(int w, int h) {
  if (w < 200 || h < 120)
    throw std::invalid_argument("plot size must be at least 200 x 120 px, got " + std::to_string(w) + " x " +
                                std::to_string(h));
}

// White canvas with the title (top centre) and the y label (top left).
cv::Mat canvas(int w, int h, const std::string& title, const std::string& y_label) {
  cv::Mat img(h, w, CV_8UC3, kWhite);
  text(img, title, {w / 2, 22}, kTitle, kInk, 0.5);
  text(img, y_label, {8, 42}, kSmall, kInk);
  return img;
}

// The y axis for these values, and the plot area: the y tick labels fit left
// of it, the x labels below it.
Frame frame_for(const cv::Mat& img, const Range& y) {
  Frame f;
  f.y = make_axis(y.lo, y.hi, 6, true);
  int left = 40;
  for (double v : ticks(f.y)) left = std::max(left, text_width(format_tick(v, f.y.step), kSmall) + 14);
  f.area = {left, 50, img.cols - left - 24, img.rows - 50 - 46};
  return f;
}

void draw_y_axis(cv::Mat& img, const Frame& f) {
  for (double v : ticks(f.y)) {
    const int row = cvRound(f.py(v));
    cv::line(img, {f.area.x, row}, {f.area.br().x, row}, kGrid, 1);
    text(img, format_tick(v, f.y.step), {f.area.x - 6, row + 4}, kSmall, kInk, 1.0);
  }
  cv::rectangle(img, f.area, kInk, 1);
}

void draw_x_axis(cv::Mat& img, const Frame& f, const std::string& label) {
  const int bottom = f.area.br().y;
  for (double v : ticks(f.x)) {
    const int col = cvRound(f.px(v));
    cv::line(img, {col, bottom}, {col, bottom + 4}, kInk, 1);
    text(img, format_tick(v, f.x.step), {col, bottom + 18}, kSmall, kInk, 0.5);
  }
  text(img, label, {f.area.x + f.area.width / 2, img.rows - 8}, kSmall, kInk, 0.5);
}

// Dashed horizontal line across the area, its label above the right end.
void draw_limit(cv::Mat& img, const Frame& f, double value, const std::string& label) {
  const int row = cvRound(f.py(value)), right = f.area.br().x;
  const cv::Scalar c = bgr(kPlotLimitRgb);
  for (int x = f.area.x; x < right; x += 13) cv::line(img, {x, row}, {std::min(x + 8, right), row}, c, 2);
  const std::string s = label.empty() ? format_number(value) : label;
  const int w = text_width(s, kSmall);
  cv::rectangle(img, cv::Rect(right - w - 7, row - 19, w + 6, 16) & f.area, kWhite, cv::FILLED);  // readable over data
  text(img, s, {right - 4, row - 6}, kSmall, c, 1.0);
}

// Runs of finite points become polylines; a lone finite point becomes a dot.
void draw_series(cv::Mat& img, const Frame& f, const PlotSeries& s) {
  const cv::Scalar c = bgr(s.rgb);
  std::vector<cv::Point> run;
  auto flush = [&] {
    if (run.size() == 1) cv::circle(img, run[0], 2 << kShift, c, cv::FILLED, cv::LINE_AA, kShift);
    if (run.size() > 1) cv::polylines(img, run, false, c, 2, cv::LINE_AA, kShift);
    run.clear();
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) flush();
    else run.push_back(fixed({f.px(s.x[i]), f.py(s.y[i])}));
  }
  flush();
}

// Top right inside the area, translucent so the data stay visible.
void draw_legend(cv::Mat& img, const cv::Rect& area, const std::vector<PlotSeries>& series) {
  std::vector<const PlotSeries*> shown;
  int text_w = 0;
  for (const PlotSeries& s : series)
    if (!s.label.empty()) shown.push_back(&s), text_w = std::max(text_w, text_width(s.label, kSmall));
  if (shown.empty()) return;
  const int row_h = 18, pad = 6, swatch = 24, box_w = swatch + text_w + 3 * pad;
  const cv::Rect box(area.br().x - box_w - pad, area.y + pad, box_w, static_cast<int>(shown.size()) * row_h + pad);
  cv::Mat roi = img(box & cv::Rect(0, 0, img.cols, img.rows));
  roi.convertTo(roi, -1, 0.2, 0.8 * 255);
  cv::rectangle(img, box, kGrid, 1);
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const int base = box.y + pad + static_cast<int>(i) * row_h + 10;
    cv::line(img, {box.x + pad, base - 4}, {box.x + pad + swatch, base - 4}, bgr(shown[i]->rgb), 2, cv::LINE_AA);
    text(img, shown[i]->label, {box.x + 2 * pad + swatch, base}, kSmall, kInk);
  }
}

// The label, if wider than max_w pixels its end after "..": names often differ at the end.
std::string fit_label(std::string s, int max_w) {
  if (text_width(s, kSmall) <= max_w) return s;
  while (!s.empty() && text_width(".." + s, kSmall) > max_w) s.erase(0, 1);
  return s.empty() ? s : ".." + s;
}

void draw_bars(cv::Mat& img, const Frame& f, const BarChart& c, bool limit) {
  const double slot = static_cast<double>(f.area.width) / c.values.size();
  const int zero = cvRound(f.py(0.0)), half = cvRound(0.3 * slot);
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    const double v = c.values[i];
    const int mid = cvRound(f.area.x + (i + 0.5) * slot);
    text(img, fit_label(c.labels[i], static_cast<int>(slot) - 4), {mid, f.area.br().y + 18}, kSmall, kInk, 0.5);
    if (!std::isfinite(v)) {
      text(img, "n/a", {mid, zero - 6}, kSmall, kInk, 0.5);
      continue;
    }
    const bool bad = c.below_limit_is_bad && limit && v < *c.y_limit;
    const int top = cvRound(f.py(v));
    cv::rectangle(img, cv::Point(mid - half, std::min(top, zero)), cv::Point(mid + half, std::max(top, zero)),
                  bgr(bad ? kPlotBadRgb : c.rgb), cv::FILLED);
    const std::string value = format_number(v);
    if (text_width(value, kSmall) <= slot - 2) text(img, value, {mid, v >= 0 ? top - 5 : top + 14}, kSmall, kInk, 0.5);
  }
}

void save_png(const cv::Mat& img, const std::string& path) {
  io::write_file_atomic(path, io::encode_png(io::PngPixels{img.cols, img.rows, img.channels(), img.depth() == CV_16U ? 16 : 8, img.channels() >= 3, img.data, img.step}));
}

void save_no_data(cv::Mat& img, const std::string& path) {
  text(img, "no data", {img.cols / 2, img.rows / 2}, 0.8, kInk, 0.5);
  save_png(img, path);
}

}  // namespace

void write_line_plot_png(const LinePlot& plot, const std::string& png_path, int width_px, int height_px) {
  check_size(width_px, height_px);
  Range xr, yr;
  for (const PlotSeries& s : plot.series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot series '" + s.label + "': " + std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) xr.add(s.x[i]), yr.add(s.y[i]);
  }
  cv::Mat img = canvas(width_px, height_px, plot.title, plot.y_label);
  if (xr.empty()) return save_no_data(img, png_path);
  const bool limit = plot.y_limit && std::isfinite(*plot.y_limit);
  if (plot.y_from_zero) yr.add(0.0);
  if (limit) yr.add(*plot.y_limit);
  Frame f = frame_for(img, yr);
  f.x = make_axis(xr.lo, xr.hi, std::max(2, f.area.width / 90), false);
  draw_y_axis(img, f);
  draw_x_axis(img, f, plot.x_label);
  for (const PlotSeries& s : plot.series) draw_series(img, f, s);
  if (limit) draw_limit(img, f, *plot.y_limit, plot.y_limit_label);
  draw_legend(img, f.area, plot.series);
  save_png(img, png_path);
}

void write_bar_chart_png(const BarChart& chart, const std::string& png_path, int width_px, int height_px) {
  check_size(width_px, height_px);
  if (chart.labels.size() != chart.values.size())
    throw std::invalid_argument("bar chart '" + chart.title + "': " + std::to_string(chart.labels.size()) +
                                " labels but " + std::to_string(chart.values.size()) + " values");
  cv::Mat img = canvas(width_px, height_px, chart.title, chart.y_label);
  if (chart.labels.empty()) return save_no_data(img, png_path);
  const bool limit = chart.y_limit && std::isfinite(*chart.y_limit);
  Range yr{0.0, 0.0};
  for (double v : chart.values) yr.add(std::isfinite(v) ? v : 0.0);
  if (limit) yr.add(*chart.y_limit);
  const Frame f = frame_for(img, yr);  // bars use only f.y: slots split the area
  draw_y_axis(img, f);
  draw_bars(img, f, chart, limit);
  if (limit) draw_limit(img, f, *chart.y_limit, chart.y_limit_label);
  save_png(img, png_path);
}

}  // namespace aimbot::eval
