// Point-cloud files at the edge: PLY (ASCII and binary little-endian) and PCD
// (ascii, binary; PCL's conventions, VIEWPOINT = tx ty tz qw qx qy qz).
// Fields read: x y z, colour (PLY red green blue uchar; PCD rgb as packed
// float or uint32), normals (nx ny nz / normal_x normal_y normal_z) when present.
//
// Failure: a malformed file throws InputError naming the file and the header
// key or line (hal/error.hpp). Writers go through a temp file + rename (atomic).
//
// Points with a non-finite x, y or z (as stored, in float: a double beyond
// +-3.4e38 counts) or a normal that is not finite or is zero are dropped and
// counted in dropped_non_finite, never passed on and never an error:
// organised clouds (Kinect, Xtion, PCL) mark "no return" with NaN, so a NaN
// point is valid data, not a corrupt file.
//
// Refused before anything is allocated (InputError naming the key):
//  - a path that is not a regular file (missing, folder, FIFO, device);
//  - a point count (PCD POINTS or WIDTH * HEIGHT, PLY `element vertex`) above
//    kMaxCloudPoints, or more than the file's remaining bytes can hold (binary:
//    count * record bytes; ASCII: at least 2 bytes per value, "0 ");
//  - a PCD COUNT above kMaxPcdCount, or more than kMaxPcdCount scalars in all;
//  - a PLY element before `vertex` whose records would run past the file end;
//  - a PCD VIEWPOINT that is not a pose by checked_pose.hpp's rule: every
//    value finite, |t| <= 1e6 m, quaternion norm within 1% of 1 (then
//    normalised).
#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::io {

// Far above any scan here (a 640 x 480 depth frame is 0.3 M points, the
// Stanford bunny 40 k); 200 M points are 2.4 GB of coordinates alone.
inline constexpr std::size_t kMaxCloudPoints = 200'000'000;
// Values per point summed over all fields: PCL's descriptors have up to 1344
// (SHOT1344), so 65536 leaves room.
inline constexpr long kMaxPcdCount = 65'536;

struct CloudFile {
  hal::PointCloud cloud;
  bool has_viewpoint = false;                        // PCD VIEWPOINT present and not identity-by-default
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();  // PCD VIEWPOINT (T_world_sensor)
  std::size_t dropped_non_finite = 0;
};

// By extension: .ply or .pcd (case-insensitive); anything else is an InputError.
CloudFile read_cloud(const std::string& path);

// Binary PCD, fields x y z rgb (+ normal_x normal_y normal_z when present).
void write_pcd(const std::string& path, const hal::PointCloud& cloud,
               const Eigen::Isometry3d& viewpoint = Eigen::Isometry3d::Identity());
// Binary little-endian PLY: x y z (+ nx ny nz) (+ red green blue).
// Both writers throw LogicError, writing nothing, on a non-finite point,
// normal or viewpoint: a value that could not be computed is no result.
void write_ply(const std::string& path, const hal::PointCloud& cloud);

}  // namespace aimbot::io
