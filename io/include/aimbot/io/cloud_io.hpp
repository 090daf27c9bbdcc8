// Point-cloud files at the edge: PLY (ASCII and binary little-endian) and PCD
// (ascii, binary; PCL's conventions, VIEWPOINT = tx ty tz qw qx qy qz).
// Fields read: x y z, colour (PLY red green blue uchar; PCD rgb as packed
// float or uint32), normals (nx ny nz / normal_x normal_y normal_z) when present.
//
// Failure: a malformed file throws InputError naming the file and the header
// key or line (hal/error.hpp); non-finite points are dropped and counted,
// never passed on. Writers go through a temp file + rename (atomic).
#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::io {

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
void write_ply(const std::string& path, const hal::PointCloud& cloud);

}  // namespace aimbot::io
