// A coloured point cloud in one frame (a message type, like ROS's
// sensor_msgs/PointCloud2 with x y z rgb normal_x..z), as the cloud readers,
// registration and reconstruction exchange it. Plain arrays of Eigen values: no PCL type
// crosses this interface (PCL stays inside the .cpp files that adapt it).
//
// Contract: points in metres; colours sRGB 0..255 (may be empty = no colour;
// otherwise colours.size() == points.size()); normals unit length (may be
// empty = not computed; otherwise normals.size() == points.size()).
// Non-finite points are not allowed inside a PointCloud: readers drop them and
// count them.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aimbot::hal {

using Rgb8 = Eigen::Matrix<std::uint8_t, 3, 1>;

struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb8> colors;
  std::vector<Eigen::Vector3f> normals;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_colors() const { return !colors.empty(); }
  bool has_normals() const { return !normals.empty(); }
};

// p' = T * p for every point (normals rotated). Returns a new cloud.
inline PointCloud transformed(const PointCloud& cloud, const Eigen::Isometry3d& T) {
  PointCloud out = cloud;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (auto& p : out.points) p = R * p + t;
  for (auto& n : out.normals) n = R * n;
  return out;
}

}  // namespace aimbot::hal
