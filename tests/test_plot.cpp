// PNG line plots and bar charts (plot.hpp): size, series and limit colours,
// gaps, "no data", bar runs, bad bars, write failures and caller bugs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "aimbot/eval/plot.hpp"
#include "aimbot/hal/error.hpp"
#include "test_util.hpp"

namespace aimbot::eval {
namespace {

using Rgb = std::array<std::uint8_t, 3>;
constexpr Rgb kGreen{0, 160, 0}, kPurple{160, 0, 200}, kBlue{40, 90, 200};

bool near(const cv::Vec3b& bgr, const Rgb& rgb, int tol = 30) {
  return std::abs(bgr[2] - rgb[0]) <= tol && std::abs(bgr[1] - rgb[1]) <= tol && std::abs(bgr[0] - rgb[2]) <= tol;
}

int count(const cv::Mat& img, const Rgb& rgb) {
  int n = 0;
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) n += near(img.at<cv::Vec3b>(r, c), rgb);
  return n;
}

// The median row of the pixels of this colour (-1 if none).
int median_row(const cv::Mat& img, const Rgb& rgb) {
  std::vector<int> rows;
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c)
      if (near(img.at<cv::Vec3b>(r, c), rgb)) rows.push_back(r);
  if (rows.empty()) return -1;
  std::nth_element(rows.begin(), rows.begin() + rows.size() / 2, rows.end());
  return rows[rows.size() / 2];
}

// The row with the most pixels of this colour, and how many.
std::pair<int, int> busiest_row(const cv::Mat& img, const Rgb& rgb) {
  std::pair<int, int> best{-1, 0};
  for (int r = 0; r < img.rows; ++r) {
    int n = 0;
    for (int c = 0; c < img.cols; ++c) n += near(img.at<cv::Vec3b>(r, c), rgb);
    if (n > best.second) best = {r, n};
  }
  return best;
}

// Separate runs of columns holding at least min_px pixels of this colour.
int column_runs(const cv::Mat& img, const Rgb& rgb, int min_px = 5) {
  int runs = 0;
  bool in_run = false;
  for (int c = 0; c < img.cols; ++c) {
    int n = 0;
    for (int r = 0; r < img.rows; ++r) n += near(img.at<cv::Vec3b>(r, c), rgb);
    const bool hit = n >= min_px;
    runs += hit && !in_run;
    in_run = hit;
  }
  return runs;
}

double white_fraction(const cv::Mat& img) { return count(img, {255, 255, 255}) / double(img.total()); }

cv::Mat read(const std::string& path) {
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  EXPECT_FALSE(img.empty()) << path;
  return img;
}

// y = level on x in [0, 10], with NaN for 3 < x < 7 when gap.
PlotSeries flat(const std::string& label, double level, Rgb rgb, bool gap) {
  PlotSeries s{label, {}, {}, rgb};
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(0.1 * i);
    s.y.push_back(gap && i > 30 && i < 70 ? NAN : level);
  }
  return s;
}

TEST(Plot, LinePlotSeriesLimitAndGap) {
  const std::string path = test::temp_dir("plot") + "/error.png";
  LinePlot p{"pose error over time", "simulated time [s]", "error [m]", {}, 2.0, "threshold", true};
  p.series = {flat("low", 1.0, kGreen, true), flat("high", 3.0, kPurple, false)};
  write_line_plot_png(p, path, 640, 300);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const cv::Mat img = read(path);
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 300);
  EXPECT_GT(count(img, kGreen), 300);
  EXPECT_GT(count(img, kPurple), 300);

  // The dashed limit: one row well covered, between the two flat series.
  const auto [limit_row, limit_px] = busiest_row(img, kPlotLimitRgb);
  EXPECT_GT(limit_px, 200);
  const int low_row = median_row(img, kGreen), high_row = median_row(img, kPurple);
  EXPECT_GT(low_row, limit_row);  // image rows grow downwards
  EXPECT_LT(high_row, limit_row);

  // The NaN points leave a gap in the low line.
  int first = -1, last = -1, longest_gap = 0, gap = 0;
  for (int c = 0; c < img.cols; ++c) {
    if (near(img.at<cv::Vec3b>(low_row, c), kGreen)) {
      if (first < 0) first = c;
      last = c;
      longest_gap = std::max(longest_gap, gap);
      gap = 0;
    } else if (first >= 0) {
      ++gap;
    }
  }
  EXPECT_GT(last - first, 400);
  EXPECT_GT(longest_gap, 150);
}

TEST(Plot, DefaultSizeAndNoFromZero) {
  const std::string path = test::temp_dir("plot") + "/p.png";
  LinePlot p;
  p.y_from_zero = false;
  p.series = {{"ramp", {0, 1, 2, 3}, {100, 101, 102, 103}, kPurple}};
  write_line_plot_png(p, path);
  const cv::Mat img = read(path);
  EXPECT_EQ(img.cols, 900);
  EXPECT_EQ(img.rows, 360);
  EXPECT_GT(count(img, kPurple), 300);
}

TEST(Plot, NoDataStillWritesAMostlyWhitePng) {
  const std::string dir = test::temp_dir("plot");
  LinePlot empty{"nothing", "t [s]", "e [m]", {}, 0.5, "goal", true};
  LinePlot nans = empty;
  nans.series = {{"nan", {NAN, 1.0, 2.0}, {0.0, NAN, INFINITY}, kGreen}, {"none", {}, {}, kPurple}};
  for (const auto& [name, plot] : {std::pair{"empty", empty}, std::pair{"nans", nans}}) {
    const std::string path = dir + "/" + name + ".png";
    write_line_plot_png(plot, path);
    const cv::Mat img = read(path);
    ASSERT_EQ(img.cols, 900) << name;
    ASSERT_EQ(img.rows, 360) << name;
    EXPECT_GT(white_fraction(img), 0.95) << name;
    EXPECT_LT(white_fraction(img), 1.0) << name;  // the title and "no data"
  }
  const std::string bars = dir + "/bars.png";
  write_bar_chart_png(BarChart{}, bars, 400, 200);
  EXPECT_EQ(read(bars).cols, 400);
}

TEST(Plot, BarChartOneRunPerBar) {
  const std::string dir = test::temp_dir("plot");
  BarChart c;
  c.title = "coverage";
  c.y_label = "fraction";
  c.labels = {"room A", "room B", "a very long room name that cannot fit"};
  c.values = {0.5, 0.8, 0.95};
  write_bar_chart_png(c, dir + "/plain.png");
  const cv::Mat plain = read(dir + "/plain.png");
  EXPECT_EQ(column_runs(plain, kBlue), 3);
  EXPECT_EQ(column_runs(plain, kPlotBadRgb), 0);

  c.values[1] = NAN;  // drawn as "n/a", no bar
  write_bar_chart_png(c, dir + "/nan.png");
  EXPECT_EQ(column_runs(read(dir + "/nan.png"), kBlue), 2);
}

TEST(Plot, BarsBelowTheLimitAreRedWhenBad) {
  const std::string dir = test::temp_dir("plot");
  BarChart c{"coverage", "fraction", {"a", "b", "c"}, {0.5, 0.8, 0.95}, 0.9, "goal 0.9"};
  write_bar_chart_png(c, dir + "/neutral.png");
  const cv::Mat neutral = read(dir + "/neutral.png");
  EXPECT_EQ(column_runs(neutral, kBlue), 3);
  EXPECT_GT(busiest_row(neutral, kPlotLimitRgb).second, 200);

  c.below_limit_is_bad = true;
  write_bar_chart_png(c, dir + "/bad.png");
  const cv::Mat bad = read(dir + "/bad.png");
  EXPECT_EQ(column_runs(bad, kBlue), 1);
  EXPECT_EQ(column_runs(bad, kPlotBadRgb), 2);
}

TEST(Plot, UnwritablePathThrowsInputErrorNamingIt) {
  const std::string path = "/nonexistent_dir/x.png";
  LinePlot p;
  p.series = {flat("s", 1.0, kGreen, false)};
  BarChart c;
  c.labels = {"a"};
  c.values = {1.0};
  for (int which = 0; which < 2; ++which) {
    try {
      which == 0 ? write_line_plot_png(p, path) : write_bar_chart_png(c, path);
      ADD_FAILURE() << "no throw " << which;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(Plot, CallerBugsThrowInvalidArgument) {
  const std::string path = test::temp_dir("plot") + "/bad.png";
  LinePlot p;
  p.series = {{"short y", {0, 1, 2}, {0, 1}, kGreen}};
  EXPECT_THROW(write_line_plot_png(p, path), std::invalid_argument);
  BarChart c;
  c.labels = {"a", "b"};
  c.values = {1.0};
  EXPECT_THROW(write_bar_chart_png(c, path), std::invalid_argument);
  EXPECT_THROW(write_line_plot_png(LinePlot{}, path, 100, 360), std::invalid_argument);
  EXPECT_THROW(write_bar_chart_png(BarChart{}, path, 900, 50), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace aimbot::eval
