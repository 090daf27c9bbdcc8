// Triangle meshes for raycasting and surface sampling. Every shape becomes a
// mesh in world coordinates with per-vertex texture coordinates, so the
// raycaster and the ground-truth sampler see exactly the same surface.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aimbot/sim/world.hpp"

namespace aimbot::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;  // metres
  std::vector<Eigen::Vector2f> uvs;       // one per vertex, texture space 0..1
  std::vector<std::array<std::uint32_t, 3>> triangles;  // CCW seen from outside
};

// Box centred at the origin; each face has its own 4 vertices with UV 0..1,
// so a texture shows once on every face.
TriangleMesh make_box(const Eigen::Vector3d& size_m);
// Cylinder along z, centred; UV wraps around the side.
TriangleMesh make_cylinder(double radius_m, double length_m, int segments);
// Wavefront OBJ through tinyobjloader (all shapes merged). Throws InputError.
TriangleMesh load_obj(const std::string& path, const Eigen::Vector3d& scale);
// The shape's mesh in world coordinates (cylinder segments scale with radius).
TriangleMesh shape_mesh(const Shape& shape);

double mesh_area_m2(const TriangleMesh& mesh);

}  // namespace aimbot::sim
