#include "frame_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/png.hpp"

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;

void write_png_atomic(const cv::Mat& img, const std::string& path) {
  // Encoded in memory, then written by the one writer that checks for a
  // full disk and leaves no temporary file behind.
  io::write_file_atomic(path, io::encode_png(io::PngPixels{img.cols, img.rows, img.channels(), img.depth() == CV_16U ? 16 : 8, img.channels() >= 3, img.data, img.step}));
}

}  // namespace

void write_depth_png(const hal::RgbdFrame& f, const std::string& path) {
  cv::Mat img(f.intrinsics.height_px, f.intrinsics.width_px, CV_16UC1);
  for (int i = 0; i < img.rows * img.cols; ++i)
    img.at<std::uint16_t>(i) = static_cast<std::uint16_t>(std::min(65535.0f, std::round(f.depth_m[static_cast<std::size_t>(i)] * 1000.0f)));
  write_png_atomic(img, path);
}

void write_colour_png(const hal::RgbdFrame& f, const std::string& path) {
  cv::Mat rgb(f.intrinsics.height_px, f.intrinsics.width_px, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  write_png_atomic(bgr, path);
}

void write_scan_csv(const hal::LaserScan& s, const std::string& path) {
  std::ostringstream out;
  out << "# stamp " << s.stamp << " angle_min_rad " << s.angle_min_rad << " angle_increment_rad "
        << s.angle_increment_rad << " range_min_m " << s.range_min_m << " range_max_m " << s.range_max_m << "\n";
  out << "index,angle_rad,range_m,intensity\n";
  for (std::size_t i = 0; i < s.ranges_m.size(); ++i)
    out << i << "," << s.angle_min_rad + static_cast<float>(i) * s.angle_increment_rad << "," << s.ranges_m[i] << ","
        << s.intensities[i] << "\n";
  io::write_file_atomic(path, out.str());  // a full disk is reported, not ignored
}

void write_scan_png(const hal::LaserScan& s, const std::string& path) {
  const int size = 800;
  const double px_per_m = size / (2.0 * std::min(10.0, static_cast<double>(s.range_max_m)));
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Point c(size / 2, size / 2);
  for (int r = 1; r <= 10; ++r) cv::circle(img, c, static_cast<int>(r * px_per_m), cv::Scalar(225, 225, 225), 1, cv::LINE_AA);
  for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
    const float r = s.ranges_m[i];
    if (!std::isfinite(r)) continue;
    const double a = s.angle_min_rad + static_cast<double>(i) * s.angle_increment_rad;
    // Laser x forward = image up, y left = image left.
    const cv::Point p(c.x - static_cast<int>(r * std::sin(a) * px_per_m), c.y - static_cast<int>(r * std::cos(a) * px_per_m));
    cv::circle(img, p, 2, cv::Scalar(40, 40, 200), cv::FILLED, cv::LINE_AA);
  }
  cv::drawMarker(img, c, cv::Scalar(0, 140, 0), cv::MARKER_TRIANGLE_UP, 14, 2);
  cv::putText(img, "scan (1 m rings, forward = up)", cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  write_png_atomic(img, path);
}

void FrameWriter::write(const hal::RgbdFrame& f) {
  if (!enabled_) return;
  fs::create_directories(dir_);
  char name[32];
  std::snprintf(name, sizeof name, "%06d", count_++);
  write_depth_png(f, dir_ + "/" + name + "_depth.png");
  write_colour_png(f, dir_ + "/" + name + "_colour.png");
}

}  // namespace aimbot::tools
