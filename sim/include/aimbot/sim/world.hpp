// The simulator's world: static shapes with materials, read from a Gazebo SDF
// file (SDFormat 12). Only sim/ sees this type; the stack never does.
//
// Supported SDF subset (anything else inside a <visual>/<collision> geometry is
// rejected with the file and element named):
//   <world name> / <model name> [<pose>] [<static>] /
//   <link name> [<pose>] / <visual|collision name> [<pose>] /
//   <geometry> <box><size>x y z</size> | <cylinder><radius/><length/> |
//              <mesh><uri>relative.obj</uri>[<scale>]</mesh>
//   <material><diffuse>r g b a</diffuse>
//             [<pbr><metal><albedo_map>relative.png</albedo_map></metal></pbr>]
// Visuals are what the LiDAR and camera see; collisions are what the robot
// bumps into. Poses compose model * link * element. Units: metres.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aimbot::sim {

struct Material {
  Eigen::Vector3f diffuse_rgb{0.7f, 0.7f, 0.7f};  // linear 0..1
  std::string texture_path;                       // absolute, empty = none
};

enum class ShapeKind { kBox, kCylinder, kMesh };

struct Shape {
  std::string name;  // "model/link/element"
  ShapeKind kind = ShapeKind::kBox;
  Eigen::Isometry3d T_world_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // full extents
  double cylinder_radius_m = 0.0;  // axis along shape z, centred
  double cylinder_length_m = 0.0;
  std::string mesh_path;  // absolute
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Material material;
};

struct World {
  std::string name;
  std::string source_path;
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
};

// Reads and validates an SDF world. Throws aimbot::InputError naming the file
// and the offending element on a missing file, malformed XML, unsupported
// geometry, missing mesh or texture file, or a non-positive size.
World load_world(const std::string& sdf_path);

}  // namespace aimbot::sim
