#include "aimbot/sim/mesh.hpp"

#include <cmath>

#include <tiny_obj_loader.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"

namespace aimbot::sim {

TriangleMesh make_box(const Eigen::Vector3d& size_m) {
  TriangleMesh m;
  const Eigen::Vector3f h = (0.5 * size_m).cast<float>();
  // For each axis and sign: a face whose outward normal is +-axis.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int u_axis = (axis + 1) % 3;
      const int v_axis = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      for (int k = 0; k < 4; ++k) {
        const float su = (k == 1 || k == 2) ? 1.0f : -1.0f;
        const float sv = (k >= 2) ? 1.0f : -1.0f;
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[u_axis] = su * h[u_axis];
        p[v_axis] = sv * h[v_axis];
        m.vertices.push_back(p);
        // Mirror u on negative faces so textures read the same from outside.
        const float u = 0.5f * (su * static_cast<float>(sign) + 1.0f);
        m.uvs.emplace_back(u, 0.5f * (1.0f - sv));
      }
      // (u x v) = +axis, so CCW order 0,1,2 faces +axis; flip for -axis.
      if (sign > 0) {
        m.triangles.push_back({base, base + 1, base + 2});
        m.triangles.push_back({base, base + 2, base + 3});
      } else {
        m.triangles.push_back({base, base + 2, base + 1});
        m.triangles.push_back({base, base + 3, base + 2});
      }
    }
  }
  return m;
}

TriangleMesh make_cylinder(double radius_m, double length_m, int segments) {
  TriangleMesh m;
  const float r = static_cast<float>(radius_m);
  const float hz = static_cast<float>(0.5 * length_m);
  for (int i = 0; i <= segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
    const float u = static_cast<float>(i) / segments;
    m.vertices.emplace_back(r * c, r * s, -hz);
    m.uvs.emplace_back(u, 1.0f);
    m.vertices.emplace_back(r * c, r * s, hz);
    m.uvs.emplace_back(u, 0.0f);
  }
  for (int i = 0; i < segments; ++i) {
    const auto b = static_cast<std::uint32_t>(2 * i);
    m.triangles.push_back({b, b + 2, b + 3});
    m.triangles.push_back({b, b + 3, b + 1});
  }
  // Caps: fans around centre vertices.
  for (float z : {-hz, hz}) {
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.emplace_back(0.0f, 0.0f, z);
    m.uvs.emplace_back(0.5f, 0.5f);
    const auto ring = static_cast<std::uint32_t>(m.vertices.size());
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * M_PI * i / segments;
      m.vertices.emplace_back(r * static_cast<float>(std::cos(a)), r * static_cast<float>(std::sin(a)), z);
      m.uvs.emplace_back(0.5f + 0.5f * static_cast<float>(std::cos(a)), 0.5f + 0.5f * static_cast<float>(std::sin(a)));
    }
    for (int i = 0; i < segments; ++i) {
      const auto a = ring + static_cast<std::uint32_t>(i);
      const auto b = ring + static_cast<std::uint32_t>((i + 1) % segments);
      if (z > 0) m.triangles.push_back({centre, a, b});
      else m.triangles.push_back({centre, b, a});
    }
  }
  return m;
}

TriangleMesh load_obj(const std::string& path, const Eigen::Vector3d& scale) {
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  if (require_regular_file(path, "mesh file") > (1u << 30)) throw input_error(path, "", "larger than 1 GB: not a building's mesh");
  if (!reader.ParseFromFile(path, config)) {
    std::string msg = reader.Error();
    for (char& c : msg) if (c == '\n') c = ' ';
    throw input_error(path, "", "cannot read OBJ mesh: " + msg);
  }
  const auto& attrib = reader.GetAttrib();
  TriangleMesh m;
  for (const auto& shape : reader.GetShapes()) {
    for (const auto& idx : shape.mesh.indices) {
      if (idx.vertex_index < 0 || 3 * static_cast<std::size_t>(idx.vertex_index) + 2 >= attrib.vertices.size())
        throw input_error(path, "shape " + shape.name, "vertex index out of range");
      const float* v = &attrib.vertices[3 * static_cast<std::size_t>(idx.vertex_index)];
      m.vertices.emplace_back(v[0] * static_cast<float>(scale.x()), v[1] * static_cast<float>(scale.y()),
                              v[2] * static_cast<float>(scale.z()));
      // 1e5 m as in the SDF reader: beyond it (or NaN) the ray tracer aborts.
      if (!m.vertices.back().allFinite() || m.vertices.back().cwiseAbs().maxCoeff() > 1e5f)
        throw input_error(path, "shape " + shape.name, "a vertex is not finite or beyond 1e5 m (after scaling)");
      if (idx.texcoord_index >= 0 && 2 * static_cast<std::size_t>(idx.texcoord_index) + 1 < attrib.texcoords.size()) {
        const float* t = &attrib.texcoords[2 * static_cast<std::size_t>(idx.texcoord_index)];
        m.uvs.emplace_back(t[0], 1.0f - t[1]);  // OBJ v runs upward
      } else {
        m.uvs.emplace_back(0.0f, 0.0f);
      }
    }
  }
  if (m.vertices.empty()) throw input_error(path, "", "OBJ mesh has no triangles");
  for (std::uint32_t i = 0; i + 2 < m.vertices.size(); i += 3) m.triangles.push_back({i, i + 1, i + 2});
  return m;
}

TriangleMesh shape_mesh(const Shape& shape) {
  TriangleMesh m;
  switch (shape.kind) {
    case ShapeKind::kBox: m = make_box(shape.box_size_m); break;
    case ShapeKind::kCylinder: {
      // Keep facets under ~2 cm so the faceting error stays below 0.1 mm-ish
      // scale of sensor noise on small cylinders and bounded on big ones.
      const int segments = std::clamp(static_cast<int>(std::ceil(2.0 * M_PI * shape.cylinder_radius_m / 0.02)), 16, 256);
      m = make_cylinder(shape.cylinder_radius_m, shape.cylinder_length_m, segments);
      break;
    }
    case ShapeKind::kMesh: m = load_obj(shape.mesh_path, shape.mesh_scale); break;
  }
  const Eigen::Isometry3f T = shape.T_world_shape.cast<float>();
  for (auto& v : m.vertices) v = T * v;
  return m;
}

double mesh_area_m2(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    area += 0.5 * (mesh.vertices[t[1]].cast<double>() - a).cross(mesh.vertices[t[2]].cast<double>() - a).norm();
  }
  return area;
}

}  // namespace aimbot::sim
