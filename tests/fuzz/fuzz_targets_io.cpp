// The io/ readers as fuzz targets (see fuzz_targets.hpp). Each parse is
// followed by the postconditions its header states, so a reader that
// "succeeds" with a NaN pose or a short cell array is caught too.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>

#include "aimbot/io/checked_pose.hpp"
#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/laser_log.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/io/scan_folder.hpp"
#include "aimbot/io/stanford_conf.hpp"
#include "aimbot/io/tum.hpp"
#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"

namespace aimbot::fuzz {
namespace {

namespace fs = std::filesystem;

void check_cloud(const char* target, const io::CloudFile& c) {
  const hal::PointCloud& pc = c.cloud;
  for (const auto& p : pc.points) expect(p.allFinite(), target, "every point is finite");
  expect(pc.normals.empty() || pc.normals.size() == pc.size(), target, "one normal per point or none");
  expect(pc.colors.empty() || pc.colors.size() == pc.size(), target, "one colour per point or none");
  for (const auto& n : pc.normals) expect(n.allFinite() && std::abs(n.norm() - 1.0f) < 1e-3f, target, "normals are unit length");
  expect(is_rigid(c.viewpoint, io::kMaxFilePositionM), target, "the viewpoint is a rigid transform within 1000 km");
}

void cloud(const char* target, const char* file, const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch(file, data, size);
  check_contract(target, [&] { check_cloud(target, io::read_cloud(path)); });
}

// A CARMEN or bag log as laser_log.hpp describes it.
void check_log(const char* target, const io::LaserLog& log) {
  std::size_t nan_beams = 0;
  for (const io::LaserLogRecord& r : log.records) {
    const hal::LaserScan& s = r.scan;
    expect(!s.ranges_m.empty(), target, "every scan has beams");
    expect(std::isfinite(s.stamp), target, "scan stamps are finite");
    for (const float v : s.ranges_m) {
      if (std::isnan(v)) ++nan_beams;
      else expect(v >= 0.0f, target, "ranges are NaN, +inf or non-negative");
    }
    if (r.has_odom) expect(is_planar_pose(r.odom, io::kMaxLogPositionM), target, "odometry poses are finite and within 1000 km");
    if (r.has_laser_pose) expect(is_planar_pose(r.laser_pose, io::kMaxLogPositionM), target, "laser poses are finite and within 1000 km");
  }
  expect(log.invalid_beams == nan_beams, target, "invalid_beams counts the NaN beams");
  for (std::size_t i = 0; i < log.odometry.size(); ++i) {
    expect(std::isfinite(log.odometry[i].stamp) && is_planar_pose(log.odometry[i].pose, io::kMaxLogPositionM), target,
           "odometry samples are finite and within 1000 km");
    if (i > 0) expect(log.odometry[i - 1].stamp <= log.odometry[i].stamp, target, "odometry is sorted by stamp");
  }
}

}  // namespace

void fuzz_ply(const std::uint8_t* data, std::size_t size) { cloud("ply", "input.ply", data, size); }
void fuzz_pcd(const std::uint8_t* data, std::size_t size) { cloud("pcd", "input.pcd", data, size); }

void fuzz_map(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t marker = all.find(kMapImageMarker);
  // Without an image in the input the YAML still needs one to name.
  static const std::string kDefaultImage("P5 3 2 255\n\x00\xfe\xcd\x00\xfe\xcd", 17);  // NULs inside
  const std::string_view yaml = all.substr(0, marker);
  const std::string_view image =
      marker == std::string_view::npos ? std::string_view(kDefaultImage) : all.substr(marker + std::strlen(kMapImageMarker));
  write_scratch("map/map.pgm", image.data(), image.size());
  const std::string path = write_scratch("map/map.yaml", yaml.data(), yaml.size());
  check_contract("map", [&] {
    const hal::OccupancyGrid g = io::read_map(path);
    expect(g.width > 0 && g.height > 0, "map", "the grid is not empty");
    expect(g.cells.size() == static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), "map",
           "cells.size() == width * height");
    expect(g.resolution_m >= io::kMinMapResolutionM && g.resolution_m <= io::kMaxMapResolutionM, "map",
           "resolution within the accepted range");
    expect(is_planar_pose(g.origin, io::kMaxMapOriginM), "map", "the origin is finite and within range");
  });
}

void fuzz_carmen(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("input.clf", data, size);
  check_contract("carmen", [&] { check_log("carmen", io::read_carmen_log(path)); });
}

void fuzz_bag(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("input.bag", data, size);
  check_contract("bag", [&] {
    const io::LaserLog log = io::read_rosbag_log(path);
    expect(!log.records.empty(), "bag", "a bag that reads has scans");
    check_log("bag", log);
  });
}

void fuzz_tum(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("input.tum", data, size);
  check_contract("tum", [&] {
    for (const hal::StampedPose& p : io::read_tum(path))
      expect(std::isfinite(p.stamp) && is_rigid(p.T, io::kMaxFilePositionM), "tum", "poses are finite, rigid and within 1000 km");
  });
}

void fuzz_scan_folder(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t eol = all.find('\n');
  // The name is one path component: no '/', no NUL, not "." or "..".
  std::string name(all.substr(0, std::min<std::size_t>(eol, 200)));
  for (char& c : name)
    if (c == '/' || c == '\0') c = '_';
  if (name.empty() || name == "." || name == "..") name = "_" + name;
  const std::string_view body = eol == std::string_view::npos ? std::string_view() : all.substr(eol + 1);
  const fs::path dir = fs::path(scratch_dir()) / "scans";
  std::error_code ec;
  fs::remove_all(dir, ec);
  write_scratch("scans/" + name, body.data(), body.size());
  check_contract("scan_folder", [&] {
    const double stamp = io::parse_scan_file_name(name);
    expect(std::isfinite(stamp), "scan_folder", "a parsed stamp is finite");
    // scan_file_name may refuse the stamp (before 1970, after year 2920);
    // one it names must parse back to itself.
    std::string again;
    try {
      again = io::scan_file_name(stamp);
    } catch (const InputError&) {
      return;
    }
    expect(std::abs(io::parse_scan_file_name(again) - stamp) <= 1e-6, "scan_folder", "parse_scan_file_name inverts scan_file_name");
  });
  check_contract("scan_folder", [&] {
    for (const io::ScanFile& s : io::read_scan_folder(dir.string())) {
      expect(std::isfinite(s.stamp_unix_s), "scan_folder", "scan stamps are finite");
      for (const auto& p : s.cloud.points) expect(p.allFinite(), "scan_folder", "every point is finite");
      expect(is_rigid(s.T_world_camera, io::kMaxFilePositionM), "scan_folder", "the pose is rigid and within 1000 km");
    }
  });
}

void fuzz_stanford_conf(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("input.conf", data, size);
  check_contract("stanford_conf", [&] {
    for (const auto& [file, T] : io::read_stanford_conf(path))
      expect(is_rigid(T, io::kMaxFilePositionM), "stanford_conf", "poses are rigid and within 1000 km");
  });
}

void fuzz_checked_yaml(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("checked.yaml", data, size);
  enum class Mode { kA, kB };
  check_contract("checked_yaml", [&] {
    const io::CheckedYaml y = io::CheckedYaml::load_file(path);
    y.string("name", "");
    const double x = y.number("x", 0.0, -1e4, 1e4);
    expect(std::isfinite(x) && std::abs(x) <= 1e4, "checked_yaml", "number() stays in its range");
    const int i = y.integer("i", 0, -1000, 1000);
    expect(i >= -1000 && i <= 1000, "checked_yaml", "integer() stays in its range");
    if (y.has("c")) expect(y.count("c", 1u << 20) <= (1u << 20), "checked_yaml", "count() stays in its range");
    y.boolean("b", false);
    y.choice("mode", Mode::kA, {{"a", Mode::kA}, {"b", Mode::kB}});
    for (const auto& [px, py] : y.points("p")) expect(std::isfinite(px) && std::isfinite(py), "checked_yaml", "points are finite");
    y.strings("s");
    y.child("sub").number("y", 1.0, 0.0, 10.0);
    for (const io::CheckedYaml& item : y.child_list("items")) item.string("k");
    y.reject_unknown_keys();
  });
}

}  // namespace aimbot::fuzz
