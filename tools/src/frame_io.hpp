// Writing sensor readings for people and later tools: depth as 16-bit PNG in
// millimetres (0 = invalid, as the TUM RGB-D and ROS conventions), colour as
// PNG, the scan as CSV and a PNG plot (clouds: io/cloud_io.hpp with
// stack/rgbd_cloud.hpp). Every file is written to a temp name and renamed.
#pragma once

#include <string>


#include "aimbot/hal/types.hpp"

namespace aimbot::tools {

void write_depth_png(const hal::RgbdFrame& f, const std::string& path);
void write_colour_png(const hal::RgbdFrame& f, const std::string& path);
void write_scan_csv(const hal::LaserScan& s, const std::string& path);
void write_scan_png(const hal::LaserScan& s, const std::string& path);

// Saves frames as NNNNNN_depth.png / NNNNNN_colour.png when enabled.
class FrameWriter {
 public:
  FrameWriter(std::string dir, bool enabled) : dir_(std::move(dir)), enabled_(enabled) {}
  void write(const hal::RgbdFrame& f);

 private:
  std::string dir_;
  bool enabled_;
  int count_ = 0;
};

}  // namespace aimbot::tools
