// The report page in a real browser (issue 12): headless Chromium loads it
// from a file, decodes every embedded image, and its screenshot is not
// blank; and the error heat map shows a wrong model in red. Without
// Chromium the browser test skips, unless AIMBOT_REQUIRE_BROWSER is set (the
// test set-up installs Chromium and sets it), then it fails.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "test_util.hpp"

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/eval/render.hpp"
#include "aimbot/eval/report.hpp"

namespace aimbot::eval {
namespace {

// A 2 x 2 m wall of points at x = 3 facing the camera; `wrong_m` moves its
// upper half off the true plane (the model's error there).
struct Wall {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> errors_m;
};
Wall wall(double wrong_m) {
  Wall w;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) {
      const bool upper = j >= 100;
      w.points.emplace_back(3.0f + (upper ? static_cast<float>(wrong_m) : 0.0f), -1.0f + 0.01f * i, 0.01f * j);
      w.errors_m.push_back(upper ? static_cast<float>(wrong_m) : 0.0f);
    }
  return w;
}

RgbImage heat_map(const Wall& w) {
  std::vector<std::array<std::uint8_t, 3>> colours;
  for (float e : w.errors_m) colours.push_back(error_colour(e, 0.02));
  RenderView v;
  v.eye_m = {0.0, 0.0, 1.0};
  v.target_m = {3.0, 0.0, 1.0};
  return render_points(w.points, colours, v, 3.0f);
}

int red_pixels(const RgbImage& img) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3) n += img.rgb[i] > 200 && img.rgb[i + 1] < 80 && img.rgb[i + 2] < 80;
  return n;
}

TEST(ReportRender, AWrongModelShowsRedWhereItIsWrongAndARightOneDoesNot) {
  const int right = red_pixels(heat_map(wall(0.0)));
  const int wrong = red_pixels(heat_map(wall(0.05)));
  EXPECT_EQ(right, 0);
  EXPECT_GT(wrong, 20000);  // most of the upper half of the wall
}

std::string chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (std::filesystem::exists(p)) return p;
  return "";
}

std::string run_capture(const std::string& cmd) {
  std::string out;
  if (FILE* f = popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
    pclose(f);
  }
  return out;
}

TEST(ReportBrowser, LoadsFromAFileDecodesEveryImageAndIsNotBlank) {
  const std::string exe = chromium();
  if (exe.empty()) {
    if (std::getenv("AIMBOT_REQUIRE_BROWSER")) FAIL() << "AIMBOT_REQUIRE_BROWSER is set but chromium is not installed";
    GTEST_SKIP() << "chromium not installed (tools/test.sh installs it)";
  }
  const std::string dir = test::temp_dir("browser");
  write_png(heat_map(wall(0.0)), dir + "/right.png");
  write_png(heat_map(wall(0.05)), dir + "/wrong.png");
  MetricsReport r;
  r.scenario = "browser";
  r.set("recon_accuracy_rms_m", 0.005);
  r.criteria.push_back({"recon_accuracy_rms_m", "<=", 0.01});
  evaluate_criteria(r);
  write_report_html(dir + "/report.html", r, {"right.png", "wrong.png"}, "browser test");
  // The page must stand alone: no file beside it is needed.
  std::filesystem::remove(dir + "/right.png");
  std::filesystem::remove(dir + "/wrong.png");
  const std::string flags = " --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" + dir + "/profile ";
  const std::string url = "file://" + dir + "/report.html";
  const std::string dom = run_capture(exe + flags + "--virtual-time-budget=5000 --dump-dom '" + url + "' 2>/dev/null");
  EXPECT_NE(dom.find("images decoded: 2/2"), std::string::npos) << dom.substr(0, 300);
  run_capture(exe + flags + "--window-size=1280,1600 --screenshot=" + dir + "/shot.png '" + url + "' 2>/dev/null");
  const cv::Mat shot = cv::imread(dir + "/shot.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(shot.empty()) << "no screenshot";
  cv::Scalar mean, stddev;
  cv::meanStdDev(shot, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0);  // not a blank page
  // The PASSED banner's green (#2e7d32, BGR 50 125 46) and the heat map's red are on screen.
  int green = 0, red = 0;
  for (int y = 0; y < shot.rows; ++y)
    for (int x = 0; x < shot.cols; ++x) {
      const cv::Vec3b p = shot.at<cv::Vec3b>(y, x);
      green += std::abs(p[0] - 50) < 12 && std::abs(p[1] - 125) < 12 && std::abs(p[2] - 46) < 12;
      red += p[2] > 200 && p[1] < 80 && p[0] < 80;
    }
  EXPECT_GT(green, 1000);
  EXPECT_GT(red, 1000);
}

}  // namespace
}  // namespace aimbot::eval
