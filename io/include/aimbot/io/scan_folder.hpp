// A folder of RGB-D scans as the robot saves them and `aimbot reconstruct`
// reads them: one binary PCD per scan named pc_<UTC date-time>.pcd, e.g.
// pc_20261213T152310.250000Z.pcd (ISO 8601 basic format, microseconds),
// points in the camera's optical frame, VIEWPOINT = the pose estimate
// T_world_camera at capture. Written atomically (temp file + rename), so a
// reader never sees half a scan. Names sort in time order.
// An optional dir/scan_poses.tum (TUM, stamps in Unix seconds) holds later,
// better estimates of the cameras' poses (the robot's SLAM after its final
// optimization): a scan whose stamp is in it (within 1 us) takes that pose
// instead of its VIEWPOINT.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::io {

struct ScanFile {
  std::string path;
  double stamp_unix_s = 0.0;   // from the file name
  hal::PointCloud cloud;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  bool has_pose = false;       // VIEWPOINT present and not PCL's identity default
  bool pose_from_poses_file = false;  // T_world_camera from scan_poses.tum
  std::size_t dropped_non_finite = 0;
};

// "pc_20261213T152310.250000Z.pcd" for 1797175390.25. Throws InputError for
// stamps before 1970 or not finite.
std::string scan_file_name(double stamp_unix_s);
// Inverse of scan_file_name; throws InputError naming the file otherwise.
double parse_scan_file_name(const std::string& file_name);

// Writes dir/pc_<stamp>.pcd (creating dir); returns its path. An existing
// file of the same name is never overwritten: a suffix _1, _2 ... is added.
std::string write_scan(const std::string& dir, double stamp_unix_s, const hal::PointCloud& cloud_camera,
                       const Eigen::Isometry3d& T_world_camera);

// Every pc_*.pcd in dir, in name (= time) order. Throws InputError naming
// the folder (missing, not a folder, unreadable, no scans) or the file: one
// that is not a regular file (a FIFO or folder named pc_*.pcd is refused, not
// skipped) or malformed (naming the header key, see cloud_io.hpp), or a
// malformed scan_poses.tum (naming its line).
std::vector<ScanFile> read_scan_folder(const std::string& dir);

inline constexpr const char* kScanPosesFile = "scan_poses.tum";

}  // namespace aimbot::io
