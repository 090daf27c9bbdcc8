#include "aimbot/sim/groundtruth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/sim/rng.hpp"

namespace aimbot::sim {
namespace {

struct Segment {
  Eigen::Vector2d a, b;
};

// Segments where the plane z = h cuts the mesh's triangles.
std::vector<Segment> slice_mesh(const TriangleMesh& m, double h) {
  std::vector<Segment> out;
  for (const auto& t : m.triangles) {
    Eigen::Vector2d pts[3];
    int n = 0;
    for (int e = 0; e < 3 && n < 3; ++e) {
      const Eigen::Vector3d p = m.vertices[t[e]].cast<double>();
      const Eigen::Vector3d q = m.vertices[t[(e + 1) % 3]].cast<double>();
      const double dp = p.z() - h, dq = q.z() - h;
      if ((dp < 0) == (dq < 0)) continue;  // this edge does not cross
      const double s = dp / (dp - dq);
      pts[n++] = (p + s * (q - p)).head<2>();
    }
    if (n >= 2) out.push_back({pts[0], pts[1]});
  }
  return out;
}

}  // namespace

hal::OccupancyGrid occupancy_slice(const Scene& scene, double height_m, double resolution_m, double margin_m) {
  AIMBOT_CHECK(resolution_m > 0.0, "resolution must be positive");
  Eigen::Vector2d lo(1e30, 1e30), hi(-1e30, -1e30);
  for (const auto& m : scene.surface_meshes())
    for (const auto& v : m.vertices) {
      lo = lo.cwiseMin(v.head<2>().cast<double>());
      hi = hi.cwiseMax(v.head<2>().cast<double>());
    }
  hal::OccupancyGrid g;
  g.resolution_m = resolution_m;
  g.origin.x_m = std::floor((lo.x() - margin_m) / resolution_m) * resolution_m;
  g.origin.y_m = std::floor((lo.y() - margin_m) / resolution_m) * resolution_m;
  g.width = static_cast<int>(std::ceil((hi.x() + margin_m - g.origin.x_m) / resolution_m));
  g.height = static_cast<int>(std::ceil((hi.y() + margin_m - g.origin.y_m) / resolution_m));
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);

  auto mark = [&](const Eigen::Vector2d& p) {
    const int c = static_cast<int>(std::floor((p.x() - g.origin.x_m) / resolution_m));
    const int r = static_cast<int>(std::floor((p.y() - g.origin.y_m) / resolution_m));
    if (c >= 0 && r >= 0 && c < g.width && r < g.height) g.at(c, r) = 100;
  };
  for (const auto& mesh : scene.surface_meshes()) {
    const std::vector<Segment> segs = slice_mesh(mesh, height_m);
    if (segs.empty()) continue;
    // Surfaces: walk each segment in quarter-cell steps.
    for (const Segment& s : segs) {
      const int steps = 1 + static_cast<int>(std::ceil(4.0 * (s.b - s.a).norm() / resolution_m));
      for (int i = 0; i <= steps; ++i) mark(s.a + (s.b - s.a) * (static_cast<double>(i) / steps));
    }
    // Interiors of closed solids: even-odd fill along each row's centre line.
    std::vector<double> xs;
    for (int r = 0; r < g.height; ++r) {
      const double y = g.origin.y_m + (r + 0.5) * resolution_m;
      xs.clear();
      for (const Segment& s : segs) {
        if ((s.a.y() <= y) == (s.b.y() <= y)) continue;
        xs.push_back(s.a.x() + (y - s.a.y()) / (s.b.y() - s.a.y()) * (s.b.x() - s.a.x()));
      }
      if (xs.size() < 2) continue;
      std::sort(xs.begin(), xs.end());
      for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
        const int c0 = std::max(0, static_cast<int>(std::ceil((xs[i] - g.origin.x_m) / resolution_m - 0.5)));
        const int c1 = std::min(g.width - 1, static_cast<int>(std::floor((xs[i + 1] - g.origin.x_m) / resolution_m - 0.5)));
        for (int c = c0; c <= c1; ++c) g.at(c, r) = 100;
      }
    }
  }
  // Outside: flood from the border through non-occupied cells.
  std::deque<std::pair<int, int>> queue;
  auto seed = [&](int c, int r) {
    if (g.at(c, r) == 0) {
      g.at(c, r) = -1;
      queue.emplace_back(c, r);
    }
  };
  for (int c = 0; c < g.width; ++c) { seed(c, 0); seed(c, g.height - 1); }
  for (int r = 0; r < g.height; ++r) { seed(0, r); seed(g.width - 1, r); }
  while (!queue.empty()) {
    const auto [c, r] = queue.front();
    queue.pop_front();
    if (c > 0) seed(c - 1, r);
    if (c + 1 < g.width) seed(c + 1, r);
    if (r > 0) seed(c, r - 1);
    if (r + 1 < g.height) seed(c, r + 1);
  }
  return g;
}

hal::OccupancyGrid body_obstacles(const Scene& scene, double z_min_m, double z_max_m, double resolution_m, double margin_m) {
  hal::OccupancyGrid out = occupancy_slice(scene, z_min_m, resolution_m, margin_m);
  for (double z = z_min_m + 0.04; z <= z_max_m + 1e-9; z += 0.04) {
    const hal::OccupancyGrid slice = occupancy_slice(scene, z, resolution_m, margin_m);
    AIMBOT_CHECK(slice.width == out.width && slice.height == out.height, "slices share one grid");
    for (std::size_t i = 0; i < out.cells.size(); ++i)
      if (slice.cells[i] == 100) out.cells[i] = 100;
  }
  return out;
}

std::vector<SurfacePoint> sample_surface(const Scene& scene, double spacing_m, std::uint64_t seed) {
  AIMBOT_CHECK(spacing_m > 0.0, "spacing must be positive");
  Rng rng(seed, 99);
  std::vector<SurfacePoint> out;
  const double density = 1.0 / (spacing_m * spacing_m);
  const auto& meshes = scene.surface_meshes();
  for (std::size_t si = 0; si < meshes.size(); ++si) {
    const TriangleMesh& m = meshes[si];
    for (std::size_t ti = 0; ti < m.triangles.size(); ++ti) {
      const auto& t = m.triangles[ti];
      const Eigen::Vector3f a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
      const Eigen::Vector3f cross = (b - a).cross(c - a);
      const double area = 0.5 * cross.norm();
      if (area <= 0.0) continue;
      const Eigen::Vector3f n = cross.normalized();
      if (n.z() < -0.5f && (a.z() + b.z() + c.z()) / 3.0f < 0.05f) continue;  // floor underside
      // Expected count area * density; the fractional part by a coin flip.
      const double expected = area * density;
      int count = static_cast<int>(expected);
      if (rng.uniform() < expected - count) ++count;
      for (int k = 0; k < count; ++k) {
        float u = static_cast<float>(rng.uniform()), v = static_cast<float>(rng.uniform());
        if (u + v > 1.0f) { u = 1.0f - u; v = 1.0f - v; }
        RayHit hit;
        hit.distance_m = 1.0f;
        hit.surface = static_cast<int>(si);
        hit.uv = (1.0f - u - v) * m.uvs[t[0]] + u * m.uvs[t[1]] + v * m.uvs[t[2]];
        out.push_back({a + u * (b - a) + v * (c - a), n, scene.albedo(hit)});
      }
    }
  }
  return out;
}

void write_surface_ply(const std::vector<SurfacePoint>& points, const std::string& path) {
  std::ostringstream f;
  f << "ply\nformat binary_little_endian 1.0\ncomment AIMBot ground-truth surface sampling\n"
    << "element vertex " << points.size() << "\n"
    << "property float x\nproperty float y\nproperty float z\n"
    << "property float nx\nproperty float ny\nproperty float nz\n"
    << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (const SurfacePoint& p : points) {
    float xyzn[6] = {p.position_m.x(), p.position_m.y(), p.position_m.z(), p.normal.x(), p.normal.y(), p.normal.z()};
    f.write(reinterpret_cast<const char*>(xyzn), sizeof(xyzn));
    const std::uint8_t rgb[3] = {static_cast<std::uint8_t>(std::lround(255 * p.rgb.x())),
                                 static_cast<std::uint8_t>(std::lround(255 * p.rgb.y())),
                                 static_cast<std::uint8_t>(std::lround(255 * p.rgb.z()))};
    f.write(reinterpret_cast<const char*>(rgb), 3);
  }
  io::write_file_atomic(path, f.str());  // a full disk is reported; no .tmp is left
}

}  // namespace aimbot::sim
