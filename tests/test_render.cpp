// Off-screen point rendering (OSMesa): colours, depth test, framing views,
// the error ramp, bad input and PNG output.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "aimbot/eval/render.hpp"
#include "aimbot/hal/error.hpp"

namespace aimbot::eval {
namespace {

using Rgb = std::array<std::uint8_t, 3>;
constexpr Rgb kRed{255, 0, 0}, kGreen{0, 255, 0}, kWhite{255, 255, 255};

Rgb pixel(const RgbImage& img, int col, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * img.width + col) * 3;
  return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}

// A dense square of side_m in the plane x = x_m, centred on the x axis.
void add_square(std::vector<Eigen::Vector3f>& pts, std::vector<Rgb>& cols, float x_m, float side_m, Rgb colour) {
  const int n = 120;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      pts.emplace_back(x_m, side_m * (i / float(n) - 0.5f), side_m * (j / float(n) - 0.5f));
      cols.push_back(colour);
    }
}

RenderView looking_along_x() {
  RenderView v;
  v.eye_m = Eigen::Vector3d::Zero();
  v.target_m = Eigen::Vector3d::UnitX();
  return v;
}

// The header's pinhole contract, computed independently of the renderer.
Eigen::Vector2d project(const RenderView& v, const Eigen::Vector3d& p) {
  const Eigen::Vector3d fwd = (v.target_m - v.eye_m).normalized();
  const Eigen::Vector3d right = fwd.cross(v.up).normalized();
  const Eigen::Vector3d up = right.cross(fwd);
  const Eigen::Vector3d d = p - v.eye_m;
  const double f = v.height_px / 2.0 / std::tan(v.vfov_deg * M_PI / 360.0);
  const double z = d.dot(fwd);
  return {v.width_px / 2.0 + f * d.dot(right) / z - 0.5, v.height_px / 2.0 - f * d.dot(up) / z - 0.5};
}

TEST(Render, RedSquareInFrontOfTheCameraOverWhite) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<Rgb> cols;
  add_square(pts, cols, 2.0f, 0.6f, kRed);
  const RgbImage img = render_points(pts, cols, looking_along_x(), 3.0f);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  ASSERT_EQ(img.rgb.size(), 640u * 480u * 3u);
  EXPECT_EQ(pixel(img, 320, 240), kRed);
  EXPECT_EQ(pixel(img, 0, 0), kWhite);
  EXPECT_EQ(pixel(img, 639, 479), kWhite);
}

TEST(Render, NearerPointsWinWhateverTheOrder) {
  for (bool green_first : {true, false}) {
    std::vector<Eigen::Vector3f> pts;
    std::vector<Rgb> cols;
    if (green_first) add_square(pts, cols, 2.0f, 0.6f, kGreen);
    add_square(pts, cols, 3.0f, 1.2f, kRed);
    if (!green_first) add_square(pts, cols, 2.0f, 0.6f, kGreen);
    const RgbImage img = render_points(pts, cols, looking_along_x(), 3.0f);
    EXPECT_EQ(pixel(img, 320, 240), kGreen) << "green first: " << green_first;
    // Outside the green square but inside the red one (0.6 m at 2 m vs 1.2 m at 3 m).
    const Eigen::Vector2d p = project(looking_along_x(), {3.0, 0.0, 0.5});
    EXPECT_EQ(pixel(img, int(std::lround(p.x())), int(std::lround(p.y()))), kRed) << "green first: " << green_first;
  }
}

TEST(Render, ImageAxesFollowTheView) {
  // Looking along +x with z up: +z is up in the image and -y is to the right.
  const RenderView v = looking_along_x();
  const RgbImage img = render_points({{2.0f, -0.5f, 0.4f}}, {kRed}, v, 9.0f);
  const Eigen::Vector2d p = project(v, {2.0, -0.5, 0.4});
  ASSERT_GT(p.x(), 320);
  ASSERT_LT(p.y(), 240);
  EXPECT_EQ(pixel(img, int(std::lround(p.x())), int(std::lround(p.y()))), kRed);
  EXPECT_EQ(pixel(img, 640 - int(std::lround(p.x())), int(std::lround(p.y()))), kWhite);
}

TEST(Render, SplatsAreRound) {
  const RgbImage img = render_points({{2.0f, 0.0f, 0.0f}}, {kRed}, looking_along_x(), 21.0f);
  // Pixel centres: the point sits on the corner between pixels 319/320 and 239/240.
  EXPECT_EQ(pixel(img, 320, 240), kRed);
  EXPECT_EQ(pixel(img, 320 + 8, 240), kRed);
  EXPECT_EQ(pixel(img, 320 + 9, 240 + 9), kWhite);  // inside the 21 px square, outside the disc
  EXPECT_EQ(pixel(img, 320 - 10, 240 - 10), kWhite);
  // Every pixel: red iff its centre is within the disc (index coordinates:
  // the point is at 319.5, 239.5), away from the rim by a texel of the disc.
  int red = 0;
  for (int row = 0; row < img.height; ++row)
    for (int col = 0; col < img.width; ++col) {
      const double r_px = std::hypot(col - 319.5, row - 239.5);
      const Rgb p = pixel(img, col, row);
      red += p == kRed;
      if (std::abs(r_px - 10.5) > 0.5) {
        EXPECT_EQ(p, r_px < 10.5 ? kRed : kWhite) << col << ", " << row;
      }
    }
  EXPECT_NEAR(red, M_PI * 10.5 * 10.5, 20.0);
}

TEST(Render, PointsBehindTheCameraAreNotDrawn) {
  const RgbImage img = render_points({{-2.0f, 0.0f, 0.0f}}, {kRed}, looking_along_x(), 50.0f);
  for (std::uint8_t b : img.rgb) ASSERT_EQ(b, 255);
}

TEST(Render, ViewsAroundFrameTheBox) {
  const Eigen::Vector3d lo(1.0, -2.0, 0.0), hi(7.0, 2.0, 2.5);
  for (int count : {1, 4, 7}) {
    const auto views = views_around(lo, hi, count, 35.0, 320, 240);
    ASSERT_EQ(views.size(), std::size_t(count));
    for (const RenderView& v : views) {
      EXPECT_GT(v.eye_m.z(), hi.z());  // looking down from above the box
      double fill = 0;                 // largest corner offset from the centre, as a fraction of the half-size
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
        const Eigen::Vector2d p = project(v, corner);
        EXPECT_GE(p.x(), 0);
        EXPECT_LT(p.x(), v.width_px - 1);
        EXPECT_GE(p.y(), 0);
        EXPECT_LT(p.y(), v.height_px - 1);
        fill = std::max({fill, std::abs(p.x() + 0.5 - v.width_px / 2.0) / (v.width_px / 2.0),
                         std::abs(p.y() + 0.5 - v.height_px / 2.0) / (v.height_px / 2.0)});
      }
      EXPECT_NEAR(fill, 0.9, 1e-6);  // the box fills the image
    }
  }
  // The renderer agrees: each corner, drawn alone, lands where the math says.
  for (const RenderView& v : views_around(lo, hi, 3, 35.0, 320, 240))
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
      const Rgb colour{std::uint8_t(30 * c), 200, std::uint8_t(255 - 30 * c)};
      const RgbImage img = render_points({corner.cast<float>()}, {colour}, v, 5.0f);
      const Eigen::Vector2d p = project(v, corner);
      EXPECT_EQ(pixel(img, int(std::lround(p.x())), int(std::lround(p.y()))), colour) << "corner " << c;
    }
}

TEST(Render, ErrorColourRamp) {
  const Rgb zero = error_colour(0.0, 0.1), top = error_colour(0.1, 0.1);
  EXPECT_EQ(zero, (Rgb{0, 0, 255}));
  EXPECT_EQ(top, (Rgb{255, 0, 0}));
  EXPECT_EQ(error_colour(0.05, 0.1), (Rgb{0, 255, 0}));
  EXPECT_EQ(error_colour(5.0, 0.1), top);
  EXPECT_EQ(error_colour(-1.0, 0.1), zero);
  EXPECT_EQ(error_colour(NAN, 0.1), (Rgb{128, 128, 128}));
  int last_red = -1;
  for (int i = 0; i <= 200; ++i) {
    const int red = error_colour(0.1 * i / 200.0, 0.1)[0];
    EXPECT_GE(red, last_red) << i;
    last_red = red;
  }
  EXPECT_THROW(error_colour(0.0, 0.0), InputError);
}

TEST(Render, BadInputThrows) {
  const RenderView good = looking_along_x();
  EXPECT_THROW(render_points({{1, 0, 0}, {2, 0, 0}}, {kRed}, good), InputError);
  RenderView v = good;
  v.width_px = 0;
  EXPECT_THROW(render_points({}, {}, v), InputError);
  v = good;
  v.height_px = -3;
  EXPECT_THROW(render_points({}, {}, v), InputError);
  v = good;
  v.target_m = v.eye_m;
  EXPECT_THROW(render_points({}, {}, v), InputError);
  v = good;
  v.up = Eigen::Vector3d::UnitX();
  EXPECT_THROW(render_points({}, {}, v), InputError);
  EXPECT_THROW(render_points({{NAN, 0, 0}}, {kRed}, good), InputError);
  EXPECT_THROW(render_points({}, {}, good, 0.0f), InputError);
  EXPECT_THROW(views_around({0, 0, 0}, {1, 1, 1}, 0), InputError);
  EXPECT_THROW(views_around({0, 0, 0}, {-1, 1, 1}, 4), InputError);
  EXPECT_THROW(views_around({0, 0, 0}, {1, 1, 1}, 4, 90.0), InputError);
}

TEST(Render, WritePngReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aimbot_test_render_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(dir);
  RgbImage img{7, 5, std::vector<std::uint8_t>(7 * 5 * 3, 255)};
  img.rgb[0] = 10, img.rgb[1] = 20, img.rgb[2] = 30;  // top-left pixel
  const std::string path = (dir / "img.png").string();
  write_png(img, path);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cols, 7);
  EXPECT_EQ(back.rows, 5);
  ASSERT_EQ(back.type(), CV_8UC3);
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));  // OpenCV reads BGR

  const std::string bad = (dir / "no_such_dir" / "img.png").string();
  try {
    write_png(img, bad);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  img.rgb.pop_back();
  EXPECT_THROW(write_png(img, path), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aimbot::eval
