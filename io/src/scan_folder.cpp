#include "aimbot/io/scan_folder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <system_error>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/tum.hpp"

namespace aimbot::io {
namespace fs = std::filesystem;

std::string scan_file_name(double stamp_unix_s) {
  if (!std::isfinite(stamp_unix_s) || stamp_unix_s < 0.0 || stamp_unix_s > 3.0e10)
    throw InputError("scan stamp out of range: " + std::to_string(stamp_unix_s));
  // Whole microseconds first, so 0.9999996 s rounds into the next second.
  const auto us = static_cast<long long>(std::llround(stamp_unix_s * 1e6));
  const std::time_t secs = static_cast<std::time_t>(us / 1000000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "pc_%04d%02d%02dT%02d%02d%02d.%06lldZ.pcd", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, us % 1000000);
  return buf;
}

double parse_scan_file_name(const std::string& file_name) {
  std::tm tm{};
  long long micro = 0;
  int used = 0;
  const std::string base = fs::path(file_name).filename().string();
  if (std::sscanf(base.c_str(), "pc_%4d%2d%2dT%2d%2d%2d.%6lldZ%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                  &tm.tm_min, &tm.tm_sec, &micro, &used) != 7 ||
      (base.compare(static_cast<std::size_t>(used), std::string::npos, ".pcd") != 0 &&
       base.compare(static_cast<std::size_t>(used), 1, "_") != 0))
    throw input_error(file_name, "file name", "expected pc_YYYYMMDDTHHMMSS.ffffffZ.pcd");
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  const std::time_t secs = timegm(&tm);
  return static_cast<double>(secs) + static_cast<double>(micro) * 1e-6;
}

std::string write_scan(const std::string& dir, double stamp_unix_s, const hal::PointCloud& cloud_camera,
                       const Eigen::Isometry3d& T_world_camera) {
  fs::create_directories(dir);
  const std::string name = scan_file_name(stamp_unix_s);
  fs::path path = fs::path(dir) / name;
  for (int k = 1; fs::exists(path); ++k) path = fs::path(dir) / (name.substr(0, name.size() - 4) + "_" + std::to_string(k) + ".pcd");
  write_pcd(path.string(), cloud_camera, T_world_camera);
  return path.string();
}

std::vector<ScanFile> read_scan_folder(const std::string& dir) {
  // error_code overloads throughout: a symlink loop, an over-long name or an
  // unreadable folder is an InputError, never a filesystem_error.
  std::error_code ec;
  if (dir.empty()) throw InputError("an empty folder name was given as the scan folder");
  if (!fs::is_directory(dir, ec)) throw input_error(dir, "", "not a folder" + (ec ? ": " + ec.message() : std::string()));
  std::vector<std::string> paths;
  fs::directory_iterator it(dir, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const fs::path& p = it->path();
    // Every pc_*.pcd, whatever its type: a FIFO or folder under a scan's
    // name is refused by read_cloud (require_regular_file), not skipped.
    if (p.filename().string().rfind("pc_", 0) == 0 && p.extension() == ".pcd") paths.push_back(p.string());
  }
  if (ec) throw input_error(dir, "", "cannot list the folder: " + ec.message());
  if (paths.empty()) throw input_error(dir, "", "no pc_*.pcd scans in the folder");
  std::sort(paths.begin(), paths.end());
  std::vector<ScanFile> scans;
  scans.reserve(paths.size());
  for (const auto& p : paths) {
    ScanFile s;
    s.path = p;
    s.stamp_unix_s = parse_scan_file_name(p);
    CloudFile c = read_cloud(p);
    s.cloud = std::move(c.cloud);
    s.T_world_camera = c.viewpoint;
    s.has_pose = c.has_viewpoint;
    s.dropped_non_finite = c.dropped_non_finite;
    scans.push_back(std::move(s));
  }
  const fs::path poses_path = fs::path(dir) / kScanPosesFile;
  if (fs::exists(poses_path, ec)) {
    std::vector<hal::StampedPose> poses = read_tum(poses_path.string());
    std::sort(poses.begin(), poses.end(), [](const hal::StampedPose& a, const hal::StampedPose& b) { return a.stamp < b.stamp; });
    for (ScanFile& s : scans) {
      const auto it = std::lower_bound(poses.begin(), poses.end(), s.stamp_unix_s - 1e-6,
                                       [](const hal::StampedPose& p, double t) { return p.stamp < t; });
      if (it == poses.end() || std::abs(it->stamp - s.stamp_unix_s) > 1e-6) continue;
      s.T_world_camera = it->T;
      s.has_pose = true;
      s.pose_from_poses_file = true;
    }
  }
  return scans;
}

}  // namespace aimbot::io
